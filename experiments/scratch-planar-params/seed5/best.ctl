# evobiped controller v1
# body: planar
# best of evobiped evolve: seed 5, generation 277, fitness 5274.339933589361, steps 48, distance 28.02310231187832 m
# run hash 5bb22b1a8799d4a7
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = 25.8334*(1 - (ay_r - H(1 - r9y*n14))) + 0.0195172
f0 = (+ (* 25.833355819218752 (- (H (K ay_r)) (- ay_r (H (- (H (H (K ay_r))) (* r9y n14)))))) 0.019517154565906674)

# f2 = ((K(K(dr13y) - (day_l - dr13y)) + H(day_l))*(H(day_l)*(day_l*(dr13y - (-0.289552)) - K(day_l))*K(dr13y)) - ((dr13y + day_l - (-2.61977))*dr13y - (4.86598*K(dr13y) + (day_l - dr13y))) + K(4.77296*(H(day_l)*(day_l*dr13y) + (day_l - dr13y) - 1)))*(H(day_l)*((dr13y + day_l - (-2))*dr13y - (3.95226*(day_l*dr13y) + (day_l - dr13y)))*K(-2.42277 + dr5y - day_l*K(day_l - (day_l*day_l - day_l*dr13y)))) - ((dr13y + day_l - H(dgz))*dr13y - (2.9945*(day_l - (K(dr13y) - day_l)) + (K(day_l) - dr13y)))
f2 = (- (* (+ (- (* (+ (K (- (K dr13y) (- day_l dr13y))) (K (H day_l))) (* (* (H day_l) (- (* day_l (- dr13y -0.28955238215660634)) (K day_l))) (K dr13y))) (- (* (- (+ dr13y day_l) -2.619765739955082) dr13y) (+ (* 4.865982394850215 (K dr13y)) (- day_l dr13y)))) (K (* 4.772956275134607 (- (+ (* (K (H day_l)) (* day_l dr13y)) (- day_l dr13y)) (H (- day_l day_l)))))) (* (* (H day_l) (- (* (- (+ dr13y day_l) -2.0) dr13y) (+ (* 3.9522602588179714 (* day_l dr13y)) (- day_l dr13y)))) (K (- (+ -2.4227694107054556 dr5y) (* day_l (K (- day_l (- (* day_l day_l) (* day_l dr13y))))))))) (- (* (- (+ dr13y day_l) (H dgz)) dr13y) (+ (* 2.9945040766053044 (- day_l (- (K dr13y) day_l))) (- (K day_l) dr13y))))

# f4 = K(r11y*K(r11y*(r11y + (-0.0906366)) + 0.646878 + (K(H(r11y) + (-0.15749)) + 1.41754*H(r11y)) + 2*K(r11y)))
f4 = (K (* r11y (K (+ (+ (+ (* r11y (+ r11y -0.09063663727584043)) 0.6468781900997563) (+ (K (+ (H r11y) -0.15748977136465894)) (* 1.4175359236768814 (H r11y)))) (* 2.0 (K r11y))))))

# f6 = n7 + (K(n7) + 0.386471*(-0.0246004 + (-n7)) + (n7 - (K(n7) - (r13y - (n7*dr8y - K(n7)*0.0191828)))) - (1 - (K(n7) + (-0.383817 + n7 + n7)))) + (K(n7) + (-0.328799) + (n7 - (K(n7) - (r13y - (n7*dr8y - K(n7)*K(n7))))) - (1 - (K(n7) + (-0.597706 + n7 + n7))))
f6 = (+ (+ n7 (- (+ (+ (K n7) (* 0.38647091564015135 (+ -0.024600428513591566 (- (K -0.05724105894350838) n7)))) (- n7 (- (K n7) (- r13y (- (* n7 dr8y) (* (K n7) 0.01918280961266261)))))) (- (K (H (K (- n7 n7)))) (+ (K n7) (+ (+ -0.38381723965912873 n7) n7))))) (- (+ (+ (K n7) (* 0.5357192570400569 (+ -0.613751917737665 (K -0.14545700011273183)))) (- n7 (- (K n7) (- r13y (- (* n7 dr8y) (* (K n7) (K n7))))))) (- (K (H (K (- -1.0 n7)))) (+ (K n7) (+ (+ -0.5977056395032381 n7) n7)))))

# f8 = ((K(K(dr9y) - (day_r - dr9y)) + H(day_r))*(H(day_r)*(day_r*(dr9y - (-0.289552)) - K(day_r))*K(dr9y)) - ((dr9y + day_r - (-2.61977))*dr9y - (4.86598*K(dr9y) + (day_r - dr9y))) + K(4.77296*(H(day_r)*(day_r*dr9y) + (day_r - dr9y) - 1)))*(H(day_r)*((dr9y + day_r - (-2))*dr9y - (3.95226*(day_r*dr9y) + (day_r - dr9y)))*K(-2.42277 + dr5y - day_r*K(day_r - (day_r*day_r - day_r*dr9y)))) - ((dr9y + day_r - H(dgz))*dr9y - (2.9945*(day_r - (K(dr9y) - day_r)) + (K(day_r) - dr9y)))
f8 = (- (* (+ (- (* (+ (K (- (K dr9y) (- day_r dr9y))) (K (H day_r))) (* (* (H day_r) (- (* day_r (- dr9y -0.28955238215660634)) (K day_r))) (K dr9y))) (- (* (- (+ dr9y day_r) -2.619765739955082) dr9y) (+ (* 4.865982394850215 (K dr9y)) (- day_r dr9y)))) (K (* 4.772956275134607 (- (+ (* (K (H day_r)) (* day_r dr9y)) (- day_r dr9y)) (H (- day_r day_r)))))) (* (* (H day_r) (- (* (- (+ dr9y day_r) -2.0) dr9y) (+ (* 3.9522602588179714 (* day_r dr9y)) (- day_r dr9y)))) (K (- (+ -2.4227694107054556 dr5y) (* day_r (K (- day_r (- (* day_r day_r) (* day_r dr9y))))))))) (- (* (- (+ dr9y day_r) (H dgz)) dr9y) (+ (* 2.9945040766053044 (- day_r (- (K dr9y) day_r))) (- (K day_r) dr9y))))

# f10 = K(r7y*K(r7y*(r7y + (-0.0906366)) + 0.646878 + (K(H(r7y) + (-0.15749)) + 1.41754*H(r7y)) + 2*K(r7y)))
f10 = (K (* r7y (K (+ (+ (+ (* r7y (+ r7y -0.09063663727584043)) 0.6468781900997563) (+ (K (+ (H r7y) -0.15748977136465894)) (* 1.4175359236768814 (H r7y)))) (* 2.0 (K r7y))))))

# f12 = n13 + (K(n13) + 0.386471*(-0.0246004 + (-n13)) + (n13 - (K(n13) - (r9y - (n13*dr12y - K(n13)*0.0191828)))) - (1 - (K(n13) + (-0.383817 + n13 + n13)))) + (K(n13) + (-0.328799) + (n13 - (K(n13) - (r9y - (n13*dr12y - K(n13)*K(n13))))) - (1 - (K(n13) + (-0.597706 + n13 + n13))))
f12 = (+ (+ n13 (- (+ (+ (K n13) (* 0.38647091564015135 (+ -0.024600428513591566 (- (K -0.05724105894350838) n13)))) (- n13 (- (K n13) (- r9y (- (* n13 dr12y) (* (K n13) 0.01918280961266261)))))) (- (K (H (K (- n13 n13)))) (+ (K n13) (+ (+ -0.38381723965912873 n13) n13))))) (- (+ (+ (K n13) (* 0.5357192570400569 (+ -0.613751917737665 (K -0.14545700011273183)))) (- n13 (- (K n13) (- r9y (- (* n13 dr12y) (* (K n13) (K n13))))))) (- (K (H (K (- -1.0 n13)))) (+ (K n13) (+ (+ -0.5977056395032381 n13) n13)))))

# f14 = H(n9) + (-0.432747 + n9)
f14 = (+ (H n9) (+ -0.4327470611266749 n9))

# f16 = 16*(1 + (-0.5 + n15))
f16 = (+ (* 16.0 (+ (H (* (K dr16y) (+ 0.0 0.0))) (+ -0.5 n15))) 0.0)

# f18 = 0
f18 = (+ (* 16.0 (H (- -0.21070112954452008 (H (H (K (+ n9 (+ n9 n9)))))))) 0.0)

# f20 = 0
f20 = (+ (* 16.0 (H (- -0.21070112954452008 (H (H (K (+ n3 (+ n3 n3)))))))) 0.0)

# f22 = H(n3) + (-0.432747 + n3)
f22 = (+ (H n3) (+ -0.4327470611266749 n3))

[initial]
angles = [["hip_r_flex", 0.2], ["knee_r_flex", 0.05], ["hip_l_flex", -0.15], ["knee_l_flex", 0.1]]
flat_feet = true
forward_speed = 1.2773813158693765
lateral_speed = 0.0

[walk]
dt = 0.0005
seconds = 20.0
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
