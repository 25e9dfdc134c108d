# evobiped controller v1
# body: planar
# best of evobiped evolve: seed 1, generation 279, fitness 4447.552135976164, steps 40, distance 24.755213597616446 m
# run hash 7fce9d29387ae50f
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = 1
f0 = (H 0.7475160617770467)

# f2 = -433.377*(0.0395256*ay_r*(ay_r*n16*(n16 + ay_r)) - (n16 + ay_r + (-1.32856)*(H(ay_r*n16) - ay_r*n16*(n16 + ay_r)*(ay_r*n16 + (-0.14713)))) + 1) + (-54.1721)*(0.0395256*ay_r*(0.0395256*ay_r - H(ay_r*n16)) - (n16 + ay_r + (-1.32856)*(0.0395256*ay_r*(ay_r*n16*(n16 + ay_r)))) + (n16 + ay_r))
f2 = (+ (* -433.3766026090548 (+ (- (* (* 0.03952556950626643 ay_r) (* (* ay_r n16) (+ n16 ay_r))) (+ (+ n16 ay_r) (* -1.3285604694488402 (- (K (H (* ay_r n16))) (* (* (* ay_r n16) (+ n16 ay_r)) (+ (* ay_r n16) -0.14712997038728032)))))) (H (K (- (K (H (* ay_r n16))) (* ay_r n16)))))) (* -54.17207532613185 (+ (- (* (* 0.03952556950626643 ay_r) (- (* 0.03952556950626643 ay_r) (K (H (* ay_r n16))))) (+ (+ n16 ay_r) (* -1.3285604694488402 (* (* 0.03952556950626643 ay_r) (* (* ay_r n16) (+ n16 ay_r)))))) (+ n16 ay_r))))

# f4 = K(n9) + (0.745905 - H(1 - (0.886424 - H(n9)) + n9)) + H(0.745905 + H(1 - H(n9) + K(n9)))
f4 = (+ (+ (K n9) (- 0.74590545716161 (H (+ (- (H (H n9)) (- (* 0.8864243704052255 (H (H n9))) (H n9))) n9)))) (H (+ 0.74590545716161 (H (+ (- (H (H (H n9))) (H n9)) (K n9))))))

# f6 = -0.979479
f6 = -0.9794792162829136

# f8 = -433.377*(0.0395256*ay_l*(ay_l*n17*(n17 + ay_l)) - (n17 + ay_l + (-1.32856)*(H(ay_l*n17) - ay_l*n17*(n17 + ay_l)*(ay_l*n17 + (-0.14713)))) + 1) + (-54.1721)*(0.0395256*ay_l*(0.0395256*ay_l - H(ay_l*n17)) - (n17 + ay_l + (-1.32856)*(0.0395256*ay_l*(ay_l*n17*(n17 + ay_l)))) + (n17 + ay_l))
f8 = (+ (* -433.3766026090548 (+ (- (* (* 0.03952556950626643 ay_l) (* (* ay_l n17) (+ n17 ay_l))) (+ (+ n17 ay_l) (* -1.3285604694488402 (- (K (H (* ay_l n17))) (* (* (* ay_l n17) (+ n17 ay_l)) (+ (* ay_l n17) -0.14712997038728032)))))) (H (K (- (K (H (* ay_l n17))) (* ay_l n17)))))) (* -54.17207532613185 (+ (- (* (* 0.03952556950626643 ay_l) (- (* 0.03952556950626643 ay_l) (K (H (* ay_l n17))))) (+ (+ n17 ay_l) (* -1.3285604694488402 (* (* 0.03952556950626643 ay_l) (* (* ay_l n17) (+ n17 ay_l)))))) (+ n17 ay_l))))

# f10 = K(n3) + (0.745905 - H(1 - (0.886424 - H(n3)) + n3)) + H(0.745905 + H(1 - H(n3) + K(n3)))
f10 = (+ (+ (K n3) (- 0.74590545716161 (H (+ (- (H (H n3)) (- (* 0.8864243704052255 (H (H n3))) (H n3))) n3)))) (H (+ 0.74590545716161 (H (+ (- (H (H (H n3))) (H n3)) (K n3))))))

# f12 = -0.979479
f12 = -0.9794792162829136

# f14 = 1.6099
f14 = (+ (* 1.6098962606058584 (H 0.0)) 0.0)

# f16 = n6 + 3.58291*n6 + n6
f16 = (+ (+ n6 (* 3.5829083897914336 n6)) n6)

# f18 = K(n7) + n7 - s_r
f18 = (- (+ (K n7) n7) s_r)

# f20 = K(n13) + n13 - s_l
f20 = (- (+ (K n13) n13) s_l)

# f22 = 1.6099
f22 = (+ (* 1.6098962606058584 (H 0.0)) 0.0)

[initial]
angles = [["hip_r_flex", 0.2], ["knee_r_flex", 0.05], ["hip_l_flex", -0.15], ["knee_l_flex", 0.1]]
flat_feet = true
forward_speed = 0.5826972039690247
lateral_speed = 0.0

[walk]
dt = 0.0005
seconds = 20.0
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
