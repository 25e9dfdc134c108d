# evobiped controller v1
# body: 3d
# best of evobiped evolve: seed 3, generation 283, fitness 233.24829385072678, steps 2, distance 1.561329385072816 m
# run hash 0715dab4c49d8c94
# scored over the run's horizon then, 4 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = 0
f0 = (* 8.0 (* 0.0 (* 0.0 0.0)))

# f2 = -0.846617 + (-0.846617 + (r11y + (-4)*r11x - H(n9)*(n10 + n14))*(H(n9)*(n10 + n14)))*(n10 + n14) + (r11y + (-4)*r11x - H(n9) + (-4)*n21 - r11y + (-0.846617 + (r11y + (-4)*r11x - K(n10 + n14) + (-4)*n21))*((r11y + (-4)*r11x - H(n9)*(n10 + n14))*gx))
f2 = (+ (+ -0.8466169919754671 (* (+ -0.8466169919754671 (* (- (+ r11y (* -4.0 r11x)) (* (H n9) (+ n10 n14))) (* (H n9) (+ n10 n14)))) (+ n10 n14))) (+ (- (+ (- (+ r11y (* -4.0 r11x)) (H n9)) (* -4.0 n21)) r11y) (* (+ -0.8466169919754671 (+ (- (+ r11y (* -4.0 r11x)) (K (+ n10 n14))) (* -4.0 n21))) (* (- (+ r11y (* -4.0 r11x)) (* (H n9) (+ n10 n14))) gx))))

# f4 = n0 - n18 - (n0 - n18 - r14z*(-0.5)*(r5y*n0)*r15y)*r14z*r15y - r14z*(-0.5)*(r5y*n0)*n18 - r14z*r15y*((n0 - n18)*r15y)*r15y*(-0.5)*((n0 - n18 - n18)*(n0 - n18)*r15y*r15y*(-0.5)*((n0 - n18)*(n0 - n18 - (n0 - n18 - r14z*(-0.5)*(r5y*n0)*r15y))))
f4 = (- (- (- (- n0 n18) (* (* (- (- n0 n18) (* (* (* r14z -0.5) (* r5y n0)) r15y)) r14z) r15y)) (* (* (* r14z -0.5) (* r5y n0)) n18)) (* (* (* (* (* r14z r15y) (* (- n0 n18) r15y)) r15y) -0.5) (* (* (* (* (* (- (- n0 n18) n18) (- n0 n18)) r15y) r15y) -0.5) (* (- n0 n18) (- (- n0 n18) (- (- n0 n18) (* (* (* r14z -0.5) (* r5y n0)) r15y)))))))

# f6 = 1
f6 = (H (H (H (H (H (H (H (H n3))))))))

# f8 = -0.846617 + (-0.846617 + (r7y + (-4)*r7x - H(n3)*(n4 + n22))*(H(n3)*(n4 + n22)))*(n4 + n22) + (r7y + (-4)*r7x - H(n3) + (-4)*n19 - r7y + (-0.846617 + (r7y + (-4)*r7x - K(n4 + n22) + (-4)*n19))*((r7y + (-4)*r7x - H(n3)*(n4 + n22))*gx))
f8 = (+ (+ -0.8466169919754671 (* (+ -0.8466169919754671 (* (- (+ r7y (* -4.0 r7x)) (* (H n3) (+ n4 n22))) (* (H n3) (+ n4 n22)))) (+ n4 n22))) (+ (- (+ (- (+ r7y (* -4.0 r7x)) (H n3)) (* -4.0 n19)) r7y) (* (+ -0.8466169919754671 (+ (- (+ r7y (* -4.0 r7x)) (K (+ n4 n22))) (* -4.0 n19))) (* (- (+ r7y (* -4.0 r7x)) (* (H n3) (+ n4 n22))) gx))))

# f10 = n0 - n20 - (n0 - n20 - r16z*(-0.5)*(r5y*n0)*r17y)*r16z*r17y - r16z*(-0.5)*(r5y*n0)*n20 - r16z*r17y*((n0 - n20)*r17y)*r17y*(-0.5)*((n0 - n20 - n20)*(n0 - n20)*r17y*r17y*(-0.5)*((n0 - n20)*(n0 - n20 - (n0 - n20 - r16z*(-0.5)*(r5y*n0)*r17y))))
f10 = (- (- (- (- n0 n20) (* (* (- (- n0 n20) (* (* (* r16z -0.5) (* r5y n0)) r17y)) r16z) r17y)) (* (* (* r16z -0.5) (* r5y n0)) n20)) (* (* (* (* (* r16z r17y) (* (- n0 n20) r17y)) r17y) -0.5) (* (* (* (* (* (- (- n0 n20) n20) (- n0 n20)) r17y) r17y) -0.5) (* (- n0 n20) (- (- n0 n20) (- (- n0 n20) (* (* (* r16z -0.5) (* r5y n0)) r17y)))))))

# f12 = 1
f12 = (H (H (H (H (H (H (H (H n9))))))))

# f14 = dr2y*K(dr2y)*0.5*(dr2y*n23*dr2y*(K(dr2y)*n23)*dr2y*(dr2y*n23)*(dr2y*(dr2y*n23)*(dr2y*n23)*0.5*(n12*(dr2y*n23))))*dr2y
f14 = (* (* (* (* dr2y (K dr2y)) 0.5) (* (* (* (* (* (* dr2y n23) dr2y) (* (K dr2y) n23)) dr2y) (* dr2y n23)) (* (* (* (* dr2y (* dr2y n23)) (* dr2y n23)) 0.5) (* n12 (* dr2y n23))))) dr2y)

# f16 = H(dr9y) + H(dr9y) + (H(dr9y) + H(dr9y)) + H(dr9y) + H(dr9y)
f16 = (+ (+ (* (H (H (H dr9y))) (+ (* (H (H dr9y)) (+ (+ (H dr9y) (H dr9y)) (+ (H dr9y) (H dr9y)))) (H dr9y))) 0.0) (H dr9y))

# f18 = daz_r + (H(dr14z) - daz_r + (dgy - daz_r - daz_r) + H(dgy) + H(dgy - daz_r - daz_r + H(dr14z))) + daz_r + (H(dr14z) + (H(dgy) + 8*(dgy - daz_r - daz_r + H(dr14z))) + (H(dr14z) - daz_r + (dgy - daz_r - daz_r)) + H(dgy))
f18 = (+ (+ (+ daz_r (+ (+ (+ (- (H dr14z) daz_r) (- (- dgy daz_r) daz_r)) (H dgy)) (H (+ (- (- dgy daz_r) daz_r) (H dr14z))))) daz_r) (+ (+ (+ (H dr14z) (+ (H dgy) (* 8.0 (+ (- (- dgy daz_r) daz_r) (H dr14z))))) (+ (- (H dr14z) daz_r) (- (- dgy daz_r) daz_r))) (H dgy)))

# f20 = -daz_l + (H(dr16z) - (-daz_l) + (-dgy - (-daz_l) - (-daz_l)) + H(-dgy) + H(-dgy - (-daz_l) - (-daz_l) + H(dr16z))) + (-daz_l) + (H(dr16z) + (H(-dgy) + 8*(-dgy - (-daz_l) - (-daz_l) + H(dr16z))) + (H(dr16z) - (-daz_l) + (-dgy - (-daz_l) - (-daz_l))) + H(-dgy))
f20 = (+ (+ (+ (- 0.0 daz_l) (+ (+ (+ (- (H dr16z) (- 0.0 daz_l)) (- (- (- 0.0 dgy) (- 0.0 daz_l)) (- 0.0 daz_l))) (H (- 0.0 dgy))) (H (+ (- (- (- 0.0 dgy) (- 0.0 daz_l)) (- 0.0 daz_l)) (H dr16z))))) (- 0.0 daz_l)) (+ (+ (+ (H dr16z) (+ (H (- 0.0 dgy)) (* 8.0 (+ (- (- (- 0.0 dgy) (- 0.0 daz_l)) (- 0.0 daz_l)) (H dr16z))))) (+ (- (H dr16z) (- 0.0 daz_l)) (- (- (- 0.0 dgy) (- 0.0 daz_l)) (- 0.0 daz_l)))) (H (- 0.0 dgy))))

# f22 = dr2y*K(dr2y)*0.5*(dr2y*n15*dr2y*(K(dr2y)*n15)*dr2y*(dr2y*n15)*(dr2y*(dr2y*n15)*(dr2y*n15)*0.5*(n6*(dr2y*n15))))*dr2y
f22 = (* (* (* (* dr2y (K dr2y)) 0.5) (* (* (* (* (* (* dr2y n15) dr2y) (* (K dr2y) n15)) dr2y) (* dr2y n15)) (* (* (* (* dr2y (* dr2y n15)) (* dr2y n15)) 0.5) (* n6 (* dr2y n15))))) dr2y)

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
