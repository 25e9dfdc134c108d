# evobiped controller v1
# body: planar
# best of evobiped evolve: seed 3, generation 166, fitness 927.5824458065904, steps 9, distance 3.4228204329940914 m
# run hash cda1867d116186ff
# scored over the run's horizon then, 8 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = 0
f0 = (* (* 0.0 0.0) (* 0.0 0.0))

# f2 = 0.25*(-0.5*(-0.713347 + n0 - (dr17y - n3) + (r7y + n5 + (r7y + r7y)) + H(r11y) + (H(r11y) + (r7y + n5) + (r7y + n5) - (r7y + n5 + n0))) - n5 + (-0.5 - (-0.713347 + n0)))
f2 = (+ (* 0.25 (+ (- (* -0.5 (+ (+ (+ (- (+ -0.7133468647243553 n0) (- dr17y n3)) (+ (+ r7y n5) (+ r7y r7y))) (K (H r11y))) (- (+ (+ (H r11y) (+ r7y n5)) (+ r7y n5)) (+ (+ r7y n5) n0)))) n5) (- -0.5 (+ -0.7133468647243553 n0)))) 0.0)

# f4 = 0.5*(0.5*(0.5*ay_l) + 0.5*(0.5*(0.5*ay_l + 0.5*ay_l*(0.5*ay_l)))*(0.5*(0.5*(0.5*(0.5*(0.5*ay_l)))) + 0.5*(0.5*(0.5*(0.5*ay_l + 0.5*ay_l*(0.5*ay_l))))))
f4 = (* 0.5 (+ (+ (* 0.5 (* 0.5 ay_l)) 0.0) (* (* 0.5 (* 0.5 (+ (* 0.5 ay_l) (* (* 0.5 ay_l) (* 0.5 ay_l))))) (+ (* 0.5 (* 0.5 (* 0.5 (* 0.5 (* 0.5 ay_l))))) (* 0.5 (* 0.5 (* 0.5 (+ (* 0.5 ay_l) (* (* 0.5 ay_l) (* 0.5 ay_l))))))))))

# f6 = 1
f6 = (H (H n5))

# f8 = 0.25*(-0.5*(-0.713347 + n0 - (dr15y - n9) + (r11y + n11 + (r11y + r11y)) + H(r7y) + (H(r7y) + (r11y + n11) + (r11y + n11) - (r11y + n11 + n0))) - n11 + (-0.5 - (-0.713347 + n0)))
f8 = (+ (* 0.25 (+ (- (* -0.5 (+ (+ (+ (- (+ -0.7133468647243553 n0) (- dr15y n9)) (+ (+ r11y n11) (+ r11y r11y))) (K (H r7y))) (- (+ (+ (H r7y) (+ r11y n11)) (+ r11y n11)) (+ (+ r11y n11) n0)))) n11) (- -0.5 (+ -0.7133468647243553 n0)))) 0.0)

# f10 = 0.5*(0.5*(0.5*ay_r) + 0.5*(0.5*(0.5*ay_r + 0.5*ay_r*(0.5*ay_r)))*(0.5*(0.5*(0.5*(0.5*(0.5*ay_r)))) + 0.5*(0.5*(0.5*(0.5*ay_r + 0.5*ay_r*(0.5*ay_r))))))
f10 = (* 0.5 (+ (+ (* 0.5 (* 0.5 ay_r)) 0.0) (* (* 0.5 (* 0.5 (+ (* 0.5 ay_r) (* (* 0.5 ay_r) (* 0.5 ay_r))))) (+ (* 0.5 (* 0.5 (* 0.5 (* 0.5 (* 0.5 ay_r))))) (* 0.5 (* 0.5 (* 0.5 (+ (* 0.5 ay_r) (* (* 0.5 ay_r) (* 0.5 ay_r))))))))))

# f12 = 1
f12 = (H (H n11))

# f14 = 1
f14 = (H (H (H (H 4.0))))

# f16 = -gz
f16 = (- 0.0 gz)

# f18 = 0.5
f18 = 0.5

# f20 = 0.5
f20 = 0.5

# f22 = 1
f22 = (H (H (H (H 4.0))))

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
