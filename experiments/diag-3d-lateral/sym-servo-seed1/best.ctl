# evobiped controller v1
# body: 3d
# best of evobiped evolve: seed 1, generation 73, fitness 282.25987375675345, steps 3, distance 2.0037053209201523 m
# run hash 21c26914bb770225
# scored over the run's horizon then, 4 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = (H(-1.01926*dr16y) + (dr7x + dr11z - K(n8)*((n15 + (r2x + n15))*((n3*dr14x + dr16y)*dr14x))*(n3*dr14x*(H(n0)*gx + 0.980891 + (-0.0636747)))))*((H(dr1z*dr14y) + (dr7x + dr11z))*(-2.54771*dr16y + dr16y)) + ((K(n8) + (2.58172*(-0.700236*(n15 + dr1x)) + (-7.9478) + 0.210497))*(n15 + dr1x) + dr16y)
f0 = (+ (* (+ (H (* -1.0192608254596365 dr16y)) (- (+ dr7x dr11z) (* (* (K n8) (* (+ n15 (+ r2x n15)) (* (+ (* n3 dr14x) dr16y) dr14x))) (* (* n3 dr14x) (+ (+ (* (H n0) gx) 0.9808906351548289) -0.0636747041876217))))) (* (+ (H (* dr1z dr14y)) (- (+ dr7x dr11z) (* 0.5263037446318356 (K (* 2.4498120910475394 -0.7640156497469779))))) (+ (* -2.54770568821153 dr16y) dr16y))) (+ (* (+ (K n8) (+ (+ (* 2.5817247279969653 (* -0.7002356397816653 (+ n15 dr1x))) (+ (* 14.032334209886379 -0.513349461753573) -0.7443107605297721)) 0.2104970492410018)) (+ n15 dr1x)) dr16y))

# f2 = r16x*H(dr16x) - 1 - (1 - (dr2x + n2))
f2 = (- (- (* r16x (H dr16x)) (H (H (* az_l (K (+ r12y 0.09763391706826567)))))) (- (H (H (+ (* (K (+ r12y -0.23627461247596873)) r12y) (+ (* (* az_l (+ r12y -0.05463438324111253)) r12y) 0.09087252183112773)))) (+ dr2x n2)))

# f4 = 3.13257*(0.52898*(r16x - r9x - H(K((r16x - r9x)*(r16x - r9x)) - H(n18*gx - (r16x - r9x - n18*gx))))) + (-0.290549)
f4 = (+ (* 3.132573264105515 (* 0.5289796638221548 (- (- (- r16x r9x) (* (K -0.35270335582602713) gx)) (H (- (K (* (- r16x r9x) (- r16x r9x))) (H (- (* n18 gx) (- (- r16x r9x) (* n18 gx))))))))) -0.29054856783910665)

# f6 = 1.51427*(dr9x + dr2y) + (-0.238082)
f6 = (+ (* 1.514274052071345 (+ dr9x dr2y)) -0.23808168628614793)

# f8 = r14x*H(dr14x) - 1 - (1 - (-dr2x + n8))
f8 = (- (- (* r14x (H dr14x)) (H (H (* (- 0.0 az_r) (K (+ r8y 0.09763391706826567)))))) (- (H (H (+ (* (K (+ r8y -0.23627461247596873)) r8y) (+ (* (* (- 0.0 az_r) (+ r8y -0.05463438324111253)) r8y) 0.09087252183112773)))) (+ (- 0.0 dr2x) n8)))

# f10 = 3.13257*(0.52898*(r14x - r13x - H(K((r14x - r13x)*(r14x - r13x)) - H(n20*gx - (r14x - r13x - n20*gx))))) + (-0.290549)
f10 = (+ (* 3.132573264105515 (* 0.5289796638221548 (- (- (- r14x r13x) (* (K -0.35270335582602713) gx)) (H (- (K (* (- r14x r13x) (- r14x r13x))) (H (- (* n20 gx) (- (- r14x r13x) (* n20 gx))))))))) -0.29054856783910665)

# f12 = 1.51427*(dr13x + dr2y) + (-0.238082)
f12 = (+ (* 1.514274052071345 (+ dr13x dr2y)) -0.23808168628614793)

# f14 = 7.9553*(0.980037*H(1 + (dr2z - dr16z)))
f14 = (+ (* 7.955302700554737 (* 0.9800366463429324 (H (+ (H (+ 0.19761686770378378 0.19761686770378378)) (- dr2z dr16z))))) 0.0)

# f16 = 4*(1.34613*(n9*n9))
f16 = (+ (* 4.0 (* 1.3461310064149838 (* n9 n9))) 0.0)

# f18 = 4*(4*(r8y + (dr1z - n13)) + (H(r8y + 4*(-8*dax_r)) - (dr1z - n13 - 4*(-8*dax_r) + H(K(H(dr5z) + day_l) + (r5y - r13x + (dr1z - n13))))))
f18 = (+ (* 4.0 (+ (* 4.0 (+ r8y (- dr1z n13))) (- (H (+ r8y (* 4.0 (* -8.0 dax_r)))) (+ (- (- dr1z n13) (* 4.0 (* -8.0 dax_r))) (H (+ (K (+ (H dr5z) day_l)) (+ (- r5y r13x) (- dr1z n13)))))))) 0.0)

# f20 = 4*(4*(r12y + (-dr1z - n7)) + (H(r12y + 4*(-8*(-dax_l))) - (-dr1z - n7 - 4*(-8*(-dax_l)) + H(K(H(-dr5z) + day_r) + (r5y - r9x + (-dr1z - n7))))))
f20 = (+ (* 4.0 (+ (* 4.0 (+ r12y (- (- 0.0 dr1z) n7))) (- (H (+ r12y (* 4.0 (* -8.0 (- 0.0 dax_l))))) (+ (- (- (- 0.0 dr1z) n7) (* 4.0 (* -8.0 (- 0.0 dax_l)))) (H (+ (K (+ (H (- 0.0 dr5z)) day_r)) (+ (- r5y r9x) (- (- 0.0 dr1z) n7)))))))) 0.0)

# f22 = 7.9553*(0.980037*H(1 + (-dr2z - dr14z)))
f22 = (+ (* 7.955302700554737 (* 0.9800366463429324 (H (+ (H (+ 0.19761686770378378 0.19761686770378378)) (- (- 0.0 dr2z) dr14z))))) 0.0)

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
