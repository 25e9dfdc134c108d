# evobiped controller v1
# body: planar
# best of evobiped evolve: seed 8, generation 107, fitness 568.5634746931985, steps 6, distance 1.945089412871793 m
# run hash be600a7df5e9784d
# scored over the run's horizon then, 4 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = 0
f0 = (* (+ (* 0.5 0.0) 0.0) (* 0.5 (* (+ (* (* 8.0 (* 0.5 0.0)) (* 0.5 0.0)) (* 0.5 (* 8.0 0.0))) (+ (+ 0.0 0.0) (* 8.0 (* 0.5 0.0))))))

# f2 = day_l + r13y + (ay_l + (day_l + (day_l + r13y) + (day_l + r13y) + r13y))
f2 = (+ (+ day_l r13y) (+ ay_l (+ (+ (+ (+ day_l (+ day_l r13y)) (+ (+ (+ day_l r13y) 0.0) 0.0)) 0.0) r13y)))

# f4 = H(H(dr2y - n19) - dr9y - dr9y - H(dr2y - n19 - n19 - dr9y + (dr2y - (dr2y - n19 - dr9y)) + dr2y + (H(dr2y - n19 - n19) - dr9y))) - dr9y
f4 = (- (H (- (- (+ (- (H (- dr2y n19)) dr9y) 0.0) dr9y) (H (+ (+ (+ (- (- (- dr2y n19) n19) dr9y) (- dr2y (- (- dr2y n19) dr9y))) dr2y) (+ (- (H (- (- dr2y n19) n19)) dr9y) 0.0))))) dr9y)

# f6 = 0
f6 = (* 8.0 (* 8.0 0.0))

# f8 = day_r + r9y + (ay_r + (day_r + (day_r + r9y) + (day_r + r9y) + r9y))
f8 = (+ (+ day_r r9y) (+ ay_r (+ (+ (+ (+ day_r (+ day_r r9y)) (+ (+ (+ day_r r9y) 0.0) 0.0)) 0.0) r9y)))

# f10 = H(H(dr2y - n21) - dr13y - dr13y - H(dr2y - n21 - n21 - dr13y + (dr2y - (dr2y - n21 - dr13y)) + dr2y + (H(dr2y - n21 - n21) - dr13y))) - dr13y
f10 = (- (H (- (- (+ (- (H (- dr2y n21)) dr13y) 0.0) dr13y) (H (+ (+ (+ (- (- (- dr2y n21) n21) dr13y) (- dr2y (- (- dr2y n21) dr13y))) dr2y) (+ (- (H (- (- dr2y n21) n21)) dr13y) 0.0))))) dr13y)

# f12 = 0
f12 = (* 8.0 (* 8.0 0.0))

# f14 = 0
f14 = (+ (+ (+ 0.0 0.0) 0.0) (+ 0.0 (+ 0.0 (+ 0.0 0.0))))

# f16 = 0
f16 = (+ (* 0.0 (+ (* 8.0 (+ 0.0 0.0)) 0.0)) (* 0.0 day_r))

# f18 = (8*H(n10) + 1)*H(n10)
f18 = (* (+ (* 8.0 (H n10)) (H 0.5)) (H n10))

# f20 = (8*H(n4) + 1)*H(n4)
f20 = (* (+ (* 8.0 (H n4)) (H 0.5)) (H n4))

# f22 = 0
f22 = (+ (+ (+ 0.0 0.0) 0.0) (+ 0.0 (+ 0.0 (+ 0.0 0.0))))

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
