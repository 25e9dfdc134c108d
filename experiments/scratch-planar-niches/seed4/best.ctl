# evobiped controller v1
# body: planar
# best of evobiped evolve: seed 4, generation 84, fitness 1114.247956366595, steps 12, distance 3.490731338531756 m
# run hash 7f4ac1f1de482c74
# scored over the run's horizon then, 4 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = n2*H(n2)
f0 = (* n2 (H n2))

# f2 = r7y - dr11y + (-2.05955*(dr13y + K(n11)) + (-0.10141)) + (-0.0572208) + dr13y + (r7y - dr11y - dr11y + r7y*(0.322101*r7y + (-0.0746604)))
f2 = (+ (+ (+ (+ (+ (- r7y dr11y) (+ (* -2.059554344394483 (+ dr13y (K n11))) -0.10140994282084322)) -0.05722084122719559) dr13y) (+ (- (- r7y dr11y) dr11y) (+ (* r7y (+ (+ (* 0.3221010939882629 r7y) -0.0746603612486349) 0.0)) 0.0))) 0.0)

# f4 = (16 + H(dr7y))*(r5y*n21) + (-4)*(-4*(r15y - dr11y))
f4 = (+ (* (+ (* -4.0 -4.0) (H dr7y)) (* r5y n21)) (* -4.0 (* -4.0 (- r15y dr11y))))

# f6 = H(n15)
f6 = (H n15)

# f8 = r11y - dr7y + (-2.05955*(dr9y + K(n5)) + (-0.10141)) + (-0.0572208) + dr9y + (r11y - dr7y - dr7y + r11y*(0.322101*r11y + (-0.0746604)))
f8 = (+ (+ (+ (+ (+ (- r11y dr7y) (+ (* -2.059554344394483 (+ dr9y (K n5))) -0.10140994282084322)) -0.05722084122719559) dr9y) (+ (- (- r11y dr7y) dr7y) (+ (* r11y (+ (+ (* 0.3221010939882629 r11y) -0.0746603612486349) 0.0)) 0.0))) 0.0)

# f10 = (16 + H(dr11y))*(r5y*n19) + (-4)*(-4*(r17y - dr7y))
f10 = (+ (* (+ (* -4.0 -4.0) (H dr11y)) (* r5y n19)) (* -4.0 (* -4.0 (- r17y dr7y))))

# f12 = H(n23)
f12 = (H n23)

# f14 = H((K(day_l)*(n5 - dr1y) + K(day_l))*(K(day_l)*(day_l*(n5*(n5 - dr1y)))))
f14 = (H (+ (* (+ (* (K day_l) (- n5 dr1y)) (K day_l)) (* (K day_l) (* (+ day_l 0.0) (* n5 (- n5 dr1y))))) 0.0))

# f16 = dr14y
f16 = (+ (+ dr14y 0.0) 0.0)

# f18 = 1
f18 = (H (H (* -0.08662710124124451 (+ (* 2.0 (* -0.08662710124124451 (* 2.0 (* -0.08662710124124451 (+ (H -0.08662710124124451) 0.0))))) (* 16.0 (H -0.08662710124124451))))))

# f20 = 1
f20 = (H (H (* -0.08662710124124451 (+ (* 2.0 (* -0.08662710124124451 (* 2.0 (* -0.08662710124124451 (+ (H -0.08662710124124451) 0.0))))) (* 16.0 (H -0.08662710124124451))))))

# f22 = H((K(day_r)*(n11 - dr1y) + K(day_r))*(K(day_r)*(day_r*(n11*(n11 - dr1y)))))
f22 = (H (+ (* (+ (* (K day_r) (- n11 dr1y)) (K day_r)) (* (K day_r) (* (+ day_r 0.0) (* n11 (- n11 dr1y))))) 0.0))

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
