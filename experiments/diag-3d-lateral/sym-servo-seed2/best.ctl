# evobiped controller v1
# body: 3d
# best of evobiped evolve: seed 2, generation 84, fitness 424.84202258063664, steps 4, distance 1.5472999724399237 m
# run hash 403a69e43cbd44a8
# scored over the run's horizon then, 4 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = 2*(gy*(gy*gy))*gy
f0 = (* (* 2.0 (* gy (* gy gy))) gy)

# f2 = 2*(K(r16z*dr17y - K(n11)) - (H(n2) - K(dax_l)) - r16z*dr17y*r1z) - H(n2) - K(K((n7 - n22)*K(dax_l))*H(r16z)) - (r16z*dr17y*K(dax_l) - (H(n2) - K(dax_l)) - H(r16z*dr17y))*r1z
f2 = (- (- (- (* 2.0 (- (- (K (- (* r16z dr17y) (K n11))) (- (H n2) (K dax_l))) (* (* r16z dr17y) r1z))) (- (H n2) (K (* (- (* r16z dr17y) (* r16z dr17y)) (K dax_l))))) (K (* (K (* (- n7 n22) (K dax_l))) (H r16z)))) (* (- (- (* (* r16z dr17y) (K dax_l)) (- (H n2) (K dax_l))) (H (* r16z dr17y))) r1z))

# f4 = H(dr1z) - K((dr2x + 1)*H(dr1z)*(dr2x + (n12 + dr5x + (dr2x + dr16x*n12))) + (dr2x + H(r16z)*H(r16z)))*(H(r16z) + (dr2x + (K(dr16x*(n12 + dr5x)) + dr1z) - H(dr1z)))
f4 = (- (H dr1z) (* (K (+ (* (* (+ dr2x (H (H dr1z))) (H dr1z)) (+ dr2x (+ (+ n12 dr5x) (+ dr2x (* dr16x n12))))) (+ dr2x (* (H r16z) (H r16z))))) (+ (H r16z) (- (+ dr2x (+ (K (* dr16x (+ n12 dr5x))) dr1z)) (H dr1z)))))

# f6 = n9 + 0.5*(K(n9) + 2 + 2 + (n9 + 2 + K(n9 + r14z)))
f6 = (+ n9 (* 0.5 (+ (+ (+ (K n9) 2.0) 2.0) (+ (+ n9 2.0) (K (+ n9 r14z))))))

# f8 = 2*(K(r14z*dr15y - K(n5)) - (H(n8) - K(-dax_r)) - r14z*dr15y*(-r1z)) - H(n8) - K(K((n13 - n14)*K(-dax_r))*H(r14z)) - (r14z*dr15y*K(-dax_r) - (H(n8) - K(-dax_r)) - H(r14z*dr15y))*(-r1z)
f8 = (- (- (- (* 2.0 (- (- (K (- (* r14z dr15y) (K n5))) (- (H n8) (K (- 0.0 dax_r)))) (* (* r14z dr15y) (- 0.0 r1z)))) (- (H n8) (K (* (- (* r14z dr15y) (* r14z dr15y)) (K (- 0.0 dax_r)))))) (K (* (K (* (- n13 n14) (K (- 0.0 dax_r)))) (H r14z)))) (* (- (- (* (* r14z dr15y) (K (- 0.0 dax_r))) (- (H n8) (K (- 0.0 dax_r)))) (H (* r14z dr15y))) (- 0.0 r1z)))

# f10 = H(-dr1z) - K((-dr2x + 1)*H(-dr1z)*(-dr2x + (n6 + (-dr5x) + (-dr2x + dr14x*n6))) + (-dr2x + H(r14z)*H(r14z)))*(H(r14z) + (-dr2x + (K(dr14x*(n6 + (-dr5x))) + (-dr1z)) - H(-dr1z)))
f10 = (- (H (- 0.0 dr1z)) (* (K (+ (* (* (+ (- 0.0 dr2x) (H (H (- 0.0 dr1z)))) (H (- 0.0 dr1z))) (+ (- 0.0 dr2x) (+ (+ n6 (- 0.0 dr5x)) (+ (- 0.0 dr2x) (* dr14x n6))))) (+ (- 0.0 dr2x) (* (H r14z) (H r14z))))) (+ (H r14z) (- (+ (- 0.0 dr2x) (+ (K (* dr14x (+ n6 (- 0.0 dr5x)))) (- 0.0 dr1z))) (H (- 0.0 dr1z))))))

# f12 = n3 + 0.5*(K(n3) + 2 + 2 + (n3 + 2 + K(n3 + r16z)))
f12 = (+ n3 (* 0.5 (+ (+ (+ (K n3) 2.0) 2.0) (+ (+ n3 2.0) (K (+ n3 r16z))))))

# f14 = K(day_l) + day_l + (day_l + day_l - day_l) + (day_l + (day_l + day_l))
f14 = (+ (+ (+ (K day_l) day_l) (- (+ day_l day_l) day_l)) (+ (+ day_l (+ (+ day_l day_l) 0.0)) 0.0))

# f16 = H((n19 + K(r16z*((-0.689041 + dr16z)*K(r5x))))*(r16z + dr16z) - (-1*r5x + (-0.689041 - az_r)) - ((K(ay_r) + (-0.689041 - az_r))*(n8 - 0.495915) + (-1)*r5x)) - K(((n16 + dr1z)*K(ay_r) - K((dr1z - n16)*K(ay_r)))*((r16z + dr16z)*(K((dr1z - n16)*K(ay_r))*K(r5x))))
f16 = (- (H (- (- (* (+ n19 (K (* r16z (* (+ -0.6890410636072029 dr16z) (K r5x))))) (+ r16z dr16z)) (+ (* -1.0 r5x) (- -0.6890410636072029 az_r))) (+ (* (+ (K ay_r) (- -0.6890410636072029 az_r)) (- n8 0.49591548751074543)) (* -1.0 r5x)))) (K (* (- (* (+ n16 dr1z) (K ay_r)) (K (* (- dr1z n16) (K ay_r)))) (* (+ r16z dr16z) (* (K (* (- dr1z n16) (K ay_r))) (K r5x))))))

# f18 = dr2x - (-0.11028)*(dr2x - r16z)
f18 = (- dr2x (* -0.11028024240976664 (- dr2x r16z)))

# f20 = -dr2x - (-0.11028)*(-dr2x - r14z)
f20 = (- (- 0.0 dr2x) (* -0.11028024240976664 (- (- 0.0 dr2x) r14z)))

# f22 = K(day_r) + day_r + (day_r + day_r - day_r) + (day_r + (day_r + day_r))
f22 = (+ (+ (+ (K day_r) day_r) (- (+ day_r day_r) day_r)) (+ (+ day_r (+ (+ day_r day_r) 0.0)) 0.0))

[initial]
forward_speed = 0.3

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
u0 = 5.5
w = 1.0

[[neural.oscillators]]
beta = 2.5
tau = 0.0444
tau_prime = 0.533
u0 = 5.5
w = 1.0

[[neural.oscillators]]
beta = 2.5
tau = 0.0444
tau_prime = 0.533
u0 = 5.5
w = 1.0

[[neural.oscillators]]
beta = 2.5
tau = 0.0444
tau_prime = 0.533
u0 = 5.5
w = 2.0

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
