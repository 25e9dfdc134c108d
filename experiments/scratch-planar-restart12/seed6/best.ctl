# evobiped controller v1
# body: planar
# best of evobiped evolve: seed 6, generation 282, fitness 434.9330321102901, steps 5, distance 2.4614595810995628 m
# run hash fb127db5aab74996
# scored over the run's horizon then, 4 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = 0.5*((H((gx*(-0.52263) + gx)*(gx + gx) + H(gx)*(gx*(-0.52263)))*gx - gx)*((gx*gx + gx)*(H(gx - 0.462209 + H(gx))*gx)))
f0 = (+ (* 0.5 (* (- (* (H (+ (* (+ (* gx -0.5226302512665316) gx) (+ gx gx)) (* (H gx) (* gx -0.5226302512665316)))) gx) gx) (* (+ (* gx gx) gx) (* (H (+ (- gx 0.462208569508578) (H gx))) gx)))) 0.0)

# f2 = -2 + (-2*r11y + (K(r11y) - (-2)*r11y) + (-2*H(r11y + H(r11y*r11y) - r11y) + (r11y + (1 - r11y))))
f2 = (+ (* -2.0 (H (H (- (* -2.0 r11y) r11y)))) (+ (+ (* -2.0 r11y) (- (K r11y) (* -2.0 r11y))) (+ (* -2.0 (H (- (+ r11y (H (* r11y r11y))) r11y))) (+ r11y (- (H (K r11y)) r11y)))))

# f4 = -0.503266*(n13 - dr1y)
f4 = (* -0.5032661246619838 (+ (- n13 dr1y) (* (* -0.5032661246619838 (K (* (K (- n9 n9)) (K (* (- n13 dr1y) (- n9 n9)))))) (+ (- n13 dr1y) 0.0))))

# f6 = 0.5*(-dr13y)
f6 = (+ (* 0.5 (- (* (* n0 dr13y) (- (* (- (H dr13y) 0.0) (* dr13y (- dr13y dr13y))) (* n0 (- dr13y dr13y)))) dr13y)) 0.0)

# f8 = -2 + (-2*r7y + (K(r7y) - (-2)*r7y) + (-2*H(r7y + H(r7y*r7y) - r7y) + (r7y + (1 - r7y))))
f8 = (+ (* -2.0 (H (H (- (* -2.0 r7y) r7y)))) (+ (+ (* -2.0 r7y) (- (K r7y) (* -2.0 r7y))) (+ (* -2.0 (H (- (+ r7y (H (* r7y r7y))) r7y))) (+ r7y (- (H (K r7y)) r7y)))))

# f10 = -0.503266*(n7 - dr1y)
f10 = (* -0.5032661246619838 (+ (- n7 dr1y) (* (* -0.5032661246619838 (K (* (K (- n3 n3)) (K (* (- n7 dr1y) (- n3 n3)))))) (+ (- n7 dr1y) 0.0))))

# f12 = 0.5*(-dr9y)
f12 = (+ (* 0.5 (- (* (* n0 dr9y) (- (* (- (H dr9y) 0.0) (* dr9y (- dr9y dr9y))) (* n0 (- dr9y dr9y)))) dr9y)) 0.0)

# f14 = 0
f14 = (+ (* 0.5 0.0) 0.0)

# f16 = 0.5*(-0.539026*(-0.539026*ay_r) + H(ay_r))
f16 = (* 0.5 (+ (* -0.5390263346973388 (* -0.5390263346973388 ay_r)) (H ay_r)))

# f18 = dr17y*(K(r5y) - 0.929498 - dr17y + dr17y*(K(r5y + dr17y) + K(K(r5y*dr17y) + r5y))) + H(r5y + (K(dgz) + r5y*ay_r))
f18 = (+ (* dr17y (+ (- (- (K r5y) 0.9294980406240245) dr17y) (+ (* dr17y (+ (K (+ r5y dr17y)) (K (+ (K (* r5y dr17y)) r5y)))) (- dr17y dr17y)))) (H (+ r5y (+ (K dgz) (* r5y ay_r)))))

# f20 = dr15y*(K(r5y) - 0.929498 - dr15y + dr15y*(K(r5y + dr15y) + K(K(r5y*dr15y) + r5y))) + H(r5y + (K(dgz) + r5y*ay_l))
f20 = (+ (* dr15y (+ (- (- (K r5y) 0.9294980406240245) dr15y) (+ (* dr15y (+ (K (+ r5y dr15y)) (K (+ (K (* r5y dr15y)) r5y)))) (- dr15y dr15y)))) (H (+ r5y (+ (K dgz) (* r5y ay_l)))))

# f22 = 0
f22 = (+ (* 0.5 0.0) 0.0)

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
