# evobiped controller v1
# tuned by `evobiped tune` from configs/reference-structure.ctl (structure kept; 25 numbers tuned: Const leaves and tail initial.forward_speed, neural.oscillators.1.tau+neural.oscillators.4.tau, neural.oscillators.1.tau_prime+neural.oscillators.4.tau_prime; ties 1:4,2:5,3:6,7:11)
# body planar, seed 1, 80 generations x 20 candidates, sigma 0.3, 8 s walks, 1601 evaluations, 6.5 s wall
# tuning fitness: start -77.364, best 928.012 (objective: walk fitness + 50 per s survived - 200 per s and m/s outside [0.8, 1.4] m/s - 1500 per s and s of stride period off 1 s)
# best walk (8 s): 6.14 m, 18 steps in 8.00 s (time_limit: time limit reached), 0.768 m/s, stride period 0.893 s
# changed numbers (structure file -> tuned):
#   f0[2] -2 -> -2.2268944410735747
#   f0[7] 0.3 -> 0.6113818016315067
#   f2[4]=f8[4] 1 -> 0.9258762115715861
#   f2[7]=f8[7] 2 -> 4.0022315014609875
#   f2[11]=f8[11] 0.3 -> 0.3442500280730333
#   f2[13]=f8[13] 0.1 -> -0.08881210151903862
#   f2[19]=f8[19] -3 -> -3.809107312885306
#   f2[22]=f8[22] 0.05 -> 0.24450200684954537
#   f2[24]=f8[24] -0.5 -> -0.3989332851110244
#   f2[28]=f8[28] 1 -> 1.345044979419153
#   f2[37]=f8[37] 1 -> 1.6196599434520422
#   f4[4]=f10[4] -1.5 -> -1.6868954505793359
#   f4[10]=f10[10] 2 -> 1.7802160756988943
#   f4[17]=f10[17] 1 -> 0.931441755756429
#   f4[20]=f10[20] 3 -> 3.0960646805900645
#   f4[23]=f10[23] 0.1 -> 0.4035792834473061
#   f6[3]=f12[3] 1 -> 0.4084019378850524
#   f6[5]=f12[5] 1.5 -> 0.2871447950074515
#   f6[11]=f12[11] -2 -> -2.391213010284546
#   f6[16]=f12[16] -0.2 -> -0.1769242627703056
#   f6[20]=f12[20] -0.5 -> -0.5520565473900789
#   f14[1]=f22[1] 1 -> 0.6982693698257851
#   initial.forward_speed 0.8 -> 1.9321141233519588
#   neural.oscillators.1.tau+neural.oscillators.4.tau 0.05 -> 0.29558902916904695
#   neural.oscillators.1.tau_prime+neural.oscillators.4.tau_prime 0.6 -> 0.29754120870978407
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = -2.22689*(r1y + r2y) - 0.611382*(dr1y + dr2y)
f0 = (- (* -2.2268944410735747 (+ r1y r2y)) (* 0.6113818016315067 (+ dr1y dr2y)))

# f2 = (0.925876 - s_r)*(4.00223*(ay_r + 0.34425 + (-0.0888121)*dgx)) + s_r*(-3.80911*(r1y - 0.244502) + (-0.398933)*dr1y) + (1.34504*(ay_r - ay_l) + s_r*s_l*(1.61966*H(ay_r - ay_l)))
f2 = (+ (+ (* (- 0.9258762115715861 s_r) (* 4.0022315014609875 (+ (+ ay_r 0.3442500280730333) (* -0.08881210151903862 dgx)))) (* s_r (+ (* -3.809107312885306 (- r1y 0.24450200684954537)) (* -0.3989332851110244 dr1y)))) (+ (* 1.345044979419153 (- ay_r ay_l)) (* (* s_r s_l) (* 1.6196599434520422 (H (- ay_r ay_l))))))

# f4 = s_r*(-1.6869) + s_r*s_l*(1.78022*H(ay_r - ay_l)) + (0.931442 - s_r)*(3.09606*(ay_r + 0.403579))
f4 = (+ (+ (* s_r -1.6868954505793359) (* (* s_r s_l) (* 1.7802160756988943 (H (- ay_r ay_l))))) (* (- 0.931441755756429 s_r) (* 3.0960646805900645 (+ ay_r 0.4035792834473061))))

# f6 = (0.408402 - s_r)*0.287145 + s_r*(-2.39121*(ay_r + r8y) + (-0.176924)*(day_r + dr8y) + (-0.552057))
f6 = (+ (* (- 0.4084019378850524 s_r) 0.2871447950074515) (* s_r (+ (+ (* -2.391213010284546 (+ ay_r r8y)) (* -0.1769242627703056 (+ day_r dr8y))) -0.5520565473900789)))

# f8 = (0.925876 - s_l)*(4.00223*(ay_l + 0.34425 + (-0.0888121)*dgx)) + s_l*(-3.80911*(r1y - 0.244502) + (-0.398933)*dr1y) + (1.34504*(ay_l - ay_r) + s_l*s_r*(1.61966*H(ay_l - ay_r)))
f8 = (+ (+ (* (- 0.9258762115715861 s_l) (* 4.0022315014609875 (+ (+ ay_l 0.3442500280730333) (* -0.08881210151903862 dgx)))) (* s_l (+ (* -3.809107312885306 (- r1y 0.24450200684954537)) (* -0.3989332851110244 dr1y)))) (+ (* 1.345044979419153 (- ay_l ay_r)) (* (* s_l s_r) (* 1.6196599434520422 (H (- ay_l ay_r))))))

# f10 = s_l*(-1.6869) + s_l*s_r*(1.78022*H(ay_l - ay_r)) + (0.931442 - s_l)*(3.09606*(ay_l + 0.403579))
f10 = (+ (+ (* s_l -1.6868954505793359) (* (* s_l s_r) (* 1.7802160756988943 (H (- ay_l ay_r))))) (* (- 0.931441755756429 s_l) (* 3.0960646805900645 (+ ay_l 0.4035792834473061))))

# f12 = (0.408402 - s_l)*0.287145 + s_l*(-2.39121*(ay_l + r12y) + (-0.176924)*(day_l + dr12y) + (-0.552057))
f12 = (+ (* (- 0.4084019378850524 s_l) 0.2871447950074515) (* s_l (+ (+ (* -2.391213010284546 (+ ay_l r12y)) (* -0.1769242627703056 (+ day_l dr12y))) -0.5520565473900789)))

# f14 = 0.698269*(ay_r - ay_l)
f14 = (* 0.6982693698257851 (- ay_r ay_l))

# f16 = -2*(r1x + r2x) - 0.3*(dr1x + dr2x)
f16 = (- (* -2.0 (+ r1x r2x)) (* 0.3 (+ dr1x dr2x)))

# f18 = s_r*(3*r1x + 0.3*dr1x) + (1 - s_r)*(2*dgy - 0.3)
f18 = (+ (* s_r (+ (* 3.0 r1x) (* 0.3 dr1x))) (* (- 1.0 s_r) (- (* 2.0 dgy) 0.3)))

# f20 = s_l*(-3*r1x - 0.3*dr1x) + (1 - s_l)*(-2*dgy - 0.3)
f20 = (+ (* s_l (- (* -3.0 r1x) (* 0.3 dr1x))) (* (- 1.0 s_l) (- (* -2.0 dgy) 0.3)))

# f22 = 0.698269*(ay_l - ay_r)
f22 = (* 0.6982693698257851 (- ay_l ay_r))

[initial]
forward_speed = 1.9321141233519588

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
tau = 0.29558902916904695
tau_prime = 0.29754120870978407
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
tau = 0.29558902916904695
tau_prime = 0.29754120870978407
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
