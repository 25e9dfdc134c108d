# evobiped controller v1
# body: planar
# best of evobiped evolve: seed 17, generation 265, fitness 2383.6346390352114, steps 21, distance 11.265106331063182 m
# run hash 1dbb97fdc2ffe533
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = 1 + H(r5y*4) + r5y*4 + 4
f0 = (+ (+ (+ (H 0.01840615187153341) (H (* r5y 4.0))) (* r5y 4.0)) (+ (+ (+ (H 0.01840615187153341) (H 0.01840615187153341)) (H 0.01840615187153341)) (H 0.01840615187153341)))

# f2 = r1y - (dr11y + gz)
f2 = (+ (* (* (K r1y) (* (K (+ (* -1.1912001156268146 (+ 0.0 r1y)) (* -1.1912001156268146 (* r1y 0.5086406280398372)))) 0.0)) (* r1y (K (+ r1y n10)))) (- r1y (+ dr11y gz)))

# f4 = 1.17327*K(K(n10*r5y)*((-0.690137*(r5y - n10) + r9y + r9y)*(n10*(-0.795396*r9y)))) + K((n10 + r9y)*((-0.690137*(r5y - n10) + r9y)*(K(n10 + r9y)*(-0.795396*r9y))))
f4 = (+ (* 1.1732746935428258 (K (* (K (* n10 r5y)) (* (+ (+ (* -0.690137432691807 (- r5y n10)) r9y) r9y) (* n10 (* -0.7953958797567544 r9y)))))) (K (* (+ n10 r9y) (* (+ (* -0.690137432691807 (- r5y n10)) r9y) (* (K (+ n10 r9y)) (* -0.7953958797567544 r9y))))))

# f6 = dr14y*H(H(dr14y) + (dr14y*dr14y + H(dr14y) + n12) + 0.631904)
f6 = (* dr14y (H (+ (+ (H dr14y) (+ (+ (* dr14y dr14y) (K (H dr14y))) (+ n12 0.0))) 0.6319041916126219)))

# f8 = r1y - (dr7y + gz)
f8 = (+ (* (* (K r1y) (* (K (+ (* -1.1912001156268146 (+ 0.0 r1y)) (* -1.1912001156268146 (* r1y 0.5086406280398372)))) 0.0)) (* r1y (K (+ r1y n4)))) (- r1y (+ dr7y gz)))

# f10 = 1.17327*K(K(n4*r5y)*((-0.690137*(r5y - n4) + r13y + r13y)*(n4*(-0.795396*r13y)))) + K((n4 + r13y)*((-0.690137*(r5y - n4) + r13y)*(K(n4 + r13y)*(-0.795396*r13y))))
f10 = (+ (* 1.1732746935428258 (K (* (K (* n4 r5y)) (* (+ (+ (* -0.690137432691807 (- r5y n4)) r13y) r13y) (* n4 (* -0.7953958797567544 r13y)))))) (K (* (+ n4 r13y) (* (+ (* -0.690137432691807 (- r5y n4)) r13y) (* (K (+ n4 r13y)) (* -0.7953958797567544 r13y))))))

# f12 = dr16y*H(H(dr16y) + (dr16y*dr16y + H(dr16y) + n6) + 0.631904)
f12 = (* dr16y (H (+ (+ (H dr16y) (+ (+ (* dr16y dr16y) (K (H dr16y))) (+ n6 0.0))) 0.6319041916126219)))

# f14 = -0.5*(0.394706*n3)
f14 = (+ (+ (* (+ (* -0.5 1.0) 0.0) (* 0.3947060939644562 n3)) (* (* (+ (* -0.5 1.0) 0.0) 0.0) (+ (* (* n3 (* (* 1.0 0.0) 0.0)) (* (* -0.5118280515909308 (* -0.5 1.0)) 0.0)) 0.0))) 0.0)

# f16 = r12y + r12y
f16 = (+ r12y r12y)

# f18 = 1
f18 = (H (H (H (H r8y))))

# f20 = 1
f20 = (H (H (H (H r12y))))

# f22 = -0.5*(0.394706*n9)
f22 = (+ (+ (* (+ (* -0.5 1.0) 0.0) (* 0.3947060939644562 n9)) (* (* (+ (* -0.5 1.0) 0.0) 0.0) (+ (* (* n9 (* (* 1.0 0.0) 0.0)) (* (* -0.5118280515909308 (* -0.5 1.0)) 0.0)) 0.0))) 0.0)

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
