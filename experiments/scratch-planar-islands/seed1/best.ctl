# evobiped controller v1
# body: planar
# best of evobiped evolve: seed 1, generation 68, fitness 327.7316799726466, steps 4, distance 1.4536125883137554 m
# run hash 8214fd88535a782c
# scored over the run's horizon then, 4 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = -2*(dr7y + (-2)*(H(4*n22)*(4*n22 + K(n9))) + dgx*(4*n22*n1*(4*n22)) - (dr7y + (-2)*(H(dr1y) + K(n9)) + dgx*(dgx*(4*n22*n1*(4*n22)))))
f0 = (+ (* -2.0 (- (+ (+ dr7y (* -2.0 (* (H (* 4.0 n22)) (+ (* 4.0 n22) (K n9))))) (* dgx (* (* (+ (* 4.0 n22) 0.0) n1) (+ (* 4.0 n22) 0.0)))) (+ (+ dr7y (* -2.0 (* (H (H -0.37743950518501745)) (+ (H dr1y) (K n9))))) (* dgx (* dgx (* (* (+ (* 4.0 n22) 0.0) n1) (+ (* 4.0 n22) 0.0))))))) 0.0)

# f2 = (r9y - n0 + r7y)*r9y
f2 = (* (+ (- r9y n0) r7y) r9y)

# f4 = dr7y + (dr7y + n20*H(r14y))
f4 = (+ dr7y (+ dr7y (* n20 (H r14y))))

# f6 = K(n9)
f6 = (K (K n9))

# f8 = (r13y - n0 + r11y)*r13y
f8 = (* (+ (- r13y n0) r11y) r13y)

# f10 = dr11y + (dr11y + n18*H(r16y))
f10 = (+ dr11y (+ dr11y (* n18 (H r16y))))

# f12 = K(n3)
f12 = (K (K n3))

# f14 = 0.5*(r16y + dgz + dgz)
f14 = (+ (* 0.5 (+ (+ r16y dgz) dgz)) 0.0)

# f16 = (n7 + r16y)*(n7 + r16y)
f16 = (+ (* (+ n7 r16y) (+ (+ (+ (+ (+ (+ n7 r16y) 0.0) 0.0) 0.0) 0.0) 0.0)) 0.0)

# f18 = -0.698965
f18 = -0.6989653001667584

# f20 = -0.698965
f20 = -0.6989653001667584

# f22 = 0.5*(r14y + dgz + dgz)
f22 = (+ (* 0.5 (+ (+ r14y dgz) dgz)) 0.0)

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
