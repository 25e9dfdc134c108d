# evobiped controller v1
# body: 3d
# best of evobiped evolve: seed 1, generation 194, fitness 4097.540864081728, steps 38, distance 20.750598342745175 m
# run hash de1be2028f3d28d8
# scored over the run's horizon then, 16 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = -2.02771
f0 = (+ (* -0.7365274663737532 1.3765308243775334) (* -0.7365274663737532 1.3765308243775334))

# f2 = -0.32311*(dr11y + K(dr11y + r16y)*((K(-0.32311*dr11y) - az_l*s_l)*(dr11y + r16y)) - r16y) + K(az_l*s_l)*(-0.32311)
f2 = (+ (+ (* -0.32310984819875843 (- (+ dr11y (* (K (- (+ dr11y r16y) (- (+ dr11y r16y) (+ dr11y r16y)))) (* (- (K (* -0.32310984819875843 dr11y)) (* az_l s_l)) (+ dr11y r16y)))) r16y)) (* (K (* az_l s_l)) -0.32310984819875843)) (* -0.10786143206721566 (* (* (+ (* -0.32310984819875843 dr11y) r16y) (- (+ dr11y r16y) (+ dr11y r16y))) (* (+ dr11y (* (K (- (+ dr11y r16y) (- (* az_l s_l) (+ dr11y r16y)))) (* (+ dr11y (+ dr11y r16y)) s_l))) (+ dr11y (* (K (- (+ dr11y r16y) (+ dr11y r16y))) (* az_l s_l)))))))

# f4 = 0.341887*(n12*(0.341887*n12))*n12 + 0.341887
f4 = (+ (* (* 0.34188746690829486 (* n12 (* 0.34188746690829486 n12))) n12) 0.34188746690829486)

# f6 = -11.8095
f6 = (+ (+ (+ (+ -0.7897210882900495 (+ (+ (+ -0.7897210882900495 -0.7897210882900495) -0.7897210882900495) -0.7897210882900495)) (+ -0.7897210882900495 -0.7897210882900495)) (+ -0.7715619573366633 -0.7715619573366633)) (+ (+ (+ (+ (+ -0.7897210882900495 -0.7897210882900495) -0.7897210882900495) -0.7897210882900495) -0.7897210882900495) -0.7897210882900495))

# f8 = -0.32311*(dr7y + K(dr7y + r14y)*((K(-0.32311*dr7y) - (-az_r)*s_r)*(dr7y + r14y)) - r14y) + K((-az_r)*s_r)*(-0.32311)
f8 = (+ (+ (* -0.32310984819875843 (- (+ dr7y (* (K (- (+ dr7y r14y) (- (+ dr7y r14y) (+ dr7y r14y)))) (* (- (K (* -0.32310984819875843 dr7y)) (* (- 0.0 az_r) s_r)) (+ dr7y r14y)))) r14y)) (* (K (* (- 0.0 az_r) s_r)) -0.32310984819875843)) (* -0.10786143206721566 (* (* (+ (* -0.32310984819875843 dr7y) r14y) (- (+ dr7y r14y) (+ dr7y r14y))) (* (+ dr7y (* (K (- (+ dr7y r14y) (- (* (- 0.0 az_r) s_r) (+ dr7y r14y)))) (* (+ dr7y (+ dr7y r14y)) s_r))) (+ dr7y (* (K (- (+ dr7y r14y) (+ dr7y r14y))) (* (- 0.0 az_r) s_r)))))))

# f10 = 0.341887*(n6*(0.341887*n6))*n6 + 0.341887
f10 = (+ (* (* 0.34188746690829486 (* n6 (* 0.34188746690829486 n6))) n6) 0.34188746690829486)

# f12 = -11.8095
f12 = (+ (+ (+ (+ -0.7897210882900495 (+ (+ (+ -0.7897210882900495 -0.7897210882900495) -0.7897210882900495) -0.7897210882900495)) (+ -0.7897210882900495 -0.7897210882900495)) (+ -0.7715619573366633 -0.7715619573366633)) (+ (+ (+ (+ (+ -0.7897210882900495 -0.7897210882900495) -0.7897210882900495) -0.7897210882900495) -0.7897210882900495) -0.7897210882900495))

# f14 = r7x
f14 = r7x

# f16 = -0.5
f16 = -0.5

# f18 = 5.06317
f18 = 5.063173761937984

# f20 = 5.06317
f20 = 5.063173761937984

# f22 = r11x
f22 = r11x

[walk]
seconds = 16.0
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
roll = 500.0
roll_damping = 50.0
yaw = 125.0
yaw_damping = 12.5
joints = 1000.0
joints_damping = 25.0
pitch = 500.0
pitch_damping = 50.0
