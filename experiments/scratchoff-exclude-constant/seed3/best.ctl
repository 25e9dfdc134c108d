# evobiped controller v1
# body: planar
# best of evobiped evolve: seed 3, generation 141, fitness 5476.814399897796, steps 50, distance 27.971850116898068 m
# run hash 776aa13206540a97
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = n5 + (K(H(1.15378*r5y + K(r5y + n5)) + 1.15378*r5y) + 0.844011*(1.15378*(H(1.15378*r5y + K(r5y + n5)) + (0.842857 + K(n21)))) + (r5y + n5))
f0 = (+ n5 (+ (+ (K (+ (H (+ (* 1.1537762963801448 r5y) (K (+ r5y n5)))) (* 1.1537762963801448 r5y))) (* 0.8440112282034204 (* 1.1537762963801448 (+ (H (+ (* 1.1537762963801448 r5y) (K (+ r5y n5)))) (+ 0.8428571352295607 (K n21)))))) (+ r5y n5)))

# f2 = 2.54296*(K(dr11y)*(0.161628*dr15y + (r1z + r2z + (K(dr8x) - 1))) - 0.161628*(-0.485672 + (dr13y + H(ax_r)) + K(ay_r*(dr13y + r12z)))) + 0.00220269
f2 = (+ (* 2.5429575171378462 (- (* (K (K dr11y)) (+ (* (K 0.16162764303460836) (* dr15y (H (K (K dr11y))))) (+ (+ r1z r2z) (- (K dr8x) (H (K (K dr11y))))))) (* (K (K (K 0.16162764303460836))) (+ (+ -0.48567221026145896 (+ dr13y (H ax_r))) (K (* (+ ay_r 0.0) (+ dr13y r12z))))))) 0.002202692722865232)

# f4 = 0.372815*(0.158295*(r5y + day_l)) + (-0.000524353)
f4 = (+ (* 0.37281536793479686 (* (* 0.1582948177930284 (+ r5y day_l)) (H (H (* (H dr16y) (H (* (+ r5y day_l) az_r))))))) -0.0005243531162617554)

# f6 = n6 + 1.30328*(1.08189 + H(n6)) + n6
f6 = (+ (* (H (H n6)) (+ n6 (* 1.3032756519846136 (+ 1.081885083374758 (H n6))))) n6)

# f8 = 2.54296*(K(dr7y)*(0.161628*dr17y + (-r1z + (-r2z) + (K(dr12x) - 1))) - 0.161628*(-0.485672 + (dr9y + H(-ax_l)) + K(ay_l*(dr9y + r8z)))) + 0.00220269
f8 = (+ (* 2.5429575171378462 (- (* (K (K dr7y)) (+ (* (K 0.16162764303460836) (* dr17y (H (K (K dr7y))))) (+ (+ (- 0.0 r1z) (- 0.0 r2z)) (- (K dr12x) (H (K (K dr7y))))))) (* (K (K (K 0.16162764303460836))) (+ (+ -0.48567221026145896 (+ dr9y (H (- 0.0 ax_l)))) (K (* (+ ay_l 0.0) (+ dr9y r8z))))))) 0.002202692722865232)

# f10 = 0.372815*(0.158295*(r5y + day_r)) + (-0.000524353)
f10 = (+ (* 0.37281536793479686 (* (* 0.1582948177930284 (+ r5y day_r)) (H (H (* (H dr14y) (H (* (+ r5y day_r) (- 0.0 az_l)))))))) -0.0005243531162617554)

# f12 = n12 + 1.30328*(1.08189 + H(n12)) + n12
f12 = (+ (* (H (H n12)) (+ n12 (* 1.3032756519846136 (+ 1.081885083374758 (H n12))))) n12)

# f14 = 5.18259*n10
f14 = (* 5.182586749793955 n10)

# f16 = (n9 + n9)*(-0.8411 - n9)
f16 = (* (+ n9 n9) (* (H 0.05081240665102471) (- -0.841100030356734 n9)))

# f18 = 1.67553*(1.67553*dr1y*1.67553)
f18 = (* 1.6755255022493036 (* (* 1.6755255022493036 dr1y) 1.6755255022493036))

# f20 = 1.67553*(1.67553*dr1y*1.67553)
f20 = (* 1.6755255022493036 (* (* 1.6755255022493036 dr1y) 1.6755255022493036))

# f22 = 5.18259*n4
f22 = (* 5.182586749793955 n4)

[walk]
seconds = 20.0
stop_after_steps = 0
dt = 0.0005

[walk.fitness]
distance = 10.0
steps = 100.0
time = 0.0
energy = 0.0

[walk.objective]
kind = "forward"
step = 100.0
min_progress = 0.3
distance = 10.0
time = 10.0
speed_min = 0.8
speed_max = 1.4
speed = 100.0
speed_over = 250.0
energy = 0.0
survival = 0.0

[walk.fall]
min_pelvis_height = 0.65
max_trunk_tilt = 1.0
non_foot_contact = true

[walk.steps]
min_air_time = 0.1
min_step_length = 0.05
confirm_time = 0.2

[walk.assist]
roll = 0.0
roll_damping = 0.0
yaw = 0.0
yaw_damping = 0.0
