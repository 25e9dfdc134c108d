# evobiped controller v1
# body: 3d
# best of evobiped evolve: seed 1, generation 92, fitness 3893.983076642796, steps 39, distance 17.591291043207285 m
# run hash cd2a50f469c570c5
# scored over the run's horizon then, 16 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = 0.207294 + (-0.950593)*(K(r7z*(-0.175068 + (H(r2y) + (-0.100918))) + (H(r2y) + (-0.100918))) + 0.155034)
f0 = (+ 0.2072938471762512 (* -0.950592538686957 (+ (K (+ (* r7z (+ -0.17506840424750886 (+ (H r2y) -0.10091816064694265))) (+ (H r2y) -0.10091816064694265))) 0.1550339068665585)))

# f2 = 24.0104*(r8y - dr9x + K(ay_r)) + 0.0471029 + (6.09265*(dr7y*H(dr9x)*K(n10)) + 0.129794)
f2 = (+ (+ (* 24.01036207478409 (+ (- r8y dr9x) (K ay_r))) 0.047102851308371635) (+ (* 6.092653216312823 (- (* (* dr7y (H dr9x)) (K n10)) 0.0)) 0.1297942161628359))

# f4 = 0.510746*(n17 + 0.115602 + (dr1z - n11 + 0.231704 - H(n17 + (-0.0720454))) - dr2z + 0.449707 + (-11.3932)*(-0.59301*(dr1z - n11))) + 0.510746
f4 = (+ (* 0.5107461134405126 (+ (+ (- (+ (+ n17 0.11560192947544307) (- (+ (- dr1z n11) 0.23170402881135796) (H (+ n17 -0.07204540957573294)))) dr2z) 0.44970686563901935) (* -11.393196476068427 (* -0.593009551386214 (- dr1z n11))))) 0.5107461134405126)

# f6 = H(n9)*1.44962
f6 = (* (H n9) (+ (H (H (H n9))) 0.44961626090611545))

# f8 = 24.0104*(r12y - dr13x + K(ay_l)) + 0.0471029 + (6.09265*(dr11y*H(dr13x)*K(n4)) + 0.129794)
f8 = (+ (+ (* 24.01036207478409 (+ (- r12y dr13x) (K ay_l))) 0.047102851308371635) (+ (* 6.092653216312823 (- (* (* dr11y (H dr13x)) (K n4)) 0.0)) 0.1297942161628359))

# f10 = 0.510746*(n16 + 0.115602 + (-dr1z - n5 + 0.231704 - H(n16 + (-0.0720454))) - (-dr2z) + 0.449707 + (-11.3932)*(-0.59301*(-dr1z - n5))) + 0.510746
f10 = (+ (* 0.5107461134405126 (+ (+ (- (+ (+ n16 0.11560192947544307) (- (+ (- (- 0.0 dr1z) n5) 0.23170402881135796) (H (+ n16 -0.07204540957573294)))) (- 0.0 dr2z)) 0.44970686563901935) (* -11.393196476068427 (* -0.593009551386214 (- (- 0.0 dr1z) n5))))) 0.5107461134405126)

# f12 = H(n3)*1.44962
f12 = (* (H n3) (+ (H (H (H n3))) 0.44961626090611545))

# f14 = r15y + (r15y + K(n21))
f14 = (+ r15y (+ r15y (K n21)))

# f16 = -dr2x
f16 = (- (K (K 0.0)) dr2x)

# f18 = -0.5 - ax_l
f18 = (+ (- (+ -0.5 0.0) ax_l) 0.0)

# f20 = -0.5 - (-ax_r)
f20 = (+ (- (+ -0.5 0.0) (- 0.0 ax_r)) 0.0)

# f22 = r17y + (r17y + K(n19))
f22 = (+ r17y (+ r17y (K n19)))

[walk]
seconds = 16.0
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
aid = 0.1

[walk.fall]
min_pelvis_height = 0.65
max_trunk_tilt = 1.0
non_foot_contact = true

[walk.steps]
min_air_time = 0.1
min_step_length = 0.05
confirm_time = 0.2

[walk.assist]
roll = 500.0
roll_damping = 50.0
yaw = 125.0
yaw_damping = 12.5
joints = 1000.0
joints_damping = 25.0
pitch = 500.0
pitch_damping = 50.0
