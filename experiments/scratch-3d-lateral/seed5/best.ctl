# evobiped controller v1
# body: 3d
# best of evobiped evolve: seed 5, generation 285, fitness 495.29181002796827, steps 5, distance 1.8720281111282246 m
# run hash 0615f25d5399ded2
# scored over the run's horizon then, 4 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = K(0.0425184*r8y)
f0 = (K (* 0.042518372458218615 r8y))

# f2 = dgz - n20
f2 = (- dgz n20)

# f4 = 1.44378*(-0.678686*r13y*dr5x + 1.44378*(-0.678686*r13y) + (-0.678686*r13y*dr5x + (-0.678686)*r13y) + (-0.678686)*r13y*(-0.678686*r13y) + (-0.153416) + (-0.153416))*dr5x*r13y
f4 = (* (* (* 1.443777884326525 (+ (+ (+ (+ (+ (* (* -0.678685705659007 r13y) dr5x) (* 1.443777884326525 (* -0.678685705659007 r13y))) (+ (* (* -0.678685705659007 r13y) dr5x) (* -0.678685705659007 r13y))) (* (* -0.678685705659007 r13y) (* -0.678685705659007 r13y))) -0.1534160906912174) -0.1534160906912174)) dr5x) r13y)

# f6 = 1
f6 = (H (H (H n23)))

# f8 = dgz - n18
f8 = (- dgz n18)

# f10 = 1.44378*(-0.678686*r9y*(-dr5x) + 1.44378*(-0.678686*r9y) + (-0.678686*r9y*(-dr5x) + (-0.678686)*r9y) + (-0.678686)*r9y*(-0.678686*r9y) + (-0.153416) + (-0.153416))*(-dr5x)*r9y
f10 = (* (* (* 1.443777884326525 (+ (+ (+ (+ (+ (* (* -0.678685705659007 r9y) (- 0.0 dr5x)) (* 1.443777884326525 (* -0.678685705659007 r9y))) (+ (* (* -0.678685705659007 r9y) (- 0.0 dr5x)) (* -0.678685705659007 r9y))) (* (* -0.678685705659007 r9y) (* -0.678685705659007 r9y))) -0.1534160906912174) -0.1534160906912174)) (- 0.0 dr5x)) r9y)

# f12 = 1
f12 = (H (H (H n15)))

# f14 = 0.578314 + (n18*(0.578314 + n18*(0.578314 + n18)) + n18 + (n18*n18 + n18))
f14 = (+ 0.5783141823670598 (+ (+ (* n18 (+ 0.5783141823670598 (* n18 (+ 0.5783141823670598 n18)))) n18) (+ (* n18 n18) n18)))

# f16 = n21 + (n21 + dr2x + n21 + (n21 + dr2x) + (n21 + dr2x)) + (dr2x + (n21 + dr2x + n21))
f16 = (+ (+ n21 (+ (+ (+ (+ n21 dr2x) n21) (+ n21 dr2x)) (+ n21 dr2x))) (+ dr2x (+ (+ n21 dr2x) n21)))

# f18 = dr5x + (dr5x - (r16x - r8y)) + (dr5x + (dr5x - (dr5x - (K(dr5x - r16x) + (r16x - r8y)) + (dr5x - (r16x - r8y - (dr5x - r16x))))) + (dr5x - (r16x - r8y + K(dr5x - r16x) + (r16x - r8y)) + (dr5x - (r16x - r8y - (dr5x - r16x)))))
f18 = (+ (+ dr5x (- dr5x (- r16x r8y))) (+ (+ dr5x (- dr5x (+ (- dr5x (+ (K (- dr5x r16x)) (- r16x r8y))) (- dr5x (- (- r16x r8y) (- dr5x r16x)))))) (+ (- dr5x (+ (+ (- r16x r8y) (K (- dr5x r16x))) (- r16x r8y))) (- dr5x (- (- r16x r8y) (- dr5x r16x))))))

# f20 = -dr5x + (-dr5x - (r14x - r12y)) + (-dr5x + (-dr5x - (-dr5x - (K(-dr5x - r14x) + (r14x - r12y)) + (-dr5x - (r14x - r12y - (-dr5x - r14x))))) + (-dr5x - (r14x - r12y + K(-dr5x - r14x) + (r14x - r12y)) + (-dr5x - (r14x - r12y - (-dr5x - r14x)))))
f20 = (+ (+ (- 0.0 dr5x) (- (- 0.0 dr5x) (- r14x r12y))) (+ (+ (- 0.0 dr5x) (- (- 0.0 dr5x) (+ (- (- 0.0 dr5x) (+ (K (- (- 0.0 dr5x) r14x)) (- r14x r12y))) (- (- 0.0 dr5x) (- (- r14x r12y) (- (- 0.0 dr5x) r14x)))))) (+ (- (- 0.0 dr5x) (+ (+ (- r14x r12y) (K (- (- 0.0 dr5x) r14x))) (- r14x r12y))) (- (- 0.0 dr5x) (- (- r14x r12y) (- (- 0.0 dr5x) r14x))))))

# f22 = 0.578314 + (n20*(0.578314 + n20*(0.578314 + n20)) + n20 + (n20*n20 + n20))
f22 = (+ 0.5783141823670598 (+ (+ (* n20 (+ 0.5783141823670598 (* n20 (+ 0.5783141823670598 n20)))) n20) (+ (* n20 n20) n20)))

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
beta = 2.5325317807662415
tau = 0.0444
tau_prime = 0.533
u0 = 0.6482201078892587
w = 2.111953750544671

[[neural.oscillators]]
beta = 1.0301550556029067
tau = 0.0444
tau_prime = 0.533
u0 = 6.793120157307671
w = 1.42762935754906

[[neural.oscillators]]
beta = 1.0301550556029067
tau = 0.0444
tau_prime = 0.533
u0 = 6.793120157307671
w = 1.42762935754906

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
