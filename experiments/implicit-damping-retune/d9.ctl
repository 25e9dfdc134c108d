# evobiped controller v1
# tuned by `evobiped tune` from d8-s6.ctl (structure kept; 22 numbers tuned: Const leaves and tail initial.lateral_speed, neural.oscillators.8.u0, neural.oscillators.9.u0+neural.oscillators.10.u0, neural.oscillators.8.beta, neural.oscillators.9.beta+neural.oscillators.10.beta, neural.oscillators.8.w, neural.oscillators.9.w+neural.oscillators.10.w; ties 1:4,2:5,3:6,7:11,9:10)
# body 3d, seed 7, 150 generations x 32 candidates, sigma 0.1, 12 s walks, 4801 evaluations, 393.7 s wall
# tuning fitness: start 1620.415, best 2036.604 (objective: walk fitness + 100 per s survived - 200 per s and m/s outside [0.8, 1.4] m/s - 1500 per s and s of stride period off 1 s)
# energy penalty 0 per J of positive muscle work
# best walk (12 s): 8.94 m, 14 steps in 7.67 s (fell: pelvis at 0.650 m, below 0.65 m), 1.166 m/s, stride period 1.019 s
# constants kept (not tuned): [1.0]
# changed numbers (structure file -> tuned):
#   f0[2] -5.5017050282401225 -> -6.670332608512714
#   f0[7] 0.1113695346809557 -> 0.12449427815202335
#   f14[1]=f22[1] 2.596106746810764 -> 2.060505814804219
#   f16[2] -1.3844405134136837 -> -1.822078751787215
#   f16[7] 0.43961333008983244 -> 0.6734392146484234
#   f18[8]=-f20[8] -0.23372908648352736 -> -0.09880067359014219
#   f18[11]=-f20[11] 0.023509070780011604 -> -0.21176012281806092
#   f18[14]=-f20[14] 3.8680415752623736 -> 3.8658334048301675
#   f18[17]=-f20[17] 0.47031994682017964 -> 0.6886911876036895
#   f18[19]=f20[19] -0.4146982840999398 -> -1.0663497297607276
#   f18[25]=f20[25] 1.0348532364186833 -> 1.2907880848507765
#   f18[31]=-f20[31] 0.25542095095341666 -> 0.24295128924170684
#   f18[42]=-f20[42] 0.5225115280816208 -> 0.23820512394404997
#   f18[44]=f20[44] 0.030024745789161127 -> 0.029672532973494987
#   f18[49]=-f20[49] 0.2518704454009671 -> 0.13058675684860854
#   initial.lateral_speed -0.012824271366313013 -> -0.19316730115397301
#   neural.oscillators.8.u0 5.324764055202091 -> 6.874216647744016
#   neural.oscillators.9.u0+neural.oscillators.10.u0 0.6292756911759763 -> 0.23545273274006867
#   neural.oscillators.8.beta -0.36503912926570736 -> -0.3336688784114901
#   neural.oscillators.9.beta+neural.oscillators.10.beta 0.426705013371662 -> 0.41560267134794177
#   neural.oscillators.8.w 0.35881071615232496 -> 0.38200794345998795
#   neural.oscillators.9.w+neural.oscillators.10.w 0.8254894200207792 -> 1.0071795857454633
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = -6.67033*(r1y + r2y) - 0.124494*(dr1y + dr2y)
f0 = (- (* -6.670332608512714 (+ r1y r2y)) (* 0.12449427815202335 (+ dr1y dr2y)))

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

# f14 = 2.06051*(ay_r - ay_l)
f14 = (* 2.060505814804219 (- ay_r ay_l))

# f16 = -1.82208*(r1x + r2x) - 0.673439*(dr1x + dr2x)
f16 = (- (* -1.822078751787215 (+ r1x r2x)) (* 0.6734392146484234 (+ dr1x dr2x)))

# f18 = s_r*(-0.0988007*r1z + (-0.21176)*dr1z + 3.86583*r1x + 0.688691*dr1x + (-1.06635)) + (1 - s_r)*(1.29079*(0.242951*(dgy*cos(r1z) - dgx*sin(r1z)) - 0.238205*ax_l - 0.0296725 - ax_r - 0.130587*dax_r))
f18 = (+ (* s_r (+ (+ (+ (+ (* -0.09880067359014219 r1z) (* -0.21176012281806092 dr1z)) (* 3.8658334048301675 r1x)) (* 0.6886911876036895 dr1x)) -1.0663497297607276)) (* (- 1.0 s_r) (* 1.2907880848507765 (- (- (- (- (* 0.24295128924170684 (- (* dgy (cos r1z)) (* dgx (sin r1z)))) (* 0.23820512394404997 ax_l)) 0.029672532973494987) (* 1.0 ax_r)) (* 0.13058675684860854 dax_r)))))

# f20 = s_l*(0.0988007*r1z + 0.21176*dr1z + (-3.86583)*r1x + (-0.688691)*dr1x + (-1.06635)) + (1 - s_l)*(1.29079*(-0.242951*(dgy*cos(r1z) - dgx*sin(r1z)) - (-0.238205)*ax_r - 0.0296725 - (-1)*ax_l - (-0.130587)*dax_l))
f20 = (+ (* s_l (+ (+ (+ (+ (* 0.09880067359014219 r1z) (* 0.21176012281806092 dr1z)) (* -3.8658334048301675 r1x)) (* -0.6886911876036895 dr1x)) -1.0663497297607276)) (* (- 1.0 s_l) (* 1.2907880848507765 (- (- (- (- (* -0.24295128924170684 (- (* dgy (cos r1z)) (* dgx (sin r1z)))) (* -0.23820512394404997 ax_r)) 0.029672532973494987) (* -1.0 ax_l)) (* -0.13058675684860854 dax_l)))))

# f22 = 2.06051*(ay_l - ay_r)
f22 = (* 2.060505814804219 (- ay_l ay_r))

[initial]
forward_speed = 1.2
lateral_speed = -0.19316730115397301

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
beta = -0.3336688784114901
tau = 0.0444
tau_prime = 0.533
u0 = 6.874216647744016
w = 0.38200794345998795

[[neural.oscillators]]
beta = 0.41560267134794177
tau = 0.0444
tau_prime = 0.533
u0 = 0.23545273274006867
w = 1.0071795857454633

[[neural.oscillators]]
beta = 0.41560267134794177
tau = 0.0444
tau_prime = 0.533
u0 = 0.23545273274006867
w = 1.0071795857454633

[[neural.oscillators]]
beta = 2.5
tau = 0.0444
tau_prime = 0.533
u0 = 5.5
w = 2.0

[walk]
stop_after_steps = 0
