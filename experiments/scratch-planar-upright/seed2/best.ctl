# evobiped controller v1
# body: planar
# best of evobiped evolve: seed 2, generation 113, fitness 643.9716505203561, steps 6, distance 3.084988001908385 m
# run hash 5edee15b0815120e
# scored over the run's horizon then, 4 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = -2
f0 = (+ (* -2.0 (H (- (H (- (- (* -2.0 (* -2.0 (K 0.0))) (K 0.0)) (* (H (H (- n8 n20))) (* (K 0.0) (H (K 0.0)))))) (* (- (- (* -2.0 (* -2.0 (K 0.0))) (- (K 0.0) (K 0.0))) (* (H (H (K 0.0))) (* (K 0.0) (H (K 0.0))))) -512.0)))) 0.0)

# f2 = 128*K((-n20 - n20)*(K(r7y)*(K(r7y)*H(n16))*(K(r7y) + (dr17y - (n16 - n14)) + (dr17y - (n16 - n14))) + r9y*dr11y))
f2 = (+ (* 128.0 (K (* (- (- 0.0 n20) n20) (+ (* (* (K r7y) (* (K r7y) (H n16))) (+ (+ (K r7y) (- dr17y (- n16 n14))) (+ (- dr17y (- n16 n14)) 0.0))) (* r9y dr11y))))) 0.0)

# f4 = K(dr16y + dr11y)*n10*H(day_l) + (dgz*r1y - H(day_l - r1y)*n0) + (dgz*r1y - dgz*(dgz*r1y*n0*n0)*(dgz*K(n10)))
f4 = (+ (+ (* (* (K (+ dr16y dr11y)) n10) (H day_l)) (- (* dgz r1y) (* (H (- day_l r1y)) n0))) (- (* dgz r1y) (* (* dgz (* (* (* dgz r1y) n0) n0)) (* dgz (K n10)))))

# f6 = 8*n1
f6 = (+ (* 8.0 n1) 0.0)

# f8 = 128*K((-n18 - n18)*(K(r11y)*(K(r11y)*H(n17))*(K(r11y) + (dr15y - (n17 - n22)) + (dr15y - (n17 - n22))) + r13y*dr7y))
f8 = (+ (* 128.0 (K (* (- (- 0.0 n18) n18) (+ (* (* (K r11y) (* (K r11y) (H n17))) (+ (+ (K r11y) (- dr15y (- n17 n22))) (+ (- dr15y (- n17 n22)) 0.0))) (* r13y dr7y))))) 0.0)

# f10 = K(dr14y + dr7y)*n4*H(day_r) + (dgz*r1y - H(day_r - r1y)*n0) + (dgz*r1y - dgz*(dgz*r1y*n0*n0)*(dgz*K(n4)))
f10 = (+ (+ (* (* (K (+ dr14y dr7y)) n4) (H day_r)) (- (* dgz r1y) (* (H (- day_r r1y)) n0))) (- (* dgz r1y) (* (* dgz (* (* (* dgz r1y) n0) n0)) (* dgz (K n4)))))

# f12 = 8*n1
f12 = (+ (* 8.0 n1) 0.0)

# f14 = 8 + 16*H(r11y)
f14 = (+ 8.0 (* (+ 8.0 (+ (* 2.0 4.0) 0.0)) (H r11y)))

# f16 = 1040
f16 = (+ (K (* 2.0 4.0)) (+ (* 2.0 4.0) (+ (* 128.0 (* 2.0 4.0)) 0.0)))

# f18 = n22
f18 = (+ n22 0.0)

# f20 = n14
f20 = (+ n14 0.0)

# f22 = 8 + 16*H(r7y)
f22 = (+ 8.0 (* (+ 8.0 (+ (* 2.0 4.0) 0.0)) (H r7y)))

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
