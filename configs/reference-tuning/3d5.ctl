# evobiped controller v1
# tuned by `evobiped tune` from configs/reference-tuning/3d4.ctl (structure kept; 20 numbers tuned: Const leaves and tail initial.lateral_speed, neural.oscillators.8.u0, neural.oscillators.9.u0+neural.oscillators.10.u0, neural.oscillators.8.beta, neural.oscillators.9.beta+neural.oscillators.10.beta, neural.oscillators.8.w, neural.oscillators.9.w+neural.oscillators.10.w; ties 1:4,2:5,3:6,7:11,9:10)
# body 3d, seed 5, 150 generations x 32 candidates, sigma 0.1, 20 s walks, 4801 evaluations, 142.0 s wall
# tuning fitness: start 5536.198, best 6212.998 (objective: walk fitness + 100 per s survived - 200 per s and m/s outside [0.8, 1.4] m/s - 1500 per s and s of stride period off 1 s)
# energy penalty 0 per J of positive muscle work
# best walk (20 s): 26.08 m, 40 steps in 20.00 s (time_limit: time limit reached), 1.304 m/s, stride period 0.998 s
# constants kept (not tuned): [1.0, 0.0]
# changed numbers (structure file -> tuned):
#   f0[2] -4.926299883979199 -> -4.853927426131145
#   f0[7] 0.18798236497805704 -> 0.19013943991746932
#   f14[1]=f22[1] 1.40987326311788 -> 1.717565259776526
#   f16[2] -0.7952812893910254 -> -1.040431377933765
#   f16[7] 0.33276481041450906 -> 0.3225395585056311
#   f18[14]=-f20[14] 4.446370344638245 -> 4.81885759572485
#   f18[17]=-f20[17] 0.6280254310355675 -> 0.5280393751039104
#   f18[19]=f20[19] -0.4053085541028126 -> -0.4162844926210548
#   f18[25]=f20[25] 1.82411611119181 -> 1.541188520737793
#   f18[31]=-f20[31] 0.31415694942314665 -> 0.32797696829831097
#   f18[42]=-f20[42] 0.5531535571181379 -> 0.6226672535376707
#   f18[44]=f20[44] 0.05619265931456062 -> 0.06255868681204299
#   f18[49]=-f20[49] 0.2701919761423392 -> 0.24184779576648113
#   initial.lateral_speed -0.02554912211556737 -> -0.05130865970190576
#   neural.oscillators.8.u0 4.562828765981225 -> 4.1057928814722855
#   neural.oscillators.9.u0+neural.oscillators.10.u0 1.0874871050474342 -> 1.147663492922585
#   neural.oscillators.8.beta -0.16261396969143022 -> -0.11181008904176101
#   neural.oscillators.9.beta+neural.oscillators.10.beta 0.5443586532512973 -> 0.5080527080196161
#   neural.oscillators.8.w 0.5504194769158153 -> 0.413634962046397
#   neural.oscillators.9.w+neural.oscillators.10.w 0.5533942165569353 -> 0.5827102494050111
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = -4.85393*(r1y + r2y) - 0.190139*(dr1y + dr2y)
f0 = (- (* -4.853927426131145 (+ r1y r2y)) (* 0.19013943991746932 (+ dr1y dr2y)))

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

# f14 = 1.71757*(ay_r - ay_l)
f14 = (* 1.717565259776526 (- ay_r ay_l))

# f16 = -1.04043*(r1x + r2x) - 0.32254*(dr1x + dr2x)
f16 = (- (* -1.040431377933765 (+ r1x r2x)) (* 0.3225395585056311 (+ dr1x dr2x)))

# f18 = s_r*(4.81886*r1x + 0.528039*dr1x + (-0.416284)) + (1 - s_r)*(1.54119*(0.327977*(dgy*cos(r1z) - dgx*sin(r1z)) - 0.622667*ax_l - 0.0625587 - ax_r - 0.241848*dax_r))
f18 = (+ (* s_r (+ (+ (+ (+ (* 0.0 r1z) (* 0.0 dr1z)) (* 4.81885759572485 r1x)) (* 0.5280393751039104 dr1x)) -0.4162844926210548)) (* (- 1.0 s_r) (* 1.541188520737793 (- (- (- (- (* 0.32797696829831097 (- (* dgy (cos r1z)) (* dgx (sin r1z)))) (* 0.6226672535376707 ax_l)) 0.06255868681204299) (* 1.0 ax_r)) (* 0.24184779576648113 dax_r)))))

# f20 = s_l*(-4.81886*r1x + (-0.528039)*dr1x + (-0.416284)) + (1 - s_l)*(1.54119*(-0.327977*(dgy*cos(r1z) - dgx*sin(r1z)) - (-0.622667)*ax_r - 0.0625587 - (-1)*ax_l - (-0.241848)*dax_l))
f20 = (+ (* s_l (+ (+ (+ (+ (* -0.0 r1z) (* -0.0 dr1z)) (* -4.81885759572485 r1x)) (* -0.5280393751039104 dr1x)) -0.4162844926210548)) (* (- 1.0 s_l) (* 1.541188520737793 (- (- (- (- (* -0.32797696829831097 (- (* dgy (cos r1z)) (* dgx (sin r1z)))) (* -0.6226672535376707 ax_r)) 0.06255868681204299) (* -1.0 ax_l)) (* -0.24184779576648113 dax_l)))))

# f22 = 1.71757*(ay_l - ay_r)
f22 = (* 1.717565259776526 (- ay_l ay_r))

[initial]
forward_speed = 1.2
lateral_speed = -0.05130865970190576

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
beta = -0.11181008904176101
tau = 0.0444
tau_prime = 0.533
u0 = 4.1057928814722855
w = 0.413634962046397

[[neural.oscillators]]
beta = 0.5080527080196161
tau = 0.0444
tau_prime = 0.533
u0 = 1.147663492922585
w = 0.5827102494050111

[[neural.oscillators]]
beta = 0.5080527080196161
tau = 0.0444
tau_prime = 0.533
u0 = 1.147663492922585
w = 0.5827102494050111

[[neural.oscillators]]
beta = 2.5
tau = 0.0444
tau_prime = 0.533
u0 = 5.5
w = 2.0

[walk]
stop_after_steps = 0
