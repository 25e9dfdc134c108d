# evobiped controller v1
# body: 3d
# best of evobiped evolve: seed 3, generation 264, fitness 447.26091062982226, steps 4, distance 2.254091062982236 m
# run hash 0b2d8cc69f51a34e
# scored over the run's horizon then, 4 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = K(r7y + H(gz)) - (H(H(r1x) - dr11x) + (r1x - dr11x) - dr11x - dr11x + (1 + (1 - dr11x + (K(H(gz) + H(dr11x)) - dr11x)) + r7y + (1 + (H(r1x) + r1x + r7y + (H(r16z) - dr11x + (r1x - dr11x + (H(r1x) + H(gz)))) - dr11x))))
f0 = (- (K (+ r7y (H gz))) (+ (- (- (+ (H (- (H r1x) dr11x)) (- r1x dr11x)) dr11x) dr11x) (+ (+ (+ (H (H (+ (H r1x) r7y))) (+ (- (H (H gz)) dr11x) (- (K (+ (H gz) (H dr11x))) dr11x))) r7y) (+ (H (H gz)) (- (+ (+ (+ (H r1x) r1x) r7y) (+ (- (H r16z) dr11x) (+ (- r1x dr11x) (+ (H r1x) (H gz))))) dr11x)))))

# f2 = dr11z*(r14x*(dr11z*(r14x*r14x)*(dr11z*r14x)*(dr11z*(r14x*r14x))))*(dr11z*(r14x*r14x))
f2 = (* (* dr11z (* r14x (* (* (* dr11z (* r14x r14x)) (* dr11z r14x)) (* dr11z (* r14x r14x))))) (* dr11z (* r14x r14x)))

# f4 = r1y*(r1y*(r1y*dax_l))*(r1y*(r5y*n18))*(r1y*r1y*(n5 + day_r)*(r1y*(r1y*(n5 + K(r1y*(r1y*n18)))*dax_l))*(n5*(0.5*K(dax_l))*(r1y*(n5 + day_r)*(n5 + day_r)*(r1y*(r1y*(n5 + day_r)*(r1y*r1y*(n5 + day_r))))*((n5 + day_r)*dax_l))))
f4 = (* (* (* r1y (* r1y (* r1y dax_l))) (* r1y (* r5y n18))) (* (* (* (* r1y r1y) (+ n5 day_r)) (* r1y (* (* r1y (+ n5 (K (* r1y (* r1y n18))))) dax_l))) (* (* n5 (* 0.5 (K dax_l))) (* (* (* (* r1y (+ n5 day_r)) (+ n5 day_r)) (* r1y (* (* r1y (+ n5 day_r)) (* (* r1y r1y) (+ n5 day_r))))) (* (+ n5 day_r) dax_l)))))

# f6 = ((H(dr17y) + (K(n13) + (K(n13) + (H(dr17y) + K(n13)))))*n13 + (K(n13)*n13 + (K(n13) + H(dr17y)) + (H(dr17y) + (H(dr17y) + K(n13))) + K(n13))*n13)*n13 + (2*(K(n13)*n13 + (K(n13) + H(dr17y))) + (H(dr17y) + (K(n13) + (H(dr17y) + H(dr17y) + H(dr17y))) + (H(dr17y) + K(n13))))
f6 = (+ (* (+ (* (+ (H dr17y) (+ (K n13) (+ (K n13) (+ (H dr17y) (K n13))))) n13) (* (+ (+ (+ (* (K n13) n13) (+ (K n13) (H dr17y))) (+ (H dr17y) (+ (H dr17y) (K n13)))) (K n13)) n13)) n13) (+ (* 2.0 (+ (* (K n13) n13) (+ (K n13) (H dr17y)))) (+ (+ (H dr17y) (+ (K n13) (+ (+ (H dr17y) (H dr17y)) (H dr17y)))) (+ (H dr17y) (K n13)))))

# f8 = dr7z*(r16x*(dr7z*(r16x*r16x)*(dr7z*r16x)*(dr7z*(r16x*r16x))))*(dr7z*(r16x*r16x))
f8 = (* (* dr7z (* r16x (* (* (* dr7z (* r16x r16x)) (* dr7z r16x)) (* dr7z (* r16x r16x))))) (* dr7z (* r16x r16x)))

# f10 = r1y*(r1y*(r1y*(-dax_r)))*(r1y*(r5y*n20))*(r1y*r1y*(n11 + day_l)*(r1y*(r1y*(n11 + K(r1y*(r1y*n20)))*(-dax_r)))*(n11*(0.5*K(-dax_r))*(r1y*(n11 + day_l)*(n11 + day_l)*(r1y*(r1y*(n11 + day_l)*(r1y*r1y*(n11 + day_l))))*((n11 + day_l)*(-dax_r)))))
f10 = (* (* (* r1y (* r1y (* r1y (- 0.0 dax_r)))) (* r1y (* r5y n20))) (* (* (* (* r1y r1y) (+ n11 day_l)) (* r1y (* (* r1y (+ n11 (K (* r1y (* r1y n20))))) (- 0.0 dax_r)))) (* (* n11 (* 0.5 (K (- 0.0 dax_r)))) (* (* (* (* r1y (+ n11 day_l)) (+ n11 day_l)) (* r1y (* (* r1y (+ n11 day_l)) (* (* r1y r1y) (+ n11 day_l))))) (* (+ n11 day_l) (- 0.0 dax_r))))))

# f12 = ((H(dr15y) + (K(n7) + (K(n7) + (H(dr15y) + K(n7)))))*n7 + (K(n7)*n7 + (K(n7) + H(dr15y)) + (H(dr15y) + (H(dr15y) + K(n7))) + K(n7))*n7)*n7 + (2*(K(n7)*n7 + (K(n7) + H(dr15y))) + (H(dr15y) + (K(n7) + (H(dr15y) + H(dr15y) + H(dr15y))) + (H(dr15y) + K(n7))))
f12 = (+ (* (+ (* (+ (H dr15y) (+ (K n7) (+ (K n7) (+ (H dr15y) (K n7))))) n7) (* (+ (+ (+ (* (K n7) n7) (+ (K n7) (H dr15y))) (+ (H dr15y) (+ (H dr15y) (K n7)))) (K n7)) n7)) n7) (+ (* 2.0 (+ (* (K n7) n7) (+ (K n7) (H dr15y)))) (+ (+ (H dr15y) (+ (K n7) (+ (+ (H dr15y) (H dr15y)) (H dr15y)))) (+ (H dr15y) (K n7)))))

# f14 = r11y*(r7z*(r7z*r7z)*K(r7z*r7z)*H(dr14y))*H(dr14y)*r7z*(r7z*r7z*(K(r7z)*dr13x*(r7z*r7z*dr13x)*dr13x))
f14 = (* (* (* (* r11y (* (* (* r7z (* r7z r7z)) (K (* r7z r7z))) (H dr14y))) (H dr14y)) r7z) (* (* r7z r7z) (* (* (* (K r7z) dr13x) (* (* r7z r7z) dr13x)) dr13x)))

# f16 = -8 - (-0.5)*n12 - (-8 + (-8 - (-0.5)*n12)) - (-0.5)*n12
f16 = (- (- (- -8.0 (* -0.5 n12)) (+ -8.0 (- -8.0 (* -0.5 n12)))) (* -0.5 n12))

# f18 = 1 - K(r14x) - n17 - K(r14x)*(K(r14x)*n17*r16x)
f18 = (- (- (- (H (K r16x)) (K (K r14x))) n17) (* (K (K (K (K (K (K r14x)))))) (* (* (K r14x) n17) r16x)))

# f20 = 1 - K(r16x) - n16 - K(r16x)*(K(r16x)*n16*r14x)
f20 = (- (- (- (H (K r14x)) (K (K r16x))) n16) (* (K (K (K (K (K (K r16x)))))) (* (* (K r16x) n16) r14x)))

# f22 = r7y*(r11z*(r11z*r11z)*K(r11z*r11z)*H(dr16y))*H(dr16y)*r11z*(r11z*r11z*(K(r11z)*dr9x*(r11z*r11z*dr9x)*dr9x))
f22 = (* (* (* (* r7y (* (* (* r11z (* r11z r11z)) (K (* r11z r11z))) (H dr16y))) (H dr16y)) r11z) (* (* r11z r11z) (* (* (* (K r11z) dr9x) (* (* r11z r11z) dr9x)) dr9x)))

[initial]
alternate = 0.8240064911131735
angles = [["hip_r_flex", 0.2], ["knee_r_flex", 0.05], ["hip_l_flex", -0.15], ["knee_l_flex", 0.1]]
flat_feet = true
forward_speed = 0.3
lateral_speed = 0.0

[walk]
dt = 0.0005
seconds = 4.0
stop_after_steps = 0

[walk.assist]
roll = 0.0
roll_damping = 0.0
yaw = 0.0
yaw_damping = 0.0

[walk.fall]
max_trunk_tilt = 1.0
min_pelvis_height = 0.65
non_foot_contact = true

[walk.fitness]
distance = 10.0
energy = 0.0
steps = 100.0
time = 0.0

[walk.objective]
distance = 10.0
energy = 0.0
kind = "forward"
min_progress = 0.3
speed = 100.0
speed_max = 1.4
speed_min = 0.8
speed_over = 250.0
step = 100.0
survival = 0.0
time = 10.0

[walk.steps]
confirm_time = 0.2
min_air_time = 0.1
min_step_length = 0.05
