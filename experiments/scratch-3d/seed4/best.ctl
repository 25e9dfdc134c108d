# evobiped controller v1
# body: 3d
# best of evobiped evolve: seed 4, generation 221, fitness 231.59427140697983, steps 2, distance 1.4644271406981157 m
# run hash 1842802bd70208f5
# scored over the run's horizon then, 4 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = H(r11y)*r11y*(H(r11y)*(r11y*r11y*r11y*r11y*(r11y*H(r11y))))*(H(r11y)*r11y)
f0 = (* (* (* (H r11y) r11y) (* (H r11y) (* (* (* (* r11y r11y) r11y) r11y) (* r11y (H r11y))))) (* (H r11y) r11y))

# f2 = H(n12 + K(n11) + (K(n11) + n12 + (r16z + n12 + K(r16z)) + K(n11))) + K(r16z) + K(r16z) - K(n11)
f2 = (- (+ (+ (H (+ (+ n12 (K n11)) (+ (+ (+ (K n11) n12) (+ (+ r16z n12) (K r16z))) (K n11)))) (K r16z)) (K r16z)) (K n11))

# f4 = -0.0642653 - n11 - n11 - n11 - n11 - n11 + (-0.0642653 - n11 + (dgz - (dgz - n11) + (-0.0642653 - n11 - n11) - n11 - n11 + (-0.0642653 - n11 - n11)))
f4 = (+ (- (- (- (- (- -0.06426531727312276 n11) n11) n11) n11) n11) (+ (- -0.06426531727312276 n11) (+ (- (- (+ (- dgz (- dgz n11)) (- (- -0.06426531727312276 n11) n11)) n11) n11) (- (+ (- n11 n11) (- -0.06426531727312276 n11)) n11))))

# f6 = (n11*(dr1x + (-0.302033))*n21*n21 + (dr9y*n21 + (dr1x + (-0.302033) + K(dgx)*(n11*dgx*n21 + dr1x))))*n18
f6 = (+ (* (+ (* (* (* n11 (+ dr1x -0.302033450544221)) n21) n21) (+ (* dr9y n21) (+ (+ dr1x -0.302033450544221) (+ (* (K dgx) (+ (* (* n11 dgx) n21) dr1x)) 0.0)))) n18) (+ (* (+ -0.302033450544221 0.0) (* (+ (+ dr1x -0.302033450544221) (+ (* (K dgx) (+ (* (* n11 dgx) n21) dr1x)) 0.0)) (* (K -2.06297949641432) (* (K dgx) (+ (* (+ (K -2.06297949641432) 0.0) (* dr9y n21)) 0.0))))) 0.0))

# f8 = H(n6 + K(n5) + (K(n5) + n6 + (r14z + n6 + K(r14z)) + K(n5))) + K(r14z) + K(r14z) - K(n5)
f8 = (- (+ (+ (H (+ (+ n6 (K n5)) (+ (+ (+ (K n5) n6) (+ (+ r14z n6) (K r14z))) (K n5)))) (K r14z)) (K r14z)) (K n5))

# f10 = -0.0642653 - n5 - n5 - n5 - n5 - n5 + (-0.0642653 - n5 + (dgz - (dgz - n5) + (-0.0642653 - n5 - n5) - n5 - n5 + (-0.0642653 - n5 - n5)))
f10 = (+ (- (- (- (- (- -0.06426531727312276 n5) n5) n5) n5) n5) (+ (- -0.06426531727312276 n5) (+ (- (- (+ (- dgz (- dgz n5)) (- (- -0.06426531727312276 n5) n5)) n5) n5) (- (+ (- n5 n5) (- -0.06426531727312276 n5)) n5))))

# f12 = (n5*(-dr1x + (-0.302033))*n19*n19 + (dr13y*n19 + (-dr1x + (-0.302033) + K(dgx)*(n5*dgx*n19 + (-dr1x)))))*n20
f12 = (+ (* (+ (* (* (* n5 (+ (- 0.0 dr1x) -0.302033450544221)) n19) n19) (+ (* dr13y n19) (+ (+ (- 0.0 dr1x) -0.302033450544221) (+ (* (K dgx) (+ (* (* n5 dgx) n19) (- 0.0 dr1x))) 0.0)))) n20) (+ (* (+ -0.302033450544221 0.0) (* (+ (+ (- 0.0 dr1x) -0.302033450544221) (+ (* (K dgx) (+ (* (* n5 dgx) n19) (- 0.0 dr1x))) 0.0)) (* (K -2.06297949641432) (* (K dgx) (+ (* (+ (K -2.06297949641432) 0.0) (* dr13y n19)) 0.0))))) 0.0))

# f14 = dr16y + dr16y
f14 = (+ dr16y dr16y)

# f16 = 0
f16 = (* 2.0 (K 0.0))

# f18 = r1y - (r1y - 0.0935552)*(r1y - (-0.152934))*((r1y - (r1y - (-0.305868))*(r1y - 0.00875258))*0.5)
f18 = (- r1y (* (* (- r1y (* -0.3058679601914636 -0.3058679601914636)) (- r1y (* 0.5 -0.3058679601914636))) (* (- r1y (* (- r1y -0.3058679601914636) (- r1y (* (* -0.3058679601914636 -0.3058679601914636) (* -0.3058679601914636 -0.3058679601914636))))) 0.5)))

# f20 = r1y - (r1y - 0.0935552)*(r1y - (-0.152934))*((r1y - (r1y - (-0.305868))*(r1y - 0.00875258))*0.5)
f20 = (- r1y (* (* (- r1y (* -0.3058679601914636 -0.3058679601914636)) (- r1y (* 0.5 -0.3058679601914636))) (* (- r1y (* (- r1y -0.3058679601914636) (- r1y (* (* -0.3058679601914636 -0.3058679601914636) (* -0.3058679601914636 -0.3058679601914636))))) 0.5)))

# f22 = dr14y + dr14y
f22 = (+ dr14y dr14y)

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
