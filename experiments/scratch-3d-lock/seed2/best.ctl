# evobiped controller v1
# body: 3d
# best of evobiped evolve: seed 2, generation 135, fitness 1162.0050215338495, steps 10, distance 7.113431910808349 m
# run hash 03f8eaaf19c68b35
# scored over the run's horizon then, 12 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = -4*dr5y
f0 = (* -4.0 dr5y)

# f2 = -0.25*(-0.5*((K(r11y)*K(r11y) + r11y)*(K(r11y)*K(r11y)) + (-4)*K(r11y)) + (-0.5*(K(K(r11y) + r11y) + (-4)*K(r11y)) + r11y))
f2 = (* -0.25 (+ (* -0.5 (+ (* (+ (* (K (K r11y)) (K r11y)) r11y) (* (K r11y) (K (K r11y)))) (* -4.0 (K r11y)))) (+ (* -0.5 (+ (K (+ (K r11y) r11y)) (* -4.0 (K r11y)))) r11y)))

# f4 = dr2x*r1x*r1x*(r1x*r1x) + dr2x*(K(r1x)*r1x)
f4 = (+ (* (* (* dr2x r1x) r1x) (* r1x r1x)) (* dr2x (* (K r1x) r1x)))

# f6 = K(-0.5 + (-1 + (-n5)) + (-2)) + (-2.5)
f6 = (+ (K (+ (+ (+ (K (K (+ (+ -0.5 -1.0) -1.0))) -0.5) (+ -1.0 (- (H (+ -1.0 -1.0)) n5))) -2.0)) (+ (+ (+ (K (H -2.0)) -0.5) (K (+ (K (+ -1.0 (K -2.0))) -2.0))) -2.0))

# f8 = -0.25*(-0.5*((K(r7y)*K(r7y) + r7y)*(K(r7y)*K(r7y)) + (-4)*K(r7y)) + (-0.5*(K(K(r7y) + r7y) + (-4)*K(r7y)) + r7y))
f8 = (* -0.25 (+ (* -0.5 (+ (* (+ (* (K (K r7y)) (K r7y)) r7y) (* (K r7y) (K (K r7y)))) (* -4.0 (K r7y)))) (+ (* -0.5 (+ (K (+ (K r7y) r7y)) (* -4.0 (K r7y)))) r7y)))

# f10 = (-dr2x)*(-r1x)*(-r1x)*((-r1x)*(-r1x)) + (-dr2x)*(K(-r1x)*(-r1x))
f10 = (+ (* (* (* (- 0.0 dr2x) (- 0.0 r1x)) (- 0.0 r1x)) (* (- 0.0 r1x) (- 0.0 r1x))) (* (- 0.0 dr2x) (* (K (- 0.0 r1x)) (- 0.0 r1x))))

# f12 = K(-0.5 + (-1 + (-n11)) + (-2)) + (-2.5)
f12 = (+ (K (+ (+ (+ (K (K (+ (+ -0.5 -1.0) -1.0))) -0.5) (+ -1.0 (- (H (+ -1.0 -1.0)) n11))) -2.0)) (+ (+ (+ (K (H -2.0)) -0.5) (K (+ (K (+ -1.0 (K -2.0))) -2.0))) -2.0))

# f14 = 2
f14 = 2.0

# f16 = dr12y
f16 = dr12y

# f18 = 1
f18 = (H (H -8.0))

# f20 = 1
f20 = (H (H -8.0))

# f22 = 2
f22 = 2.0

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
max_trunk_tilt = 1.0
non_foot_contact = true

[walk.steps]
min_air_time = 0.1
min_step_length = 0.05
confirm_time = 0.2

[walk.assist]
roll = 1000.0
roll_damping = 100.0
yaw = 250.0
yaw_damping = 25.0
joints = 2000.0
joints_damping = 50.0
