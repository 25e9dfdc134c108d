# evobiped controller v1
# body: 3d
# best of evobiped evolve: seed 1, generation 134, fitness 425.03071344127153, steps 5, distance 1.7621926555102758 m
# run hash a99f9d6f2e671caf
# scored over the run's horizon then, 4 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = 4*(H(0.5*r9x)*r9x)*H(dr16x + K(dr2x))*H(4*r9x + K(dr2x) + K(4*(4*n19*r9x)))
f0 = (* (* (+ (* 4.0 (* (H (* 0.5 r9x)) r9x)) 0.0) (K (H (+ dr16x (K dr2x))))) (H (+ (+ (* 4.0 (* (H 0.0) r9x)) (K dr2x)) (K (* 4.0 (* (* 4.0 n19) r9x))))))

# f2 = 1 - (-8 - (ax_r + dr2y)) - (1 - K(dr8y) - K(dr2y)) + (-8)*H(K(dr2y)*n16 + ax_r) - K(dr1y - n8) - H(dr5z) + (0.484035 - (dr16y + n18) - (dr5y - dr5z) + (-8)*K(dr16y + n18) - 0.484035 - (-2*dr8y - (dr1y - n8) + K(dr13x) - 0.484035 - (-8) + H(dr5z)*(dax_r + (H(dr5z) - (dr5y - dr5z) - K(dr2y) + (-8)*K(dr16y + n18)))) + (r14x + K(dr2y) - (n13*dax_l*(n13*dr2y*(-8) - K(dr8y)) - K(-2*dr8y - (dr1y - n8))) + (r14x + dr5y - n8 + (-8 - K(dr8y)))))
f2 = (+ (- (- (+ (- (- (H (H (K dr2y))) (- -8.0 (+ ax_r dr2y))) (- (- (H (H dr5z)) (K dr8y)) (K dr2y))) (* -8.0 (H (+ (* (K dr2y) n16) ax_r)))) (K (- dr1y n8))) (H dr5z)) (+ (- (- (+ (- (- (K 0.4840351479519278) (+ dr16y n18)) (- dr5y dr5z)) (* -8.0 (K (+ dr16y n18)))) (K 0.4840351479519278)) (+ (- (- (+ (- (* -2.0 dr8y) (- dr1y n8)) (K dr13x)) (K 0.4840351479519278)) (* -8.0 (H (H (- (H dr7x) (K dr8y)))))) (* (H dr5z) (+ dax_r (+ (- (- (H dr5z) (- dr5y dr5z)) (K dr2y)) (* -8.0 (K (+ dr16y n18)))))))) (+ (- (+ r14x (K dr2y)) (- (* (* n13 dax_l) (- (* (* n13 dr2y) -8.0) (K dr8y))) (K (- (* -2.0 dr8y) (- dr1y n8))))) (+ (- (+ r14x dr5y) n8) (- (* -8.0 (H (H (- (H dr7x) (K dr8y))))) (K dr8y))))))

# f4 = ax_l*(0.5 - dr14z)*(((r1z - dr14z)*(r1z - dr14z) - (r1z + (0.5 - dr14z)))*(r1z - dr14z) - r1z)
f4 = (* (* ax_l (- 0.5 dr14z)) (- (* (- (* (- r1z dr14z) (- r1z dr14z)) (+ r1z (- 0.5 dr14z))) (- r1z dr14z)) (+ r1z 0.0)))

# f6 = 1
f6 = (H (H (K (H gx))))

# f8 = 1 - (-8 - (0 - ax_l + dr2y)) - (1 - K(dr12y) - K(dr2y)) + (-8)*H(K(dr2y)*n17 + (0 - ax_l)) - K(dr1y - n2) - H(0 - dr5z) + (0.484035 - (dr14y + n20) - (dr5y - (0 - dr5z)) + (-8)*K(dr14y + n20) - 0.484035 - (-2*dr12y - (dr1y - n2) + K(dr9x) - 0.484035 - (-8) + H(0 - dr5z)*(0 - dax_l + (H(0 - dr5z) - (dr5y - (0 - dr5z)) - K(dr2y) + (-8)*K(dr14y + n20)))) + (r16x + K(dr2y) - (n7*(0 - dax_r)*(n7*dr2y*(-8) - K(dr12y)) - K(-2*dr12y - (dr1y - n2))) + (r16x + dr5y - n2 + (-8 - K(dr12y)))))
f8 = (+ (- (- (+ (- (- (H (H (K dr2y))) (- -8.0 (+ (- 0.0 ax_l) dr2y))) (- (- (H (H (- 0.0 dr5z))) (K dr12y)) (K dr2y))) (* -8.0 (H (+ (* (K dr2y) n17) (- 0.0 ax_l))))) (K (- dr1y n2))) (H (- 0.0 dr5z))) (+ (- (- (+ (- (- (K 0.4840351479519278) (+ dr14y n20)) (- dr5y (- 0.0 dr5z))) (* -8.0 (K (+ dr14y n20)))) (K 0.4840351479519278)) (+ (- (- (+ (- (* -2.0 dr12y) (- dr1y n2)) (K dr9x)) (K 0.4840351479519278)) (* -8.0 (H (H (- (H dr11x) (K dr12y)))))) (* (H (- 0.0 dr5z)) (+ (- 0.0 dax_l) (+ (- (- (H (- 0.0 dr5z)) (- dr5y (- 0.0 dr5z))) (K dr2y)) (* -8.0 (K (+ dr14y n20)))))))) (+ (- (+ r16x (K dr2y)) (- (* (* n7 (- 0.0 dax_r)) (- (* (* n7 dr2y) -8.0) (K dr12y))) (K (- (* -2.0 dr12y) (- dr1y n2))))) (+ (- (+ r16x dr5y) n2) (- (* -8.0 (H (H (- (H dr11x) (K dr12y))))) (K dr12y))))))

# f10 = (0 - ax_r)*(0.5 - dr16z)*(((0 - r1z - dr16z)*(0 - r1z - dr16z) - (0 - r1z + (0.5 - dr16z)))*(0 - r1z - dr16z) - (0 - r1z))
f10 = (* (* (- 0.0 ax_r) (- 0.5 dr16z)) (- (* (- (* (- (- 0.0 r1z) dr16z) (- (- 0.0 r1z) dr16z)) (+ (- 0.0 r1z) (- 0.5 dr16z))) (- (- 0.0 r1z) dr16z)) (+ (- 0.0 r1z) 0.0)))

# f12 = 1
f12 = (H (H (K (H gx))))

# f14 = H(4*dr11z)
f14 = (H (* 4.0 dr11z))

# f16 = 0.5
f16 = (+ 0.5 0.0)

# f18 = 4*(5.11054*r2x + 4*(r2x + 5.11054*r2x))
f18 = (* 4.0 (+ (* 5.110536776506083 r2x) (* 4.0 (+ r2x (* 5.110536776506083 r2x)))))

# f20 = 4*(5.11054*(0 - r2x) + 4*(0 - r2x + 5.11054*(0 - r2x)))
f20 = (* 4.0 (+ (* 5.110536776506083 (- 0.0 r2x)) (* 4.0 (+ (- 0.0 r2x) (* 5.110536776506083 (- 0.0 r2x))))))

# f22 = H(4*dr7z)
f22 = (H (* 4.0 dr7z))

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
roll = 0.0
roll_damping = 0.0
yaw = 0.0
yaw_damping = 0.0
