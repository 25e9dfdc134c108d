# evobiped controller v1
# body: 3d
# best unaided group of evobiped evolve (the latest generation at full length): seed 1, generation 287, fitness 227.08908732016985, steps 2, distance 1.215408732017092 m
# run hash de1be2028f3d28d8
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = 0.0447381
f0 = (* (+ 1.3765308243775334 (* -0.7365274663737532 1.3765308243775334)) (* 0.5 (+ 1.3765308243775334 (* -0.7365274663737532 (+ 1.3765308243775334 (* (* (+ 1.3765308243775334 (* -0.7365274663737532 1.3765308243775334)) (* 0.5 1.3765308243775334)) (* (+ 1.3765308243775334 (+ 1.3765308243775334 (* -0.7365274663737532 1.3765308243775334))) (+ 1.3765308243775334 (* -0.7365274663737532 1.3765308243775334)))))))))

# f2 = -0.32311*(dr11y + K(dr11y)) + K(dr11y + r16y)*(-0.32311)*(-0.32311) + (-0.107861)*(-0.107861*((dr11y + r16y + r16y)*(-0.32311*dr11y + (dr11y + r16y))*K(dr11y + r16y - (dr11y + r16y)*dr11y))*(dr11y + r16y - (dr11y + (-0.107861))))
f2 = (+ (+ (* -0.32310984819875843 (+ dr11y (K dr11y))) (* (* (K (+ dr11y r16y)) -0.32310984819875843) -0.32310984819875843)) (* -0.10786143206721566 (* (* -0.10786143206721566 (* (* (+ (+ dr11y r16y) r16y) (+ (* -0.32310984819875843 dr11y) (+ dr11y r16y))) (K (- (+ dr11y r16y) (* (+ dr11y r16y) dr11y))))) (- (+ dr11y r16y) (+ dr11y -0.10786143206721566)))))

# f4 = 0.341887*(n12*n12)*n12
f4 = (* (* 0.34188746690829486 (* n12 n12)) n12)

# f6 = -1.57944
f6 = (+ -0.7897210882900495 -0.7897210882900495)

# f8 = -0.32311*(dr7y + K(dr7y)) + K(dr7y + r14y)*(-0.32311)*(-0.32311) + (-0.107861)*(-0.107861*((dr7y + r14y + r14y)*(-0.32311*dr7y + (dr7y + r14y))*K(dr7y + r14y - (dr7y + r14y)*dr7y))*(dr7y + r14y - (dr7y + (-0.107861))))
f8 = (+ (+ (* -0.32310984819875843 (+ dr7y (K dr7y))) (* (* (K (+ dr7y r14y)) -0.32310984819875843) -0.32310984819875843)) (* -0.10786143206721566 (* (* -0.10786143206721566 (* (* (+ (+ dr7y r14y) r14y) (+ (* -0.32310984819875843 dr7y) (+ dr7y r14y))) (K (- (+ dr7y r14y) (* (+ dr7y r14y) dr7y))))) (- (+ dr7y r14y) (+ dr7y -0.10786143206721566)))))

# f10 = 0.341887*(n6*n6)*n6
f10 = (* (* 0.34188746690829486 (* n6 n6)) n6)

# f12 = -1.57944
f12 = (+ -0.7897210882900495 -0.7897210882900495)

# f14 = r7x
f14 = r7x

# f16 = -71
f16 = (* 2.0 (+ (* 2.0 (+ (* 2.0 (+ -0.5 (* 2.0 (* 2.0 (* 2.0 (+ -0.5 -0.5)))))) -0.5)) -0.5))

# f18 = 0.5
f18 = 0.5

# f20 = 0.5
f20 = 0.5

# f22 = r11x
f22 = r11x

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
