# evobiped controller v1
# body: planar
# best of evobiped evolve: seed 4, generation 284, fitness 4277.039380010204, steps 39, distance 19.684392268264585 m
# run hash ca48e578121f4090
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = H(r12y)
f0 = (+ (+ (+ (H r12y) 0.0) (* -0.5 (* -0.5 (K 0.0)))) 0.0)

# f2 = -0.5*(n22 + (n5 + 0.853636 - 1 + (gz - n22 - 0.117445*(ay_l - dr2y) - K(gz - n22 - 0.117445*(n5 + 0.853636))) + K(gz - n22 - 0.117445*(gz - n22))))
f2 = (+ (* -0.5 (+ n22 (+ (+ (- (+ n5 0.8536360119389113) (H (H n3))) (- (- (- gz n22) (* 0.11744456654140739 (- ay_l dr2y))) (K (- (- gz n22) (* 0.11744456654140739 (+ n5 0.8536360119389113)))))) (K (K (- (- gz n22) (* 0.11744456654140739 (- gz n22)))))))) 0.0)

# f4 = -0.5*(((dgz + (dgz + (K(ay_r) - r1y) - r1y))*K(ay_r)*r1y - K(ay_r))*(-2*((H(r1y + ay_r - dr1y) - (K(ay_r) - r1y + K(ay_r)))*K(ay_r))))
f4 = (* -0.5 (* (- (* (* (+ dgz (- (+ dgz (- (K ay_r) r1y)) r1y)) (K ay_r)) r1y) (K ay_r)) (* -2.0 (* (- (H (- (+ r1y ay_r) dr1y)) (+ (+ (- (K ay_r) r1y) (K ay_r)) 0.0)) (K ay_r)))))

# f6 = K(dr5y)
f6 = (K (K (K dr5y)))

# f8 = -0.5*(n14 + (n11 + 0.853636 - 1 + (gz - n14 - 0.117445*(ay_r - dr2y) - K(gz - n14 - 0.117445*(n11 + 0.853636))) + K(gz - n14 - 0.117445*(gz - n14))))
f8 = (+ (* -0.5 (+ n14 (+ (+ (- (+ n11 0.8536360119389113) (H (H n9))) (- (- (- gz n14) (* 0.11744456654140739 (- ay_r dr2y))) (K (- (- gz n14) (* 0.11744456654140739 (+ n11 0.8536360119389113)))))) (K (K (- (- gz n14) (* 0.11744456654140739 (- gz n14)))))))) 0.0)

# f10 = -0.5*(((dgz + (dgz + (K(ay_l) - r1y) - r1y))*K(ay_l)*r1y - K(ay_l))*(-2*((H(r1y + ay_l - dr1y) - (K(ay_l) - r1y + K(ay_l)))*K(ay_l))))
f10 = (* -0.5 (* (- (* (* (+ dgz (- (+ dgz (- (K ay_l) r1y)) r1y)) (K ay_l)) r1y) (K ay_l)) (* -2.0 (* (- (H (- (+ r1y ay_l) dr1y)) (+ (+ (- (K ay_l) r1y) (K ay_l)) 0.0)) (K ay_l)))))

# f12 = K(dr5y)
f12 = (K (K (K dr5y)))

# f14 = 0.499105
f14 = 0.49910460084344677

# f16 = n0
f16 = n0

# f18 = 0.0872421
f18 = 0.08724214051172186

# f20 = 0.0872421
f20 = 0.08724214051172186

# f22 = 0.499105
f22 = 0.49910460084344677

[walk]
seconds = 20.0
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
