# evobiped controller v1
# tuned by `evobiped tune` from configs/reference-3d.ctl (structure kept; 22 numbers tuned: Const leaves and tail initial.lateral_speed, neural.oscillators.8.u0, neural.oscillators.9.u0+neural.oscillators.10.u0, neural.oscillators.8.beta, neural.oscillators.9.beta+neural.oscillators.10.beta, neural.oscillators.8.w, neural.oscillators.9.w+neural.oscillators.10.w; ties 1:4,2:5,3:6,7:11,9:10)
# body 3d, seed 13, 30 generations x 24 candidates, sigma 0.03, 25 s walks, 721 evaluations, 161.9 s wall
# tuning fitness: start 667.039, best 7147.553 (objective: walk fitness + 100 per s survived - 200 per s and m/s outside [0.8, 1.4] m/s - 1500 per s and s of stride period off 1 s)
# energy penalty 0 per J of positive muscle work
# best walk (25 s): 33.12 m, 49 steps in 25.00 s (time_limit: time limit reached), 1.325 m/s, stride period 1.004 s
# each candidate also walked with euler:0.00025, rk4:0.0005; fitness = the worst walk
# constants kept (not tuned): [1.0]
# changed numbers (structure file -> tuned):
#   f0[2] -7.095182783860085 -> -6.193889204499247
#   f0[7] 0.12330639378782014 -> 0.11379211963630499
#   f14[1]=f22[1] 2.200898652600016 -> 2.228341806628841
#   f16[2] -1.8310245675439139 -> -1.7946781933170064
#   f16[7] 0.7013529748312228 -> 0.7274312628083753
#   f18[8]=-f20[8] -0.12659454557933125 -> -0.09004807803259182
#   f18[11]=-f20[11] -0.2710460203187832 -> -0.28288580318914885
#   f18[14]=-f20[14] 4.604713518955835 -> 4.529808445412788
#   f18[17]=-f20[17] 0.7115611470675678 -> 0.711365361657997
#   f18[19]=f20[19] -1.3482463727273324 -> -1.4186329320019122
#   f18[25]=f20[25] 1.4665287135329628 -> 1.44668878881085
#   f18[31]=-f20[31] 0.23179132826779592 -> 0.29862497870255267
#   f18[42]=-f20[42] 0.28053046533469056 -> 0.30276979511406427
#   f18[44]=f20[44] 0.06502126519301941 -> 0.06623673572500002
#   f18[49]=-f20[49] 0.15535662349839544 -> 0.16269987042516934
#   initial.lateral_speed -0.20865791204594092 -> -0.20890826944835506
#   neural.oscillators.8.u0 7.232483797141725 -> 7.005615040410747
#   neural.oscillators.9.u0+neural.oscillators.10.u0 0.23561982438299378 -> 0.22384789155767368
#   neural.oscillators.8.beta -0.26339918096678705 -> -0.2813882431399261
#   neural.oscillators.9.beta+neural.oscillators.10.beta 0.41134120629670495 -> 0.4688390379940709
#   neural.oscillators.8.w 0.3983107595149948 -> 0.3919165844249875
#   neural.oscillators.9.w+neural.oscillators.10.w 0.9872163930017609 -> 0.8897301232868808
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = -6.19389*(r1y + r2y) - 0.113792*(dr1y + dr2y)
f0 = (- (* -6.193889204499247 (+ r1y r2y)) (* 0.11379211963630499 (+ dr1y dr2y)))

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

# f14 = 2.22834*(ay_r - ay_l)
f14 = (* 2.228341806628841 (- ay_r ay_l))

# f16 = -1.79468*(r1x + r2x) - 0.727431*(dr1x + dr2x)
f16 = (- (* -1.7946781933170064 (+ r1x r2x)) (* 0.7274312628083753 (+ dr1x dr2x)))

# f18 = s_r*(-0.0900481*r1z + (-0.282886)*dr1z + 4.52981*r1x + 0.711365*dr1x + (-1.41863)) + (1 - s_r)*(1.44669*(0.298625*(dgy*cos(r1z) - dgx*sin(r1z)) - 0.30277*ax_l - 0.0662367 - ax_r - 0.1627*dax_r))
f18 = (+ (* s_r (+ (+ (+ (+ (* -0.09004807803259182 r1z) (* -0.28288580318914885 dr1z)) (* 4.529808445412788 r1x)) (* 0.711365361657997 dr1x)) -1.4186329320019122)) (* (- 1.0 s_r) (* 1.44668878881085 (- (- (- (- (* 0.29862497870255267 (- (* dgy (cos r1z)) (* dgx (sin r1z)))) (* 0.30276979511406427 ax_l)) 0.06623673572500002) (* 1.0 ax_r)) (* 0.16269987042516934 dax_r)))))

# f20 = s_l*(0.0900481*r1z + 0.282886*dr1z + (-4.52981)*r1x + (-0.711365)*dr1x + (-1.41863)) + (1 - s_l)*(1.44669*(-0.298625*(dgy*cos(r1z) - dgx*sin(r1z)) - (-0.30277)*ax_r - 0.0662367 - (-1)*ax_l - (-0.1627)*dax_l))
f20 = (+ (* s_l (+ (+ (+ (+ (* 0.09004807803259182 r1z) (* 0.28288580318914885 dr1z)) (* -4.529808445412788 r1x)) (* -0.711365361657997 dr1x)) -1.4186329320019122)) (* (- 1.0 s_l) (* 1.44668878881085 (- (- (- (- (* -0.29862497870255267 (- (* dgy (cos r1z)) (* dgx (sin r1z)))) (* -0.30276979511406427 ax_r)) 0.06623673572500002) (* -1.0 ax_l)) (* -0.16269987042516934 dax_l)))))

# f22 = 2.22834*(ay_l - ay_r)
f22 = (* 2.228341806628841 (- ay_l ay_r))

[initial]
forward_speed = 1.2
lateral_speed = -0.20890826944835506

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
beta = -0.2813882431399261
tau = 0.0444
tau_prime = 0.533
u0 = 7.005615040410747
w = 0.3919165844249875

[[neural.oscillators]]
beta = 0.4688390379940709
tau = 0.0444
tau_prime = 0.533
u0 = 0.22384789155767368
w = 0.8897301232868808

[[neural.oscillators]]
beta = 0.4688390379940709
tau = 0.0444
tau_prime = 0.533
u0 = 0.22384789155767368
w = 0.8897301232868808

[[neural.oscillators]]
beta = 2.5
tau = 0.0444
tau_prime = 0.533
u0 = 5.5
w = 2.0

[walk]
stop_after_steps = 0
