# evobiped controller v1
# body: planar
# best of evobiped evolve: seed 1, generation 6, fitness 811.2316557894326, steps 8, distance 4.848946731005148 m
# run hash 3690cb1799db516a
# scored over the run's horizon then, 4 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = 4.01234*dr17y + (-0.000475472)
f0 = (+ (* 4.012343995652859 dr17y) -0.0004754719278824114)

# f2 = (0.610727 - s_r)*(1.35516*(ay_r + 0.85514 + (-0.433278)*(dgx*cos(r1z) + dgy*sin(r1z)))) + s_r*(0.679422*(r1y - 0.992268) + (-0.555491)*dr1y) + (0.0812282*(ay_r - ay_l) + s_r*s_l*(1.34839*H(ay_r - ay_l)))
f2 = (+ (+ (* (- 0.6107265897102097 s_r) (* 1.3551638484142876 (+ (+ ay_r 0.8551402340751811) (* -0.43327758351837253 (+ (* dgx (cos r1z)) (* dgy (sin r1z))))))) (* s_r (+ (* 0.6794216677145009 (- r1y 0.9922676832198707)) (* -0.5554905462646238 dr1y)))) (+ (* 0.08122819807402555 (- ay_r ay_l)) (* (* s_r s_l) (* 1.348386123809036 (H (- ay_r ay_l))))))

# f4 = s_r*(-0.773763) + s_r*s_l*(7.3469*H(ay_r - ay_l)) + (0.827551 - s_r)*(4.20103*(ay_r + 1.00447))
f4 = (+ (+ (* s_r -0.7737630872060651) (* (* s_r s_l) (* 7.346897513567463 (H (- ay_r ay_l))))) (* (- 0.8275513573058145 s_r) (* 4.201032359557136 (+ ay_r 1.0044726366663101))))

# f6 = (1.30413 - s_r)*(-0.133057) + s_r*(-1.21317*(ay_r + r8y) + (-0.403451)*(day_r + dr8y) + 0.642325)
f6 = (+ (* (- 1.304132284970152 s_r) -0.1330567368186715) (* s_r (+ (+ (* -1.2131692345936782 (+ ay_r r8y)) (* -0.403451300895576 (+ day_r dr8y))) 0.6423245994874922)))

# f8 = (0.610727 - s_l)*(1.35516*(ay_l + 0.85514 + (-0.433278)*(dgx*cos(r1z) + dgy*sin(r1z)))) + s_l*(0.679422*(r1y - 0.992268) + (-0.555491)*dr1y) + (0.0812282*(ay_l - ay_r) + s_l*s_r*(1.34839*H(ay_l - ay_r)))
f8 = (+ (+ (* (- 0.6107265897102097 s_l) (* 1.3551638484142876 (+ (+ ay_l 0.8551402340751811) (* -0.43327758351837253 (+ (* dgx (cos r1z)) (* dgy (sin r1z))))))) (* s_l (+ (* 0.6794216677145009 (- r1y 0.9922676832198707)) (* -0.5554905462646238 dr1y)))) (+ (* 0.08122819807402555 (- ay_l ay_r)) (* (* s_l s_r) (* 1.348386123809036 (H (- ay_l ay_r))))))

# f10 = s_l*(-0.773763) + s_l*s_r*(7.3469*H(ay_l - ay_r)) + (0.827551 - s_l)*(4.20103*(ay_l + 1.00447))
f10 = (+ (+ (* s_l -0.7737630872060651) (* (* s_l s_r) (* 7.346897513567463 (H (- ay_l ay_r))))) (* (- 0.8275513573058145 s_l) (* 4.201032359557136 (+ ay_l 1.0044726366663101))))

# f12 = (1.30413 - s_l)*(-0.133057) + s_l*(-1.21317*(ay_l + r12y) + (-0.403451)*(day_l + dr12y) + 0.642325)
f12 = (+ (* (- 1.304132284970152 s_l) -0.1330567368186715) (* s_l (+ (+ (* -1.2131692345936782 (+ ay_l r12y)) (* -0.403451300895576 (+ day_l dr12y))) 0.6423245994874922)))

# f14 = 2.05226*(ay_r - ay_l)
f14 = (* 2.052256161625864 (- ay_r ay_l))

# f16 = -2*(r1x + r2x) - 0.3*(dr1x + dr2x)
f16 = (- (* -2.0 (+ r1x r2x)) (* 0.3 (+ dr1x dr2x)))

# f18 = s_r*(3*r1x + 0.3*dr1x + (-1.5)) + (1 - s_r)*(3*(0.3*(dgy*cos(r1z) - dgx*sin(r1z)) - 0.5*ax_l - 0.05 - ax_r - 0.3*dax_r))
f18 = (+ (* s_r (+ (+ (+ (+ (* 0.0 r1z) (* 0.0 dr1z)) (* 3.0 r1x)) (* 0.3 dr1x)) -1.5)) (* (- 1.0 s_r) (* 3.0 (- (- (- (- (* 0.3 (- (* dgy (cos r1z)) (* dgx (sin r1z)))) (* 0.5 ax_l)) 0.05) (* 1.0 ax_r)) (* 0.3 dax_r)))))

# f20 = s_l*(-3*r1x + (-0.3)*dr1x + (-1.5)) + (1 - s_l)*(3*(-0.3*(dgy*cos(r1z) - dgx*sin(r1z)) - (-0.5)*ax_r - 0.05 - (-1)*ax_l - (-0.3)*dax_l))
f20 = (+ (* s_l (+ (+ (+ (+ (* -0.0 r1z) (* -0.0 dr1z)) (* -3.0 r1x)) (* -0.3 dr1x)) -1.5)) (* (- 1.0 s_l) (* 3.0 (- (- (- (- (* -0.3 (- (* dgy (cos r1z)) (* dgx (sin r1z)))) (* -0.5 ax_r)) 0.05) (* -1.0 ax_l)) (* -0.3 dax_l)))))

# f22 = 2.05226*(ay_l - ay_r)
f22 = (* 2.052256161625864 (- ay_l ay_r))

[initial]
forward_speed = 2.3285371303195648
lateral_speed = -0.2

[[neural.connections]]
from = 8
to = 2
weight = -1.0

[[neural.connections]]
from = 2
to = 8
weight = -1.0

[[neural.connections]]
from = 9
to = 3
weight = -1.0

[[neural.connections]]
from = 3
to = 9
weight = -1.0

[[neural.connections]]
from = 3
to = 4
weight = -1.0

[[neural.connections]]
from = 2
to = 5
weight = -1.0

[[neural.connections]]
from = 3
to = 6
weight = -1.0

[[neural.connections]]
from = 2
to = 7
weight = -1.0

[[neural.connections]]
from = 9
to = 10
weight = -1.0

[[neural.connections]]
from = 8
to = 11
weight = -1.0

[[neural.connections]]
from = 9
to = 12
weight = -1.0

[[neural.connections]]
from = 8
to = 13
weight = -1.0

[[neural.oscillators]]
beta = 2.5
tau = 0.0444
tau_prime = 0.533
u0 = 5.5
w = 2.0

[[neural.oscillators]]
beta = 2.5
tau = 0.05
tau_prime = 0.6
u0 = 5.5
w = 2.0

[[neural.oscillators]]
beta = 2.5
tau = 0.025
tau_prime = 0.3
u0 = 5.5
w = 2.0

[[neural.oscillators]]
beta = 2.5
tau = 0.025
tau_prime = 0.3
u0 = 5.5
w = 2.0

[[neural.oscillators]]
beta = 2.5
tau = 0.05
tau_prime = 0.6
u0 = 5.5
w = 2.0

[[neural.oscillators]]
beta = 2.5
tau = 0.025
tau_prime = 0.3
u0 = 5.5
w = 2.0

[[neural.oscillators]]
beta = 2.5
tau = 0.025
tau_prime = 0.3
u0 = 5.5
w = 2.0

[[neural.oscillators]]
beta = 2.5
tau = 0.0444
tau_prime = 0.533
u0 = 5.5
w = 2.0

[[neural.oscillators]]
beta = 0.3
tau = 0.0444
tau_prime = 0.533
u0 = 2.0
w = 0.5

[[neural.oscillators]]
beta = 0.3
tau = 0.0444
tau_prime = 0.533
u0 = 2.0
w = 0.5

[[neural.oscillators]]
beta = 0.3
tau = 0.0444
tau_prime = 0.533
u0 = 2.0
w = 0.5

[[neural.oscillators]]
beta = 2.5
tau = 0.0444
tau_prime = 0.533
u0 = 5.5
w = 2.0

[walk]
dt = 0.0005
seconds = 4.0
stop_after_steps = 8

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
speed_max = 1.8
speed_min = 0.5
step = 100.0
time = 10.0

[walk.steps]
confirm_time = 0.2
min_air_time = 0.1
min_step_length = 0.05
