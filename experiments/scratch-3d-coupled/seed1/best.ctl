# evobiped controller v1
# body: 3d
# best of evobiped evolve: seed 1, generation 257, fitness 887.593283547894, steps 9, distance 3.094048038363732 m
# run hash 0584a7671a17b4ec
# scored over the run's horizon then, 4 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = 0
f0 = 0.0

# f2 = (2*r16z + dr1x)*r16z + ((2*((2*r16z + 2*r16z)*r16z + 2*r16z) + 2*(2*r16z*r16z + (2*r16z + ax_r + (dr1x + dr1x))))*r16z + (2*r16z + ax_r + (dr1x + dr1x)) + dr1x)
f2 = (+ (* (+ (* 2.0 r16z) (+ dr1x 0.0)) r16z) (+ (+ (* (+ (* 2.0 (+ (* (+ (* 2.0 r16z) (* 2.0 r16z)) r16z) (* 2.0 r16z))) (* 2.0 (+ (* (* 2.0 r16z) r16z) (+ (+ (* 2.0 r16z) ax_r) (+ dr1x dr1x))))) r16z) (+ (+ (* 2.0 r16z) ax_r) (+ dr1x dr1x))) dr1x))

# f4 = dax_r
f4 = dax_r

# f6 = 1
f6 = (H (H (+ (H (H 2.0)) 2.0)))

# f8 = (2*r14z + (-dr1x))*r14z + ((2*((2*r14z + 2*r14z)*r14z + 2*r14z) + 2*(2*r14z*r14z + (2*r14z + (-ax_l) + (-dr1x + (-dr1x)))))*r14z + (2*r14z + (-ax_l) + (-dr1x + (-dr1x))) + (-dr1x))
f8 = (+ (* (+ (* 2.0 r14z) (+ (- 0.0 dr1x) 0.0)) r14z) (+ (+ (* (+ (* 2.0 (+ (* (+ (* 2.0 r14z) (* 2.0 r14z)) r14z) (* 2.0 r14z))) (* 2.0 (+ (* (* 2.0 r14z) r14z) (+ (+ (* 2.0 r14z) (- 0.0 ax_l)) (+ (- 0.0 dr1x) (- 0.0 dr1x)))))) r14z) (+ (+ (* 2.0 r14z) (- 0.0 ax_l)) (+ (- 0.0 dr1x) (- 0.0 dr1x)))) (- 0.0 dr1x)))

# f10 = -dax_l
f10 = (- 0.0 dax_l)

# f12 = 1
f12 = (H (H (+ (H (H 2.0)) 2.0)))

# f14 = 0.125
f14 = (* (* 0.5 0.5) 0.5)

# f16 = dr8y + dr1y + dr1y + (H(dr8y) - dr1y + 4*(-4*(dr8y + r12y))) + H(dr5x) + 4*(-4*(dr8y + dr1y)) + (H(dr8y) + (-4)*(dr8y + dr1y) - (dr8y + dr1y))
f16 = (+ (+ (+ (+ (+ (+ dr8y dr1y) dr1y) (+ (- (H dr8y) dr1y) (* 4.0 (* -4.0 (+ dr8y r12y))))) (H dr5x)) (* 4.0 (* -4.0 (+ dr8y dr1y)))) (- (+ (H dr8y) (* -4.0 (+ dr8y dr1y))) (+ dr8y dr1y)))

# f18 = dr2x + (0.5*dr2x + (dr2x + (dr2x + dr2x))) + 0.5*(dr2x + (dr2x + dr2x)) + (dr2x + (dr2x + dr2x)) + 0.5*(dr2x + (dr2x + dr2x)) + (dr2x + (dr2x + (dr2x + dr2x)))
f18 = (+ (+ (+ (+ (+ dr2x (+ (* 0.5 (+ (+ dr2x 0.0) 0.0)) (+ dr2x (+ (+ (+ dr2x 0.0) 0.0) (+ dr2x 0.0))))) (* 0.5 (+ dr2x (+ (+ 0.0 0.0) (+ (+ dr2x dr2x) 0.0))))) (+ dr2x (+ dr2x (+ dr2x 0.0)))) (* 0.5 (+ dr2x (+ (+ (+ dr2x dr2x) 0.0) 0.0)))) (+ dr2x (+ dr2x (+ dr2x dr2x))))

# f20 = -dr2x + (0.5*(-dr2x) + (-dr2x + (-dr2x + (-dr2x)))) + 0.5*(-dr2x + (-dr2x + (-dr2x))) + (-dr2x + (-dr2x + (-dr2x))) + 0.5*(-dr2x + (-dr2x + (-dr2x))) + (-dr2x + (-dr2x + (-dr2x + (-dr2x))))
f20 = (+ (+ (+ (+ (+ (- 0.0 dr2x) (+ (* 0.5 (+ (+ (- 0.0 dr2x) 0.0) 0.0)) (+ (- 0.0 dr2x) (+ (+ (+ (- 0.0 dr2x) 0.0) 0.0) (+ (- 0.0 dr2x) 0.0))))) (* 0.5 (+ (- 0.0 dr2x) (+ (+ 0.0 0.0) (+ (+ (- 0.0 dr2x) (- 0.0 dr2x)) 0.0))))) (+ (- 0.0 dr2x) (+ (- 0.0 dr2x) (+ (- 0.0 dr2x) 0.0)))) (* 0.5 (+ (- 0.0 dr2x) (+ (+ (+ (- 0.0 dr2x) (- 0.0 dr2x)) 0.0) 0.0)))) (+ (- 0.0 dr2x) (+ (- 0.0 dr2x) (+ (- 0.0 dr2x) (- 0.0 dr2x)))))

# f22 = 0.125
f22 = (* (* 0.5 0.5) 0.5)

[initial]
alternate = 0.889572910463013
angles = [["hip_r_flex", 0.2], ["knee_r_flex", 0.05], ["hip_l_flex", -0.15], ["knee_l_flex", 0.1]]
flat_feet = true
forward_speed = 0.3
lateral_speed = 0.0

[[neural.connections]]
from = 8
to = 2
weight = -0.6539177757641395

[[neural.connections]]
from = 2
to = 8
weight = -0.6539177757641395

[[neural.connections]]
from = 9
to = 3
weight = -0.6539177757641395

[[neural.connections]]
from = 3
to = 9
weight = -0.6539177757641395

[[neural.connections]]
from = 3
to = 4
weight = -1.7719706150430914

[[neural.connections]]
from = 2
to = 5
weight = -1.7719706150430914

[[neural.connections]]
from = 3
to = 6
weight = -0.4883724763013395

[[neural.connections]]
from = 2
to = 7
weight = -0.4883724763013395

[[neural.connections]]
from = 9
to = 10
weight = -1.7719706150430914

[[neural.connections]]
from = 8
to = 11
weight = -1.7719706150430914

[[neural.connections]]
from = 9
to = 12
weight = -0.4883724763013395

[[neural.connections]]
from = 8
to = 13
weight = -0.4883724763013395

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
