# evobiped controller v1
# body: 3d
# best of evobiped evolve: seed 5, generation 281, fitness 344.88605204228816, steps 3, distance 2.112105204228855 m
# run hash 4bb3f0e3a49b2905
# scored over the run's horizon then, 4 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = 0
f0 = 0.0

# f2 = dr16z
f2 = dr16z

# f4 = -0.15656 - dr8y - dr1x
f4 = (- (- (+ (* -8.0 0.0) -0.1565602032057951) dr8y) dr1x)

# f6 = 126.597
f6 = (+ 63.29868109709891 63.29868109709891)

# f8 = dr14z
f8 = dr14z

# f10 = -0.15656 - dr12y - (-dr1x)
f10 = (- (- (+ (* -8.0 0.0) -0.1565602032057951) dr12y) (- 0.0 dr1x))

# f12 = 126.597
f12 = (+ 63.29868109709891 63.29868109709891)

# f14 = (r13x + ((r13x + (dr9y - r17y - H(r13x)) + H(r7y + 11.3945))*(H((r13x*r13x - (r7y + 11.3945))*r13x)*r13x) + (H(r13x) + (dr9y - r17y - (H(r13x) + (r7y + 11.3945))))) + (H(r13x + r11z) + H((H(r17y + 11.3945) - (r17y + 11.3945))*r13x)*r13x + 1))*0.00268176
f14 = (* (+ (+ r13x (+ (* (+ (+ r13x (- (- dr9y r17y) (H r13x))) (H (+ r7y 11.394468793164123))) (* (H (* (- (* r13x r13x) (+ r7y 11.394468793164123)) r13x)) r13x)) (+ (H r13x) (- (- dr9y r17y) (+ (H r13x) (+ r7y 11.394468793164123)))))) (+ (+ (H (+ r13x r11z)) (* (H (* (- (H (+ r17y 11.394468793164123)) (+ r17y 11.394468793164123)) r13x)) r13x)) (H (H (+ r17y 11.394468793164123))))) 0.002681759638090586)

# f16 = 1
f16 = (H (H (H (H (H 32.0)))))

# f18 = 32*(-r1x - r1x - r1x - r1x) + (-r1x - r1x - r1x - r1x - r1x - r1x) + (ay_l - r1x + (-r1x - r1x - r1x + (-r1x)))
f18 = (+ (+ (+ (* 32.0 (- (- (- (- (- r1x r1x) r1x) r1x) r1x) r1x)) 0.0) (- (- (- (- (- (- (- r1x r1x) r1x) r1x) r1x) r1x) r1x) r1x)) (+ (- ay_l r1x) (+ (- (- (- (- (- r1x r1x) (- r1x r1x)) r1x) r1x) r1x) (- (- r1x r1x) r1x))))

# f20 = 32*(-(-r1x) - (-r1x) - (-r1x) - (-r1x)) + (-(-r1x) - (-r1x) - (-r1x) - (-r1x) - (-r1x) - (-r1x)) + (ay_r - (-r1x) + (-(-r1x) - (-r1x) - (-r1x) + (-(-r1x))))
f20 = (+ (+ (+ (* 32.0 (- (- (- (- (- (- 0.0 r1x) (- 0.0 r1x)) (- 0.0 r1x)) (- 0.0 r1x)) (- 0.0 r1x)) (- 0.0 r1x))) 0.0) (- (- (- (- (- (- (- (- 0.0 r1x) (- 0.0 r1x)) (- 0.0 r1x)) (- 0.0 r1x)) (- 0.0 r1x)) (- 0.0 r1x)) (- 0.0 r1x)) (- 0.0 r1x))) (+ (- ay_r (- 0.0 r1x)) (+ (- (- (- (- (- (- 0.0 r1x) (- 0.0 r1x)) (- (- 0.0 r1x) (- 0.0 r1x))) (- 0.0 r1x)) (- 0.0 r1x)) (- 0.0 r1x)) (- (- (- 0.0 r1x) (- 0.0 r1x)) (- 0.0 r1x)))))

# f22 = (r9x + ((r9x + (dr13y - r15y - H(r9x)) + H(r11y + 11.3945))*(H((r9x*r9x - (r11y + 11.3945))*r9x)*r9x) + (H(r9x) + (dr13y - r15y - (H(r9x) + (r11y + 11.3945))))) + (H(r9x + r7z) + H((H(r15y + 11.3945) - (r15y + 11.3945))*r9x)*r9x + 1))*0.00268176
f22 = (* (+ (+ r9x (+ (* (+ (+ r9x (- (- dr13y r15y) (H r9x))) (H (+ r11y 11.394468793164123))) (* (H (* (- (* r9x r9x) (+ r11y 11.394468793164123)) r9x)) r9x)) (+ (H r9x) (- (- dr13y r15y) (+ (H r9x) (+ r11y 11.394468793164123)))))) (+ (+ (H (+ r9x r7z)) (* (H (* (- (H (+ r15y 11.394468793164123)) (+ r15y 11.394468793164123)) r9x)) r9x)) (H (H (+ r15y 11.394468793164123))))) 0.002681759638090586)

[initial]
alternate = 0.20359408682798685
angles = [["hip_r_flex", 0.2], ["knee_r_flex", 0.05], ["hip_l_flex", -0.15], ["knee_l_flex", 0.1]]
flat_feet = true
forward_speed = 0.3
lateral_speed = 0.0

[[neural.connections]]
from = 8
to = 2
weight = -1.2890825919296305

[[neural.connections]]
from = 2
to = 8
weight = -1.2890825919296305

[[neural.connections]]
from = 9
to = 3
weight = -1.2890825919296305

[[neural.connections]]
from = 3
to = 9
weight = -1.2890825919296305

[[neural.connections]]
from = 3
to = 4
weight = -1.4903707230477075

[[neural.connections]]
from = 2
to = 5
weight = -1.4903707230477075

[[neural.connections]]
from = 3
to = 6
weight = -1.2897738073614244

[[neural.connections]]
from = 2
to = 7
weight = -1.2897738073614244

[[neural.connections]]
from = 9
to = 10
weight = -1.4903707230477075

[[neural.connections]]
from = 8
to = 11
weight = -1.4903707230477075

[[neural.connections]]
from = 9
to = 12
weight = -1.2897738073614244

[[neural.connections]]
from = 8
to = 13
weight = -1.2897738073614244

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
