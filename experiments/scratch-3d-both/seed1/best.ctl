# evobiped controller v1
# body: 3d
# best of evobiped evolve: seed 1, generation 213, fitness 235.5715047032901, steps 2, distance 1.6924952720904138 m
# run hash e0ad0f791271a91d
# scored over the run's horizon then, 4 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = 1.2255*(-0.671163*dr2y) + (-0.0706063)
f0 = (+ (* 1.2254950547845085 (* -0.6711627014218509 dr2y)) -0.07060630249876669)

# f2 = 0.545858*dr7z + 0.195425
f2 = (+ (* 0.5458581841123207 dr7z) 0.1954246639649558)

# f4 = -8.5022
f4 = (+ -8.0 -0.502204687764249)

# f6 = 1.65621*(r16x - n15 - (r16x - (r16x - n15))) - (r16x - (r16x - (r16x - n15))) + (r16x - n15)
f6 = (+ (- (* 1.6562095443423723 (- (- r16x n15) (- r16x (+ (- r16x n15) 0.0)))) (- r16x (+ (+ (+ (- r16x (- r16x n15)) 0.0) 0.0) 0.0))) (+ (- r16x n15) 0.0))

# f8 = 0.545858*dr11z + 0.195425
f8 = (+ (* 0.5458581841123207 dr11z) 0.1954246639649558)

# f10 = -8.5022
f10 = (+ -8.0 -0.502204687764249)

# f12 = 1.65621*(r14x - n23 - (r14x - (r14x - n23))) - (r14x - (r14x - (r14x - n23))) + (r14x - n23)
f12 = (+ (- (* 1.6562095443423723 (- (- r14x n23) (- r14x (+ (- r14x n23) 0.0)))) (- r14x (+ (+ (+ (- r14x (- r14x n23)) 0.0) 0.0) 0.0))) (+ (- r14x n23) 0.0))

# f14 = dr9x + (-0.724841)
f14 = (+ dr9x -0.7248413323045542)

# f16 = r9y
f16 = r9y

# f18 = 0
f18 = (+ (+ 0.0 0.0) 0.0)

# f20 = 0
f20 = (+ (+ 0.0 0.0) 0.0)

# f22 = dr13x + (-0.724841)
f22 = (+ dr13x -0.7248413323045542)

[initial]
alternate = 0.07687889672046583
angles = [["hip_r_flex", 0.2], ["knee_r_flex", 0.05], ["hip_l_flex", -0.15], ["knee_l_flex", 0.1]]
flat_feet = true
forward_speed = 0.3
lateral_speed = 0.0

[[neural.connections]]
from = 8
to = 2
weight = -0.758180525490217

[[neural.connections]]
from = 2
to = 8
weight = -0.758180525490217

[[neural.connections]]
from = 9
to = 3
weight = -0.758180525490217

[[neural.connections]]
from = 3
to = 9
weight = -0.758180525490217

[[neural.connections]]
from = 3
to = 4
weight = -0.205552320980521

[[neural.connections]]
from = 2
to = 5
weight = -0.205552320980521

[[neural.connections]]
from = 3
to = 6
weight = -0.4606500356433276

[[neural.connections]]
from = 2
to = 7
weight = -0.4606500356433276

[[neural.connections]]
from = 9
to = 10
weight = -0.205552320980521

[[neural.connections]]
from = 8
to = 11
weight = -0.205552320980521

[[neural.connections]]
from = 9
to = 12
weight = -0.4606500356433276

[[neural.connections]]
from = 8
to = 13
weight = -0.4606500356433276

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
beta = 2.2174134482895007
tau = 0.0444
tau_prime = 0.533
u0 = 0.28957681576148175
w = 0.7414590956132548

[[neural.oscillators]]
beta = 2.4753136147135906
tau = 0.0444
tau_prime = 0.533
u0 = 5.778563628356849
w = 1.6278375617727476

[[neural.oscillators]]
beta = 2.4753136147135906
tau = 0.0444
tau_prime = 0.533
u0 = 5.778563628356849
w = 1.6278375617727476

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
