# evobiped controller v1
# body: 3d
# best of evobiped evolve: seed 5, generation 264, fitness 443.44198499987067, steps 4, distance 2.3046984999872144 m
# run hash 66e1d6f7f3af46a8
# scored over the run's horizon then, 4 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = H(H(r1y)*H(r1y)*(H(r1y)*H(r1y)))*(H(r1y)*H(r1y)) + H(r1y)
f0 = (+ (* (K (* (K (- (H r1y) (H r1y))) (+ (- -0.2256034072384879 (- -0.245152143296945 (K r1y))) -0.2256034072384879))) (- r1y n6)) (+ (* (H (* (* (K (H r1y)) (H r1y)) (* (H r1y) (H r1y)))) (* (H r1y) (H r1y))) (K (H r1y))))

# f2 = -0.0519329 + H(n0) + (-11.7933) + H(-11.7933*H(n0))
f2 = (+ (+ (+ -0.05193286375206102 (H n0)) -11.793343151793994) (H (* -11.793343151793994 (H n0))))

# f4 = dr13x*(dr14z*dr13x)
f4 = (* dr13x (* dr14z dr13x))

# f6 = H(r17y) - (-(-(0.65026*dax_l - H(r17y) - 0.65026)*(H(r17y) - (dax_l*r11x + (n7 + K(r12y - n8))))) - 0.699677*(H(r17y) - (n7 + r5x - H(r17y)) - (0.65026*(r12y - H(r17y)) - (H(r17y) + 0.182428) - H(r17y)) + 0.182428))
f6 = (- (H r17y) (- (- (* (- (H r17y) (H r17y)) (K (- r12y n8))) (- (* 0.6502596219330427 (- (H r17y) (H r17y))) (* (- (- (* 0.6502596219330427 dax_l) (H r17y)) (K 0.6502596219330427)) (- (H r17y) (+ (* dax_l r11x) (+ n7 (K (- r12y n8)))))))) (* 0.6996774975294912 (+ (- (- (H r17y) (- (+ n7 r5x) (H r17y))) (- (- (* 0.6502596219330427 (- r12y (H r17y))) (+ (H r17y) 0.18242829260470234)) (H r17y))) 0.18242829260470234))))

# f8 = -0.0519329 + H(n0) + (-11.7933) + H(-11.7933*H(n0))
f8 = (+ (+ (+ -0.05193286375206102 (H n0)) -11.793343151793994) (H (* -11.793343151793994 (H n0))))

# f10 = dr9x*(dr16z*dr9x)
f10 = (* dr9x (* dr16z dr9x))

# f12 = H(r15y) - (-(-(0.65026*(-dax_r) - H(r15y) - 0.65026)*(H(r15y) - ((-dax_r)*r7x + (n13 + K(r8y - n2))))) - 0.699677*(H(r15y) - (n13 + (-r5x) - H(r15y)) - (0.65026*(r8y - H(r15y)) - (H(r15y) + 0.182428) - H(r15y)) + 0.182428))
f12 = (- (H r15y) (- (- (* (- (H r15y) (H r15y)) (K (- r8y n2))) (- (* 0.6502596219330427 (- (H r15y) (H r15y))) (* (- (- (* 0.6502596219330427 (- 0.0 dax_r)) (H r15y)) (K 0.6502596219330427)) (- (H r15y) (+ (* (- 0.0 dax_r) r7x) (+ n13 (K (- r8y n2)))))))) (* 0.6996774975294912 (+ (- (- (H r15y) (- (+ n13 (- 0.0 r5x)) (H r15y))) (- (- (* 0.6502596219330427 (- r8y (H r15y))) (+ (H r15y) 0.18242829260470234)) (H r15y))) 0.18242829260470234))))

# f14 = n9 + 0.47966 + dr16z
f14 = (+ (+ n9 0.4796595869235616) dr16z)

# f16 = n13
f16 = n13

# f18 = dr2x + (dr2x + (dr2x + dr2x + dr2x))
f18 = (+ dr2x (+ dr2x (+ (+ (+ dr2x dr2x) 0.0) dr2x)))

# f20 = -dr2x + (-dr2x + (-dr2x + (-dr2x) + (-dr2x)))
f20 = (+ (- 0.0 dr2x) (+ (- 0.0 dr2x) (+ (+ (+ (- 0.0 dr2x) (- 0.0 dr2x)) 0.0) (- 0.0 dr2x))))

# f22 = n3 + 0.47966 + dr14z
f22 = (+ (+ n3 0.4796595869235616) dr14z)

[initial]
angles = [["hip_r_flex", 0.2], ["knee_r_flex", 0.05], ["hip_l_flex", -0.15], ["knee_l_flex", 0.1]]
flat_feet = true
forward_speed = 0.3
lateral_speed = 0.0

[walk]
dt = 0.0005
seconds = 4.0
stop_after_steps = 0

[walk.assist]
roll = 0.0
roll_damping = 0.0
yaw = 0.0
yaw_damping = 0.0

[walk.fall]
max_trunk_tilt = 1.0
min_pelvis_height = 0.65
non_foot_contact = true

[walk.fitness]
distance = 10.0
energy = 0.0
steps = 100.0
time = 0.0

[walk.objective]
distance = 10.0
energy = 0.0
kind = "forward"
min_progress = 0.3
speed = 100.0
speed_max = 1.4
speed_min = 0.8
speed_over = 250.0
step = 100.0
survival = 0.0
time = 10.0

[walk.steps]
confirm_time = 0.2
min_air_time = 0.1
min_step_length = 0.05
