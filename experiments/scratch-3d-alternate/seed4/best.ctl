# evobiped controller v1
# body: 3d
# best of evobiped evolve: seed 4, generation 266, fitness 542.2551901678472, steps 5, distance 1.9604760602398525 m
# run hash 9dbaa1f7dabebf6f
# scored over the run's horizon then, 4 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = (((dr2z + dr16x)*(r11x*r1z) + (r11x*r1z + (dr16x - r1z) + (dr2z + dr16x) + r11x*r1z*r1z) + (dr2z + dr16x))*(r11x*r1z) + (4*((r11x*r1z + (dr2z + dr2z)*n4)*dgx) + dr16x))*(r11x*r1z)
f0 = (* (+ (* (+ (+ (* (+ (+ (+ dr2z dr16x) 0.0) 0.0) (* r11x r1z)) (+ (* 0.0 (+ (* (+ dr2z dr2z) n4) 0.0)) (+ (+ (+ (* r11x r1z) (- dr16x r1z)) (+ (+ dr2z dr16x) 0.0)) (* (* r11x r1z) r1z)))) (+ (+ dr2z dr16x) 0.0)) (* r11x r1z)) (+ (* 4.0 (* (+ (* r11x r1z) (+ (* (+ dr2z dr2z) n4) 0.0)) dgx)) dr16x)) (* r11x r1z))

# f2 = 4*(4*(4*(4*(dr16x + dr16x)))) + 4*(4*(4*(4*(4*dr16x))))
f2 = (+ (* 4.0 (* 4.0 (* 4.0 (* 4.0 (+ dr16x dr16x))))) (* 4.0 (* 4.0 (* 4.0 (* 4.0 (* 4.0 dr16x))))))

# f4 = 0
f4 = (+ 0.0 (* 4.0 0.0))

# f6 = r1y + H(r1y)*(4*H(4*H(r1y)) + 2*H(r1y))*(H(2*r1y)*H(H(r1y) + H(r1y)))
f6 = (+ r1y (* (* (H r1y) (+ (* 4.0 (H (* 4.0 (H r1y)))) (* 2.0 (H r1y)))) (* (H (* 2.0 r1y)) (H (+ (H r1y) (+ (H r1y) 0.0))))))

# f8 = 4*(4*(4*(4*(dr14x + dr14x)))) + 4*(4*(4*(4*(4*dr14x))))
f8 = (+ (* 4.0 (* 4.0 (* 4.0 (* 4.0 (+ dr14x dr14x))))) (* 4.0 (* 4.0 (* 4.0 (* 4.0 (* 4.0 dr14x))))))

# f10 = 0
f10 = (+ 0.0 (* 4.0 0.0))

# f12 = r1y + H(r1y)*(4*H(4*H(r1y)) + 2*H(r1y))*(H(2*r1y)*H(H(r1y) + H(r1y)))
f12 = (+ r1y (* (* (H r1y) (+ (* 4.0 (H (* 4.0 (H r1y)))) (* 2.0 (H r1y)))) (* (H (* 2.0 r1y)) (H (+ (H r1y) (+ (H r1y) 0.0))))))

# f14 = 0
f14 = (* 4.0 (+ (* 4.0 (* 4.0 0.0)) 0.0))

# f16 = 4*(4*n18) + 4*(4*n18) + n18 + (n18 + dr7y)
f16 = (+ (+ (+ (* 4.0 (* 4.0 n18)) (* 4.0 (* 4.0 n18))) (+ (+ n18 (* 4.0 0.0)) (* 4.0 (* 4.0 0.0)))) (+ n18 dr7y))

# f18 = 4*(4*dr5x + dr5x)
f18 = (* 4.0 (+ (+ 0.0 (+ (* 4.0 dr5x) 0.0)) (+ 0.0 dr5x)))

# f20 = 4*(4*(-dr5x) + (-dr5x))
f20 = (* 4.0 (+ (+ 0.0 (+ (* 4.0 (- 0.0 dr5x)) 0.0)) (+ 0.0 (- 0.0 dr5x))))

# f22 = 0
f22 = (* 4.0 (+ (* 4.0 (* 4.0 0.0)) 0.0))

[initial]
alternate = 0.5412278596065222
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
