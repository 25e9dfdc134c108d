# evobiped controller v1
# tuned by `evobiped tune` from d9.ctl (structure kept; 22 numbers tuned: Const leaves and tail initial.lateral_speed, neural.oscillators.8.u0, neural.oscillators.9.u0+neural.oscillators.10.u0, neural.oscillators.8.beta, neural.oscillators.9.beta+neural.oscillators.10.beta, neural.oscillators.8.w, neural.oscillators.9.w+neural.oscillators.10.w; ties 1:4,2:5,3:6,7:11,9:10)
# body 3d, seed 9, 150 generations x 32 candidates, sigma 0.1, 12 s walks, 4801 evaluations, 2907.0 s wall
# tuning fitness: start 2036.604, best 3745.708 (objective: walk fitness + 100 per s survived - 200 per s and m/s outside [0.8, 1.4] m/s - 1500 per s and s of stride period off 1 s)
# energy penalty 0 per J of positive muscle work
# best walk (12 s): 15.51 m, 24 steps in 12.00 s (time_limit: time limit reached), 1.293 m/s, stride period 1.001 s
# constants kept (not tuned): [1.0]
# changed numbers (structure file -> tuned):
#   f0[2] -6.670332608512714 -> -7.0722522909534415
#   f0[7] 0.12449427815202335 -> 0.1425060702020079
#   f14[1]=f22[1] 2.060505814804219 -> 2.108584048505151
#   f16[2] -1.822078751787215 -> -2.077100229567055
#   f16[7] 0.6734392146484234 -> 0.7236862143290252
#   f18[8]=-f20[8] -0.09880067359014219 -> -0.10634703296114675
#   f18[11]=-f20[11] -0.21176012281806092 -> -0.31568853155346355
#   f18[14]=-f20[14] 3.8658334048301675 -> 4.052875092080874
#   f18[17]=-f20[17] 0.6886911876036895 -> 0.6880609216615222
#   f18[19]=f20[19] -1.0663497297607276 -> -1.2420783408594491
#   f18[25]=f20[25] 1.2907880848507765 -> 1.4574234378437012
#   f18[31]=-f20[31] 0.24295128924170684 -> 0.22995708576506013
#   f18[42]=-f20[42] 0.23820512394404997 -> 0.26373473155555616
#   f18[44]=f20[44] 0.029672532973494987 -> 0.07006355517723832
#   f18[49]=-f20[49] 0.13058675684860854 -> 0.15165549307590623
#   initial.lateral_speed -0.19316730115397301 -> -0.22322432644729778
#   neural.oscillators.8.u0 6.874216647744016 -> 7.0702350670324465
#   neural.oscillators.9.u0+neural.oscillators.10.u0 0.23545273274006867 -> 0.2505114013773762
#   neural.oscillators.8.beta -0.3336688784114901 -> -0.2852601723163967
#   neural.oscillators.9.beta+neural.oscillators.10.beta 0.41560267134794177 -> 0.4349593256997385
#   neural.oscillators.8.w 0.38200794345998795 -> 0.4075127676118066
#   neural.oscillators.9.w+neural.oscillators.10.w 1.0071795857454633 -> 1.000530858503977
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = -7.07225*(r1y + r2y) - 0.142506*(dr1y + dr2y)
f0 = (- (* -7.0722522909534415 (+ r1y r2y)) (* 0.1425060702020079 (+ dr1y dr2y)))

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

# f14 = 2.10858*(ay_r - ay_l)
f14 = (* 2.108584048505151 (- ay_r ay_l))

# f16 = -2.0771*(r1x + r2x) - 0.723686*(dr1x + dr2x)
f16 = (- (* -2.077100229567055 (+ r1x r2x)) (* 0.7236862143290252 (+ dr1x dr2x)))

# f18 = s_r*(-0.106347*r1z + (-0.315689)*dr1z + 4.05288*r1x + 0.688061*dr1x + (-1.24208)) + (1 - s_r)*(1.45742*(0.229957*(dgy*cos(r1z) - dgx*sin(r1z)) - 0.263735*ax_l - 0.0700636 - ax_r - 0.151655*dax_r))
f18 = (+ (* s_r (+ (+ (+ (+ (* -0.10634703296114675 r1z) (* -0.31568853155346355 dr1z)) (* 4.052875092080874 r1x)) (* 0.6880609216615222 dr1x)) -1.2420783408594491)) (* (- 1.0 s_r) (* 1.4574234378437012 (- (- (- (- (* 0.22995708576506013 (- (* dgy (cos r1z)) (* dgx (sin r1z)))) (* 0.26373473155555616 ax_l)) 0.07006355517723832) (* 1.0 ax_r)) (* 0.15165549307590623 dax_r)))))

# f20 = s_l*(0.106347*r1z + 0.315689*dr1z + (-4.05288)*r1x + (-0.688061)*dr1x + (-1.24208)) + (1 - s_l)*(1.45742*(-0.229957*(dgy*cos(r1z) - dgx*sin(r1z)) - (-0.263735)*ax_r - 0.0700636 - (-1)*ax_l - (-0.151655)*dax_l))
f20 = (+ (* s_l (+ (+ (+ (+ (* 0.10634703296114675 r1z) (* 0.31568853155346355 dr1z)) (* -4.052875092080874 r1x)) (* -0.6880609216615222 dr1x)) -1.2420783408594491)) (* (- 1.0 s_l) (* 1.4574234378437012 (- (- (- (- (* -0.22995708576506013 (- (* dgy (cos r1z)) (* dgx (sin r1z)))) (* -0.26373473155555616 ax_r)) 0.07006355517723832) (* -1.0 ax_l)) (* -0.15165549307590623 dax_l)))))

# f22 = 2.10858*(ay_l - ay_r)
f22 = (* 2.108584048505151 (- ay_l ay_r))

[initial]
forward_speed = 1.2
lateral_speed = -0.22322432644729778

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
beta = -0.2852601723163967
tau = 0.0444
tau_prime = 0.533
u0 = 7.0702350670324465
w = 0.4075127676118066

[[neural.oscillators]]
beta = 0.4349593256997385
tau = 0.0444
tau_prime = 0.533
u0 = 0.2505114013773762
w = 1.000530858503977

[[neural.oscillators]]
beta = 0.4349593256997385
tau = 0.0444
tau_prime = 0.533
u0 = 0.2505114013773762
w = 1.000530858503977

[[neural.oscillators]]
beta = 2.5
tau = 0.0444
tau_prime = 0.533
u0 = 5.5
w = 2.0

[walk]
stop_after_steps = 0
dt = 0.0005
