# evobiped controller v1
# body: planar
# best of evobiped evolve: seed 1, generation 132, fitness 1293.253921737467, steps 12, distance 6.4444454520617 m
# run hash bc8c2d48b23f2516
# scored over the run's horizon then, 8 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = H(-12.9783*K(r15y - r9y)) + 2
f0 = (+ (H (* -12.97825528171821 (K (- r15y r9y)))) (K 2.0))

# f2 = r13y*(-1.46721) - n5 + (-0.39232)
f2 = (* (+ (* (* (+ (- (* r13y (+ -0.8611821719639972 -0.6060285834401129)) n5) -0.39232013820985306) (H (H (H (H (H r13y)))))) (H (H (H (H r13y))))) 0.0) (H (H (* (+ (+ r13y 0.0) 0.0) (+ r13y (H (H (H (+ r13y 0.0)))))))))

# f4 = r8y*(dr9y - (H(n13*n21) + (-0.0308348))*(r8y + (-0.0308348)))
f4 = (+ (* (- r8y 0.0) (- dr9y (* (+ (H (* n13 n21)) -0.030834785320772527) (+ (- r8y 0.0) (+ (* 0.6597921424252322 (* 0.0 (* 0.0 (K -0.15746671590099037)))) -0.030834785320772527))))) 0.0)

# f6 = H(r2y) + (-0.397702)
f6 = (+ (H r2y) -0.3977017521826577)

# f8 = r9y*(-1.46721) - n11 + (-0.39232)
f8 = (* (+ (* (* (+ (- (* r9y (+ -0.8611821719639972 -0.6060285834401129)) n11) -0.39232013820985306) (H (H (H (H (H r9y)))))) (H (H (H (H r9y))))) 0.0) (H (H (* (+ (+ r9y 0.0) 0.0) (+ r9y (H (H (H (+ r9y 0.0)))))))))

# f10 = r12y*(dr13y - (H(n7*n19) + (-0.0308348))*(r12y + (-0.0308348)))
f10 = (+ (* (- r12y 0.0) (- dr13y (* (+ (H (* n7 n19)) -0.030834785320772527) (+ (- r12y 0.0) (+ (* 0.6597921424252322 (* 0.0 (* 0.0 (K -0.15746671590099037)))) -0.030834785320772527))))) 0.0)

# f12 = H(r2y) + (-0.397702)
f12 = (+ (H r2y) -0.3977017521826577)

# f14 = dr8y + (-8*gx + (-8)*gx) + 2*(dr8y + (-8)*gx) + (-8*gx + (gx + gx)*gx)
f14 = (+ (+ (+ dr8y (+ (* -8.0 gx) (* -8.0 gx))) (* 2.0 (+ dr8y (* -8.0 gx)))) (+ (* -8.0 gx) (* (+ gx gx) gx)))

# f16 = H(n22)
f16 = (H n22)

# f18 = 0.196354
f18 = (K (* 0.504616034150976 (+ (K 0.19455745852496198) (K 0.19455745852496198))))

# f20 = 0.196354
f20 = (K (* 0.504616034150976 (+ (K 0.19455745852496198) (K 0.19455745852496198))))

# f22 = dr12y + (-8*gx + (-8)*gx) + 2*(dr12y + (-8)*gx) + (-8*gx + (gx + gx)*gx)
f22 = (+ (+ (+ dr12y (+ (* -8.0 gx) (* -8.0 gx))) (* 2.0 (+ dr12y (* -8.0 gx)))) (+ (* -8.0 gx) (* (+ gx gx) gx)))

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
survival = 1.0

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
