# evobiped controller v1
# body: planar
# best of evobiped evolve: seed 9, generation 222, fitness 1126.1159636180778, steps 15, distance 2.946804701655403 m
# run hash 0dc2a73ee8b7f69f
# scored over the run's horizon then, 8 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = 0.88577
f0 = (K 0.8857703196429856)

# f2 = r11y - dr12y + (dr12y + (n6 + dr12y))*(ay_r*r7y) - K(r11y - dr12y) - r11y + (n6 + H(dr12y)*H(dr12y) + (n6 + dr12y + (n6 + n16)*(n6 + dr12y) + 0.294091*(n6 + n16)) + (H(dr12y) + H(dr12y)*r7y))*(ay_r*r7y) - (n6 + dr12y + H(dr12y) + H(dr12y) + 0.492998*r11y + dr12y*n6) - r11y
f2 = (- (- (+ (* 1.0 (- (- (+ (- r11y dr12y) (* (+ dr12y (+ n6 dr12y)) (* ay_r r7y))) (K (- r11y dr12y))) r11y)) (* (+ (+ (+ n6 (* (H dr12y) (H dr12y))) (+ (+ (+ n6 dr12y) (* (+ n6 n16) (+ n6 dr12y))) (* 0.2940906935898958 (+ n6 n16)))) (+ (K (H dr12y)) (* (H dr12y) r7y))) (* ay_r r7y))) (+ (+ (+ (+ (+ n6 dr12y) (H dr12y)) (- (H dr12y) (* (- (H dr12y) (H dr12y)) (* ay_r r7y)))) (* 0.49299827003234786 r11y)) (* dr12y n6))) r11y)

# f4 = (dr8y + (-0.0964155)*r5y*r5y)*(0.711746*r5y)
f4 = (* (+ dr8y (* (* (- 0.37961684751371005 0.4760323560185913) r5y) r5y)) (* 0.7117459102023889 r5y))

# f6 = 1
f6 = (K (H (H (K (H (K (H dgx)))))))

# f8 = r7y - dr8y + (dr8y + (n12 + dr8y))*(ay_l*r11y) - K(r7y - dr8y) - r7y + (n12 + H(dr8y)*H(dr8y) + (n12 + dr8y + (n12 + n17)*(n12 + dr8y) + 0.294091*(n12 + n17)) + (H(dr8y) + H(dr8y)*r11y))*(ay_l*r11y) - (n12 + dr8y + H(dr8y) + H(dr8y) + 0.492998*r7y + dr8y*n12) - r7y
f8 = (- (- (+ (* 1.0 (- (- (+ (- r7y dr8y) (* (+ dr8y (+ n12 dr8y)) (* ay_l r11y))) (K (- r7y dr8y))) r7y)) (* (+ (+ (+ n12 (* (H dr8y) (H dr8y))) (+ (+ (+ n12 dr8y) (* (+ n12 n17) (+ n12 dr8y))) (* 0.2940906935898958 (+ n12 n17)))) (+ (K (H dr8y)) (* (H dr8y) r11y))) (* ay_l r11y))) (+ (+ (+ (+ (+ n12 dr8y) (H dr8y)) (- (H dr8y) (* (- (H dr8y) (H dr8y)) (* ay_l r11y)))) (* 0.49299827003234786 r7y)) (* dr8y n12))) r7y)

# f10 = (dr12y + (-0.0964155)*r5y*r5y)*(0.711746*r5y)
f10 = (* (+ dr12y (* (* (- 0.37961684751371005 0.4760323560185913) r5y) r5y)) (* 0.7117459102023889 r5y))

# f12 = 1
f12 = (K (H (H (K (H (K (H dgx)))))))

# f14 = H(gx)
f14 = (H gx)

# f16 = n0*(n0*(n0*n0))
f16 = (* n0 (* n0 (+ 0.0 (* n0 n0))))

# f18 = ay_l
f18 = ay_l

# f20 = ay_r
f20 = ay_r

# f22 = H(gx)
f22 = (H gx)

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
