# evobiped controller v1
# tuned by `evobiped tune` from configs/reference-tuning/planar4.ctl (structure kept; 39 numbers tuned: Const leaves and tail initial.lateral_speed, neural.oscillators.8.u0, neural.oscillators.9.u0+neural.oscillators.10.u0, neural.oscillators.8.beta, neural.oscillators.9.beta+neural.oscillators.10.beta, neural.oscillators.8.w, neural.oscillators.9.w+neural.oscillators.10.w; ties 1:4,2:5,3:6,7:11,9:10)
# body 3d, seed 3, 150 generations x 32 candidates, sigma 0.25, 5 s walks, 4801 evaluations, 91.0 s wall
# tuning fitness: start 237.644, best 1256.452 (objective: walk fitness + 100 per s survived - 200 per s and m/s outside [0.8, 1.4] m/s - 1500 per s and s of stride period off 1 s)
# energy penalty 0 per J of positive muscle work
# best walk (5 s): 3.45 m, 8 steps in 4.45 s (fell: pelvis at 0.650 m, below 0.65 m), 0.776 m/s, stride period 1.000 s
# constants kept (not tuned): [1.0]
# changed numbers (structure file -> tuned):
#   f0[2] -3.127085940312042 -> -5.08451813823758
#   f0[7] 0.15474526826084684 -> 0.09345866362188936
#   f2[4]=f8[4] 0.9074614885174894 -> 1.2043242090844586
#   f2[7]=f8[7] 1.1724917596737234 -> -0.013670475666409443
#   f2[11]=f8[11] 0.8483806167737176 -> 1.1138522610651627
#   f2[13]=f8[13] -0.19701825231504905 -> -0.5124706564351036
#   f2[19]=f8[19] 0.5409678776021104 -> 0.7842385113808198
#   f2[22]=f8[22] 2.0583455290183394 -> 3.285813678250264
#   f2[24]=f8[24] -0.2215716270588617 -> -0.3233619255312251
#   f2[28]=f8[28] 0.2418651093756447 -> 0.8071503255974173
#   f2[37]=f8[37] 2.1388355633103027 -> 3.534747207801349
#   f4[4]=f10[4] -0.8562514540218541 -> -0.17466624978332923
#   f4[10]=f10[10] 3.9752319806446197 -> 4.846462867058035
#   f4[17]=f10[17] 0.7701228964218457 -> 0.3635860880528396
#   f4[20]=f10[20] 4.1780336040697925 -> 5.905045146615254
#   f4[23]=f10[23] 0.4977169988340524 -> 0.18292483631132023
#   f6[3]=f12[3] 1.1900816321888181 -> 1.6293894358288994
#   f6[5]=f12[5] -0.18375135848841667 -> -0.5372061030820414
#   f6[11]=f12[11] -2.8361411151151676 -> -3.230332922739592
#   f6[16]=f12[16] -0.421962703205321 -> -0.7173060467450711
#   f6[20]=f12[20] 1.255444033692175 -> 1.1268377940927414
#   f14[1]=f22[1] 0.8908389705556865 -> 0.8588460052258465
#   f16[2] -2 -> -0.9991643975749371
#   f16[7] 0.3 -> 0.4123290494791316
#   f18[6]=-f20[6] 3 -> 4.197145049564902
#   f18[9]=-f20[9] 0.3 -> 0.9365617695354542
#   f18[11]=f20[11] -1.5 -> 0.3402789292788091
#   f18[17]=f20[17] 3 -> 1.418051606620568
#   f18[23]=-f20[23] 0.3 -> 0.008493730468520089
#   f18[26]=-f20[26] 0.5 -> 0.1899490269478334
#   f18[28]=f20[28] 0.05 -> 0.35654077238184023
#   f18[33]=-f20[33] 0.3 -> 0.20450892024115885
#   initial.lateral_speed -0.2 -> 0.16843647682504675
#   neural.oscillators.8.u0 2 -> 2.3440912029349352
#   neural.oscillators.9.u0+neural.oscillators.10.u0 2 -> 2.34652083034376
#   neural.oscillators.8.beta 0.3 -> 0.8230529534585163
#   neural.oscillators.9.beta+neural.oscillators.10.beta 0.3 -> 0.6358362877048003
#   neural.oscillators.8.w 0.5 -> 0.45671139889725915
#   neural.oscillators.9.w+neural.oscillators.10.w 0.5 -> 0.2553675374575548
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = -5.08452*(r1y + r2y) - 0.0934587*(dr1y + dr2y)
f0 = (- (* -5.08451813823758 (+ r1y r2y)) (* 0.09345866362188936 (+ dr1y dr2y)))

# f2 = (1.20432 - s_r)*(-0.0136705*(ay_r + 1.11385 + (-0.512471)*dgx)) + s_r*(0.784239*(r1y - 3.28581) + (-0.323362)*dr1y) + (0.80715*(ay_r - ay_l) + s_r*s_l*(3.53475*H(ay_r - ay_l)))
f2 = (+ (+ (* (- 1.2043242090844586 s_r) (* -0.013670475666409443 (+ (+ ay_r 1.1138522610651627) (* -0.5124706564351036 dgx)))) (* s_r (+ (* 0.7842385113808198 (- r1y 3.285813678250264)) (* -0.3233619255312251 dr1y)))) (+ (* 0.8071503255974173 (- ay_r ay_l)) (* (* s_r s_l) (* 3.534747207801349 (H (- ay_r ay_l))))))

# f4 = s_r*(-0.174666) + s_r*s_l*(4.84646*H(ay_r - ay_l)) + (0.363586 - s_r)*(5.90505*(ay_r + 0.182925))
f4 = (+ (+ (* s_r -0.17466624978332923) (* (* s_r s_l) (* 4.846462867058035 (H (- ay_r ay_l))))) (* (- 0.3635860880528396 s_r) (* 5.905045146615254 (+ ay_r 0.18292483631132023))))

# f6 = (1.62939 - s_r)*(-0.537206) + s_r*(-3.23033*(ay_r + r8y) + (-0.717306)*(day_r + dr8y) + 1.12684)
f6 = (+ (* (- 1.6293894358288994 s_r) -0.5372061030820414) (* s_r (+ (+ (* -3.230332922739592 (+ ay_r r8y)) (* -0.7173060467450711 (+ day_r dr8y))) 1.1268377940927414)))

# f8 = (1.20432 - s_l)*(-0.0136705*(ay_l + 1.11385 + (-0.512471)*dgx)) + s_l*(0.784239*(r1y - 3.28581) + (-0.323362)*dr1y) + (0.80715*(ay_l - ay_r) + s_l*s_r*(3.53475*H(ay_l - ay_r)))
f8 = (+ (+ (* (- 1.2043242090844586 s_l) (* -0.013670475666409443 (+ (+ ay_l 1.1138522610651627) (* -0.5124706564351036 dgx)))) (* s_l (+ (* 0.7842385113808198 (- r1y 3.285813678250264)) (* -0.3233619255312251 dr1y)))) (+ (* 0.8071503255974173 (- ay_l ay_r)) (* (* s_l s_r) (* 3.534747207801349 (H (- ay_l ay_r))))))

# f10 = s_l*(-0.174666) + s_l*s_r*(4.84646*H(ay_l - ay_r)) + (0.363586 - s_l)*(5.90505*(ay_l + 0.182925))
f10 = (+ (+ (* s_l -0.17466624978332923) (* (* s_l s_r) (* 4.846462867058035 (H (- ay_l ay_r))))) (* (- 0.3635860880528396 s_l) (* 5.905045146615254 (+ ay_l 0.18292483631132023))))

# f12 = (1.62939 - s_l)*(-0.537206) + s_l*(-3.23033*(ay_l + r12y) + (-0.717306)*(day_l + dr12y) + 1.12684)
f12 = (+ (* (- 1.6293894358288994 s_l) -0.5372061030820414) (* s_l (+ (+ (* -3.230332922739592 (+ ay_l r12y)) (* -0.7173060467450711 (+ day_l dr12y))) 1.1268377940927414)))

# f14 = 0.858846*(ay_r - ay_l)
f14 = (* 0.8588460052258465 (- ay_r ay_l))

# f16 = -0.999164*(r1x + r2x) - 0.412329*(dr1x + dr2x)
f16 = (- (* -0.9991643975749371 (+ r1x r2x)) (* 0.4123290494791316 (+ dr1x dr2x)))

# f18 = s_r*(4.19715*r1x + 0.936562*dr1x + 0.340279) + (1 - s_r)*(1.41805*(0.00849373*dgy - 0.189949*ax_l - 0.356541 - ax_r - 0.204509*dax_r))
f18 = (+ (* s_r (+ (+ (* 4.197145049564902 r1x) (* 0.9365617695354542 dr1x)) 0.3402789292788091)) (* (- 1.0 s_r) (* 1.418051606620568 (- (- (- (- (* 0.008493730468520089 dgy) (* 0.1899490269478334 ax_l)) 0.35654077238184023) (* 1.0 ax_r)) (* 0.20450892024115885 dax_r)))))

# f20 = s_l*(-4.19715*r1x + (-0.936562)*dr1x + 0.340279) + (1 - s_l)*(1.41805*(-0.00849373*dgy - (-0.189949)*ax_r - 0.356541 - (-1)*ax_l - (-0.204509)*dax_l))
f20 = (+ (* s_l (+ (+ (* -4.197145049564902 r1x) (* -0.9365617695354542 dr1x)) 0.3402789292788091)) (* (- 1.0 s_l) (* 1.418051606620568 (- (- (- (- (* -0.008493730468520089 dgy) (* -0.1899490269478334 ax_r)) 0.35654077238184023) (* -1.0 ax_l)) (* -0.20450892024115885 dax_l)))))

# f22 = 0.858846*(ay_l - ay_r)
f22 = (* 0.8588460052258465 (- ay_l ay_r))

[initial]
forward_speed = 1.2
lateral_speed = 0.16843647682504675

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
beta = 0.8230529534585163
tau = 0.0444
tau_prime = 0.533
u0 = 2.3440912029349352
w = 0.45671139889725915

[[neural.oscillators]]
beta = 0.6358362877048003
tau = 0.0444
tau_prime = 0.533
u0 = 2.34652083034376
w = 0.2553675374575548

[[neural.oscillators]]
beta = 0.6358362877048003
tau = 0.0444
tau_prime = 0.533
u0 = 2.34652083034376
w = 0.2553675374575548

[[neural.oscillators]]
beta = 2.5
tau = 0.0444
tau_prime = 0.533
u0 = 5.5
w = 2.0

[walk]
stop_after_steps = 0
