# evobiped controller v1
# body: planar
# best of evobiped evolve: seed 3, generation 236, fitness 777.8546142772886, steps 7, distance 3.6619167484150053 m
# run hash bd7cfcebc96ee41f
# symmetric run: the partner networks are the evolved ones mirrored (walker::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = -3.30283 + (n0 - (K(n0) + (-2.34053)) + (n0 + (-4)) + (-1.33207)*H(-0.64835 + n0) + (-3.30283) + 2)
f0 = (+ (+ -2.0524188728429547 -1.250407979824413) (+ (+ (+ (+ (- n0 (+ (K n0) (+ -0.7097796310282207 -1.630750926894948))) (+ n0 (+ -2.0 -2.0))) (* -1.332073297728006 (H (+ -0.6483501631200548 n0)))) (+ -2.0524188728429547 -1.250407979824413)) (+ (H (* -3.344638810505674 -1.6646600180004187)) (H (K n0)))))

# f2 = -0
f2 = (* -0.2132745830013397 (+ (* 0.7180781923884048 (* -0.7874370125480343 (* (* (* -0.25717710655013953 (H -0.3755732134532978)) (K n19)) (H -0.3755732134532978)))) 0.0))

# f4 = n1 + ay_r - (n1 + ay_r + (n1*(K(r15y + ay_r)*ay_r) + ay_r) + n1) - (ay_r + (n1 + ay_r) + n1)
f4 = (- (- (+ n1 ay_r) (+ (+ (+ n1 ay_r) (+ (* n1 (* (K (+ r15y ay_r)) ay_r)) ay_r)) n1)) (+ (+ ay_r (+ n1 ay_r)) n1))

# f6 = H(K(n11)*H(day_l*dr13y))*(-481.416*(K(dr13y) + dr13y*n23) + (-0.204059) + (-481.416*(K(dr13y) + dr13y*n23) + (dr5y + H(K(dr13y) + n11) + (n11 + dr7y)*(n11 + (K(dr13y) + day_l*r17y))))*K(r17y) + H(K(dr13y) + n11)*H(day_l*r17y))
f6 = (* (H (* (K n11) (H (* day_l dr13y)))) (+ (+ (+ (* -481.41568224777114 (+ (K dr13y) (* dr13y n23))) -0.2040591856860372) (* (+ (* -481.41568224777114 (+ (K dr13y) (* dr13y n23))) (+ (+ dr5y (H (+ (K dr13y) n11))) (* (+ n11 dr7y) (+ n11 (+ (K dr13y) (* day_l r17y)))))) (K r17y))) (* (H (+ (K dr13y) n11)) (H (* day_l r17y)))))

# f8 = -0
f8 = (* -0.2132745830013397 (+ (* 0.7180781923884048 (* -0.7874370125480343 (* (* (* -0.25717710655013953 (H -0.3755732134532978)) (K n21)) (H -0.3755732134532978)))) 0.0))

# f10 = n1 + ay_l - (n1 + ay_l + (n1*(K(r17y + ay_l)*ay_l) + ay_l) + n1) - (ay_l + (n1 + ay_l) + n1)
f10 = (- (- (+ n1 ay_l) (+ (+ (+ n1 ay_l) (+ (* n1 (* (K (+ r17y ay_l)) ay_l)) ay_l)) n1)) (+ (+ ay_l (+ n1 ay_l)) n1))

# f12 = H(K(n5)*H(day_r*dr9y))*(-481.416*(K(dr9y) + dr9y*n15) + (-0.204059) + (-481.416*(K(dr9y) + dr9y*n15) + (dr5y + H(K(dr9y) + n5) + (n5 + dr11y)*(n5 + (K(dr9y) + day_r*r15y))))*K(r15y) + H(K(dr9y) + n5)*H(day_r*r15y))
f12 = (* (H (* (K n5) (H (* day_r dr9y)))) (+ (+ (+ (* -481.41568224777114 (+ (K dr9y) (* dr9y n15))) -0.2040591856860372) (* (+ (* -481.41568224777114 (+ (K dr9y) (* dr9y n15))) (+ (+ dr5y (H (+ (K dr9y) n5))) (* (+ n5 dr11y) (+ n5 (+ (K dr9y) (* day_r r15y)))))) (K r15y))) (* (H (+ (K dr9y) n5)) (H (* day_r r15y)))))

# f14 = r8y
f14 = (+ r8y 0.0)

# f16 = r1y + r13y
f16 = (+ r1y r13y)

# f18 = K(n20)
f18 = (K n20)

# f20 = K(n18)
f20 = (K n18)

# f22 = r12y
f22 = (+ r12y 0.0)

[walk]
seconds = 20.0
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
