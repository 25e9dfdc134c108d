# evobiped controller v1
# tuned by `evobiped tune` from /tmp/d13/d13.ctl (structure kept; 22 numbers tuned: Const leaves and tail initial.lateral_speed, neural.oscillators.8.u0, neural.oscillators.9.u0+neural.oscillators.10.u0, neural.oscillators.8.beta, neural.oscillators.9.beta+neural.oscillators.10.beta, neural.oscillators.8.w, neural.oscillators.9.w+neural.oscillators.10.w; ties 1:4,2:5,3:6,7:11,9:10)
# body 3d, seed 14, 30 generations x 24 candidates, sigma 0.03, 25 s walks, 721 evaluations, 300.3 s wall
# tuning fitness: start 581.338, best 1160.868 (objective: walk fitness + 100 per s survived - 200 per s and m/s outside [0.8, 1.4] m/s - 1500 per s and s of stride period off 1 s)
# energy penalty 0 per J of positive muscle work
# best walk (25 s): 6.67 m, 9 steps in 5.32 s (fell: pelvis at 0.649 m, below 0.65 m), 1.253 m/s, stride period 1.026 s
# each candidate also walked with euler:0.00025, euler:0.000125, rk4:0.0005, rk4:0.00025; fitness = the worst walk
# constants kept (not tuned): [1.0]
# changed numbers (structure file -> tuned):
#   f0[2] -6.193889204499247 -> -6.076705824685058
#   f0[7] 0.11379211963630499 -> 0.11889898025921015
#   f14[1]=f22[1] 2.228341806628841 -> 2.2636227706886105
#   f16[2] -1.7946781933170064 -> -1.7814637247444183
#   f16[7] 0.7274312628083753 -> 0.7213294135327247
#   f18[8]=-f20[8] -0.09004807803259182 -> -0.10602762823267264
#   f18[11]=-f20[11] -0.28288580318914885 -> -0.29003878738953537
#   f18[14]=-f20[14] 4.529808445412788 -> 4.383649599366519
#   f18[17]=-f20[17] 0.711365361657997 -> 0.6809765925738166
#   f18[19]=f20[19] -1.4186329320019122 -> -1.4231751264336658
#   f18[25]=f20[25] 1.44668878881085 -> 1.4511688875493898
#   f18[31]=-f20[31] 0.29862497870255267 -> 0.3120654694752091
#   f18[42]=-f20[42] 0.30276979511406427 -> 0.3137946460512463
#   f18[44]=f20[44] 0.06623673572500002 -> 0.07030033051179625
#   f18[49]=-f20[49] 0.16269987042516934 -> 0.12156292361980071
#   initial.lateral_speed -0.20890826944835506 -> -0.20120179838467697
#   neural.oscillators.8.u0 7.005615040410747 -> 7.07466844591107
#   neural.oscillators.9.u0+neural.oscillators.10.u0 0.22384789155767368 -> 0.262842103315592
#   neural.oscillators.8.beta -0.2813882431399261 -> -0.33760770206695534
#   neural.oscillators.9.beta+neural.oscillators.10.beta 0.4688390379940709 -> 0.42586968459147734
#   neural.oscillators.8.w 0.3919165844249875 -> 0.368156255657123
#   neural.oscillators.9.w+neural.oscillators.10.w 0.8897301232868808 -> 0.9205761560891678
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = -6.07671*(r1y + r2y) - 0.118899*(dr1y + dr2y)
f0 = (- (* -6.076705824685058 (+ r1y r2y)) (* 0.11889898025921015 (+ dr1y dr2y)))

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

# f14 = 2.26362*(ay_r - ay_l)
f14 = (* 2.2636227706886105 (- ay_r ay_l))

# f16 = -1.78146*(r1x + r2x) - 0.721329*(dr1x + dr2x)
f16 = (- (* -1.7814637247444183 (+ r1x r2x)) (* 0.7213294135327247 (+ dr1x dr2x)))

# f18 = s_r*(-0.106028*r1z + (-0.290039)*dr1z + 4.38365*r1x + 0.680977*dr1x + (-1.42318)) + (1 - s_r)*(1.45117*(0.312065*(dgy*cos(r1z) - dgx*sin(r1z)) - 0.313795*ax_l - 0.0703003 - ax_r - 0.121563*dax_r))
f18 = (+ (* s_r (+ (+ (+ (+ (* -0.10602762823267264 r1z) (* -0.29003878738953537 dr1z)) (* 4.383649599366519 r1x)) (* 0.6809765925738166 dr1x)) -1.4231751264336658)) (* (- 1.0 s_r) (* 1.4511688875493898 (- (- (- (- (* 0.3120654694752091 (- (* dgy (cos r1z)) (* dgx (sin r1z)))) (* 0.3137946460512463 ax_l)) 0.07030033051179625) (* 1.0 ax_r)) (* 0.12156292361980071 dax_r)))))

# f20 = s_l*(0.106028*r1z + 0.290039*dr1z + (-4.38365)*r1x + (-0.680977)*dr1x + (-1.42318)) + (1 - s_l)*(1.45117*(-0.312065*(dgy*cos(r1z) - dgx*sin(r1z)) - (-0.313795)*ax_r - 0.0703003 - (-1)*ax_l - (-0.121563)*dax_l))
f20 = (+ (* s_l (+ (+ (+ (+ (* 0.10602762823267264 r1z) (* 0.29003878738953537 dr1z)) (* -4.383649599366519 r1x)) (* -0.6809765925738166 dr1x)) -1.4231751264336658)) (* (- 1.0 s_l) (* 1.4511688875493898 (- (- (- (- (* -0.3120654694752091 (- (* dgy (cos r1z)) (* dgx (sin r1z)))) (* -0.3137946460512463 ax_r)) 0.07030033051179625) (* -1.0 ax_l)) (* -0.12156292361980071 dax_l)))))

# f22 = 2.26362*(ay_l - ay_r)
f22 = (* 2.2636227706886105 (- ay_l ay_r))

[initial]
forward_speed = 1.2
lateral_speed = -0.20120179838467697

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
beta = -0.33760770206695534
tau = 0.0444
tau_prime = 0.533
u0 = 7.07466844591107
w = 0.368156255657123

[[neural.oscillators]]
beta = 0.42586968459147734
tau = 0.0444
tau_prime = 0.533
u0 = 0.262842103315592
w = 0.9205761560891678

[[neural.oscillators]]
beta = 0.42586968459147734
tau = 0.0444
tau_prime = 0.533
u0 = 0.262842103315592
w = 0.9205761560891678

[[neural.oscillators]]
beta = 2.5
tau = 0.0444
tau_prime = 0.533
u0 = 5.5
w = 2.0

[walk]
stop_after_steps = 0
