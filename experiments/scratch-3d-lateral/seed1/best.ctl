# evobiped controller v1
# body: 3d
# best of evobiped evolve: seed 1, generation 285, fitness 651.4037962708561, steps 6, distance 3.076145951085573 m
# run hash 0e5096b4797055a7
# scored over the run's horizon then, 4 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = 0.555104*(n15 - dr1y) + (n15 - dr1y + 0.175058 + (n15 - dr1y) - dr1y) + (0.555104*(0.555104*(n15 - dr1y + (n15 - dr1y + (n15 - dr1y)))) + (0.555104*(n15 - dr1y) + (n15 - dr1y + 0.175058 + (n15 - dr1y))))
f0 = (+ (+ (* 0.5551040585349148 (- n15 dr1y)) (+ (- dr1y dr1y) (- (+ (+ (- n15 dr1y) 0.17505846018170473) (- n15 dr1y)) dr1y))) (+ (* 0.5551040585349148 (+ (- dr1y dr1y) (* 0.5551040585349148 (+ (- dr1y dr1y) (+ (- n15 dr1y) (+ (- n15 dr1y) (- n15 dr1y))))))) (+ (* 0.5551040585349148 (- n15 dr1y)) (+ (+ (- n15 dr1y) 0.17505846018170473) (- n15 dr1y)))))

# f2 = (-7.58863 - (gy*K(gy + r11z) + (gy + n4)))*((-1.61217*K(dr8y - dr12y*(n4 + n22)) + K(n5 - n4))*H(n4 - (dr8y - (n4 + n22))) + (r11z - (dr8y - (n4 + n22)))) - (n4 + n22 + (r11z - n22) + gy)
f2 = (- (* (- (+ -7.164840851252007 -0.42378658245978884) (+ (* gy (K (+ gy r11z))) (+ gy n4))) (+ (* (+ (* -1.6121671255664871 (K (- dr8y (* dr12y (+ n4 n22))))) (K (- n5 n4))) (H (- n4 (- dr8y (+ n4 n22))))) (- r11z (- dr8y (+ n4 n22))))) (+ (+ (+ n4 n22) (- r11z n22)) gy))

# f4 = 0
f4 = (* (* (* (H -2.0) (H -2.0)) (* (H (H (H -2.0))) (H -2.0))) (* (H (H -2.0)) (H -2.0)))

# f6 = r14x
f6 = r14x

# f8 = (-7.58863 - ((-gy)*K(-gy + r7z) + (-gy + n10)))*((-1.61217*K(dr12y - dr8y*(n10 + n14)) + K(n11 - n10))*H(n10 - (dr12y - (n10 + n14))) + (r7z - (dr12y - (n10 + n14)))) - (n10 + n14 + (r7z - n14) + (-gy))
f8 = (- (* (- (+ -7.164840851252007 -0.42378658245978884) (+ (* (- 0.0 gy) (K (+ (- 0.0 gy) r7z))) (+ (- 0.0 gy) n10))) (+ (* (+ (* -1.6121671255664871 (K (- dr12y (* dr8y (+ n10 n14))))) (K (- n11 n10))) (H (- n10 (- dr12y (+ n10 n14))))) (- r7z (- dr12y (+ n10 n14))))) (+ (+ (+ n10 n14) (- r7z n14)) (- 0.0 gy)))

# f10 = 0
f10 = (* (* (* (H -2.0) (H -2.0)) (* (H (H (H -2.0))) (H -2.0))) (* (H (H -2.0)) (H -2.0)))

# f12 = r16x
f12 = r16x

# f14 = n6
f14 = n6

# f16 = r7y
f16 = r7y

# f18 = n16 - 1
f18 = (- n16 (H (H (- (H (H (- n16 (H (H n16))))) (H (- (H (H (H (H n16)))) (H (H (H n16)))))))))

# f20 = n17 - 1
f20 = (- n17 (H (H (- (H (H (- n17 (H (H n17))))) (H (- (H (H (H (H n17)))) (H (H (H n17)))))))))

# f22 = n12
f22 = n12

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
beta = -0.5
tau = 0.0444
tau_prime = 0.533
u0 = 4.506201678153936
w = 2.5

[[neural.oscillators]]
beta = 0.11088209192613868
tau = 0.0444
tau_prime = 0.533
u0 = 6.961396425191555
w = 1.4168804389925507

[[neural.oscillators]]
beta = 0.11088209192613868
tau = 0.0444
tau_prime = 0.533
u0 = 6.961396425191555
w = 1.4168804389925507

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
