# evobiped controller v1
# body: planar
# best of evobiped evolve: seed 8, generation 192, fitness 584.2816649320547, steps 6, distance 3.5258734710988215 m
# run hash 804368f566ab58fe
# scored over the run's horizon then, 4 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = 42.2681*(-9.85446 - K(-0.424124*(-0.488872*(r16y + (-0.184361)) + (H(r16y) + (-0.0360436) + 1) - K(r16y + day_r - r16y - H(1.38647 - r16y))))) + 0.0147053
f0 = (+ (* 42.26809460514972 (- (* -9.854455842742668 (K (H (H (H r16y))))) (K (* -0.4241236556336918 (- (+ (* -0.4888722663389774 (+ r16y -0.184360847208819)) (+ (+ (H r16y) (- 0.2575170953533246 0.2935606737991329)) (H (K r16y)))) (K (- (- (+ r16y day_r) r16y) (H (- 1.3864716733567377 r16y))))))))) 0.014705341598829066)

# f2 = 1.09338*(ay_l*ay_l - ay_l + 0.0883039) + (-0.00371176)
f2 = (+ (* 1.0933797861501517 (+ (- (* ay_l ay_l) ay_l) 0.08830388377247371)) -0.0037117614936320875)

# f4 = n17 - K(n18) - (n8 - (0.738804*(-0.0239485*(K(r1y)*(n23*n13)) + 0.777057) + (-0.334856) - 1))
f4 = (- (- n17 (K n18)) (- n8 (- (+ (* 0.73880433039038 (+ (* -0.023948486724909568 (* (K r1y) (* n23 n13))) 0.7770567142344328)) -0.33485595362149184) (H (K (H (* (K n8) (- -1.393568924572072 n23))))))))

# f6 = 1.57807*(r2y + n5) + 0.0892972
f6 = (+ (* 1.5780654323941716 (+ r2y n5)) 0.08929724251262851)

# f8 = 1.09338*(ay_r*ay_r - ay_r + 0.0883039) + (-0.00371176)
f8 = (+ (* 1.0933797861501517 (+ (- (* ay_r ay_r) ay_r) 0.08830388377247371)) -0.0037117614936320875)

# f10 = n16 - K(n20) - (n2 - (0.738804*(-0.0239485*(K(r1y)*(n15*n7)) + 0.777057) + (-0.334856) - 1))
f10 = (- (- n16 (K n20)) (- n2 (- (+ (* 0.73880433039038 (+ (* -0.023948486724909568 (* (K r1y) (* n15 n7))) 0.7770567142344328)) -0.33485595362149184) (H (K (H (* (K n2) (- -1.393568924572072 n15))))))))

# f12 = 1.57807*(r2y + n11) + 0.0892972
f12 = (+ (* 1.5780654323941716 (+ r2y n11)) 0.08929724251262851)

# f14 = -1.29459*((n10 - r12y)*(r12y + r12y) + (K(r12y) - K(r12y + r12y - r12y))) + r12y + 0.352829
f14 = (+ (+ (* -1.2945858342069625 (+ (* (* (- n10 r12y) (+ r12y r12y)) (H (* (* -0.008186930596866288 (K r12y)) (- r12y r12y)))) (- (K r12y) (K (- (+ r12y r12y) r12y))))) r12y) 0.35282855664698554)

# f16 = 0.916565*H(n16)
f16 = (+ (* 0.9165648862341718 (H n16)) 0.0)

# f18 = H(8*(((dr9y + dr9y)*H(dr9y) - K(dr14y))*K(H(dr9y) - K(dr9y)) - 1))
f18 = (+ (+ (H (* 8.0 (- (* (- (* (+ dr9y dr9y) (H dr9y)) (K (+ 0.0 dr14y))) (K (- (H dr9y) (K dr9y)))) (H (K (H (K dr9y))))))) 0.0) 0.0)

# f20 = H(8*(((dr13y + dr13y)*H(dr13y) - K(dr16y))*K(H(dr13y) - K(dr13y)) - 1))
f20 = (+ (+ (H (* 8.0 (- (* (- (* (+ dr13y dr13y) (H dr13y)) (K (+ 0.0 dr16y))) (K (- (H dr13y) (K dr13y)))) (H (K (H (K dr13y))))))) 0.0) 0.0)

# f22 = -1.29459*((n4 - r8y)*(r8y + r8y) + (K(r8y) - K(r8y + r8y - r8y))) + r8y + 0.352829
f22 = (+ (+ (* -1.2945858342069625 (+ (* (* (- n4 r8y) (+ r8y r8y)) (H (* (* -0.008186930596866288 (K r8y)) (- r8y r8y)))) (- (K r8y) (K (- (+ r8y r8y) r8y))))) r8y) 0.35282855664698554)

[initial]
angles = [["hip_r_flex", 0.2], ["knee_r_flex", 0.05], ["hip_l_flex", -0.15], ["knee_l_flex", 0.1]]
flat_feet = true
forward_speed = 1.5
lateral_speed = 0.0

[walk]
dt = 0.0005
seconds = 4.0
stop_after_steps = 0

[walk.assist]
roll = 0.0
roll_damping = 0.0
yaw = 0.0
yaw_damping = 0.0

[walk.fall]
max_trunk_tilt = 1.0
min_pelvis_height = 0.65
non_foot_contact = true

[walk.fitness]
distance = 10.0
energy = 0.0
steps = 100.0
time = 0.0

[walk.objective]
distance = 10.0
energy = 0.0
kind = "forward"
min_progress = 0.3
speed = 100.0
speed_max = 1.4
speed_min = 0.8
speed_over = 250.0
step = 100.0
survival = 0.0
time = 10.0

[walk.steps]
confirm_time = 0.2
min_air_time = 0.1
min_step_length = 0.05
