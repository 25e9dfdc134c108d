# evobiped controller v1
# tuned by `evobiped tune` from configs/reference-tuning/3d1.ctl (structure kept; 20 numbers tuned: Const leaves and tail initial.lateral_speed, neural.oscillators.8.u0, neural.oscillators.9.u0+neural.oscillators.10.u0, neural.oscillators.8.beta, neural.oscillators.9.beta+neural.oscillators.10.beta, neural.oscillators.8.w, neural.oscillators.9.w+neural.oscillators.10.w; ties 1:4,2:5,3:6,7:11,9:10)
# body 3d, seed 5, 200 generations x 32 candidates, sigma 0.15, 8 s walks, 6401 evaluations, 157.8 s wall
# tuning fitness: start 992.182, best 2486.209 (objective: walk fitness + 100 per s survived - 200 per s and m/s outside [0.8, 1.4] m/s - 1500 per s and s of stride period off 1 s)
# energy penalty 0 per J of positive muscle work
# best walk (8 s): 10.64 m, 16 steps in 8.00 s (time_limit: time limit reached), 1.329 m/s, stride period 0.998 s
# constants kept (not tuned): [1.0, 0.0]
# changed numbers (structure file -> tuned):
#   f0[2] -5.812524882431672 -> -5.825975452267382
#   f0[7] 0.18651404744678643 -> 0.21398789439879412
#   f14[1]=f22[1] 1.3201242743468165 -> 1.3110492557208324
#   f16[2] -0.6835641374416346 -> -0.8005466458411095
#   f16[7] 0.4383378384111588 -> 0.4047845599741674
#   f18[14]=-f20[14] 5.025548923484573 -> 4.388458429213651
#   f18[17]=-f20[17] 0.6106014371505484 -> 0.5407484883167162
#   f18[19]=f20[19] -0.5942392089316633 -> -0.5044639960023501
#   f18[25]=f20[25] 1.6902702737884965 -> 1.9054141677616379
#   f18[31]=-f20[31] 0.036642756903548956 -> 0.2199544352111724
#   f18[42]=-f20[42] 0.672946187062868 -> 0.615642041546011
#   f18[44]=f20[44] 0.10143394193466335 -> 0.08070666487299438
#   f18[49]=-f20[49] 0.16027072106059223 -> 0.2121525675811392
#   initial.lateral_speed -0.07331259034690638 -> -0.04179359035167243
#   neural.oscillators.8.u0 3.3555374133828466 -> 3.506818449626347
#   neural.oscillators.9.u0+neural.oscillators.10.u0 0.956018030170386 -> 1.0534022824979892
#   neural.oscillators.8.beta -0.25603694096141744 -> -0.10180606268818213
#   neural.oscillators.9.beta+neural.oscillators.10.beta 0.6300663024388083 -> 0.7009628182169049
#   neural.oscillators.8.w 0.5011233829998953 -> 0.4370783594099885
#   neural.oscillators.9.w+neural.oscillators.10.w 0.80199104830588 -> 0.6363390468531152
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = -5.82598*(r1y + r2y) - 0.213988*(dr1y + dr2y)
f0 = (- (* -5.825975452267382 (+ r1y r2y)) (* 0.21398789439879412 (+ dr1y dr2y)))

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

# f14 = 1.31105*(ay_r - ay_l)
f14 = (* 1.3110492557208324 (- ay_r ay_l))

# f16 = -0.800547*(r1x + r2x) - 0.404785*(dr1x + dr2x)
f16 = (- (* -0.8005466458411095 (+ r1x r2x)) (* 0.4047845599741674 (+ dr1x dr2x)))

# f18 = s_r*(4.38846*r1x + 0.540748*dr1x + (-0.504464)) + (1 - s_r)*(1.90541*(0.219954*(dgy*cos(r1z) - dgx*sin(r1z)) - 0.615642*ax_l - 0.0807067 - ax_r - 0.212153*dax_r))
f18 = (+ (* s_r (+ (+ (+ (+ (* 0.0 r1z) (* 0.0 dr1z)) (* 4.388458429213651 r1x)) (* 0.5407484883167162 dr1x)) -0.5044639960023501)) (* (- 1.0 s_r) (* 1.9054141677616379 (- (- (- (- (* 0.2199544352111724 (- (* dgy (cos r1z)) (* dgx (sin r1z)))) (* 0.615642041546011 ax_l)) 0.08070666487299438) (* 1.0 ax_r)) (* 0.2121525675811392 dax_r)))))

# f20 = s_l*(-4.38846*r1x + (-0.540748)*dr1x + (-0.504464)) + (1 - s_l)*(1.90541*(-0.219954*(dgy*cos(r1z) - dgx*sin(r1z)) - (-0.615642)*ax_r - 0.0807067 - (-1)*ax_l - (-0.212153)*dax_l))
f20 = (+ (* s_l (+ (+ (+ (+ (* -0.0 r1z) (* -0.0 dr1z)) (* -4.388458429213651 r1x)) (* -0.5407484883167162 dr1x)) -0.5044639960023501)) (* (- 1.0 s_l) (* 1.9054141677616379 (- (- (- (- (* -0.2199544352111724 (- (* dgy (cos r1z)) (* dgx (sin r1z)))) (* -0.615642041546011 ax_r)) 0.08070666487299438) (* -1.0 ax_l)) (* -0.2121525675811392 dax_l)))))

# f22 = 1.31105*(ay_l - ay_r)
f22 = (* 1.3110492557208324 (- ay_l ay_r))

[initial]
forward_speed = 1.2
lateral_speed = -0.04179359035167243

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
beta = -0.10180606268818213
tau = 0.0444
tau_prime = 0.533
u0 = 3.506818449626347
w = 0.4370783594099885

[[neural.oscillators]]
beta = 0.7009628182169049
tau = 0.0444
tau_prime = 0.533
u0 = 1.0534022824979892
w = 0.6363390468531152

[[neural.oscillators]]
beta = 0.7009628182169049
tau = 0.0444
tau_prime = 0.533
u0 = 1.0534022824979892
w = 0.6363390468531152

[[neural.oscillators]]
beta = 2.5
tau = 0.0444
tau_prime = 0.533
u0 = 5.5
w = 2.0

[walk]
stop_after_steps = 0
