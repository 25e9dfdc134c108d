# evobiped controller v1
# body: 3d
# best of evobiped evolve: seed 2, generation 252, fitness 533.690807048357, steps 5, distance 2.4124763771407967 m
# run hash e6ea6cea3ec7fb17
# scored over the run's horizon then, 4 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = K(r14z) + r14z
f0 = (+ (K r14z) r14z)

# f2 = K(dr2z*r14y - H(dr2z*dr2z)) - K(dr2z*r14y) - 1 - ((n7 - n22)*(H(dr2z*dr2z) - (n7 + (n7 - n22))) - r7y)*(n18*r1x)
f2 = (- (- (- (K (- (* dr2z r14y) (H (* dr2z dr2z)))) (K (* dr2z r14y))) (K (H (H (* dr2z dr2z))))) (* (- (* (- n7 n22) (- (H (* dr2z dr2z)) (+ n7 (- n7 n22)))) r7y) (* n18 r1x)))

# f4 = H(n17*dr11y)*K(n10)*H(H(dr17y) - 1)*H(az_l*r1x*K(n10) - 1)*(dr16x*r14y + dr16y*dr11y) - H(dax_r)*H(az_l*r1x*(dr14x*daz_l - (n20 + ay_l)) - (K(n17) - az_l*r1x))*(H(dr17y) + (K(dr14x*(az_l*r1x) - K(n17)) - ax_l*n3))
f4 = (- (* (* (* (* (H (* n17 dr11y)) (K n10)) (H (- (H dr17y) (H (H r2y))))) (K (K (H (- (* (* az_l r1x) (K n10)) (H (H r2y))))))) (+ (* dr16x r14y) (* dr16y dr11y))) (* (* (H dax_r) (K (H (- (* (* az_l r1x) (- (* dr14x daz_l) (+ n20 ay_l))) (- (K n17) (* az_l r1x)))))) (+ (K (H dr17y)) (- (K (- (* dr14x (* az_l r1x)) (K n17))) (* ax_l n3)))))

# f6 = 1.77775*H(H(dr5y + (dr9x + dr5y))*(8*H(n21*(dr9x + dr5y)) + 1))
f6 = (* 1.777750639951496 (H (* (* (H (H (H (H dr2y)))) (H (+ dr5y (+ dr9x dr5y)))) (+ (* 8.0 (H (* n21 (+ dr9x dr5y)))) (H (+ (H (H (H dr2y))) 0.0))))))

# f8 = K((-dr2z)*r16y - H((-dr2z)*(-dr2z))) - K((-dr2z)*r16y) - 1 - ((n13 - n14)*(H((-dr2z)*(-dr2z)) - (n13 + (n13 - n14))) - r11y)*(n20*(-r1x))
f8 = (- (- (- (K (- (* (- 0.0 dr2z) r16y) (H (* (- 0.0 dr2z) (- 0.0 dr2z))))) (K (* (- 0.0 dr2z) r16y))) (K (H (H (* (- 0.0 dr2z) (- 0.0 dr2z)))))) (* (- (* (- n13 n14) (- (H (* (- 0.0 dr2z) (- 0.0 dr2z))) (+ n13 (- n13 n14)))) r11y) (* n20 (- 0.0 r1x))))

# f10 = H(n16*dr7y)*K(n4)*H(H(dr15y) - 1)*H((-az_r)*(-r1x)*K(n4) - 1)*(dr14x*r16y + dr14y*dr7y) - H(-dax_l)*H((-az_r)*(-r1x)*(dr16x*(-daz_r) - (n18 + ay_r)) - (K(n16) - (-az_r)*(-r1x)))*(H(dr15y) + (K(dr16x*((-az_r)*(-r1x)) - K(n16)) - (-ax_r)*n9))
f10 = (- (* (* (* (* (H (* n16 dr7y)) (K n4)) (H (- (H dr15y) (H (H r2y))))) (K (K (H (- (* (* (- 0.0 az_r) (- 0.0 r1x)) (K n4)) (H (H r2y))))))) (+ (* dr14x r16y) (* dr14y dr7y))) (* (* (H (- 0.0 dax_l)) (K (H (- (* (* (- 0.0 az_r) (- 0.0 r1x)) (- (* dr16x (- 0.0 daz_r)) (+ n18 ay_r))) (- (K n16) (* (- 0.0 az_r) (- 0.0 r1x))))))) (+ (K (H dr15y)) (- (K (- (* dr16x (* (- 0.0 az_r) (- 0.0 r1x))) (K n16))) (* (- 0.0 ax_r) n9)))))

# f12 = 1.77775*H(H(dr5y + (dr13x + dr5y))*(8*H(n19*(dr13x + dr5y)) + 1))
f12 = (* 1.777750639951496 (H (* (* (H (H (H (H dr2y)))) (H (+ dr5y (+ dr13x dr5y)))) (+ (* 8.0 (H (* n19 (+ dr13x dr5y)))) (H (+ (H (H (H dr2y))) 0.0))))))

# f14 = 0.865655*(4.8073*(4.15019*(4.70532*n9 + H(dr5z)) + (4.70532*n9 + H(dr5z) + (K(dr5z) + (n0*dr14x + H(dr5z))))) + gy) + (-0.0428976) + gy
f14 = (+ (+ (* 0.8656548626667099 (+ (* 4.807302382256123 (+ (* 4.150186288835685 (+ (* 4.705316349001397 n9) (H dr5z))) (+ (+ (* 4.705316349001397 n9) (H dr5z)) (+ (K dr5z) (+ (* n0 dr14x) (H dr5z)))))) gy)) -0.04289762486792921) gy)

# f16 = 0.956246*(0.956246*(H(H(-64*dr17y)*H(-64*dr17y*(-64*dr17y)))*(H(-64*dr17y)*(n16 + dr1z)))*(dr14y - K(ay_r) + (-64*dr17y*(-64*dr17y) + (H(dr17y) - daz_l)))) + (n16 + dr1z)*((n16 + dr1z)*K(ay_r))
f16 = (+ (* 0.9562456831114312 (* (* 0.9562456831114312 (* (H (* (H (* -64.0 dr17y)) (H (* (* -64.0 dr17y) (* -64.0 dr17y))))) (* (H (* -64.0 dr17y)) (+ n16 dr1z)))) (+ (- dr14y (K ay_r)) (+ (* (* -64.0 dr17y) (* -64.0 dr17y)) (- (H dr17y) daz_l))))) (* (+ n16 dr1z) (* (+ n16 dr1z) (K ay_r))))

# f18 = 1.85408*(((H(r14y) + r9x*H(r14y))*K(r7x + dr1y)*K(ax_r) + (dr2x - (r13x - r1y - r9x*H(r14y)) + (ay_r*r13y - (r16z - r9x)*(dr14z - n1))))*H(K(ax_r) - ax_l*dr1x) - (H(r14y) + r9x*H(r14y))*K(r7x + dr1y)*K(ax_r))
f18 = (* 1.8540802964142435 (- (* (+ (* (* (+ (H r14y) (* r9x (H r14y))) (K (+ r7x dr1y))) (K ax_r)) (+ (- dr2x (- (- r13x r1y) (* r9x (H r14y)))) (- (* ay_r r13y) (* (- r16z r9x) (- dr14z n1))))) (H (- (K ax_r) (* ax_l dr1x)))) (* (* (+ (H r14y) (* r9x (H r14y))) (K (+ r7x dr1y))) (K ax_r))))

# f20 = 1.85408*(((H(r16y) + r13x*H(r16y))*K(r11x + dr1y)*K(-ax_l) + (-dr2x - (r9x - r1y - r13x*H(r16y)) + (ay_l*r9y - (r14z - r13x)*(dr16z - n1))))*H(K(-ax_l) - (-ax_r)*(-dr1x)) - (H(r16y) + r13x*H(r16y))*K(r11x + dr1y)*K(-ax_l))
f20 = (* 1.8540802964142435 (- (* (+ (* (* (+ (H r16y) (* r13x (H r16y))) (K (+ r11x dr1y))) (K (- 0.0 ax_l))) (+ (- (- 0.0 dr2x) (- (- r9x r1y) (* r13x (H r16y)))) (- (* ay_l r9y) (* (- r14z r13x) (- dr16z n1))))) (H (- (K (- 0.0 ax_l)) (* (- 0.0 ax_r) (- 0.0 dr1x))))) (* (* (+ (H r16y) (* r13x (H r16y))) (K (+ r11x dr1y))) (K (- 0.0 ax_l)))))

# f22 = 0.865655*(4.8073*(4.15019*(4.70532*n3 + H(-dr5z)) + (4.70532*n3 + H(-dr5z) + (K(-dr5z) + (n0*dr16x + H(-dr5z))))) + (-gy)) + (-0.0428976) + (-gy)
f22 = (+ (+ (* 0.8656548626667099 (+ (* 4.807302382256123 (+ (* 4.150186288835685 (+ (* 4.705316349001397 n3) (H (- 0.0 dr5z)))) (+ (+ (* 4.705316349001397 n3) (H (- 0.0 dr5z))) (+ (K (- 0.0 dr5z)) (+ (* n0 dr16x) (H (- 0.0 dr5z))))))) (- 0.0 gy))) -0.04289762486792921) (- 0.0 gy))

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
