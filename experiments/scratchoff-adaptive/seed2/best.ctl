# evobiped controller v1
# body: planar
# best of evobiped evolve: seed 2, generation 66, fitness 1570.0081269121133, steps 16, distance 4.876917058488633 m
# run hash 493544031f5cec2a
# scored over the run's horizon then, 12 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = 0.812026
f0 = (+ (* 0.6698718473740165 (H (H (* -7.379028350584532 (+ r16y (K r5y)))))) 0.14215404650717353)

# f2 = K(H(K(s_l + n9)*dr12y) - s_l + 1)*r13y
f2 = (* (K (+ (- (H (* (K (+ s_l n9)) dr12y)) (+ s_l (K -0.5630371448356745))) (K (H (+ (* (K (K -4.7698245831146835)) r13y) 0.16116034063858306))))) r13y)

# f4 = 2.11712*((-3.03107*dr12y + 0.0197488)*((1 + n19)*n15) + 0.419401) + 0.47703
f4 = (+ (* 2.1171213445157813 (+ (* (+ (* -3.031071016112917 dr12y) 0.019748753083916437) (* (+ (H (H (+ (* dr1y dr12y) -0.10944959787310335))) n19) n15)) 0.4194007774912084)) 0.4770298280881543)

# f6 = 0.446205*(1 + (-9.40468*(n8 + n13) + H(-15.9988*H(s_r + r5y) + r5y))) + (-0.510767)
f6 = (+ (* 0.4462046334224598 (+ (K (H (K (* -3.960715841953147 (K n2))))) (+ (* -9.404680036974938 (+ n8 n13)) (H (+ (* -15.998779203017126 (H (+ s_r r5y))) r5y))))) -0.5107668470369333)

# f8 = K(H(K(s_r + n3)*dr8y) - s_r + 1)*r9y
f8 = (* (K (+ (- (H (* (K (+ s_r n3)) dr8y)) (+ s_r (K -0.5630371448356745))) (K (H (+ (* (K (K -4.7698245831146835)) r9y) 0.16116034063858306))))) r9y)

# f10 = 2.11712*((-3.03107*dr8y + 0.0197488)*((1 + n21)*n23) + 0.419401) + 0.47703
f10 = (+ (* 2.1171213445157813 (+ (* (+ (* -3.031071016112917 dr8y) 0.019748753083916437) (* (+ (H (H (+ (* dr1y dr8y) -0.10944959787310335))) n21) n23)) 0.4194007774912084)) 0.4770298280881543)

# f12 = 0.446205*(1 + (-9.40468*(n2 + n7) + H(-15.9988*H(s_l + r5y) + r5y))) + (-0.510767)
f12 = (+ (* 0.4462046334224598 (+ (K (H (K (* -3.960715841953147 (K n8))))) (+ (* -9.404680036974938 (+ n2 n7)) (H (+ (* -15.998779203017126 (H (+ s_l r5y))) r5y))))) -0.5107668470369333)

# f14 = -0.576482
f14 = (+ (* 0.058822451205353746 (* -0.6054177124080642 (+ (* -0.7404466199439265 -0.5551827541957401) 0.1870175649985443))) -0.5551827541957401)

# f16 = -0.482452*K(r12y) + (-0.556007)
f16 = (+ (* -0.482452007635212 (K r12y)) -0.5560071035717692)

# f18 = 0
f18 = (* 0.3928486785139146 0.0)

# f20 = 0
f20 = (* 0.3928486785139146 0.0)

# f22 = -0.576482
f22 = (+ (* 0.058822451205353746 (* -0.6054177124080642 (+ (* -0.7404466199439265 -0.5551827541957401) 0.1870175649985443))) -0.5551827541957401)

[walk]
seconds = 12.0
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
