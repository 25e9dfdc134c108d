# evobiped controller v1
# tuned by `evobiped tune` from configs/reference-tuning/planar1.ctl (structure kept; 23 numbers tuned: Const leaves and tail initial.forward_speed; ties 1:4,2:5,3:6,7:11)
# body planar, seed 1, 50 generations x 20 candidates, sigma 0.15, 15 s walks, 1001 evaluations, 25.8 s wall
# tuning fitness: start 2381.790, best 3713.631 (objective: walk fitness + 50 per s survived - 200 per s and m/s outside [0.8, 1.4] m/s - 1500 per s and s of stride period off 1 s)
# energy penalty 0 per J of positive muscle work
# best walk (15 s): 20.87 m, 30 steps in 15.00 s (time_limit: time limit reached), 1.391 m/s, stride period 0.989 s
# changed numbers (structure file -> tuned):
#   f0[2] -3.8250185654900815 -> -3.596855957097424
#   f0[7] 0.06189534228999177 -> 0.08171145768865834
#   f2[4]=f8[4] 1.0201468154711577 -> 0.776817214131796
#   f2[7]=f8[7] 1.3924580145002208 -> 1.4175001607156776
#   f2[11]=f8[11] 0.7254819171233786 -> 0.6908332246183364
#   f2[13]=f8[13] -0.30201989694899656 -> -0.29420976750270345
#   f2[27]=f8[27] 0.7125553159169997 -> 0.8172470619107588
#   f2[30]=f8[30] 0.7953939575959326 -> 1.1691691178929324
#   f2[32]=f8[32] -0.26770080297134907 -> -0.440759936944964
#   f2[36]=f8[36] -0.0064946258679163815 -> 0.058546290711658025
#   f2[45]=f8[45] 1.5733163774046903 -> 2.053770082062663
#   f4[4]=f10[4] -1.2750543683789552 -> -1.1764418847109037
#   f4[10]=f10[10] 4.248470714389746 -> 4.814213867116682
#   f4[17]=f10[17] 0.8480913809006532 -> 1.0402751233371572
#   f4[20]=f10[20] 2.97892794927481 -> 3.4214879643048044
#   f4[23]=f10[23] 0.7500173580737236 -> 0.7068578187694545
#   f6[3]=f12[3] 0.8729256862061849 -> 0.948672603964244
#   f6[5]=f12[5] -0.26383819486145654 -> -0.3012522765868354
#   f6[11]=f12[11] -1.0833008396941084 -> -1.0529534141336796
#   f6[16]=f12[16] -0.37197262860885827 -> -0.3278031477310143
#   f6[20]=f12[20] 0.6431699290686108 -> 0.6315286923380001
#   f14[1]=f22[1] 2.0943900662570556 -> 1.8986756650837702
#   initial.forward_speed 1.7340515902598765 -> 1.6469542714484329
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = -3.59686*(r1y + r2y) - 0.0817115*(dr1y + dr2y)
f0 = (- (* -3.596855957097424 (+ r1y r2y)) (* 0.08171145768865834 (+ dr1y dr2y)))

# f2 = (0.776817 - s_r)*(1.4175*(ay_r + 0.690833 + (-0.29421)*(dgx*cos(r1z) + dgy*sin(r1z)))) + s_r*(0.817247*(r1y - 1.16917) + (-0.44076)*dr1y) + (0.0585463*(ay_r - ay_l) + s_r*s_l*(2.05377*H(ay_r - ay_l)))
f2 = (+ (+ (* (- 0.776817214131796 s_r) (* 1.4175001607156776 (+ (+ ay_r 0.6908332246183364) (* -0.29420976750270345 (+ (* dgx (cos r1z)) (* dgy (sin r1z))))))) (* s_r (+ (* 0.8172470619107588 (- r1y 1.1691691178929324)) (* -0.440759936944964 dr1y)))) (+ (* 0.058546290711658025 (- ay_r ay_l)) (* (* s_r s_l) (* 2.053770082062663 (H (- ay_r ay_l))))))

# f4 = s_r*(-1.17644) + s_r*s_l*(4.81421*H(ay_r - ay_l)) + (1.04028 - s_r)*(3.42149*(ay_r + 0.706858))
f4 = (+ (+ (* s_r -1.1764418847109037) (* (* s_r s_l) (* 4.814213867116682 (H (- ay_r ay_l))))) (* (- 1.0402751233371572 s_r) (* 3.4214879643048044 (+ ay_r 0.7068578187694545))))

# f6 = (0.948673 - s_r)*(-0.301252) + s_r*(-1.05295*(ay_r + r8y) + (-0.327803)*(day_r + dr8y) + 0.631529)
f6 = (+ (* (- 0.948672603964244 s_r) -0.3012522765868354) (* s_r (+ (+ (* -1.0529534141336796 (+ ay_r r8y)) (* -0.3278031477310143 (+ day_r dr8y))) 0.6315286923380001)))

# f8 = (0.776817 - s_l)*(1.4175*(ay_l + 0.690833 + (-0.29421)*(dgx*cos(r1z) + dgy*sin(r1z)))) + s_l*(0.817247*(r1y - 1.16917) + (-0.44076)*dr1y) + (0.0585463*(ay_l - ay_r) + s_l*s_r*(2.05377*H(ay_l - ay_r)))
f8 = (+ (+ (* (- 0.776817214131796 s_l) (* 1.4175001607156776 (+ (+ ay_l 0.6908332246183364) (* -0.29420976750270345 (+ (* dgx (cos r1z)) (* dgy (sin r1z))))))) (* s_l (+ (* 0.8172470619107588 (- r1y 1.1691691178929324)) (* -0.440759936944964 dr1y)))) (+ (* 0.058546290711658025 (- ay_l ay_r)) (* (* s_l s_r) (* 2.053770082062663 (H (- ay_l ay_r))))))

# f10 = s_l*(-1.17644) + s_l*s_r*(4.81421*H(ay_l - ay_r)) + (1.04028 - s_l)*(3.42149*(ay_l + 0.706858))
f10 = (+ (+ (* s_l -1.1764418847109037) (* (* s_l s_r) (* 4.814213867116682 (H (- ay_l ay_r))))) (* (- 1.0402751233371572 s_l) (* 3.4214879643048044 (+ ay_l 0.7068578187694545))))

# f12 = (0.948673 - s_l)*(-0.301252) + s_l*(-1.05295*(ay_l + r12y) + (-0.327803)*(day_l + dr12y) + 0.631529)
f12 = (+ (* (- 0.948672603964244 s_l) -0.3012522765868354) (* s_l (+ (+ (* -1.0529534141336796 (+ ay_l r12y)) (* -0.3278031477310143 (+ day_l dr12y))) 0.6315286923380001)))

# f14 = 1.89868*(ay_r - ay_l)
f14 = (* 1.8986756650837702 (- ay_r ay_l))

# f16 = -2*(r1x + r2x) - 0.3*(dr1x + dr2x)
f16 = (- (* -2.0 (+ r1x r2x)) (* 0.3 (+ dr1x dr2x)))

# f18 = s_r*(3*r1x + 0.3*dr1x + (-1.5)) + (1 - s_r)*(3*(0.3*(dgy*cos(r1z) - dgx*sin(r1z)) - 0.5*ax_l - 0.05 - ax_r - 0.3*dax_r))
f18 = (+ (* s_r (+ (+ (+ (+ (* 0.0 r1z) (* 0.0 dr1z)) (* 3.0 r1x)) (* 0.3 dr1x)) -1.5)) (* (- 1.0 s_r) (* 3.0 (- (- (- (- (* 0.3 (- (* dgy (cos r1z)) (* dgx (sin r1z)))) (* 0.5 ax_l)) 0.05) (* 1.0 ax_r)) (* 0.3 dax_r)))))

# f20 = s_l*(-3*r1x + (-0.3)*dr1x + (-1.5)) + (1 - s_l)*(3*(-0.3*(dgy*cos(r1z) - dgx*sin(r1z)) - (-0.5)*ax_r - 0.05 - (-1)*ax_l - (-0.3)*dax_l))
f20 = (+ (* s_l (+ (+ (+ (+ (* -0.0 r1z) (* -0.0 dr1z)) (* -3.0 r1x)) (* -0.3 dr1x)) -1.5)) (* (- 1.0 s_l) (* 3.0 (- (- (- (- (* -0.3 (- (* dgy (cos r1z)) (* dgx (sin r1z)))) (* -0.5 ax_r)) 0.05) (* -1.0 ax_l)) (* -0.3 dax_l)))))

# f22 = 1.89868*(ay_l - ay_r)
f22 = (* 1.8986756650837702 (- ay_l ay_r))

[initial]
forward_speed = 1.6469542714484329
lateral_speed = -0.2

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
beta = 0.3
tau = 0.0444
tau_prime = 0.533
u0 = 2.0
w = 0.5

[[neural.oscillators]]
beta = 0.3
tau = 0.0444
tau_prime = 0.533
u0 = 2.0
w = 0.5

[[neural.oscillators]]
beta = 0.3
tau = 0.0444
tau_prime = 0.533
u0 = 2.0
w = 0.5

[[neural.oscillators]]
beta = 2.5
tau = 0.0444
tau_prime = 0.533
u0 = 5.5
w = 2.0

[walk]
stop_after_steps = 0
