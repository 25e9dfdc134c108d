# evobiped controller v1
# tuned by `evobiped tune` from experiments/implicit-damping-retune/p4.ctl (structure kept; 23 numbers tuned: Const leaves and tail initial.forward_speed; ties 1:4,2:5,3:6,7:11)
# body planar, seed 1, 80 generations x 20 candidates, sigma 0.1, 20 s walks, 1601 evaluations, 98.9 s wall
# tuning fitness: start -1060.418, best 5241.083 (objective: walk fitness + 50 per s survived - 1000 per s and m/s outside [0.8, 1.4] m/s - 1500 per s and s of stride period off 1 s)
# energy penalty 0 per J of positive muscle work
# best walk (20 s): 24.50 m, 40 steps in 20.00 s (time_limit: time limit reached), 1.225 m/s, stride period 1.000 s
# changed numbers (structure file -> tuned):
#   f0[2] -3.1814037352689897 -> -3.684554343795134
#   f0[7] 0.10576450417858094 -> 0.055872504873534914
#   f2[4]=f8[4] 0.7663470046192187 -> 0.7407683683442114
#   f2[7]=f8[7] 1.1099226974948035 -> 1.393998278018689
#   f2[11]=f8[11] 0.6722258858662225 -> 0.8268642603623872
#   f2[13]=f8[13] -0.24344068490067325 -> -0.4662578369593704
#   f2[27]=f8[27] 0.6291104770620808 -> 0.8264843651928518
#   f2[30]=f8[30] 1.0691688837834472 -> 1.615155880220289
#   f2[32]=f8[32] -0.49806618210897236 -> -0.4364282557252701
#   f2[36]=f8[36] 0.008376927470289938 -> 0.08571376996626108
#   f2[45]=f8[45] 1.6046584030657092 -> 2.303952925850556
#   f4[4]=f10[4] -0.8733956215599933 -> -0.9230094640061948
#   f4[10]=f10[10] 5.982469450842159 -> 5.338383624992372
#   f4[17]=f10[17] 0.7270867947180858 -> 0.553462111695439
#   f4[20]=f10[20] 3.464956598789323 -> 2.5976662116461786
#   f4[23]=f10[23] 0.8459215391862472 -> 1.2270082033478014
#   f6[3]=f12[3] 1.1375677715567674 -> 0.4553684478498785
#   f6[5]=f12[5] -0.2845495302157996 -> -0.08398897498107
#   f6[11]=f12[11] -1.4094938012425162 -> -1.6472034245367624
#   f6[16]=f12[16] -0.23333099979974595 -> -0.48396282318622363
#   f6[20]=f12[20] 0.5939715506261715 -> 0.6847061402389577
#   f14[1]=f22[1] 1.7948187946287297 -> 1.0349227845332711
#   initial.forward_speed 1.8401129799571 -> 1.0488622978772097
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = -3.68455*(r1y + r2y) - 0.0558725*(dr1y + dr2y)
f0 = (- (* -3.684554343795134 (+ r1y r2y)) (* 0.055872504873534914 (+ dr1y dr2y)))

# f2 = (0.740768 - s_r)*(1.394*(ay_r + 0.826864 + (-0.466258)*(dgx*cos(r1z) + dgy*sin(r1z)))) + s_r*(0.826484*(r1y - 1.61516) + (-0.436428)*dr1y) + (0.0857138*(ay_r - ay_l) + s_r*s_l*(2.30395*H(ay_r - ay_l)))
f2 = (+ (+ (* (- 0.7407683683442114 s_r) (* 1.393998278018689 (+ (+ ay_r 0.8268642603623872) (* -0.4662578369593704 (+ (* dgx (cos r1z)) (* dgy (sin r1z))))))) (* s_r (+ (* 0.8264843651928518 (- r1y 1.615155880220289)) (* -0.4364282557252701 dr1y)))) (+ (* 0.08571376996626108 (- ay_r ay_l)) (* (* s_r s_l) (* 2.303952925850556 (H (- ay_r ay_l))))))

# f4 = s_r*(-0.923009) + s_r*s_l*(5.33838*H(ay_r - ay_l)) + (0.553462 - s_r)*(2.59767*(ay_r + 1.22701))
f4 = (+ (+ (* s_r -0.9230094640061948) (* (* s_r s_l) (* 5.338383624992372 (H (- ay_r ay_l))))) (* (- 0.553462111695439 s_r) (* 2.5976662116461786 (+ ay_r 1.2270082033478014))))

# f6 = (0.455368 - s_r)*(-0.083989) + s_r*(-1.6472*(ay_r + r8y) + (-0.483963)*(day_r + dr8y) + 0.684706)
f6 = (+ (* (- 0.4553684478498785 s_r) -0.08398897498107) (* s_r (+ (+ (* -1.6472034245367624 (+ ay_r r8y)) (* -0.48396282318622363 (+ day_r dr8y))) 0.6847061402389577)))

# f8 = (0.740768 - s_l)*(1.394*(ay_l + 0.826864 + (-0.466258)*(dgx*cos(r1z) + dgy*sin(r1z)))) + s_l*(0.826484*(r1y - 1.61516) + (-0.436428)*dr1y) + (0.0857138*(ay_l - ay_r) + s_l*s_r*(2.30395*H(ay_l - ay_r)))
f8 = (+ (+ (* (- 0.7407683683442114 s_l) (* 1.393998278018689 (+ (+ ay_l 0.8268642603623872) (* -0.4662578369593704 (+ (* dgx (cos r1z)) (* dgy (sin r1z))))))) (* s_l (+ (* 0.8264843651928518 (- r1y 1.615155880220289)) (* -0.4364282557252701 dr1y)))) (+ (* 0.08571376996626108 (- ay_l ay_r)) (* (* s_l s_r) (* 2.303952925850556 (H (- ay_l ay_r))))))

# f10 = s_l*(-0.923009) + s_l*s_r*(5.33838*H(ay_l - ay_r)) + (0.553462 - s_l)*(2.59767*(ay_l + 1.22701))
f10 = (+ (+ (* s_l -0.9230094640061948) (* (* s_l s_r) (* 5.338383624992372 (H (- ay_l ay_r))))) (* (- 0.553462111695439 s_l) (* 2.5976662116461786 (+ ay_l 1.2270082033478014))))

# f12 = (0.455368 - s_l)*(-0.083989) + s_l*(-1.6472*(ay_l + r12y) + (-0.483963)*(day_l + dr12y) + 0.684706)
f12 = (+ (* (- 0.4553684478498785 s_l) -0.08398897498107) (* s_l (+ (+ (* -1.6472034245367624 (+ ay_l r12y)) (* -0.48396282318622363 (+ day_l dr12y))) 0.6847061402389577)))

# f14 = 1.03492*(ay_r - ay_l)
f14 = (* 1.0349227845332711 (- ay_r ay_l))

# f16 = -2*(r1x + r2x) - 0.3*(dr1x + dr2x)
f16 = (- (* -2.0 (+ r1x r2x)) (* 0.3 (+ dr1x dr2x)))

# f18 = s_r*(3*r1x + 0.3*dr1x + (-1.5)) + (1 - s_r)*(3*(0.3*(dgy*cos(r1z) - dgx*sin(r1z)) - 0.5*ax_l - 0.05 - ax_r - 0.3*dax_r))
f18 = (+ (* s_r (+ (+ (+ (+ (* 0.0 r1z) (* 0.0 dr1z)) (* 3.0 r1x)) (* 0.3 dr1x)) -1.5)) (* (- 1.0 s_r) (* 3.0 (- (- (- (- (* 0.3 (- (* dgy (cos r1z)) (* dgx (sin r1z)))) (* 0.5 ax_l)) 0.05) (* 1.0 ax_r)) (* 0.3 dax_r)))))

# f20 = s_l*(-3*r1x + (-0.3)*dr1x + (-1.5)) + (1 - s_l)*(3*(-0.3*(dgy*cos(r1z) - dgx*sin(r1z)) - (-0.5)*ax_r - 0.05 - (-1)*ax_l - (-0.3)*dax_l))
f20 = (+ (* s_l (+ (+ (+ (+ (* -0.0 r1z) (* -0.0 dr1z)) (* -3.0 r1x)) (* -0.3 dr1x)) -1.5)) (* (- 1.0 s_l) (* 3.0 (- (- (- (- (* -0.3 (- (* dgy (cos r1z)) (* dgx (sin r1z)))) (* -0.5 ax_r)) 0.05) (* -1.0 ax_l)) (* -0.3 dax_l)))))

# f22 = 1.03492*(ay_l - ay_r)
f22 = (* 1.0349227845332711 (- ay_l ay_r))

[initial]
forward_speed = 1.0488622978772097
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
