# evobiped controller v1
# body: planar
# best of evobiped evolve: seed 1, generation 37, fitness 442.4855956714829, steps 4, distance 2.483559567148114 m
# run hash 9c5766b8f78512ff
# scored over the run's horizon then, 4 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (walker::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = 2.11299*(r14y - (r5y*1.53705 + r14y)) + 0.583185
f0 = (+ (* 2.112991671742183 (- r14y (+ (* r5y 1.5370548874164998) r14y))) 0.5831846360843037)

# f2 = -0.263237*r9y + (-0.0151266)
f2 = (+ (* -0.26323728786106837 r9y) -0.015126646405664832)

# f4 = -32.8715*(n20*dr2y + n8) + 0.0146178
f4 = (+ (* -32.8714968167102 (+ (* n20 dr2y) n8)) 0.014617845473841574)

# f6 = 0.67072*(n11 - r2y) + 0.257141
f6 = (+ (* 0.670720402096842 (- n11 r2y)) 0.2571412146767807)

# f8 = -0.263237*r13y + (-0.0151266)
f8 = (+ (* -0.26323728786106837 r13y) -0.015126646405664832)

# f10 = -32.8715*(n18*dr2y + n2) + 0.0146178
f10 = (+ (* -32.8714968167102 (+ (* n18 dr2y) n2)) 0.014617845473841574)

# f12 = 0.67072*(n5 - r2y) + 0.257141
f12 = (+ (* 0.670720402096842 (- n5 r2y)) 0.2571412146767807)

# f14 = 2.44084*K((2.18184 + dr7y + 0.353088)*dr13y) + (-0.252496)
f14 = (+ (* 2.4408382315901096 (K (* (+ (+ 2.181841097563707 dr7y) 0.3530883077657192) dr13y))) -0.2524958790749123)

# f16 = 0.442167*(gz*s_r) + 0.456543
f16 = (+ (* 0.44216739875131517 (* gz s_r)) 0.45654265871227634)

# f18 = -0.391202
f18 = (+ (* 0.3167123647412352 (+ -0.06318998409616777 0.03780102411863777)) -0.38316130648171737)

# f20 = -0.391202
f20 = (+ (* 0.3167123647412352 (+ -0.06318998409616777 0.03780102411863777)) -0.38316130648171737)

# f22 = 2.44084*K((2.18184 + dr11y + 0.353088)*dr9y) + (-0.252496)
f22 = (+ (* 2.4408382315901096 (K (* (+ (+ 2.181841097563707 dr11y) 0.3530883077657192) dr9y))) -0.2524958790749123)

[walk]
seconds = 4.0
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
speed_min = 0.5
speed_max = 1.8
speed = 100.0
energy = 0.0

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
