# evobiped controller v1
# body: 3d
# best of evobiped evolve: seed 1, generation 144, fitness 420.4944169514905, steps 2, distance 1.0068136612941136 m
# run hash c6e1fd7aeccf6310
# scored over the run's horizon then, 4 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = 0
f0 = 0.0

# f2 = -4.86097
f2 = (+ (+ -0.49929463013405895 -3.862376137630332) -0.49929463013405895)

# f4 = -8
f4 = (+ (+ -4.0 0.0) (+ -4.0 0.0))

# f6 = 0
f6 = (+ (* 1.0 (+ (* 1.0 (- ax_r ax_r)) 0.0)) 0.0)

# f8 = -4.86097
f8 = (+ (+ -0.49929463013405895 -3.862376137630332) -0.49929463013405895)

# f10 = -8
f10 = (+ (+ -4.0 0.0) (+ -4.0 0.0))

# f12 = 0
f12 = (+ (* 1.0 (+ (* 1.0 (- (- 0.0 ax_l) (- 0.0 ax_l))) 0.0)) 0.0)

# f14 = 0
f14 = (* 4.0 0.0)

# f16 = 2*r11z + (r11z + r11z + 8*r11z + 4*r11z + (r11z + r11z + (4*r11z + r11z*r11z + (r11z + r11z)))*(4*r11z) + r11z) + (r11z + r11z + (r11z + r11z + (4*r11z + r11z*r11z)*r11z + r11z*r11z)*r11z)
f16 = (+ (+ (+ (* 2.0 r11z) (+ (+ (+ (+ (+ r11z r11z) (* 8.0 r11z)) (* 4.0 r11z)) (* (+ (+ r11z r11z) (+ (+ (* 4.0 r11z) (* r11z r11z)) (+ r11z r11z))) (* 4.0 r11z))) r11z)) (+ (+ (+ r11z r11z) (* (+ (+ (+ (+ r11z r11z) 0.0) (* (+ (* 4.0 r11z) (* r11z r11z)) r11z)) (* r11z r11z)) r11z)) 0.0)) 0.0)

# f18 = dr11z - n17 + dr11z - (-(dr11z + H(n17))) - dr7x - dr7x + (dr8y - n17 + (dr11z + H(dr11z + dr11z) + (-0.413498))) + 1
f18 = (+ (+ (- (+ (- (- (+ (- dr11z n17) dr11z) (- (- (- dr8y n17) (- dr8y n17)) (+ (+ dr11z 0.0) (H n17)))) dr7x) (H -0.5)) dr7x) (+ (- dr8y n17) (+ (+ (+ dr11z 0.0) (H (+ (- dr11z (- (- dr8y n17) (- dr8y n17))) dr11z))) -0.41349792036290633))) (H (H (- (- dr8y n17) (- dr8y n17)))))

# f20 = dr7z - n16 + dr7z - (-(dr7z + H(n16))) - dr11x - dr11x + (dr12y - n16 + (dr7z + H(dr7z + dr7z) + (-0.413498))) + 1
f20 = (+ (+ (- (+ (- (- (+ (- dr7z n16) dr7z) (- (- (- dr12y n16) (- dr12y n16)) (+ (+ dr7z 0.0) (H n16)))) dr11x) (H -0.5)) dr11x) (+ (- dr12y n16) (+ (+ (+ dr7z 0.0) (H (+ (- dr7z (- (- dr12y n16) (- dr12y n16))) dr7z))) -0.41349792036290633))) (H (H (- (- dr12y n16) (- dr12y n16)))))

# f22 = 0
f22 = (* 4.0 0.0)

[initial]
alternate = 0.8477455163237883
angles = [["hip_r_flex", 0.2], ["knee_r_flex", 0.05], ["hip_l_flex", -0.15], ["knee_l_flex", 0.1]]
flat_feet = true
forward_speed = 0.3
lateral_speed = 0.0

[[neural.connections]]
from = 8
to = 2
weight = -1.9678446460743313

[[neural.connections]]
from = 2
to = 8
weight = -1.9678446460743313

[[neural.connections]]
from = 9
to = 3
weight = -1.9678446460743313

[[neural.connections]]
from = 3
to = 9
weight = -1.9678446460743313

[[neural.connections]]
from = 3
to = 4
weight = -1.5453750416505385

[[neural.connections]]
from = 2
to = 5
weight = -1.5453750416505385

[[neural.connections]]
from = 3
to = 6
weight = -1.22881404933616

[[neural.connections]]
from = 2
to = 7
weight = -1.22881404933616

[[neural.connections]]
from = 9
to = 10
weight = -1.5453750416505385

[[neural.connections]]
from = 8
to = 11
weight = -1.5453750416505385

[[neural.connections]]
from = 9
to = 12
weight = -1.22881404933616

[[neural.connections]]
from = 8
to = 13
weight = -1.22881404933616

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
time = 100.0

[walk.steps]
confirm_time = 0.2
min_air_time = 0.1
min_step_length = 0.05
