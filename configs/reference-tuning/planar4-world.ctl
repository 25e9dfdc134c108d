# evobiped controller v1
# tuned by `evobiped tune` from configs/reference-tuning/planar3-slow-start.ctl (structure kept; 22 numbers tuned: Const leaves; ties 1:4,2:5,3:6,7:11)
# body planar, seed 1, 60 generations x 20 candidates, sigma 0.15, 15 s walks, 1201 evaluations, 16.5 s wall
# tuning fitness: start -292.077, best 3029.239 (objective: walk fitness + 50 per s survived - 200 per s and m/s outside [0.8, 1.2] m/s - 1500 per s and s of stride period off 1 s)
# energy penalty 0.05 per J of positive muscle work
# best walk (15 s): 20.23 m, 30 steps in 15.00 s (time_limit: time limit reached), 1.348 m/s, stride period 1.003 s
# changed numbers (structure file -> tuned):
#   f0[2] -3.1814037352689897 -> -3.127085940312042
#   f0[7] 0.10576450417858094 -> 0.15474526826084684
#   f2[4]=f8[4] 0.7663470046192187 -> 0.9074614885174894
#   f2[7]=f8[7] 1.1099226974948035 -> 1.1724917596737234
#   f2[11]=f8[11] 0.6722258858662225 -> 0.8483806167737176
#   f2[13]=f8[13] -0.24344068490067325 -> -0.19701825231504905
#   f2[27]=f8[27] 0.6291104770620808 -> 0.5409678776021104
#   f2[30]=f8[30] 1.0691688837834472 -> 2.0583455290183394
#   f2[32]=f8[32] -0.49806618210897236 -> -0.2215716270588617
#   f2[36]=f8[36] 0.008376927470289938 -> 0.2418651093756447
#   f2[45]=f8[45] 1.6046584030657092 -> 2.1388355633103027
#   f4[4]=f10[4] -0.8733956215599933 -> -0.8562514540218541
#   f4[10]=f10[10] 5.982469450842159 -> 3.9752319806446197
#   f4[17]=f10[17] 0.7270867947180858 -> 0.7701228964218457
#   f4[20]=f10[20] 3.464956598789323 -> 4.1780336040697925
#   f4[23]=f10[23] 0.8459215391862472 -> 0.4977169988340524
#   f6[3]=f12[3] 1.1375677715567674 -> 1.1900816321888181
#   f6[5]=f12[5] -0.2845495302157996 -> -0.18375135848841667
#   f6[11]=f12[11] -1.4094938012425162 -> -2.8361411151151676
#   f6[16]=f12[16] -0.23333099979974595 -> -0.421962703205321
#   f6[20]=f12[20] 0.5939715506261715 -> 1.255444033692175
#   f14[1]=f22[1] 1.7948187946287297 -> 0.8908389705556865
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = -3.12709*(r1y + r2y) - 0.154745*(dr1y + dr2y)
f0 = (- (* -3.127085940312042 (+ r1y r2y)) (* 0.15474526826084684 (+ dr1y dr2y)))

# f2 = (0.907461 - s_r)*(1.17249*(ay_r + 0.848381 + (-0.197018)*(dgx*cos(r1z) + dgy*sin(r1z)))) + s_r*(0.540968*(r1y - 2.05835) + (-0.221572)*dr1y) + (0.241865*(ay_r - ay_l) + s_r*s_l*(2.13884*H(ay_r - ay_l)))
f2 = (+ (+ (* (- 0.9074614885174894 s_r) (* 1.1724917596737234 (+ (+ ay_r 0.8483806167737176) (* -0.19701825231504905 dgx)))) (* s_r (+ (* 0.5409678776021104 (- r1y 2.0583455290183394)) (* -0.2215716270588617 dr1y)))) (+ (* 0.2418651093756447 (- ay_r ay_l)) (* (* s_r s_l) (* 2.1388355633103027 (H (- ay_r ay_l))))))

# f4 = s_r*(-0.856251) + s_r*s_l*(3.97523*H(ay_r - ay_l)) + (0.770123 - s_r)*(4.17803*(ay_r + 0.497717))
f4 = (+ (+ (* s_r -0.8562514540218541) (* (* s_r s_l) (* 3.9752319806446197 (H (- ay_r ay_l))))) (* (- 0.7701228964218457 s_r) (* 4.1780336040697925 (+ ay_r 0.4977169988340524))))

# f6 = (1.19008 - s_r)*(-0.183751) + s_r*(-2.83614*(ay_r + r8y) + (-0.421963)*(day_r + dr8y) + 1.25544)
f6 = (+ (* (- 1.1900816321888181 s_r) -0.18375135848841667) (* s_r (+ (+ (* -2.8361411151151676 (+ ay_r r8y)) (* -0.421962703205321 (+ day_r dr8y))) 1.255444033692175)))

# f8 = (0.907461 - s_l)*(1.17249*(ay_l + 0.848381 + (-0.197018)*(dgx*cos(r1z) + dgy*sin(r1z)))) + s_l*(0.540968*(r1y - 2.05835) + (-0.221572)*dr1y) + (0.241865*(ay_l - ay_r) + s_l*s_r*(2.13884*H(ay_l - ay_r)))
f8 = (+ (+ (* (- 0.9074614885174894 s_l) (* 1.1724917596737234 (+ (+ ay_l 0.8483806167737176) (* -0.19701825231504905 dgx)))) (* s_l (+ (* 0.5409678776021104 (- r1y 2.0583455290183394)) (* -0.2215716270588617 dr1y)))) (+ (* 0.2418651093756447 (- ay_l ay_r)) (* (* s_l s_r) (* 2.1388355633103027 (H (- ay_l ay_r))))))

# f10 = s_l*(-0.856251) + s_l*s_r*(3.97523*H(ay_l - ay_r)) + (0.770123 - s_l)*(4.17803*(ay_l + 0.497717))
f10 = (+ (+ (* s_l -0.8562514540218541) (* (* s_l s_r) (* 3.9752319806446197 (H (- ay_l ay_r))))) (* (- 0.7701228964218457 s_l) (* 4.1780336040697925 (+ ay_l 0.4977169988340524))))

# f12 = (1.19008 - s_l)*(-0.183751) + s_l*(-2.83614*(ay_l + r12y) + (-0.421963)*(day_l + dr12y) + 1.25544)
f12 = (+ (* (- 1.1900816321888181 s_l) -0.18375135848841667) (* s_l (+ (+ (* -2.8361411151151676 (+ ay_l r12y)) (* -0.421962703205321 (+ day_l dr12y))) 1.255444033692175)))

# f14 = 0.890839*(ay_r - ay_l)
f14 = (* 0.8908389705556865 (- ay_r ay_l))

# f16 = -2*(r1x + r2x) - 0.3*(dr1x + dr2x)
f16 = (- (* -2.0 (+ r1x r2x)) (* 0.3 (+ dr1x dr2x)))

# f18 = s_r*(3*r1x + 0.3*dr1x + (-1.5)) + (1 - s_r)*(3*(0.3*(dgy*cos(r1z) - dgx*sin(r1z)) - 0.5*ax_l - 0.05 - ax_r - 0.3*dax_r))
f18 = (+ (* s_r (+ (+ (+ (+ (* 0.0 r1z) (* 0.0 dr1z)) (* 3.0 r1x)) (* 0.3 dr1x)) -1.5)) (* (- 1.0 s_r) (* 3.0 (- (- (- (- (* 0.3 dgy) (* 0.5 ax_l)) 0.05) (* 1.0 ax_r)) (* 0.3 dax_r)))))

# f20 = s_l*(-3*r1x + (-0.3)*dr1x + (-1.5)) + (1 - s_l)*(3*(-0.3*(dgy*cos(r1z) - dgx*sin(r1z)) - (-0.5)*ax_r - 0.05 - (-1)*ax_l - (-0.3)*dax_l))
f20 = (+ (* s_l (+ (+ (+ (+ (* -0.0 r1z) (* -0.0 dr1z)) (* -3.0 r1x)) (* -0.3 dr1x)) -1.5)) (* (- 1.0 s_l) (* 3.0 (- (- (- (- (* -0.3 dgy) (* -0.5 ax_r)) 0.05) (* -1.0 ax_l)) (* -0.3 dax_l)))))

# f22 = 0.890839*(ay_l - ay_r)
f22 = (* 0.8908389705556865 (- ay_l ay_r))

[initial]
forward_speed = 1.2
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
