# evobiped controller v1
# body: 3d
# best of evobiped evolve: seed 2, generation 101, fitness 231.17605763600534, steps 2, distance 1.4986057636006553 m
# run hash fb23b054e015cfa1
# scored over the run's horizon then, 4 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = -3.24799
f0 = (* 1.2774833462096855 -2.5424927013510246)

# f2 = -0.966606*dr7y
f2 = (* -0.9666059215269125 dr7y)

# f4 = 0.856065*(daz_l - K(n0)) + (-0.5812)
f4 = (+ (* 0.8560652998318165 (- daz_l (K n0))) -0.5812001878461845)

# f6 = 0.835123*(dr15y + r5y + 0.159709) + (-0.0652845)
f6 = (+ (* 0.8351225148357936 (+ (+ dr15y r5y) 0.15970908776955908)) -0.06528447450610181)

# f8 = -0.966606*dr11y
f8 = (* -0.9666059215269125 dr11y)

# f10 = 0.856065*(-daz_r - K(n0)) + (-0.5812)
f10 = (+ (* 0.8560652998318165 (- (- 0.0 daz_r) (K n0))) -0.5812001878461845)

# f12 = 0.835123*(dr17y + r5y + 0.159709) + (-0.0652845)
f12 = (+ (* 0.8351225148357936 (+ (+ dr17y r5y) 0.15970908776955908)) -0.06528447450610181)

# f14 = dgx + 0.924715
f14 = (+ dgx 0.9247154429996687)

# f16 = 0.461315*(0.461315*(n7*n1 + (-0.00991689)) + 0.461315*(0.461315*(n7*n1 + (-0.00991689)) + (-0.00991689))) + (-0.130615)
f16 = (+ (* 0.4613154930071262 (+ (* 0.4613154930071262 (+ (* n7 n1) -0.009916889899051706)) (* 0.4613154930071262 (+ (* 0.4613154930071262 (+ (* n7 n1) -0.009916889899051706)) -0.009916889899051706)))) -0.13061531892240175)

# f18 = -2.04807*n9 + (-0.394101)
f18 = (+ (* -2.048065586441104 n9) -0.3941009536106108)

# f20 = -2.04807*n3 + (-0.394101)
f20 = (+ (* -2.048065586441104 n3) -0.3941009536106108)

# f22 = dgx + 0.924715
f22 = (+ dgx 0.9247154429996687)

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
max_pelvis_roll = 0.35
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
