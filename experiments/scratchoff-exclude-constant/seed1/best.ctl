# evobiped controller v1
# body: planar
# best of evobiped evolve: seed 1, generation 132, fitness 475.91713673615624, steps 5, distance 2.4905419211132824 m
# run hash b6456f7b43b13df7
# scored over the run's horizon then, 4 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = dr16y + (dr16y + n15 + n15 + (dr16y + n15 + n15 + (dr16y + n15))) + n15 + (n15 + (dr16y + n15)) + (dr16y + n15)
f0 = (+ (+ (+ (+ dr16y (+ (+ (+ dr16y n15) n15) (+ (+ (+ dr16y n15) n15) (+ dr16y n15)))) n15) (+ n15 (+ dr16y n15))) (+ dr16y n15))

# f2 = (dr12y - r7x)*((dr12y - r7x)*((dr12y - r7x)*n19)) - (dr12y - r7x)
f2 = (- (* (- dr12y r7x) (* (- dr12y r7x) (* (- dr12y r7x) n19))) (- dr12y r7x))

# f4 = 0
f4 = 0.0

# f6 = r1y + n15 + 0.314683*n15 + (r1y + (r1y + n15)) + r1y*ax_r + (n15 + (0.314683*n15 + (n15 + n15))*ax_r) + n15
f6 = (+ (+ (+ (+ (+ (+ r1y n15) (* 0.31468262825816784 n15)) (+ r1y (+ r1y n15))) (* r1y ax_r)) (+ n15 (* (+ (* 0.31468262825816784 n15) (+ n15 n15)) ax_r))) n15)

# f8 = (dr8y - r11x)*((dr8y - r11x)*((dr8y - r11x)*n21)) - (dr8y - r11x)
f8 = (- (* (- dr8y r11x) (* (- dr8y r11x) (* (- dr8y r11x) n21))) (- dr8y r11x))

# f10 = 0
f10 = 0.0

# f12 = r1y + n23 + 0.314683*n23 + (r1y + (r1y + n23)) + r1y*(-ax_l) + (n23 + (0.314683*n23 + (n23 + n23))*(-ax_l)) + n23
f12 = (+ (+ (+ (+ (+ (+ r1y n23) (* 0.31468262825816784 n23)) (+ r1y (+ r1y n23))) (* r1y (- 0.0 ax_l))) (+ n23 (* (+ (* 0.31468262825816784 n23) (+ n23 n23)) (- 0.0 ax_l)))) n23)

# f14 = dr14x*dr14x
f14 = (* dr14x dr14x)

# f16 = -8*dr9z*dr9z
f16 = (* (* -8.0 dr9z) dr9z)

# f18 = K(dgx) + (K(dgx) + dgx) + K(dgx)
f18 = (+ (+ (K (K (K dgx))) (+ (K dgx) dgx)) (K (K (K (K dgx)))))

# f20 = K(dgx) + (K(dgx) + dgx) + K(dgx)
f20 = (+ (+ (K (K (K dgx))) (+ (K dgx) dgx)) (K (K (K (K dgx)))))

# f22 = dr16x*dr16x
f22 = (* dr16x dr16x)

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
