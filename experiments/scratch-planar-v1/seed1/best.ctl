# evobiped controller v1
# body: planar
# best of evobiped evolve: seed 1, generation 177, fitness 4428.676361496108, steps 45, distance 16.134477465700357 m
# run hash e6ae1e92e153dcec
# symmetric run: the partner networks are the evolved ones mirrored (walker::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = n7
f0 = (+ n7 (* (K -0.2530456228982221) (+ (+ n7 (K (* (+ n7 (K n7)) (K n7)))) (* (K -0.2530456228982221) (K n7)))))

# f2 = 0.25*(-10.9409*(1 - K(K(n1 - dr8y) - (n5 - dr8y) - (n5*r17y + r7y))*((n5*(n5 - dr8y) + r7y)*r9y - n5*r17y)))
f2 = (+ (* 0.25 (* -10.940853175398622 (- (K (K (H (H (* (+ dr14y n17) dr17y))))) (* (K (- (- (K (- n1 dr8y)) (- n5 dr8y)) (+ (* n5 r17y) r7y))) (- (* (+ (* n5 (- n5 dr8y)) r7y) r9y) (* n5 r17y)))))) 0.0)

# f4 = dr13y
f4 = dr13y

# f6 = -12.2255
f6 = (+ (+ (+ 0.2210039363818409 (+ (+ -1.7644720169264447 -0.10541768751308794) (+ -1.7644720169264447 -0.10541768751308794))) -1.7644720169264447) (+ -1.7644720169264447 (+ 0.2210039363818409 (+ (+ (+ 0.0 -1.7644720169264447) -1.7644720169264447) (+ -1.7644720169264447 -0.10541768751308794)))))

# f8 = 0.25*(-10.9409*(1 - K(K(n1 - dr12y) - (n11 - dr12y) - (n11*r15y + r11y))*((n11*(n11 - dr12y) + r11y)*r13y - n11*r15y)))
f8 = (+ (* 0.25 (* -10.940853175398622 (- (K (K (H (H (* (+ dr16y n16) dr15y))))) (* (K (- (- (K (- n1 dr12y)) (- n11 dr12y)) (+ (* n11 r15y) r11y))) (- (* (+ (* n11 (- n11 dr12y)) r11y) r13y) (* n11 r15y)))))) 0.0)

# f10 = dr9y
f10 = dr9y

# f12 = -12.2255
f12 = (+ (+ (+ 0.2210039363818409 (+ (+ -1.7644720169264447 -0.10541768751308794) (+ -1.7644720169264447 -0.10541768751308794))) -1.7644720169264447) (+ -1.7644720169264447 (+ 0.2210039363818409 (+ (+ (+ 0.0 -1.7644720169264447) -1.7644720169264447) (+ -1.7644720169264447 -0.10541768751308794)))))

# f14 = dr1y - (n7 + n23 - (dr1y - (n0 + n0 + (n0 - n23 + n0 + n0))) + (n7 - n23) + (n7 + n23 + n0 + (n7 + n23 + (n0 - (n0 - (n0 + n0)) + n0)) + (n7 + n23 + (n0 - (n7 - n23) + n0)) + (0 - (dr1y - (n7 + n23 + (n0 + n0 - (n0 - n23)) + r11y*dr1y)))))
f14 = (- dr1y (+ (+ (- (+ n7 n23) (- dr1y (+ (+ n0 n0) (+ (+ (+ (- n0 n23) n0) n0) (- (- n0 n23) (- n0 n23)))))) (- n7 n23)) (+ (+ (+ (+ (+ n7 n23) n0) (+ (+ n7 n23) (+ (- n0 (- n0 (+ n0 n0))) n0))) (+ (+ n7 n23) (+ (- n0 (- n7 n23)) n0))) (- (- (+ n7 n23) (+ n7 n23)) (- dr1y (+ (+ (+ n7 n23) (- (+ n0 n0) (- n0 n23))) (* r11y dr1y)))))))

# f16 = n2
f16 = n2

# f18 = r14y + r14y
f18 = (+ r14y r14y)

# f20 = r16y + r16y
f20 = (+ r16y r16y)

# f22 = dr1y - (n13 + n15 - (dr1y - (n0 + n0 + (n0 - n15 + n0 + n0))) + (n13 - n15) + (n13 + n15 + n0 + (n13 + n15 + (n0 - (n0 - (n0 + n0)) + n0)) + (n13 + n15 + (n0 - (n13 - n15) + n0)) + (0 - (dr1y - (n13 + n15 + (n0 + n0 - (n0 - n15)) + r7y*dr1y)))))
f22 = (- dr1y (+ (+ (- (+ n13 n15) (- dr1y (+ (+ n0 n0) (+ (+ (+ (- n0 n15) n0) n0) (- (- n0 n15) (- n0 n15)))))) (- n13 n15)) (+ (+ (+ (+ (+ n13 n15) n0) (+ (+ n13 n15) (+ (- n0 (- n0 (+ n0 n0))) n0))) (+ (+ n13 n15) (+ (- n0 (- n13 n15)) n0))) (- (- (+ n13 n15) (+ n13 n15)) (- dr1y (+ (+ (+ n13 n15) (- (+ n0 n0) (- n0 n15))) (* r7y dr1y)))))))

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
