# evobiped controller v1
# body: 3d
# best of evobiped evolve: seed 4, generation 76, fitness 599.986764948352, steps 6, distance 2.113031485181887 m
# run hash ad3b87f69532d6e0
# scored over the run's horizon then, 4 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = 0.0206835
f0 = 0.020683532957892936

# f2 = dr7z - s_l
f2 = (- dr7z s_l)

# f4 = (n21 + n21)*n21*(2*(n21 + n21))*n21
f4 = (+ (* (* (* (+ (+ (* 0.0 n21) n21) (+ 0.0 (+ n21 0.0))) (+ n21 0.0)) (* 2.0 (+ (+ n21 0.0) n21))) (+ (* 0.0 (* (* (+ n21 0.0) (+ (+ n21 0.0) n21)) 0.0)) n21)) 0.0)

# f6 = (s_l + s_l + s_l)*(s_l + s_l + s_l)
f6 = (* (+ (+ s_l s_l) s_l) (+ (+ s_l s_l) s_l))

# f8 = dr11z - s_r
f8 = (- dr11z s_r)

# f10 = (n19 + n19)*n19*(2*(n19 + n19))*n19
f10 = (+ (* (* (* (+ (+ (* 0.0 n19) n19) (+ 0.0 (+ n19 0.0))) (+ n19 0.0)) (* 2.0 (+ (+ n19 0.0) n19))) (+ (* 0.0 (* (* (+ n19 0.0) (+ (+ n19 0.0) n19)) 0.0)) n19)) 0.0)

# f12 = (s_r + s_r + s_r)*(s_r + s_r + s_r)
f12 = (* (+ (+ s_r s_r) s_r) (+ (+ s_r s_r) s_r))

# f14 = 2 + n15
f14 = (+ 2.0 n15)

# f16 = dax_l
f16 = dax_l

# f18 = r5z + dr1x + r5z
f18 = (+ (+ (+ (+ (+ r5z dr1x) 0.0) 0.0) 0.0) r5z)

# f20 = -r5z + (-dr1x) + (-r5z)
f20 = (+ (+ (+ (+ (+ (- 0.0 r5z) (- 0.0 dr1x)) 0.0) 0.0) 0.0) (- 0.0 r5z))

# f22 = 2 + n23
f22 = (+ 2.0 n23)

[initial]
alternate = 0.7087597738283793
angles = [["hip_r_flex", 0.2], ["knee_r_flex", 0.05], ["hip_l_flex", -0.15], ["knee_l_flex", 0.1]]
flat_feet = true
forward_speed = 0.3
lateral_speed = 0.0

[[neural.connections]]
from = 8
to = 2
weight = -1.1718860560696371

[[neural.connections]]
from = 2
to = 8
weight = -1.1718860560696371

[[neural.connections]]
from = 9
to = 3
weight = -1.1718860560696371

[[neural.connections]]
from = 3
to = 9
weight = -1.1718860560696371

[[neural.connections]]
from = 3
to = 4
weight = -1.6048876945208088

[[neural.connections]]
from = 2
to = 5
weight = -1.6048876945208088

[[neural.connections]]
from = 3
to = 6
weight = -0.674471171174791

[[neural.connections]]
from = 2
to = 7
weight = -0.674471171174791

[[neural.connections]]
from = 9
to = 10
weight = -1.6048876945208088

[[neural.connections]]
from = 8
to = 11
weight = -1.6048876945208088

[[neural.connections]]
from = 9
to = 12
weight = -0.674471171174791

[[neural.connections]]
from = 8
to = 13
weight = -0.674471171174791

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
