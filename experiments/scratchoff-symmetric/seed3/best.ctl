# evobiped controller v1
# body: planar
# best of evobiped evolve: seed 3, generation 102, fitness 438.82514920706353, steps 5, distance 1.7280149207064657 m
# run hash 394ce3525e0f0209
# scored over the run's horizon then, 4 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = ay_l*(ay_l + n2)
f0 = (* ay_l (+ ay_l n2))

# f2 = r13y - dr11y + H(r13y - dr11y) + (H(r13y - dr11y) + 0.0936576)
f2 = (+ (+ (- r13y dr11y) (H (- r13y dr11y))) (+ (H (- r13y dr11y)) 0.0936576211876638))

# f4 = n15 + r17y
f4 = (+ n15 r17y)

# f6 = dr11y*H(n1 - 0.0998533) + dr11y
f6 = (+ (+ (* dr11y (K (K (H (- n1 0.0998532858592859))))) (- dgz dgz)) dr11y)

# f8 = -1.24516*(H(H(r15y) + n0) + K(dr16y + ay_l + (-1.24516))) + (-0.244039)
f8 = (+ (* -1.245158798436667 (+ (H (+ (H r15y) n0)) (K (+ (+ dr16y ay_l) -1.245158798436667)))) -0.24403928902719768)

# f10 = -1*(K(n23) - (K(n23) - (n10 + 0.338746*(K(n23)*(n10 + n14) + (-0.192617)))))
f10 = (+ (* -1.0 (- (K n23) (- (K n23) (+ n10 (* 0.3387458295693939 (+ (* (K n23) (+ n10 n14)) -0.19261704657135206)))))) 0.0)

# f12 = 0.607704*day_r
f12 = (* 0.6077041528004787 day_r)

# f14 = -0.0227074 + (n21 + 0.154057 + 1.62727)
f14 = (+ -0.022707412341977262 (+ (+ n21 0.1540570321542926) 1.627266766092208))

# f16 = K(r5y - dr12y) - (-2.20704)
f16 = (- (K (- r5y dr12y)) (* -4.278688454443207 (* (K 0.5158205495200001) (H (H gx)))))

# f18 = H(K(H(r17y)*s_l - (n18 - H(r17y)) + n14 + (-0.627773)) + (n4*s_l - 1 - (K(r15y) + H(r17y)))*K(K(n4*s_l)*H(n11) + H(r17y)*s_l))
f18 = (H (+ (K (K (+ (+ (- (* (H r17y) s_l) (- n18 (H r17y))) n14) (* -0.767076890081926 0.8183967369838758)))) (* (- (- (* n4 s_l) (H (H (* r2y n3)))) (+ (K r15y) (H r17y))) (K (+ (* (K (* n4 s_l)) (H n11)) (* (H r17y) s_l))))))

# f20 = dr13y
f20 = (+ (+ dr13y 0.0) (+ (* 1.0 0.0) 0.0))

# f22 = 0
f22 = 0.0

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
