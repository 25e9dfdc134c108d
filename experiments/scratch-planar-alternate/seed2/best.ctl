# evobiped controller v1
# body: planar
# best of evobiped evolve: seed 2, generation 220, fitness 551.3488743314023, steps 5, distance 2.32838743314012 m
# run hash 1ffc4b6a42d96d71
# scored over the run's horizon then, 4 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = 0
f0 = (* (* (K (* (K (H -0.5951235611555943)) (* -0.5951235611555943 (* (H s_r) -0.5951235611555943)))) (* (* (H (H (K (H (* s_r n4))))) (* (* (H (H (* s_r n4))) (H -0.5951235611555943)) (* n4 (* (H -0.5951235611555943) (+ (K (H -0.5951235611555943)) 0.0))))) (H -0.5951235611555943))) (* (H (H -0.5951235611555943)) (H -0.5951235611555943)))

# f2 = -1*((K(K(dgz*r11y) - H(n4)) - H(n4))*(H(r11y - (-0.481618))*(K(dgz*r11y)*(H(dgz) - r11y)*(r11y - (-0.481618) - H(n4))))*(K(r11y*r11y)*H(r7y)))
f2 = (+ (* -1.0 (* (* (* (- (K (- (K (* dgz r11y)) (K (H n4)))) (K (H n4))) (H (K (- r11y r11y)))) (* (H (- r11y -0.48161844697208744)) (* (* (K (* dgz r11y)) (- (H dgz) r11y)) (- (- r11y -0.48161844697208744) (K (H n4)))))) (* (K (* r11y r11y)) (H r7y)))) 0.0)

# f4 = K(r16y)
f4 = (K r16y)

# f6 = dr13y*n2 + (-0.0165105) + (-0.0165105) + (-0.0165105) + n2*dr13y
f6 = (+ (+ (+ (+ (+ (* dr13y n2) -0.016510545901165078) 0.0) -0.016510545901165078) -0.016510545901165078) (* n2 dr13y))

# f8 = -1*((K(K(dgz*r7y) - H(n10)) - H(n10))*(H(r7y - (-0.481618))*(K(dgz*r7y)*(H(dgz) - r7y)*(r7y - (-0.481618) - H(n10))))*(K(r7y*r7y)*H(r11y)))
f8 = (+ (* -1.0 (* (* (* (- (K (- (K (* dgz r7y)) (K (H n10)))) (K (H n10))) (H (K (- r7y r7y)))) (* (H (- r7y -0.48161844697208744)) (* (* (K (* dgz r7y)) (- (H dgz) r7y)) (- (- r7y -0.48161844697208744) (K (H n10)))))) (* (K (* r7y r7y)) (H r11y)))) 0.0)

# f10 = K(r14y)
f10 = (K r14y)

# f12 = dr9y*n8 + (-0.0165105) + (-0.0165105) + (-0.0165105) + n8*dr9y
f12 = (+ (+ (+ (+ (+ (* dr9y n8) -0.016510545901165078) 0.0) -0.016510545901165078) -0.016510545901165078) (* n8 dr9y))

# f14 = -1*(-1*H(-1*(H(r14y) + 1)))*(-1*H(-1*(H(r14y) + 1)))
f14 = (* (* -1.0 (* -1.0 (+ 0.0 (H (* -1.0 (+ (H r14y) (H (K s_r)))))))) (* -1.0 (+ 0.0 (H (* -1.0 (+ (H r14y) (H (K s_r))))))))

# f16 = n15
f16 = n15

# f18 = -0.5
f18 = (- -2.0 (- -2.0 -0.5))

# f20 = -0.5
f20 = (- -2.0 (- -2.0 -0.5))

# f22 = -1*(-1*H(-1*(H(r16y) + 1)))*(-1*H(-1*(H(r16y) + 1)))
f22 = (* (* -1.0 (* -1.0 (+ 0.0 (H (* -1.0 (+ (H r16y) (H (K s_l)))))))) (* -1.0 (+ 0.0 (H (* -1.0 (+ (H r16y) (H (K s_l))))))))

[initial]
alternate = 0.6214978227594866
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
