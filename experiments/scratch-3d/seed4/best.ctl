# evobiped controller v1
# body: 3d
# best of evobiped evolve: seed 4, generation 74, fitness 403.6337427167305, steps 4, distance 1.6620510240943056 m
# run hash cc88f14c95659552
# scored over the run's horizon then, 4 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (walker::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = K(dgz)*(K(dr11y*dr2y)*(K(dr11y*dr2y)*(H(dgy)*r11y)*r11y)*r11y)*((K(H(dgz) - r14y)*r11y - H(dgz)*K(dr13y))*H(r11y))
f0 = (+ (* (* (K dgz) (* (* (K (* dr11y dr2y)) (* (* (K (* dr11y dr2y)) (* (H dgy) r11y)) r11y)) r11y)) (* (- (* (K (- (H dgz) r14y)) r11y) (* (H dgz) (K dr13y))) (H r11y))) 0.0)

# f2 = (-0.757191 - day_r)*(az_r - n13 - K(-0.757191 - day_r) - (n20 - (n12 + dax_r - (-0.5)*(n20 - (-0.5))) - (H(ay_l) - K(-0.757191 - day_r)))) - (n20 - (-0.5) - (H(ay_l) - K(n20 - (-0.5) - K(-0.5*(n12 + dax_r) - n13))))
f2 = (- (* (- -0.7571914144809904 day_r) (- (- (- az_r n13) (K (- -0.7571914144809904 day_r))) (- (- n20 (- (+ n12 dax_r) (* -0.5 (- n20 -0.5)))) (- (H ay_l) (K (K (- -0.7571914144809904 day_r))))))) (- (- n20 -0.5) (- (K (H ay_l)) (K (- (- n20 -0.5) (K (- (* -0.5 (+ n12 dax_r)) n13)))))))

# f4 = (r1x + r1x)*dgz + (r1x + (-0.226779)) + (-0.226779)
f4 = (+ (+ (* (+ r1x r1x) dgz) (+ r1x -0.22677851965230156)) -0.22677851965230156)

# f6 = K(dr16x) - dr9y - dr9y - dr9y
f6 = (- (- (- (K dr16x) dr9y) dr9y) dr9y)

# f8 = (-0.757191 - day_l)*(0 - az_l - n7 - K(-0.757191 - day_l) - (n18 - (n6 + (0 - dax_l) - (-0.5)*(n18 - (-0.5))) - (H(ay_r) - K(-0.757191 - day_l)))) - (n18 - (-0.5) - (H(ay_r) - K(n18 - (-0.5) - K(-0.5*(n6 + (0 - dax_l)) - n7))))
f8 = (- (* (- -0.7571914144809904 day_l) (- (- (- (- 0.0 az_l) n7) (K (- -0.7571914144809904 day_l))) (- (- n18 (- (+ n6 (- 0.0 dax_l)) (* -0.5 (- n18 -0.5)))) (- (H ay_r) (K (K (- -0.7571914144809904 day_l))))))) (- (- n18 -0.5) (- (K (H ay_r)) (K (- (- n18 -0.5) (K (- (* -0.5 (+ n6 (- 0.0 dax_l))) n7)))))))

# f10 = (0 - r1x + (0 - r1x))*dgz + (0 - r1x + (-0.226779)) + (-0.226779)
f10 = (+ (+ (* (+ (- 0.0 r1x) (- 0.0 r1x)) dgz) (+ (- 0.0 r1x) -0.22677851965230156)) -0.22677851965230156)

# f12 = K(dr14x) - dr13y - dr13y - dr13y
f12 = (- (- (- (K dr14x) dr13y) dr13y) dr13y)

# f14 = dr16y + (dr16y + H(dr16y))
f14 = (+ dr16y (+ dr16y (H dr16y)))

# f16 = ax_l*ax_l
f16 = (* ax_l ax_l)

# f18 = 0.805863*(r1y - (-0.305868)*dr1z) + (dr5x - (r1y - (-0.305868)*dr1z))
f18 = (+ (* 0.8058629017512189 (- r1y (* -0.3058679601914636 dr1z))) (- dr5x (- r1y (* -0.3058679601914636 dr1z))))

# f20 = 0.805863*(r1y - (-0.305868)*(0 - dr1z)) + (0 - dr5x - (r1y - (-0.305868)*(0 - dr1z)))
f20 = (+ (* 0.8058629017512189 (- r1y (* -0.3058679601914636 (- 0.0 dr1z)))) (- (- 0.0 dr5x) (- r1y (* -0.3058679601914636 (- 0.0 dr1z)))))

# f22 = dr14y + (dr14y + H(dr14y))
f22 = (+ dr14y (+ dr14y (H dr14y)))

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
speed_min = 0.5
speed_max = 1.8
speed = 100.0
energy = 0.0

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
