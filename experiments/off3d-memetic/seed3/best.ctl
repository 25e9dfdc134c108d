# evobiped controller v1
# body: 3d
# best of evobiped evolve: seed 3, generation 22, fitness 941.6819377632409, steps 8, distance 6.168193776324085 m
# run hash 51d60c3ff0b2708b
# scored over the run's horizon then, 8 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = (H((n8*r12y - r12z)*(n10*n13)) + K(dr2y)*((H(r9z) + (H(daz_r) + K(dr2y)*(n14*(n10 - dr14x))*(r9z + r13z - n8*r12y)))*r1x)*(r9z + r13z - H(dgy*r17y) + r13z - H(K(dr2y)*(n14*(n8*r12y*(n8*r12y*(n8*r12y))*n10*(n14*n10) - dr8z))*(r9z + r13z - H(r11z))*r17y)))*(H(daz_r)*(n8*r12y*(n10*n13)))
f0 = (* (+ (H (* (- (* n8 r12y) r12z) (* n10 n13))) (* (* (K dr2y) (* (+ (H r9z) (+ (K (H daz_r)) (* (* (K dr2y) (* n14 (- n10 dr14x))) (- (+ r9z r13z) (* n8 r12y))))) r1x)) (- (+ (- (+ r9z r13z) (H (* dgy r17y))) r13z) (H (* (* (* (K dr2y) (* n14 (- (* (* (* (* n8 r12y) (* (* n8 r12y) (* n8 r12y))) n10) (* n14 n10)) dr8z))) (- (+ r9z r13z) (H r11z))) r17y))))) (* (K (H daz_r)) (* (* n8 r12y) (* n10 n13))))

# f2 = (0.907461 - s_r)*(1.17249*(ay_r + 0.848381 + (-0.197018)*(dgx*cos(r1z) + dgy*sin(r1z)))) + s_r*(0.540968*(r1y - 2.05835) + (-0.221572)*dr1y) + (0.241865*(ay_r - ay_l) + s_r*s_l*(2.13884*H(ay_r - ay_l)))
f2 = (+ (+ (* (- 0.9074614885174894 s_r) (* 1.1724917596737234 (+ (+ ay_r 0.8483806167737176) (* -0.19701825231504905 (+ (* dgx (cos r1z)) (* dgy (sin r1z))))))) (* s_r (+ (* 0.5409678776021104 (- r1y 2.0583455290183394)) (* -0.2215716270588617 dr1y)))) (+ (* 0.2418651093756447 (- ay_r ay_l)) (* (* s_r s_l) (* 2.1388355633103027 (H (- ay_r ay_l))))))

# f4 = s_r*(-0.856251) + s_r*s_l*(3.97523*H(ay_r - ay_l)) + (0.770123 - s_r)*(4.17803*(ay_r + 0.497717))
f4 = (+ (+ (* s_r -0.8562514540218541) (* (* s_r s_l) (* 3.9752319806446197 (H (- ay_r ay_l))))) (* (- 0.7701228964218457 s_r) (* 4.1780336040697925 (+ ay_r 0.4977169988340524))))

# f6 = (1.19008 - s_r)*(-0.183751) + s_r*(-2.83614*(ay_r + r8y) + (-0.421963)*(day_r + dr8y) + 1.25544)
f6 = (+ (* (- 1.1900816321888181 s_r) -0.18375135848841667) (* s_r (+ (+ (* -2.8361411151151676 (+ ay_r r8y)) (* -0.421962703205321 (+ day_r dr8y))) 1.255444033692175)))

# f8 = (0.907461 - s_l)*(1.17249*(ay_l + 0.848381 + (-0.197018)*(dgx*cos(r1z) + dgy*sin(r1z)))) + s_l*(0.540968*(r1y - 2.05835) + (-0.221572)*dr1y) + (0.241865*(ay_l - ay_r) + s_l*s_r*(2.13884*H(ay_l - ay_r)))
f8 = (+ (+ (* (- 0.9074614885174894 s_l) (* 1.1724917596737234 (+ (+ ay_l 0.8483806167737176) (* -0.19701825231504905 (+ (* dgx (cos r1z)) (* dgy (sin r1z))))))) (* s_l (+ (* 0.5409678776021104 (- r1y 2.0583455290183394)) (* -0.2215716270588617 dr1y)))) (+ (* 0.2418651093756447 (- ay_l ay_r)) (* (* s_l s_r) (* 2.1388355633103027 (H (- ay_l ay_r))))))

# f10 = s_l*(-0.856251) + s_l*s_r*(3.97523*H(ay_l - ay_r)) + (0.770123 - s_l)*(4.17803*(ay_l + 0.497717))
f10 = (+ (+ (* s_l -0.8562514540218541) (* (* s_l s_r) (* 3.9752319806446197 (H (- ay_l ay_r))))) (* (- 0.7701228964218457 s_l) (* 4.1780336040697925 (+ ay_l 0.4977169988340524))))

# f12 = (1.19008 - s_l)*(-0.183751) + s_l*(-2.83614*(ay_l + r12y) + (-0.421963)*(day_l + dr12y) + 1.25544)
f12 = (+ (* (- 1.1900816321888181 s_l) -0.18375135848841667) (* s_l (+ (+ (* -2.8361411151151676 (+ ay_l r12y)) (* -0.421962703205321 (+ day_l dr12y))) 1.255444033692175)))

# f14 = 1.85073*(ay_r - ay_l)
f14 = (* 1.8507323037418022 (- ay_r ay_l))

# f16 = -1.1178*(r1x + r2x) - 0.26789*(dr1x + dr2x)
f16 = (- (* -1.1178012280900598 (+ r1x r2x)) (* 0.2678895224690822 (+ dr1x dr2x)))

# f18 = s_r*(-0.0933843*r1z + (-0.0814035)*dr1z + 4.04094*r1x + 0.521642*dr1x + (-0.412492)) + (1 - s_r)*(1.50054*(0.411445*(dgy*cos(r1z) - dgx*sin(r1z)) - 0.673672*ax_l - 0.0943622 - ax_r - 0.270639*dax_r))
f18 = (+ (* s_r (+ (+ (+ (+ (* -0.093384268461358 r1z) (* -0.08140347749520567 dr1z)) (* 4.040937147000834 r1x)) (* 0.5216416319843165 dr1x)) -0.4124918115338075)) (* (- 1.0 s_r) (* 1.500539872700284 (- (- (- (- (* 0.41144452170276485 (- (* dgy (cos r1z)) (* dgx (sin r1z)))) (* 0.6736718968390857 ax_l)) 0.09436220691142208) (* 1.0 ax_r)) (* 0.27063863526463505 dax_r)))))

# f20 = s_l*(0.0933843*r1z + 0.0814035*dr1z + (-4.04094)*r1x + (-0.521642)*dr1x + (-0.412492)) + (1 - s_l)*(1.50054*(-0.411445*(dgy*cos(r1z) - dgx*sin(r1z)) - (-0.673672)*ax_r - 0.0943622 - (-1)*ax_l - (-0.270639)*dax_l))
f20 = (+ (* s_l (+ (+ (+ (+ (* 0.093384268461358 r1z) (* 0.08140347749520567 dr1z)) (* -4.040937147000834 r1x)) (* -0.5216416319843165 dr1x)) -0.4124918115338075)) (* (- 1.0 s_l) (* 1.500539872700284 (- (- (- (- (* -0.41144452170276485 (- (* dgy (cos r1z)) (* dgx (sin r1z)))) (* -0.6736718968390857 ax_r)) 0.09436220691142208) (* -1.0 ax_l)) (* -0.27063863526463505 dax_l)))))

# f22 = 1.85073*(ay_l - ay_r)
f22 = (* 1.8507323037418022 (- ay_l ay_r))

[initial]
forward_speed = 1.2
lateral_speed = -0.12400689455272755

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
beta = -0.015562422092488828
tau = 0.0444
tau_prime = 0.533
u0 = 4.53483785672878
w = 0.48740716088590674

[[neural.oscillators]]
beta = 0.584409659295826
tau = 0.0444
tau_prime = 0.533
u0 = 1.1081652682110752
w = 0.5873220561833361

[[neural.oscillators]]
beta = 0.584409659295826
tau = 0.0444
tau_prime = 0.533
u0 = 1.1081652682110752
w = 0.5873220561833361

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
step = 100.0
time = 10.0

[walk.steps]
confirm_time = 0.2
min_air_time = 0.1
min_step_length = 0.05
