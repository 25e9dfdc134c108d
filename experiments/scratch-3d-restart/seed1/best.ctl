# evobiped controller v1
# body: 3d
# best of evobiped evolve: seed 1, generation 182, fitness 383.97939686708014, steps 4, distance 0.7292409034549372 m
# run hash 8d5bc376cfba6120
# scored over the run's horizon then, 4 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = 8*(2*(2*(2*(gx*(gx*dr16z))*dr16z))*n15*dr16z)
f0 = (+ (* 8.0 (* (* (* 2.0 (* 2.0 (* (* 2.0 (* gx (* gx dr16z))) dr16z))) n15) dr16z)) 0.0)

# f2 = 16*(2*(0.0136631 - H(ax_r - dr5y - 1)) - K(n8))
f2 = (+ (* 16.0 (- (* 2.0 (- (* (- (* (K (- -1.210093156331132 -0.13975238278746463)) (- (- ax_r dr5y) (+ dr8y dr1y))) 0.11688916074389333) (- (* (K (- -1.210093156331132 -0.13975238278746463)) (- (- ax_r dr5y) (K n8))) 0.11688916074389333)) (H (- (- ax_r dr5y) (H (K 2.0)))))) (K n8))) 0.0)

# f4 = r11x - (2*(r11x - (r11x + r11x + (r11x - 0.0994472))) - (r11x - 0.0994472))
f4 = (- r11x (- (* 2.0 (- r11x (+ (+ (- r11x (- (+ (- r11x 0.09944720494182366) 0.0) (+ (- r11x 0.09944720494182366) 0.0))) r11x) (- r11x 0.09944720494182366)))) (- r11x 0.09944720494182366)))

# f6 = 8*(H(gx) + 0.196041)
f6 = (+ (* 8.0 (+ (H gx) 0.19604131354710927)) 0.0)

# f8 = 16*(2*(0.0136631 - H(-ax_l - dr5y - 1)) - K(n2))
f8 = (+ (* 16.0 (- (* 2.0 (- (* (- (* (K (- -1.210093156331132 -0.13975238278746463)) (- (- (- 0.0 ax_l) dr5y) (+ dr12y dr1y))) 0.11688916074389333) (- (* (K (- -1.210093156331132 -0.13975238278746463)) (- (- (- 0.0 ax_l) dr5y) (K n2))) 0.11688916074389333)) (H (- (- (- 0.0 ax_l) dr5y) (H (K 2.0)))))) (K n2))) 0.0)

# f10 = r7x - (2*(r7x - (r7x + r7x + (r7x - 0.0994472))) - (r7x - 0.0994472))
f10 = (- r7x (- (* 2.0 (- r7x (+ (+ (- r7x (- (+ (- r7x 0.09944720494182366) 0.0) (+ (- r7x 0.09944720494182366) 0.0))) r7x) (- r7x 0.09944720494182366)))) (- r7x 0.09944720494182366)))

# f12 = 8*(H(gx) + 0.196041)
f12 = (+ (* 8.0 (+ (H gx) 0.19604131354710927)) 0.0)

# f14 = 8*H(dr11z)
f14 = (+ (* 8.0 (K (K (H dr11z)))) 0.0)

# f16 = 19.0358
f16 = (+ (* 8.0 (* 1.18973772099038 2.0)) 0.0)

# f18 = 8*(8*(r2x + (r2x + 10.0534*r2x)*H(10.0534*(8*(8*r2x)))*(r2x + 10.0534*r2x)))
f18 = (* 8.0 (* 8.0 (+ r2x (* (* (+ r2x (* 10.053376556623393 r2x)) (H (* 10.053376556623393 (* 8.0 (* 8.0 r2x))))) (+ r2x (* 10.053376556623393 r2x))))))

# f20 = 8*(8*(-r2x + (-r2x + 10.0534*(-r2x))*H(10.0534*(8*(8*(-r2x))))*(-r2x + 10.0534*(-r2x))))
f20 = (* 8.0 (* 8.0 (+ (- 0.0 r2x) (* (* (+ (- 0.0 r2x) (* 10.053376556623393 (- 0.0 r2x))) (H (* 10.053376556623393 (* 8.0 (* 8.0 (- 0.0 r2x)))))) (+ (- 0.0 r2x) (* 10.053376556623393 (- 0.0 r2x)))))))

# f22 = 8*H(dr7z)
f22 = (+ (* 8.0 (K (K (H dr7z)))) 0.0)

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
