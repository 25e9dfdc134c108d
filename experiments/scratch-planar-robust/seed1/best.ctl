# evobiped controller v1
# body: planar
# best of evobiped evolve: seed 1, generation 237, fitness 3721.2458044244418, steps 33, distance 22.124580442444156 m
# run hash de4e6a1e2118b64a
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = H((H(8*(1.82664 - 11.0795*r5y) + (H(9.03272*r5y) + 11.0243*r5y)) + H(9.03272*r5y))*(8*(1.82664 - 11.0795*r5y) + (1 + 11.0243*r5y))) + H((10.7861*r5y + H(11.0243*r5y*0.000868369))*(11.0795*r5y))*(-0.00921354) - 11.0243*r5y*r5y
f0 = (- (+ (H (* (+ (H (+ (* 8.0 (- 1.826643754582087 (* 11.079465482873685 r5y))) (+ (H (* 9.032723850233968 r5y)) (* 11.024303979019079 r5y)))) (H (* 9.032723850233968 r5y))) (+ (* 8.0 (- 1.826643754582087 (* 11.079465482873685 r5y))) (+ (H 9.032723850233968) (* 11.024303979019079 r5y))))) (* (H (* (+ (* 10.786130010626025 r5y) (H (* (* 11.024303979019079 r5y) (* (* 10.229428051706371 -0.009213538192477642) -0.009213538192477642)))) (* 11.079465482873685 r5y))) -0.009213538192477642)) (* (* 11.024303979019079 r5y) r5y))

# f2 = (r16y - 1)*r9y - (0 - (-0.82191 + (r12y*r9y + (n17 - r13y))) + (n17 - r13y))
f2 = (- (* (- r16y (H (K (- (K (+ (+ (* r12y r9y) (- n17 r13y)) (K -0.8219098457989411))) (+ (* r12y r9y) (- n17 r13y)))))) r9y) (+ (- (K -0.8219098457989411) (+ -0.8219098457989411 (+ (+ (+ (* r12y r9y) (- n17 r13y)) (K -0.8219098457989411)) (- dr17y dr17y)))) (- n17 r13y)))

# f4 = 2*dgz + (2*dgz + (dgz + dgz) + (0.065341 + (dgz + dgz + (dgz + dgz) + 2*dgz)))
f4 = (+ (* 2.0 dgz) (+ (+ (* 2.0 dgz) (+ dgz dgz)) (+ 0.06534096354741525 (+ (+ (+ dgz dgz) (+ dgz dgz)) (* 2.0 dgz)))))

# f6 = dr2y - 1.43226 + (dr2y - 1.43226 + dr2y + (dr2y - 1.43226 + (dr2y - 1.43226 + dr2y + (dr2y + (dr2y - 1.43226 + (dr2y + dr2y + (dr2y + dr2y) + (dr2y + dr2y)))))))
f6 = (+ (- dr2y 1.4322636102298172) (+ (+ (- dr2y 1.4322636102298172) dr2y) (+ (- dr2y 1.4322636102298172) (+ (+ (- dr2y 1.4322636102298172) dr2y) (+ dr2y (+ (- dr2y 1.4322636102298172) (+ (+ (+ dr2y dr2y) (+ dr2y dr2y)) (+ dr2y dr2y))))))))

# f8 = (r14y - 1)*r13y - (0 - (-0.82191 + (r8y*r13y + (n16 - r9y))) + (n16 - r9y))
f8 = (- (* (- r14y (H (K (- (K (+ (+ (* r8y r13y) (- n16 r9y)) (K -0.8219098457989411))) (+ (* r8y r13y) (- n16 r9y)))))) r13y) (+ (- (K -0.8219098457989411) (+ -0.8219098457989411 (+ (+ (+ (* r8y r13y) (- n16 r9y)) (K -0.8219098457989411)) (- dr15y dr15y)))) (- n16 r9y)))

# f10 = 2*dgz + (2*dgz + (dgz + dgz) + (0.065341 + (dgz + dgz + (dgz + dgz) + 2*dgz)))
f10 = (+ (* 2.0 dgz) (+ (+ (* 2.0 dgz) (+ dgz dgz)) (+ 0.06534096354741525 (+ (+ (+ dgz dgz) (+ dgz dgz)) (* 2.0 dgz)))))

# f12 = dr2y - 1.43226 + (dr2y - 1.43226 + dr2y + (dr2y - 1.43226 + (dr2y - 1.43226 + dr2y + (dr2y + (dr2y - 1.43226 + (dr2y + dr2y + (dr2y + dr2y) + (dr2y + dr2y)))))))
f12 = (+ (- dr2y 1.4322636102298172) (+ (+ (- dr2y 1.4322636102298172) dr2y) (+ (- dr2y 1.4322636102298172) (+ (+ (- dr2y 1.4322636102298172) dr2y) (+ dr2y (+ (- dr2y 1.4322636102298172) (+ (+ (+ dr2y dr2y) (+ dr2y dr2y)) (+ dr2y dr2y))))))))

# f14 = 1
f14 = (H (H (H (+ (H 0.07575104459565878) 0.5355974008229929))))

# f16 = dr7y + dr7y
f16 = (+ dr7y dr7y)

# f18 = 0
f18 = (* (* 0.25 0.0) 0.0)

# f20 = 0
f20 = (* (* 0.25 0.0) 0.0)

# f22 = 1
f22 = (H (H (H (+ (H 0.07575104459565878) 0.5355974008229929))))

[walk]
seconds = 20.0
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
