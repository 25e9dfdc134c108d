# evobiped controller v1
# tuned by `evobiped tune` from configs/reference-tuning/3d2.ctl (structure kept; 20 numbers tuned: Const leaves and tail initial.lateral_speed, neural.oscillators.8.u0, neural.oscillators.9.u0+neural.oscillators.10.u0, neural.oscillators.8.beta, neural.oscillators.9.beta+neural.oscillators.10.beta, neural.oscillators.8.w, neural.oscillators.9.w+neural.oscillators.10.w; ties 1:4,2:5,3:6,7:11,9:10)
# body 3d, seed 5, 150 generations x 32 candidates, sigma 0.1, 12 s walks, 4801 evaluations, 129.7 s wall
# tuning fitness: start 2670.557, best 3737.516 (objective: walk fitness + 100 per s survived - 200 per s and m/s outside [0.8, 1.4] m/s - 1500 per s and s of stride period off 1 s)
# energy penalty 0 per J of positive muscle work
# best walk (12 s): 16.08 m, 24 steps in 12.00 s (time_limit: time limit reached), 1.340 m/s, stride period 0.999 s
# constants kept (not tuned): [1.0, 0.0]
# changed numbers (structure file -> tuned):
#   f0[2] -5.825975452267382 -> -5.3367527296020105
#   f0[7] 0.21398789439879412 -> 0.1938059462516383
#   f14[1]=f22[1] 1.3110492557208324 -> 1.3362594524125178
#   f16[2] -0.8005466458411095 -> -0.7274730721728446
#   f16[7] 0.4047845599741674 -> 0.37397940126979573
#   f18[14]=-f20[14] 4.388458429213651 -> 3.37888236370138
#   f18[17]=-f20[17] 0.5407484883167162 -> 0.5654549562809782
#   f18[19]=f20[19] -0.5044639960023501 -> -0.4248631236511762
#   f18[25]=f20[25] 1.9054141677616379 -> 1.707244784346884
#   f18[31]=-f20[31] 0.2199544352111724 -> 0.3983523719362594
#   f18[42]=-f20[42] 0.615642041546011 -> 0.4891995740319424
#   f18[44]=f20[44] 0.08070666487299438 -> 0.08146347215735064
#   f18[49]=-f20[49] 0.2121525675811392 -> 0.2982364001594757
#   initial.lateral_speed -0.04179359035167243 -> -0.07126500005821892
#   neural.oscillators.8.u0 3.506818449626347 -> 4.079980235259943
#   neural.oscillators.9.u0+neural.oscillators.10.u0 1.0534022824979892 -> 1.0722439534242212
#   neural.oscillators.8.beta -0.10180606268818213 -> -0.15884317717326443
#   neural.oscillators.9.beta+neural.oscillators.10.beta 0.7009628182169049 -> 0.6755230450078595
#   neural.oscillators.8.w 0.4370783594099885 -> 0.4680868251318488
#   neural.oscillators.9.w+neural.oscillators.10.w 0.6363390468531152 -> 0.6085277814372605
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = -5.33675*(r1y + r2y) - 0.193806*(dr1y + dr2y)
f0 = (- (* -5.3367527296020105 (+ r1y r2y)) (* 0.1938059462516383 (+ dr1y dr2y)))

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

# f14 = 1.33626*(ay_r - ay_l)
f14 = (* 1.3362594524125178 (- ay_r ay_l))

# f16 = -0.727473*(r1x + r2x) - 0.373979*(dr1x + dr2x)
f16 = (- (* -0.7274730721728446 (+ r1x r2x)) (* 0.37397940126979573 (+ dr1x dr2x)))

# f18 = s_r*(3.37888*r1x + 0.565455*dr1x + (-0.424863)) + (1 - s_r)*(1.70724*(0.398352*(dgy*cos(r1z) - dgx*sin(r1z)) - 0.4892*ax_l - 0.0814635 - ax_r - 0.298236*dax_r))
f18 = (+ (* s_r (+ (+ (+ (+ (* 0.0 r1z) (* 0.0 dr1z)) (* 3.37888236370138 r1x)) (* 0.5654549562809782 dr1x)) -0.4248631236511762)) (* (- 1.0 s_r) (* 1.707244784346884 (- (- (- (- (* 0.3983523719362594 (- (* dgy (cos r1z)) (* dgx (sin r1z)))) (* 0.4891995740319424 ax_l)) 0.08146347215735064) (* 1.0 ax_r)) (* 0.2982364001594757 dax_r)))))

# f20 = s_l*(-3.37888*r1x + (-0.565455)*dr1x + (-0.424863)) + (1 - s_l)*(1.70724*(-0.398352*(dgy*cos(r1z) - dgx*sin(r1z)) - (-0.4892)*ax_r - 0.0814635 - (-1)*ax_l - (-0.298236)*dax_l))
f20 = (+ (* s_l (+ (+ (+ (+ (* -0.0 r1z) (* -0.0 dr1z)) (* -3.37888236370138 r1x)) (* -0.5654549562809782 dr1x)) -0.4248631236511762)) (* (- 1.0 s_l) (* 1.707244784346884 (- (- (- (- (* -0.3983523719362594 (- (* dgy (cos r1z)) (* dgx (sin r1z)))) (* -0.4891995740319424 ax_r)) 0.08146347215735064) (* -1.0 ax_l)) (* -0.2982364001594757 dax_l)))))

# f22 = 1.33626*(ay_l - ay_r)
f22 = (* 1.3362594524125178 (- ay_l ay_r))

[initial]
forward_speed = 1.2
lateral_speed = -0.07126500005821892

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
beta = -0.15884317717326443
tau = 0.0444
tau_prime = 0.533
u0 = 4.079980235259943
w = 0.4680868251318488

[[neural.oscillators]]
beta = 0.6755230450078595
tau = 0.0444
tau_prime = 0.533
u0 = 1.0722439534242212
w = 0.6085277814372605

[[neural.oscillators]]
beta = 0.6755230450078595
tau = 0.0444
tau_prime = 0.533
u0 = 1.0722439534242212
w = 0.6085277814372605

[[neural.oscillators]]
beta = 2.5
tau = 0.0444
tau_prime = 0.533
u0 = 5.5
w = 2.0

[walk]
stop_after_steps = 0
