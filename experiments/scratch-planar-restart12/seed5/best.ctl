# evobiped controller v1
# body: planar
# best of evobiped evolve: seed 5, generation 81, fitness 643.8753000651478, steps 6, distance 2.105015323308244 m
# run hash 4b657e0d7cffe8fb
# scored over the run's horizon then, 4 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = K(-2.64625*H((-1.18755*(r1y + n9) + (-0.215214))*K(r11y) - K(-1.78666*H(r1y + n9))))
f0 = (K (* -2.6462518182166646 (K (H (- (* (+ (* -1.1875538504616003 (+ r1y n9)) -0.21521440853823104) (K r11y)) (K (K (* -1.786660282241664 (H (+ r1y n9))))))))))

# f2 = H(0.649195*(r13y*H(H(r2y) + ay_r) + 0.335031) - (-0.688184 + n14)) - K(n5)
f2 = (- (H (- (* 0.6491945816393496 (+ (* r13y (H (+ (H r2y) ay_r))) 0.33503119217300487)) (+ -0.6881839053330288 n14))) (K n5))

# f4 = 0.696584*(-1.232*(dr12y*((0.259556 - dr12y + (dr8y + dr12y) + n22)*(n16 + dr8y)))) + (-0.187847)
f4 = (+ (* 0.6965841214494648 (* -1.2320042951795753 (* dr12y (* (+ (+ (- 0.2595558995170798 dr12y) (+ dr8y dr12y)) n22) (+ n16 dr8y))))) -0.18784701132065426)

# f6 = 0.768289*(r15y - n6 - 1.19068) + 0.0312995
f6 = (+ (* 0.7682893706827936 (- (- r15y n6) 1.1906771106156757)) 0.03129950524826358)

# f8 = H(0.649195*(r9y*H(H(r2y) + ay_l) + 0.335031) - (-0.688184 + n22)) - K(n11)
f8 = (- (H (- (* 0.6491945816393496 (+ (* r9y (H (+ (H r2y) ay_l))) 0.33503119217300487)) (+ -0.6881839053330288 n22))) (K n11))

# f10 = 0.696584*(-1.232*(dr8y*((0.259556 - dr8y + (dr12y + dr8y) + n14)*(n17 + dr12y)))) + (-0.187847)
f10 = (+ (* 0.6965841214494648 (* -1.2320042951795753 (* dr8y (* (+ (+ (- 0.2595558995170798 dr8y) (+ dr12y dr8y)) n14) (+ n17 dr12y))))) -0.18784701132065426)

# f12 = 0.768289*(r17y - n12 - 1.19068) + 0.0312995
f12 = (+ (* 0.7682893706827936 (- (- r17y n12) 1.1906771106156757)) 0.03129950524826358)

# f14 = 1.7196*(H(gz*(0.933463 - (-0.304153*n4 + 0.244691)))*n4 + (-0.00967368)) + (-0.28809)
f14 = (+ (* 1.71960436947866 (+ (* (H (* gz (- 0.9334627683523029 (+ (* -0.30415268522222555 n4) 0.24469134239707413)))) n4) -0.009673679337307978)) -0.28809033159995356)

# f16 = -0.505778
f16 = (+ (* 0.521118686711872 (* -0.7328182209825707 (+ 1.1005909560581753 0.22383340265506418))) 0.0)

# f18 = n18 - (1 + K(n17))
f18 = (+ (* 1.0 (- n18 (+ (H (H (K n17))) (K n17)))) 0.0)

# f20 = n20 - (1 + K(n16))
f20 = (+ (* 1.0 (- n20 (+ (H (H (K n16))) (K n16)))) 0.0)

# f22 = 1.7196*(H(gz*(0.933463 - (-0.304153*n10 + 0.244691)))*n10 + (-0.00967368)) + (-0.28809)
f22 = (+ (* 1.71960436947866 (+ (* (H (* gz (- 0.9334627683523029 (+ (* -0.30415268522222555 n10) 0.24469134239707413)))) n10) -0.009673679337307978)) -0.28809033159995356)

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
