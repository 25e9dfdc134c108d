# evobiped controller v1
# body: planar
# best of evobiped evolve: seed 1, generation 139, fitness 4129.1774183986045, steps 37, distance 22.96048691836485 m
# run hash 7d2f35f6caaf3d57
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = 1.09766
f0 = (* (H (H (H (H 0.5715560844798624)))) 1.0976591697079243)

# f2 = K(0.387193*(H(r2y - r13y) - (r2y - r13y))) + (r13y - r8y + H(r2y - r13y)*(K(n11) + (H(r2y - r13y)*r17y - (H(n11) + 1)))) + 0.45406*(0.464638*(K(n11) + (0.678591*(r13y - r8y) - 1)))
f2 = (+ (+ (K (* 0.38719299984303873 (- (H (- r2y r13y)) (- r2y r13y)))) (+ (- r13y r8y) (* (H (- r2y r13y)) (+ (K n11) (- (* (H (- r2y r13y)) r17y) (+ (H n11) (H (K n11)))))))) (* 0.45406045729618777 (* 0.4646381950023587 (+ (K n11) (- (* 0.6785908838398811 (- r13y r8y)) (H (H (H (- r2y r13y)))))))))

# f4 = K(day_l + K((day_l + r14y)*n11)*(r14y*K(r14y)))
f4 = (K (+ day_l (* (K (* (+ day_l r14y) n11)) (* r14y (K r14y)))))

# f6 = 0.983948
f6 = 0.9839484657297637

# f8 = K(0.387193*(H(r2y - r9y) - (r2y - r9y))) + (r9y - r12y + H(r2y - r9y)*(K(n5) + (H(r2y - r9y)*r15y - (H(n5) + 1)))) + 0.45406*(0.464638*(K(n5) + (0.678591*(r9y - r12y) - 1)))
f8 = (+ (+ (K (* 0.38719299984303873 (- (H (- r2y r9y)) (- r2y r9y)))) (+ (- r9y r12y) (* (H (- r2y r9y)) (+ (K n5) (- (* (H (- r2y r9y)) r15y) (+ (H n5) (H (K n5)))))))) (* 0.45406045729618777 (* 0.4646381950023587 (+ (K n5) (- (* 0.6785908838398811 (- r9y r12y)) (H (H (H (- r2y r9y)))))))))

# f10 = K(day_r + K((day_r + r16y)*n5)*(r16y*K(r16y)))
f10 = (K (+ day_r (* (K (* (+ day_r r16y) n5)) (* r16y (K r16y)))))

# f12 = 0.983948
f12 = 0.9839484657297637

# f14 = 1
f14 = (H (+ (H (+ (H 0.2447994767899403) 0.111511399926499)) 0.111511399926499))

# f16 = 0
f16 = 0.0

# f18 = K(dr17y)
f18 = (+ (K (* 1.0 (K dr17y))) 0.0)

# f20 = K(dr15y)
f20 = (+ (K (* 1.0 (K dr15y))) 0.0)

# f22 = 1
f22 = (H (+ (H (+ (H 0.2447994767899403) 0.111511399926499)) 0.111511399926499))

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
