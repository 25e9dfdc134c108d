# evobiped controller v1
# tuned by `evobiped tune` from experiments/implicit-damping-retune/converged/c2-start.ctl (structure kept; 22 numbers tuned: Const leaves and tail initial.lateral_speed, neural.oscillators.8.u0, neural.oscillators.9.u0+neural.oscillators.10.u0, neural.oscillators.8.beta, neural.oscillators.9.beta+neural.oscillators.10.beta, neural.oscillators.8.w, neural.oscillators.9.w+neural.oscillators.10.w; ties 1:4,2:5,3:6,7:11,9:10)
# body 3d, seed 21, 60 generations x 32 candidates, sigma 0.03, 4 s walks, 1921 evaluations, 749.0 s wall
# tuning fitness: start 244.744, best 1250.038 (objective: walk fitness + 100 per s survived - 200 per s and m/s outside [0.8, 1.4] m/s - 1500 per s and s of stride period off 1 s)
# energy penalty 0 per J of positive muscle work
# best walk (4 s): 5.08 m, 8 steps in 4.00 s (time_limit: time limit reached), 1.270 m/s, stride period 1.000 s
# constants kept (not tuned): [1.0]
# changed numbers (structure file -> tuned):
#   f0[2] -7.121652927232358 -> -6.554981529449981
#   f0[7] 0.14074002268164587 -> 0.0883696865524311
#   f14[1]=f22[1] 1.9648214122303558 -> 1.678317565347493
#   f16[2] -2.0296791125741955 -> -1.96505491452511
#   f16[7] 0.5568123668840743 -> 0.6485458510350074
#   f18[8]=-f20[8] -0.05527819959688716 -> -0.03882830366272114
#   f18[11]=-f20[11] -0.3498481522886244 -> -0.41619964624859485
#   f18[14]=-f20[14] 3.876033016191246 -> 4.283959745141246
#   f18[17]=-f20[17] 0.7014194784042336 -> 0.660317822090899
#   f18[19]=f20[19] -1.3958872281424912 -> -1.441043396138127
#   f18[25]=f20[25] 1.3587418503038826 -> 1.450654623710833
#   f18[31]=-f20[31] 0.29387352266067235 -> 0.2935413760212342
#   f18[42]=-f20[42] 0.17782946272592226 -> 0.22121628231722323
#   f18[44]=f20[44] 0.07877867314761143 -> 0.0035709945595486514
#   f18[49]=-f20[49] 0.1643570821845523 -> 0.13977280510915222
#   initial.lateral_speed -0.22123378555518985 -> -0.21594005369785654
#   neural.oscillators.8.u0 5.815826783019823 -> 6.5258748039754035
#   neural.oscillators.9.u0+neural.oscillators.10.u0 0.2979323630225339 -> 0.29040833335689853
#   neural.oscillators.8.beta -0.2409687467261245 -> -0.22848731292067673
#   neural.oscillators.9.beta+neural.oscillators.10.beta 0.4375769183445304 -> 0.44646379541838127
#   neural.oscillators.8.w 0.38679390386984785 -> 0.38794060288625004
#   neural.oscillators.9.w+neural.oscillators.10.w 0.85927255844342 -> 0.9946566654176894
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = -6.55498*(r1y + r2y) - 0.0883697*(dr1y + dr2y)
f0 = (- (* -6.554981529449981 (+ r1y r2y)) (* 0.0883696865524311 (+ dr1y dr2y)))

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

# f14 = 1.67832*(ay_r - ay_l)
f14 = (* 1.678317565347493 (- ay_r ay_l))

# f16 = -1.96505*(r1x + r2x) - 0.648546*(dr1x + dr2x)
f16 = (- (* -1.96505491452511 (+ r1x r2x)) (* 0.6485458510350074 (+ dr1x dr2x)))

# f18 = s_r*(-0.0388283*r1z + (-0.4162)*dr1z + 4.28396*r1x + 0.660318*dr1x + (-1.44104)) + (1 - s_r)*(1.45065*(0.293541*(dgy*cos(r1z) - dgx*sin(r1z)) - 0.221216*ax_l - 0.00357099 - ax_r - 0.139773*dax_r))
f18 = (+ (* s_r (+ (+ (+ (+ (* -0.03882830366272114 r1z) (* -0.41619964624859485 dr1z)) (* 4.283959745141246 r1x)) (* 0.660317822090899 dr1x)) -1.441043396138127)) (* (- 1.0 s_r) (* 1.450654623710833 (- (- (- (- (* 0.2935413760212342 (- (* dgy (cos r1z)) (* dgx (sin r1z)))) (* 0.22121628231722323 ax_l)) 0.0035709945595486514) (* 1.0 ax_r)) (* 0.13977280510915222 dax_r)))))

# f20 = s_l*(0.0388283*r1z + 0.4162*dr1z + (-4.28396)*r1x + (-0.660318)*dr1x + (-1.44104)) + (1 - s_l)*(1.45065*(-0.293541*(dgy*cos(r1z) - dgx*sin(r1z)) - (-0.221216)*ax_r - 0.00357099 - (-1)*ax_l - (-0.139773)*dax_l))
f20 = (+ (* s_l (+ (+ (+ (+ (* 0.03882830366272114 r1z) (* 0.41619964624859485 dr1z)) (* -4.283959745141246 r1x)) (* -0.660317822090899 dr1x)) -1.441043396138127)) (* (- 1.0 s_l) (* 1.450654623710833 (- (- (- (- (* -0.2935413760212342 (- (* dgy (cos r1z)) (* dgx (sin r1z)))) (* -0.22121628231722323 ax_r)) 0.0035709945595486514) (* -1.0 ax_l)) (* -0.13977280510915222 dax_l)))))

# f22 = 1.67832*(ay_l - ay_r)
f22 = (* 1.678317565347493 (- ay_l ay_r))

[initial]
forward_speed = 1.2
lateral_speed = -0.21594005369785654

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
beta = -0.22848731292067673
tau = 0.0444
tau_prime = 0.533
u0 = 6.5258748039754035
w = 0.38794060288625004

[[neural.oscillators]]
beta = 0.44646379541838127
tau = 0.0444
tau_prime = 0.533
u0 = 0.29040833335689853
w = 0.9946566654176894

[[neural.oscillators]]
beta = 0.44646379541838127
tau = 0.0444
tau_prime = 0.533
u0 = 0.29040833335689853
w = 0.9946566654176894

[[neural.oscillators]]
beta = 2.5
tau = 0.0444
tau_prime = 0.533
u0 = 5.5
w = 2.0

[walk]
dt = 0.000125
stop_after_steps = 0
