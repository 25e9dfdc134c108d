# evobiped controller v1
# tuned by `evobiped tune` from configs/reference.ctl of before the implicit damping (commit 776ea92; experiments/implicit-damping-retune/README.md) (structure kept; 23 numbers tuned: Const leaves and tail initial.forward_speed; ties 1:4,2:5,3:6,7:11)
# body planar, seed 1, 80 generations x 20 candidates, sigma 0.1, 20 s walks, 1601 evaluations, 389.2 s wall
# tuning fitness: start 163.683, best 5256.847 (objective: walk fitness + 50 per s survived - 1000 per s and m/s outside [0.8, 1.4] m/s - 1500 per s and s of stride period off 1 s)
# energy penalty 0 per J of positive muscle work
# best walk (20 s): 25.84 m, 40 steps in 20.00 s (time_limit: time limit reached), 1.292 m/s, stride period 1.000 s
# changed numbers (structure file -> tuned):
#   f0[2] -3.1814037352689897 -> -3.4634445009245463
#   f0[7] 0.10576450417858094 -> 0.07527411064310416
#   f2[4]=f8[4] 0.7663470046192187 -> 0.6107265897102097
#   f2[7]=f8[7] 1.1099226974948035 -> 1.3551638484142876
#   f2[11]=f8[11] 0.6722258858662225 -> 0.8551402340751811
#   f2[13]=f8[13] -0.24344068490067325 -> -0.43327758351837253
#   f2[27]=f8[27] 0.6291104770620808 -> 0.6794216677145009
#   f2[30]=f8[30] 1.0691688837834472 -> 0.9922676832198707
#   f2[32]=f8[32] -0.49806618210897236 -> -0.5554905462646238
#   f2[36]=f8[36] 0.008376927470289938 -> 0.08122819807402555
#   f2[45]=f8[45] 1.6046584030657092 -> 1.348386123809036
#   f4[4]=f10[4] -0.8733956215599933 -> -0.7737630872060651
#   f4[10]=f10[10] 5.982469450842159 -> 7.346897513567463
#   f4[17]=f10[17] 0.7270867947180858 -> 0.8275513573058145
#   f4[20]=f10[20] 3.464956598789323 -> 4.201032359557136
#   f4[23]=f10[23] 0.8459215391862472 -> 1.0044726366663101
#   f6[3]=f12[3] 1.1375677715567674 -> 1.304132284970152
#   f6[5]=f12[5] -0.2845495302157996 -> -0.1330567368186715
#   f6[11]=f12[11] -1.4094938012425162 -> -1.2131692345936782
#   f6[16]=f12[16] -0.23333099979974595 -> -0.403451300895576
#   f6[20]=f12[20] 0.5939715506261715 -> 0.6423245994874922
#   f14[1]=f22[1] 1.7948187946287297 -> 2.052256161625864
#   initial.forward_speed 1.8401129799571 -> 2.3285371303195648
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = -3.46344*(r1y + r2y) - 0.0752741*(dr1y + dr2y)
f0 = (- (* -3.4634445009245463 (+ r1y r2y)) (* 0.07527411064310416 (+ dr1y dr2y)))

# f2 = (0.610727 - s_r)*(1.35516*(ay_r + 0.85514 + (-0.433278)*(dgx*cos(r1z) + dgy*sin(r1z)))) + s_r*(0.679422*(r1y - 0.992268) + (-0.555491)*dr1y) + (0.0812282*(ay_r - ay_l) + s_r*s_l*(1.34839*H(ay_r - ay_l)))
f2 = (+ (+ (* (- 0.6107265897102097 s_r) (* 1.3551638484142876 (+ (+ ay_r 0.8551402340751811) (* -0.43327758351837253 (+ (* dgx (cos r1z)) (* dgy (sin r1z))))))) (* s_r (+ (* 0.6794216677145009 (- r1y 0.9922676832198707)) (* -0.5554905462646238 dr1y)))) (+ (* 0.08122819807402555 (- ay_r ay_l)) (* (* s_r s_l) (* 1.348386123809036 (H (- ay_r ay_l))))))

# f4 = s_r*(-0.773763) + s_r*s_l*(7.3469*H(ay_r - ay_l)) + (0.827551 - s_r)*(4.20103*(ay_r + 1.00447))
f4 = (+ (+ (* s_r -0.7737630872060651) (* (* s_r s_l) (* 7.346897513567463 (H (- ay_r ay_l))))) (* (- 0.8275513573058145 s_r) (* 4.201032359557136 (+ ay_r 1.0044726366663101))))

# f6 = (1.30413 - s_r)*(-0.133057) + s_r*(-1.21317*(ay_r + r8y) + (-0.403451)*(day_r + dr8y) + 0.642325)
f6 = (+ (* (- 1.304132284970152 s_r) -0.1330567368186715) (* s_r (+ (+ (* -1.2131692345936782 (+ ay_r r8y)) (* -0.403451300895576 (+ day_r dr8y))) 0.6423245994874922)))

# f8 = (0.610727 - s_l)*(1.35516*(ay_l + 0.85514 + (-0.433278)*(dgx*cos(r1z) + dgy*sin(r1z)))) + s_l*(0.679422*(r1y - 0.992268) + (-0.555491)*dr1y) + (0.0812282*(ay_l - ay_r) + s_l*s_r*(1.34839*H(ay_l - ay_r)))
f8 = (+ (+ (* (- 0.6107265897102097 s_l) (* 1.3551638484142876 (+ (+ ay_l 0.8551402340751811) (* -0.43327758351837253 (+ (* dgx (cos r1z)) (* dgy (sin r1z))))))) (* s_l (+ (* 0.6794216677145009 (- r1y 0.9922676832198707)) (* -0.5554905462646238 dr1y)))) (+ (* 0.08122819807402555 (- ay_l ay_r)) (* (* s_l s_r) (* 1.348386123809036 (H (- ay_l ay_r))))))

# f10 = s_l*(-0.773763) + s_l*s_r*(7.3469*H(ay_l - ay_r)) + (0.827551 - s_l)*(4.20103*(ay_l + 1.00447))
f10 = (+ (+ (* s_l -0.7737630872060651) (* (* s_l s_r) (* 7.346897513567463 (H (- ay_l ay_r))))) (* (- 0.8275513573058145 s_l) (* 4.201032359557136 (+ ay_l 1.0044726366663101))))

# f12 = (1.30413 - s_l)*(-0.133057) + s_l*(-1.21317*(ay_l + r12y) + (-0.403451)*(day_l + dr12y) + 0.642325)
f12 = (+ (* (- 1.304132284970152 s_l) -0.1330567368186715) (* s_l (+ (+ (* -1.2131692345936782 (+ ay_l r12y)) (* -0.403451300895576 (+ day_l dr12y))) 0.6423245994874922)))

# f14 = 2.05226*(ay_r - ay_l)
f14 = (* 2.052256161625864 (- ay_r ay_l))

# f16 = -2*(r1x + r2x) - 0.3*(dr1x + dr2x)
f16 = (- (* -2.0 (+ r1x r2x)) (* 0.3 (+ dr1x dr2x)))

# f18 = s_r*(3*r1x + 0.3*dr1x + (-1.5)) + (1 - s_r)*(3*(0.3*(dgy*cos(r1z) - dgx*sin(r1z)) - 0.5*ax_l - 0.05 - ax_r - 0.3*dax_r))
f18 = (+ (* s_r (+ (+ (+ (+ (* 0.0 r1z) (* 0.0 dr1z)) (* 3.0 r1x)) (* 0.3 dr1x)) -1.5)) (* (- 1.0 s_r) (* 3.0 (- (- (- (- (* 0.3 (- (* dgy (cos r1z)) (* dgx (sin r1z)))) (* 0.5 ax_l)) 0.05) (* 1.0 ax_r)) (* 0.3 dax_r)))))

# f20 = s_l*(-3*r1x + (-0.3)*dr1x + (-1.5)) + (1 - s_l)*(3*(-0.3*(dgy*cos(r1z) - dgx*sin(r1z)) - (-0.5)*ax_r - 0.05 - (-1)*ax_l - (-0.3)*dax_l))
f20 = (+ (* s_l (+ (+ (+ (+ (* -0.0 r1z) (* -0.0 dr1z)) (* -3.0 r1x)) (* -0.3 dr1x)) -1.5)) (* (- 1.0 s_l) (* 3.0 (- (- (- (- (* -0.3 (- (* dgy (cos r1z)) (* dgx (sin r1z)))) (* -0.5 ax_r)) 0.05) (* -1.0 ax_l)) (* -0.3 dax_l)))))

# f22 = 2.05226*(ay_l - ay_r)
f22 = (* 2.052256161625864 (- ay_l ay_r))

[initial]
forward_speed = 2.3285371303195648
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
