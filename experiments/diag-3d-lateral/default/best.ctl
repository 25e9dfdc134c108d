# evobiped controller v1
# body: 3d
# best of evobiped evolve: seed 1, generation 76, fitness 217.40503154895305, steps 2, distance 0.5197320640055574 m
# run hash b0cf73c611974487
# scored over the run's horizon then, 4 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = 0
f0 = (+ (* (* (K (* (* 0.0 -0.7018549099245857) (* r13y ax_l))) -0.029792275439783467) (K (* daz_l (* r13y n23)))) 0.0)

# f2 = -0.5*dr9x
f2 = (* -0.5 dr9x)

# f4 = dr9y + 0.5
f4 = (+ dr9y 0.5)

# f6 = 0
f6 = (+ (- n14 n14) 0.0)

# f8 = 0.5*((dr12y - (-0.11564))*gx*gx)*(0.5*(dr12y - (-0.11564))*(-0.11564*gx*(-1.45183 + n1)))
f8 = (+ (* (* 0.5 (* (* (- dr12y -0.11564033472726676) gx) gx)) (+ (* (* 0.5 (- dr12y -0.11564033472726676)) (* (* -0.11564033472726676 gx) (+ (* 0.5 (* 0.36295858863568614 -8.0)) n1))) 0.0)) 0.0)

# f10 = 0
f10 = (+ (* 1.0 (K (* -0.5 (H (K (- (- (* 55.863448361025576 ax_r) ax_r) 55.863448361025576)))))) 0.0)

# f12 = K(0.5*r13y + 0.5*r13y*dr15y) + r7y
f12 = (+ (* 1.0 (+ (K (* (* (H (* (H (H dr15y)) (+ (H r1y) 0.0))) (H 0.0)) (+ (+ (* 0.5 r13y) (* (* 0.5 r13y) dr15y)) (+ 0.0 0.0)))) r7y)) 0.0)

# f14 = 0
f14 = (+ (K -8.0) 0.0)

# f16 = K(K(r7x)*r8y + (K(n17 - r7x) + K(r7x)))*H(dr16y) + (K(r7x) + (r7x + r7x + r7x + r7x))
f16 = (+ (* (K (+ (* (K r7x) r8y) (+ (K (- n17 r7x)) (K r7x)))) (H dr16y)) (+ (K r7x) (+ (+ (+ r7x r7x) r7x) r7x)))

# f18 = 1
f18 = (H 0.5)

# f20 = 2*(r11z - (r11z + r12y)*(K((r12y - dr16z)*daz_l)*r12y))
f20 = (+ (* 2.0 (- r11z (* (+ r11z r12y) (* (K (* (- (+ r12y 0.0) dr16z) daz_l)) (+ r12y 0.0))))) 0.0)

# f22 = dr5z + gy + 4*(H(s_l) - K(n20)) - dr5z - (dr5z + (daz_r - r14x))
f22 = (+ (* 1.0 (+ 0.0 (+ (- (- (+ (+ dr5z gy) (* 4.0 (- (H s_l) (K n20)))) dr5z) (+ (+ dr5z (- daz_r r14x)) 0.0)) (- (* -8.0 r14z) (* -8.0 r14z))))) 0.0)

[initial]
forward_speed = 0.3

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
