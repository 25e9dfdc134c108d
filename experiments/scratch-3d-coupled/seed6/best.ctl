# evobiped controller v1
# body: 3d
# best of evobiped evolve: seed 6, generation 241, fitness 611.7155794728037, steps 6, distance 2.458152465347279 m
# run hash 6b34b1fc704bf404
# scored over the run's horizon then, 4 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = -0
f0 = (* 0.0 -0.5)

# f2 = 0.325894*(-2.14857*r1z + (-0.504218 + (-2.14857)*r1z)*dr5y + (-0.504218 + (-0.504218 + (-2.14857)*r1z))*dr5y + (-0.504218 + (-0.5 + (-2.14857)*r1z))*dr5y + 0.00545831 + 0.00545831 + (0.325894*(-0.504218 + (-1.85123*r1z + (-0.00421829)*dr5y) + (-0.508437)*dr5y + (-1.85123*r1z + (-2.60844)*r1z + (-2.60844)*r1z*dr5y + 0.00545831)) + (-0.153022)))
f2 = (* 0.3258937301378159 (+ (+ (+ (+ (+ (+ (* -2.1485709927791947 r1z) (* (+ -0.5042182907289751 (* -2.1485709927791947 r1z)) dr5y)) (* (+ -0.5042182907289751 (+ -0.5042182907289751 (* -2.1485709927791947 r1z))) dr5y)) (* (+ -0.5042182907289751 (+ -0.5 (* -2.1485709927791947 r1z))) dr5y)) 0.005458311591434574) 0.005458311591434574) (+ (* 0.3258937301378159 (+ (+ (+ -0.5042182907289751 (+ (* -1.8512335264512314 r1z) (* (+ -0.5042182907289751 0.5) dr5y))) (* (+ -0.5042182907289751 (+ -0.5042182907289751 0.5)) dr5y)) (+ (+ (+ (* -1.8512335264512314 r1z) (* -2.608441816990349 r1z)) (* (* -2.608441816990349 r1z) dr5y)) 0.005458311591434574))) -0.15302214957721982)))

# f4 = 4*K(r7z)
f4 = (* 4.0 (K (K (K (K (K (K r7z)))))))

# f6 = 1
f6 = (H 0.5)

# f8 = 0.325894*(-2.14857*(-r1z) + (-0.504218 + (-2.14857)*(-r1z))*dr5y + (-0.504218 + (-0.504218 + (-2.14857)*(-r1z)))*dr5y + (-0.504218 + (-0.5 + (-2.14857)*(-r1z)))*dr5y + 0.00545831 + 0.00545831 + (0.325894*(-0.504218 + (-1.85123*(-r1z) + (-0.00421829)*dr5y) + (-0.508437)*dr5y + (-1.85123*(-r1z) + (-2.60844)*(-r1z) + (-2.60844)*(-r1z)*dr5y + 0.00545831)) + (-0.153022)))
f8 = (* 0.3258937301378159 (+ (+ (+ (+ (+ (+ (* -2.1485709927791947 (- 0.0 r1z)) (* (+ -0.5042182907289751 (* -2.1485709927791947 (- 0.0 r1z))) dr5y)) (* (+ -0.5042182907289751 (+ -0.5042182907289751 (* -2.1485709927791947 (- 0.0 r1z)))) dr5y)) (* (+ -0.5042182907289751 (+ -0.5 (* -2.1485709927791947 (- 0.0 r1z)))) dr5y)) 0.005458311591434574) 0.005458311591434574) (+ (* 0.3258937301378159 (+ (+ (+ -0.5042182907289751 (+ (* -1.8512335264512314 (- 0.0 r1z)) (* (+ -0.5042182907289751 0.5) dr5y))) (* (+ -0.5042182907289751 (+ -0.5042182907289751 0.5)) dr5y)) (+ (+ (+ (* -1.8512335264512314 (- 0.0 r1z)) (* -2.608441816990349 (- 0.0 r1z))) (* (* -2.608441816990349 (- 0.0 r1z)) dr5y)) 0.005458311591434574))) -0.15302214957721982)))

# f10 = 4*K(r11z)
f10 = (* 4.0 (K (K (K (K (K (K r11z)))))))

# f12 = 1
f12 = (H 0.5)

# f14 = 0
f14 = 0.0

# f16 = 4.86072
f16 = 4.86072227518044

# f18 = 0.752917*((n0 - K(n17))*K(n17)*(K(n17)*(K(n17) - n17))*(K(n17) - n17) - K(n17))
f18 = (* 0.7529170424884484 (- (* (* (* (- n0 (K n17)) (K n17)) (* (K n17) (* (H (K n17)) (- (K (K n17)) n17)))) (- (K n17) n17)) (K n17)))

# f20 = 0.752917*((n0 - K(n16))*K(n16)*(K(n16)*(K(n16) - n16))*(K(n16) - n16) - K(n16))
f20 = (* 0.7529170424884484 (- (* (* (* (- n0 (K n16)) (K n16)) (* (K n16) (* (H (K n16)) (- (K (K n16)) n16)))) (- (K n16) n16)) (K n16)))

# f22 = 0
f22 = 0.0

[initial]
alternate = 0.9832425930434842
angles = [["hip_r_flex", 0.2], ["knee_r_flex", 0.05], ["hip_l_flex", -0.15], ["knee_l_flex", 0.1]]
flat_feet = true
forward_speed = 0.3
lateral_speed = 0.0

[[neural.connections]]
from = 8
to = 2
weight = -1.412625639711398

[[neural.connections]]
from = 2
to = 8
weight = -1.412625639711398

[[neural.connections]]
from = 9
to = 3
weight = -1.412625639711398

[[neural.connections]]
from = 3
to = 9
weight = -1.412625639711398

[[neural.connections]]
from = 3
to = 4
weight = -1.505651768682736

[[neural.connections]]
from = 2
to = 5
weight = -1.505651768682736

[[neural.connections]]
from = 3
to = 6
weight = 0.0

[[neural.connections]]
from = 2
to = 7
weight = 0.0

[[neural.connections]]
from = 9
to = 10
weight = -1.505651768682736

[[neural.connections]]
from = 8
to = 11
weight = -1.505651768682736

[[neural.connections]]
from = 9
to = 12
weight = 0.0

[[neural.connections]]
from = 8
to = 13
weight = 0.0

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
