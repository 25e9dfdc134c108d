# evobiped controller v1
# body: planar
# best of evobiped evolve: seed 3, generation 108, fitness 4011.85033663776, steps 45, distance 12.50032111548948 m
# run hash df0c30a6513b5a3c
# scored over the run's horizon then, 16 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = 0.988745*(1.74885*(H(r16y) + 1)) + 2
f0 = (+ (* 0.9887446326531742 (* 1.748854544909819 (+ (H r16y) (H 0.2748803818681135)))) (+ (H (* 1.748854544909819 (+ (H 0.2748803818681135) (H (K r1y))))) (H 0.4336241273161674)))

# f2 = -0.329381*(H(1 + n7 + (r12y + n0)*(r12y + dr12y*n7)) + dr12y*n7 - dr12y*r13y + H((H(n1) + dr12y*n7)*(day_r + dr2y))*(H((dr14y - n1)*(day_r + dr2y))*(dr12y*r13y))) + (-0.0766074)
f2 = (+ (* -0.32938074846969095 (+ (- (+ (H (+ (+ (H (H gx)) n7) (* (+ r12y n0) (+ r12y (* dr12y n7))))) (* dr12y n7)) (* dr12y r13y)) (* (H (* (+ (H n1) (* dr12y n7)) (+ day_r dr2y))) (* (H (* (- dr14y n1) (+ day_r dr2y))) (* dr12y r13y))))) -0.07660736995105846)

# f4 = -0.264492*(((-2.10338*(r1y + n22) - n13)*H(-1.40324 + n6 - (n23 - n12))*(-0.999039*(-1.40324 + n6) - n13) - K(r1y + n22))*H((-0.809458 + n6 - (r1y + n22))*(n9*dr14y) - (r1y + n22) - (H(-0.221774 + n6 - H(n13)) + n22))) + H((K(n22 + H(n13))*(r1y + n22 - n13) - K(r1y + n22))*(n9*dr14y) - K(r1y + n22))
f4 = (+ (* -0.2644915458742274 (* (- (* (* (- (* -2.1033824640093868 (+ r1y n22)) n13) (H (- (+ -1.4032377268501692 n6) (- n23 n12)))) (- (* -0.9990393339921501 (+ -1.4032377268501692 n6)) n13)) (K (+ r1y n22))) (H (- (- (* (- (+ -0.8094576094386485 n6) (+ r1y n22)) (* n9 dr14y)) (+ r1y n22)) (+ (H (- (+ -0.22177362002687437 n6) (H n13))) n22))))) (H (- (* (- (* (* (K (+ n22 (H n13))) (H (- (+ r1y n22) (+ r1y n22)))) (- (+ r1y n22) n13)) (K (+ r1y n22))) (* n9 dr14y)) (K (+ r1y n22)))))

# f6 = -127.464*H(s_r*K((K(s_r) + 0.294077 + H(dr1y))*K(s_r))) + (-4.12439*(K(s_r) + dr1y) + 0.294077 + H(dr1y))
f6 = (+ (* (* -127.46405741559207 (H (* s_r (K (* (+ (+ (K s_r) 0.2940773410287045) (H dr1y)) (K s_r)))))) (H (K s_r))) (+ (+ (* -4.124394711066936 (+ (K s_r) dr1y)) 0.2940773410287045) (H dr1y)))

# f8 = -0.329381*(H(1 + n13 + (r8y + n0)*(r8y + dr8y*n13)) + dr8y*n13 - dr8y*r9y + H((H(n1) + dr8y*n13)*(day_l + dr2y))*(H((dr16y - n1)*(day_l + dr2y))*(dr8y*r9y))) + (-0.0766074)
f8 = (+ (* -0.32938074846969095 (+ (- (+ (H (+ (+ (H (H gx)) n13) (* (+ r8y n0) (+ r8y (* dr8y n13))))) (* dr8y n13)) (* dr8y r9y)) (* (H (* (+ (H n1) (* dr8y n13)) (+ day_l dr2y))) (* (H (* (- dr16y n1) (+ day_l dr2y))) (* dr8y r9y))))) -0.07660736995105846)

# f10 = -0.264492*(((-2.10338*(r1y + n14) - n7)*H(-1.40324 + n12 - (n15 - n6))*(-0.999039*(-1.40324 + n12) - n7) - K(r1y + n14))*H((-0.809458 + n12 - (r1y + n14))*(n3*dr16y) - (r1y + n14) - (H(-0.221774 + n12 - H(n7)) + n14))) + H((K(n14 + H(n7))*(r1y + n14 - n7) - K(r1y + n14))*(n3*dr16y) - K(r1y + n14))
f10 = (+ (* -0.2644915458742274 (* (- (* (* (- (* -2.1033824640093868 (+ r1y n14)) n7) (H (- (+ -1.4032377268501692 n12) (- n15 n6)))) (- (* -0.9990393339921501 (+ -1.4032377268501692 n12)) n7)) (K (+ r1y n14))) (H (- (- (* (- (+ -0.8094576094386485 n12) (+ r1y n14)) (* n3 dr16y)) (+ r1y n14)) (+ (H (- (+ -0.22177362002687437 n12) (H n7))) n14))))) (H (- (* (- (* (* (K (+ n14 (H n7))) (H (- (+ r1y n14) (+ r1y n14)))) (- (+ r1y n14) n7)) (K (+ r1y n14))) (* n3 dr16y)) (K (+ r1y n14)))))

# f12 = -127.464*H(s_l*K((K(s_l) + 0.294077 + H(dr1y))*K(s_l))) + (-4.12439*(K(s_l) + dr1y) + 0.294077 + H(dr1y))
f12 = (+ (* (* -127.46405741559207 (H (* s_l (K (* (+ (+ (K s_l) 0.2940773410287045) (H dr1y)) (K s_l)))))) (H (K s_l))) (+ (+ (* -4.124394711066936 (+ (K s_l) dr1y)) 0.2940773410287045) (H dr1y)))

# f14 = 0.641319*(K(K(dr9y + dr9y)*(n0 + (n19 - r13y)) + H(day_r) + K(dr9y + r15y)*K(dr9y + r15y)) + K(dr9y + r15y)*(-0.91675*dr1y)*H(dr9y + dr9y)) + 0.153594
f14 = (+ (* 0.6413190020344317 (+ (K (+ (+ (* (K (+ dr9y dr9y)) (+ n0 (- n19 r13y))) (H day_r)) (* (K (K (+ dr9y r15y))) (K (+ dr9y r15y))))) (* (* (K (+ dr9y r15y)) (* -0.9167500963927343 dr1y)) (H (+ dr9y dr9y))))) 0.15359391633174133)

# f16 = H(n7)
f16 = (H n7)

# f18 = 0
f18 = (* 8.0 0.0)

# f20 = 0
f20 = (* 8.0 0.0)

# f22 = 0.641319*(K(K(dr13y + dr13y)*(n0 + (n21 - r9y)) + H(day_l) + K(dr13y + r17y)*K(dr13y + r17y)) + K(dr13y + r17y)*(-0.91675*dr1y)*H(dr13y + dr13y)) + 0.153594
f22 = (+ (* 0.6413190020344317 (+ (K (+ (+ (* (K (+ dr13y dr13y)) (+ n0 (- n21 r9y))) (H day_l)) (* (K (K (+ dr13y r17y))) (K (+ dr13y r17y))))) (* (* (K (+ dr13y r17y)) (* -0.9167500963927343 dr1y)) (H (+ dr13y dr13y))))) 0.15359391633174133)

[walk]
seconds = 16.0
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
