# evobiped controller v1
# body: 3d
# best of evobiped evolve: seed 1, generation 236, fitness 252.50443047536243, steps 3, distance 1.0029565046695423 m
# run hash 2d2333527ab58aec
# scored over the run's horizon then, 4 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = 4*((n4 + s_r)*H(dr16x)*H(dr16x))
f0 = (+ (* 4.0 (* (* (+ n4 s_r) (H dr16x)) (H dr16x))) 0.0)

# f2 = -2.80479*K(1 - ay_r*n16) + (-0.264797)
f2 = (+ (* -2.804789318029891 (K (- (H (K dr5x)) (* ay_r n16)))) -0.26479667842984667)

# f4 = 5.95714*(ax_r + dr14z + (-0.150074)) + (-0.511464)
f4 = (+ (* 5.957144498114422 (+ (* (+ ax_r dr14z) (H (K (* (+ (+ ax_l n15) (H ax_r)) (- (- r1z daz_r) (* ax_l n23)))))) -0.15007391892514996)) -0.5114643046384713)

# f6 = -16.2995*(-3.33455*K(n23)) + (-0.489427)
f6 = (+ (* -16.299462181664733 (* -3.3345515427442622 (K n23))) -0.4894270966657887)

# f8 = -2.80479*K(1 - ay_l*n17) + (-0.264797)
f8 = (+ (* -2.804789318029891 (K (- (H (K (- 0.0 dr5x))) (* ay_l n17)))) -0.26479667842984667)

# f10 = 5.95714*(-ax_l + dr16z + (-0.150074)) + (-0.511464)
f10 = (+ (* 5.957144498114422 (+ (* (+ (- 0.0 ax_l) dr16z) (H (K (* (+ (+ (- 0.0 ax_r) n23) (H (- 0.0 ax_l))) (- (- (- 0.0 r1z) (- 0.0 daz_l)) (* (- 0.0 ax_r) n15)))))) -0.15007391892514996)) -0.5114643046384713)

# f12 = -16.2995*(-3.33455*K(n15)) + (-0.489427)
f12 = (+ (* -16.299462181664733 (* -3.3345515427442622 (K n15))) -0.4894270966657887)

# f14 = -6.31331*(n0 - H(ay_l) + (n0 - n7*(K(ax_l)*n7))*(n0 - K(ax_l)*n7)) + 0.383464
f14 = (+ (* -6.313314088344963 (+ (- n0 (H ay_l)) (* (- n0 (* n7 (* (K ax_l) n7))) (- n0 (* (K ax_l) n7))))) 0.38346368837433126)

# f16 = -0.526991*r1x
f16 = (* -0.5269909490407576 r1x)

# f18 = -16*((K((dr15y - r1y)*(r7x + dr1x)) - (1.46421*H(K(gy)*(n15 - dr1y)) + 0.253039))*H(K(gy)*(H(K(gy)*(n15 - dr1y)) + r16y - (gy + n15))))
f18 = (* -16.0 (* (- (K (* (- dr15y r1y) (+ r7x dr1x))) (+ (* 1.464207550896759 (H (* (K gy) (- n15 dr1y)))) 0.25303941548466674)) (+ (H (* (K gy) (- (+ (H (* (K gy) (- n15 dr1y))) r16y) (+ gy n15)))) 0.0)))

# f20 = -16*((K((dr17y - r1y)*(r11x + (-dr1x))) - (1.46421*H(K(-gy)*(n23 - dr1y)) + 0.253039))*H(K(-gy)*(H(K(-gy)*(n23 - dr1y)) + r14y - (-gy + n23))))
f20 = (* -16.0 (* (- (K (* (- dr17y r1y) (+ r11x (- 0.0 dr1x)))) (+ (* 1.464207550896759 (H (* (K (- 0.0 gy)) (- n23 dr1y)))) 0.25303941548466674)) (+ (H (* (K (- 0.0 gy)) (- (+ (H (* (K (- 0.0 gy)) (- n23 dr1y))) r14y) (+ (- 0.0 gy) n23)))) 0.0)))

# f22 = -6.31331*(n0 - H(ay_r) + (n0 - n13*(K(-ax_r)*n13))*(n0 - K(-ax_r)*n13)) + 0.383464
f22 = (+ (* -6.313314088344963 (+ (- n0 (H ay_r)) (* (- n0 (* n13 (* (K (- 0.0 ax_r)) n13))) (- n0 (* (K (- 0.0 ax_r)) n13))))) 0.38346368837433126)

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
