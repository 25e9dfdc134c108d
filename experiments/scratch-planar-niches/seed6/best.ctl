# evobiped controller v1
# body: planar
# best of evobiped evolve: seed 6, generation 97, fitness 2185.8967996457304, steps 23, distance 7.497280846421331 m
# run hash d973f38d1e801f68
# scored over the run's horizon then, 8 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = -1.14398*(H(n16) + H(H(H(n16) + 1) - (1 + (1 + (n13 - n17 - H(n16)))))) + (-0.138722)
f0 = (+ (* -1.1439757114953444 (+ (H n16) (H (- (H (+ (H n16) (H 0.800868261724636))) (+ (H (H (K (- n13 n17)))) (+ (H (H (H n16))) (- (- n13 n17) (K (H n16))))))))) -0.13872218565451788)

# f2 = n16 - r8y + n16*(gx*dr2y)*H(K(n15) - dr2y)*(H(dgz)*dr2y)*(n16 - r8y + 1.01214*(H(K(n15) - dr2y)*H(K(n15) - 1)))
f2 = (+ (- n16 r8y) (* (* (* (* n16 (* gx dr2y)) (H (- (K (K n15)) dr2y))) (* (H dgz) dr2y)) (+ (- n16 r8y) (* 1.012140063269305 (* (H (- (K (K n15)) dr2y)) (H (- (K n15) (H (H dgz)))))))))

# f4 = -1.09704*(H(-4.32447*(n7 + dr13y) + H(K(n2) + (dr5y + n18) + (r9y*n17 - (-17.9193) + (r5y + (-0.160536))))) + 7.20991) + (-0.00844587)
f4 = (+ (* -1.0970365979028551 (+ (H (+ (* -4.324469799986125 (+ n7 dr13y)) (H (+ (+ (K n2) (+ dr5y n18)) (+ (- (* r9y n17) -17.919314284689115) (+ r5y -0.16053603177919173)))))) (* -8.633321942299927 -0.8351259023261923))) -0.00844586529907404)

# f6 = n2 - 1.9262
f6 = (- n2 1.926195639474396)

# f8 = n17 - r12y + n17*(gx*dr2y)*H(K(n23) - dr2y)*(H(dgz)*dr2y)*(n17 - r12y + 1.01214*(H(K(n23) - dr2y)*H(K(n23) - 1)))
f8 = (+ (- n17 r12y) (* (* (* (* n17 (* gx dr2y)) (H (- (K (K n23)) dr2y))) (* (H dgz) dr2y)) (+ (- n17 r12y) (* 1.012140063269305 (* (H (- (K (K n23)) dr2y)) (H (- (K n23) (H (H dgz)))))))))

# f10 = -1.09704*(H(-4.32447*(n13 + dr9y) + H(K(n8) + (dr5y + n20) + (r13y*n16 - (-17.9193) + (r5y + (-0.160536))))) + 7.20991) + (-0.00844587)
f10 = (+ (* -1.0970365979028551 (+ (H (+ (* -4.324469799986125 (+ n13 dr9y)) (H (+ (+ (K n8) (+ dr5y n20)) (+ (- (* r13y n16) -17.919314284689115) (+ r5y -0.16053603177919173)))))) (* -8.633321942299927 -0.8351259023261923))) -0.00844586529907404)

# f12 = n8 - 1.9262
f12 = (- n8 1.926195639474396)

# f14 = 1.88372*(-8.40483*(K(n12 + 0.510498)*dr11y + 0.045848) + (K(r8y) - n19*n0 + r12y) + (K(n12 + 0.732478) + K(r12y)) + (-0.0668002)) + 0.129817
f14 = (+ (* 1.8837226636674302 (+ (+ (+ (* -8.404833050339406 (+ (* (K (+ n12 0.5104984663125388)) dr11y) 0.045847977079697)) (+ (- (K r8y) (* n19 n0)) r12y)) (+ (K (+ n12 0.7324777226464745)) (K r12y))) -0.06680024153571637)) 0.12981664934363543)

# f16 = 0.783092*(r15y - r12y - r12y + (-0.350382)) + 0.0655642
f16 = (+ (* 0.7830918703584397 (+ (- (- r15y r12y) r12y) -0.35038197890962)) 0.06556415688847579)

# f18 = 0.5*(n13*n12 - (n20 + r1y)) + (n20 + r1y - (-1)*H(n16 + n0))
f18 = (+ (* 0.5 (- (* n13 n12) (+ n20 r1y))) (- (+ n20 r1y) (* -1.0 (H (+ n16 n0)))))

# f20 = 0.5*(n7*n6 - (n18 + r1y)) + (n18 + r1y - (-1)*H(n17 + n0))
f20 = (+ (* 0.5 (- (* n7 n6) (+ n18 r1y))) (- (+ n18 r1y) (* -1.0 (H (+ n17 n0)))))

# f22 = 1.88372*(-8.40483*(K(n6 + 0.510498)*dr7y + 0.045848) + (K(r12y) - n21*n0 + r8y) + (K(n6 + 0.732478) + K(r8y)) + (-0.0668002)) + 0.129817
f22 = (+ (* 1.8837226636674302 (+ (+ (+ (* -8.404833050339406 (+ (* (K (+ n6 0.5104984663125388)) dr7y) 0.045847977079697)) (+ (- (K r12y) (* n21 n0)) r8y)) (+ (K (+ n6 0.7324777226464745)) (K r8y))) -0.06680024153571637)) 0.12981664934363543)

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
