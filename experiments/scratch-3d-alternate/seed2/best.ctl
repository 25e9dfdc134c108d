# evobiped controller v1
# body: 3d
# best of evobiped evolve: seed 2, generation 213, fitness 673.6259009810323, steps 6, distance 4.1200900981029775 m
# run hash c30d9625b39bbc4f
# scored over the run's horizon then, 4 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = -4*dr5y + r15y + (-4)*dr5y + (-4*dr5y + (-4)*dr5y)
f0 = (+ (+ (+ (+ (+ (+ (* -4.0 dr5y) 0.0) r15y) 0.0) (* -4.0 dr5y)) 0.0) (+ (+ (* -4.0 dr5y) 0.0) (* -4.0 dr5y)))

# f2 = 0
f2 = (* 0.0 (* (* 0.0 (* 0.0 (* 0.0 (* 0.0 (* (* 0.0 0.0) 0.0))))) 0.0))

# f4 = 0
f4 = (* 0.0 0.0)

# f6 = dr2x + H(0.5*r1y)*r1y + (-2)*(dr2x + (dr2x + dr2x - 1 - 0.974312 - H(dr2x + dr2x + (dr2x + dr2x) - H(dr2x + dr2x)))*r1y - H(0.5*r1y))
f6 = (+ (+ dr2x (* (H (* 0.5 r1y)) r1y)) (* -2.0 (- (+ dr2x (* (- (- (- (+ dr2x dr2x) (H (H 0.9743118098673338))) 0.9743118098673338) (H (- (+ (+ dr2x dr2x) (+ dr2x dr2x)) (H (+ dr2x dr2x))))) r1y)) (H (* 0.5 r1y)))))

# f8 = 0
f8 = (* 0.0 (* (* 0.0 (* 0.0 (* 0.0 (* 0.0 (* (* 0.0 0.0) 0.0))))) 0.0))

# f10 = 0
f10 = (* 0.0 0.0)

# f12 = -dr2x + H(0.5*r1y)*r1y + (-2)*(-dr2x + (-dr2x + (-dr2x) - 1 - 0.974312 - H(-dr2x + (-dr2x) + (-dr2x + (-dr2x)) - H(-dr2x + (-dr2x))))*r1y - H(0.5*r1y))
f12 = (+ (+ (- 0.0 dr2x) (* (H (* 0.5 r1y)) r1y)) (* -2.0 (- (+ (- 0.0 dr2x) (* (- (- (- (+ (- 0.0 dr2x) (- 0.0 dr2x)) (H (H 0.9743118098673338))) 0.9743118098673338) (H (- (+ (+ (- 0.0 dr2x) (- 0.0 dr2x)) (+ (- 0.0 dr2x) (- 0.0 dr2x))) (H (+ (- 0.0 dr2x) (- 0.0 dr2x)))))) r1y)) (H (* 0.5 r1y)))))

# f14 = 1
f14 = (H (H (H r16y)))

# f16 = dr2x
f16 = dr2x

# f18 = dr5x + dr5x
f18 = (+ dr5x dr5x)

# f20 = -dr5x + (-dr5x)
f20 = (+ (- 0.0 dr5x) (- 0.0 dr5x))

# f22 = 1
f22 = (H (H (H r14y)))

[initial]
alternate = 0.7189437403726493
angles = [["hip_r_flex", 0.2], ["knee_r_flex", 0.05], ["hip_l_flex", -0.15], ["knee_l_flex", 0.1]]
flat_feet = true
forward_speed = 0.3
lateral_speed = 0.0

[walk]
dt = 0.0005
seconds = 4.0
stop_after_steps = 0

[walk.assist]
roll = 0.0
roll_damping = 0.0
yaw = 0.0
yaw_damping = 0.0

[walk.fall]
max_trunk_tilt = 1.0
min_pelvis_height = 0.65
non_foot_contact = true

[walk.fitness]
distance = 10.0
energy = 0.0
steps = 100.0
time = 0.0

[walk.objective]
distance = 10.0
energy = 0.0
kind = "forward"
min_progress = 0.3
speed = 100.0
speed_max = 1.4
speed_min = 0.8
speed_over = 250.0
step = 100.0
survival = 0.0
time = 10.0

[walk.steps]
confirm_time = 0.2
min_air_time = 0.1
min_step_length = 0.05
