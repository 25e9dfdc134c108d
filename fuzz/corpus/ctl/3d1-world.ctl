# evobiped controller v1
# tuned by `evobiped tune` from configs/reference-tuning/planar4-world.ctl (structure kept; 20 numbers tuned: Const leaves and tail initial.lateral_speed, neural.oscillators.8.u0, neural.oscillators.9.u0+neural.oscillators.10.u0, neural.oscillators.8.beta, neural.oscillators.9.beta+neural.oscillators.10.beta, neural.oscillators.8.w, neural.oscillators.9.w+neural.oscillators.10.w; ties 1:4,2:5,3:6,7:11,9:10)
# body 3d, seed 3, 150 generations x 32 candidates, sigma 0.25, 5 s walks, 4801 evaluations, 68.8 s wall
# tuning fitness: start 237.644, best 1561.568 (objective: walk fitness + 100 per s survived - 200 per s and m/s outside [0.8, 1.4] m/s - 1500 per s and s of stride period off 1 s)
# energy penalty 0 per J of positive muscle work
# best walk (5 s): 6.48 m, 10 steps in 5.00 s (time_limit: time limit reached), 1.297 m/s, stride period 1.000 s
# constants kept (not tuned): [1.0, 0.0]
# changed numbers (structure file -> tuned):
#   f0[2] -3.127085940312042 -> -5.812524882431672
#   f0[7] 0.15474526826084684 -> 0.18651404744678643
#   f14[1]=f22[1] 0.8908389705556865 -> 1.3201242743468165
#   f16[2] -2 -> -0.6835641374416346
#   f16[7] 0.3 -> 0.4383378384111588
#   f18[14]=-f20[14] 3 -> 5.025548923484573
#   f18[17]=-f20[17] 0.3 -> 0.6106014371505484
#   f18[19]=f20[19] -1.5 -> -0.5942392089316633
#   f18[25]=f20[25] 3 -> 1.6902702737884965
#   f18[31]=-f20[31] 0.3 -> 0.036642756903548956
#   f18[34]=-f20[34] 0.5 -> 0.672946187062868
#   f18[36]=f20[36] 0.05 -> 0.10143394193466335
#   f18[41]=-f20[41] 0.3 -> 0.16027072106059223
#   initial.lateral_speed -0.2 -> -0.07331259034690638
#   neural.oscillators.8.u0 2 -> 3.3555374133828466
#   neural.oscillators.9.u0+neural.oscillators.10.u0 2 -> 0.956018030170386
#   neural.oscillators.8.beta 0.3 -> -0.25603694096141744
#   neural.oscillators.9.beta+neural.oscillators.10.beta 0.3 -> 0.6300663024388083
#   neural.oscillators.8.w 0.5 -> 0.5011233829998953
#   neural.oscillators.9.w+neural.oscillators.10.w 0.5 -> 0.80199104830588
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = -5.81252*(r1y + r2y) - 0.186514*(dr1y + dr2y)
f0 = (- (* -5.812524882431672 (+ r1y r2y)) (* 0.18651404744678643 (+ dr1y dr2y)))

# f2 = (0.907461 - s_r)*(1.17249*(ay_r + 0.848381 + (-0.197018)*dgx)) + s_r*(0.540968*(r1y - 2.05835) + (-0.221572)*dr1y) + (0.241865*(ay_r - ay_l) + s_r*s_l*(2.13884*H(ay_r - ay_l)))
f2 = (+ (+ (* (- 0.9074614885174894 s_r) (* 1.1724917596737234 (+ (+ ay_r 0.8483806167737176) (* -0.19701825231504905 dgx)))) (* s_r (+ (* 0.5409678776021104 (- r1y 2.0583455290183394)) (* -0.2215716270588617 dr1y)))) (+ (* 0.2418651093756447 (- ay_r ay_l)) (* (* s_r s_l) (* 2.1388355633103027 (H (- ay_r ay_l))))))

# f4 = s_r*(-0.856251) + s_r*s_l*(3.97523*H(ay_r - ay_l)) + (0.770123 - s_r)*(4.17803*(ay_r + 0.497717))
f4 = (+ (+ (* s_r -0.8562514540218541) (* (* s_r s_l) (* 3.9752319806446197 (H (- ay_r ay_l))))) (* (- 0.7701228964218457 s_r) (* 4.1780336040697925 (+ ay_r 0.4977169988340524))))

# f6 = (1.19008 - s_r)*(-0.183751) + s_r*(-2.83614*(ay_r + r8y) + (-0.421963)*(day_r + dr8y) + 1.25544)
f6 = (+ (* (- 1.1900816321888181 s_r) -0.18375135848841667) (* s_r (+ (+ (* -2.8361411151151676 (+ ay_r r8y)) (* -0.421962703205321 (+ day_r dr8y))) 1.255444033692175)))

# f8 = (0.907461 - s_l)*(1.17249*(ay_l + 0.848381 + (-0.197018)*dgx)) + s_l*(0.540968*(r1y - 2.05835) + (-0.221572)*dr1y) + (0.241865*(ay_l - ay_r) + s_l*s_r*(2.13884*H(ay_l - ay_r)))
f8 = (+ (+ (* (- 0.9074614885174894 s_l) (* 1.1724917596737234 (+ (+ ay_l 0.8483806167737176) (* -0.19701825231504905 dgx)))) (* s_l (+ (* 0.5409678776021104 (- r1y 2.0583455290183394)) (* -0.2215716270588617 dr1y)))) (+ (* 0.2418651093756447 (- ay_l ay_r)) (* (* s_l s_r) (* 2.1388355633103027 (H (- ay_l ay_r))))))

# f10 = s_l*(-0.856251) + s_l*s_r*(3.97523*H(ay_l - ay_r)) + (0.770123 - s_l)*(4.17803*(ay_l + 0.497717))
f10 = (+ (+ (* s_l -0.8562514540218541) (* (* s_l s_r) (* 3.9752319806446197 (H (- ay_l ay_r))))) (* (- 0.7701228964218457 s_l) (* 4.1780336040697925 (+ ay_l 0.4977169988340524))))

# f12 = (1.19008 - s_l)*(-0.183751) + s_l*(-2.83614*(ay_l + r12y) + (-0.421963)*(day_l + dr12y) + 1.25544)
f12 = (+ (* (- 1.1900816321888181 s_l) -0.18375135848841667) (* s_l (+ (+ (* -2.8361411151151676 (+ ay_l r12y)) (* -0.421962703205321 (+ day_l dr12y))) 1.255444033692175)))

# f14 = 1.32012*(ay_r - ay_l)
f14 = (* 1.3201242743468165 (- ay_r ay_l))

# f16 = -0.683564*(r1x + r2x) - 0.438338*(dr1x + dr2x)
f16 = (- (* -0.6835641374416346 (+ r1x r2x)) (* 0.4383378384111588 (+ dr1x dr2x)))

# f18 = s_r*(5.02555*r1x + 0.610601*dr1x + (-0.594239)) + (1 - s_r)*(1.69027*(0.0366428*dgy - 0.672946*ax_l - 0.101434 - ax_r - 0.160271*dax_r))
f18 = (+ (* s_r (+ (+ (+ (+ (* 0.0 r1z) (* 0.0 dr1z)) (* 5.025548923484573 r1x)) (* 0.6106014371505484 dr1x)) -0.5942392089316633)) (* (- 1.0 s_r) (* 1.6902702737884965 (- (- (- (- (* 0.036642756903548956 dgy) (* 0.672946187062868 ax_l)) 0.10143394193466335) (* 1.0 ax_r)) (* 0.16027072106059223 dax_r)))))

# f20 = s_l*(-5.02555*r1x + (-0.610601)*dr1x + (-0.594239)) + (1 - s_l)*(1.69027*(-0.0366428*dgy - (-0.672946)*ax_r - 0.101434 - (-1)*ax_l - (-0.160271)*dax_l))
f20 = (+ (* s_l (+ (+ (+ (+ (* -0.0 r1z) (* -0.0 dr1z)) (* -5.025548923484573 r1x)) (* -0.6106014371505484 dr1x)) -0.5942392089316633)) (* (- 1.0 s_l) (* 1.6902702737884965 (- (- (- (- (* -0.036642756903548956 dgy) (* -0.672946187062868 ax_r)) 0.10143394193466335) (* -1.0 ax_l)) (* -0.16027072106059223 dax_l)))))

# f22 = 1.32012*(ay_l - ay_r)
f22 = (* 1.3201242743468165 (- ay_l ay_r))

[initial]
forward_speed = 1.2
lateral_speed = -0.07331259034690638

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
beta = -0.25603694096141744
tau = 0.0444
tau_prime = 0.533
u0 = 3.3555374133828466
w = 0.5011233829998953

[[neural.oscillators]]
beta = 0.6300663024388083
tau = 0.0444
tau_prime = 0.533
u0 = 0.956018030170386
w = 0.80199104830588

[[neural.oscillators]]
beta = 0.6300663024388083
tau = 0.0444
tau_prime = 0.533
u0 = 0.956018030170386
w = 0.80199104830588

[[neural.oscillators]]
beta = 2.5
tau = 0.0444
tau_prime = 0.533
u0 = 5.5
w = 2.0

[walk]
stop_after_steps = 0
