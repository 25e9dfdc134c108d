# evobiped controller v1
# body: planar
# best of evobiped evolve: seed 2, generation 106, fitness 783.5801384279637, steps 7, distance 4.1440316675389814 m
# run hash 198f045dcfa30c57
# scored over the run's horizon then, 8 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = r1y
f0 = r1y

# f2 = day_l + 0.612409 + r13y - ((r13y + r15y)*(r13y + (n6 + n23 + (r11y - ay_r)) - (r13y + r15y + (n6 + n23 + (r11y - ay_r)) - H(r5y))) + n12 + r15y*((r13y + r15y + r15y)*dr12y) + r15y*(r15y*(r15y*(r13y + (n6 + n23 + (r11y - ay_r))) + r15y)*(r15y*(r13y + (n6 + (r11y - ay_r))) + r15y)))
f2 = (- (+ (+ day_l 0.6124086300348395) r13y) (+ (+ (+ (* (+ r13y r15y) (- (+ r13y (+ (+ n6 n23) (- r11y ay_r))) (- (+ (+ r13y r15y) (+ (+ n6 n23) (- r11y ay_r))) (H r5y)))) n12) (* r15y (* (+ (+ r13y r15y) r15y) dr12y))) (* r15y (* (* r15y (+ (* r15y (+ r13y (+ (+ n6 n23) (- r11y ay_r)))) r15y)) (+ (* r15y (+ r13y (+ n6 (- r11y ay_r)))) r15y)))))

# f4 = r2y
f4 = r2y

# f6 = -0.426449*n12
f6 = (* -0.42644940166111733 n12)

# f8 = day_r + 0.612409 + r9y - ((r9y + r17y)*(r9y + (n12 + n15 + (r7y - ay_l)) - (r9y + r17y + (n12 + n15 + (r7y - ay_l)) - H(r5y))) + n6 + r17y*((r9y + r17y + r17y)*dr8y) + r17y*(r17y*(r17y*(r9y + (n12 + n15 + (r7y - ay_l))) + r17y)*(r17y*(r9y + (n12 + (r7y - ay_l))) + r17y)))
f8 = (- (+ (+ day_r 0.6124086300348395) r9y) (+ (+ (+ (* (+ r9y r17y) (- (+ r9y (+ (+ n12 n15) (- r7y ay_l))) (- (+ (+ r9y r17y) (+ (+ n12 n15) (- r7y ay_l))) (H r5y)))) n6) (* r17y (* (+ (+ r9y r17y) r17y) dr8y))) (* r17y (* (* r17y (+ (* r17y (+ r9y (+ (+ n12 n15) (- r7y ay_l)))) r17y)) (+ (* r17y (+ r9y (+ n12 (- r7y ay_l)))) r17y)))))

# f10 = r2y
f10 = r2y

# f12 = -0.426449*n6
f12 = (* -0.42644940166111733 n6)

# f14 = 0.754391
f14 = (K 0.7543911607178364)

# f16 = r8y
f16 = r8y

# f18 = K(n3)
f18 = (K (K (K (K (K n3)))))

# f20 = K(n9)
f20 = (K (K (K (K (K n9)))))

# f22 = 0.754391
f22 = (K 0.7543911607178364)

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
