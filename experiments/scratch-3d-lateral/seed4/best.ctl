# evobiped controller v1
# body: 3d
# best of evobiped evolve: seed 4, generation 266, fitness 488.576847200333, steps 6, distance 1.4029690632277199 m
# run hash d729cc0480136e5e
# scored over the run's horizon then, 4 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = dr9x
f0 = dr9x

# f2 = K(dr9y) - (1 + H(dr9y + (dr9y + (dr9y + H(dr9y))) + H(dr9y)*dr9y))
f2 = (- (K (K dr9y)) (+ (H (H (H (H dr9y)))) (H (+ (+ dr9y (+ dr9y (+ dr9y (H (+ dr9y 0.0))))) (* (+ (H (+ dr9y 0.0)) 0.0) (+ dr9y 0.0))))))

# f4 = dr8y
f4 = dr8y

# f6 = K(n9*n9*n9*n9)*n9*n9
f6 = (* (* (K (* (* (* n9 n9) n9) n9)) n9) n9)

# f8 = K(dr13y) - (1 + H(dr13y + (dr13y + (dr13y + H(dr13y))) + H(dr13y)*dr13y))
f8 = (- (K (K dr13y)) (+ (H (H (H (H dr13y)))) (H (+ (+ dr13y (+ dr13y (+ dr13y (H (+ dr13y 0.0))))) (* (+ (H (+ dr13y 0.0)) 0.0) (+ dr13y 0.0))))))

# f10 = dr12y
f10 = dr12y

# f12 = K(n3*n3*n3*n3)*n3*n3
f12 = (* (* (K (* (* (* n3 n3) n3) n3)) n3) n3)

# f14 = 0
f14 = (* (* 0.0 (* 0.0 (* (* (* 2.0 (* 2.0 (* 2.0 0.0))) 2.0) 0.0))) (* 0.0 (* 2.0 0.0)))

# f16 = 0.324219
f16 = (* 0.5 (* (+ 0.5 (* (+ (+ 0.5 0.0) (* 0.5 (* 0.5 1.0))) (+ (+ (+ (* 0.5 1.0) (* 0.5 1.0)) (* (* 0.5 (* 0.5 (* 0.5 1.0))) (+ (+ (+ 0.5 0.0) 0.0) 0.0))) 0.0))) (+ (* (* 0.0 (* 0.5 0.5)) (* 0.5 1.0)) (+ (* 0.5 1.0) 0.0))))

# f18 = dr5x
f18 = dr5x

# f20 = -dr5x
f20 = (- 0.0 dr5x)

# f22 = 0
f22 = (* (* 0.0 (* 0.0 (* (* (* 2.0 (* 2.0 (* 2.0 0.0))) 2.0) 0.0))) (* 0.0 (* 2.0 0.0)))

[neural]
connections = []

[[neural.oscillators]]
beta = 2.5
tau = 0.0444
tau_prime = 0.533
u0 = 5.5
w = 2.0

[[neural.oscillators]]
beta = 2.5
tau = 0.0444
tau_prime = 0.533
u0 = 5.5
w = 2.0

[[neural.oscillators]]
beta = 2.5
tau = 0.0444
tau_prime = 0.533
u0 = 5.5
w = 2.0

[[neural.oscillators]]
beta = 2.5
tau = 0.0444
tau_prime = 0.533
u0 = 5.5
w = 2.0

[[neural.oscillators]]
beta = 2.5
tau = 0.0444
tau_prime = 0.533
u0 = 5.5
w = 2.0

[[neural.oscillators]]
beta = 2.5
tau = 0.0444
tau_prime = 0.533
u0 = 5.5
w = 2.0

[[neural.oscillators]]
beta = 2.5
tau = 0.0444
tau_prime = 0.533
u0 = 5.5
w = 2.0

[[neural.oscillators]]
beta = 2.5
tau = 0.0444
tau_prime = 0.533
u0 = 5.5
w = 2.0

[[neural.oscillators]]
beta = -0.2773920809796907
tau = 0.0444
tau_prime = 0.533
u0 = 1.6788208318693743
w = 2.1934424660524523

[[neural.oscillators]]
beta = 0.5220147497610137
tau = 0.0444
tau_prime = 0.533
u0 = 0.7490945894924206
w = 1.180095404703788

[[neural.oscillators]]
beta = 0.5220147497610137
tau = 0.0444
tau_prime = 0.533
u0 = 0.7490945894924206
w = 1.180095404703788

[[neural.oscillators]]
beta = 2.5
tau = 0.0444
tau_prime = 0.533
u0 = 5.5
w = 2.0

[neural.sigmoid]
gain = 1.0
range = 5.0

[walk]
dt = 0.0005
seconds = 4.0
stop_after_steps = 0

[walk.assist]
roll = 0.0
roll_damping = 0.0
yaw = 0.0
yaw_damping = 0.0

[walk.fall]
max_trunk_tilt = 1.0
min_pelvis_height = 0.65
non_foot_contact = true

[walk.fitness]
distance = 10.0
energy = 0.0
steps = 100.0
time = 0.0

[walk.objective]
distance = 10.0
energy = 0.0
kind = "forward"
min_progress = 0.3
speed = 100.0
speed_max = 1.4
speed_min = 0.8
speed_over = 250.0
step = 100.0
survival = 0.0
time = 10.0

[walk.steps]
confirm_time = 0.2
min_air_time = 0.1
min_step_length = 0.05
