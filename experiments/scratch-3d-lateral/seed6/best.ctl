# evobiped controller v1
# body: 3d
# best of evobiped evolve: seed 6, generation 203, fitness 416.0121738476223, steps 4, distance 1.3952230947555717 m
# run hash 93aa75c0057d88ae
# scored over the run's horizon then, 4 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = -7.45738*r5y + 0.854467
f0 = (+ (* -7.457383537419327 r5y) 0.8544668986985002)

# f2 = 2.8962*(-8.27825*dr13y + 0.57718 + dr13y + (-0.0894524)) + 0.286083
f2 = (+ (* 2.8962017623526917 (+ (+ (+ (* -8.278247699374996 dr13y) 0.577179979760221) dr13y) -0.08945238769767958)) 0.28608297905938873)

# f4 = 0.680836*(dr7x + (-19.9559)*dr7x) + (-0.224315)
f4 = (+ (* 0.6808358200372514 (+ dr7x (* -19.955887206827807 dr7x))) -0.2243154935878468)

# f6 = 1.40575*H(77.299*s_r) + 0.149397
f6 = (+ (* 1.4057479812275848 (H (* (* 8.791987475119258 (* 8.791987475119258 (H (H s_r)))) s_r))) 0.14939687564640053)

# f8 = 2.8962*(-8.27825*dr9y + 0.57718 + dr9y + (-0.0894524)) + 0.286083
f8 = (+ (* 2.8962017623526917 (+ (+ (+ (* -8.278247699374996 dr9y) 0.577179979760221) dr9y) -0.08945238769767958)) 0.28608297905938873)

# f10 = 0.680836*(dr11x + (-19.9559)*dr11x) + (-0.224315)
f10 = (+ (* 0.6808358200372514 (+ dr11x (* -19.955887206827807 dr11x))) -0.2243154935878468)

# f12 = 1.40575*H(77.299*s_l) + 0.149397
f12 = (+ (* 1.4057479812275848 (H (* (* 8.791987475119258 (* 8.791987475119258 (H (H s_l)))) s_l))) 0.14939687564640053)

# f14 = 0.757078*(4.11078*(-2.44497*dr7z)) + 0.299071
f14 = (+ (* 0.7570776708237988 (* 4.110783828191845 (* -2.4449656613470347 dr7z))) 0.2990706082654336)

# f16 = 1.11318*dr1y + (-0.157961)
f16 = (+ (* 1.1131849750061074 dr1y) -0.15796145026079345)

# f18 = 0.815474*(-11.1003*(-1.62855*dr7x))
f18 = (* 0.8154742864590819 (* -11.100275384020021 (* -1.6285473302028404 dr7x)))

# f20 = 0.815474*(-11.1003*(-1.62855*dr11x))
f20 = (* 0.8154742864590819 (* -11.100275384020021 (* -1.6285473302028404 dr11x)))

# f22 = 0.757078*(4.11078*(-2.44497*dr11z)) + 0.299071
f22 = (+ (* 0.7570776708237988 (* 4.110783828191845 (* -2.4449656613470347 dr11z))) 0.2990706082654336)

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
beta = 2.228141859021908
tau = 0.0444
tau_prime = 0.533
u0 = 5.242839033518928
w = 1.7093488049000434

[[neural.oscillators]]
beta = 3.0
tau = 0.0444
tau_prime = 0.533
u0 = 1.863365139199773
w = 0.6395546586829307

[[neural.oscillators]]
beta = 3.0
tau = 0.0444
tau_prime = 0.533
u0 = 1.863365139199773
w = 0.6395546586829307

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
