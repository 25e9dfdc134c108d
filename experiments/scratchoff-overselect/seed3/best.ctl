# evobiped controller v1
# body: planar
# best of evobiped evolve: seed 3, generation 128, fitness 1098.033626333314, steps 10, distance 5.600010178127033 m
# run hash a3245fd3468593f1
# scored over the run's horizon then, 8 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = 0
f0 = (+ 0.0 0.0)

# f2 = 0.5*(-H(n18) - H(n18) + (K(dr16y) - H(n18))) + (0.5*(n16 - dr5y - (H(n18) - (n16 - dr5y) + (H(n18) - 1)) + (r1y - K(r1y) + r1y - H(r1y + n18))) + (r1y - 1 - H(n18)))
f2 = (+ (* 0.5 (+ (+ (- (- (- (H n18) (H n18)) (H n18)) (H n18)) 0.0) (+ (- (K dr16y) (H n18)) (- (H n18) (H n18))))) (+ (* 0.5 (+ (- (- n16 dr5y) (+ (- (H n18) (- n16 dr5y)) (- (H n18) (H (K dr16y))))) (- (+ (- r1y (K r1y)) r1y) (H (+ r1y n18))))) (- (- r1y (H (H (* 0.0 (K dr16y))))) (H n18))))

# f4 = r17y - n3 + (r17y - n3)
f4 = (+ (- r17y n3) (- r17y n3))

# f6 = gz + gz
f6 = (+ 0.0 (+ (+ 0.0 (+ (+ 0.0 (+ 0.0 gz)) 0.0)) gz))

# f8 = 0.5*(-H(n20) - H(n20) + (K(dr14y) - H(n20))) + (0.5*(n17 - dr5y - (H(n20) - (n17 - dr5y) + (H(n20) - 1)) + (r1y - K(r1y) + r1y - H(r1y + n20))) + (r1y - 1 - H(n20)))
f8 = (+ (* 0.5 (+ (+ (- (- (- (H n20) (H n20)) (H n20)) (H n20)) 0.0) (+ (- (K dr14y) (H n20)) (- (H n20) (H n20))))) (+ (* 0.5 (+ (- (- n17 dr5y) (+ (- (H n20) (- n17 dr5y)) (- (H n20) (H (K dr14y))))) (- (+ (- r1y (K r1y)) r1y) (H (+ r1y n20))))) (- (- r1y (H (H (* 0.0 (K dr14y))))) (H n20))))

# f10 = r15y - n9 + (r15y - n9)
f10 = (+ (- r15y n9) (- r15y n9))

# f12 = gz + gz
f12 = (+ 0.0 (+ (+ 0.0 (+ (+ 0.0 (+ 0.0 gz)) 0.0)) gz))

# f14 = 0.5*r13y
f14 = (* 0.5 r13y)

# f16 = dr5y
f16 = dr5y

# f18 = r11y
f18 = (+ (+ r11y 0.0) (+ 0.0 0.0))

# f20 = r7y
f20 = (+ (+ r7y 0.0) (+ 0.0 0.0))

# f22 = 0.5*r9y
f22 = (* 0.5 r9y)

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
