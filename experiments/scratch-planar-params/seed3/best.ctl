# evobiped controller v1
# body: planar
# best of evobiped evolve: seed 3, generation 275, fitness 1168.9172566286554, steps 10, distance 7.75972566286587 m
# run hash 436eba0c93207d5f
# scored over the run's horizon then, 12 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = -4*dr5y + (-4*dr5y + dr5y)
f0 = (+ (+ (* 0.0 dr5y) (* -4.0 dr5y)) (+ (- (* -4.0 dr5y) (+ 0.0 0.0)) dr5y))

# f2 = n3*r9y + ((n3*r9y + (-0.0750743))*r9y + (n3*r9y + (-0.0750743))) + n3*r9y
f2 = (+ (+ (+ (+ (* n3 r9y) 0.0) (+ (* (+ (* n3 r9y) -0.07507428984935625) r9y) (+ (+ (* n3 r9y) 0.0) -0.07507428984935625))) 0.0) (+ (+ (* n3 r9y) 0.0) 0.0))

# f4 = -0.21876*r13y - day_r + (-day_r) - day_r - day_r - (-0.21876*r13y - day_r) + (-0.21876*(-day_r) - day_r)
f4 = (+ (- (- (- (+ (- (* -0.2187599216074981 r13y) day_r) (+ (- (- (+ (- day_r day_r) day_r) day_r) day_r) 0.0)) day_r) day_r) (- (* -0.2187599216074981 r13y) day_r)) (- (* -0.2187599216074981 (- (- (* -0.2187599216074981 r13y) (* -0.2187599216074981 r13y)) day_r)) day_r))

# f6 = n9 - (dr9y + (-0.156838)) - (n9 - (n9 - (dr9y + (-0.156838))) + (-0.156838) - (n9 - (dr9y*n9 - (n9 - (dr9y + (-0.156838))) - dr9y*n9 - (n9 - (dr9y + (-0.156838)) - (n9 - dr9y*n9))))) + dr9y*n9
f6 = (+ (- (- n9 (+ dr9y -0.15683812724785356)) (- (+ (- n9 (- n9 (+ dr9y -0.15683812724785356))) -0.15683812724785356) (- n9 (- (- (- (* dr9y n9) (- n9 (+ dr9y -0.15683812724785356))) (- (* dr9y n9) (- n9 n9))) (- (- n9 (+ dr9y -0.15683812724785356)) (+ (- n9 (* dr9y n9)) 0.0)))))) (* dr9y n9))

# f8 = n9*r13y + ((n9*r13y + (-0.0750743))*r13y + (n9*r13y + (-0.0750743))) + n9*r13y
f8 = (+ (+ (+ (+ (* n9 r13y) 0.0) (+ (* (+ (* n9 r13y) -0.07507428984935625) r13y) (+ (+ (* n9 r13y) 0.0) -0.07507428984935625))) 0.0) (+ (+ (* n9 r13y) 0.0) 0.0))

# f10 = -0.21876*r9y - day_l + (-day_l) - day_l - day_l - (-0.21876*r9y - day_l) + (-0.21876*(-day_l) - day_l)
f10 = (+ (- (- (- (+ (- (* -0.2187599216074981 r9y) day_l) (+ (- (- (+ (- day_l day_l) day_l) day_l) day_l) 0.0)) day_l) day_l) (- (* -0.2187599216074981 r9y) day_l)) (- (* -0.2187599216074981 (- (- (* -0.2187599216074981 r9y) (* -0.2187599216074981 r9y)) day_l)) day_l))

# f12 = n3 - (dr13y + (-0.156838)) - (n3 - (n3 - (dr13y + (-0.156838))) + (-0.156838) - (n3 - (dr13y*n3 - (n3 - (dr13y + (-0.156838))) - dr13y*n3 - (n3 - (dr13y + (-0.156838)) - (n3 - dr13y*n3))))) + dr13y*n3
f12 = (+ (- (- n3 (+ dr13y -0.15683812724785356)) (- (+ (- n3 (- n3 (+ dr13y -0.15683812724785356))) -0.15683812724785356) (- n3 (- (- (- (* dr13y n3) (- n3 (+ dr13y -0.15683812724785356))) (- (* dr13y n3) (- n3 n3))) (- (- n3 (+ dr13y -0.15683812724785356)) (+ (- n3 (* dr13y n3)) 0.0)))))) (* dr13y n3))

# f14 = 0
f14 = (* (* (* (* r1y (+ (* r1y dr17y) 0.0)) (* 0.0 (* (* r1y dr17y) (* r1y dr17y)))) (* r1y (* r1y (* r1y (* r1y r1y))))) (+ (* (* 0.0 (+ 0.0 0.0)) (* r1y dr17y)) 0.0))

# f16 = 0
f16 = 0.0

# f18 = -2
f18 = (+ -1.0 (+ -1.0 (* 2.0 0.0)))

# f20 = -2
f20 = (+ -1.0 (+ -1.0 (* 2.0 0.0)))

# f22 = 0
f22 = (* (* (* (* r1y (+ (* r1y dr15y) 0.0)) (* 0.0 (* (* r1y dr15y) (* r1y dr15y)))) (* r1y (* r1y (* r1y (* r1y r1y))))) (+ (* (* 0.0 (+ 0.0 0.0)) (* r1y dr15y)) 0.0))

[initial]
angles = [["hip_r_flex", 0.2], ["knee_r_flex", 0.05], ["hip_l_flex", -0.15], ["knee_l_flex", 0.1]]
flat_feet = true
forward_speed = 1.286538800288938
lateral_speed = 0.0

[walk]
dt = 0.0005
seconds = 12.0
stop_after_steps = 0

[walk.assist]
roll = 0.0
roll_damping = 0.0
yaw = 0.0
yaw_damping = 0.0

[walk.fall]
max_trunk_tilt = 1.0
min_pelvis_height = 0.65
non_foot_contact = true

[walk.fitness]
distance = 10.0
energy = 0.0
steps = 100.0
time = 0.0

[walk.objective]
distance = 10.0
energy = 0.0
kind = "forward"
min_progress = 0.3
speed = 100.0
speed_max = 1.4
speed_min = 0.8
speed_over = 250.0
step = 100.0
survival = 0.0
time = 10.0

[walk.steps]
confirm_time = 0.2
min_air_time = 0.1
min_step_length = 0.05
