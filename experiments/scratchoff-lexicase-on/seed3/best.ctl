# evobiped controller v1
# body: planar
# best of evobiped evolve: seed 3, generation 40, fitness 395.7218109306348, steps 4, distance 1.0525246686537706 m
# run hash 31e660cb8015e024
# scored over the run's horizon then, 4 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = r11y*(r11y*r13y + 0.13264) + 0.13264
f0 = (+ (* r11y (+ (* r11y r13y) 0.13263969133501574)) 0.13263969133501574)

# f2 = s_l + (-1)*s_r
f2 = (+ s_l (+ (+ (* -1.0 s_r) 0.0) 0.0))

# f4 = 0.995871*(0.995871*(dr5y + (-0.187934))) + (-0.187934)
f4 = (+ (* 0.9958706883355635 (* 0.9958706883355635 (+ dr5y -0.18793397446775115))) -0.18793397446775115)

# f6 = -1.44726*(H(gx) - dr15y) + (-1.44726*(H(gx) - dr15y) + 0.0594353 - K(dr12y)) - K(dr12y) - dr15y - (K(dr12y) - K(H(gx) - dr15y))
f6 = (- (- (- (+ (* -1.4472585673711302 (- (H gx) dr15y)) (- (+ (* -1.4472585673711302 (- (H gx) dr15y)) 0.05943528050292796) (K dr12y))) (K dr12y)) dr15y) (- (K dr12y) (K (- (H gx) dr15y))))

# f8 = s_r + (-1)*s_l
f8 = (+ s_r (+ (+ (* -1.0 s_l) 0.0) 0.0))

# f10 = 0.995871*(0.995871*(dr5y + (-0.187934))) + (-0.187934)
f10 = (+ (* 0.9958706883355635 (* 0.9958706883355635 (+ dr5y -0.18793397446775115))) -0.18793397446775115)

# f12 = -1.44726*(H(gx) - dr17y) + (-1.44726*(H(gx) - dr17y) + 0.0594353 - K(dr8y)) - K(dr8y) - dr17y - (K(dr8y) - K(H(gx) - dr17y))
f12 = (- (- (- (+ (* -1.4472585673711302 (- (H gx) dr17y)) (- (+ (* -1.4472585673711302 (- (H gx) dr17y)) 0.05943528050292796) (K dr8y))) (K dr8y)) dr17y) (- (K dr8y) (K (- (H gx) dr17y))))

# f14 = -1*(dr12y - s_l)
f14 = (* -1.0 (- dr12y s_l))

# f16 = -1.74422
f16 = -1.7442203260900686

# f18 = 0
f18 = 0.0

# f20 = 0
f20 = 0.0

# f22 = -1*(dr8y - s_r)
f22 = (* -1.0 (- dr8y s_r))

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
