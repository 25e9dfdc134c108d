# evobiped controller v1
# body: 3d
# best of evobiped evolve: seed 1, generation 257, fitness 587.7437639822782, steps 6, distance 1.5620436153653676 m
# run hash b667d27ff7034767
# scored over the run's horizon then, 4 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = H(gy*dr13y)
f0 = (H (* gy dr13y))

# f2 = -0.5*(dr11y + 0.883176 + (0.5*((n18 + (ay_r + r11y) + (dr2y - az_r))*(-0.25*(dr11y + 0.883176))) + (H(dr5z) + (dr2y - az_r)))*H(ay_r*n16))
f2 = (+ (* -0.5 (+ (+ dr11y 0.8831755235689547) (* (+ (* 0.5 (* (+ (+ n18 (+ ay_r r11y)) (- dr2y az_r)) (+ (* -0.25 (+ dr11y 0.8831755235689547)) 0.0))) (+ (H dr5z) (- dr2y az_r))) (H (* ay_r n16))))) 0.0)

# f4 = n15*r2z*(n15*r2z*(n15*r2z))*(n15*r2z*(n15*r2z))
f4 = (* (* (* n15 r2z) (* (* n15 r2z) (* n15 r2z))) (* (* n15 r2z) (* n15 r2z)))

# f6 = r7x*(K(H(r5y)*H(r5y))*r16z*(-1*(n9 - n8)*H(r1y)) + K(H(r5y)*H(daz_r)) + K(r5y)) + n9
f6 = (+ (* r7x (+ (+ (* (* (K (K (* (H r5y) (H r5y)))) r16z) (* (* -1.0 (+ (- n9 n8) 0.0)) (K (+ (H r1y) 0.0)))) (K (K (* (H r5y) (H daz_r))))) (K r5y))) n9)

# f8 = -0.5*(dr7y + 0.883176 + (0.5*((n20 + (ay_l + r7y) + (dr2y - (-az_l)))*(-0.25*(dr7y + 0.883176))) + (H(-dr5z) + (dr2y - (-az_l))))*H(ay_l*n17))
f8 = (+ (* -0.5 (+ (+ dr7y 0.8831755235689547) (* (+ (* 0.5 (* (+ (+ n20 (+ ay_l r7y)) (- dr2y (- 0.0 az_l))) (+ (* -0.25 (+ dr7y 0.8831755235689547)) 0.0))) (+ (H (- 0.0 dr5z)) (- dr2y (- 0.0 az_l)))) (H (* ay_l n17))))) 0.0)

# f10 = n23*(-r2z)*(n23*(-r2z)*(n23*(-r2z)))*(n23*(-r2z)*(n23*(-r2z)))
f10 = (* (* (* n23 (- 0.0 r2z)) (* (* n23 (- 0.0 r2z)) (* n23 (- 0.0 r2z)))) (* (* n23 (- 0.0 r2z)) (* n23 (- 0.0 r2z))))

# f12 = r11x*(K(H(r5y)*H(r5y))*r14z*(-1*(n3 - n2)*H(r1y)) + K(H(r5y)*H(-daz_l)) + K(r5y)) + n3
f12 = (+ (* r11x (+ (+ (* (* (K (K (* (H r5y) (H r5y)))) r14z) (* (* -1.0 (+ (- n3 n2) 0.0)) (K (+ (H r1y) 0.0)))) (K (K (* (H r5y) (H (- 0.0 daz_l)))))) (K r5y))) n3)

# f14 = n0
f14 = (* n0 (H 0.8530264499747562))

# f16 = 1
f16 = (- 1.0 (* -8.0 (+ (* -8.0 (+ (+ (* -8.0 (+ (* 2.0 0.0) 0.0)) 0.0) 0.0)) 0.0)))

# f18 = dr2y + (dr2y + (dr2y + n3))
f18 = (+ dr2y (+ dr2y (+ dr2y n3)))

# f20 = dr2y + (dr2y + (dr2y + n9))
f20 = (+ dr2y (+ dr2y (+ dr2y n9)))

# f22 = n0
f22 = (* n0 (H 0.8530264499747562))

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
roll = 2000.0
roll_damping = 200.0
yaw = 500.0
yaw_damping = 50.0
joints = 4000.0
joints_damping = 100.0
