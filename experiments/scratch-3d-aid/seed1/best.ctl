# evobiped controller v1
# body: 3d
# best of evobiped evolve: seed 1, generation 152, fitness 438.37131236502705, steps 4, distance 1.8444244212942051 m
# run hash 97cd4ce6c9fa4262
# scored over the run's horizon then, 4 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = 0
f0 = (* (* (* (K (* dr14z (K -0.5524402792493728))) (* (K (* (K -0.5524402792493728) (K (* 0.0 (K -0.5524402792493728))))) r7z)) ax_r) (K -0.5524402792493728))

# f2 = 0.5*((dr8y*dr14z + (dr14x - dr14z)*(dr5y - (K(dr8y) + H(dr14z)) - K(dr14z)))*K(dr14z) + (-0.778959))
f2 = (+ (* 0.5 (+ (* (+ (* dr8y dr14z) (* (- dr14x dr14z) (- (- dr5y (+ (K dr8y) (H dr14z))) (K dr14z)))) (K dr14z)) -0.7789588257497571)) 0.0)

# f4 = r11y - dr8y + (r11y - dr8y + (r11y + (r11y + (r11y - dr8y))) + (r11y + (r11y - dr8y)) + (r11y + (r11y - dr8y)) - dr8y) - dr8y + (r11y - dr8y + (r11y - dr8y))
f4 = (+ (- (+ (- r11y dr8y) (- (+ (+ (+ (- r11y dr8y) (+ r11y (+ r11y (- r11y dr8y)))) (+ r11y (- r11y dr8y))) (+ r11y (- r11y dr8y))) dr8y)) dr8y) (+ (- r11y dr8y) (- r11y dr8y)))

# f6 = dr5y + 8*(8*(dr5y + dr1y) + 8*(dr5y + dr1y))
f6 = (+ dr5y (+ (+ (+ (* 8.0 (+ (* 8.0 (+ dr5y dr1y)) (+ (* 8.0 (+ dr5y dr1y)) 0.0))) 0.0) 0.0) 0.0))

# f8 = 0.5*((dr12y*dr16z + (dr16x - dr16z)*(dr5y - (K(dr12y) + H(dr16z)) - K(dr16z)))*K(dr16z) + (-0.778959))
f8 = (+ (* 0.5 (+ (* (+ (* dr12y dr16z) (* (- dr16x dr16z) (- (- dr5y (+ (K dr12y) (H dr16z))) (K dr16z)))) (K dr16z)) -0.7789588257497571)) 0.0)

# f10 = r7y - dr12y + (r7y - dr12y + (r7y + (r7y + (r7y - dr12y))) + (r7y + (r7y - dr12y)) + (r7y + (r7y - dr12y)) - dr12y) - dr12y + (r7y - dr12y + (r7y - dr12y))
f10 = (+ (- (+ (- r7y dr12y) (- (+ (+ (+ (- r7y dr12y) (+ r7y (+ r7y (- r7y dr12y)))) (+ r7y (- r7y dr12y))) (+ r7y (- r7y dr12y))) dr12y)) dr12y) (+ (- r7y dr12y) (- r7y dr12y)))

# f12 = dr5y + 8*(8*(dr5y + dr1y) + 8*(dr5y + dr1y))
f12 = (+ dr5y (+ (+ (+ (* 8.0 (+ (* 8.0 (+ dr5y dr1y)) (+ (* 8.0 (+ dr5y dr1y)) 0.0))) 0.0) 0.0) 0.0))

# f14 = 8*(s_l + s_l + H(H(r5y) + (H(daz_l) + H(r5y) + 8) + 8*(s_l*s_l)))
f14 = (* 8.0 (+ (+ s_l s_l) (H (+ (+ (H r5y) (+ (+ (H daz_l) (H r5y)) 8.0)) (* 8.0 (* s_l s_l))))))

# f16 = dr1y + H(dr1y + dr1y + dr1y) + H(dr1y + (dr1y + dr1y) + dr1y + dr1y)
f16 = (+ (+ (+ dr1y (H (+ (+ dr1y dr1y) dr1y))) (H (+ (+ (+ dr1y (+ dr1y dr1y)) dr1y) dr1y))) 0.0)

# f18 = K(K(r13y) + H(dr1x) + K(r13y) + (K(H(dr1x) + H(dr1x) + K(r13y)) + H(dr1x) + H(dr1x))) + H(dr1x)
f18 = (+ (K (+ (+ (+ (K r13y) (H dr1x)) (K r13y)) (+ (+ (K (K (+ (+ (H dr1x) (H dr1x)) (K r13y)))) (H dr1x)) (H dr1x)))) (K (H dr1x)))

# f20 = K(K(r9y) + H(0 - dr1x) + K(r9y) + (K(H(0 - dr1x) + H(0 - dr1x) + K(r9y)) + H(0 - dr1x) + H(0 - dr1x))) + H(0 - dr1x)
f20 = (+ (K (+ (+ (+ (K r9y) (H (- 0.0 dr1x))) (K r9y)) (+ (+ (K (K (+ (+ (H (- 0.0 dr1x)) (H (- 0.0 dr1x))) (K r9y)))) (H (- 0.0 dr1x))) (H (- 0.0 dr1x))))) (K (H (- 0.0 dr1x))))

# f22 = 8*(s_r + s_r + H(H(r5y) + (H(0 - daz_r) + H(r5y) + 8) + 8*(s_r*s_r)))
f22 = (* 8.0 (+ (+ s_r s_r) (H (+ (+ (H r5y) (+ (+ (H (- 0.0 daz_r)) (H r5y)) 8.0)) (* 8.0 (* s_r s_r))))))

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

[walk.fall]
min_pelvis_height = 0.65
max_trunk_tilt = 1.0
non_foot_contact = true

[walk.steps]
min_air_time = 0.1
min_step_length = 0.05
confirm_time = 0.2

[walk.assist]
roll = 800.0
roll_damping = 80.0
yaw = 200.0
yaw_damping = 20.0
