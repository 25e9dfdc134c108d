# evobiped controller v1
# body: planar
# best of evobiped evolve: seed 1, generation 78, fitness 795.0037518747439, steps 7, distance 4.964875187474186 m
# run hash 402f4f89a6168515
# scored over the run's horizon then, 8 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = 0.34003*(-0.273064 + n20 + K(K(r1y)*n9 - K(-0.0131965 + n20))) + (-0.101512)
f0 = (+ (* 0.3400303092968595 (+ (+ -0.27306384196626543 n20) (K (- (* (K r1y) n9) (K (+ -0.013196460387203436 n20)))))) -0.10151196175933483)

# f2 = -3.03909*(K(n10*r17y + (day_r + r15y)) - K(dr13y - (n1 - n23))*(-0.293479*r11y)) + 0.0102728
f2 = (+ (* -3.0390911685437847 (- (K (+ (* n10 r17y) (+ day_r r15y))) (* (K (- dr13y (- n1 n23))) (* -0.29347943480206107 r11y)))) 0.010272838253576388)

# f4 = 2.81373*(r5y*day_l + 1.03701) + 1.00863
f4 = (+ (* 2.8137275567481104 (+ (* r5y day_l) 1.0370057704110731)) 1.0086309064223002)

# f6 = 0.555069*(-7.91369*(-2.38802*H(day_l)*(n21 - n0 + 0.0567134) + (H(n21) + dr16y))) + (-0.379801)
f6 = (+ (* 0.5550692642270548 (* -7.913690354189836 (+ (* (* -2.3880239921208637 (H day_l)) (+ (- n21 n0) 0.056713392199088816)) (+ (H n21) dr16y)))) -0.3798008257640074)

# f8 = -3.03909*(K(n4*r15y + (day_l + r17y)) - K(dr9y - (n1 - n15))*(-0.293479*r7y)) + 0.0102728
f8 = (+ (* -3.0390911685437847 (- (K (+ (* n4 r15y) (+ day_l r17y))) (* (K (- dr9y (- n1 n15))) (* -0.29347943480206107 r7y)))) 0.010272838253576388)

# f10 = 2.81373*(r5y*day_r + 1.03701) + 1.00863
f10 = (+ (* 2.8137275567481104 (+ (* r5y day_r) 1.0370057704110731)) 1.0086309064223002)

# f12 = 0.555069*(-7.91369*(-2.38802*H(day_r)*(n19 - n0 + 0.0567134) + (H(n19) + dr14y))) + (-0.379801)
f12 = (+ (* 0.5550692642270548 (* -7.913690354189836 (+ (* (* -2.3880239921208637 (H day_r)) (+ (- n19 n0) 0.056713392199088816)) (+ (H n19) dr14y)))) -0.3798008257640074)

# f14 = 0.612524*((1 - H(H(ay_l) - (n0 - n23)))*H(0.850493*day_r)) + (-0.655675)
f14 = (+ (* 0.6125239168318652 (* (- (K (H (H (- n0 n23)))) (H (- (H ay_l) (- n0 n23)))) (H (* 0.8504925665665979 day_r)))) -0.6556753390375276)

# f16 = 1.18403
f16 = (+ (* 1.2554648201174425 (K (+ (+ (H (+ 0.452752664983396 0.1925737701813306)) -0.18669712276617983) 0.30342722435246994))) -0.21798911019756426)

# f18 = 0.5*((gx + n20)*1.5)
f18 = (+ (* 0.5 (+ (* (+ gx n20) (+ (H (K (* -8.0 day_l))) (+ (* 0.5 (H (H n20))) 0.0))) 0.0)) 0.0)

# f20 = 0.5*((gx + n18)*1.5)
f20 = (+ (* 0.5 (+ (* (+ gx n18) (+ (H (K (* -8.0 day_r))) (+ (* 0.5 (H (H n18))) 0.0))) 0.0)) 0.0)

# f22 = 0.612524*((1 - H(H(ay_r) - (n0 - n15)))*H(0.850493*day_l)) + (-0.655675)
f22 = (+ (* 0.6125239168318652 (* (- (K (H (H (- n0 n15)))) (H (- (H ay_r) (- n0 n15)))) (H (* 0.8504925665665979 day_l)))) -0.6556753390375276)

[walk]
seconds = 8.0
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
