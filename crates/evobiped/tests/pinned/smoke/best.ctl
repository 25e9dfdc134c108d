# evobiped controller v1
# body: planar
# best of evobiped evolve: seed 7, generation 2, fitness 3.804304664007199, steps 0, distance 0.3804304664007199 m
# run hash 50c62022594dc329
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = H(r13x)
f0 = (H r13x)

# f2 = K(H(dr1y) - (dr12x - n20)) - (H(dr1y) - H(dr16z))
f2 = (- (K (- (H dr1y) (- dr12x n20))) (- (H dr1y) (H dr16z)))

# f4 = K(dr17y)
f4 = (K dr17y)

# f6 = K(n22 - r2x) - (H(r14y) - K(r1y))
f6 = (- (K (- n22 r2x)) (- (H r14y) (K (K r1y))))

# f8 = dr13z*(n10 + r7y)*(r2y + n15) - H(dr13z*r8y*(r2y + n15))
f8 = (- (* (* dr13z (+ n10 r7y)) (+ r2y n15)) (H (* (* dr13z r8y) (+ r2y n15))))

# f10 = dgz + 1
f10 = (+ dgz (H (K r17y)))

# f12 = (dax_l + n17)*(day_r + gz)*(dgz*dr16z - H(gx))
f12 = (* (* (+ dax_l n17) (+ day_r gz)) (- (* dgz dr16z) (K (H gx))))

# f14 = dr11x
f14 = dr11x

# f16 = K(r7z)
f16 = (K r7z)

# f18 = r1z - H(r11z) + (r11x - r12y)
f18 = (+ (- r1z (H r11z)) (- r11x r12y))

# f20 = r16y - ay_r
f20 = (- r16y ay_r)

# f22 = H(n10*r1x*r12y - (n7 + r2x))
f22 = (H (- (* (* n10 r1x) r12y) (+ n7 r2x)))

[walk]
seconds = 0.5
stop_after_steps = 8
dt = 0.0005

[walk.fitness]
distance = 10.0
steps = 100.0
time = 0.0
energy = 0.0

[walk.objective]
kind = "paper"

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
