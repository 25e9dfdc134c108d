# evobiped controller v1
# body: planar
# best of evobiped evolve: seed 2, generation 240, fitness 1437.1171493371216, steps 19, distance 4.604911144673433 m
# run hash 61321ac73d2f5092
# scored over the run's horizon then, 8 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = 1.00243*(day_l + 0.125649) + 0.00925258
f0 = (+ (* 1.0024340454015959 (+ day_l 0.12564901449570673)) 0.009252579959040719)

# f2 = -1.18702*(8.11113*dr12y + 0.113016) + (-0.626778)
f2 = (+ (* -1.187017628789387 (+ (* 8.111130262291162 dr12y) 0.11301604057746828)) -0.6267778710427061)

# f4 = -1.5329*(K(s_l) + day_r*gz + H(s_l) + (r11y*day_r - (dr5y + r14y - (n3 + n12)) - day_l*day_r)*(n3 - dr15y - (-1.84019*dr12y + K(s_l)))*(n3 - dr15y - r11y*n12) - K(r2y*(day_r - day_l - day_l) - H(r12y) - ((day_r - day_l)*n2*(H(-0.563636 + dgz) - (dr13y + r14y - (n3 + n5))) - H(n16)))) + 0.688913
f4 = (+ (* -1.5328969931539336 (- (+ (+ (+ (K (K s_l)) (* day_r gz)) (K (H s_l))) (* (* (- (- (* r11y day_r) (- (+ dr5y r14y) (+ n3 n12))) (* day_l day_r)) (- (- n3 dr15y) (+ (* -1.840192022483227 dr12y) (K s_l)))) (- (- n3 dr15y) (* r11y n12)))) (K (- (- (* r2y (- (- day_r day_l) day_l)) (H r12y)) (- (* (* (- day_r day_l) n2) (- (H (+ -0.5636355993835448 dgz)) (- (+ dr13y r14y) (+ n3 n5)))) (H n16)))))) 0.6889128542658809)

# f6 = 0.566543*(9.98512*(0.432485*(n2*n2))) + 0.00336336
f6 = (+ (* 0.5665429312432316 (* 9.985124096536849 (* 0.43248534503446584 (* n2 n2)))) 0.003363356531298531)

# f8 = -1.18702*(8.11113*dr8y + 0.113016) + (-0.626778)
f8 = (+ (* -1.187017628789387 (+ (* 8.111130262291162 dr8y) 0.11301604057746828)) -0.6267778710427061)

# f10 = -1.5329*(K(s_r) + day_l*gz + H(s_r) + (r7y*day_l - (dr5y + r16y - (n9 + n6)) - day_r*day_l)*(n9 - dr17y - (-1.84019*dr8y + K(s_r)))*(n9 - dr17y - r7y*n6) - K(r2y*(day_l - day_r - day_r) - H(r8y) - ((day_l - day_r)*n8*(H(-0.563636 + dgz) - (dr9y + r16y - (n9 + n11))) - H(n17)))) + 0.688913
f10 = (+ (* -1.5328969931539336 (- (+ (+ (+ (K (K s_r)) (* day_l gz)) (K (H s_r))) (* (* (- (- (* r7y day_l) (- (+ dr5y r16y) (+ n9 n6))) (* day_r day_l)) (- (- n9 dr17y) (+ (* -1.840192022483227 dr8y) (K s_r)))) (- (- n9 dr17y) (* r7y n6)))) (K (- (- (* r2y (- (- day_l day_r) day_r)) (H r8y)) (- (* (* (- day_l day_r) n8) (- (H (+ -0.5636355993835448 dgz)) (- (+ dr9y r16y) (+ n9 n11)))) (H n17)))))) 0.6889128542658809)

# f12 = 0.566543*(9.98512*(0.432485*(n8*n8))) + 0.00336336
f12 = (+ (* 0.5665429312432316 (* 9.985124096536849 (* 0.43248534503446584 (* n8 n8)))) 0.003363356531298531)

# f14 = 2.1154*(2.56657*(0.14302*(K(ay_l)*H(day_r) + n0 + (-0.16411) + 0.486582)) + 0.411828)
f14 = (* 2.1154031671553617 (+ (* 2.5665743008493753 (* 0.14302031580614707 (+ (+ (+ (* (K ay_l) (H day_r)) n0) -0.16411024831939708) 0.48658165013408716))) 0.41182810927037))

# f16 = 9.5197
f16 = (+ (* 2.4584430618228077 3.7008006547956587) 0.4214875575916889)

# f18 = H(day_l)
f18 = (+ (* 1.0 (+ (+ (* 1.0 (H day_l)) 0.0) 0.0)) 0.0)

# f20 = H(day_r)
f20 = (+ (* 1.0 (+ (+ (* 1.0 (H day_r)) 0.0) 0.0)) 0.0)

# f22 = 2.1154*(2.56657*(0.14302*(K(ay_r)*H(day_l) + n0 + (-0.16411) + 0.486582)) + 0.411828)
f22 = (* 2.1154031671553617 (+ (* 2.5665743008493753 (* 0.14302031580614707 (+ (+ (+ (* (K ay_r) (H day_l)) n0) -0.16411024831939708) 0.48658165013408716))) 0.41182810927037))

[walk]
seconds = 8.0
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
