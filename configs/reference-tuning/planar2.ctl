# evobiped controller v1
# tuned by `evobiped tune` from configs/reference-tuning/planar1.ctl (structure kept; 25 numbers tuned: Const leaves and tail initial.forward_speed, neural.oscillators.1.tau+neural.oscillators.4.tau, neural.oscillators.1.tau_prime+neural.oscillators.4.tau_prime; ties 1:4,2:5,3:6,7:11)
# body planar, seed 1, 50 generations x 20 candidates, sigma 0.15, 15 s walks, 1001 evaluations, 53.5 s wall
# tuning fitness: start 671.175, best 3898.070 (objective: walk fitness + 50 per s survived - 200 per s and m/s outside [0.8, 1.4] m/s - 1500 per s and s of stride period off 1 s)
# best walk (15 s): 16.25 m, 30 steps in 15.00 s (time_limit: time limit reached), 1.084 m/s, stride period 0.999 s
# changed numbers (structure file -> tuned):
#   f0[2] -2.2268944410735747 -> -2.8648600313303043
#   f0[7] 0.6113818016315067 -> 0.6713493426426222
#   f2[4]=f8[4] 0.9258762115715861 -> 1.4643272747917164
#   f2[7]=f8[7] 4.0022315014609875 -> 3.5987534697719012
#   f2[11]=f8[11] 0.3442500280730333 -> 0.5228874482052652
#   f2[13]=f8[13] -0.08881210151903862 -> -0.07559376390126234
#   f2[19]=f8[19] -3.809107312885306 -> -2.082884243956604
#   f2[22]=f8[22] 0.24450200684954537 -> 0.12374296740781315
#   f2[24]=f8[24] -0.3989332851110244 -> -0.30424143564408224
#   f2[28]=f8[28] 1.345044979419153 -> 1.641644979461853
#   f2[37]=f8[37] 1.6196599434520422 -> 2.0697637871419285
#   f4[4]=f10[4] -1.6868954505793359 -> -1.5076476282741573
#   f4[10]=f10[10] 1.7802160756988943 -> 2.347188442685162
#   f4[17]=f10[17] 0.931441755756429 -> 0.9677944550473896
#   f4[20]=f10[20] 3.0960646805900645 -> 1.1444801952131163
#   f4[23]=f10[23] 0.4035792834473061 -> 0.598124959611435
#   f6[3]=f12[3] 0.4084019378850524 -> 0.1422807233148622
#   f6[5]=f12[5] 0.2871447950074515 -> 0.2519475233667516
#   f6[11]=f12[11] -2.391213010284546 -> -3.7999986522040023
#   f6[16]=f12[16] -0.1769242627703056 -> -0.009426183661222776
#   f6[20]=f12[20] -0.5520565473900789 -> -0.42743043094070077
#   f14[1]=f22[1] 0.6982693698257851 -> 0.9472239260937169
#   initial.forward_speed 1.9321141233519588 -> 1.9613369366713047
#   neural.oscillators.1.tau+neural.oscillators.4.tau 0.29558902916904695 -> 0.4108926839816859
#   neural.oscillators.1.tau_prime+neural.oscillators.4.tau_prime 0.29754120870978407 -> 0.21502738617034894
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = -2.86486*(r1y + r2y) - 0.671349*(dr1y + dr2y)
f0 = (- (* -2.8648600313303043 (+ r1y r2y)) (* 0.6713493426426222 (+ dr1y dr2y)))

# f2 = (1.46433 - s_r)*(3.59875*(ay_r + 0.522887 + (-0.0755938)*dgx)) + s_r*(-2.08288*(r1y - 0.123743) + (-0.304241)*dr1y) + (1.64164*(ay_r - ay_l) + s_r*s_l*(2.06976*H(ay_r - ay_l)))
f2 = (+ (+ (* (- 1.4643272747917164 s_r) (* 3.5987534697719012 (+ (+ ay_r 0.5228874482052652) (* -0.07559376390126234 dgx)))) (* s_r (+ (* -2.082884243956604 (- r1y 0.12374296740781315)) (* -0.30424143564408224 dr1y)))) (+ (* 1.641644979461853 (- ay_r ay_l)) (* (* s_r s_l) (* 2.0697637871419285 (H (- ay_r ay_l))))))

# f4 = s_r*(-1.50765) + s_r*s_l*(2.34719*H(ay_r - ay_l)) + (0.967794 - s_r)*(1.14448*(ay_r + 0.598125))
f4 = (+ (+ (* s_r -1.5076476282741573) (* (* s_r s_l) (* 2.347188442685162 (H (- ay_r ay_l))))) (* (- 0.9677944550473896 s_r) (* 1.1444801952131163 (+ ay_r 0.598124959611435))))

# f6 = (0.142281 - s_r)*0.251948 + s_r*(-3.8*(ay_r + r8y) + (-0.00942618)*(day_r + dr8y) + (-0.42743))
f6 = (+ (* (- 0.1422807233148622 s_r) 0.2519475233667516) (* s_r (+ (+ (* -3.7999986522040023 (+ ay_r r8y)) (* -0.009426183661222776 (+ day_r dr8y))) -0.42743043094070077)))

# f8 = (1.46433 - s_l)*(3.59875*(ay_l + 0.522887 + (-0.0755938)*dgx)) + s_l*(-2.08288*(r1y - 0.123743) + (-0.304241)*dr1y) + (1.64164*(ay_l - ay_r) + s_l*s_r*(2.06976*H(ay_l - ay_r)))
f8 = (+ (+ (* (- 1.4643272747917164 s_l) (* 3.5987534697719012 (+ (+ ay_l 0.5228874482052652) (* -0.07559376390126234 dgx)))) (* s_l (+ (* -2.082884243956604 (- r1y 0.12374296740781315)) (* -0.30424143564408224 dr1y)))) (+ (* 1.641644979461853 (- ay_l ay_r)) (* (* s_l s_r) (* 2.0697637871419285 (H (- ay_l ay_r))))))

# f10 = s_l*(-1.50765) + s_l*s_r*(2.34719*H(ay_l - ay_r)) + (0.967794 - s_l)*(1.14448*(ay_l + 0.598125))
f10 = (+ (+ (* s_l -1.5076476282741573) (* (* s_l s_r) (* 2.347188442685162 (H (- ay_l ay_r))))) (* (- 0.9677944550473896 s_l) (* 1.1444801952131163 (+ ay_l 0.598124959611435))))

# f12 = (0.142281 - s_l)*0.251948 + s_l*(-3.8*(ay_l + r12y) + (-0.00942618)*(day_l + dr12y) + (-0.42743))
f12 = (+ (* (- 0.1422807233148622 s_l) 0.2519475233667516) (* s_l (+ (+ (* -3.7999986522040023 (+ ay_l r12y)) (* -0.009426183661222776 (+ day_l dr12y))) -0.42743043094070077)))

# f14 = 0.947224*(ay_r - ay_l)
f14 = (* 0.9472239260937169 (- ay_r ay_l))

# f16 = -2*(r1x + r2x) - 0.3*(dr1x + dr2x)
f16 = (- (* -2.0 (+ r1x r2x)) (* 0.3 (+ dr1x dr2x)))

# f18 = s_r*(3*r1x + 0.3*dr1x) + (1 - s_r)*(2*dgy - 0.3)
f18 = (+ (* s_r (+ (* 3.0 r1x) (* 0.3 dr1x))) (* (- 1.0 s_r) (- (* 2.0 dgy) 0.3)))

# f20 = s_l*(-3*r1x - 0.3*dr1x) + (1 - s_l)*(-2*dgy - 0.3)
f20 = (+ (* s_l (- (* -3.0 r1x) (* 0.3 dr1x))) (* (- 1.0 s_l) (- (* -2.0 dgy) 0.3)))

# f22 = 0.947224*(ay_l - ay_r)
f22 = (* 0.9472239260937169 (- ay_l ay_r))

[initial]
forward_speed = 1.9613369366713047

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
tau = 0.4108926839816859
tau_prime = 0.21502738617034894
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
tau = 0.4108926839816859
tau_prime = 0.21502738617034894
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
beta = 2.5
tau = 0.0444
tau_prime = 0.533
u0 = 5.5
w = 2.0

[[neural.oscillators]]
beta = 2.5
tau = 0.0444
tau_prime = 0.533
u0 = 5.5
w = 2.0

[[neural.oscillators]]
beta = 2.5
tau = 0.0444
tau_prime = 0.533
u0 = 5.5
w = 2.0

[[neural.oscillators]]
beta = 2.5
tau = 0.0444
tau_prime = 0.533
u0 = 5.5
w = 2.0
