# evobiped controller v1
# body: planar
# best of evobiped evolve: seed 2, generation 30, fitness 293.5635072408568, steps 3, distance 1.4608785002362379 m
# run hash 4c3f617c5110a942
# scored over the run's horizon then, 4 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = H(dr2y)
f0 = (H dr2y)

# f2 = 0.396786*ay_r
f2 = (* 0.3967859955275501 ay_r)

# f4 = r17y - dgz*r17y - dgz*r17y
f4 = (- (- r17y (* dgz r17y)) (* dgz r17y))

# f6 = 4*(-2*n13)
f6 = (* 4.0 (* -2.0 n13))

# f8 = 0.396786*ay_l
f8 = (* 0.3967859955275501 ay_l)

# f10 = r15y - dgz*r15y - dgz*r15y
f10 = (- (- r15y (* dgz r15y)) (* dgz r15y))

# f12 = 4*(-2*n7)
f12 = (* 4.0 (* -2.0 n7))

# f14 = n6
f14 = n6

# f16 = n17
f16 = n17

# f18 = K(n18)
f18 = (K n18)

# f20 = K(n20)
f20 = (K n20)

# f22 = n12
f22 = n12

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
