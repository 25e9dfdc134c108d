# evobiped controller v1
# tuned by `evobiped tune` from configs/reference-tuning/planar2.ctl (structure kept; 23 numbers tuned: Const leaves and tail initial.forward_speed; ties 1:4,2:5,3:6,7:11)
# body planar, seed 1, 40 generations x 20 candidates, sigma 0.1, 20 s walks, 801 evaluations, 25.7 s wall
# tuning fitness: start 2934.150, best 5159.571 (objective: walk fitness + 50 per s survived - 1000 per s and m/s outside [0.8, 1.4] m/s - 1500 per s and s of stride period off 1 s)
# energy penalty 0 per J of positive muscle work
# best walk (20 s): 27.09 m, 40 steps in 20.00 s (time_limit: time limit reached), 1.354 m/s, stride period 0.996 s
# changed numbers (structure file -> tuned):
#   f0[2] -3.596855957097424 -> -3.1814037352689897
#   f0[7] 0.08171145768865834 -> 0.10576450417858094
#   f2[4]=f8[4] 0.776817214131796 -> 0.7663470046192187
#   f2[7]=f8[7] 1.4175001607156776 -> 1.1099226974948035
#   f2[11]=f8[11] 0.6908332246183364 -> 0.6722258858662225
#   f2[13]=f8[13] -0.29420976750270345 -> -0.24344068490067325
#   f2[27]=f8[27] 0.8172470619107588 -> 0.6291104770620808
#   f2[30]=f8[30] 1.1691691178929324 -> 1.0691688837834472
#   f2[32]=f8[32] -0.440759936944964 -> -0.49806618210897236
#   f2[36]=f8[36] 0.058546290711658025 -> 0.008376927470289938
#   f2[45]=f8[45] 2.053770082062663 -> 1.6046584030657092
#   f4[4]=f10[4] -1.1764418847109037 -> -0.8733956215599933
#   f4[10]=f10[10] 4.814213867116682 -> 5.982469450842159
#   f4[17]=f10[17] 1.0402751233371572 -> 0.7270867947180858
#   f4[20]=f10[20] 3.4214879643048044 -> 3.464956598789323
#   f4[23]=f10[23] 0.7068578187694545 -> 0.8459215391862472
#   f6[3]=f12[3] 0.948672603964244 -> 1.1375677715567674
#   f6[5]=f12[5] -0.3012522765868354 -> -0.2845495302157996
#   f6[11]=f12[11] -1.0529534141336796 -> -1.4094938012425162
#   f6[16]=f12[16] -0.3278031477310143 -> -0.23333099979974595
#   f6[20]=f12[20] 0.6315286923380001 -> 0.5939715506261715
#   f14[1]=f22[1] 1.8986756650837702 -> 1.7948187946287297
#   initial.forward_speed 1.6469542714484329 -> 1.8401129799571
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = -3.1814*(r1y + r2y) - 0.105765*(dr1y + dr2y)
f0 = (- (* -3.1814037352689897 (+ r1y r2y)) (* 0.10576450417858094 (+ dr1y dr2y)))

# f2 = (0.766347 - s_r)*(1.10992*(ay_r + 0.672226 + (-0.243441)*(dgx*cos(r1z) + dgy*sin(r1z)))) + s_r*(0.62911*(r1y - 1.06917) + (-0.498066)*dr1y) + (0.00837693*(ay_r - ay_l) + s_r*s_l*(1.60466*H(ay_r - ay_l)))
f2 = (+ (+ (* (- 0.7663470046192187 s_r) (* 1.1099226974948035 (+ (+ ay_r 0.6722258858662225) (* -0.24344068490067325 (+ (* dgx (cos r1z)) (* dgy (sin r1z))))))) (* s_r (+ (* 0.6291104770620808 (- r1y 1.0691688837834472)) (* -0.49806618210897236 dr1y)))) (+ (* 0.008376927470289938 (- ay_r ay_l)) (* (* s_r s_l) (* 1.6046584030657092 (H (- ay_r ay_l))))))

# f4 = s_r*(-0.873396) + s_r*s_l*(5.98247*H(ay_r - ay_l)) + (0.727087 - s_r)*(3.46496*(ay_r + 0.845922))
f4 = (+ (+ (* s_r -0.8733956215599933) (* (* s_r s_l) (* 5.982469450842159 (H (- ay_r ay_l))))) (* (- 0.7270867947180858 s_r) (* 3.464956598789323 (+ ay_r 0.8459215391862472))))

# f6 = (1.13757 - s_r)*(-0.28455) + s_r*(-1.40949*(ay_r + r8y) + (-0.233331)*(day_r + dr8y) + 0.593972)
f6 = (+ (* (- 1.1375677715567674 s_r) -0.2845495302157996) (* s_r (+ (+ (* -1.4094938012425162 (+ ay_r r8y)) (* -0.23333099979974595 (+ day_r dr8y))) 0.5939715506261715)))

# f8 = (0.766347 - s_l)*(1.10992*(ay_l + 0.672226 + (-0.243441)*(dgx*cos(r1z) + dgy*sin(r1z)))) + s_l*(0.62911*(r1y - 1.06917) + (-0.498066)*dr1y) + (0.00837693*(ay_l - ay_r) + s_l*s_r*(1.60466*H(ay_l - ay_r)))
f8 = (+ (+ (* (- 0.7663470046192187 s_l) (* 1.1099226974948035 (+ (+ ay_l 0.6722258858662225) (* -0.24344068490067325 (+ (* dgx (cos r1z)) (* dgy (sin r1z))))))) (* s_l (+ (* 0.6291104770620808 (- r1y 1.0691688837834472)) (* -0.49806618210897236 dr1y)))) (+ (* 0.008376927470289938 (- ay_l ay_r)) (* (* s_l s_r) (* 1.6046584030657092 (H (- ay_l ay_r))))))

# f10 = s_l*(-0.873396) + s_l*s_r*(5.98247*H(ay_l - ay_r)) + (0.727087 - s_l)*(3.46496*(ay_l + 0.845922))
f10 = (+ (+ (* s_l -0.8733956215599933) (* (* s_l s_r) (* 5.982469450842159 (H (- ay_l ay_r))))) (* (- 0.7270867947180858 s_l) (* 3.464956598789323 (+ ay_l 0.8459215391862472))))

# f12 = (1.13757 - s_l)*(-0.28455) + s_l*(-1.40949*(ay_l + r12y) + (-0.233331)*(day_l + dr12y) + 0.593972)
f12 = (+ (* (- 1.1375677715567674 s_l) -0.2845495302157996) (* s_l (+ (+ (* -1.4094938012425162 (+ ay_l r12y)) (* -0.23333099979974595 (+ day_l dr12y))) 0.5939715506261715)))

# f14 = 1.79482*(ay_r - ay_l)
f14 = (* 1.7948187946287297 (- ay_r ay_l))

# f16 = -2*(r1x + r2x) - 0.3*(dr1x + dr2x)
f16 = (- (* -2.0 (+ r1x r2x)) (* 0.3 (+ dr1x dr2x)))

# f18 = s_r*(3*r1x + 0.3*dr1x + (-1.5)) + (1 - s_r)*(3*(0.3*(dgy*cos(r1z) - dgx*sin(r1z)) - 0.5*ax_l - 0.05 - ax_r - 0.3*dax_r))
f18 = (+ (* s_r (+ (+ (+ (+ (* 0.0 r1z) (* 0.0 dr1z)) (* 3.0 r1x)) (* 0.3 dr1x)) -1.5)) (* (- 1.0 s_r) (* 3.0 (- (- (- (- (* 0.3 (- (* dgy (cos r1z)) (* dgx (sin r1z)))) (* 0.5 ax_l)) 0.05) (* 1.0 ax_r)) (* 0.3 dax_r)))))

# f20 = s_l*(-3*r1x + (-0.3)*dr1x + (-1.5)) + (1 - s_l)*(3*(-0.3*(dgy*cos(r1z) - dgx*sin(r1z)) - (-0.5)*ax_r - 0.05 - (-1)*ax_l - (-0.3)*dax_l))
f20 = (+ (* s_l (+ (+ (+ (+ (* -0.0 r1z) (* -0.0 dr1z)) (* -3.0 r1x)) (* -0.3 dr1x)) -1.5)) (* (- 1.0 s_l) (* 3.0 (- (- (- (- (* -0.3 (- (* dgy (cos r1z)) (* dgx (sin r1z)))) (* -0.5 ax_r)) 0.05) (* -1.0 ax_l)) (* -0.3 dax_l)))))

# f22 = 1.79482*(ay_l - ay_r)
f22 = (* 1.7948187946287297 (- ay_l ay_r))

[initial]
forward_speed = 1.8401129799571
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
