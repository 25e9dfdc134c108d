# evobiped controller v1
# tuned by `evobiped tune` from configs/reference-structure.ctl (structure kept; 23 numbers tuned: Const leaves and tail initial.forward_speed; ties 1:4,2:5,3:6,7:11)
# body planar, seed 3, 120 generations x 20 candidates, sigma 0.3, 8 s walks, 2401 evaluations, 12.2 s wall
# tuning fitness: start -77.364, best 1629.478 (objective: walk fitness + 50 per s survived - 200 per s and m/s outside [0.8, 1.4] m/s - 1500 per s and s of stride period off 1 s)
# energy penalty 0 per J of positive muscle work
# best walk (8 s): 8.71 m, 17 steps in 8.00 s (time_limit: time limit reached), 1.088 m/s, stride period 0.954 s
# changed numbers (structure file -> tuned):
#   f0[2] -2 -> -3.8250185654900815
#   f0[7] 0.3 -> 0.06189534228999177
#   f2[4]=f8[4] 1 -> 1.0201468154711577
#   f2[7]=f8[7] 2 -> 1.3924580145002208
#   f2[11]=f8[11] 0.3 -> 0.7254819171233786
#   f2[13]=f8[13] 0.1 -> -0.30201989694899656
#   f2[27]=f8[27] -3 -> 0.7125553159169997
#   f2[30]=f8[30] 0.05 -> 0.7953939575959326
#   f2[32]=f8[32] -0.5 -> -0.26770080297134907
#   f2[36]=f8[36] 1 -> -0.0064946258679163815
#   f2[45]=f8[45] 1 -> 1.5733163774046903
#   f4[4]=f10[4] -1.5 -> -1.2750543683789552
#   f4[10]=f10[10] 2 -> 4.248470714389746
#   f4[17]=f10[17] 1 -> 0.8480913809006532
#   f4[20]=f10[20] 3 -> 2.97892794927481
#   f4[23]=f10[23] 0.1 -> 0.7500173580737236
#   f6[3]=f12[3] 1 -> 0.8729256862061849
#   f6[5]=f12[5] 1.5 -> -0.26383819486145654
#   f6[11]=f12[11] -2 -> -1.0833008396941084
#   f6[16]=f12[16] -0.2 -> -0.37197262860885827
#   f6[20]=f12[20] -0.5 -> 0.6431699290686108
#   f14[1]=f22[1] 1 -> 2.0943900662570556
#   initial.forward_speed 0.8 -> 1.7340515902598765
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = -3.82502*(r1y + r2y) - 0.0618953*(dr1y + dr2y)
f0 = (- (* -3.8250185654900815 (+ r1y r2y)) (* 0.06189534228999177 (+ dr1y dr2y)))

# f2 = (1.02015 - s_r)*(1.39246*(ay_r + 0.725482 + (-0.30202)*(dgx*cos(r1z) + dgy*sin(r1z)))) + s_r*(0.712555*(r1y - 0.795394) + (-0.267701)*dr1y) + (-0.00649463*(ay_r - ay_l) + s_r*s_l*(1.57332*H(ay_r - ay_l)))
f2 = (+ (+ (* (- 1.0201468154711577 s_r) (* 1.3924580145002208 (+ (+ ay_r 0.7254819171233786) (* -0.30201989694899656 (+ (* dgx (cos r1z)) (* dgy (sin r1z))))))) (* s_r (+ (* 0.7125553159169997 (- r1y 0.7953939575959326)) (* -0.26770080297134907 dr1y)))) (+ (* -0.0064946258679163815 (- ay_r ay_l)) (* (* s_r s_l) (* 1.5733163774046903 (H (- ay_r ay_l))))))

# f4 = s_r*(-1.27505) + s_r*s_l*(4.24847*H(ay_r - ay_l)) + (0.848091 - s_r)*(2.97893*(ay_r + 0.750017))
f4 = (+ (+ (* s_r -1.2750543683789552) (* (* s_r s_l) (* 4.248470714389746 (H (- ay_r ay_l))))) (* (- 0.8480913809006532 s_r) (* 2.97892794927481 (+ ay_r 0.7500173580737236))))

# f6 = (0.872926 - s_r)*(-0.263838) + s_r*(-1.0833*(ay_r + r8y) + (-0.371973)*(day_r + dr8y) + 0.64317)
f6 = (+ (* (- 0.8729256862061849 s_r) -0.26383819486145654) (* s_r (+ (+ (* -1.0833008396941084 (+ ay_r r8y)) (* -0.37197262860885827 (+ day_r dr8y))) 0.6431699290686108)))

# f8 = (1.02015 - s_l)*(1.39246*(ay_l + 0.725482 + (-0.30202)*(dgx*cos(r1z) + dgy*sin(r1z)))) + s_l*(0.712555*(r1y - 0.795394) + (-0.267701)*dr1y) + (-0.00649463*(ay_l - ay_r) + s_l*s_r*(1.57332*H(ay_l - ay_r)))
f8 = (+ (+ (* (- 1.0201468154711577 s_l) (* 1.3924580145002208 (+ (+ ay_l 0.7254819171233786) (* -0.30201989694899656 (+ (* dgx (cos r1z)) (* dgy (sin r1z))))))) (* s_l (+ (* 0.7125553159169997 (- r1y 0.7953939575959326)) (* -0.26770080297134907 dr1y)))) (+ (* -0.0064946258679163815 (- ay_l ay_r)) (* (* s_l s_r) (* 1.5733163774046903 (H (- ay_l ay_r))))))

# f10 = s_l*(-1.27505) + s_l*s_r*(4.24847*H(ay_l - ay_r)) + (0.848091 - s_l)*(2.97893*(ay_l + 0.750017))
f10 = (+ (+ (* s_l -1.2750543683789552) (* (* s_l s_r) (* 4.248470714389746 (H (- ay_l ay_r))))) (* (- 0.8480913809006532 s_l) (* 2.97892794927481 (+ ay_l 0.7500173580737236))))

# f12 = (0.872926 - s_l)*(-0.263838) + s_l*(-1.0833*(ay_l + r12y) + (-0.371973)*(day_l + dr12y) + 0.64317)
f12 = (+ (* (- 0.8729256862061849 s_l) -0.26383819486145654) (* s_l (+ (+ (* -1.0833008396941084 (+ ay_l r12y)) (* -0.37197262860885827 (+ day_l dr12y))) 0.6431699290686108)))

# f14 = 2.09439*(ay_r - ay_l)
f14 = (* 2.0943900662570556 (- ay_r ay_l))

# f16 = -2*(r1x + r2x) - 0.3*(dr1x + dr2x)
f16 = (- (* -2.0 (+ r1x r2x)) (* 0.3 (+ dr1x dr2x)))

# f18 = s_r*(3*r1x + 0.3*dr1x + (-1.5)) + (1 - s_r)*(3*(0.3*(dgy*cos(r1z) - dgx*sin(r1z)) - 0.5*ax_l - 0.05 - ax_r - 0.3*dax_r))
f18 = (+ (* s_r (+ (+ (+ (+ (* 0.0 r1z) (* 0.0 dr1z)) (* 3.0 r1x)) (* 0.3 dr1x)) -1.5)) (* (- 1.0 s_r) (* 3.0 (- (- (- (- (* 0.3 (- (* dgy (cos r1z)) (* dgx (sin r1z)))) (* 0.5 ax_l)) 0.05) (* 1.0 ax_r)) (* 0.3 dax_r)))))

# f20 = s_l*(-3*r1x + (-0.3)*dr1x + (-1.5)) + (1 - s_l)*(3*(-0.3*(dgy*cos(r1z) - dgx*sin(r1z)) - (-0.5)*ax_r - 0.05 - (-1)*ax_l - (-0.3)*dax_l))
f20 = (+ (* s_l (+ (+ (+ (+ (* -0.0 r1z) (* -0.0 dr1z)) (* -3.0 r1x)) (* -0.3 dr1x)) -1.5)) (* (- 1.0 s_l) (* 3.0 (- (- (- (- (* -0.3 (- (* dgy (cos r1z)) (* dgx (sin r1z)))) (* -0.5 ax_r)) 0.05) (* -1.0 ax_l)) (* -0.3 dax_l)))))

# f22 = 2.09439*(ay_l - ay_r)
f22 = (* 2.0943900662570556 (- ay_l ay_r))

[initial]
forward_speed = 1.7340515902598765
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
