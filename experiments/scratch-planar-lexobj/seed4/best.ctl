# evobiped controller v1
# body: planar
# best of evobiped evolve: seed 4, generation 116, fitness 537.9324962228021, steps 5, distance 2.587137058535433 m
# run hash cefdb5d6de06fef6
# scored over the run's horizon then, 4 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = -1*H(dgx*dr12y*gx - (dr8y + r11y + (dgx*dr12y*(dr17y + n1) + n1)) - (dgx*dr12y*(dr17y + n1) + n1 + (dr17y + n1)) - (dgx*dr12y*(dr17y + n1) + (dgx*dr12y*(dr17y + n1) + n1)))
f0 = (+ (* -1.0 (H (- (- (- (* (* dgx dr12y) gx) (+ (+ dr8y r11y) (+ (* (* dgx dr12y) (+ dr17y n1)) n1))) (+ (+ (* (* dgx dr12y) (+ dr17y n1)) n1) (+ dr17y n1))) (+ (* (* dgx dr12y) (+ dr17y n1)) (+ (* (* dgx dr12y) (+ dr17y n1)) n1))))) 0.0)

# f2 = -1*(K(K(r8y*r14y) - (r14y + (n8 + s_r))) + K(r8y*r14y) - (K(dr17y + n20) - (K(dr8y) + (n8 + s_r))) - (K(H(n9) - r8y*r14y) + 1))
f2 = (+ (* -1.0 (- (- (+ (K (- (K (* r8y r14y)) (+ r14y (+ n8 s_r)))) (K (* r8y r14y))) (- (K (+ dr17y n20)) (+ (K dr8y) (+ n8 s_r)))) (+ (K (- (H n9) (* r8y r14y))) (H (H n9))))) 0.0)

# f4 = -1*((day_r - r12y)*H(n13) + K(r15y + n18) + (H(dr7y) + H(dr11y) - (r5y*n21 + K(dr17y))) + (K(dgx + r8y) + (H(dr17y) - (n7 + dr15y)) + (H(dr7y) + H(dr11y) + (K(n15) - K(n20)))))
f4 = (+ (* -1.0 (+ (+ (+ (* (- day_r r12y) (H n13)) (K (+ r15y n18))) (- (+ (H dr7y) (H dr11y)) (+ (* r5y n21) (K dr17y)))) (+ (+ (K (+ dgx r8y)) (- (H dr17y) (+ n7 dr15y))) (+ (+ (H dr7y) (H dr11y)) (- (K n15) (K n20)))))) 0.0)

# f6 = -1
f6 = -1.0

# f8 = -1*(K(K(r12y*r16y) - (r16y + (n2 + s_l))) + K(r12y*r16y) - (K(dr15y + n18) - (K(dr12y) + (n2 + s_l))) - (K(H(n3) - r12y*r16y) + 1))
f8 = (+ (* -1.0 (- (- (+ (K (- (K (* r12y r16y)) (+ r16y (+ n2 s_l)))) (K (* r12y r16y))) (- (K (+ dr15y n18)) (+ (K dr12y) (+ n2 s_l)))) (+ (K (- (H n3) (* r12y r16y))) (H (H n3))))) 0.0)

# f10 = -1*((day_l - r8y)*H(n7) + K(r17y + n20) + (H(dr11y) + H(dr7y) - (r5y*n19 + K(dr15y))) + (K(dgx + r12y) + (H(dr15y) - (n13 + dr17y)) + (H(dr11y) + H(dr7y) + (K(n23) - K(n18)))))
f10 = (+ (* -1.0 (+ (+ (+ (* (- day_l r8y) (H n7)) (K (+ r17y n20))) (- (+ (H dr11y) (H dr7y)) (+ (* r5y n19) (K dr15y)))) (+ (+ (K (+ dgx r12y)) (- (H dr15y) (+ n13 dr17y))) (+ (+ (H dr11y) (H dr7y)) (- (K n23) (K n18)))))) 0.0)

# f12 = -1
f12 = -1.0

# f14 = -1*(1 + H(0.688798 - s_l) + 1) + (r13y - s_l)
f14 = (+ (* -1.0 (+ (+ (H (H (- 0.6887983947847156 s_l))) (H (- 0.6887983947847156 s_l))) (H (K (H (H (K (H (- 0.6887983947847156 s_l))))))))) (- r13y s_l))

# f16 = K(dr5y)*(-1)*K(dr5y)
f16 = (+ (* (* (K dr5y) -1.0) (K dr5y)) 0.0)

# f18 = K(n19)
f18 = (K (K (K (K (K n19)))))

# f20 = K(n21)
f20 = (K (K (K (K (K n21)))))

# f22 = -1*(1 + H(0.688798 - s_r) + 1) + (r9y - s_r)
f22 = (+ (* -1.0 (+ (+ (H (H (- 0.6887983947847156 s_r))) (H (- 0.6887983947847156 s_r))) (H (K (H (H (K (H (- 0.6887983947847156 s_r))))))))) (- r9y s_r))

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
