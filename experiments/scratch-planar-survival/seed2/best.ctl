# evobiped controller v1
# body: planar
# best of evobiped evolve: seed 2, generation 260, fitness 652.3106720769838, steps 8, distance 2.5453770971693537 m
# run hash 69aa88c32b71c8df
# scored over the run's horizon then, 4 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = 0.694449*(-5.48119*(-3.37983*r5y)) + 0.0828945
f0 = (+ (* 0.6944494185881047 (* -5.481194415784538 (* -3.3798312219871187 r5y))) 0.08289446628161665)

# f2 = K(n9 + K(dgx))*dr9y - (r7y + dgx) - gx*n15 - (n9 + dr5y - gx*n15) - (n18 + r7y) + H(-1.84302*((n18 + r7y)*K(n9 + dr5y)) + (-0.132293))
f2 = (+ (- (- (- (- (* (K (+ n9 (K dgx))) dr9y) (+ r7y dgx)) (* gx n15)) (- (+ n9 dr5y) (* gx n15))) (+ n18 r7y)) (H (+ (* -1.8430233872640525 (* (+ n18 r7y) (K (+ n9 dr5y)))) -0.1322927575574851)))

# f4 = -1.82997*((H(n5)*H(r5y) - K(K(n5)*(n2 - dr5y)))*(n2 + n2)) + (-0.352813)
f4 = (+ (* -1.8299707399838763 (* (- (* (H n5) (H r5y)) (K (* (K n5) (- n2 dr5y)))) (+ (+ 0.0 n2) n2))) -0.35281304050884355)

# f6 = n8 + H(n8 + n13) + 0.0510403
f6 = (+ (+ n8 (H (+ n8 n13))) 0.05104032511766572)

# f8 = K(n3 + K(dgx))*dr13y - (r11y + dgx) - gx*n23 - (n3 + dr5y - gx*n23) - (n20 + r11y) + H(-1.84302*((n20 + r11y)*K(n3 + dr5y)) + (-0.132293))
f8 = (+ (- (- (- (- (* (K (+ n3 (K dgx))) dr13y) (+ r11y dgx)) (* gx n23)) (- (+ n3 dr5y) (* gx n23))) (+ n20 r11y)) (H (+ (* -1.8430233872640525 (* (+ n20 r11y) (K (+ n3 dr5y)))) -0.1322927575574851)))

# f10 = -1.82997*((H(n11)*H(r5y) - K(K(n11)*(n8 - dr5y)))*(n8 + n8)) + (-0.352813)
f10 = (+ (* -1.8299707399838763 (* (- (* (H n11) (H r5y)) (K (* (K n11) (- n8 dr5y)))) (+ (+ 0.0 n8) n8))) -0.35281304050884355)

# f12 = n2 + H(n2 + n7) + 0.0510403
f12 = (+ (+ n2 (H (+ n2 n7))) 0.05104032511766572)

# f14 = 0
f14 = (* 0.0 (* 0.0 0.0))

# f16 = 0.728663*(-dr9y) + 0.0696613
f16 = (+ (* 0.7286634304730158 (- 0.0 dr9y)) 0.06966125264310681)

# f18 = ay_l + 0.245199
f18 = (+ (+ ay_l 0.0) 0.24519903013110672)

# f20 = ay_r + 0.245199
f20 = (+ (+ ay_r 0.0) 0.24519903013110672)

# f22 = 0
f22 = (* 0.0 (* 0.0 0.0))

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
survival = 1.0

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
