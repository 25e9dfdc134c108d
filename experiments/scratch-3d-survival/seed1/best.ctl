# evobiped controller v1
# body: 3d
# best of evobiped evolve: seed 1, generation 150, fitness 192.25494283079246, steps 2, distance 1.0923588560316144 m
# run hash b246054cb521701a
# scored over the run's horizon then, 4 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = 0
f0 = (* 0.0 (+ 0.0 0.0))

# f2 = -4*n20*n20*n20
f2 = (+ (* (+ (* (* -4.0 n20) n20) 0.0) n20) 0.0)

# f4 = 2*((4*day_r + 2*(2*(4*day_r*n6) + day_r))*n6) + day_r
f4 = (+ (* 2.0 (* (+ (* 4.0 day_r) (* 2.0 (+ (* 2.0 (* (* 4.0 day_r) n6)) day_r))) n6)) day_r)

# f6 = -0
f6 = (* (* (+ (* (* (* 0.0 -1.0) -1.0) (+ 0.0 0.0)) 0.0) (+ (* (* 0.0 (H (* -1.0 0.0))) (* -1.0 0.0)) 0.0)) (* (H 0.0) (* -1.0 (* (+ 0.0 0.0) (+ (* (* (* 0.0 0.0) (+ 0.0 0.0)) (H 0.0)) 0.0)))))

# f8 = -4*n18*n18*n18
f8 = (+ (* (+ (* (* -4.0 n18) n18) 0.0) n18) 0.0)

# f10 = 2*((4*day_l + 2*(2*(4*day_l*n12) + day_l))*n12) + day_l
f10 = (+ (* 2.0 (* (+ (* 4.0 day_l) (* 2.0 (+ (* 2.0 (* (* 4.0 day_l) n12)) day_l))) n12)) day_l)

# f12 = -0
f12 = (* (* (+ (* (* (* 0.0 -1.0) -1.0) (+ 0.0 0.0)) 0.0) (+ (* (* 0.0 (H (* -1.0 0.0))) (* -1.0 0.0)) 0.0)) (* (H 0.0) (* -1.0 (* (+ 0.0 0.0) (+ (* (* (* 0.0 0.0) (+ 0.0 0.0)) (H 0.0)) 0.0)))))

# f14 = 12
f14 = (+ (+ 4.0 4.0) 4.0)

# f16 = 4*n8*(n8 + 4*(4*n8)*4)
f16 = (* (* 4.0 (+ n8 0.0)) (+ (+ n8 0.0) (* (* 4.0 (* 4.0 (+ (+ n8 0.0) 0.0))) 4.0)))

# f18 = H(dr8y)*(H(dr8y)*H(H(dr8y)*H(dr8y)))
f18 = (* (H dr8y) (* (H dr8y) (H (* (H dr8y) (H dr8y)))))

# f20 = H(dr12y)*(H(dr12y)*H(H(dr12y)*H(dr12y)))
f20 = (* (H dr12y) (* (H dr12y) (H (* (H dr12y) (H dr12y)))))

# f22 = 12
f22 = (+ (+ 4.0 4.0) 4.0)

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
