# evobiped controller v1
# body: planar
# best of evobiped evolve: seed 1, generation 182, fitness 1916.652456421206, steps 18, distance 9.261284374751451 m
# run hash 2f214b6f78c8d866
# scored over the run's horizon then, 12 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = -0.882992*(dr5y - (dr5y + (-0.0787138 - dr5y + (-0.0787138 - dr5y))) + (-0.0787138 - dr5y - dr5y)) + (-0.882992*(dr5y - (dr5y + (-4)*dr5y) + (dr5y - (dr5y + (-0.0787138 - dr5y + (-0.0787138 - dr5y))))) + (-0.0787138 - dr5y - dr5y - (-0.0787138 - dr5y) + (dr5y - (dr5y + (-0.0787138 - dr5y + (-0.0787138 - dr5y))) + (-0.0787138 - dr5y))))
f0 = (+ (* -0.8829920265819663 (+ (- dr5y (+ dr5y (+ (+ (- -0.07871378808914888 dr5y) (+ (- -0.07871378808914888 dr5y) 0.0)) 0.0))) (+ (- (- -0.07871378808914888 dr5y) dr5y) (- dr5y dr5y)))) (+ (* -0.8829920265819663 (+ (- dr5y (+ dr5y (- (* -4.0 dr5y) (- dr5y dr5y)))) (- dr5y (+ dr5y (+ (+ (- -0.07871378808914888 dr5y) (+ (- -0.07871378808914888 dr5y) 0.0)) 0.0))))) (+ (- (- (- -0.07871378808914888 dr5y) dr5y) (- -0.07871378808914888 dr5y)) (+ (- dr5y (+ dr5y (+ (+ (- -0.07871378808914888 dr5y) (+ (- -0.07871378808914888 dr5y) 0.0)) 0.0))) (+ (- -0.07871378808914888 dr5y) (+ 0.0 0.0))))))

# f2 = dr7y*r14y + (dr7y*((r2y*r14y + dr7y*r14y)*(dr7y*r14y)) + (-0.5)*r14y*r2y)
f2 = (+ (* dr7y r14y) (+ (* dr7y (* (+ (* r2y r14y) (* dr7y r14y)) (* dr7y r14y))) (* (* -0.5 r14y) r2y)))

# f4 = -4*(r11y*r11y - (n5 - r11y + 0.0075176)*(n5 - r11y - r11y - r11y)*(r11y*r11y) + (r11y + 0.0075176)) + (-0.244694)*(-4*(n5 - r11y - r11y - r11y - r11y - r16y) - r16y - r16y)
f4 = (+ (* -4.0 (+ (- (* r11y r11y) (* (* (+ (- n5 r11y) 0.007517598770668502) (- (- (- n5 r11y) r11y) r11y)) (* r11y r11y))) (+ (+ r11y 0.007517598770668502) 0.0))) (* -0.2446944792378808 (- (- (* -4.0 (- (- (- (- (- n5 r11y) r11y) r11y) r11y) r16y)) r16y) r16y)))

# f6 = H(dr11y)
f6 = (K (H (+ (K (K (+ -2.0 0.0))) dr11y)))

# f8 = dr11y*r16y + (dr11y*((r2y*r16y + dr11y*r16y)*(dr11y*r16y)) + (-0.5)*r16y*r2y)
f8 = (+ (* dr11y r16y) (+ (* dr11y (* (+ (* r2y r16y) (* dr11y r16y)) (* dr11y r16y))) (* (* -0.5 r16y) r2y)))

# f10 = -4*(r7y*r7y - (n11 - r7y + 0.0075176)*(n11 - r7y - r7y - r7y)*(r7y*r7y) + (r7y + 0.0075176)) + (-0.244694)*(-4*(n11 - r7y - r7y - r7y - r7y - r14y) - r14y - r14y)
f10 = (+ (* -4.0 (+ (- (* r7y r7y) (* (* (+ (- n11 r7y) 0.007517598770668502) (- (- (- n11 r7y) r7y) r7y)) (* r7y r7y))) (+ (+ r7y 0.007517598770668502) 0.0))) (* -0.2446944792378808 (- (- (* -4.0 (- (- (- (- (- n11 r7y) r7y) r7y) r7y) r14y)) r14y) r14y)))

# f12 = H(dr7y)
f12 = (K (H (+ (K (K (+ -2.0 0.0))) dr7y)))

# f14 = H(r7y*(1 + K(1 + K(day_r + K(day_r) + day_r - day_r))))
f14 = (H (* r7y (+ (H (K day_r)) (K (+ (H (K day_r)) (K (- (+ (+ day_r (K day_r)) (+ day_r 0.0)) day_r)))))))

# f16 = -0.362251*n20
f16 = (* -0.36225088952464507 n20)

# f18 = -1.8341*K(n0)
f18 = (* (* -0.9170511203950095 2.0) (K n0))

# f20 = -1.8341*K(n0)
f20 = (* (* -0.9170511203950095 2.0) (K n0))

# f22 = H(r11y*(1 + K(1 + K(day_l + K(day_l) + day_l - day_l))))
f22 = (H (* r11y (+ (H (K day_l)) (K (+ (H (K day_l)) (K (- (+ (+ day_l (K day_l)) (+ day_l 0.0)) day_l)))))))

[walk]
seconds = 12.0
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
max_trunk_tilt = 0.6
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
