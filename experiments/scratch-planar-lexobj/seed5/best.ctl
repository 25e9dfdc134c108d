# evobiped controller v1
# body: planar
# best of evobiped evolve: seed 5, generation 47, fitness 496.3024836043972, steps 5, distance 2.657235677996407 m
# run hash 5d2280061b40c48e
# scored over the run's horizon then, 4 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = -1
f0 = (* -1.0 (H (H (* -1.0 (H (H (* -1.0 (H (H -1.0)))))))))

# f2 = -1*((H(r2y) + K(r9y - dr5y))*(0 - (n4 - dr2y + K(r9y - dr5y))))
f2 = (+ (* -1.0 (* (+ (K (H r2y)) (K (- r9y dr5y))) (- (* (K (K (H r2y))) (K -0.6424062007520075)) (+ (- n4 dr2y) (K (- r9y dr5y)))))) 0.0)

# f4 = -1*((1 + (n16 + dr8y + (dr16y + dr12y)))*(K(dr8y + dr13y)*((dr8y + dr13y)*H(n9 - dgz))))
f4 = (+ (* -1.0 (* (+ (H (K n22)) (+ (+ n16 dr8y) (+ dr16y dr12y))) (* (* (K (+ dr8y dr13y)) (H (H dgz))) (* (+ dr8y dr13y) (H (- n9 dgz)))))) 0.0)

# f6 = dr7y
f6 = (+ dr7y 0.0)

# f8 = -1*((H(r2y) + K(r13y - dr5y))*(0 - (n10 - dr2y + K(r13y - dr5y))))
f8 = (+ (* -1.0 (* (+ (K (H r2y)) (K (- r13y dr5y))) (- (* (K (K (H r2y))) (K -0.6424062007520075)) (+ (- n10 dr2y) (K (- r13y dr5y)))))) 0.0)

# f10 = -1*((1 + (n17 + dr12y + (dr14y + dr8y)))*(K(dr12y + dr9y)*((dr12y + dr9y)*H(n3 - dgz))))
f10 = (+ (* -1.0 (* (+ (H (K n14)) (+ (+ n17 dr12y) (+ dr14y dr8y))) (* (* (K (+ dr12y dr9y)) (H (H dgz))) (* (+ dr12y dr9y) (H (- n3 dgz)))))) 0.0)

# f12 = dr11y
f12 = (+ dr11y 0.0)

# f14 = -1*K(n3 - (-0.606556) - (-1)*K(n3 - (-0.606556) - H(n4)) + (n3 - (-0.606556)))
f14 = (+ (* -1.0 (K (+ (- (- n3 -0.6065562155461028) (* -1.0 (K (+ (- (- n3 -0.6065562155461028) (H n4)) (- (- n3 -0.6065562155461028) (- n3 -0.6065562155461028)))))) (- (- (- n3 -0.6065562155461028) (* -1.0 (K -0.6065562155461028))) (* -1.0 (K -0.6065562155461028)))))) 0.0)

# f16 = r2y + r8y
f16 = (+ r2y r8y)

# f18 = n21
f18 = n21

# f20 = n19
f20 = n19

# f22 = -1*K(n9 - (-0.606556) - (-1)*K(n9 - (-0.606556) - H(n10)) + (n9 - (-0.606556)))
f22 = (+ (* -1.0 (K (+ (- (- n9 -0.6065562155461028) (* -1.0 (K (+ (- (- n9 -0.6065562155461028) (H n10)) (- (- n9 -0.6065562155461028) (- n9 -0.6065562155461028)))))) (- (- (- n9 -0.6065562155461028) (* -1.0 (K -0.6065562155461028))) (* -1.0 (K -0.6065562155461028)))))) 0.0)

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
