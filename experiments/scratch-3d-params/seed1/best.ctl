# evobiped controller v1
# body: 3d
# best of evobiped evolve: seed 1, generation 279, fitness 359.763090585476, steps 3, distance 3.1338090585474827 m
# run hash 627a1c8c34507de5
# scored over the run's horizon then, 4 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = 0
f0 = 0.0

# f2 = -0.212378
f2 = -0.21237801358952182

# f4 = dr2z*dr1y - (dr12y + r7z) + (dr2z*dr1y + dr12y + gx + (dr2z*dr1y + (dr5x - dr12y) + (dr5x - (dr12y + r7z))) + (dr2z*(dr2z*dr1y) + (dr5x - dr12y)) + (dr5x - dr2z + dr1y - (dr5x - (dr2z*dr1y + (dr5x - dr2z*dr1y)))) + gx) + (dr5x - dr2z*dr1y + (dr5x - dr12y)) + (dr5x - dr2z*dr1y + (dr2z*dr1y + (dr2z*dr1y + (dr5x - dr12y) + (dr2z*dr1y + (dr5x - dr12y))) + (dr2z*dr1y + (dr2z*dr1y + (dr5x - (dr12y + r7z)))) + (dr12y + r7z)))
f4 = (+ (+ (+ (- (* dr2z dr1y) (+ dr12y r7z)) (+ (+ (+ (+ (+ (+ (* dr2z dr1y) dr12y) gx) (+ (+ (* dr2z dr1y) (- dr5x dr12y)) (- dr5x (+ dr12y r7z)))) (+ (+ (* dr2z (* dr2z dr1y)) (- dr5x dr12y)) 0.0)) (- (+ (- dr5x (+ dr2z 0.0)) dr1y) (- dr5x (+ (* dr2z dr1y) (- dr5x (* dr2z dr1y)))))) gx)) (+ (- dr5x (+ (* dr2z dr1y) 0.0)) (- dr5x dr12y))) (+ (- dr5x (* dr2z dr1y)) (+ (+ (+ (+ (* dr2z dr1y) 0.0) (+ (+ (* dr2z dr1y) (- dr5x dr12y)) (+ (+ (* dr2z dr1y) 0.0) (- dr5x dr12y)))) (+ (+ (* dr2z dr1y) (+ (* dr2z dr1y) (- dr5x (+ dr12y r7z)))) 0.0)) (+ dr12y r7z))))

# f6 = -1 + (-1 + dr14z + (-1 + (dr14z + (-1)))) + (-1 + (-1 + (dr14z + (-1) + 4.52368*dr14z + (-1)) + 4.52368*(dr14z + (-1) + dr14z))) + (dr14z + dr14z + dr14z)
f6 = (+ (+ (+ -1.0 (+ (+ -1.0 dr14z) (+ -1.0 (+ dr14z (+ -1.0 0.0))))) (+ -1.0 (+ (+ (+ -1.0 (+ (+ (+ dr14z (+ -1.0 0.0)) (* 4.523679676808197 (+ dr14z 0.0))) (+ -1.0 0.0))) (* 4.523679676808197 (+ 0.0 (+ (+ dr14z (+ -1.0 0.0)) (+ dr14z 0.0))))) (+ 0.0 0.0)))) (+ (+ dr14z (+ dr14z 0.0)) (+ dr14z 0.0)))

# f8 = -0.212378
f8 = -0.21237801358952182

# f10 = (-dr2z)*dr1y - (dr8y + r11z) + ((-dr2z)*dr1y + dr8y + gx + ((-dr2z)*dr1y + (-dr5x - dr8y) + (-dr5x - (dr8y + r11z))) + ((-dr2z)*((-dr2z)*dr1y) + (-dr5x - dr8y)) + (-dr5x - (-dr2z) + dr1y - (-dr5x - ((-dr2z)*dr1y + (-dr5x - (-dr2z)*dr1y)))) + gx) + (-dr5x - (-dr2z)*dr1y + (-dr5x - dr8y)) + (-dr5x - (-dr2z)*dr1y + ((-dr2z)*dr1y + ((-dr2z)*dr1y + (-dr5x - dr8y) + ((-dr2z)*dr1y + (-dr5x - dr8y))) + ((-dr2z)*dr1y + ((-dr2z)*dr1y + (-dr5x - (dr8y + r11z)))) + (dr8y + r11z)))
f10 = (+ (+ (+ (- (* (- 0.0 dr2z) dr1y) (+ dr8y r11z)) (+ (+ (+ (+ (+ (+ (* (- 0.0 dr2z) dr1y) dr8y) gx) (+ (+ (* (- 0.0 dr2z) dr1y) (- (- 0.0 dr5x) dr8y)) (- (- 0.0 dr5x) (+ dr8y r11z)))) (+ (+ (* (- 0.0 dr2z) (* (- 0.0 dr2z) dr1y)) (- (- 0.0 dr5x) dr8y)) 0.0)) (- (+ (- (- 0.0 dr5x) (+ (- 0.0 dr2z) 0.0)) dr1y) (- (- 0.0 dr5x) (+ (* (- 0.0 dr2z) dr1y) (- (- 0.0 dr5x) (* (- 0.0 dr2z) dr1y)))))) gx)) (+ (- (- 0.0 dr5x) (+ (* (- 0.0 dr2z) dr1y) 0.0)) (- (- 0.0 dr5x) dr8y))) (+ (- (- 0.0 dr5x) (* (- 0.0 dr2z) dr1y)) (+ (+ (+ (+ (* (- 0.0 dr2z) dr1y) 0.0) (+ (+ (* (- 0.0 dr2z) dr1y) (- (- 0.0 dr5x) dr8y)) (+ (+ (* (- 0.0 dr2z) dr1y) 0.0) (- (- 0.0 dr5x) dr8y)))) (+ (+ (* (- 0.0 dr2z) dr1y) (+ (* (- 0.0 dr2z) dr1y) (- (- 0.0 dr5x) (+ dr8y r11z)))) 0.0)) (+ dr8y r11z))))

# f12 = -1 + (-1 + dr16z + (-1 + (dr16z + (-1)))) + (-1 + (-1 + (dr16z + (-1) + 4.52368*dr16z + (-1)) + 4.52368*(dr16z + (-1) + dr16z))) + (dr16z + dr16z + dr16z)
f12 = (+ (+ (+ -1.0 (+ (+ -1.0 dr16z) (+ -1.0 (+ dr16z (+ -1.0 0.0))))) (+ -1.0 (+ (+ (+ -1.0 (+ (+ (+ dr16z (+ -1.0 0.0)) (* 4.523679676808197 (+ dr16z 0.0))) (+ -1.0 0.0))) (* 4.523679676808197 (+ 0.0 (+ (+ dr16z (+ -1.0 0.0)) (+ dr16z 0.0))))) (+ 0.0 0.0)))) (+ (+ dr16z (+ dr16z 0.0)) (+ dr16z 0.0)))

# f14 = dax_l + 0.0620928
f14 = (+ dax_l 0.06209275464935852)

# f16 = 0.453848
f16 = (+ 0.2269239939623282 0.2269239939623282)

# f18 = H(r9y)*H(r9y)
f18 = (* (+ 0.0 (+ 0.0 (+ 0.0 (H r9y)))) (H r9y))

# f20 = H(r13y)*H(r13y)
f20 = (* (+ 0.0 (+ 0.0 (+ 0.0 (H r13y)))) (H r13y))

# f22 = -dax_r + 0.0620928
f22 = (+ (- 0.0 dax_r) 0.06209275464935852)

[initial]
angles = [["hip_r_flex", 0.2], ["knee_r_flex", 0.05], ["hip_l_flex", -0.15], ["knee_l_flex", 0.1]]
flat_feet = true
forward_speed = 1.4347963128875962
lateral_speed = -0.28485408790114114

[neural]
connections = []

[[neural.oscillators]]
beta = 2.5
tau = 0.0444
tau_prime = 0.533
u0 = 5.5
w = 2.0

[[neural.oscillators]]
beta = 2.5
tau = 0.0444
tau_prime = 0.533
u0 = 5.5
w = 2.0

[[neural.oscillators]]
beta = 2.5
tau = 0.0444
tau_prime = 0.533
u0 = 5.5
w = 2.0

[[neural.oscillators]]
beta = 2.5
tau = 0.0444
tau_prime = 0.533
u0 = 5.5
w = 2.0

[[neural.oscillators]]
beta = 2.5
tau = 0.0444
tau_prime = 0.533
u0 = 5.5
w = 2.0

[[neural.oscillators]]
beta = 2.5
tau = 0.0444
tau_prime = 0.533
u0 = 5.5
w = 2.0

[[neural.oscillators]]
beta = 2.5
tau = 0.0444
tau_prime = 0.533
u0 = 5.5
w = 2.0

[[neural.oscillators]]
beta = 2.5
tau = 0.0444
tau_prime = 0.533
u0 = 5.5
w = 2.0

[[neural.oscillators]]
beta = 2.5
tau = 0.0444
tau_prime = 0.533
u0 = 6.101005449020482
w = 1.706561283432844

[[neural.oscillators]]
beta = 2.5
tau = 0.0444
tau_prime = 0.533
u0 = 7.560596516186491
w = 1.5802302361365301

[[neural.oscillators]]
beta = 2.5
tau = 0.0444
tau_prime = 0.533
u0 = 7.560596516186491
w = 1.5802302361365301

[[neural.oscillators]]
beta = 2.5
tau = 0.0444
tau_prime = 0.533
u0 = 5.5
w = 2.0

[neural.sigmoid]
gain = 1.0
range = 5.0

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
