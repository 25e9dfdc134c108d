# evobiped controller v1
# body: planar
# best of evobiped evolve: seed 2, generation 81, fitness 326.17226688159917, steps 4, distance 2.321005500791717 m
# run hash 512d7d98d3b9ded8
# scored over the run's horizon then, 4 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = 0.694449*(-5.48119*r5y) + 0.0828945
f0 = (+ (* 0.6944494185881047 (* -5.481194415784538 r5y)) 0.08289446628161665)

# f2 = K(n9 + K(dgx))*dr9y - (r7y + dgx) - gx*n15 - (n9 + dr5y - gx*n15) - (n18 + r7y) + H(-1.84302*((n18 + r7y)*K(n9 + dr5y)) + (-0.132293))
f2 = (+ (- (- (- (- (* (K (+ n9 (K dgx))) dr9y) (+ r7y dgx)) (* gx n15)) (- (+ n9 dr5y) (* gx n15))) (+ n18 r7y)) (H (+ (* -1.8430233872640525 (* (+ n18 r7y) (K (+ n9 dr5y)))) -0.1322927575574851)))

# f4 = -1.82997*((H(n5)*H(r5y) - K(K(n5)*(n2 - dr5y)))*(-1.75038*ay_r)) + (-0.352813)
f4 = (+ (* -1.8299707399838763 (* (- (* (H n5) (H r5y)) (K (* (K n5) (- n2 dr5y)))) (* -1.7503844288367163 ay_r))) -0.35281304050884355)

# f6 = 0.671905*(H(r17y) - (-1.4434*H(day_r) - dr11y*dr8y)) + 0.0510403
f6 = (+ (* 0.6719054876998457 (- (K (H r17y)) (- (* -1.4433959610906464 (H day_r)) (* dr11y dr8y)))) 0.05104032511766572)

# f8 = K(n3 + K(dgx))*dr13y - (r11y + dgx) - gx*n23 - (n3 + dr5y - gx*n23) - (n20 + r11y) + H(-1.84302*((n20 + r11y)*K(n3 + dr5y)) + (-0.132293))
f8 = (+ (- (- (- (- (* (K (+ n3 (K dgx))) dr13y) (+ r11y dgx)) (* gx n23)) (- (+ n3 dr5y) (* gx n23))) (+ n20 r11y)) (H (+ (* -1.8430233872640525 (* (+ n20 r11y) (K (+ n3 dr5y)))) -0.1322927575574851)))

# f10 = -1.82997*((H(n11)*H(r5y) - K(K(n11)*(n8 - dr5y)))*(-1.75038*ay_l)) + (-0.352813)
f10 = (+ (* -1.8299707399838763 (* (- (* (H n11) (H r5y)) (K (* (K n11) (- n8 dr5y)))) (* -1.7503844288367163 ay_l))) -0.35281304050884355)

# f12 = 0.671905*(H(r15y) - (-1.4434*H(day_l) - dr7y*dr12y)) + 0.0510403
f12 = (+ (* 0.6719054876998457 (- (K (H r15y)) (- (* -1.4433959610906464 (H day_l)) (* dr7y dr12y)))) 0.05104032511766572)

# f14 = 0.870955*(ay_l - r11y) + 0.27727
f14 = (+ (* 0.8709549242286194 (- ay_l r11y)) 0.2772700402304911)

# f16 = 0.728663*K(2.74803*(0.233056*(n4 - dr9y))) + 0.0696613
f16 = (+ (* 0.7286634304730158 (K (* 2.7480293875037622 (* 0.2330563432205942 (- n4 dr9y))))) 0.06966125264310681)

# f18 = 1.71388*H(dr17y*ay_l) + 0.245199
f18 = (+ (* 1.7138790801199244 (H (* dr17y ay_l))) 0.24519903013110672)

# f20 = 1.71388*H(dr15y*ay_r) + 0.245199
f20 = (+ (* 1.7138790801199244 (H (* dr15y ay_r))) 0.24519903013110672)

# f22 = 0.870955*(ay_r - r7y) + 0.27727
f22 = (+ (* 0.8709549242286194 (- ay_r r7y)) 0.2772700402304911)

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
