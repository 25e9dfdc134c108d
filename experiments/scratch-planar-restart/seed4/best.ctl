# evobiped controller v1
# body: planar
# best of evobiped evolve: seed 4, generation 137, fitness 573.1341873968414, steps 5, distance 4.051664234549801 m
# run hash 7b6fa6a0282dfc77
# scored over the run's horizon then, 4 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = -0
f0 = (* -0.5 0.0)

# f2 = K(-2 + n16 + (dr2y + ay_l)) + (K(n0) - n8*n3 + (-2 + n16)) + (-2 + (K(n8) + (-2 + H(n5) + (dr2y + ay_l) + r8y) + (-2 + (dr2y + ay_l + (-2 + n16 + (dr2y + ay_l))))) + (K(-2 + n16) + (gz + (-2 + n16 + (dr2y + ay_l) + (-2 + n16 + dr2y))))) + (K((-2 + n16 + (dr2y + ay_l) + (-2 + n16 + (-2 + n16) + (dr2y + ay_l)) + (-4))*ay_l) + (K(-2 + n16 + (H(n9) - r8y*r14y)) - n8*n3 + (-2 + r8y*r14y + (dr2y + ay_l))) + (-2 + (K(n8) + (-2)) + n22 + (K(K(H(n9) - r8y*r14y - ay_l)*(gz + (-2 + n16 + (dr2y + ay_l) + (-2 + n16 + dr2y)))) + (-2 + n16 + (K(n8) + (-2 + n16 + (dr2y + ay_l) + (-2 + n16 + dr2y))) + (-2 + n16 + dr2y)))))
f2 = (+ (+ (+ (K (K (+ (+ -2.0 n16) (+ dr2y ay_l)))) (+ (- (K n0) (* n8 n3)) (+ -2.0 n16))) (+ (+ -2.0 (+ (+ (K n8) (+ (+ (+ -2.0 (H n5)) (+ dr2y ay_l)) r8y)) (+ -2.0 (+ (+ dr2y ay_l) (+ (+ -2.0 n16) (+ dr2y ay_l)))))) (+ (K (+ -2.0 n16)) (+ gz (+ (+ (+ -2.0 n16) (+ dr2y ay_l)) (+ (+ -2.0 n16) dr2y)))))) (+ (+ (K (* (+ (+ (+ (+ -2.0 n16) (+ dr2y ay_l)) (+ (+ (+ -2.0 n16) (+ -2.0 n16)) (+ dr2y ay_l))) (+ -2.0 -2.0)) ay_l)) (+ (- (K (+ (+ -2.0 n16) (- (H n9) (* r8y r14y)))) (* n8 n3)) (+ (+ -2.0 (* r8y r14y)) (+ dr2y ay_l)))) (+ (+ (+ -2.0 (+ (K n8) -2.0)) n22) (+ (K (* (K (- (- (H n9) (* r8y r14y)) ay_l)) (+ gz (+ (+ (+ -2.0 n16) (+ dr2y ay_l)) (+ (+ -2.0 n16) dr2y))))) (+ (+ (+ -2.0 n16) (+ (K n8) (+ (+ (+ -2.0 n16) (+ dr2y ay_l)) (+ (+ -2.0 n16) dr2y)))) (+ (+ -2.0 n16) dr2y))))))

# f4 = 0
f4 = (* (* r1y 0.0) (* (* (K -0.08257338391186958) r1y) (* (* r1y 0.0) (* r1y (* (* (K -0.08257338391186958) r1y) (* (* r1y 0.0) (* r1y -0.08257338391186958)))))))

# f6 = K(r7y)
f6 = (K r7y)

# f8 = K(-2 + n17 + (dr2y + ay_r)) + (K(n0) - n2*n9 + (-2 + n17)) + (-2 + (K(n2) + (-2 + H(n11) + (dr2y + ay_r) + r12y) + (-2 + (dr2y + ay_r + (-2 + n17 + (dr2y + ay_r))))) + (K(-2 + n17) + (gz + (-2 + n17 + (dr2y + ay_r) + (-2 + n17 + dr2y))))) + (K((-2 + n17 + (dr2y + ay_r) + (-2 + n17 + (-2 + n17) + (dr2y + ay_r)) + (-4))*ay_r) + (K(-2 + n17 + (H(n3) - r12y*r16y)) - n2*n9 + (-2 + r12y*r16y + (dr2y + ay_r))) + (-2 + (K(n2) + (-2)) + n14 + (K(K(H(n3) - r12y*r16y - ay_r)*(gz + (-2 + n17 + (dr2y + ay_r) + (-2 + n17 + dr2y)))) + (-2 + n17 + (K(n2) + (-2 + n17 + (dr2y + ay_r) + (-2 + n17 + dr2y))) + (-2 + n17 + dr2y)))))
f8 = (+ (+ (+ (K (K (+ (+ -2.0 n17) (+ dr2y ay_r)))) (+ (- (K n0) (* n2 n9)) (+ -2.0 n17))) (+ (+ -2.0 (+ (+ (K n2) (+ (+ (+ -2.0 (H n11)) (+ dr2y ay_r)) r12y)) (+ -2.0 (+ (+ dr2y ay_r) (+ (+ -2.0 n17) (+ dr2y ay_r)))))) (+ (K (+ -2.0 n17)) (+ gz (+ (+ (+ -2.0 n17) (+ dr2y ay_r)) (+ (+ -2.0 n17) dr2y)))))) (+ (+ (K (* (+ (+ (+ (+ -2.0 n17) (+ dr2y ay_r)) (+ (+ (+ -2.0 n17) (+ -2.0 n17)) (+ dr2y ay_r))) (+ -2.0 -2.0)) ay_r)) (+ (- (K (+ (+ -2.0 n17) (- (H n3) (* r12y r16y)))) (* n2 n9)) (+ (+ -2.0 (* r12y r16y)) (+ dr2y ay_r)))) (+ (+ (+ -2.0 (+ (K n2) -2.0)) n14) (+ (K (* (K (- (- (H n3) (* r12y r16y)) ay_r)) (+ gz (+ (+ (+ -2.0 n17) (+ dr2y ay_r)) (+ (+ -2.0 n17) dr2y))))) (+ (+ (+ -2.0 n17) (+ (K n2) (+ (+ (+ -2.0 n17) (+ dr2y ay_r)) (+ (+ -2.0 n17) dr2y)))) (+ (+ -2.0 n17) dr2y))))))

# f10 = 0
f10 = (* (* r1y 0.0) (* (* (K -0.08257338391186958) r1y) (* (* r1y 0.0) (* r1y (* (* (K -0.08257338391186958) r1y) (* (* r1y 0.0) (* r1y -0.08257338391186958)))))))

# f12 = K(r11y)
f12 = (K r11y)

# f14 = (n5 + n5 + (n5 + n5))*((n5 + n5)*(n5 + n5*n5)*n5 + n5*n2)
f14 = (* (+ (+ (+ n5 0.0) n5) (+ n5 n5)) (+ (+ 0.0 (* (* (+ n5 (+ 0.0 n5)) (+ 0.0 (+ n5 (* (+ 0.0 n5) (+ 0.0 n5))))) (+ n5 0.0))) (* (+ 0.0 n5) n2)))

# f16 = r13y + (r13y + (r13y + (r13y + r13y + (r13y + r13y) + r13y) + (r13y + r13y)) + r13y + r13y + (r13y + (r13y + r13y + (r13y + r13y) + r13y) + r13y))
f16 = (+ r13y (+ (+ (+ (+ r13y (+ (+ r13y (+ (+ (+ r13y r13y) (+ r13y r13y)) r13y)) (+ r13y r13y))) r13y) r13y) (+ (+ r13y (+ (+ (+ r13y r13y) (+ r13y r13y)) r13y)) r13y)))

# f18 = 0.5
f18 = (+ 0.5 0.0)

# f20 = 0.5
f20 = (+ 0.5 0.0)

# f22 = (n11 + n11 + (n11 + n11))*((n11 + n11)*(n11 + n11*n11)*n11 + n11*n8)
f22 = (* (+ (+ (+ n11 0.0) n11) (+ n11 n11)) (+ (+ 0.0 (* (* (+ n11 (+ 0.0 n11)) (+ 0.0 (+ n11 (* (+ 0.0 n11) (+ 0.0 n11))))) (+ n11 0.0))) (* (+ 0.0 n11) n8)))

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
