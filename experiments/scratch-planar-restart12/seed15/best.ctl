# evobiped controller v1
# body: planar
# best of evobiped evolve: seed 15, generation 145, fitness 353.8534760763524, steps 3, distance 2.4363476076350894 m
# run hash 05b4e157fd127d13
# scored over the run's horizon then, 4 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = -1.01428*(-1.01428*(-1.01428*(r14y + dr5y + dr5y)))
f0 = (* -1.0142835797527523 (* -1.0142835797527523 (* -1.0142835797527523 (+ (+ r14y dr5y) dr5y))))

# f2 = -1*ay_r
f2 = (* -1.0 ay_r)

# f4 = r9y*0.5
f4 = (* (+ (+ r9y 0.0) 0.0) 0.5)

# f6 = r13y
f6 = r13y

# f8 = -1*ay_l
f8 = (* -1.0 ay_l)

# f10 = r13y*0.5
f10 = (* (+ (+ r13y 0.0) 0.0) 0.5)

# f12 = r9y
f12 = r9y

# f14 = -0.118484
f14 = -0.1184843672494344

# f16 = H(s_l)
f16 = (H s_l)

# f18 = dr15y
f18 = dr15y

# f20 = dr17y
f20 = dr17y

# f22 = -0.118484
f22 = -0.1184843672494344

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
