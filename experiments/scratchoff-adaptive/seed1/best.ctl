# evobiped controller v1
# body: planar
# best of evobiped evolve: seed 1, generation 107, fitness 863.2309793382398, steps 8, distance 3.90657179750201 m
# run hash d00e76ec7aa04c56
# scored over the run's horizon then, 8 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = s_l + n12
f0 = (+ s_l n12)

# f2 = -2*(1 - H(ay_l)*((H(ay_l) - r5y - K(day_r + r5y))*1.31663)) + (1 - H(1 - K(day_r + r5y - H(ay_l))))
f2 = (+ (* -2.0 (- (K (H (K (- (K r5y) r5y)))) (* (H ay_l) (* (- (- (K (H ay_l)) r5y) (K (+ day_r r5y))) 1.3166259043078572)))) (- (H (H day_r)) (H (- (K (K (H (K -2.0)))) (K (- (+ day_r r5y) (K (K (H ay_l)))))))))

# f4 = day_l
f4 = day_l

# f6 = 1
f6 = (H 2.0)

# f8 = -2*(1 - H(ay_r)*((H(ay_r) - r5y - K(day_l + r5y))*1.31663)) + (1 - H(1 - K(day_l + r5y - H(ay_r))))
f8 = (+ (* -2.0 (- (K (H (K (- (K r5y) r5y)))) (* (H ay_r) (* (- (- (K (H ay_r)) r5y) (K (+ day_l r5y))) 1.3166259043078572)))) (- (H (H day_l)) (H (- (K (K (H (K -2.0)))) (K (- (+ day_l r5y) (K (K (H ay_r)))))))))

# f10 = day_r
f10 = day_r

# f12 = 1
f12 = (H 2.0)

# f14 = 8*K(r7y) + (8*r7y + 8*(8*r7y) + K(8*(8*r7y))) + K(8*(8*r7y)) + K(r7y) + K(r7y)
f14 = (+ (+ (+ (+ (+ (+ (* 8.0 (K r7y)) (+ (+ (* 8.0 r7y) (* 8.0 (* 8.0 r7y))) (K (* 8.0 (* 8.0 r7y))))) 0.0) 0.0) (K (* 8.0 (* 8.0 r7y)))) (K (K r7y))) (K (K r7y)))

# f16 = n0 + n0
f16 = (+ n0 n0)

# f18 = 0
f18 = 0.0

# f20 = 0
f20 = 0.0

# f22 = 8*K(r11y) + (8*r11y + 8*(8*r11y) + K(8*(8*r11y))) + K(8*(8*r11y)) + K(r11y) + K(r11y)
f22 = (+ (+ (+ (+ (+ (+ (* 8.0 (K r11y)) (+ (+ (* 8.0 r11y) (* 8.0 (* 8.0 r11y))) (K (* 8.0 (* 8.0 r11y))))) 0.0) 0.0) (K (* 8.0 (* 8.0 r11y)))) (K (K r11y))) (K (K r11y)))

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
