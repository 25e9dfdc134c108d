# evobiped controller v1
# body: planar
# best of evobiped evolve: seed 1, generation 211, fitness 861.1373806242609, steps 8, distance 4.340253790206695 m
# run hash dce293861aff9ebc
# scored over the run's horizon then, 4 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = -46.3212 + (-428.091)*H(n20)
f0 = (+ (* 0.3548010106768311 (* 0.2057228202153185 (+ -21.39476220675205 (+ (* 2.595268166014081 (* 0.7307814919922 (+ -45.740988872792485 (+ (+ -242.93769149184163 -20.077079076512003) -14.810276842624756)))) 0.443234556673457)))) (* -428.0906201237762 (H n20)))

# f2 = 0.582231*(n11 - K(n6)*dr5y) + 0.0831503
f2 = (+ (* 0.5822313270238477 (- n11 (* (K n6) dr5y))) 0.08315034134031327)

# f4 = dr12y - dgz + (-2.16951) + (-27.261*(dr12y - dgz + (-0.522872)) + 0.826747 + (14.0675*(dr12y - dgz + 0.190724) + 18.2766*(-360.27*(dr12y - dgz + (-0.0232354)))) + (14.0268*((dr12y - dgz)*(dr12y - dgz) + 5.84513*(-148.724*(dr12y - dgz + (-0.316945)))) + ((dr12y - dgz)*(dr12y - dgz) + (dr12y - dgz + dr12y)))) + (-0.0625933)
f4 = (+ (+ (+ (- dr12y dgz) -2.1695076049393105) (+ (+ (+ (* -27.26095364263194 (+ (- dr12y dgz) -0.5228715485589441)) 0.8267467951331408) (+ (* 14.067477075115534 (+ (- dr12y dgz) 0.19072392692199353)) (* 18.276624664321286 (* -360.2698218408295 (+ (- dr12y dgz) -0.02323542855196184))))) (+ (* 14.026760593436416 (+ (* (- dr12y dgz) (- dr12y dgz)) (* 5.845128346345331 (* -148.72367303564084 (+ (- dr12y dgz) -0.3169445238311738))))) (+ (* (- dr12y dgz) (- dr12y dgz)) (+ (- dr12y dgz) dr12y))))) -0.0625933365513584)

# f6 = 2.07901*n7 + 0.0306529
f6 = (+ (* 1.0 (+ (+ (* 2.0790068313848784 n7) 0.030652931778409873) 0.0)) 0.0)

# f8 = 0.582231*(n5 - K(n12)*dr5y) + 0.0831503
f8 = (+ (* 0.5822313270238477 (- n5 (* (K n12) dr5y))) 0.08315034134031327)

# f10 = dr8y - dgz + (-2.16951) + (-27.261*(dr8y - dgz + (-0.522872)) + 0.826747 + (14.0675*(dr8y - dgz + 0.190724) + 18.2766*(-360.27*(dr8y - dgz + (-0.0232354)))) + (14.0268*((dr8y - dgz)*(dr8y - dgz) + 5.84513*(-148.724*(dr8y - dgz + (-0.316945)))) + ((dr8y - dgz)*(dr8y - dgz) + (dr8y - dgz + dr8y)))) + (-0.0625933)
f10 = (+ (+ (+ (- dr8y dgz) -2.1695076049393105) (+ (+ (+ (* -27.26095364263194 (+ (- dr8y dgz) -0.5228715485589441)) 0.8267467951331408) (+ (* 14.067477075115534 (+ (- dr8y dgz) 0.19072392692199353)) (* 18.276624664321286 (* -360.2698218408295 (+ (- dr8y dgz) -0.02323542855196184))))) (+ (* 14.026760593436416 (+ (* (- dr8y dgz) (- dr8y dgz)) (* 5.845128346345331 (* -148.72367303564084 (+ (- dr8y dgz) -0.3169445238311738))))) (+ (* (- dr8y dgz) (- dr8y dgz)) (+ (- dr8y dgz) dr8y))))) -0.0625933365513584)

# f12 = 2.07901*n13 + 0.0306529
f12 = (+ (* 1.0 (+ (+ (* 2.0790068313848784 n13) 0.030652931778409873) 0.0)) 0.0)

# f14 = K(dr13y) - dr13y - ay_l - ay_l - ay_l
f14 = (+ (* 1.0 (- (- (- (- (K dr13y) dr13y) ay_l) ay_l) ay_l)) 0.0)

# f16 = 2.32941*(dr13y - n2)
f16 = (+ (* 1.0 (* 2.3294092551486294 (- dr13y n2))) 0.0)

# f18 = 2*(1.2851*(r9y + r5y) + 0.233344)
f18 = (+ (* 2.0 (+ (* 1.2851005659806272 (+ r9y r5y)) 0.2333444288816665)) 0.0)

# f20 = 2*(1.2851*(r13y + r5y) + 0.233344)
f20 = (+ (* 2.0 (+ (* 1.2851005659806272 (+ r13y r5y)) 0.2333444288816665)) 0.0)

# f22 = K(dr9y) - dr9y - ay_r - ay_r - ay_r
f22 = (+ (* 1.0 (- (- (- (- (K dr9y) dr9y) ay_r) ay_r) ay_r)) 0.0)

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
