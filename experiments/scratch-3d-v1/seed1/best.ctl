# evobiped controller v1
# body: 3d
# best of evobiped evolve: seed 1, generation 247, fitness 411.11458743487844, steps 4, distance 2.075093935244364 m
# run hash b6278e8e6316003e
# scored over the run's horizon then, 4 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (walker::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = K(n5*(n5*(2*(n5*n5*(2*K(n5)))))*(n5*(n5*(2*(n5*n5*(2*K(n5)))))))
f0 = (K (* (* n5 (* n5 (* 2.0 (* (* n5 n5) (* 2.0 (K (K (K n5)))))))) (* n5 (* n5 (* 2.0 (* (* n5 n5) (* 2.0 (K (K (K n5))))))))))

# f2 = dr16y + dr5y - H(r2x) - (H(r2x) - K(dr8y)) + (dr1y - n8) - K(1 - dr7x) - H(dax_r) + (dr1y - (1 - H(r2x)) + (-8)*H(dr1y - n8) - r14x)
f2 = (+ (- (- (+ (- (- (+ dr16y dr5y) (H r2x)) (- (H r2x) (K dr8y))) (- dr1y n8)) (K (- (H (H r2x)) dr7x))) (H dax_r)) (- (+ (- dr1y (- (K (H (K (H (+ dr8y dr16y))))) (H r2x))) (* -8.0 (H (- dr1y n8)))) r14x))

# f4 = 0
f4 = (* 0.0 1.4108372032964436)

# f6 = 0.5*n11
f6 = (* 0.5 n11)

# f8 = dr14y + dr5y - H(0 - r2x) - (H(0 - r2x) - K(dr12y)) + (dr1y - n2) - K(1 - dr11x) - H(0 - dax_l) + (dr1y - (1 - H(0 - r2x)) + (-8)*H(dr1y - n2) - r16x)
f8 = (+ (- (- (+ (- (- (+ dr14y dr5y) (H (- 0.0 r2x))) (- (H (- 0.0 r2x)) (K dr12y))) (- dr1y n2)) (K (- (H (H (- 0.0 r2x))) dr11x))) (H (- 0.0 dax_l))) (- (+ (- dr1y (- (K (H (K (H (+ dr12y dr14y))))) (H (- 0.0 r2x)))) (* -8.0 (H (- dr1y n2)))) r16x))

# f10 = 0
f10 = (* 0.0 1.4108372032964436)

# f12 = 0.5*n5
f12 = (* 0.5 n5)

# f14 = r1z + r1z
f14 = (+ r1z r1z)

# f16 = 1
f16 = (H (* -8.0 (* -8.0 (H (* -8.0 (* -8.0 (H (* -8.0 (H -8.0)))))))))

# f18 = 5.11054*r2x + 5.11054*r2x + 5.11054*r2x + 5.11054*r2x
f18 = (+ (+ (+ (* 5.110536776506083 r2x) (* 5.110536776506083 r2x)) (* 5.110536776506083 r2x)) (* 5.110536776506083 r2x))

# f20 = 5.11054*(0 - r2x) + 5.11054*(0 - r2x) + 5.11054*(0 - r2x) + 5.11054*(0 - r2x)
f20 = (+ (+ (+ (* 5.110536776506083 (- 0.0 r2x)) (* 5.110536776506083 (- 0.0 r2x))) (* 5.110536776506083 (- 0.0 r2x))) (* 5.110536776506083 (- 0.0 r2x)))

# f22 = 0 - r1z + (0 - r1z)
f22 = (+ (- 0.0 r1z) (- 0.0 r1z))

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
speed_min = 0.5
speed_max = 1.8
speed = 100.0
energy = 0.0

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
