# evobiped controller v1
# tuned by `evobiped tune` from r0.ctl (structure kept; 22 numbers tuned: Const leaves and tail initial.lateral_speed, neural.oscillators.8.u0, neural.oscillators.9.u0+neural.oscillators.10.u0, neural.oscillators.8.beta, neural.oscillators.9.beta+neural.oscillators.10.beta, neural.oscillators.8.w, neural.oscillators.9.w+neural.oscillators.10.w; ties 1:4,2:5,3:6,7:11,9:10)
# body 3d, seed 2, 80 generations x 32 candidates, sigma 0.04, 12 s walks, 2561 evaluations, 596.8 s wall
# tuning fitness: start 2699.161, best 3466.581 (objective: walk fitness + 100 per s survived - 200 per s and m/s outside [0.8, 1.4] m/s - 1500 per s and s of stride period off 1 s)
# energy penalty 0 per J of positive muscle work
# best walk (12 s): 15.53 m, 23 steps in 12.00 s (time_limit: time limit reached), 1.294 m/s, stride period 1.009 s
# robust: each candidate also walked from 1 varied starts (walk.dt=-0.00025); fitness = the mean over its 2 walks (the best walk above is from its own start)
# constants kept (not tuned): [1.0]
# changed numbers (structure file -> tuned):
#   f0[2] -7.0722522909534415 -> -7.121652927232358
#   f0[7] 0.1425060702020079 -> 0.14074002268164587
#   f14[1]=f22[1] 2.108584048505151 -> 1.9648214122303558
#   f16[2] -2.077100229567055 -> -2.0296791125741955
#   f16[7] 0.7236862143290252 -> 0.5568123668840743
#   f18[8]=-f20[8] -0.10634703296114675 -> -0.05527819959688716
#   f18[11]=-f20[11] -0.31568853155346355 -> -0.3498481522886244
#   f18[14]=-f20[14] 4.052875092080874 -> 3.876033016191246
#   f18[17]=-f20[17] 0.6880609216615222 -> 0.7014194784042336
#   f18[19]=f20[19] -1.2420783408594491 -> -1.3958872281424912
#   f18[25]=f20[25] 1.4574234378437012 -> 1.3587418503038826
#   f18[31]=-f20[31] 0.22995708576506013 -> 0.29387352266067235
#   f18[42]=-f20[42] 0.26373473155555616 -> 0.17782946272592226
#   f18[44]=f20[44] 0.07006355517723832 -> 0.07877867314761143
#   f18[49]=-f20[49] 0.15165549307590623 -> 0.1643570821845523
#   initial.lateral_speed -0.22322432644729778 -> -0.22123378555518985
#   neural.oscillators.8.u0 7.0702350670324465 -> 5.815826783019823
#   neural.oscillators.9.u0+neural.oscillators.10.u0 0.2505114013773762 -> 0.2979323630225339
#   neural.oscillators.8.beta -0.2852601723163967 -> -0.2409687467261245
#   neural.oscillators.9.beta+neural.oscillators.10.beta 0.4349593256997385 -> 0.4375769183445304
#   neural.oscillators.8.w 0.4075127676118066 -> 0.38679390386984785
#   neural.oscillators.9.w+neural.oscillators.10.w 1.000530858503977 -> 0.85927255844342
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = -7.12165*(r1y + r2y) - 0.14074*(dr1y + dr2y)
f0 = (- (* -7.121652927232358 (+ r1y r2y)) (* 0.14074002268164587 (+ dr1y dr2y)))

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

# f14 = 1.96482*(ay_r - ay_l)
f14 = (* 1.9648214122303558 (- ay_r ay_l))

# f16 = -2.02968*(r1x + r2x) - 0.556812*(dr1x + dr2x)
f16 = (- (* -2.0296791125741955 (+ r1x r2x)) (* 0.5568123668840743 (+ dr1x dr2x)))

# f18 = s_r*(-0.0552782*r1z + (-0.349848)*dr1z + 3.87603*r1x + 0.701419*dr1x + (-1.39589)) + (1 - s_r)*(1.35874*(0.293874*(dgy*cos(r1z) - dgx*sin(r1z)) - 0.177829*ax_l - 0.0787787 - ax_r - 0.164357*dax_r))
f18 = (+ (* s_r (+ (+ (+ (+ (* -0.05527819959688716 r1z) (* -0.3498481522886244 dr1z)) (* 3.876033016191246 r1x)) (* 0.7014194784042336 dr1x)) -1.3958872281424912)) (* (- 1.0 s_r) (* 1.3587418503038826 (- (- (- (- (* 0.29387352266067235 (- (* dgy (cos r1z)) (* dgx (sin r1z)))) (* 0.17782946272592226 ax_l)) 0.07877867314761143) (* 1.0 ax_r)) (* 0.1643570821845523 dax_r)))))

# f20 = s_l*(0.0552782*r1z + 0.349848*dr1z + (-3.87603)*r1x + (-0.701419)*dr1x + (-1.39589)) + (1 - s_l)*(1.35874*(-0.293874*(dgy*cos(r1z) - dgx*sin(r1z)) - (-0.177829)*ax_r - 0.0787787 - (-1)*ax_l - (-0.164357)*dax_l))
f20 = (+ (* s_l (+ (+ (+ (+ (* 0.05527819959688716 r1z) (* 0.3498481522886244 dr1z)) (* -3.876033016191246 r1x)) (* -0.7014194784042336 dr1x)) -1.3958872281424912)) (* (- 1.0 s_l) (* 1.3587418503038826 (- (- (- (- (* -0.29387352266067235 (- (* dgy (cos r1z)) (* dgx (sin r1z)))) (* -0.17782946272592226 ax_r)) 0.07877867314761143) (* -1.0 ax_l)) (* -0.1643570821845523 dax_l)))))

# f22 = 1.96482*(ay_l - ay_r)
f22 = (* 1.9648214122303558 (- ay_l ay_r))

[initial]
forward_speed = 1.2
lateral_speed = -0.22123378555518985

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
beta = -0.2409687467261245
tau = 0.0444
tau_prime = 0.533
u0 = 5.815826783019823
w = 0.38679390386984785

[[neural.oscillators]]
beta = 0.4375769183445304
tau = 0.0444
tau_prime = 0.533
u0 = 0.2979323630225339
w = 0.85927255844342

[[neural.oscillators]]
beta = 0.4375769183445304
tau = 0.0444
tau_prime = 0.533
u0 = 0.2979323630225339
w = 0.85927255844342

[[neural.oscillators]]
beta = 2.5
tau = 0.0444
tau_prime = 0.533
u0 = 5.5
w = 2.0

[walk]
dt = 0.000125
stop_after_steps = 0
