# evobiped controller v1
# body: planar
# best of evobiped evolve: seed 3, generation 55, fitness 1204.2200332043192, steps 11, distance 5.84127498565593 m
# run hash e4d4f67b90c1590e
# scored over the run's horizon then, 8 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = n10 - r8y
f0 = (- n10 r8y)

# f2 = day_l + r13y + r13y
f2 = (+ (+ day_l r13y) r13y)

# f4 = n21*dgx*K(K(K(n21*dgx*r16y)*r16y)*K(n21*r16y)*(n21*r16y))
f4 = (* (* n21 dgx) (K (* (* (K (* (K (* (* n21 dgx) r16y)) r16y)) (K (* n21 r16y))) (* n21 r16y))))

# f6 = n23*K(n23)
f6 = (* n23 (K n23))

# f8 = day_r + r9y + r9y
f8 = (+ (+ day_r r9y) r9y)

# f10 = n19*dgx*K(K(K(n19*dgx*r14y)*r14y)*K(n19*r14y)*(n19*r14y))
f10 = (* (* n19 dgx) (K (* (* (K (* (K (* (* n19 dgx) r14y)) r14y)) (K (* n19 r14y))) (* n19 r14y))))

# f12 = n15*K(n15)
f12 = (* n15 (K n15))

# f14 = K(dr7y + K(H(dr7y) + K(dr7y)))
f14 = (K (K (+ dr7y (K (+ (K (K (H dr7y))) (K dr7y))))))

# f16 = r9y + n0 + n0 + K(dr2y + (n0 + (r9y + n0) + K(dr2y))) + (r9y + n0)
f16 = (+ (+ (+ (+ r9y n0) n0) (K (+ dr2y (+ (+ n0 (+ r9y n0)) (K dr2y))))) (+ r9y n0))

# f18 = K(n9) + n9 + K((n9 - n14)*r13y*n9 + K(K(n9)*H(dr2y) + K(dr2y*n9 - n14 - n14)) + (dr2y*n9 - n14 - n14)*r13y)
f18 = (+ (+ (K n9) n9) (K (+ (+ (* (* (- n9 n14) r13y) n9) (K (+ (* (K n9) (H dr2y)) (K (- (- (* dr2y n9) n14) n14))))) (* (- (- (* dr2y n9) n14) n14) r13y))))

# f20 = K(n3) + n3 + K((n3 - n22)*r9y*n3 + K(K(n3)*H(dr2y) + K(dr2y*n3 - n22 - n22)) + (dr2y*n3 - n22 - n22)*r9y)
f20 = (+ (+ (K n3) n3) (K (+ (+ (* (* (- n3 n22) r9y) n3) (K (+ (* (K n3) (H dr2y)) (K (- (- (* dr2y n3) n22) n22))))) (* (- (- (* dr2y n3) n22) n22) r9y))))

# f22 = K(dr11y + K(H(dr11y) + K(dr11y)))
f22 = (K (K (+ dr11y (K (+ (K (K (H dr11y))) (K dr11y))))))

[walk]
seconds = 8.0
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
