# evobiped controller v1
# tuned by `evobiped tune` from /work/main/configs/reference-3d.ctl (structure kept; 22 numbers tuned: Const leaves and tail initial.lateral_speed, neural.oscillators.8.u0, neural.oscillators.9.u0+neural.oscillators.10.u0, neural.oscillators.8.beta, neural.oscillators.9.beta+neural.oscillators.10.beta, neural.oscillators.8.w, neural.oscillators.9.w+neural.oscillators.10.w; ties 1:4,2:5,3:6,7:11,9:10)
# body 3d, seed 5, 100 generations x 32 candidates, sigma 0.1, 8 s walks, 3201 evaluations, 261.9 s wall
# tuning fitness: start 134.699, best 1432.149 (objective: walk fitness + 100 per s survived - 200 per s and m/s outside [0.8, 1.4] m/s - 1500 per s and s of stride period off 1 s)
# energy penalty 0 per J of positive muscle work
# best walk (8 s): 5.13 m, 9 steps in 4.92 s (fell: pelvis at 0.650 m, below 0.65 m), 1.041 m/s, stride period 1.002 s
# constants kept (not tuned): [1.0]
# changed numbers (structure file -> tuned):
#   f0[2] -5.363939691727793 -> -4.9012879728086745
#   f0[7] 0.16175171613359066 -> 0.13924502990192955
#   f14[1]=f22[1] 1.8507323037418022 -> 2.7539588420225387
#   f16[2] -1.1178012280900598 -> -1.353083381920031
#   f16[7] 0.2678895224690822 -> 0.34687024834132735
#   f18[8]=-f20[8] -0.093384268461358 -> -0.19884313031120116
#   f18[11]=-f20[11] -0.08140347749520567 -> 0.09475069772929544
#   f18[14]=-f20[14] 4.040937147000834 -> 5.318143190937709
#   f18[17]=-f20[17] 0.5216416319843165 -> 0.5822609774917525
#   f18[19]=f20[19] -0.4124918115338075 -> -0.3056630043391424
#   f18[25]=f20[25] 1.500539872700284 -> 1.3045347633870792
#   f18[31]=-f20[31] 0.41144452170276485 -> 0.34644653598163655
#   f18[42]=-f20[42] 0.6736718968390857 -> 0.5847765763272201
#   f18[44]=f20[44] 0.09436220691142208 -> 0.03680411836979394
#   f18[49]=-f20[49] 0.27063863526463505 -> 0.21208135130784253
#   initial.lateral_speed -0.12400689455272755 -> 0.02752469644450646
#   neural.oscillators.8.u0 4.53483785672878 -> 5.440946505393703
#   neural.oscillators.9.u0+neural.oscillators.10.u0 1.1081652682110752 -> 0.5571379665085149
#   neural.oscillators.8.beta -0.015562422092488828 -> -0.14595175715726644
#   neural.oscillators.9.beta+neural.oscillators.10.beta 0.584409659295826 -> 0.6005148118804078
#   neural.oscillators.8.w 0.48740716088590674 -> 0.4762083976841568
#   neural.oscillators.9.w+neural.oscillators.10.w 0.5873220561833361 -> 0.5490180618989877
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = -4.90129*(r1y + r2y) - 0.139245*(dr1y + dr2y)
f0 = (- (* -4.9012879728086745 (+ r1y r2y)) (* 0.13924502990192955 (+ dr1y dr2y)))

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

# f14 = 2.75396*(ay_r - ay_l)
f14 = (* 2.7539588420225387 (- ay_r ay_l))

# f16 = -1.35308*(r1x + r2x) - 0.34687*(dr1x + dr2x)
f16 = (- (* -1.353083381920031 (+ r1x r2x)) (* 0.34687024834132735 (+ dr1x dr2x)))

# f18 = s_r*(-0.198843*r1z + 0.0947507*dr1z + 5.31814*r1x + 0.582261*dr1x + (-0.305663)) + (1 - s_r)*(1.30453*(0.346447*(dgy*cos(r1z) - dgx*sin(r1z)) - 0.584777*ax_l - 0.0368041 - ax_r - 0.212081*dax_r))
f18 = (+ (* s_r (+ (+ (+ (+ (* -0.19884313031120116 r1z) (* 0.09475069772929544 dr1z)) (* 5.318143190937709 r1x)) (* 0.5822609774917525 dr1x)) -0.3056630043391424)) (* (- 1.0 s_r) (* 1.3045347633870792 (- (- (- (- (* 0.34644653598163655 (- (* dgy (cos r1z)) (* dgx (sin r1z)))) (* 0.5847765763272201 ax_l)) 0.03680411836979394) (* 1.0 ax_r)) (* 0.21208135130784253 dax_r)))))

# f20 = s_l*(0.198843*r1z + (-0.0947507)*dr1z + (-5.31814)*r1x + (-0.582261)*dr1x + (-0.305663)) + (1 - s_l)*(1.30453*(-0.346447*(dgy*cos(r1z) - dgx*sin(r1z)) - (-0.584777)*ax_r - 0.0368041 - (-1)*ax_l - (-0.212081)*dax_l))
f20 = (+ (* s_l (+ (+ (+ (+ (* 0.19884313031120116 r1z) (* -0.09475069772929544 dr1z)) (* -5.318143190937709 r1x)) (* -0.5822609774917525 dr1x)) -0.3056630043391424)) (* (- 1.0 s_l) (* 1.3045347633870792 (- (- (- (- (* -0.34644653598163655 (- (* dgy (cos r1z)) (* dgx (sin r1z)))) (* -0.5847765763272201 ax_r)) 0.03680411836979394) (* -1.0 ax_l)) (* -0.21208135130784253 dax_l)))))

# f22 = 2.75396*(ay_l - ay_r)
f22 = (* 2.7539588420225387 (- ay_l ay_r))

[initial]
forward_speed = 1.2
lateral_speed = 0.02752469644450646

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
beta = -0.14595175715726644
tau = 0.0444
tau_prime = 0.533
u0 = 5.440946505393703
w = 0.4762083976841568

[[neural.oscillators]]
beta = 0.6005148118804078
tau = 0.0444
tau_prime = 0.533
u0 = 0.5571379665085149
w = 0.5490180618989877

[[neural.oscillators]]
beta = 0.6005148118804078
tau = 0.0444
tau_prime = 0.533
u0 = 0.5571379665085149
w = 0.5490180618989877

[[neural.oscillators]]
beta = 2.5
tau = 0.0444
tau_prime = 0.533
u0 = 5.5
w = 2.0

[walk]
stop_after_steps = 0
