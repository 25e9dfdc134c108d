# evobiped controller v1
# body: 3d
# best of evobiped evolve: seed 2, generation 202, fitness 240.61533724385623, steps 2, distance 2.076033724385786 m
# run hash 2a5f0676acbe625b
# scored over the run's horizon then, 4 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = K(r16x)
f0 = (K r16x)

# f2 = 0.043683
f2 = (+ 0.0023547750128188327 0.04132819887715169)

# f4 = -0
f4 = (* -8.0 0.0)

# f6 = 2*(2*(2*(8*ax_r + n1))) + (2 + 2*(8*ax_r + n1)) + n1 + 4*(2*(2*(2*(8*ax_r))) + n1) + (8*(2*(2*(2*(8*ax_r)))) + (8 + 2*(2 + 2*(8*ax_r))) + n1)
f6 = (+ (+ (+ (+ (* 2.0 (* 2.0 (* 2.0 (+ (* 8.0 ax_r) n1)))) (+ 2.0 (* 2.0 (+ (* 8.0 ax_r) n1)))) n1) (* 4.0 (+ (* 2.0 (* 2.0 (* 2.0 (* 8.0 ax_r)))) n1))) (+ (+ (* 8.0 (* 2.0 (* 2.0 (* 2.0 (* 8.0 ax_r))))) (+ 8.0 (* 2.0 (+ 2.0 (* 2.0 (* 8.0 ax_r)))))) n1))

# f8 = 0.043683
f8 = (+ 0.0023547750128188327 0.04132819887715169)

# f10 = -0
f10 = (* -8.0 0.0)

# f12 = 2*(2*(2*(8*(-ax_l) + n1))) + (2 + 2*(8*(-ax_l) + n1)) + n1 + 4*(2*(2*(2*(8*(-ax_l)))) + n1) + (8*(2*(2*(2*(8*(-ax_l))))) + (8 + 2*(2 + 2*(8*(-ax_l)))) + n1)
f12 = (+ (+ (+ (+ (* 2.0 (* 2.0 (* 2.0 (+ (* 8.0 (- 0.0 ax_l)) n1)))) (+ 2.0 (* 2.0 (+ (* 8.0 (- 0.0 ax_l)) n1)))) n1) (* 4.0 (+ (* 2.0 (* 2.0 (* 2.0 (* 8.0 (- 0.0 ax_l))))) n1))) (+ (+ (* 8.0 (* 2.0 (* 2.0 (* 2.0 (* 8.0 (- 0.0 ax_l)))))) (+ 8.0 (* 2.0 (+ 2.0 (* 2.0 (* 8.0 (- 0.0 ax_l))))))) n1))

# f14 = -8*K(r14x)
f14 = (* -8.0 (K r14x))

# f16 = 8*(0.5*(8*(8*ax_l))) + 8*ax_l
f16 = (+ (* 8.0 (* 0.5 (* 8.0 (* 8.0 ax_l)))) (* 8.0 ax_l))

# f18 = 8*(16*ay_l)
f18 = (* 8.0 (* 16.0 ay_l))

# f20 = 8*(16*ay_r)
f20 = (* 8.0 (* 16.0 ay_r))

# f22 = -8*K(r16x)
f22 = (* -8.0 (K r16x))

[initial]
alternate = 0.8024059434769586
angles = [["hip_r_flex", 0.2], ["knee_r_flex", 0.05], ["hip_l_flex", -0.15], ["knee_l_flex", 0.1]]
flat_feet = true
forward_speed = 0.3
lateral_speed = 0.0

[[neural.connections]]
from = 8
to = 2
weight = -0.8553853188065759

[[neural.connections]]
from = 2
to = 8
weight = -0.8553853188065759

[[neural.connections]]
from = 9
to = 3
weight = -0.8553853188065759

[[neural.connections]]
from = 3
to = 9
weight = -0.8553853188065759

[[neural.connections]]
from = 3
to = 4
weight = -2.0

[[neural.connections]]
from = 2
to = 5
weight = -2.0

[[neural.connections]]
from = 3
to = 6
weight = -1.1729118451077432

[[neural.connections]]
from = 2
to = 7
weight = -1.1729118451077432

[[neural.connections]]
from = 9
to = 10
weight = -2.0

[[neural.connections]]
from = 8
to = 11
weight = -2.0

[[neural.connections]]
from = 9
to = 12
weight = -1.1729118451077432

[[neural.connections]]
from = 8
to = 13
weight = -1.1729118451077432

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
