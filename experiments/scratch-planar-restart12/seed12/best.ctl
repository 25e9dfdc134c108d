# evobiped controller v1
# body: planar
# best of evobiped evolve: seed 12, generation 93, fitness 838.6591809135713, steps 9, distance 2.46974917604893 m
# run hash 4c4f2de30b36c5fa
# scored over the run's horizon then, 4 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = 2*(H(dr16y*2)*K(2*((n4 - K(gz))*K(K(gz)*2)) + H(dr14y)))
f0 = (+ (* 2.0 (* (K (K (H (* dr16y 2.0)))) (K (+ (* 2.0 (* (- n4 (K gz)) (K (* (K gz) 2.0)))) (H dr14y))))) 0.0)

# f2 = -1*dr12y - H(ay_r + n4*dr15y) - (H(K(dr17y) - 1) + (H(K(dr17y) - (-1*dr12y + 0.143331)*H(-1*dr12y)) - 1))
f2 = (- (- (* -1.0 dr12y) (H (+ ay_r (* n4 dr15y)))) (+ (H (- (K dr17y) (H (K dr17y)))) (- (H (- (K dr17y) (* (+ (+ (* -1.0 dr12y) 0.0) 0.14333081344731272) (H (+ 0.0 (* -1.0 dr12y)))))) (H (+ (* 0.0 (K (* -1.0 dr12y))) 0.0)))))

# f4 = K(K(n5 - K(day_r))*(r2y*(r8y - r13y + (K(n11 + r7y - (r12y - r13y)) + n5*(r2y*(r2y*n5))*(n5 + dr9y)))) - r7y*0.0168653)
f4 = (K (- (* (K (- n5 (K day_r))) (* r2y (+ (- r8y r13y) (+ (K (- (+ n11 r7y) (- r12y r13y))) (* (* n5 (* r2y (* r2y n5))) (+ n5 dr9y)))))) (* r7y 0.016865251999955255)))

# f6 = 0
f6 = (+ (* (* (H 0.10234615929035065) (* r9y (K (* 2.0 0.0)))) (* (* 2.0 (* (* (* (K (K r5y)) 0.0) (* r9y (+ (K r5y) 0.10234615929035065))) (+ r5y 0.10234615929035065))) (* r5y (* (K (* 0.0 (H 0.10234615929035065))) 0.0)))) 0.0)

# f8 = -1*dr8y - H(ay_l + n10*dr17y) - (H(K(dr15y) - 1) + (H(K(dr15y) - (-1*dr8y + 0.143331)*H(-1*dr8y)) - 1))
f8 = (- (- (* -1.0 dr8y) (H (+ ay_l (* n10 dr17y)))) (+ (H (- (K dr15y) (H (K dr15y)))) (- (H (- (K dr15y) (* (+ (+ (* -1.0 dr8y) 0.0) 0.14333081344731272) (H (+ 0.0 (* -1.0 dr8y)))))) (H (+ (* 0.0 (K (* -1.0 dr8y))) 0.0)))))

# f10 = K(K(n11 - K(day_l))*(r2y*(r12y - r9y + (K(n5 + r11y - (r8y - r9y)) + n11*(r2y*(r2y*n11))*(n11 + dr13y)))) - r11y*0.0168653)
f10 = (K (- (* (K (- n11 (K day_l))) (* r2y (+ (- r12y r9y) (+ (K (- (+ n5 r11y) (- r8y r9y))) (* (* n11 (* r2y (* r2y n11))) (+ n11 dr13y)))))) (* r11y 0.016865251999955255)))

# f12 = 0
f12 = (+ (* (* (H 0.10234615929035065) (* r13y (K (* 2.0 0.0)))) (* (* 2.0 (* (* (* (K (K r5y)) 0.0) (* r13y (+ (K r5y) 0.10234615929035065))) (+ r5y 0.10234615929035065))) (* r5y (* (K (* 0.0 (H 0.10234615929035065))) 0.0)))) 0.0)

# f14 = 2*(2 + n18)
f14 = (+ (* 2.0 (+ 2.0 n18)) 0.0)

# f16 = 2*((2*n8 + n23)*n23)
f16 = (+ (* 2.0 (* (+ (* 2.0 n8) n23) n23)) 0.0)

# f18 = (r7y + (-0.736445))*(n21*(H(n7)*(K(r2y) + (-0.901011)))*(K(r2y) + (-0.901011))*(n21 + (-0.901011)))*(n21*(K(r2y) + (-0.901011)))*((K(r2y) + (-0.901011))*(r7y + (-0.736445)) + r7y*(0.5*(dr11y + n21)))
f18 = (* (* (* (+ r7y -0.7364446240274214) (* (* (* n21 (* (H n7) (+ (K r2y) -0.901010893295582))) (+ (K r2y) -0.901010893295582)) (+ n21 -0.901010893295582))) (* n21 (* (H (K r2y)) (+ (K r2y) -0.901010893295582)))) (+ (* (+ (K r2y) -0.901010893295582) (+ r7y -0.7364446240274214)) (* (+ r7y 0.0) (* 0.5 (+ dr11y n21)))))

# f20 = (r11y + (-0.736445))*(n19*(H(n13)*(K(r2y) + (-0.901011)))*(K(r2y) + (-0.901011))*(n19 + (-0.901011)))*(n19*(K(r2y) + (-0.901011)))*((K(r2y) + (-0.901011))*(r11y + (-0.736445)) + r11y*(0.5*(dr7y + n19)))
f20 = (* (* (* (+ r11y -0.7364446240274214) (* (* (* n19 (* (H n13) (+ (K r2y) -0.901010893295582))) (+ (K r2y) -0.901010893295582)) (+ n19 -0.901010893295582))) (* n19 (* (H (K r2y)) (+ (K r2y) -0.901010893295582)))) (+ (* (+ (K r2y) -0.901010893295582) (+ r11y -0.7364446240274214)) (* (+ r11y 0.0) (* 0.5 (+ dr7y n19)))))

# f22 = 2*(2 + n20)
f22 = (+ (* 2.0 (+ 2.0 n20)) 0.0)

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
