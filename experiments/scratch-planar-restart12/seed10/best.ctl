# evobiped controller v1
# body: planar
# best of evobiped evolve: seed 10, generation 86, fitness 714.5027604185816, steps 6, distance 5.104712137233775 m
# run hash 5fef68cb454fe0f4
# scored over the run's horizon then, 8 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = 0
f0 = (* (* (K (K (K -0.8228590363324042))) (- dr5y n9)) (K (+ (K -0.8228590363324042) 0.0)))

# f2 = 1 - (H(r11y) + (H(r11y) + r11y))*K(r5y)*H(r11y) - H(r11y)
f2 = (- (- (H (H (* (- (H r11y) (K r5y)) r16y))) (* (* (+ (H r11y) (+ (H r11y) r11y)) (K (K r5y))) (K (H r11y)))) (H r11y))

# f4 = 0
f4 = (K 0.0)

# f6 = 4*((n18 + (H(n18*gz) - (-0.5)*r7y))*(dr9y - (n3 - n2)*(n3 - K(-0.891286*s_l))))
f6 = (+ (* 4.0 (* (+ n18 (+ (- (K (H (* n18 gz))) (+ (* -0.5 r7y) 0.0)) 0.0)) (- dr9y (* (- n3 n2) (- n3 (+ (+ (K (* -0.8912856661637794 s_l)) 0.0) 0.0)))))) 0.0)

# f8 = 1 - (H(r7y) + (H(r7y) + r7y))*K(r5y)*H(r7y) - H(r7y)
f8 = (- (- (H (H (* (- (H r7y) (K r5y)) r14y))) (* (* (+ (H r7y) (+ (H r7y) r7y)) (K (K r5y))) (K (H r7y)))) (H r7y))

# f10 = 0
f10 = (K 0.0)

# f12 = 4*((n20 + (H(n20*gz) - (-0.5)*r11y))*(dr13y - (n9 - n8)*(n9 - K(-0.891286*s_r))))
f12 = (+ (* 4.0 (* (+ n20 (+ (- (K (H (* n20 gz))) (+ (* -0.5 r11y) 0.0)) 0.0)) (- dr13y (* (- n9 n8) (- n9 (+ (+ (K (* -0.8912856661637794 s_r)) 0.0) 0.0)))))) 0.0)

# f14 = dgz
f14 = dgz

# f16 = 1
f16 = (H (H (+ n11 n11)))

# f18 = gx*(gx*(gx*(s_r + gx))*H(s_r + gx))
f18 = (* gx (* (* gx (* gx (+ s_r gx))) (H (+ s_r gx))))

# f20 = gx*(gx*(gx*(s_l + gx))*H(s_l + gx))
f20 = (* gx (* (* gx (* gx (+ s_l gx))) (H (+ s_l gx))))

# f22 = dgz
f22 = dgz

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
