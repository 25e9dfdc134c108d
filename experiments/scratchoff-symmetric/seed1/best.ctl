# evobiped controller v1
# body: planar
# best of evobiped evolve: seed 1, generation 136, fitness 395.25950095475696, steps 4, distance 2.2248832930593765 m
# run hash a9057eb8c69d4482
# scored over the run's horizon then, 4 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = 0
f0 = (K (K 0.0))

# f2 = H(H(n0)*(0.883176*H(dr11y)) - 1 - (2 - (r7y - H(dr11y + 0.883176))) - H((r7y - (dr11y - 1))*(dr11y + 0.883176))*r7y)
f2 = (H (- (- (- (* (H n0) (* 0.8831755235689547 (K (H dr11y)))) (H (H (H s_r)))) (- 2.0 (- r7y (K (H (+ dr11y 0.8831755235689547)))))) (* (H (* (- r7y (- dr11y (H (H (H s_r))))) (+ dr11y 0.8831755235689547))) r7y)))

# f4 = -1.04711
f4 = (+ -0.44495543408159755 (+ -0.44495543408159755 (* 0.3532917672804152 -0.44495543408159755)))

# f6 = K(ay_r)
f6 = (K (K ay_r))

# f8 = -1*H(-1*(ay_r + ay_r) + (n14 + n14)) + ay_r
f8 = (+ (* -1.0 (H (+ (* -1.0 (+ ay_r (+ ay_r 0.0))) (+ n14 (+ 0.0 n14))))) ay_r)

# f10 = (-1*r9y - H(-1*r9y))*r9y
f10 = (+ (* (- (* -1.0 r9y) (H (+ (* -1.0 r9y) 0.0))) r9y) 0.0)

# f12 = 8*(-4 + (-4.86626 + r12y*(-4 + ay_r) + (-4 + H(ay_r)))) + r12y*(r12y*(r12y*(H(ay_r) + (-4 + H(ay_r)))) + (-0.866255))
f12 = (+ (* 8.0 (+ -4.0 (+ (+ (+ -4.0 -0.8662551312352593) (* r12y (+ -4.0 ay_r))) (+ -4.0 (H ay_r))))) (* r12y (+ (+ (* r12y (* r12y (+ (H ay_r) (+ -4.0 (H ay_r))))) (* 0.5 (+ 0.0 (* 0.5 (+ 0.0 (K -0.8662551312352593)))))) -0.8662551312352593)))

# f14 = 0
f14 = (* (* (+ n11 0.0) (* (* 0.0 0.0) 0.0)) (* (* 0.0 0.0) 0.0))

# f16 = 2*dr9y
f16 = (* 2.0 dr9y)

# f18 = -0.235484
f18 = -0.23548445483534364

# f20 = -0.5*n21*n21 + (-0.5)*n21
f20 = (+ (* (* -0.5 n21) n21) (* -0.5 n21))

# f22 = 8
f22 = (* 2.0 (* 2.0 2.0))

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
