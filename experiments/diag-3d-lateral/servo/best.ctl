# evobiped controller v1
# body: 3d
# best of evobiped evolve: seed 1, generation 84, fitness 228.25867304952615, steps 3, distance 1.2385489167705581 m
# run hash cd0a6c732f0636e4
# scored over the run's horizon then, 4 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = dr13x
f0 = dr13x

# f2 = -0.5 + (day_l - n20 + (-0.5*(K(dr14z) - 0.5*(-0.498373*s_l + (n3 + (-0.393756)))) + 0.5*(n3 + (-0.393756)) + day_l) + (H(n3) + (day_l*s_l + day_l)))
f2 = (+ -0.5 (+ (+ (- day_l n20) (+ (+ (* -0.5 (- (K dr14z) (* 0.5 (+ (* -0.49837345561977897 s_l) (+ n3 -0.3937560581918035))))) (* 0.5 (+ n3 -0.3937560581918035))) day_l)) (+ (H n3) (+ (* day_l s_l) day_l))))

# f4 = r5x*n16 - n16 - 8.68642
f4 = (- (- (* r5x n16) (+ n16 0.0)) (K 8.686415345627442))

# f6 = n10
f6 = n10

# f8 = -2.33709 - (-3.74936 - (-2.33709 - dr14y))
f8 = (+ 0.0 (- -2.3370909552396935 (- -3.749357843116051 (- -2.3370909552396935 dr14y))))

# f10 = H((H(dr16z) + H(dr16z)*((H(ay_l*day_r) - (dr13y - dr7z))*day_r*day_r))*(0.479876*day_r))*day_r
f10 = (* (H (* (+ (H dr16z) (* (H dr16z) (* (* (- (H (* ay_l day_r)) (+ (- dr13y dr7z) (- day_r day_r))) day_r) day_r))) (* 0.4798755557962108 day_r))) day_r)

# f12 = n20*n20
f12 = (* n20 n20)

# f14 = 8 - (K(8 - dgx) + (dr16y + dgx))
f14 = (- 8.0 (+ (K (- 8.0 (+ (K (* 1.0 (- 0.5 8.0))) dgx))) (+ dr16y dgx)))

# f16 = K(dr1x + 8*(0.562733 + (dr1x + K(n21)) - (H(n21) - dr13x - 1.17983*H(dr13x)) + 1.17983*n21 + n21*H(dr13x)) - H(-dr13x))
f16 = (K (- (+ dr1x (* 8.0 (+ (+ (- (+ 0.562733058213176 (+ dr1x (K n21))) (- (- (H n21) dr13x) (* 1.1798294275190941 (H dr13x)))) (* 1.1798294275190941 n21)) (* n21 (H dr13x))))) (H (- (H -0.5) dr13x))))

# f18 = (n10*dr9y + (1 + dr9y))*dr9y + (dr9y + dr9y)
f18 = (* 1.0 (+ (* (+ (+ (* n10 dr9y) 0.0) (+ 1.0 dr9y)) dr9y) (* 1.0 (+ dr9y dr9y))))

# f20 = r1z
f20 = r1z

# f22 = 0.611423*(n20 + (n20 + (n20 + dr11x + (n21 + n20))))
f22 = (* 0.6114232437365379 (+ n20 (+ n20 (+ (+ n20 dr11x) (+ n21 n20)))))

[initial]
forward_speed = 0.3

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
beta = 2.5
tau = 0.0444
tau_prime = 0.533
u0 = 5.5
w = 1.0

[[neural.oscillators]]
beta = 2.5
tau = 0.0444
tau_prime = 0.533
u0 = 5.5
w = 1.0

[[neural.oscillators]]
beta = 2.5
tau = 0.0444
tau_prime = 0.533
u0 = 5.5
w = 1.0

[[neural.oscillators]]
beta = 2.5
tau = 0.0444
tau_prime = 0.533
u0 = 5.5
w = 2.0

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
