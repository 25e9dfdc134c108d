# evobiped controller v1
# body: 3d
# best of evobiped evolve: seed 2, generation 179, fitness 433.0443033817421, steps 4, distance 1.5466539439163565 m
# run hash 099cb7c2adae6364
# scored over the run's horizon then, 4 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = gy
f0 = (+ 0.0 gy)

# f2 = 0.5*r7x
f2 = (* 0.5 r7x)

# f4 = 0
f4 = (+ (+ 0.0 0.0) 0.0)

# f6 = 2.61646
f6 = (* 1.6175461723838147 1.6175461723838147)

# f8 = 0.5*r11x
f8 = (* 0.5 r11x)

# f10 = 0
f10 = (+ (+ 0.0 0.0) 0.0)

# f12 = 2.61646
f12 = (* 1.6175461723838147 1.6175461723838147)

# f14 = 0.5*(0.5*n20)
f14 = (+ (+ (+ (+ (+ (* 0.5 (+ (+ (* 0.5 n20) 0.0) 0.0)) 0.0) 0.0) 0.0) 0.0) 0.0)

# f16 = 0.5*((0.5*(-4*n5) + 0.5*(-4*n5))*n5*n5)
f16 = (+ (* 0.5 (* (* (+ (* 1.0 (* 0.5 (+ (* -4.0 n5) 0.0))) (+ (* 0.5 (* -4.0 n5)) 0.0)) n5) n5)) 0.0)

# f18 = dr11z + dr5z + dr5z + dr5z
f18 = (+ (+ (+ dr11z dr5z) dr5z) dr5z)

# f20 = dr7z + (-dr5z) + (-dr5z) + (-dr5z)
f20 = (+ (+ (+ dr7z (- 0.0 dr5z)) (- 0.0 dr5z)) (- 0.0 dr5z))

# f22 = 0.5*(0.5*n18)
f22 = (+ (+ (+ (+ (+ (* 0.5 (+ (+ (* 0.5 n18) 0.0) 0.0)) 0.0) 0.0) 0.0) 0.0) 0.0)

[initial]
alternate = 0.9760229836863933
angles = [["hip_r_flex", 0.2], ["knee_r_flex", 0.05], ["hip_l_flex", -0.15], ["knee_l_flex", 0.1]]
flat_feet = true
forward_speed = 0.3
lateral_speed = 0.0

[[neural.connections]]
from = 8
to = 2
weight = -0.6284053027391647

[[neural.connections]]
from = 2
to = 8
weight = -0.6284053027391647

[[neural.connections]]
from = 9
to = 3
weight = -0.6284053027391647

[[neural.connections]]
from = 3
to = 9
weight = -0.6284053027391647

[[neural.connections]]
from = 3
to = 4
weight = -1.5256602156593961

[[neural.connections]]
from = 2
to = 5
weight = -1.5256602156593961

[[neural.connections]]
from = 3
to = 6
weight = -1.2994014586762845

[[neural.connections]]
from = 2
to = 7
weight = -1.2994014586762845

[[neural.connections]]
from = 9
to = 10
weight = -1.5256602156593961

[[neural.connections]]
from = 8
to = 11
weight = -1.5256602156593961

[[neural.connections]]
from = 9
to = 12
weight = -1.2994014586762845

[[neural.connections]]
from = 8
to = 13
weight = -1.2994014586762845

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
beta = 2.031798350923169
tau = 0.0444
tau_prime = 0.533
u0 = 2.6301257330838173
w = 1.5439337621147857

[[neural.oscillators]]
beta = 1.6543283213914581
tau = 0.0444
tau_prime = 0.533
u0 = 0.2192622002882736
w = 0.3153587797525124

[[neural.oscillators]]
beta = 1.6543283213914581
tau = 0.0444
tau_prime = 0.533
u0 = 0.2192622002882736
w = 0.3153587797525124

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
