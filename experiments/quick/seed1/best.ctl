# evobiped controller v1
# body: planar
# best of evobiped evolve: seed 1, generation 2, fitness 929.1796598862277, steps 8, distance 4.917965988622773 m
# run hash 475897498ef18ae1
# scored over the run's horizon then, 8 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = -1.10332*(H(dr16z - dr8z)*(dr5y + 0.0428003 - H(dr14y))) + (-0.143269)
f0 = (+ (* -1.1033224326834825 (* (H (- dr16z dr8z)) (- (+ dr5y 0.04280025332656326) (H dr14y)))) -0.1432694419381908)

# f2 = (0.740768 - s_r)*(1.394*(ay_r + 0.826864 + (-0.466258)*(dgx*cos(r1z) + dgy*sin(r1z)))) + s_r*(0.826484*(r1y - 1.61516) + (-0.436428)*dr1y) + (0.0857138*(ay_r - ay_l) + s_r*s_l*(2.30395*H(ay_r - ay_l)))
f2 = (+ (+ (* (- 0.7407683683442114 s_r) (* 1.393998278018689 (+ (+ ay_r 0.8268642603623872) (* -0.4662578369593704 (+ (* dgx (cos r1z)) (* dgy (sin r1z))))))) (* s_r (+ (* 0.8264843651928518 (- r1y 1.615155880220289)) (* -0.4364282557252701 dr1y)))) (+ (* 0.08571376996626108 (- ay_r ay_l)) (* (* s_r s_l) (* 2.303952925850556 (H (- ay_r ay_l))))))

# f4 = s_r*(-0.923009) + s_r*s_l*(5.33838*H(ay_r - ay_l)) + (0.553462 - s_r)*(2.59767*(ay_r + 1.22701))
f4 = (+ (+ (* s_r -0.9230094640061948) (* (* s_r s_l) (* 5.338383624992372 (H (- ay_r ay_l))))) (* (- 0.553462111695439 s_r) (* 2.5976662116461786 (+ ay_r 1.2270082033478014))))

# f6 = (0.455368 - s_r)*(-0.083989) + s_r*(-1.6472*(ay_r + r8y) + (-0.483963)*(day_r + dr8y) + 0.684706)
f6 = (+ (* (- 0.4553684478498785 s_r) -0.08398897498107) (* s_r (+ (+ (* -1.6472034245367624 (+ ay_r r8y)) (* -0.48396282318622363 (+ day_r dr8y))) 0.6847061402389577)))

# f8 = (0.740768 - s_l)*(1.394*(ay_l + 0.826864 + (-0.466258)*(dgx*cos(r1z) + dgy*sin(r1z)))) + s_l*(0.826484*(r1y - 1.61516) + (-0.436428)*dr1y) + (0.0857138*(ay_l - ay_r) + s_l*s_r*(2.30395*H(ay_l - ay_r)))
f8 = (+ (+ (* (- 0.7407683683442114 s_l) (* 1.393998278018689 (+ (+ ay_l 0.8268642603623872) (* -0.4662578369593704 (+ (* dgx (cos r1z)) (* dgy (sin r1z))))))) (* s_l (+ (* 0.8264843651928518 (- r1y 1.615155880220289)) (* -0.4364282557252701 dr1y)))) (+ (* 0.08571376996626108 (- ay_l ay_r)) (* (* s_l s_r) (* 2.303952925850556 (H (- ay_l ay_r))))))

# f10 = s_l*(-0.923009) + s_l*s_r*(5.33838*H(ay_l - ay_r)) + (0.553462 - s_l)*(2.59767*(ay_l + 1.22701))
f10 = (+ (+ (* s_l -0.9230094640061948) (* (* s_l s_r) (* 5.338383624992372 (H (- ay_l ay_r))))) (* (- 0.553462111695439 s_l) (* 2.5976662116461786 (+ ay_l 1.2270082033478014))))

# f12 = (0.455368 - s_l)*(-0.083989) + s_l*(-1.6472*(ay_l + r12y) + (-0.483963)*(day_l + dr12y) + 0.684706)
f12 = (+ (* (- 0.4553684478498785 s_l) -0.08398897498107) (* s_l (+ (+ (* -1.6472034245367624 (+ ay_l r12y)) (* -0.48396282318622363 (+ day_l dr12y))) 0.6847061402389577)))

# f14 = 1.03492*(ay_r - ay_l)
f14 = (* 1.0349227845332711 (- ay_r ay_l))

# f16 = -2*(r1x + r2x) - 0.3*(dr1x + dr2x)
f16 = (- (* -2.0 (+ r1x r2x)) (* 0.3 (+ dr1x dr2x)))

# f18 = s_r*(3*r1x + 0.3*dr1x + (-1.5)) + (1 - s_r)*(3*(0.3*(dgy*cos(r1z) - dgx*sin(r1z)) - 0.5*ax_l - 0.05 - ax_r - 0.3*dax_r))
f18 = (+ (* s_r (+ (+ (+ (+ (* 0.0 r1z) (* 0.0 dr1z)) (* 3.0 r1x)) (* 0.3 dr1x)) -1.5)) (* (- 1.0 s_r) (* 3.0 (- (- (- (- (* 0.3 (- (* dgy (cos r1z)) (* dgx (sin r1z)))) (* 0.5 ax_l)) 0.05) (* 1.0 ax_r)) (* 0.3 dax_r)))))

# f20 = s_l*(-3*r1x + (-0.3)*dr1x + (-1.5)) + (1 - s_l)*(3*(-0.3*(dgy*cos(r1z) - dgx*sin(r1z)) - (-0.5)*ax_r - 0.05 - (-1)*ax_l - (-0.3)*dax_l))
f20 = (+ (* s_l (+ (+ (+ (+ (* -0.0 r1z) (* -0.0 dr1z)) (* -3.0 r1x)) (* -0.3 dr1x)) -1.5)) (* (- 1.0 s_l) (* 3.0 (- (- (- (- (* -0.3 (- (* dgy (cos r1z)) (* dgx (sin r1z)))) (* -0.5 ax_r)) 0.05) (* -1.0 ax_l)) (* -0.3 dax_l)))))

# f22 = 1.03492*(ay_l - ay_r)
f22 = (* 1.0349227845332711 (- ay_l ay_r))

[initial]
forward_speed = 1.0488622978772097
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
seconds = 8.0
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
speed_over = 0.0
step = 100.0
survival = 0.0
time = 10.0

[walk.steps]
confirm_time = 0.2
min_air_time = 0.1
min_step_length = 0.05
