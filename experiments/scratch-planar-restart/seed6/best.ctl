# evobiped controller v1
# body: planar
# best of evobiped evolve: seed 6, generation 283, fitness 784.0615528206212, steps 9, distance 2.827453462180052 m
# run hash 8d12443b86404b25
# scored over the run's horizon then, 8 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = 0.5*H(r7y) + 0.5*H(r7y) + 0.5*(H(r7y) - r7y)
f0 = (+ (+ (+ (* 0.5 (H r7y)) (* 0.5 (H r7y))) (+ (* 0.5 (+ 0.0 (- (H r7y) r7y))) 0.0)) 0.0)

# f2 = -2*((r2y + r11y)*((r2y + r11y)*(1 + (r11y + r9y - r11y - day_l)) + H(K((day_l + r11y)*(r11y + r9y) - (r11y + r9y)) - (r11y + r9y - r11y))))
f2 = (* -2.0 (* (+ r2y r11y) (+ (* (+ r2y r11y) (+ (H (K (K (+ r11y r9y)))) (- (- (+ r11y r9y) r11y) day_l))) (H (- (K (- (* (+ day_l r11y) (+ r11y r9y)) (+ r11y r9y))) (- (+ r11y r9y) r11y))))))

# f4 = 0
f4 = (* 0.0 (* 0.0 (* 0.0 (* 0.0 (* 0.0 (* 0.0 (* 0.0 r13y)))))))

# f6 = K(K(dr7y)*(K(dr7y)*dr7y*(dr7y*dr7y))*((K(dr7y) + K(dr7y))*dr7y*dr7y))*dr7y
f6 = (* (K (* (* (K dr7y) (* (* (K dr7y) dr7y) (* dr7y dr7y))) (* (+ (* (+ (K dr7y) (K dr7y)) dr7y) 0.0) dr7y))) dr7y)

# f8 = -2*((r2y + r7y)*((r2y + r7y)*(1 + (r7y + r13y - r7y - day_r)) + H(K((day_r + r7y)*(r7y + r13y) - (r7y + r13y)) - (r7y + r13y - r7y))))
f8 = (* -2.0 (* (+ r2y r7y) (+ (* (+ r2y r7y) (+ (H (K (K (+ r7y r13y)))) (- (- (+ r7y r13y) r7y) day_r))) (H (- (K (- (* (+ day_r r7y) (+ r7y r13y)) (+ r7y r13y))) (- (+ r7y r13y) r7y))))))

# f10 = 0
f10 = (* 0.0 (* 0.0 (* 0.0 (* 0.0 (* 0.0 (* 0.0 (* 0.0 r9y)))))))

# f12 = K(K(dr11y)*(K(dr11y)*dr11y*(dr11y*dr11y))*((K(dr11y) + K(dr11y))*dr11y*dr11y))*dr11y
f12 = (* (K (* (* (K dr11y) (* (* (K dr11y) dr11y) (* dr11y dr11y))) (* (+ (* (+ (K dr11y) (K dr11y)) dr11y) 0.0) dr11y))) dr11y)

# f14 = 6
f14 = (+ (+ (+ 2.0 0.0) 0.0) (+ (+ 2.0 2.0) 0.0))

# f16 = 0
f16 = (* dr14y 0.0)

# f18 = 0
f18 = (* 0.5 (* (* 0.5 (* (* 0.0 0.0) dr13y)) dr13y))

# f20 = 0
f20 = (* 0.5 (* (* 0.5 (* (* 0.0 0.0) dr9y)) dr9y))

# f22 = 6
f22 = (+ (+ (+ 2.0 0.0) 0.0) (+ (+ 2.0 2.0) 0.0))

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
