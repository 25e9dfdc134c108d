# evobiped controller v1
# body: 3d
# best of evobiped evolve: seed 2, generation 256, fitness 731.1523721938241, steps 7, distance 2.2445581864716284 m
# run hash d916b1905bb80ed0
# scored over the run's horizon then, 4 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = r15y + (-0.409546*dr5y + (-0.5)*dr5y + (-1.136)*dr5y + (4.82806*(-0.992253*dr5y) + (r15y + K(-1.136*dr5y) + (-1.136)*dr5y) + (-1.19351)*dr5y + 2.8235*(-1.17067*dr5y)))
f0 = (+ r15y (+ (+ (+ (* -0.40954602617286806 dr5y) (* -0.5 dr5y)) (* -1.1359963924751562 dr5y)) (+ (+ (+ (* 4.828060808756688 (* -0.9922533443710705 dr5y)) (+ (+ r15y (K (* -1.1359963924751562 dr5y))) (* -1.1359963924751562 dr5y))) (* -1.1935142221203079 dr5y)) (* 2.823503279504362 (* -1.1706661177070845 dr5y)))))

# f2 = dr13x - K(dr13x) - r14z - dr13x*r14z - daz_l*(dr13x*r14z) - n5 - K(r12y*(dr13x*r14z) - (dr13x - dr13x*r14z - dr13x*r14z) - (dr13x - (dr13x - dr13x*r14z - dr13x*r14z))*r14z - (dr13x - r12y*r14z*r14z - K(dr13x)*r14z - H(r12y*r14z))*(dr13x - r14z - r14z - r12y*r14z)) - r14z
f2 = (- (- (- (- (- (- (- dr13x (K dr13x)) r14z) (* dr13x r14z)) (* daz_l (* dr13x r14z))) n5) (K (- (- (- (* r12y (* dr13x r14z)) (- (- dr13x (* dr13x r14z)) (* dr13x r14z))) (* (- dr13x (- (- dr13x (* dr13x r14z)) (* dr13x r14z))) r14z)) (* (- (- (- dr13x (* (* r12y r14z) r14z)) (* (K dr13x) r14z)) (H (* r12y r14z))) (- (- (- dr13x r14z) r14z) (* r12y r14z)))))) r14z)

# f4 = 8.21547*((dr2x + (dr2x + (-0.111848)))*(dr2x + dr2x)*dr2x*(dr2x*((dr2x + 0.173423)*dr2x*K(dr2x + 0.113952)*(dr2x + dr2x)*dr2x*r11x)))
f4 = (+ (* 8.215467800214176 (* (* (* (+ dr2x (+ dr2x -0.11184849421330875)) (+ dr2x dr2x)) dr2x) (* dr2x (* (* (* (* (* (+ dr2x 0.17342331373182313) dr2x) (K (+ dr2x 0.11395193131219777))) (+ dr2x dr2x)) dr2x) r11x)))) 0.0)

# f6 = 160
f6 = (* (* 4.0 (+ (* 2.0 4.0) 2.0)) 4.0)

# f8 = dr9x - K(dr9x) - r16z - dr9x*r16z - (-daz_r)*(dr9x*r16z) - n11 - K(r8y*(dr9x*r16z) - (dr9x - dr9x*r16z - dr9x*r16z) - (dr9x - (dr9x - dr9x*r16z - dr9x*r16z))*r16z - (dr9x - r8y*r16z*r16z - K(dr9x)*r16z - H(r8y*r16z))*(dr9x - r16z - r16z - r8y*r16z)) - r16z
f8 = (- (- (- (- (- (- (- dr9x (K dr9x)) r16z) (* dr9x r16z)) (* (- 0.0 daz_r) (* dr9x r16z))) n11) (K (- (- (- (* r8y (* dr9x r16z)) (- (- dr9x (* dr9x r16z)) (* dr9x r16z))) (* (- dr9x (- (- dr9x (* dr9x r16z)) (* dr9x r16z))) r16z)) (* (- (- (- dr9x (* (* r8y r16z) r16z)) (* (K dr9x) r16z)) (H (* r8y r16z))) (- (- (- dr9x r16z) r16z) (* r8y r16z)))))) r16z)

# f10 = 8.21547*((-dr2x + (-dr2x + (-0.111848)))*(-dr2x + (-dr2x))*(-dr2x)*((-dr2x)*((-dr2x + 0.173423)*(-dr2x)*K(-dr2x + 0.113952)*(-dr2x + (-dr2x))*(-dr2x)*r7x)))
f10 = (+ (* 8.215467800214176 (* (* (* (+ (- 0.0 dr2x) (+ (- 0.0 dr2x) -0.11184849421330875)) (+ (- 0.0 dr2x) (- 0.0 dr2x))) (- 0.0 dr2x)) (* (- 0.0 dr2x) (* (* (* (* (* (+ (- 0.0 dr2x) 0.17342331373182313) (- 0.0 dr2x)) (K (+ (- 0.0 dr2x) 0.11395193131219777))) (+ (- 0.0 dr2x) (- 0.0 dr2x))) (- 0.0 dr2x)) r7x)))) 0.0)

# f12 = 160
f12 = (* (* 4.0 (+ (* 2.0 4.0) 2.0)) 4.0)

# f14 = H(H(dr7y)*H(dr7y)) + 1
f14 = (+ (+ (H (* (H dr7y) (H dr7y))) (H (H dr7y))) 0.0)

# f16 = 0.5*(dr1z + dr1z + dr1z) + (dr1z + dr1z) + (dr1z + dr1z + dr1z) + (0.5*(0.5*(dr1z + dr1z) + dr1z) + dr1z + dr1z + (dr1z + dr1z + dr1z) + (0.5*(dr1z + dr1z + (dr1z + dr1z)) + H(dr1z) + dr1z))
f16 = (+ (+ (+ (* 0.5 (+ (+ dr1z dr1z) dr1z)) (+ dr1z dr1z)) (+ (+ dr1z dr1z) dr1z)) (+ (+ (+ (+ (* 0.5 (+ (* 0.5 (+ dr1z dr1z)) dr1z)) dr1z) dr1z) (+ (+ dr1z dr1z) dr1z)) (+ (+ (* 0.5 (+ (+ dr1z dr1z) (+ (+ dr1z 0.0) dr1z))) (H dr1z)) dr1z)))

# f18 = dr2x - r16z - r17y - K(r2z*H(r12y)*(K(s_r)*r2z + K(-8*ax_r))) - r17y - K(-8*ax_r) - (s_r*r1y - (K(s_r)*r2z - dr16y*(dr2x - r16z)*r1y) - r2z*H(r12y)*(dr16y*(dr2x - r16z - r17y))*r1y)*K((dr2x - r16z)*(dr16y*r2z) - r17y - dr16y - K(s_r))*(dr2x*(K(-8*ax_r)*(r2z*(r2z*H(r12y)) + r12y)))
f18 = (- (- (- (- (- (- dr2x r16z) r17y) (K (* (* r2z (H r12y)) (+ (+ (* (K s_r) r2z) (K (* -8.0 ax_r))) 0.0)))) r17y) (K (* -8.0 ax_r))) (* (* (- (- (* s_r r1y) (- (+ (* (K s_r) r2z) 0.0) (* (* dr16y (- dr2x r16z)) r1y))) (* (* (* r2z (H r12y)) (+ (* dr16y (- (- dr2x r16z) r17y)) 0.0)) r1y)) (K (- (- (- (* (- dr2x r16z) (+ (* dr16y r2z) 0.0)) r17y) dr16y) (K s_r)))) (* dr2x (* (+ (K (* -8.0 ax_r)) 0.0) (+ (* r2z (* r2z (H r12y))) r12y)))))

# f20 = -dr2x - r14z - r15y - K((-r2z)*H(r8y)*(K(s_l)*(-r2z) + K(-8*(-ax_l)))) - r15y - K(-8*(-ax_l)) - (s_l*r1y - (K(s_l)*(-r2z) - dr14y*(-dr2x - r14z)*r1y) - (-r2z)*H(r8y)*(dr14y*(-dr2x - r14z - r15y))*r1y)*K((-dr2x - r14z)*(dr14y*(-r2z)) - r15y - dr14y - K(s_l))*((-dr2x)*(K(-8*(-ax_l))*((-r2z)*((-r2z)*H(r8y)) + r8y)))
f20 = (- (- (- (- (- (- (- 0.0 dr2x) r14z) r15y) (K (* (* (- 0.0 r2z) (H r8y)) (+ (+ (* (K s_l) (- 0.0 r2z)) (K (* -8.0 (- 0.0 ax_l)))) 0.0)))) r15y) (K (* -8.0 (- 0.0 ax_l)))) (* (* (- (- (* s_l r1y) (- (+ (* (K s_l) (- 0.0 r2z)) 0.0) (* (* dr14y (- (- 0.0 dr2x) r14z)) r1y))) (* (* (* (- 0.0 r2z) (H r8y)) (+ (* dr14y (- (- (- 0.0 dr2x) r14z) r15y)) 0.0)) r1y)) (K (- (- (- (* (- (- 0.0 dr2x) r14z) (+ (* dr14y (- 0.0 r2z)) 0.0)) r15y) dr14y) (K s_l)))) (* (- 0.0 dr2x) (* (+ (K (* -8.0 (- 0.0 ax_l))) 0.0) (+ (* (- 0.0 r2z) (* (- 0.0 r2z) (H r8y))) r8y)))))

# f22 = H(H(dr11y)*H(dr11y)) + 1
f22 = (+ (+ (H (* (H dr11y) (H dr11y))) (H (H dr11y))) 0.0)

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
