# evobiped controller v1
# body: planar
# best of evobiped evolve: seed 2, generation 112, fitness 632.1860662801131, steps 8, distance 3.0643510151739135 m
# run hash 5607373809e90f44
# scored over the run's horizon then, 4 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = 64*(11.946*(gz + (gz + gz + r15y) - 32) - (gz + K(r16y))) + (H(r8y) - 11.946*(H(r8y) - 32))
f0 = (+ (* 64.0 (- (+ (* 11.94599594497262 (- (+ gz (+ (+ gz gz) r15y)) 32.0)) 0.0) (+ gz (K r16y)))) (- (H r8y) (+ (* 11.94599594497262 (- (H r8y) 32.0)) 0.0)))

# f2 = H(n9 - n2) + n21 + n21
f2 = (+ (+ (+ (K (H (- n9 n2))) n21) n21) 0.0)

# f4 = -1.57846*n19
f4 = (* -1.5784590057590258 n19)

# f6 = -10.35
f6 = (* 2.0 -5.174997009613851)

# f8 = H(n3 - n8) + n19 + n19
f8 = (+ (+ (+ (K (H (- n3 n8))) n19) n19) 0.0)

# f10 = -1.57846*n21
f10 = (* -1.5784590057590258 n21)

# f12 = -10.35
f12 = (* 2.0 -5.174997009613851)

# f14 = -5.40634*(K(ay_r)*((n17 + K(ay_r))*K(ay_r)))*day_r
f14 = (* (* -5.4063374977984076 (* (K ay_r) (* (+ n17 (K (K ay_r))) (K (K ay_r))))) day_r)

# f16 = r16y + dr14y*r14y + (dr14y*r14y + (r16y + dr14y*r14y) + (-0.110761) + K(r14y) + (-0.110761)) + (-0.110761)
f16 = (+ (+ (+ r16y (* dr14y r14y)) (+ (+ (+ (+ (* dr14y r14y) (+ r16y (* dr14y r14y))) -0.11076133210684272) (K r14y)) -0.11076133210684272)) -0.11076133210684272)

# f18 = r16y + r16y*n13 + r16y*n13
f18 = (+ (+ r16y (* r16y n13)) (* r16y n13))

# f20 = r14y + r14y*n7 + r14y*n7
f20 = (+ (+ r14y (* r14y n7)) (* r14y n7))

# f22 = -5.40634*(K(ay_l)*((n16 + K(ay_l))*K(ay_l)))*day_l
f22 = (* (* -5.4063374977984076 (* (K ay_l) (* (+ n16 (K (K ay_l))) (K (K ay_l))))) day_l)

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
