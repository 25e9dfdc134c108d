# evobiped controller v1
# body: 3d
# best of evobiped evolve: seed 2, generation 75, fitness 498.38762123103976, steps 5, distance 1.0883591404345472 m
# run hash c75c349e9ce86bca
# scored over the run's horizon then, 4 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = K(r16z)
f0 = (K (K r16z))

# f2 = H(n5)*(-0.418326) - K(K(H(dr2z) - H(n5)) - H(dr2z) - 0.5*dr1z*(-0.418326)) - dr2z
f2 = (- (- (* (H n5) -0.41832635427188336) (K (- (- (K (- (H dr2z) (H n5))) (H dr2z)) (* (* 0.5 dr1z) -0.41832635427188336)))) dr2z)

# f4 = (-(dr2x + r5x))*(dr2x*H(dr5x))*(H(dax_r) + (r1z + (K(n17) + (dr2x*H(dr5x) - ax_l*r1z)) + dr8y*n15*(H(dr5x) + ax_l*r1z))) - K(r14y)*(H(dr5x) + ax_l*r1z)
f4 = (- (* (* (- (* 0.0 (- -8.0 (K r5x))) (+ dr2x r5x)) (* dr2x (H dr5x))) (+ (K (H dax_r)) (+ (+ r1z (+ (K n17) (- (* dr2x (H dr5x)) (* ax_l r1z)))) (* (* dr8y n15) (+ (H dr5x) (* ax_l r1z)))))) (* (K r14y) (+ (H dr5x) (* ax_l r1z))))

# f6 = 1
f6 = (+ (H (H (H (H (+ dgx 0.0))))) 0.0)

# f8 = H(n11)*(-0.418326) - K(K(H(-dr2z) - H(n11)) - H(-dr2z) - 0.5*(-dr1z)*(-0.418326)) - (-dr2z)
f8 = (- (- (* (H n11) -0.41832635427188336) (K (- (- (K (- (H (- 0.0 dr2z)) (H n11))) (H (- 0.0 dr2z))) (* (* 0.5 (- 0.0 dr1z)) -0.41832635427188336)))) (- 0.0 dr2z))

# f10 = (-(-dr2x + (-r5x)))*((-dr2x)*H(-dr5x))*(H(-dax_l) + (-r1z + (K(n16) + ((-dr2x)*H(-dr5x) - (-ax_r)*(-r1z))) + dr12y*n23*(H(-dr5x) + (-ax_r)*(-r1z)))) - K(r16y)*(H(-dr5x) + (-ax_r)*(-r1z))
f10 = (- (* (* (- (* 0.0 (- -8.0 (K (- 0.0 r5x)))) (+ (- 0.0 dr2x) (- 0.0 r5x))) (* (- 0.0 dr2x) (H (- 0.0 dr5x)))) (+ (K (H (- 0.0 dax_l))) (+ (+ (- 0.0 r1z) (+ (K n16) (- (* (- 0.0 dr2x) (H (- 0.0 dr5x))) (* (- 0.0 ax_r) (- 0.0 r1z))))) (* (* dr12y n23) (+ (H (- 0.0 dr5x)) (* (- 0.0 ax_r) (- 0.0 r1z))))))) (* (K r16y) (+ (H (- 0.0 dr5x)) (* (- 0.0 ax_r) (- 0.0 r1z)))))

# f12 = 1
f12 = (+ (H (H (H (H (+ dgx 0.0))))) 0.0)

# f14 = H(n9) + 1 + (r5x + (H(n9) + 1 + (r5x + 1)))
f14 = (+ (+ (H n9) (H (H n9))) (+ r5x (+ (+ (H n9) (H (H n9))) (+ r5x (H (K (* -0.5 (+ (H n9) r9y))))))))

# f16 = K(ay_r)
f16 = (K (K ay_r))

# f18 = dr2x - r16z - (dr2x - r16z)*((dr14z - 0.191336 - (n23 - n13)*(dr2x - r16z + dr1z*n19) - dr8y*0.256379)*(r11x + r12y))
f18 = (- (* (- dr2x r16z) (H (* (* (* 0.0 r7x) (* dr16x (* (- (- r7y r17y) r7y) (K (* dr1z n19))))) (+ r11x r12y)))) (* (- dr2x r16z) (* (- (- (- dr14z 0.19133620756567038) (* (- n23 n13) (+ (- dr2x r16z) (* dr1z n19)))) (* dr8y 0.2563785574941573)) (+ r11x r12y))))

# f20 = -dr2x - r14z - (-dr2x - r14z)*((dr16z - 0.191336 - (n15 - n7)*(-dr2x - r14z + (-dr1z)*n21) - dr12y*0.256379)*(r7x + r8y))
f20 = (- (* (- (- 0.0 dr2x) r14z) (H (* (* (* 0.0 r11x) (* dr14x (* (- (- r11y r15y) r11y) (K (* (- 0.0 dr1z) n21))))) (+ r7x r8y)))) (* (- (- 0.0 dr2x) r14z) (* (- (- (- dr16z 0.19133620756567038) (* (- n15 n7) (+ (- (- 0.0 dr2x) r14z) (* (- 0.0 dr1z) n21)))) (* dr12y 0.2563785574941573)) (+ r7x r8y))))

# f22 = H(n3) + 1 + (-r5x + (H(n3) + 1 + (-r5x + 1)))
f22 = (+ (+ (H n3) (H (H n3))) (+ (- 0.0 r5x) (+ (+ (H n3) (H (H n3))) (+ (- 0.0 r5x) (H (K (* -0.5 (+ (H n3) r13y))))))))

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
