# evobiped controller v1
# tuned by `evobiped tune` from configs/reference-tuning/3d5-heading-on.ctl (structure kept; 22 numbers tuned: Const leaves and tail initial.lateral_speed, neural.oscillators.8.u0, neural.oscillators.9.u0+neural.oscillators.10.u0, neural.oscillators.8.beta, neural.oscillators.9.beta+neural.oscillators.10.beta, neural.oscillators.8.w, neural.oscillators.9.w+neural.oscillators.10.w; ties 1:4,2:5,3:6,7:11,9:10)
# body 3d, seed 5, 100 generations x 32 candidates, sigma 0.1, 25 s walks, 3201 evaluations, 122.2 s wall
# tuning fitness: start 6093.741, best 7187.595 (objective: walk fitness + 100 per s survived - 200 per s and m/s outside [0.8, 1.4] m/s - 1500 per s and s of stride period off 1 s)
# energy penalty 0 per J of positive muscle work
# best walk (25 s): 30.34 m, 49 steps in 25.00 s (time_limit: time limit reached), 1.214 m/s, stride period 1.014 s
# constants kept (not tuned): [1.0]
# changed numbers (structure file -> tuned):
#   f0[2] -4.853927426131145 -> -5.363939691727793
#   f0[7] 0.19013943991746932 -> 0.16175171613359066
#   f14[1]=f22[1] 1.717565259776526 -> 1.8507323037418022
#   f16[2] -1.040431377933765 -> -1.1178012280900598
#   f16[7] 0.3225395585056311 -> 0.2678895224690822
#   f18[8]=-f20[8] 0.000001 -> -0.093384268461358
#   f18[11]=-f20[11] 0.000001 -> -0.08140347749520567
#   f18[14]=-f20[14] 4.81885759572485 -> 4.040937147000834
#   f18[17]=-f20[17] 0.5280393751039104 -> 0.5216416319843165
#   f18[19]=f20[19] -0.4162844926210548 -> -0.4124918115338075
#   f18[25]=f20[25] 1.541188520737793 -> 1.500539872700284
#   f18[31]=-f20[31] 0.32797696829831097 -> 0.41144452170276485
#   f18[42]=-f20[42] 0.6226672535376707 -> 0.6736718968390857
#   f18[44]=f20[44] 0.06255868681204299 -> 0.09436220691142208
#   f18[49]=-f20[49] 0.24184779576648113 -> 0.27063863526463505
#   initial.lateral_speed -0.05130865970190576 -> -0.12400689455272755
#   neural.oscillators.8.u0 4.1057928814722855 -> 4.53483785672878
#   neural.oscillators.9.u0+neural.oscillators.10.u0 1.147663492922585 -> 1.1081652682110752
#   neural.oscillators.8.beta -0.11181008904176101 -> -0.015562422092488828
#   neural.oscillators.9.beta+neural.oscillators.10.beta 0.5080527080196161 -> 0.584409659295826
#   neural.oscillators.8.w 0.413634962046397 -> 0.48740716088590674
#   neural.oscillators.9.w+neural.oscillators.10.w 0.5827102494050111 -> 0.5873220561833361
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = -5.36394*(r1y + r2y) - 0.161752*(dr1y + dr2y)
f0 = (- (* -5.363939691727793 (+ r1y r2y)) (* 0.16175171613359066 (+ dr1y dr2y)))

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

# f14 = 1.85073*(ay_r - ay_l)
f14 = (* 1.8507323037418022 (- ay_r ay_l))

# f16 = -1.1178*(r1x + r2x) - 0.26789*(dr1x + dr2x)
f16 = (- (* -1.1178012280900598 (+ r1x r2x)) (* 0.2678895224690822 (+ dr1x dr2x)))

# f18 = s_r*(-0.0933843*r1z + (-0.0814035)*dr1z + 4.04094*r1x + 0.521642*dr1x + (-0.412492)) + (1 - s_r)*(1.50054*(0.411445*(dgy*cos(r1z) - dgx*sin(r1z)) - 0.673672*ax_l - 0.0943622 - ax_r - 0.270639*dax_r))
f18 = (+ (* s_r (+ (+ (+ (+ (* -0.093384268461358 r1z) (* -0.08140347749520567 dr1z)) (* 4.040937147000834 r1x)) (* 0.5216416319843165 dr1x)) -0.4124918115338075)) (* (- 1.0 s_r) (* 1.500539872700284 (- (- (- (- (* 0.41144452170276485 (- (* dgy (cos r1z)) (* dgx (sin r1z)))) (* 0.6736718968390857 ax_l)) 0.09436220691142208) (* 1.0 ax_r)) (* 0.27063863526463505 dax_r)))))

# f20 = s_l*(0.0933843*r1z + 0.0814035*dr1z + (-4.04094)*r1x + (-0.521642)*dr1x + (-0.412492)) + (1 - s_l)*(1.50054*(-0.411445*(dgy*cos(r1z) - dgx*sin(r1z)) - (-0.673672)*ax_r - 0.0943622 - (-1)*ax_l - (-0.270639)*dax_l))
f20 = (+ (* s_l (+ (+ (+ (+ (* 0.093384268461358 r1z) (* 0.08140347749520567 dr1z)) (* -4.040937147000834 r1x)) (* -0.5216416319843165 dr1x)) -0.4124918115338075)) (* (- 1.0 s_l) (* 1.500539872700284 (- (- (- (- (* -0.41144452170276485 (- (* dgy (cos r1z)) (* dgx (sin r1z)))) (* -0.6736718968390857 ax_r)) 0.09436220691142208) (* -1.0 ax_l)) (* -0.27063863526463505 dax_l)))))

# f22 = 1.85073*(ay_l - ay_r)
f22 = (* 1.8507323037418022 (- ay_l ay_r))

[initial]
forward_speed = 1.2
lateral_speed = -0.12400689455272755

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
beta = -0.015562422092488828
tau = 0.0444
tau_prime = 0.533
u0 = 4.53483785672878
w = 0.48740716088590674

[[neural.oscillators]]
beta = 0.584409659295826
tau = 0.0444
tau_prime = 0.533
u0 = 1.1081652682110752
w = 0.5873220561833361

[[neural.oscillators]]
beta = 0.584409659295826
tau = 0.0444
tau_prime = 0.533
u0 = 1.1081652682110752
w = 0.5873220561833361

[[neural.oscillators]]
beta = 2.5
tau = 0.0444
tau_prime = 0.533
u0 = 5.5
w = 2.0

[walk]
stop_after_steps = 0
