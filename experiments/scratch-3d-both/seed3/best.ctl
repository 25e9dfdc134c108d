# evobiped controller v1
# body: 3d
# best of evobiped evolve: seed 3, generation 62, fitness 241.12332925472836, steps 3, distance 0.7402539423755075 m
# run hash a72f0fc34e78a633
# scored over the run's horizon then, 4 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = 1.67293*(-8.47226*dr7x*(-0.430928*dr17y)) + 0.00137515
f0 = (+ (* 1.6729330000262113 (* (* -8.472262455597743 dr7x) (* -0.43092814812256824 dr17y))) 0.0013751514617915128)

# f2 = -10.0981*r7x + 0.285794
f2 = (+ (* -10.098135120209005 r7x) 0.28579443835963647)

# f4 = 1.31864*(-8.46489*(H(r16y - n5) + (dgz + (0.209783 + r14z)) + (-0.567519*r7x + (dr1x + r5z - (daz_l - day_r))))*dax_l + (-0.00928022)) + (-0.22755)
f4 = (+ (* 1.3186388441163754 (+ (* (* -8.464891431001611 (+ (+ (H (- r16y n5)) (+ dgz (+ 0.20978251786766755 r14z))) (+ (* -0.5675190610518411 r7x) (- (+ dr1x r5z) (- daz_l day_r))))) dax_l) -0.009280222076853271)) -0.22754954271833194)

# f6 = 0.366221
f6 = (+ (* 0.4401914727221167 (+ (+ (* -1.3029051397464233 -0.6385415243835693) 0.0) 0.0)) 0.0)

# f8 = -10.0981*r11x + 0.285794
f8 = (+ (* -10.098135120209005 r11x) 0.28579443835963647)

# f10 = 1.31864*(-8.46489*(H(r14y - n11) + (dgz + (0.209783 + r16z)) + (-0.567519*r11x + (-dr1x + (-r5z) - (-daz_r - day_l))))*(-dax_r) + (-0.00928022)) + (-0.22755)
f10 = (+ (* 1.3186388441163754 (+ (* (* -8.464891431001611 (+ (+ (H (- r14y n11)) (+ dgz (+ 0.20978251786766755 r16z))) (+ (* -0.5675190610518411 r11x) (- (+ (- 0.0 dr1x) (- 0.0 r5z)) (- (- 0.0 daz_r) day_l))))) (- 0.0 dax_r)) -0.009280222076853271)) -0.22754954271833194)

# f12 = 0.366221
f12 = (+ (* 0.4401914727221167 (+ (+ (* -1.3029051397464233 -0.6385415243835693) 0.0) 0.0)) 0.0)

# f14 = 0.5*K(2*(-8*dr1y))
f14 = (+ (* 1.0 (* 0.5 (K (K (+ (* 2.0 (* -8.0 dr1y)) 0.0))))) 0.0)

# f16 = dr14z
f16 = (+ (* 1.0 (* (H (+ (+ (K n3) 0.0) 0.0)) dr14z)) 0.0)

# f18 = K(gy) - n5
f18 = (+ (* 1.0 (+ (* 1.0 (+ (- (K (K gy)) n5) 0.0)) 0.0)) 0.0)

# f20 = K(-gy) - n11
f20 = (+ (* 1.0 (+ (* 1.0 (+ (- (K (K (- 0.0 gy))) n11) 0.0)) 0.0)) 0.0)

# f22 = 0.5*K(2*(-8*dr1y))
f22 = (+ (* 1.0 (* 0.5 (K (K (+ (* 2.0 (* -8.0 dr1y)) 0.0))))) 0.0)

[initial]
alternate = 0.810289355408712
angles = [["hip_r_flex", 0.2], ["knee_r_flex", 0.05], ["hip_l_flex", -0.15], ["knee_l_flex", 0.1]]
flat_feet = true
forward_speed = 0.3
lateral_speed = 0.0

[[neural.connections]]
from = 8
to = 2
weight = -1.6180646120861732

[[neural.connections]]
from = 2
to = 8
weight = -1.6180646120861732

[[neural.connections]]
from = 9
to = 3
weight = -1.6180646120861732

[[neural.connections]]
from = 3
to = 9
weight = -1.6180646120861732

[[neural.connections]]
from = 3
to = 4
weight = -1.377229326756431

[[neural.connections]]
from = 2
to = 5
weight = -1.377229326756431

[[neural.connections]]
from = 3
to = 6
weight = -1.953729461779101

[[neural.connections]]
from = 2
to = 7
weight = -1.953729461779101

[[neural.connections]]
from = 9
to = 10
weight = -1.377229326756431

[[neural.connections]]
from = 8
to = 11
weight = -1.377229326756431

[[neural.connections]]
from = 9
to = 12
weight = -1.953729461779101

[[neural.connections]]
from = 8
to = 13
weight = -1.953729461779101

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
beta = 3.0
tau = 0.0444
tau_prime = 0.533
u0 = 4.585420674883749
w = 2.5

[[neural.oscillators]]
beta = 0.46147401626624085
tau = 0.0444
tau_prime = 0.533
u0 = 0.0
w = 2.002658801729086

[[neural.oscillators]]
beta = 0.46147401626624085
tau = 0.0444
tau_prime = 0.533
u0 = 0.0
w = 2.002658801729086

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
