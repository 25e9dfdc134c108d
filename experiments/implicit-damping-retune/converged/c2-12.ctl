# evobiped controller v1
# tuned by `evobiped tune` from experiments/implicit-damping-retune/converged/c2-8.ctl (structure kept; 22 numbers tuned: Const leaves and tail initial.lateral_speed, neural.oscillators.8.u0, neural.oscillators.9.u0+neural.oscillators.10.u0, neural.oscillators.8.beta, neural.oscillators.9.beta+neural.oscillators.10.beta, neural.oscillators.8.w, neural.oscillators.9.w+neural.oscillators.10.w; ties 1:4,2:5,3:6,7:11,9:10)
# body 3d, seed 23, 60 generations x 32 candidates, sigma 0.03, 12 s walks, 1921 evaluations, 909.8 s wall
# tuning fitness: start 2327.752, best 3492.201 (objective: walk fitness + 100 per s survived - 200 per s and m/s outside [0.8, 1.4] m/s - 1500 per s and s of stride period off 1 s)
# energy penalty 0 per J of positive muscle work
# best walk (12 s): 15.56 m, 23 steps in 12.00 s (time_limit: time limit reached), 1.297 m/s, stride period 1.009 s
# constants kept (not tuned): [1.0]
# changed numbers (structure file -> tuned):
#   f0[2] -6.340855594723349 -> -6.544352264601948
#   f0[7] 0.10138458103010073 -> 0.1311626730383518
#   f14[1]=f22[1] 1.6753014130008947 -> 1.4965832644338113
#   f16[2] -1.8528875675277527 -> -2.0239363835079174
#   f16[7] 0.6711293576938689 -> 0.6773727989581436
#   f18[8]=-f20[8] -0.06512083817939368 -> -0.050876968014538344
#   f18[11]=-f20[11] -0.4075375338910754 -> -0.4096604140121893
#   f18[14]=-f20[14] 4.574398630984233 -> 4.62237975969846
#   f18[17]=-f20[17] 0.6176900744927369 -> 0.6581601027872173
#   f18[19]=f20[19] -1.4686329353312444 -> -1.5665910643847345
#   f18[25]=f20[25] 1.3273143612333937 -> 1.390667947950081
#   f18[31]=-f20[31] 0.32417272160414334 -> 0.37212461864652696
#   f18[42]=-f20[42] 0.24000701831302185 -> 0.23963928637128112
#   f18[44]=f20[44] 0.04790240372706604 -> 0.06033151332165908
#   f18[49]=-f20[49] 0.13391854950875642 -> 0.16654154590418135
#   initial.lateral_speed -0.2417584042539187 -> -0.23041271579259706
#   neural.oscillators.8.u0 7.294103624790379 -> 6.77211488242994
#   neural.oscillators.9.u0+neural.oscillators.10.u0 0.3379068945019036 -> 0.37472767133141405
#   neural.oscillators.8.beta -0.27598365693763655 -> -0.30423425806935167
#   neural.oscillators.9.beta+neural.oscillators.10.beta 0.4402154764589938 -> 0.4049224375819993
#   neural.oscillators.8.w 0.3770426015942102 -> 0.40424552225712174
#   neural.oscillators.9.w+neural.oscillators.10.w 0.9799568003942398 -> 0.9264683629931341
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = -6.54435*(r1y + r2y) - 0.131163*(dr1y + dr2y)
f0 = (- (* -6.544352264601948 (+ r1y r2y)) (* 0.1311626730383518 (+ dr1y dr2y)))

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

# f14 = 1.49658*(ay_r - ay_l)
f14 = (* 1.4965832644338113 (- ay_r ay_l))

# f16 = -2.02394*(r1x + r2x) - 0.677373*(dr1x + dr2x)
f16 = (- (* -2.0239363835079174 (+ r1x r2x)) (* 0.6773727989581436 (+ dr1x dr2x)))

# f18 = s_r*(-0.050877*r1z + (-0.40966)*dr1z + 4.62238*r1x + 0.65816*dr1x + (-1.56659)) + (1 - s_r)*(1.39067*(0.372125*(dgy*cos(r1z) - dgx*sin(r1z)) - 0.239639*ax_l - 0.0603315 - ax_r - 0.166542*dax_r))
f18 = (+ (* s_r (+ (+ (+ (+ (* -0.050876968014538344 r1z) (* -0.4096604140121893 dr1z)) (* 4.62237975969846 r1x)) (* 0.6581601027872173 dr1x)) -1.5665910643847345)) (* (- 1.0 s_r) (* 1.390667947950081 (- (- (- (- (* 0.37212461864652696 (- (* dgy (cos r1z)) (* dgx (sin r1z)))) (* 0.23963928637128112 ax_l)) 0.06033151332165908) (* 1.0 ax_r)) (* 0.16654154590418135 dax_r)))))

# f20 = s_l*(0.050877*r1z + 0.40966*dr1z + (-4.62238)*r1x + (-0.65816)*dr1x + (-1.56659)) + (1 - s_l)*(1.39067*(-0.372125*(dgy*cos(r1z) - dgx*sin(r1z)) - (-0.239639)*ax_r - 0.0603315 - (-1)*ax_l - (-0.166542)*dax_l))
f20 = (+ (* s_l (+ (+ (+ (+ (* 0.050876968014538344 r1z) (* 0.4096604140121893 dr1z)) (* -4.62237975969846 r1x)) (* -0.6581601027872173 dr1x)) -1.5665910643847345)) (* (- 1.0 s_l) (* 1.390667947950081 (- (- (- (- (* -0.37212461864652696 (- (* dgy (cos r1z)) (* dgx (sin r1z)))) (* -0.23963928637128112 ax_r)) 0.06033151332165908) (* -1.0 ax_l)) (* -0.16654154590418135 dax_l)))))

# f22 = 1.49658*(ay_l - ay_r)
f22 = (* 1.4965832644338113 (- ay_l ay_r))

[initial]
forward_speed = 1.2
lateral_speed = -0.23041271579259706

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
beta = -0.30423425806935167
tau = 0.0444
tau_prime = 0.533
u0 = 6.77211488242994
w = 0.40424552225712174

[[neural.oscillators]]
beta = 0.4049224375819993
tau = 0.0444
tau_prime = 0.533
u0 = 0.37472767133141405
w = 0.9264683629931341

[[neural.oscillators]]
beta = 0.4049224375819993
tau = 0.0444
tau_prime = 0.533
u0 = 0.37472767133141405
w = 0.9264683629931341

[[neural.oscillators]]
beta = 2.5
tau = 0.0444
tau_prime = 0.533
u0 = 5.5
w = 2.0

[walk]
dt = 0.000125
stop_after_steps = 0
