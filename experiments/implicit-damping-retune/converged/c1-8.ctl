# evobiped controller v1
# tuned by `evobiped tune` from experiments/implicit-damping-retune/converged/c1-4.ctl (structure kept; 22 numbers tuned: Const leaves and tail initial.lateral_speed, neural.oscillators.8.u0, neural.oscillators.9.u0+neural.oscillators.10.u0, neural.oscillators.8.beta, neural.oscillators.9.beta+neural.oscillators.10.beta, neural.oscillators.8.w, neural.oscillators.9.w+neural.oscillators.10.w; ties 1:4,2:5,3:6,7:11,9:10)
# body 3d, seed 12, 60 generations x 32 candidates, sigma 0.03, 8 s walks, 1921 evaluations, 992.4 s wall
# tuning fitness: start 1321.464, best 2357.160 (objective: walk fitness + 100 per s survived - 200 per s and m/s outside [0.8, 1.4] m/s - 1500 per s and s of stride period off 1 s)
# energy penalty 0 per J of positive muscle work
# best walk (8 s): 9.65 m, 15 steps in 7.78 s (fell: pelvis at 0.650 m, below 0.65 m), 1.241 m/s, stride period 1.001 s
# constants kept (not tuned): [1.0]
# changed numbers (structure file -> tuned):
#   f0[2] -6.461936529337837 -> -6.4550101854688675
#   f0[7] 0.10351548652087415 -> 0.09329008442026868
#   f14[1]=f22[1] 1.5130442801815518 -> 1.556807066131369
#   f16[2] -1.3275319631906584 -> -1.4005779508838694
#   f16[7] 0.5548049164578247 -> 0.6157106935799828
#   f18[8]=-f20[8] -0.12474338993260536 -> -0.1649550075548396
#   f18[11]=-f20[11] -0.49232197012941453 -> -0.42699502220053875
#   f18[14]=-f20[14] 3.189785057796305 -> 3.2965143240725725
#   f18[17]=-f20[17] 0.7569195679022885 -> 0.7278233613117203
#   f18[19]=f20[19] -1.6981108913350933 -> -1.6796279897630215
#   f18[25]=f20[25] 1.1661633728835354 -> 1.1181490023067078
#   f18[31]=-f20[31] 0.3164232074008715 -> 0.3359922652091359
#   f18[42]=-f20[42] 0.18726657277097744 -> 0.08158253161360488
#   f18[44]=f20[44] 0.018842648416761774 -> 0.02808316157708032
#   f18[49]=-f20[49] 0.23742491885662204 -> 0.25633354463832336
#   initial.lateral_speed -0.15872843505517412 -> -0.1740750009686585
#   neural.oscillators.8.u0 7.428694638174128 -> 7.273277625263759
#   neural.oscillators.9.u0+neural.oscillators.10.u0 0.24390003241200198 -> 0.23285655930202728
#   neural.oscillators.8.beta -0.12811126925261834 -> -0.03748673497609031
#   neural.oscillators.9.beta+neural.oscillators.10.beta 0.3819733868611975 -> 0.3475937664957095
#   neural.oscillators.8.w 0.32768508062775703 -> 0.3052730532269138
#   neural.oscillators.9.w+neural.oscillators.10.w 0.9010917969401134 -> 0.8588026513210354
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = -6.45501*(r1y + r2y) - 0.0932901*(dr1y + dr2y)
f0 = (- (* -6.4550101854688675 (+ r1y r2y)) (* 0.09329008442026868 (+ dr1y dr2y)))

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

# f14 = 1.55681*(ay_r - ay_l)
f14 = (* 1.556807066131369 (- ay_r ay_l))

# f16 = -1.40058*(r1x + r2x) - 0.615711*(dr1x + dr2x)
f16 = (- (* -1.4005779508838694 (+ r1x r2x)) (* 0.6157106935799828 (+ dr1x dr2x)))

# f18 = s_r*(-0.164955*r1z + (-0.426995)*dr1z + 3.29651*r1x + 0.727823*dr1x + (-1.67963)) + (1 - s_r)*(1.11815*(0.335992*(dgy*cos(r1z) - dgx*sin(r1z)) - 0.0815825*ax_l - 0.0280832 - ax_r - 0.256334*dax_r))
f18 = (+ (* s_r (+ (+ (+ (+ (* -0.1649550075548396 r1z) (* -0.42699502220053875 dr1z)) (* 3.2965143240725725 r1x)) (* 0.7278233613117203 dr1x)) -1.6796279897630215)) (* (- 1.0 s_r) (* 1.1181490023067078 (- (- (- (- (* 0.3359922652091359 (- (* dgy (cos r1z)) (* dgx (sin r1z)))) (* 0.08158253161360488 ax_l)) 0.02808316157708032) (* 1.0 ax_r)) (* 0.25633354463832336 dax_r)))))

# f20 = s_l*(0.164955*r1z + 0.426995*dr1z + (-3.29651)*r1x + (-0.727823)*dr1x + (-1.67963)) + (1 - s_l)*(1.11815*(-0.335992*(dgy*cos(r1z) - dgx*sin(r1z)) - (-0.0815825)*ax_r - 0.0280832 - (-1)*ax_l - (-0.256334)*dax_l))
f20 = (+ (* s_l (+ (+ (+ (+ (* 0.1649550075548396 r1z) (* 0.42699502220053875 dr1z)) (* -3.2965143240725725 r1x)) (* -0.7278233613117203 dr1x)) -1.6796279897630215)) (* (- 1.0 s_l) (* 1.1181490023067078 (- (- (- (- (* -0.3359922652091359 (- (* dgy (cos r1z)) (* dgx (sin r1z)))) (* -0.08158253161360488 ax_r)) 0.02808316157708032) (* -1.0 ax_l)) (* -0.25633354463832336 dax_l)))))

# f22 = 1.55681*(ay_l - ay_r)
f22 = (* 1.556807066131369 (- ay_l ay_r))

[initial]
forward_speed = 1.2
lateral_speed = -0.1740750009686585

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
beta = -0.03748673497609031
tau = 0.0444
tau_prime = 0.533
u0 = 7.273277625263759
w = 0.3052730532269138

[[neural.oscillators]]
beta = 0.3475937664957095
tau = 0.0444
tau_prime = 0.533
u0 = 0.23285655930202728
w = 0.8588026513210354

[[neural.oscillators]]
beta = 0.3475937664957095
tau = 0.0444
tau_prime = 0.533
u0 = 0.23285655930202728
w = 0.8588026513210354

[[neural.oscillators]]
beta = 2.5
tau = 0.0444
tau_prime = 0.533
u0 = 5.5
w = 2.0

[walk]
dt = 0.000125
stop_after_steps = 0
