# evobiped controller v1
# body: 3d
# best of evobiped evolve: seed 2, generation 9, fitness 2802.4414255884317, steps 26, distance 16.821153618286598 m
# run hash 0d27cd4f6fe18f2e
# scored over the run's horizon then, 12 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = -0.983365
f0 = (+ (* -0.8151133051729426 (H (K (K (K s_l))))) -0.16825144951370946)

# f2 = -9.0466*(K(K(-7.75288*K(r9x*day_l)) - H(dr7z)*(r9y - K(r2x)))*(H(dr13y)*(H(day_l) + (n0 - day_l) + (dr11x + 0.645286)*K(dax_r)))) + 0.0777833 + (-0.0538895)
f2 = (+ (+ (* -9.046602002228152 (* (K (- (K (* -7.752879147875647 (K (* r9x day_l)))) (* (H dr7z) (- r9y (K r2x))))) (* (K (K (K (H dr13y)))) (+ (+ (H day_l) (- n0 day_l)) (* (+ dr11x 0.6452859970149779) (K dax_r)))))) 0.07778331291956185) -0.0538895461298429)

# f4 = -0.429073*(0.0984435 - day_l + (-0.274435)) + (-0.358933)
f4 = (+ (* -0.429073045570209 (+ (- 0.09844346136063853 day_l) -0.27443489532848486)) -0.35893305839447776)

# f6 = 0.968069*(K(dr14z) - (n11 + 1.12918) + (-0.0616519)) + (-0.175696)
f6 = (+ (* 0.9680688982362601 (+ (- (K dr14z) (+ n11 1.129178911607494)) -0.06165192980781306)) -0.17569623386810984)

# f8 = -9.0466*(K(K(-7.75288*K(r13x*day_r)) - H(dr11z)*(r13y - K(-r2x)))*(H(dr9y)*(H(day_r) + (n0 - day_r) + (dr7x + 0.645286)*K(-dax_l)))) + 0.0777833 + (-0.0538895)
f8 = (+ (+ (* -9.046602002228152 (* (K (- (K (* -7.752879147875647 (K (* r13x day_r)))) (* (H dr11z) (- r13y (K (- 0.0 r2x)))))) (* (K (K (K (H dr9y)))) (+ (+ (H day_r) (- n0 day_r)) (* (+ dr7x 0.6452859970149779) (K (- 0.0 dax_l))))))) 0.07778331291956185) -0.0538895461298429)

# f10 = -0.429073*(0.0984435 - day_r + (-0.274435)) + (-0.358933)
f10 = (+ (* -0.429073045570209 (+ (- 0.09844346136063853 day_r) -0.27443489532848486)) -0.35893305839447776)

# f12 = 0.968069*(K(dr16z) - (n5 + 1.12918) + (-0.0616519)) + (-0.175696)
f12 = (+ (* 0.9680688982362601 (+ (- (K dr16z) (+ n5 1.129178911607494)) -0.06165192980781306)) -0.17569623386810984)

# f14 = 1.23029
f14 = (+ (* 1.1486890601324338 (H (K (+ dr14x n14)))) 0.08160436539025961)

# f16 = 0.869535*(H(H(r7y) - H(-0.212405 - dr16z)) + (-0.147627)) + (-0.320508)
f16 = (+ (* 0.8695353683675172 (+ (H (- (H r7y) (H (- -0.21240475077955234 dr16z)))) -0.14762663236170098)) -0.32050838822877376)

# f18 = 0.977231*(-0.746132*K(-0.350995 - K(gy)) + r8y*day_r)
f18 = (+ (* 0.9772308081413474 (+ (* -0.7461323344267479 (K (- -0.3509952629054537 (K gy)))) (* r8y day_r))) 0.0)

# f20 = 0.977231*(-0.746132*K(-0.350995 - K(-gy)) + r12y*day_l)
f20 = (+ (* 0.9772308081413474 (+ (* -0.7461323344267479 (K (- -0.3509952629054537 (K (- 0.0 gy))))) (* r12y day_l))) 0.0)

# f22 = 1.23029
f22 = (+ (* 1.1486890601324338 (H (K (+ dr16x n22)))) 0.08160436539025961)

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
roll = 1000.0
roll_damping = 100.0
yaw = 250.0
yaw_damping = 25.0
joints = 2000.0
joints_damping = 50.0
pitch = 1000.0
pitch_damping = 100.0
