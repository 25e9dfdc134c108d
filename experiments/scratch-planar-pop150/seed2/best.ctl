# evobiped controller v1
# body: planar
# best of evobiped evolve: seed 2, generation 172, fitness 1360.412351393544, steps 14, distance 6.480030534993844 m
# run hash 0b2f4c05f0aa79e1
# scored over the run's horizon then, 8 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = 2*((-13.2708*r5y + (-0.0716271) + 0.110704 + (-8)*r5y)*r5y + (-0.0716271))
f0 = (+ (* 2.0 (+ (* (+ (+ (+ (* -13.270849783559207 r5y) -0.07162712190415611) 0.11070417472681482) (* -8.0 r5y)) r5y) -0.07162712190415611)) 0.0)

# f2 = 2*(64*(64*(64*(8*n17*(0.5*(10.9704*n17)))))*n17)
f2 = (+ (* 2.0 (+ (* (* 64.0 (* 64.0 (* 64.0 (* (* 8.0 n17) (* 0.5 (* 10.970399466478016 n17)))))) n17) 0.0)) 0.0)

# f4 = 128*(-1.25042*K(n10*(n10*day_l - (-0.382477)) - (n10*day_l - (-0.577363) - (n10*day_l - (-0.577363) - (-1.25042))) - day_l))
f4 = (+ (* 128.0 (* -1.2504194936864208 (K (- (- (* n10 (- (* n10 day_l) -0.38247655673118186)) (- (- (* n10 day_l) -0.5773627203064144) (- (- (* n10 day_l) -0.5773627203064144) -1.2504194936864208))) day_l)))) 0.0)

# f6 = 2*n2
f6 = (+ (* 2.0 n2) 0.0)

# f8 = 2*(64*(64*(64*(8*n16*(0.5*(10.9704*n16)))))*n16)
f8 = (+ (* 2.0 (+ (* (* 64.0 (* 64.0 (* 64.0 (* (* 8.0 n16) (* 0.5 (* 10.970399466478016 n16)))))) n16) 0.0)) 0.0)

# f10 = 128*(-1.25042*K(n4*(n4*day_r - (-0.382477)) - (n4*day_r - (-0.577363) - (n4*day_r - (-0.577363) - (-1.25042))) - day_r))
f10 = (+ (* 128.0 (* -1.2504194936864208 (K (- (- (* n4 (- (* n4 day_r) -0.38247655673118186)) (- (- (* n4 day_r) -0.5773627203064144) (- (- (* n4 day_r) -0.5773627203064144) -1.2504194936864208))) day_r)))) 0.0)

# f12 = 2*n8
f12 = (+ (* 2.0 n8) 0.0)

# f14 = 3.67894
f14 = (+ (* 2.0 (+ 0.9197360925162712 (+ 0.9197360925162712 0.0))) 0.0)

# f16 = 2*dr12y
f16 = (+ (* 2.0 (+ (* dr12y (H (* 0.5 0.6562205170577323))) 0.0)) 0.0)

# f18 = 2
f18 = (+ (* 2.0 (+ (+ 1.0 0.0) 0.0)) 0.0)

# f20 = 2
f20 = (+ (* 2.0 (+ (+ 1.0 0.0) 0.0)) 0.0)

# f22 = 3.67894
f22 = (+ (* 2.0 (+ 0.9197360925162712 (+ 0.9197360925162712 0.0))) 0.0)

[walk]
seconds = 8.0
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
