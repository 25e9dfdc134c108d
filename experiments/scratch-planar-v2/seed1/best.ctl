# evobiped controller v1
# body: planar
# best of evobiped evolve: seed 1, generation 287, fitness 5617.331664472942, steps 52, distance 28.78547229914989 m
# run hash a5904da52da20105
# symmetric run: the partner networks are the evolved ones mirrored (walker::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = n7 + (n7 + (n7 + (n7 + (n7 + (n7 + n7)))))
f0 = (+ n7 (+ (+ (+ n7 (K -0.2530456228982221)) (+ n7 (+ (+ n7 (+ (K -0.2530456228982221) (K -0.2530456228982221))) (+ n7 (+ n7 n7))))) (K -0.2530456228982221)))

# f2 = 0.5*(-10.9409*(1 - K(K(n1) - (n1 - dr8y))*(r7y*r9y))) + dr8y + K(H(r17y - K((n5*r17y + r7y)*r9y)) - K(r7y*r9y*r9y - r9y)*H(r17y - K((n5*r17y + r7y)*r9y)))
f2 = (+ (+ (* 0.5 (* -10.940853175398622 (- (K (K (H (K (- n1 dr8y))))) (* (K (- (K n1) (- n1 dr8y))) (* r7y r9y))))) dr8y) (K (- (H (- r17y (K (* (+ (* n5 r17y) r7y) r9y)))) (* (K (- (* (* r7y r9y) r9y) r9y)) (H (- r17y (K (* (+ (* n5 r17y) r7y) r9y))))))))

# f4 = n5*(n5*(n5*(n5*(n5*dr13y + (dr13y + dr13y))) + (-0.24963) + (dr13y + (dr13y + dr13y + (-0.24963))))) + (-0.24963)
f4 = (+ (* n5 (* n5 (+ (+ (* n5 (* n5 (+ (* n5 (+ dr13y 0.0)) (+ (+ dr13y 0.0) (+ dr13y 0.0))))) -0.24962976017270766) (+ dr13y (+ (+ dr13y (+ (+ 0.0 dr13y) 0.0)) -0.24962976017270766))))) -0.24962976017270766)

# f6 = -3.52894
f6 = (+ -1.7644720169264447 -1.7644720169264447)

# f8 = 0.5*(-10.9409*(1 - K(K(n1) - (n1 - dr12y))*(r11y*r13y))) + dr12y + K(H(r15y - K((n11*r15y + r11y)*r13y)) - K(r11y*r13y*r13y - r13y)*H(r15y - K((n11*r15y + r11y)*r13y)))
f8 = (+ (+ (* 0.5 (* -10.940853175398622 (- (K (K (H (K (- n1 dr12y))))) (* (K (- (K n1) (- n1 dr12y))) (* r11y r13y))))) dr12y) (K (- (H (- r15y (K (* (+ (* n11 r15y) r11y) r13y)))) (* (K (- (* (* r11y r13y) r13y) r13y)) (H (- r15y (K (* (+ (* n11 r15y) r11y) r13y))))))))

# f10 = n11*(n11*(n11*(n11*(n11*dr9y + (dr9y + dr9y))) + (-0.24963) + (dr9y + (dr9y + dr9y + (-0.24963))))) + (-0.24963)
f10 = (+ (* n11 (* n11 (+ (+ (* n11 (* n11 (+ (* n11 (+ dr9y 0.0)) (+ (+ dr9y 0.0) (+ dr9y 0.0))))) -0.24962976017270766) (+ dr9y (+ (+ dr9y (+ (+ 0.0 dr9y) 0.0)) -0.24962976017270766))))) -0.24962976017270766)

# f12 = -3.52894
f12 = (+ -1.7644720169264447 -1.7644720169264447)

# f14 = n23 - (n0 - n23) - (n0 - n23) + n0 - (n0 - n23 + n0)
f14 = (- (+ (- (- n23 (- n0 n23)) (- n0 n23)) n0) (+ (- n0 n23) n0))

# f16 = 2
f16 = 2.0

# f18 = r14y
f18 = r14y

# f20 = r16y
f20 = r16y

# f22 = n15 - (n0 - n15) - (n0 - n15) + n0 - (n0 - n15 + n0)
f22 = (- (+ (- (- n15 (- n0 n15)) (- n0 n15)) n0) (+ (- n0 n15) n0))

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
