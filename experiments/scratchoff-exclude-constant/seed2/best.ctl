# evobiped controller v1
# body: planar
# best of evobiped evolve: seed 2, generation 129, fitness 327.8054847273112, steps 3, distance 1.948368394423408 m
# run hash c20db8b003ec66fb
# scored over the run's horizon then, 4 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = 0
f0 = 0.0

# f2 = 0.5*(-r11y)
f2 = (* 0.5 (- (* (- r7x (* (H (+ r8x (- (* 0.5 (* 0.5 0.0)) r11y))) 0.0)) (* 0.5 0.0)) r11y))

# f4 = 0.5*(r9y*r8y*((dr14z + 1)*(r8y + r11y))*(r8y + (r8y + r11y)) - (dr14z + r8y)*(r8y + r11y)*H(r5z)*H(r5z))
f4 = (+ (* 0.5 (- (* (* (* (+ r9y 0.0) r8y) (* (+ dr14z (H (H (+ r8y r11y)))) (+ r8y r11y))) (+ r8y (+ r8y r11y))) (* (* (* (* (+ dr14z r8y) (+ r8y r11y)) (H r5z)) (H (H r5z))) (H r5z)))) 0.0)

# f6 = -8
f6 = (+ -8.0 0.0)

# f8 = 0.5*(-r7y)
f8 = (* 0.5 (- (* (- r11x (* (H (+ r12x (- (* 0.5 (* 0.5 0.0)) r7y))) 0.0)) (* 0.5 0.0)) r7y))

# f10 = 0.5*(r13y*r12y*((dr16z + 1)*(r12y + r7y))*(r12y + (r12y + r7y)) - (dr16z + r12y)*(r12y + r7y)*H(-r5z)*H(-r5z))
f10 = (+ (* 0.5 (- (* (* (* (+ r13y 0.0) r12y) (* (+ dr16z (H (H (+ r12y r7y)))) (+ r12y r7y))) (+ r12y (+ r12y r7y))) (* (* (* (* (+ dr16z r12y) (+ r12y r7y)) (H (- 0.0 r5z))) (H (H (- 0.0 r5z)))) (H (- 0.0 r5z))))) 0.0)

# f12 = -8
f12 = (+ -8.0 0.0)

# f14 = K(((K(r12z)*K(r12z) - K(r12z))*(K(r12z) - K(r12z)*K(dr2y - r12z)) - K(r12z))*K(r12z))
f14 = (K (* (- (* (- (* (K r12z) (K (K r12z))) (K r12z)) (- (K r12z) (* (K (K (K (K r12z)))) (K (- dr2y r12z))))) (K r12z)) (K r12z)))

# f16 = ax_l
f16 = ax_l

# f18 = dr5z*dr5z*dr5z
f18 = (* (* dr5z dr5z) dr5z)

# f20 = (-dr5z)*(-dr5z)*(-dr5z)
f20 = (* (* (- 0.0 dr5z) (- 0.0 dr5z)) (- 0.0 dr5z))

# f22 = K(((K(r8z)*K(r8z) - K(r8z))*(K(r8z) - K(r8z)*K(dr2y - r8z)) - K(r8z))*K(r8z))
f22 = (K (* (- (* (- (* (K r8z) (K (K r8z))) (K r8z)) (- (K r8z) (* (K (K (K (K r8z)))) (K (- dr2y r8z))))) (K r8z)) (K r8z)))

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
