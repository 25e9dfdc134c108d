# evobiped controller v1
# body: planar
# best of evobiped evolve: seed 2, generation 257, fitness 1050.3101902460405, steps 10, distance 3.119998051586906 m
# run hash b1b8eded1ebb45a3
# scored over the run's horizon then, 8 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (walker::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = H(K(r5y) + (K(n15) + H(1.54806*(dgz - dr11y))*(r2y + dr17y) + (s_r + n22)) + H(r15y)*(r2y + (n4*K(r5y) + (r2y + dr17y + (s_r + n22)) + (1.54806*K(dr17y) + H(s_r + n22)*(dgz - dr11y)))))
f0 = (H (+ (+ (K r5y) (+ (+ (K n15) (* (H (* 1.5480585272806286 (- dgz dr11y))) (+ r2y dr17y))) (+ s_r n22))) (* (H r15y) (+ r2y (+ (+ (* n4 (K r5y)) (+ (+ r2y dr17y) (+ s_r n22))) (+ (* 1.5480585272806286 (K dr17y)) (* (H (+ s_r n22)) (- dgz dr11y))))))))

# f2 = 0.278124*(0.546341*(2.72951*r7y*((K(n10) + K(s_l + K(n10)))*(K(n10)*((s_l + K(n10))*K(n15)))) - (K(s_l + K(n10)) - (s_l + 4.70653*r7y - K(s_l + K(n10))) - (-2.13395)*((s_l + K(n10))*K(n15)*r7y)))) + (-0.167205)
f2 = (+ (* 0.2781236688989388 (* 0.5463411186297192 (- (* (* 2.729513834259639 r7y) (* (+ (K n10) (K (+ s_l (K n10)))) (* (K n10) (* (+ s_l (K n10)) (K n15))))) (- (- (K (+ s_l (K n10))) (- (+ s_l (* 4.706526882991903 r7y)) (K (+ s_l (K n10))))) (* -2.1339542394033693 (* (* (+ s_l (K n10)) (K n15)) r7y)))))) -0.16720470942005816)

# f4 = 1.67715*(-0.61908*(-0.306655*(-0.497884*(-0.432059*r7y)))) + 0.00204247
f4 = (+ (* 1.677154695773637 (* -0.6190803555651836 (* -0.3066552109470436 (* -0.49788443072759103 (* -0.4320585681650896 r7y))))) 0.0020424674213813943)

# f6 = 16
f6 = (* 4.0 4.0)

# f8 = 0.278124*(0.546341*(2.72951*r11y*((K(n4) + K(s_r + K(n4)))*(K(n4)*((s_r + K(n4))*K(n23)))) - (K(s_r + K(n4)) - (s_r + 4.70653*r11y - K(s_r + K(n4))) - (-2.13395)*((s_r + K(n4))*K(n23)*r11y)))) + (-0.167205)
f8 = (+ (* 0.2781236688989388 (* 0.5463411186297192 (- (* (* 2.729513834259639 r11y) (* (+ (K n4) (K (+ s_r (K n4)))) (* (K n4) (* (+ s_r (K n4)) (K n23))))) (- (- (K (+ s_r (K n4))) (- (+ s_r (* 4.706526882991903 r11y)) (K (+ s_r (K n4))))) (* -2.1339542394033693 (* (* (+ s_r (K n4)) (K n23)) r11y)))))) -0.16720470942005816)

# f10 = 1.67715*(-0.61908*(-0.306655*(-0.497884*(-0.432059*r11y)))) + 0.00204247
f10 = (+ (* 1.677154695773637 (* -0.6190803555651836 (* -0.3066552109470436 (* -0.49788443072759103 (* -0.4320585681650896 r11y))))) 0.0020424674213813943)

# f12 = 16
f12 = (* 4.0 4.0)

# f14 = -4.06049
f14 = -4.060490429873393

# f16 = n19
f16 = n19

# f18 = (0.677775*(dr5y*dr5y)*dr5y*dr5y + dr5y*dr5y)*dr5y*dr5y
f18 = (+ (* (* (+ (* (* (* 0.6777754300787316 (* dr5y dr5y)) dr5y) dr5y) (* dr5y dr5y)) dr5y) dr5y) 0.0)

# f20 = (0.677775*(dr5y*dr5y)*dr5y*dr5y + dr5y*dr5y)*dr5y*dr5y
f20 = (+ (* (* (+ (* (* (* 0.6777754300787316 (* dr5y dr5y)) dr5y) dr5y) (* dr5y dr5y)) dr5y) dr5y) 0.0)

# f22 = -4.06049
f22 = -4.060490429873393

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
speed_min = 0.5
speed_max = 1.8
speed = 100.0
energy = 0.0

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
