# evobiped controller v1
# body: planar
# best of evobiped evolve: seed 1, generation 221, fitness 2348.6128769604575, steps 22, distance 9.869714899546244 m
# run hash d21a9a21c2c7e9fb
# scored over the run's horizon then, 12 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = 2.34012
f0 = (+ (+ (+ 2.340120347480882 0.0) 0.0) 0.0)

# f2 = 0.638162*(H(ay_l) + H(r13y + ay_r - (n17 - H(ay_l))) + H(r13y + ay_r - (n17 - K(gz))) - K(gz)) + (-0.179938)
f2 = (+ (* 0.6381622433698269 (- (+ (+ (H ay_l) (H (- (+ r13y ay_r) (- n17 (H ay_l))))) (H (- (+ r13y ay_r) (- n17 (K gz))))) (K gz))) -0.17993807992863273)

# f4 = 0.0798449 + 0.940347*(0.940347*H(n6))
f4 = (+ (K 0.07984494952870916) (* 0.9403469374659931 (* 0.9403469374659931 (H n6))))

# f6 = -6.85348
f6 = (+ -1.5303248664937794 (* 0.5 (* -1.5303248664937794 6.956894338232203)))

# f8 = 0.638162*(H(ay_r) + H(r9y + ay_l - (n16 - H(ay_r))) + H(r9y + ay_l - (n16 - K(gz))) - K(gz)) + (-0.179938)
f8 = (+ (* 0.6381622433698269 (- (+ (+ (H ay_r) (H (- (+ r9y ay_l) (- n16 (H ay_r))))) (H (- (+ r9y ay_l) (- n16 (K gz))))) (K gz))) -0.17993807992863273)

# f10 = 0.0798449 + 0.940347*(0.940347*H(n12))
f10 = (+ (K 0.07984494952870916) (* 0.9403469374659931 (* 0.9403469374659931 (H n12))))

# f12 = -6.85348
f12 = (+ -1.5303248664937794 (* 0.5 (* -1.5303248664937794 6.956894338232203)))

# f14 = 0.0756677
f14 = (* 0.5 (+ 0.07566768151661955 0.07566768151661955))

# f16 = 0.5*(0.5*(2.38785*((n4 - n3)*(n4 - (n4 - n3) - n3))*(12.6593*(n4 - n3)))*(12.6593*(n4 - (n4 - n3) - n3)))
f16 = (+ (* 0.5 (* (* 0.5 (* (* 2.387852978005978 (* (- n4 n3) (- (- n4 (- n4 n3)) n3))) (* 12.659349765206413 (- n4 n3)))) (* 12.659349765206413 (- (- n4 (- n4 n3)) n3)))) 0.0)

# f18 = -0.440433
f18 = (+ (* 1.0 -0.22021670321344267) -0.22021670321344267)

# f20 = -0.440433
f20 = (+ (* 1.0 -0.22021670321344267) -0.22021670321344267)

# f22 = 0.0756677
f22 = (* 0.5 (+ 0.07566768151661955 0.07566768151661955))

[walk]
seconds = 12.0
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
