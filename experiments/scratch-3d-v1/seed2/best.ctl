# evobiped controller v1
# body: 3d
# best of evobiped evolve: seed 2, generation 279, fitness 806.0746650218243, steps 8, distance 3.3543688906453344 m
# run hash b9cf1ea6d176f273
# scored over the run's horizon then, 4 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (walker::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = 0
f0 = (* 0.5 (K (K (K 0.0))))

# f2 = 0.5*dr1z + (-1.08415) - K(dr16z + (-2.58769 - 0.5*dr1z)*0.542073) - (dr16z - (-1.08415))
f2 = (- (- (- (+ (+ (* 0.5 dr1z) (* -2.0 0.5420727186021004)) (* 0.0 (+ (* (* -2.0 0.5420727186021004) 0.5420727186021004) -2.0))) (K -2.0)) (K (+ dr16z (* (- (+ (* (* -2.0 0.5420727186021004) 0.5420727186021004) -2.0) (* 0.5 dr1z)) 0.5420727186021004)))) (- dr16z (* -2.0 0.5420727186021004)))

# f4 = (0 - (dr2x + r5x + r5x) - (dr2x + r5x))*(H(dax_r)*H(dr5x))*(H(ax_l*(H(dax_r)*(dr2x + r5x))) + (r1z + H(dr2x + r5x) + H(dax_r))) - K(r7y)*(H(dax_r)*H(dr5x) + (dr17y + dr16x*(H(dax_r) + dr17y + dr16x*(dr2x + r5x + r5x))))
f4 = (- (* (* (- (- (* 0.0 dax_r) (+ (+ dr2x r5x) r5x)) (+ dr2x r5x)) (* (H dax_r) (H dr5x))) (+ (H (* ax_l (* (H dax_r) (+ dr2x r5x)))) (+ (+ r1z (H (+ dr2x r5x))) (H dax_r)))) (* (K r7y) (+ (* (H dax_r) (H dr5x)) (+ (+ (* 0.0 r5x) dr17y) (* dr16x (+ (+ (H dax_r) dr17y) (* dr16x (+ (+ dr2x r5x) r5x))))))))

# f6 = H(dr15y) + 1 + (H(dr15y) + 2)
f6 = (+ (+ (+ (+ (H dr15y) 0.0) (+ (H (+ (H (+ (H (K dr15y)) 0.0)) 0.0)) 0.0)) 0.0) (+ (+ (+ (H dr15y) 0.0) (+ (H (H dr15y)) (H (H (+ (H (K dr15y)) 0.0))))) 0.0))

# f8 = 0.5*(0 - dr1z) + (-1.08415) - K(dr14z + (-2.58769 - 0.5*(0 - dr1z))*0.542073) - (dr14z - (-1.08415))
f8 = (- (- (- (+ (+ (* 0.5 (- 0.0 dr1z)) (* -2.0 0.5420727186021004)) (* 0.0 (+ (* (* -2.0 0.5420727186021004) 0.5420727186021004) -2.0))) (K -2.0)) (K (+ dr14z (* (- (+ (* (* -2.0 0.5420727186021004) 0.5420727186021004) -2.0) (* 0.5 (- 0.0 dr1z))) 0.5420727186021004)))) (- dr14z (* -2.0 0.5420727186021004)))

# f10 = (0 - (0 - dr2x + (0 - r5x) + (0 - r5x)) - (0 - dr2x + (0 - r5x)))*(H(0 - dax_l)*H(0 - dr5x))*(H((0 - ax_r)*(H(0 - dax_l)*(0 - dr2x + (0 - r5x)))) + (0 - r1z + H(0 - dr2x + (0 - r5x)) + H(0 - dax_l))) - K(r11y)*(H(0 - dax_l)*H(0 - dr5x) + (dr15y + dr14x*(H(0 - dax_l) + dr15y + dr14x*(0 - dr2x + (0 - r5x) + (0 - r5x)))))
f10 = (- (* (* (- (- (* 0.0 (- 0.0 dax_l)) (+ (+ (- 0.0 dr2x) (- 0.0 r5x)) (- 0.0 r5x))) (+ (- 0.0 dr2x) (- 0.0 r5x))) (* (H (- 0.0 dax_l)) (H (- 0.0 dr5x)))) (+ (H (* (- 0.0 ax_r) (* (H (- 0.0 dax_l)) (+ (- 0.0 dr2x) (- 0.0 r5x))))) (+ (+ (- 0.0 r1z) (H (+ (- 0.0 dr2x) (- 0.0 r5x)))) (H (- 0.0 dax_l))))) (* (K r11y) (+ (* (H (- 0.0 dax_l)) (H (- 0.0 dr5x))) (+ (+ (* 0.0 (- 0.0 r5x)) dr15y) (* dr14x (+ (+ (H (- 0.0 dax_l)) dr15y) (* dr14x (+ (+ (- 0.0 dr2x) (- 0.0 r5x)) (- 0.0 r5x)))))))))

# f12 = H(dr17y) + 1 + (H(dr17y) + 2)
f12 = (+ (+ (+ (+ (H dr17y) 0.0) (+ (H (+ (H (+ (H (K dr17y)) 0.0)) 0.0)) 0.0)) 0.0) (+ (+ (+ (H dr17y) 0.0) (+ (H (H dr17y)) (H (H (+ (H (K dr17y)) 0.0))))) 0.0))

# f14 = H(n9)
f14 = (H n9)

# f16 = dax_r - ay_r - ay_r
f16 = (- (- dax_r ay_r) ay_r)

# f18 = dr2x - r16z
f18 = (* (- dr2x r16z) (H (H (* (- dr2x r16z) (* (- r16z r16z) (H (H (H dr2x))))))))

# f20 = 0 - dr2x - r14z
f20 = (* (- (- 0.0 dr2x) r14z) (H (H (* (- (- 0.0 dr2x) r14z) (* (- r14z r14z) (H (H (H (- 0.0 dr2x)))))))))

# f22 = H(n3)
f22 = (H n3)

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
