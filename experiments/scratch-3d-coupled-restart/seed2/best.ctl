# evobiped controller v1
# body: 3d
# best of evobiped evolve: seed 2, generation 246, fitness 454.1552497031088, steps 4, distance 3.090524970310935 m
# run hash bc21ffacccd24547
# scored over the run's horizon then, 4 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = (n18*r16x + r16x)*r16x + (r16x + n18*r16x)
f0 = (+ (* (+ (* n18 r16x) r16x) r16x) (+ r16x (* n18 r16x)))

# f2 = r13x
f2 = (+ r13x 0.0)

# f4 = 0
f4 = (* 4.0 (* 4.0 0.0))

# f6 = ax_r + 8*(-0.5*r14y)
f6 = (+ (+ (+ ax_r (* 8.0 (+ (+ (* -0.5 r14y) 0.0) 0.0))) 0.0) 0.0)

# f8 = r9x
f8 = (+ r9x 0.0)

# f10 = 0
f10 = (* 4.0 (* 4.0 0.0))

# f12 = -ax_l + 8*(-0.5*r16y)
f12 = (+ (+ (+ (- 0.0 ax_l) (* 8.0 (+ (+ (* -0.5 r16y) 0.0) 0.0))) 0.0) 0.0)

# f14 = dr13y + dr13y
f14 = (+ dr13y dr13y)

# f16 = -1*n18 - (-1)*(n18 + n18)
f16 = (- (* -1.0 (+ (+ (+ (+ n18 0.0) 0.0) 0.0) (+ (+ 0.0 0.0) 0.0))) (* -1.0 (+ (+ (+ (+ n18 0.0) 0.0) 0.0) (+ (+ (+ (+ (+ n18 0.0) 0.0) 0.0) 0.0) 0.0))))

# f18 = ay_l + ay_l
f18 = (+ (+ ay_l 0.0) (+ (+ ay_l 0.0) 0.0))

# f20 = ay_r + ay_r
f20 = (+ (+ ay_r 0.0) (+ (+ ay_r 0.0) 0.0))

# f22 = dr9y + dr9y
f22 = (+ dr9y dr9y)

[initial]
alternate = 0.4000545130457269
angles = [["hip_r_flex", 0.2], ["knee_r_flex", 0.05], ["hip_l_flex", -0.15], ["knee_l_flex", 0.1]]
flat_feet = true
forward_speed = 0.3
lateral_speed = 0.0

[[neural.connections]]
from = 8
to = 2
weight = -1.0541783825390119

[[neural.connections]]
from = 2
to = 8
weight = -1.0541783825390119

[[neural.connections]]
from = 9
to = 3
weight = -1.0541783825390119

[[neural.connections]]
from = 3
to = 9
weight = -1.0541783825390119

[[neural.connections]]
from = 3
to = 4
weight = -0.43905597432597787

[[neural.connections]]
from = 2
to = 5
weight = -0.43905597432597787

[[neural.connections]]
from = 3
to = 6
weight = -1.7442350881101685

[[neural.connections]]
from = 2
to = 7
weight = -1.7442350881101685

[[neural.connections]]
from = 9
to = 10
weight = -0.43905597432597787

[[neural.connections]]
from = 8
to = 11
weight = -0.43905597432597787

[[neural.connections]]
from = 9
to = 12
weight = -1.7442350881101685

[[neural.connections]]
from = 8
to = 13
weight = -1.7442350881101685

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
