# evobiped controller v1
# body: 3d
# best of evobiped evolve: seed 2, generation 267, fitness 778.2114406123557, steps 9, distance 3.090674286667984 m
# run hash 922e295cc39f6622
# scored over the run's horizon then, 4 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = 0
f0 = (* (* (* 0.0 0.0) 0.0) 0.0)

# f2 = r11x*n18*K(dgz) - (K(dgz) + (K(dgz) + (dgz + r13y)*(dgz + r13y))) - s_r + (-0.412224) - (-0.0609967 + (K(dgz) + (-1)*(1 - (-0.580077)*(-0.270222*H(n4)) - s_r))) - s_r
f2 = (- (- (+ (+ (- (- (+ (* (* r11x n18) (K dgz)) 0.0) (+ (K dgz) (+ (K dgz) (* (+ dgz r13y) (+ dgz r13y))))) s_r) -0.41222363016285235) (* (- (- (K dgz) (* -0.5 0.0)) s_r) (* -0.5 0.0))) (+ -0.060996673107292204 (+ (K dgz) (* (- (* -0.5 0.0) (H 0.0)) (- (- (+ (* -0.5 0.0) (H (* -0.5 0.0))) (* -0.5800766334171679 (* -0.2702223707190997 (H n4)))) s_r))))) s_r)

# f4 = -4.2411
f4 = (+ (+ (* 2.0 (+ (+ -0.25612164382140584 (+ (+ (+ (+ -0.27151608646748954 -0.03717020978917381) -0.03717020978917381) -0.11845382898852377) (+ (+ (+ -0.25612164382140584 -0.11845382898852377) -0.03717020978917381) -0.11845382898852377))) (+ -0.11845382898852377 -0.11845382898852377))) (+ (+ (+ (+ -0.27151608646748954 -0.03717020978917381) -0.03717020978917381) -0.11845382898852377) (+ (+ (+ -0.25612164382140584 -0.11845382898852377) -0.03717020978917381) -0.11845382898852377))) -0.27151608646748954)

# f6 = 1.14015
f6 = (* (* 2.0 (+ 0.1425183347451063 0.1425183347451063)) 2.0)

# f8 = r7x*n20*K(dgz) - (K(dgz) + (K(dgz) + (dgz + r9y)*(dgz + r9y))) - s_l + (-0.412224) - (-0.0609967 + (K(dgz) + (-1)*(1 - (-0.580077)*(-0.270222*H(n10)) - s_l))) - s_l
f8 = (- (- (+ (+ (- (- (+ (* (* r7x n20) (K dgz)) 0.0) (+ (K dgz) (+ (K dgz) (* (+ dgz r9y) (+ dgz r9y))))) s_l) -0.41222363016285235) (* (- (- (K dgz) (* -0.5 0.0)) s_l) (* -0.5 0.0))) (+ -0.060996673107292204 (+ (K dgz) (* (- (* -0.5 0.0) (H 0.0)) (- (- (+ (* -0.5 0.0) (H (* -0.5 0.0))) (* -0.5800766334171679 (* -0.2702223707190997 (H n10)))) s_l))))) s_l)

# f10 = -4.2411
f10 = (+ (+ (* 2.0 (+ (+ -0.25612164382140584 (+ (+ (+ (+ -0.27151608646748954 -0.03717020978917381) -0.03717020978917381) -0.11845382898852377) (+ (+ (+ -0.25612164382140584 -0.11845382898852377) -0.03717020978917381) -0.11845382898852377))) (+ -0.11845382898852377 -0.11845382898852377))) (+ (+ (+ (+ -0.27151608646748954 -0.03717020978917381) -0.03717020978917381) -0.11845382898852377) (+ (+ (+ -0.25612164382140584 -0.11845382898852377) -0.03717020978917381) -0.11845382898852377))) -0.27151608646748954)

# f12 = 1.14015
f12 = (* (* 2.0 (+ 0.1425183347451063 0.1425183347451063)) 2.0)

# f14 = -0.0734958
f14 = (* 0.5 -0.14699159897742226)

# f16 = -0.5*dr12y + H(dr9x*(-0.5*dr12y)*(r9y - dr12y))*dr7x + H((r9y - dr12y)*(r14z*H(r7y)))*dr7x
f16 = (+ (+ (* -0.5 dr12y) (* (H (* (* dr9x (* -0.5 dr12y)) (- r9y dr12y))) dr7x)) (* (H (* (- r9y dr12y) (* r14z (H r7y)))) dr7x))

# f18 = dr2x
f18 = dr2x

# f20 = -dr2x
f20 = (- 0.0 dr2x)

# f22 = -0.0734958
f22 = (* 0.5 -0.14699159897742226)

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
beta = 1.3087360036369464
tau = 0.0444
tau_prime = 0.533
u0 = 6.8041783275109555
w = 1.5427858808710662

[[neural.oscillators]]
beta = 1.237915193642731
tau = 0.0444
tau_prime = 0.533
u0 = 6.825159496151407
w = 1.59333620772792

[[neural.oscillators]]
beta = 1.237915193642731
tau = 0.0444
tau_prime = 0.533
u0 = 6.825159496151407
w = 1.59333620772792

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
