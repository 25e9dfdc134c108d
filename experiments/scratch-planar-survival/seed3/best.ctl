# evobiped controller v1
# body: planar
# best of evobiped evolve: seed 3, generation 84, fitness 431.9268192238134, steps 4, distance 2.0550519778234246 m
# run hash a163d15e23649577
# scored over the run's horizon then, 4 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = K(H(dr7y*(n4 + n17)) + 1)
f0 = (K (+ (+ (+ (+ (+ (H (* dr7y (+ n4 n17))) 0.0) 0.0) (+ (H 0.0) 0.0)) 0.0) 0.0))

# f2 = -8*(H(ay_r) + (n8 - (-8*r5y - (r11y - n23)) + r11y)*(H(r13y) + (r1y - n8)*((r1y - n8)*(H(ay_r) + n0)) + n9)) + (n8 - (-8*r5y - (r11y - n23) + (-0.5) + r13y) + r11y*H((r1y - n8)*((r1y - n8)*H(ay_r))) + r11y*H((r1y - n8)*H(ay_r)) + (n8 - (r1y - n8 + (-0.5) + r13y) + r11y*H((r1y - n8)*H(n17)))*(-0.713347 + n0 + H(n17)) - (r11y - n23))
f2 = (+ (* -8.0 (+ (H ay_r) (* (+ (- n8 (- (* -8.0 r5y) (- r11y n23))) r11y) (+ (+ (H r13y) (* (- r1y n8) (* (- r1y n8) (+ (H ay_r) n0)))) n9)))) (- (+ (+ (+ (- n8 (+ (+ (- (* -8.0 r5y) (- r11y n23)) -0.5) r13y)) (* r11y (H (* (- r1y n8) (* (- r1y n8) (H ay_r)))))) (* r11y (H (* (- r1y n8) (H ay_r))))) (* (+ (- n8 (+ (+ (- r1y n8) -0.5) r13y)) (* r11y (H (* (- r1y n8) (H n17))))) (+ (+ -0.7133468647243553 n0) (H n17)))) (- r11y n23)))

# f4 = n13
f4 = (+ (+ n13 0.0) 0.0)

# f6 = -0
f6 = (* (K (* (* (+ (- 0.0 (K (- 0.0 (+ 0.0 0.0)))) 0.0) (- dr17y (* (K (H r8y)) (- dr17y (K 0.0))))) (* (* -16.0 0.0) (K (* (- 0.0 (K (- 0.0 (+ 0.0 0.0)))) (* (K (- 0.0 (K 0.0))) (* -16.0 (H dr11y)))))))) (+ (* -16.0 0.0) 0.0))

# f8 = -8*(H(ay_l) + (n2 - (-8*r5y - (r7y - n15)) + r7y)*(H(r9y) + (r1y - n2)*((r1y - n2)*(H(ay_l) + n0)) + n3)) + (n2 - (-8*r5y - (r7y - n15) + (-0.5) + r9y) + r7y*H((r1y - n2)*((r1y - n2)*H(ay_l))) + r7y*H((r1y - n2)*H(ay_l)) + (n2 - (r1y - n2 + (-0.5) + r9y) + r7y*H((r1y - n2)*H(n16)))*(-0.713347 + n0 + H(n16)) - (r7y - n15))
f8 = (+ (* -8.0 (+ (H ay_l) (* (+ (- n2 (- (* -8.0 r5y) (- r7y n15))) r7y) (+ (+ (H r9y) (* (- r1y n2) (* (- r1y n2) (+ (H ay_l) n0)))) n3)))) (- (+ (+ (+ (- n2 (+ (+ (- (* -8.0 r5y) (- r7y n15)) -0.5) r9y)) (* r7y (H (* (- r1y n2) (* (- r1y n2) (H ay_l)))))) (* r7y (H (* (- r1y n2) (H ay_l))))) (* (+ (- n2 (+ (+ (- r1y n2) -0.5) r9y)) (* r7y (H (* (- r1y n2) (H n16))))) (+ (+ -0.7133468647243553 n0) (H n16)))) (- r7y n15)))

# f10 = n7
f10 = (+ (+ n7 0.0) 0.0)

# f12 = -0
f12 = (* (K (* (* (+ (- 0.0 (K (- 0.0 (+ 0.0 0.0)))) 0.0) (- dr15y (* (K (H r12y)) (- dr15y (K 0.0))))) (* (* -16.0 0.0) (K (* (- 0.0 (K (- 0.0 (+ 0.0 0.0)))) (* (K (- 0.0 (K 0.0))) (* -16.0 (H dr7y)))))))) (+ (* -16.0 0.0) 0.0))

# f14 = -512 + (-8)*(64 - (-0.149384)*(r13y + n22))
f14 = (+ (* -8.0 (* -8.0 -8.0)) (* -8.0 (- (* -8.0 -8.0) (* (* (+ (H -0.6491189149294974) (+ (* 1.0 (* -2.0 0.1917279738845068)) 0.0)) (- (H -0.6491189149294974) -0.38957201475718106)) (+ r13y n22)))))

# f16 = 256
f16 = (* -16.0 -16.0)

# f18 = n3 + n3
f18 = (+ (+ n3 0.0) n3)

# f20 = n9 + n9
f20 = (+ (+ n9 0.0) n9)

# f22 = -512 + (-8)*(64 - (-0.149384)*(r9y + n14))
f22 = (+ (* -8.0 (* -8.0 -8.0)) (* -8.0 (- (* -8.0 -8.0) (* (* (+ (H -0.6491189149294974) (+ (* 1.0 (* -2.0 0.1917279738845068)) 0.0)) (- (H -0.6491189149294974) -0.38957201475718106)) (+ r9y n14)))))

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
