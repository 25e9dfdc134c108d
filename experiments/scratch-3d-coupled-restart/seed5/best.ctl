# evobiped controller v1
# body: 3d
# best of evobiped evolve: seed 5, generation 263, fitness 454.88169055960685, steps 4, distance 2.693669055960586 m
# run hash 968c8938a49f28ca
# scored over the run's horizon then, 4 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = 8*(K(gy)*(day_l - gy + (-0.226075))) + K(gy)
f0 = (+ (* 8.0 (* (K gy) (+ (- day_l gy) -0.22607542038644765))) (K gy))

# f2 = gy*(dr5y + (dr16z - 0.0240804 - (K(dr16z) + dr16z) - K(dr5y))*K(dr5y)) + (gy*(dr16z - (-0.196171) + (dr16z - K(dr5y))*K(dr16z)) + (dr16z - (K(dr5y) + dr16z) - K(dr5y))*K(dr5y))*K(dr5y) + K(dr5y)
f2 = (+ (+ (* gy (+ dr5y (* (- (- (- dr16z 0.02408035399198752) (+ (K dr16z) dr16z)) (K dr5y)) (K (K dr5y))))) (* (+ (* gy (+ (- dr16z -0.19617137714532928) (* (- dr16z (K dr5y)) (K (K dr16z))))) (* (- (- dr16z (+ (K dr5y) dr16z)) (K dr5y)) (K dr5y))) (K dr5y))) (K dr5y))

# f4 = dr8y - r5z - (0.5*dr14z - (dr8y - (0.247593*(K(0.5*dr14z + (0.5*dr14z - (dr8y + dr8y))) - (dr8y - r5z)) + r5z)))
f4 = (- (- dr8y r5z) (- (* 0.5 dr14z) (- dr8y (+ (* 0.24759301485976995 (- (K (+ (* 0.5 dr14z) (- (* 0.5 dr14z) (+ dr8y dr8y)))) (- dr8y r5z))) r5z))))

# f6 = 0
f6 = (+ (* 8.0 (- dr9y dr9y)) 0.0)

# f8 = (-gy)*(dr5y + (dr14z - 0.0240804 - (K(dr14z) + dr14z) - K(dr5y))*K(dr5y)) + ((-gy)*(dr14z - (-0.196171) + (dr14z - K(dr5y))*K(dr14z)) + (dr14z - (K(dr5y) + dr14z) - K(dr5y))*K(dr5y))*K(dr5y) + K(dr5y)
f8 = (+ (+ (* (- 0.0 gy) (+ dr5y (* (- (- (- dr14z 0.02408035399198752) (+ (K dr14z) dr14z)) (K dr5y)) (K (K dr5y))))) (* (+ (* (- 0.0 gy) (+ (- dr14z -0.19617137714532928) (* (- dr14z (K dr5y)) (K (K dr14z))))) (* (- (- dr14z (+ (K dr5y) dr14z)) (K dr5y)) (K dr5y))) (K dr5y))) (K dr5y))

# f10 = dr12y - (-r5z) - (0.5*dr16z - (dr12y - (0.247593*(K(0.5*dr16z + (0.5*dr16z - (dr12y + dr12y))) - (dr12y - (-r5z))) + (-r5z))))
f10 = (- (- dr12y (- 0.0 r5z)) (- (* 0.5 dr16z) (- dr12y (+ (* 0.24759301485976995 (- (K (+ (* 0.5 dr16z) (- (* 0.5 dr16z) (+ dr12y dr12y)))) (- dr12y (- 0.0 r5z)))) (- 0.0 r5z)))))

# f12 = 0
f12 = (+ (* 8.0 (- dr13y dr13y)) 0.0)

# f14 = 0
f14 = (* 0.5 0.0)

# f16 = 8*(n14 + n14 + (n14 + n14) + n14)
f16 = (+ (* 8.0 (+ (+ (+ n14 n14) (+ (+ n14 0.0) n14)) n14)) 0.0)

# f18 = ay_l + 2*(ay_l + (ay_l + 2*(ay_l + (ay_l - r1x - r1x))))
f18 = (+ ay_l (* 2.0 (+ ay_l (+ ay_l (* 2.0 (+ ay_l (- (* 1.0 (- (+ ay_l 0.0) r1x)) r1x)))))))

# f20 = ay_r + 2*(ay_r + (ay_r + 2*(ay_r + (ay_r - (-r1x) - (-r1x)))))
f20 = (+ ay_r (* 2.0 (+ ay_r (+ ay_r (* 2.0 (+ ay_r (- (* 1.0 (- (+ ay_r 0.0) (- 0.0 r1x))) (- 0.0 r1x))))))))

# f22 = 0
f22 = (* 0.5 0.0)

[initial]
alternate = 0.3864193612115744
angles = [["hip_r_flex", 0.2], ["knee_r_flex", 0.05], ["hip_l_flex", -0.15], ["knee_l_flex", 0.1]]
flat_feet = true
forward_speed = 0.3
lateral_speed = 0.0

[[neural.connections]]
from = 8
to = 2
weight = -1.3563716888275705

[[neural.connections]]
from = 2
to = 8
weight = -1.3563716888275705

[[neural.connections]]
from = 9
to = 3
weight = -1.3563716888275705

[[neural.connections]]
from = 3
to = 9
weight = -1.3563716888275705

[[neural.connections]]
from = 3
to = 4
weight = -1.1745731537711792

[[neural.connections]]
from = 2
to = 5
weight = -1.1745731537711792

[[neural.connections]]
from = 3
to = 6
weight = -1.3591757311894916

[[neural.connections]]
from = 2
to = 7
weight = -1.3591757311894916

[[neural.connections]]
from = 9
to = 10
weight = -1.1745731537711792

[[neural.connections]]
from = 8
to = 11
weight = -1.1745731537711792

[[neural.connections]]
from = 9
to = 12
weight = -1.3591757311894916

[[neural.connections]]
from = 8
to = 13
weight = -1.3591757311894916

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
