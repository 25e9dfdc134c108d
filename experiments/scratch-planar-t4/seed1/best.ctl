# evobiped controller v1
# body: planar
# best of evobiped evolve: seed 1, generation 126, fitness 548.1689323496745, steps 5, distance 2.885999931702714 m
# run hash 023e90e79b72b163
# scored over the run's horizon then, 4 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = 0
f0 = (* (K 0.0) (K 0.0))

# f2 = 0.5*(-0.5*dr12y - 1)
f2 = (+ (* 0.5 (- (- (* -0.5 dr12y) (H (H n20))) (* n20 (- (* 8.0 (- (* (* -2.0 0.0) ay_r) (* 0.0 (H n20)))) (* (* (H (H (* -0.5 dr12y))) 0.0) (* (* (K (* -0.5 dr12y)) 0.0) ay_r)))))) 0.0)

# f4 = n1*r13y
f4 = (- (* n1 r13y) (* (* 0.0 (- (* n1 (* (* n1 r13y) 0.0)) (- (* 0.0 0.0) (* (- (* n1 r13y) (* (* n1 r13y) (* 0.0 (* n1 r13y)))) (* 1.5320492105825014 0.0))))) 1.5320492105825014))

# f6 = 0.5*(s_l + (r13y + s_l*(s_l*r13y)) + (s_l + s_l*(s_l*r13y + s_l*s_l) + s_l + (s_l*(s_l*r13y) + s_l*(s_l*r13y)*s_l)))
f6 = (+ (* 0.5 (+ (+ s_l (+ r13y (* s_l (* s_l r13y)))) (+ (+ (+ (+ s_l (* s_l (+ (* s_l r13y) (* s_l s_l)))) s_l) 0.0) (+ (+ (* s_l (* s_l r13y)) (* (* s_l (* s_l r13y)) s_l)) 0.0)))) 0.0)

# f8 = 0.5*(-0.5*dr8y - 1)
f8 = (+ (* 0.5 (- (- (* -0.5 dr8y) (H (H n18))) (* n18 (- (* 8.0 (- (* (* -2.0 0.0) ay_l) (* 0.0 (H n18)))) (* (* (H (H (* -0.5 dr8y))) 0.0) (* (* (K (* -0.5 dr8y)) 0.0) ay_l)))))) 0.0)

# f10 = n1*r9y
f10 = (- (* n1 r9y) (* (* 0.0 (- (* n1 (* (* n1 r9y) 0.0)) (- (* 0.0 0.0) (* (- (* n1 r9y) (* (* n1 r9y) (* 0.0 (* n1 r9y)))) (* 1.5320492105825014 0.0))))) 1.5320492105825014))

# f12 = 0.5*(s_r + (r9y + s_r*(s_r*r9y)) + (s_r + s_r*(s_r*r9y + s_r*s_r) + s_r + (s_r*(s_r*r9y) + s_r*(s_r*r9y)*s_r)))
f12 = (+ (* 0.5 (+ (+ s_r (+ r9y (* s_r (* s_r r9y)))) (+ (+ (+ (+ s_r (* s_r (+ (* s_r r9y) (* s_r s_r)))) s_r) 0.0) (+ (+ (* s_r (* s_r r9y)) (* (* s_r (* s_r r9y)) s_r)) 0.0)))) 0.0)

# f14 = K(n18) + n18
f14 = (+ (K n18) n18)

# f16 = H(gz)
f16 = (H (+ gz 0.0))

# f18 = 0.5*(n6*n16*(n18*n18*n16))
f18 = (+ (* 0.5 (* (* n6 n16) (* (* n18 n18) n16))) 0.0)

# f20 = 0.5*(n12*n17*(n20*n20*n17))
f20 = (+ (* 0.5 (* (* n12 n17) (* (* n20 n20) n17))) 0.0)

# f22 = K(n20) + n20
f22 = (+ (K n20) n20)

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
