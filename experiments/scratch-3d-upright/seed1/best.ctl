# evobiped controller v1
# body: 3d
# best of evobiped evolve: seed 1, generation 261, fitness 365.67697586145056, steps 4, distance 2.3901543175121094 m
# run hash df954ba749eac05e
# scored over the run's horizon then, 4 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = 0.00181743
f0 = (+ (* (* (+ -0.0374217074714108 (+ (+ 0.09066504135670109 0.0017874502609504794) 0.0017874502609504794)) (+ (+ (* (* 0.46512899197316004 (+ -0.0374217074714108 0.09066504135670109)) 0.09066504135670109) 0.0017874502609504794) 0.0017874502609504794)) 0.09066504135670109) 0.0017874502609504794)

# f2 = 0.823042*(r7x - n12 - (r7x - n12 - n21) - (r7x - n12) - n12 - n12) + (-0.0398402) + (-0.0398402) + (-0.0398402)
f2 = (+ (+ (+ (* 0.8230424222379202 (- (- (- (- (- r7x n12) (- (- r7x n12) n21)) (- r7x n12)) n12) n12)) -0.039840163992428936) -0.039840163992428936) -0.039840163992428936)

# f4 = ((0.5*r7z*(0.5*r7z) + (-0.186093) + (-0.0189438))*(0.5*r7z) + (-0.186093) + (-0.0189438))*((r11z*(0.5*r7z) + (-0.186093) + 0.5*r7z)*(0.5*r7z + r11z)) + r11z + r11z
f4 = (+ (+ (* (+ (+ (* (+ (+ (* (* 0.5 r7z) (* 0.5 r7z)) -0.18609272928512582) -0.018943806652485712) (* 0.5 r7z)) -0.18609272928512582) -0.018943806652485712) (* (+ (+ (* r11z (* 0.5 r7z)) -0.18609272928512582) (* 0.5 r7z)) (+ (* 0.5 r7z) r11z))) r11z) r11z)

# f6 = 1
f6 = (H (H (H 8.0)))

# f8 = 0.823042*(r11x - n6 - (r11x - n6 - n19) - (r11x - n6) - n6 - n6) + (-0.0398402) + (-0.0398402) + (-0.0398402)
f8 = (+ (+ (+ (* 0.8230424222379202 (- (- (- (- (- r11x n6) (- (- r11x n6) n19)) (- r11x n6)) n6) n6)) -0.039840163992428936) -0.039840163992428936) -0.039840163992428936)

# f10 = ((0.5*r11z*(0.5*r11z) + (-0.186093) + (-0.0189438))*(0.5*r11z) + (-0.186093) + (-0.0189438))*((r7z*(0.5*r11z) + (-0.186093) + 0.5*r11z)*(0.5*r11z + r7z)) + r7z + r7z
f10 = (+ (+ (* (+ (+ (* (+ (+ (* (* 0.5 r11z) (* 0.5 r11z)) -0.18609272928512582) -0.018943806652485712) (* 0.5 r11z)) -0.18609272928512582) -0.018943806652485712) (* (+ (+ (* r7z (* 0.5 r11z)) -0.18609272928512582) (* 0.5 r11z)) (+ (* 0.5 r11z) r7z))) r7z) r7z)

# f12 = 1
f12 = (H (H (H 8.0)))

# f14 = K(n23)
f14 = (K (K (K (K (K (K n23))))))

# f16 = (-0.5*(-0.5*r5x)*(-0.5*r5x*r12y*(-0.5*r5x*r12y*r12y*r12y) + (-0.5*r5x*r12y*r12y + r12y*2)) + ((r12y*(r12y*(-0.5*r5x))*(r12y*2)*(-0.5*(-0.5*r5x)) + (-0.5*r5x + r12y*2))*r12y + (r12y*2 + r12y*2)))*(-0.5*r5x*r12y*r12y)
f16 = (* (+ (* (* -0.5 (* -0.5 r5x)) (+ (* (* (* -0.5 r5x) r12y) (* (* (* (* -0.5 r5x) r12y) r12y) r12y)) (+ (* (* (* -0.5 r5x) r12y) r12y) (* r12y 2.0)))) (+ (* (+ (* (* (* r12y (* r12y (* -0.5 r5x))) (* r12y 2.0)) (* -0.5 (* -0.5 r5x))) (+ (* -0.5 r5x) (* r12y 2.0))) r12y) (+ (* r12y 2.0) (* r12y 2.0)))) (* (* (* -0.5 r5x) r12y) r12y))

# f18 = dax_l + dr16x
f18 = (+ dax_l dr16x)

# f20 = -dax_r + dr14x
f20 = (+ (- 0.0 dax_r) dr14x)

# f22 = K(n15)
f22 = (K (K (K (K (K (K n15))))))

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
