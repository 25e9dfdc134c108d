# evobiped controller v1
# body: 3d
# best unaided group of evobiped evolve (the latest generation at full length): seed 1, generation 162, fitness 153.49731603511373, steps 2, distance -0.23732374379119883 m
# run hash cd2a50f469c570c5
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = -3.93015*(-0.625186*(-3.93015*(H(r2y)*(n7*(dr5y*dr16x))) + H(r2y)*(n7*dr16x)*(-0.252057 + n7)))
f0 = (* -3.9301528213056973 (* -0.6251858773203741 (+ (* -3.9301528213056973 (* (H r2y) (+ (* n7 (* dr5y dr16x)) 0.0))) (+ (* (* (H r2y) (+ (* n7 dr16x) 0.0)) (+ -0.2520568855121385 n7)) 0.0))))

# f2 = n10 - (n10 - ay_r)
f2 = (- n10 (- n10 ay_r))

# f4 = (3.1718 + (dr1z - n11 + 10.0603))*dr1z
f4 = (* (+ 3.1717961305326785 (+ (- dr1z n11) (* 3.1717961305326785 3.1717961305326785))) dr1z)

# f6 = -1
f6 = (* -1.0 (H (+ (H (H (H n9))) (H (H (H (K n9)))))))

# f8 = n4 - (n4 - ay_l)
f8 = (- n4 (- n4 ay_l))

# f10 = (3.1718 + (-dr1z - n5 + 10.0603))*(-dr1z)
f10 = (* (+ 3.1717961305326785 (+ (- (- 0.0 dr1z) n5) (* 3.1717961305326785 3.1717961305326785))) (- 0.0 dr1z))

# f12 = -1
f12 = (* -1.0 (H (+ (H (H (H n3))) (H (H (H (K n3)))))))

# f14 = dgz*dgz
f14 = (* dgz dgz)

# f16 = -dr2x - dr2x - dr2x - dr2x
f16 = (- (- (- (- 0.0 dr2x) dr2x) dr2x) dr2x)

# f18 = -(-ax_l)
f18 = (- 0.0 (- (- 0.0 0.0) ax_l))

# f20 = -(-(-ax_r))
f20 = (- 0.0 (- (- 0.0 0.0) (- 0.0 ax_r)))

# f22 = dgz*dgz
f22 = (* dgz dgz)

[walk]
seconds = 20.0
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
aid = 0.1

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
