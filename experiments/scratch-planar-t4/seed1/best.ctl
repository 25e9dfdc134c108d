# evobiped controller v1
# body: planar
# best of evobiped evolve: seed 1, generation 27, fitness 346.9532942674537, steps 4, distance 1.8202967555452816 m
# run hash 023e90e79b72b163
# scored over the run's horizon then, 4 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = K(r1y)
f0 = (+ (K r1y) 0.0)

# f2 = 1 + (-(n17 - dr9y))
f2 = (+ (H (- -2.0 -2.0)) (- (* -2.0 0.0) (- n17 dr9y)))

# f4 = -0.695391*dr11y + 1 + n1*r13y
f4 = (+ (+ (+ (* -0.6953909290078417 dr11y) (H 0.3843479910691363)) (- (* n1 r13y) (* 1.5320492105825014 0.0))) 0.0)

# f6 = H(r13y)
f6 = (H r13y)

# f8 = 1 + (-(n16 - dr13y))
f8 = (+ (H (- -2.0 -2.0)) (- (* -2.0 0.0) (- n16 dr13y)))

# f10 = -0.695391*dr7y + 1 + n1*r9y
f10 = (+ (+ (+ (* -0.6953909290078417 dr7y) (H 0.3843479910691363)) (- (* n1 r9y) (* 1.5320492105825014 0.0))) 0.0)

# f12 = H(r9y)
f12 = (H r9y)

# f14 = K(n18)
f14 = (K (K (K (K n18))))

# f16 = 4*(dr5y + gz*dr5y)
f16 = (- (* 4.0 (+ dr5y (+ (* gz dr5y) 0.0))) (K (H -0.6616102088685907)))

# f18 = 4*(n16*n18*(H(n6)*0.5))
f18 = (* 4.0 (* (* n16 n18) (* (H n6) 0.5)))

# f20 = 4*(n17*n20*(H(n12)*0.5))
f20 = (* 4.0 (* (* n17 n20) (* (H n12) 0.5)))

# f22 = K(n20)
f22 = (K (K (K (K n20))))

[walk]
seconds = 4.0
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
