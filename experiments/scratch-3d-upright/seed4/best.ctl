# evobiped controller v1
# body: 3d
# best of evobiped evolve: seed 4, generation 283, fitness 239.9804222587654, steps 3, distance 0.43678283337192825 m
# run hash 996a9ac4edb41d22
# scored over the run's horizon then, 4 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = 0.685743*((dgz - n1)*0.0064607*3.72848*(0.0113217*dr2z)) + 0.121287
f0 = (+ (* 0.685743365362277 (* (* (* (- dgz n1) (* (K 0.06030856211431729) 0.1071274476241308)) 3.7284752757223023) (* (K (* (+ (* (* dr2z (K ay_r)) (K (* dr2z 0.0))) 0.10568475179799175) 0.1071274476241308)) dr2z))) 0.12128721430219515)

# f2 = 3.4219*((-17.5497 + (-18.5423 + (4*(-1*n11) + 2.48723) + (-0.777454)) + (-1.01359)*n11 + (-7.77745))*n11)
f2 = (* 3.421899484370206 (* (+ (+ (+ (- (+ (- (- 17.558358770068168 14.219036070733093) 10.76482695234867) (+ (* 0.9416005226024808 (* 0.3674122463861537 0.3392472045602387)) (* 9.602652311888532 0.2590146828482761))) 12.728802606968472) (+ (+ (- (- 3.985555437018108 11.763003006767304) 10.76482695234867) (+ (* 4.0 (* -1.0 n11)) (* 9.602652311888532 0.2590146828482761))) (* 4.156567210300631 -0.18704236110353617))) (* -1.0135890164160393 n11)) (- 3.985555437018108 11.763003006767304)) n11))

# f4 = 2.63961*day_r + day_r + day_r + day_r
f4 = (+ (+ (+ (* 2.6396108556162257 day_r) day_r) day_r) day_r)

# f6 = 0.812576*(-r2y)
f6 = (+ (* 0.8125756899995173 (- (* (* (- (- (* (* r2y r2y) 0.0) r2y) r2y) 0.0) r2y) r2y)) 0.0)

# f8 = 3.4219*((-17.5497 + (-18.5423 + (4*(-1*n5) + 2.48723) + (-0.777454)) + (-1.01359)*n5 + (-7.77745))*n5)
f8 = (* 3.421899484370206 (* (+ (+ (+ (- (+ (- (- 17.558358770068168 14.219036070733093) 10.76482695234867) (+ (* 0.9416005226024808 (* 0.3674122463861537 0.3392472045602387)) (* 9.602652311888532 0.2590146828482761))) 12.728802606968472) (+ (+ (- (- 3.985555437018108 11.763003006767304) 10.76482695234867) (+ (* 4.0 (* -1.0 n5)) (* 9.602652311888532 0.2590146828482761))) (* 4.156567210300631 -0.18704236110353617))) (* -1.0135890164160393 n5)) (- 3.985555437018108 11.763003006767304)) n5))

# f10 = 2.63961*day_l + day_l + day_l + day_l
f10 = (+ (+ (+ (* 2.6396108556162257 day_l) day_l) day_l) day_l)

# f12 = 0.812576*(-r2y)
f12 = (+ (* 0.8125756899995173 (- (* (* (- (- (* (* r2y r2y) 0.0) r2y) r2y) 0.0) r2y) r2y)) 0.0)

# f14 = n8
f14 = (+ n8 0.0)

# f16 = dr2x + (dr2x + dr2x) + (dr1z + dr2x + 0.5*(dr2x + (dr1z + dr2x)))
f16 = (+ (* 1.0 (+ (+ dr2x (+ dr2x dr2x)) (+ (+ dr1z dr2x) (* 0.5 (+ dr2x (+ dr1z dr2x)))))) 0.0)

# f18 = dr5y - dax_r - n18*dr1x + dr16x - n18 + (n18*dr1x + (dr5y - dax_r - n18*dr1x + dr16x - n18)) - n18*dr1x
f18 = (+ (* 1.0 (- (+ (+ (- (+ (- (- dr5y dax_r) (* n18 dr1x)) dr16x) n18) (+ (* n18 dr1x) (- (+ (- (- dr5y dax_r) (* n18 dr1x)) dr16x) n18))) 0.0) (* n18 dr1x))) 0.0)

# f20 = dr5y - (-dax_l) - n20*(-dr1x) + dr14x - n20 + (n20*(-dr1x) + (dr5y - (-dax_l) - n20*(-dr1x) + dr14x - n20)) - n20*(-dr1x)
f20 = (+ (* 1.0 (- (+ (+ (- (+ (- (- dr5y (- 0.0 dax_l)) (* n20 (- 0.0 dr1x))) dr14x) n20) (+ (* n20 (- 0.0 dr1x)) (- (+ (- (- dr5y (- 0.0 dax_l)) (* n20 (- 0.0 dr1x))) dr14x) n20))) 0.0) (* n20 (- 0.0 dr1x)))) 0.0)

# f22 = n2
f22 = (+ n2 0.0)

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
