# evobiped controller v1
# body: planar
# best of evobiped evolve: seed 1, generation 164, fitness 1716.6948837848097, steps 18, distance 6.505124718125645 m
# run hash 86993e1bfddadf3b
# scored over the run's horizon then, 16 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = gz
f0 = gz

# f2 = r13y - 1 + n10*(r12y - day_l + day_l*n4)
f2 = (+ (- r13y (H (K (+ (+ (- r13y (H (* day_l n4))) (* n10 (+ day_l r12y))) (+ (+ (- r12y day_l) (- r12y day_l)) (- r12y day_l)))))) (* n10 (+ (- r12y day_l) (* day_l n4))))

# f4 = K(-0.493538*(r16y*(r9y*r9y))*r9y*(-0.493538*(r16y*r9y))*n5*K(-0.493538*(r16y*r9y)))
f4 = (K (* (* (* (* (* -0.4935382371481041 (* r16y (* r9y r9y))) r9y) (* -0.4935382371481041 (* r16y r9y))) n5) (K (* -0.4935382371481041 (* r16y r9y)))))

# f6 = r2y
f6 = r2y

# f8 = r9y - 1 + n4*(r8y - day_r + day_r*n10)
f8 = (+ (- r9y (H (K (+ (+ (- r9y (H (* day_r n10))) (* n4 (+ day_r r8y))) (+ (+ (- r8y day_r) (- r8y day_r)) (- r8y day_r)))))) (* n4 (+ (- r8y day_r) (* day_r n10))))

# f10 = K(-0.493538*(r14y*(r13y*r13y))*r13y*(-0.493538*(r14y*r13y))*n11*K(-0.493538*(r14y*r13y)))
f10 = (K (* (* (* (* (* -0.4935382371481041 (* r14y (* r13y r13y))) r13y) (* -0.4935382371481041 (* r14y r13y))) n11) (K (* -0.4935382371481041 (* r14y r13y)))))

# f12 = r2y
f12 = r2y

# f14 = n10*(K(n10*n10)*(n10*n10))
f14 = (* n10 (* (K (* n10 n10)) (* n10 n10)))

# f16 = ay_l
f16 = ay_l

# f18 = n11
f18 = n11

# f20 = n5
f20 = n5

# f22 = n4*(K(n4*n4)*(n4*n4))
f22 = (* n4 (* (K (* n4 n4)) (* n4 n4)))

[walk]
seconds = 16.0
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
