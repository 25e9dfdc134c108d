# evobiped controller v1
# body: 3d
# best of evobiped evolve: seed 2, generation 286, fitness 554.9332089714553, steps 5, distance 2.725320897145441 m
# run hash 563211f88c101dfc
# scored over the run's horizon then, 4 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = 0
f0 = (K (* (* (* 0.0 r16z) (* 0.5 0.0)) (* (* 0.0 (* 0.0 0.0)) (* 0.5 0.0))))

# f2 = H(n5)*(-0.418326) - K(H(n5)*(-0.418326)) - K(H(n5)*(-0.418326)) - dr2z
f2 = (- (- (- (- (* (K (H n5)) -0.41832635427188336) (K (* (H n5) -0.41832635427188336))) (K (* (H n5) -0.41832635427188336))) (K (- (K -0.41832635427188336) (H (H n5))))) dr2z)

# f4 = (K(ax_l*((dr2x + r5x)*K(ax_l*r1z))) - (dr2x + r5x))*(dr2x*H(dr5x))*(K(ax_l*((dr2x + r5x)*K(ax_l*r1z))) + (dr2x + (K(n17) + (dr2x - H(dr5x)*r1z)) + H(dax_r)*(dr2x - H(dr5x)*(H(dr5x) - n17)))) - K(r14y)*H(dr5x)
f4 = (- (* (* (- (K (* ax_l (* (+ dr2x r5x) (K (* ax_l r1z))))) (+ dr2x r5x)) (* dr2x (H dr5x))) (+ (K (* ax_l (* (+ dr2x r5x) (K (* ax_l r1z))))) (+ (+ dr2x (+ (K n17) (- dr2x (* (H dr5x) r1z)))) (* (H dax_r) (- (* dr2x (H (K dr5x))) (* (H dr5x) (- (H dr5x) n17))))))) (* (K r14y) (+ (+ (H dr5x) (* (* 0.0 (- (H dr5x) (H dr5x))) (* (+ dr2x r5x) (K (* ax_l r1z))))) (* (* 0.0 (- (H dr5x) (H dr5x))) (* 0.0 (- (H dr5x) (* ax_l r1z)))))))

# f6 = 1
f6 = (H (H (H (H (H (H (H (H 0.0))))))))

# f8 = H(n11)*(-0.418326) - K(H(n11)*(-0.418326)) - K(H(n11)*(-0.418326)) - (0 - dr2z)
f8 = (- (- (- (- (* (K (H n11)) -0.41832635427188336) (K (* (H n11) -0.41832635427188336))) (K (* (H n11) -0.41832635427188336))) (K (- (K -0.41832635427188336) (H (H n11))))) (- 0.0 dr2z))

# f10 = (K((0 - ax_r)*((0 - dr2x + (0 - r5x))*K((0 - ax_r)*(0 - r1z)))) - (0 - dr2x + (0 - r5x)))*((0 - dr2x)*H(0 - dr5x))*(K((0 - ax_r)*((0 - dr2x + (0 - r5x))*K((0 - ax_r)*(0 - r1z)))) + (0 - dr2x + (K(n16) + (0 - dr2x - H(0 - dr5x)*(0 - r1z))) + H(0 - dax_l)*(0 - dr2x - H(0 - dr5x)*(H(0 - dr5x) - n16)))) - K(r16y)*H(0 - dr5x)
f10 = (- (* (* (- (K (* (- 0.0 ax_r) (* (+ (- 0.0 dr2x) (- 0.0 r5x)) (K (* (- 0.0 ax_r) (- 0.0 r1z)))))) (+ (- 0.0 dr2x) (- 0.0 r5x))) (* (- 0.0 dr2x) (H (- 0.0 dr5x)))) (+ (K (* (- 0.0 ax_r) (* (+ (- 0.0 dr2x) (- 0.0 r5x)) (K (* (- 0.0 ax_r) (- 0.0 r1z)))))) (+ (+ (- 0.0 dr2x) (+ (K n16) (- (- 0.0 dr2x) (* (H (- 0.0 dr5x)) (- 0.0 r1z))))) (* (H (- 0.0 dax_l)) (- (* (- 0.0 dr2x) (H (K (- 0.0 dr5x)))) (* (H (- 0.0 dr5x)) (- (H (- 0.0 dr5x)) n16))))))) (* (K r16y) (+ (+ (H (- 0.0 dr5x)) (* (* 0.0 (- (H (- 0.0 dr5x)) (H (- 0.0 dr5x)))) (* (+ (- 0.0 dr2x) (- 0.0 r5x)) (K (* (- 0.0 ax_r) (- 0.0 r1z)))))) (* (* 0.0 (- (H (- 0.0 dr5x)) (H (- 0.0 dr5x)))) (* 0.0 (- (H (- 0.0 dr5x)) (* (- 0.0 ax_r) (- 0.0 r1z))))))))

# f12 = 1
f12 = (H (H (H (H (H (H (H (H 0.0))))))))

# f14 = r5x + 1
f14 = (+ r5x (H (H (+ n9 (K (H (+ (H (+ n9 n9)) (+ n9 n9))))))))

# f16 = ay_r*(ay_r*(n23*(ay_r*K(ay_r*ay_r)))*(ay_r*ay_r))
f16 = (* ay_r (* (* ay_r (* n23 (* ay_r (K (* ay_r ay_r))))) (* ay_r ay_r)))

# f18 = (dr2x - r16z)*H((r11x + r12y)*n13*(r11x + r12y)*((r11x + r12y)*n13*(r11x + (r11x + r12y)))) - (r11x + r12y)*((dr14z - 0.191336)*(r11x + r12y + (r11x + r12y)) - 0.191336*((r11x + r12y)*(r11x + r12y)*n13 + r11x))
f18 = (- (* (- dr2x r16z) (H (* (* (* (+ r11x r12y) n13) (+ r11x r12y)) (* (* (+ r11x r12y) n13) (+ r11x (+ r11x r12y)))))) (* (+ r11x r12y) (- (* (- dr14z 0.19133620756567038) (+ (+ r11x r12y) (+ r11x r12y))) (* 0.19133620756567038 (+ (* (* (+ r11x r12y) (+ r11x r12y)) n13) r11x)))))

# f20 = (0 - dr2x - r14z)*H((r7x + r8y)*n7*(r7x + r8y)*((r7x + r8y)*n7*(r7x + (r7x + r8y)))) - (r7x + r8y)*((dr16z - 0.191336)*(r7x + r8y + (r7x + r8y)) - 0.191336*((r7x + r8y)*(r7x + r8y)*n7 + r7x))
f20 = (- (* (- (- 0.0 dr2x) r14z) (H (* (* (* (+ r7x r8y) n7) (+ r7x r8y)) (* (* (+ r7x r8y) n7) (+ r7x (+ r7x r8y)))))) (* (+ r7x r8y) (- (* (- dr16z 0.19133620756567038) (+ (+ r7x r8y) (+ r7x r8y))) (* 0.19133620756567038 (+ (* (* (+ r7x r8y) (+ r7x r8y)) n7) r7x)))))

# f22 = 0 - r5x + 1
f22 = (+ (- 0.0 r5x) (H (H (+ n3 (K (H (+ (H (+ n3 n3)) (+ n3 n3))))))))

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
