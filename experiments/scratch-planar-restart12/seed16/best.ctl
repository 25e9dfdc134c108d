# evobiped controller v1
# body: planar
# best of evobiped evolve: seed 16, generation 221, fitness 1364.2105000031604, steps 15, distance 5.276205039778748 m
# run hash 9b01c2a848eb252d
# scored over the run's horizon then, 8 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = (-42.7527*H(s_l) + H(-42.7527*(-42.7527*(dr5y + day_r)))*(1 + H(dr5y + s_l)*H(dr5y + s_l)))*(dr5y + s_l)
f0 = (* (+ (* -42.75265615676806 (H s_l)) (* (H (* -42.75265615676806 (* -42.75265615676806 (+ dr5y day_r)))) (+ (H (H (* -42.75265615676806 (K (* -42.75265615676806 (H day_r)))))) (* (H (+ dr5y s_l)) (H (+ dr5y s_l)))))) (+ dr5y s_l))

# f2 = -dr1y
f2 = (+ (* (* (* (+ (K (* (K (* (- dr1y dr1y) (+ dr1y dr1y))) (+ dr1y dr1y))) (H (* (- dr1y dr1y) (H (+ dr1y dr1y))))) (+ dr1y dr1y)) (* (- dr1y dr1y) (H (K (- dr1y dr1y))))) (- dr1y dr1y)) (- (* (- dr1y dr1y) (+ (* (+ (+ dr1y dr1y) dr1y) (* -47.21865337171437 dr1y)) dr1y)) dr1y))

# f4 = -1*(K(-5.74422*K(-5.74422*K(r17y))) + (K(r17y) - (-5.74422) + H(n7 - (-5.74422))) + H(n7 - (-5.74422)))
f4 = (* -1.0 (+ (+ (K (* -5.74422387511831 (K (* -5.74422387511831 (K r17y))))) (+ (- (K (K r17y)) -5.74422387511831) (H (- n7 -5.74422387511831)))) (H (- n7 -5.74422387511831))))

# f6 = -1*(dr13y + r13y + (dr13y*H(1 - n9) + 1))
f6 = (+ (* -1.0 (+ (* (+ dr13y r13y) (H (K (H (H r13y))))) (+ (* dr13y (H (- (K (H (H r13y))) n9))) (H (H (+ n9 dr13y)))))) 0.0)

# f8 = -dr1y
f8 = (+ (* (* (* (+ (K (* (K (* (- dr1y dr1y) (+ dr1y dr1y))) (+ dr1y dr1y))) (H (* (- dr1y dr1y) (H (+ dr1y dr1y))))) (+ dr1y dr1y)) (* (- dr1y dr1y) (H (K (- dr1y dr1y))))) (- dr1y dr1y)) (- (* (- dr1y dr1y) (+ (* (+ (+ dr1y dr1y) dr1y) (* -47.21865337171437 dr1y)) dr1y)) dr1y))

# f10 = -1*(K(-5.74422*K(-5.74422*K(r15y))) + (K(r15y) - (-5.74422) + H(n13 - (-5.74422))) + H(n13 - (-5.74422)))
f10 = (* -1.0 (+ (+ (K (* -5.74422387511831 (K (* -5.74422387511831 (K r15y))))) (+ (- (K (K r15y)) -5.74422387511831) (H (- n13 -5.74422387511831)))) (H (- n13 -5.74422387511831))))

# f12 = -1*(dr9y + r9y + (dr9y*H(1 - n3) + 1))
f12 = (+ (* -1.0 (+ (* (+ dr9y r9y) (H (K (H (H r9y))))) (+ (* dr9y (H (- (K (H (H r9y))) n3))) (H (H (+ n3 dr9y)))))) 0.0)

# f14 = n9
f14 = n9

# f16 = 0
f16 = (+ 0.0 0.0)

# f18 = 0
f18 = (* (+ (* 0.0 (* n4 0.0)) (* (+ (* (* r17y n4) (* n4 0.0)) (* r17y n4)) (* 2.0 n4))) 0.0)

# f20 = 0
f20 = (* (+ (* 0.0 (* n10 0.0)) (* (+ (* (* r15y n10) (* n10 0.0)) (* r15y n10)) (* 2.0 n10))) 0.0)

# f22 = n3
f22 = n3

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
