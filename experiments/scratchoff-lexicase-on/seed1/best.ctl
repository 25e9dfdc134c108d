# evobiped controller v1
# body: planar
# best of evobiped evolve: seed 1, generation 37, fitness 292.2792431276988, steps 3, distance 1.483275157219117 m
# run hash cb9f8e11119559e7
# scored over the run's horizon then, 4 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = -2*(K(dr9y) - K(dr1y - n9 + (n11 - dr13y) + (dr1y - n9)))
f0 = (+ (* -2.0 (- (K dr9y) (K (+ (+ (- dr1y n9) (- n11 dr13y)) (- dr1y n9))))) 0.0)

# f2 = -8*K(r5y) + (-8*K(r5y) + (-8)*K(r5y))
f2 = (+ (* -8.0 (K r5y)) (+ (* -8.0 (K r5y)) (* -8.0 (K r5y))))

# f4 = -2*((dr14y*n3 - (ay_r + n18 + n18) - (ay_r + n18))*((r14y - day_r)*(r5y*day_l))*H(r5y)*(-0.695391*dr11y + 1 + (H(n6) - (ay_r + n18)) + ((gx - gz)*n6 - H(r5y))))
f4 = (+ (* -2.0 (* (* (* (- (- (* dr14y n3) (+ (+ ay_r n18) n18)) (+ ay_r n18)) (* (- r14y day_r) (* r5y day_l))) (K (H r5y))) (+ (+ (+ (* -0.6953909290078417 dr11y) (H 0.3843479910691363)) (- (H n6) (+ ay_r n18))) (- (* (- gx gz) n6) (K (H r5y)))))) 0.0)

# f6 = -2*K(n3*H(dr16y) - (H(dr5y + n3) + (dr11y + ay_l)*(s_l + dr16y)) + (H(dr11y + ay_l) + (dr11y + ay_l)*(s_l + dr16y)) + (H(dr5y + n3) + (dr11y + ay_l)*(s_l + dr16y)))
f6 = (+ (* -2.0 (K (+ (+ (- (* n3 (H dr16y)) (+ (H (+ dr5y n3)) (* (+ dr11y ay_l) (+ s_l dr16y)))) (+ (H (+ dr11y ay_l)) (* (+ dr11y ay_l) (+ s_l dr16y)))) (+ (H (+ dr5y n3)) (* (+ dr11y ay_l) (+ s_l dr16y)))))) 0.0)

# f8 = -8*K(r5y) + (-8*K(r5y) + (-8)*K(r5y))
f8 = (+ (* -8.0 (K r5y)) (+ (* -8.0 (K r5y)) (* -8.0 (K r5y))))

# f10 = -2*((dr16y*n9 - (ay_l + n20 + n20) - (ay_l + n20))*((r16y - day_l)*(r5y*day_r))*H(r5y)*(-0.695391*dr7y + 1 + (H(n12) - (ay_l + n20)) + ((gx - gz)*n12 - H(r5y))))
f10 = (+ (* -2.0 (* (* (* (- (- (* dr16y n9) (+ (+ ay_l n20) n20)) (+ ay_l n20)) (* (- r16y day_l) (* r5y day_r))) (K (H r5y))) (+ (+ (+ (* -0.6953909290078417 dr7y) (H 0.3843479910691363)) (- (H n12) (+ ay_l n20))) (- (* (- gx gz) n12) (K (H r5y)))))) 0.0)

# f12 = -2*K(n9*H(dr14y) - (H(dr5y + n9) + (dr7y + ay_r)*(s_r + dr14y)) + (H(dr7y + ay_r) + (dr7y + ay_r)*(s_r + dr14y)) + (H(dr5y + n9) + (dr7y + ay_r)*(s_r + dr14y)))
f12 = (+ (* -2.0 (K (+ (+ (- (* n9 (H dr14y)) (+ (H (+ dr5y n9)) (* (+ dr7y ay_r) (+ s_r dr14y)))) (+ (H (+ dr7y ay_r)) (* (+ dr7y ay_r) (+ s_r dr14y)))) (+ (H (+ dr5y n9)) (* (+ dr7y ay_r) (+ s_r dr14y)))))) 0.0)

# f14 = 0.739022*day_r
f14 = (* 0.7390218862663158 day_r)

# f16 = -2*K(H(dr13y - n12) - (K(dr16y) + dr16y) - H(H(n12)*(H(dr13y - n12) - (K(dr16y) + dr16y) - H(H(n12)*H(n12)))))
f16 = (+ (* -2.0 (K (- (- (H (- dr13y n12)) (+ (K dr16y) dr16y)) (H (* (H n12) (- (- (H (- dr13y n12)) (+ (K dr16y) dr16y)) (H (* (H n12) (H n12))))))))) 0.0)

# f18 = 4
f18 = (+ (* -2.0 -2.0) 0.0)

# f20 = 4
f20 = (+ (* -2.0 -2.0) 0.0)

# f22 = 0.739022*day_l
f22 = (* 0.7390218862663158 day_l)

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
