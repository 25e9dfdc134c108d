# evobiped controller v1
# body: planar
# best of evobiped evolve: seed 4, generation 215, fitness 369.5953445778908, steps 3, distance 3.7445344577888378 m
# run hash c0af03548457dc3f
# scored over the run's horizon then, 4 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (walker::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = 0
f0 = (+ (* 2.0 (K (* (* 0.0 0.0) (K 0.0)))) 0.0)

# f2 = -8*(gz - (K(n8*(n8*n3)*(dr2y + ay_l - n8*n3*n22 + r14y)) + (K(n0) - n8*dr2y + (r14y*n22 - n8 + (H(n9) + (dr2y + ay_l)) - n8*n3*n3) + (dr2y + ay_l)))) + (K(n0) - n8*n3 - (n8*n3 + (H(n9) + (dr2y + ay_l))) + ((dr2y + ay_l)*n3 - n8*n3 + (K(n0) - n8*n3 + (r14y*n22 - n8*n3 + (H(n9) + (dr2y + ay_l)) - (K(n0) - r14y*n22 + r14y))) - n8*n3) + n8*n3*(K(n0) - n8*n3*n22 + r14y))
f2 = (+ (* -8.0 (- gz (+ (K (* (* n8 (* n8 n3)) (+ (- (+ dr2y ay_l) (* (* n8 n3) n22)) r14y))) (+ (+ (- (K n0) (* n8 dr2y)) (- (+ (- (* r14y n22) n8) (+ (H n9) (+ dr2y ay_l))) (* (* n8 n3) n3))) (+ dr2y ay_l))))) (+ (+ (- (- (K n0) (* n8 n3)) (+ (* n8 n3) (+ (H n9) (+ dr2y ay_l)))) (- (+ (- (* (+ dr2y ay_l) n3) (* n8 n3)) (+ (- (K n0) (* n8 n3)) (- (+ (- (* r14y n22) (* n8 n3)) (+ (H n9) (+ dr2y ay_l))) (+ (- (K n0) (* r14y n22)) r14y)))) (* n8 n3))) (* (* n8 n3) (+ (- (K n0) (* (* n8 n3) n22)) r14y))))

# f4 = 0
f4 = (+ (* 2.0 (* (* 8.0 (K -0.08257338391186958)) (* (K -0.08257338391186958) (K -0.08257338391186958)))) 0.0)

# f6 = n10 - s_r + 2*(4*(n10 - s_r + (dr2y + (n10 - s_r))) + (dr2y + (n10 - s_r) - 0.614652 + (H(n10 - s_r + (n10 - s_r)) - 0.614652)))
f6 = (+ (- n10 s_r) (* 2.0 (+ (+ (* 4.0 (+ (- n10 s_r) (+ dr2y (- n10 s_r)))) 0.0) (+ (- (+ dr2y (+ (- n10 s_r) 0.0)) 0.6146522139610333) (- (H (+ (- n10 s_r) (+ (- n10 s_r) 0.0))) 0.6146522139610333)))))

# f8 = -8*(gz - (K(n2*(n2*n9)*(dr2y + ay_r - n2*n9*n14 + r16y)) + (K(n0) - n2*dr2y + (r16y*n14 - n2 + (H(n3) + (dr2y + ay_r)) - n2*n9*n9) + (dr2y + ay_r)))) + (K(n0) - n2*n9 - (n2*n9 + (H(n3) + (dr2y + ay_r))) + ((dr2y + ay_r)*n9 - n2*n9 + (K(n0) - n2*n9 + (r16y*n14 - n2*n9 + (H(n3) + (dr2y + ay_r)) - (K(n0) - r16y*n14 + r16y))) - n2*n9) + n2*n9*(K(n0) - n2*n9*n14 + r16y))
f8 = (+ (* -8.0 (- gz (+ (K (* (* n2 (* n2 n9)) (+ (- (+ dr2y ay_r) (* (* n2 n9) n14)) r16y))) (+ (+ (- (K n0) (* n2 dr2y)) (- (+ (- (* r16y n14) n2) (+ (H n3) (+ dr2y ay_r))) (* (* n2 n9) n9))) (+ dr2y ay_r))))) (+ (+ (- (- (K n0) (* n2 n9)) (+ (* n2 n9) (+ (H n3) (+ dr2y ay_r)))) (- (+ (- (* (+ dr2y ay_r) n9) (* n2 n9)) (+ (- (K n0) (* n2 n9)) (- (+ (- (* r16y n14) (* n2 n9)) (+ (H n3) (+ dr2y ay_r))) (+ (- (K n0) (* r16y n14)) r16y)))) (* n2 n9))) (* (* n2 n9) (+ (- (K n0) (* (* n2 n9) n14)) r16y))))

# f10 = 0
f10 = (+ (* 2.0 (* (* 8.0 (K -0.08257338391186958)) (* (K -0.08257338391186958) (K -0.08257338391186958)))) 0.0)

# f12 = n4 - s_l + 2*(4*(n4 - s_l + (dr2y + (n4 - s_l))) + (dr2y + (n4 - s_l) - 0.614652 + (H(n4 - s_l + (n4 - s_l)) - 0.614652)))
f12 = (+ (- n4 s_l) (* 2.0 (+ (+ (* 4.0 (+ (- n4 s_l) (+ dr2y (- n4 s_l)))) 0.0) (+ (- (+ dr2y (+ (- n4 s_l) 0.0)) 0.6146522139610333) (- (H (+ (- n4 s_l) (+ (- n4 s_l) 0.0))) 0.6146522139610333)))))

# f14 = 32
f14 = (+ (* 4.0 (+ (+ 4.0 4.0) 0.0)) 0.0)

# f16 = 4*(r13y + r13y*r13y)
f16 = (+ (* 4.0 (+ (+ r13y (* 0.0 (+ r13y (+ r13y r13y)))) (* r13y r13y))) 0.0)

# f18 = 4*n19
f18 = (+ (* 4.0 n19) 0.0)

# f20 = 4*n21
f20 = (+ (* 4.0 n21) 0.0)

# f22 = 32
f22 = (+ (* 4.0 (+ (+ 4.0 4.0) 0.0)) 0.0)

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
