# evobiped controller v1
# body: planar
# best of evobiped evolve: seed 3, generation 234, fitness 1351.5660075759074, steps 12, distance 6.942570544545171 m
# run hash 115b1756ce94f164
# scored over the run's horizon then, 12 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = -2*dr5y
f0 = (* -2.0 dr5y)

# f2 = H(r11y)*(H(r11y)*(H(r11y)*ay_l))
f2 = (* (H r11y) (* (H r11y) (* (H r11y) ay_l)))

# f4 = 0.5*(0.729803*(0.729803*(n2*n2 + (-0.185339)) + (-0.185339)) + (-0.185339) + (-0.185339))
f4 = (* 0.5 (+ (+ (* 0.729802836381126 (+ (* 0.729802836381126 (+ (* n2 n2) -0.18533906877602263)) -0.18533906877602263)) -0.18533906877602263) -0.18533906877602263))

# f6 = 1.17718*dgz
f6 = (+ (+ (* 1.1771803526536848 dgz) 0.0) 0.0)

# f8 = H(r7y)*(H(r7y)*(H(r7y)*ay_r))
f8 = (* (H r7y) (* (H r7y) (* (H r7y) ay_r)))

# f10 = 0.5*(0.729803*(0.729803*(n8*n8 + (-0.185339)) + (-0.185339)) + (-0.185339) + (-0.185339))
f10 = (* 0.5 (+ (+ (* 0.729802836381126 (+ (* 0.729802836381126 (+ (* n8 n8) -0.18533906877602263)) -0.18533906877602263)) -0.18533906877602263) -0.18533906877602263))

# f12 = 1.17718*dgz
f12 = (+ (+ (* 1.1771803526536848 dgz) 0.0) 0.0)

# f14 = 1.60003
f14 = 1.6000285732997719

# f16 = n21
f16 = n21

# f18 = 1
f18 = (+ (H (H 0.0)) 0.0)

# f20 = 1
f20 = (+ (H (H 0.0)) 0.0)

# f22 = 1.60003
f22 = 1.6000285732997719

[walk]
seconds = 12.0
stop_after_steps = 0
dt = 0.0005

[walk.fitness]
distance = 10.0
steps = 100.0
time = 0.0
energy = 0.0

[walk.objective]
kind = "forward"
step = 100.0
min_progress = 0.3
distance = 10.0
time = 10.0
speed_min = 0.8
speed_max = 1.4
speed = 100.0
speed_over = 250.0
energy = 0.0
survival = 0.0

[walk.fall]
min_pelvis_height = 0.65
max_trunk_tilt = 1.0
non_foot_contact = true

[walk.steps]
min_air_time = 0.1
min_step_length = 0.05
confirm_time = 0.2

[walk.assist]
roll = 0.0
roll_damping = 0.0
yaw = 0.0
yaw_damping = 0.0
