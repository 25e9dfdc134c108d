# evobiped controller v1
# body: 3d
# best of evobiped evolve: seed 1, generation 162, fitness 230.76913552647812, steps 2, distance 1.3869135526479413 m
# run hash 083877494db14714
# scored over the run's horizon then, 4 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = 2*(n17 - dr2y + n17 + (n17 - dr2y + n17) + (n17 - dr2y))
f0 = (+ (* 2.0 (+ (+ (+ (- n17 dr2y) n17) (+ (- n17 dr2y) n17)) (- n17 dr2y))) 0.0)

# f2 = -1*H((dr16y + (-0.278049))*(-0.531102))
f2 = (+ (* (+ (* -1.0 (H (* (+ dr16y (* -1.0 (+ 0.38227415734943127 -0.10422565238999892))) (* -0.5311017236890305 (H (H (H dr16y))))))) 0.0) (H (H dr16y))) 0.0)

# f4 = -2
f4 = (+ (* 2.0 (* -1.0 (+ (H (* -1.0 (+ (+ 0.6025142384208948 0.3843479910691363) (* -1.0 -1.0)))) (H (H 0.3843479910691363))))) 0.0)

# f6 = dax_r*(K(dax_r)*K(dax_r))*((dax_r*(H(n19)*(K(dax_r)*dax_r*dr14z)) - H(n19))*(K(dax_r)*(K(dax_r)*(-1)*K(H(n19)*(K(dax_r)*dax_r*dr14z)))*dr14z))
f6 = (* (* dax_r (* (- (K dax_r) 0.0) (K dax_r))) (* (- (* dax_r (* (* (H n19) (H (K dax_r))) (* (* (K dax_r) dax_r) dr14z))) (H n19)) (* (* (K dax_r) (* (* (K dax_r) -1.0) (K (* (* (H n19) (H (K dax_r))) (* (* (K dax_r) dax_r) dr14z))))) dr14z)))

# f8 = -1*H((dr14y + (-0.278049))*(-0.531102))
f8 = (+ (* (+ (* -1.0 (H (* (+ dr14y (* -1.0 (+ 0.38227415734943127 -0.10422565238999892))) (* -0.5311017236890305 (H (H (H dr14y))))))) 0.0) (H (H dr14y))) 0.0)

# f10 = -2
f10 = (+ (* 2.0 (* -1.0 (+ (H (* -1.0 (+ (+ 0.6025142384208948 0.3843479910691363) (* -1.0 -1.0)))) (H (H 0.3843479910691363))))) 0.0)

# f12 = (-dax_l)*(K(-dax_l)*K(-dax_l))*(((-dax_l)*(H(n21)*(K(-dax_l)*(-dax_l)*dr16z)) - H(n21))*(K(-dax_l)*(K(-dax_l)*(-1)*K(H(n21)*(K(-dax_l)*(-dax_l)*dr16z)))*dr16z))
f12 = (* (* (- 0.0 dax_l) (* (- (K (- 0.0 dax_l)) 0.0) (K (- 0.0 dax_l)))) (* (- (* (- 0.0 dax_l) (* (* (H n21) (H (K (- 0.0 dax_l)))) (* (* (K (- 0.0 dax_l)) (- 0.0 dax_l)) dr16z))) (H n21)) (* (* (K (- 0.0 dax_l)) (* (* (K (- 0.0 dax_l)) -1.0) (K (* (* (H n21) (H (K (- 0.0 dax_l)))) (* (* (K (- 0.0 dax_l)) (- 0.0 dax_l)) dr16z))))) dr16z)))

# f14 = 0.5*(H(daz_l)*H(daz_l)*(n15*n15))*H(n15*n15)
f14 = (+ (* (+ (* 0.5 (* (* (K (K (H daz_l))) (K (K (H daz_l)))) (* n15 n15))) 0.0) (* (H (K n13)) (K (H (* n15 n15))))) 0.0)

# f16 = -2*(dax_r*H(dgy) - 1 - H(dgy) - 1)
f16 = (+ (* -2.0 (- (- (- (* dax_r (H dgy)) (H (H (H dgy)))) (H dgy)) (H (- (H (K dgy)) (H (H (- (K dgy) (H (H dgy))))))))) 0.0)

# f18 = -1*(K(dgy + daz_l) - (1 + r5z) + 1 - (1 + r5z) + 1) + (-1)*(H(1 + r5z) - (1 - (r5z - dax_r) + r5z) + 1)
f18 = (+ (* -1.0 (+ (- (+ (- (K (K (+ dgy daz_l))) (+ (K (H (+ 0.0 0.0))) r5z)) (H (H (H (- r5z dax_r))))) (+ (H (K (H (+ 0.0 0.0)))) r5z)) (H (H (K (H (+ (+ 0.0 0.0) 0.0))))))) (* -1.0 (+ (- (H (+ (H (H (K (+ dgy daz_l)))) r5z)) (+ (- (H (K r5z)) (- r5z dax_r)) r5z)) (+ (+ 0.0 0.0) (H (K (+ dgy daz_l)))))))

# f20 = -1*(K(-dgy + (-daz_r)) - (1 + (-r5z)) + 1 - (1 + (-r5z)) + 1) + (-1)*(H(1 + (-r5z)) - (1 - (-r5z - (-dax_l)) + (-r5z)) + 1)
f20 = (+ (* -1.0 (+ (- (+ (- (K (K (+ (- 0.0 dgy) (- 0.0 daz_r)))) (+ (K (H (+ 0.0 0.0))) (- 0.0 r5z))) (H (H (H (- (- 0.0 r5z) (- 0.0 dax_l)))))) (+ (H (K (H (+ 0.0 0.0)))) (- 0.0 r5z))) (H (H (K (H (+ (+ 0.0 0.0) 0.0))))))) (* -1.0 (+ (- (H (+ (H (H (K (+ (- 0.0 dgy) (- 0.0 daz_r))))) (- 0.0 r5z))) (+ (- (H (K (- 0.0 r5z))) (- (- 0.0 r5z) (- 0.0 dax_l))) (- 0.0 r5z))) (+ (+ 0.0 0.0) (H (K (+ (- 0.0 dgy) (- 0.0 daz_r))))))))

# f22 = 0.5*(H(-daz_r)*H(-daz_r)*(n23*n23))*H(n23*n23)
f22 = (+ (* (+ (* 0.5 (* (* (K (K (H (- 0.0 daz_r)))) (K (K (H (- 0.0 daz_r))))) (* n23 n23))) 0.0) (* (H (K n7)) (K (H (* n23 n23))))) 0.0)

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
max_pelvis_roll = 0.35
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
