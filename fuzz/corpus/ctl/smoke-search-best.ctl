# evobiped controller v1
# body: planar
# best of evobiped evolve: seed 5, generation 1, fitness 9.394536810470381, steps 0, distance 0.6274536810470378 m
# run hash 33b58d4ddd09ff46
# scored over the run's horizon then, 0.6 s ([walk] seconds below); `evobiped simulate --seconds 1` walks the full time
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = -2.47809*(H(dr9z)*H(r1z)) + 0.143965
f0 = (+ (* -2.478085324819659 (* (H dr9z) (H r1z))) 0.14396539246725854)

# f2 = (0.766347 - s_r)*(1.10992*(ay_r + 0.672226 + (-0.243441)*(dgx*cos(r1z) + dgy*sin(r1z)))) + s_r*(0.62911*(r1y - 1.06917) + (-0.498066)*dr1y) + (0.00837693*(ay_r - ay_l) + s_r*s_l*(1.60466*H(ay_r - ay_l)))
f2 = (+ (+ (* (- 0.7663470046192187 s_r) (* 1.1099226974948035 (+ (+ ay_r 0.6722258858662225) (* -0.24344068490067325 (+ (* dgx (cos r1z)) (* dgy (sin r1z))))))) (* s_r (+ (* 0.6291104770620808 (- r1y 1.0691688837834472)) (* -0.49806618210897236 dr1y)))) (+ (* 0.008376927470289938 (- ay_r ay_l)) (* (* s_r s_l) (* 1.6046584030657092 (H (- ay_r ay_l))))))

# f4 = s_r*(-0.873396) + s_r*s_l*(5.98247*H(ay_r - ay_l)) + (0.727087 - s_r)*(3.46496*(ay_r + 0.845922))
f4 = (+ (+ (* s_r -0.8733956215599933) (* (* s_r s_l) (* 5.982469450842159 (H (- ay_r ay_l))))) (* (- 0.7270867947180858 s_r) (* 3.464956598789323 (+ ay_r 0.8459215391862472))))

# f6 = (1.13757 - s_r)*(-0.28455) + s_r*(-1.40949*(ay_r + r8y) + (-0.233331)*(day_r + dr8y) + 0.593972)
f6 = (+ (* (- 1.1375677715567674 s_r) -0.2845495302157996) (* s_r (+ (+ (* -1.4094938012425162 (+ ay_r r8y)) (* -0.23333099979974595 (+ day_r dr8y))) 0.5939715506261715)))

# f8 = (0.766347 - s_l)*(1.10992*(ay_l + 0.672226 + (-0.243441)*(dgx*cos(r1z) + dgy*sin(r1z)))) + s_l*(0.62911*(r1y - 1.06917) + (-0.498066)*dr1y) + (0.00837693*(ay_l - ay_r) + s_l*s_r*(1.60466*H(ay_l - ay_r)))
f8 = (+ (+ (* (- 0.7663470046192187 s_l) (* 1.1099226974948035 (+ (+ ay_l 0.6722258858662225) (* -0.24344068490067325 (+ (* dgx (cos r1z)) (* dgy (sin r1z))))))) (* s_l (+ (* 0.6291104770620808 (- r1y 1.0691688837834472)) (* -0.49806618210897236 dr1y)))) (+ (* 0.008376927470289938 (- ay_l ay_r)) (* (* s_l s_r) (* 1.6046584030657092 (H (- ay_l ay_r))))))

# f10 = s_l*(-0.873396) + s_l*s_r*(5.98247*H(ay_l - ay_r)) + (0.727087 - s_l)*(3.46496*(ay_l + 0.845922))
f10 = (+ (+ (* s_l -0.8733956215599933) (* (* s_l s_r) (* 5.982469450842159 (H (- ay_l ay_r))))) (* (- 0.7270867947180858 s_l) (* 3.464956598789323 (+ ay_l 0.8459215391862472))))

# f12 = (1.13757 - s_l)*(-0.28455) + s_l*(-1.40949*(ay_l + r12y) + (-0.233331)*(day_l + dr12y) + 0.593972)
f12 = (+ (* (- 1.1375677715567674 s_l) -0.2845495302157996) (* s_l (+ (+ (* -1.4094938012425162 (+ ay_l r12y)) (* -0.23333099979974595 (+ day_l dr12y))) 0.5939715506261715)))

# f14 = 1.79482*(ay_r - ay_l)
f14 = (* 1.7948187946287297 (- ay_r ay_l))

# f16 = -2*(r1x + r2x) - 0.3*(dr1x + dr2x)
f16 = (- (* -2.0 (+ r1x r2x)) (* 0.3 (+ dr1x dr2x)))

# f18 = s_r*(3*r1x + 0.3*dr1x + (-1.5)) + (1 - s_r)*(3*(0.3*(dgy*cos(r1z) - dgx*sin(r1z)) - 0.5*ax_l - 0.05 - ax_r - 0.3*dax_r))
f18 = (+ (* s_r (+ (+ (+ (+ (* 0.0 r1z) (* 0.0 dr1z)) (* 3.0 r1x)) (* 0.3 dr1x)) -1.5)) (* (- 1.0 s_r) (* 3.0 (- (- (- (- (* 0.3 (- (* dgy (cos r1z)) (* dgx (sin r1z)))) (* 0.5 ax_l)) 0.05) (* 1.0 ax_r)) (* 0.3 dax_r)))))

# f20 = s_l*(-3*r1x + (-0.3)*dr1x + (-1.5)) + (1 - s_l)*(3*(-0.3*(dgy*cos(r1z) - dgx*sin(r1z)) - (-0.5)*ax_r - 0.05 - (-1)*ax_l - (-0.3)*dax_l))
f20 = (+ (* s_l (+ (+ (+ (+ (* -0.0 r1z) (* -0.0 dr1z)) (* -3.0 r1x)) (* -0.3 dr1x)) -1.5)) (* (- 1.0 s_l) (* 3.0 (- (- (- (- (* -0.3 (- (* dgy (cos r1z)) (* dgx (sin r1z)))) (* -0.5 ax_r)) 0.05) (* -1.0 ax_l)) (* -0.3 dax_l)))))

# f22 = 1.79482*(ay_l - ay_r)
f22 = (* 1.7948187946287297 (- ay_l ay_r))

[initial]
forward_speed = 1.8401129799571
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
seconds = 0.6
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
