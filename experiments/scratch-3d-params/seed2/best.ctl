# evobiped controller v1
# body: 3d
# best of evobiped evolve: seed 2, generation 231, fitness 318.3333754245622, steps 3, distance 1.1258921631192829 m
# run hash dc1142e566819b62
# scored over the run's horizon then, 4 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = 4*r14z + 4*r14z
f0 = (+ (+ (* 4.0 r14z) (* 4.0 r14z)) 0.0)

# f2 = 2*(r1y + (r1y + dr2z))
f2 = (* 2.0 (+ r1y (+ r1y dr2z)))

# f4 = gz - dr7y + (gz - dr7y) - (gz - dr7y - dr7y) - dr7y - dr7y + (gz - dr7y - dr7y - dr7y - dr7y) + (gz - dr7y - dr7y + (gz - dr7y) - (gz - dr7y) - dr7y - dr7y)
f4 = (+ (+ (- (- (- (+ (- gz dr7y) (- gz dr7y)) (- (- gz dr7y) dr7y)) dr7y) dr7y) (- (- (- (- gz dr7y) dr7y) dr7y) dr7y)) (- (- (- (+ (- (- gz dr7y) dr7y) (- gz dr7y)) (- gz dr7y)) dr7y) dr7y))

# f6 = 2*(2*(2*(-1*H(-1*dr13y - K(n11)))) + K(n11)) + K(2*H(H(-K(n11)) - (-1 - (-1*dr13y - K(n11)))))
f6 = (+ (* 2.0 (+ (* 2.0 (* 2.0 (* (* -0.5 2.0) (H (- (* (* -0.5 2.0) dr13y) (K n11)))))) (K n11))) (K (* 2.0 (H (- (H (- (- (K n11) (K n11)) (K n11))) (- (* -0.5 2.0) (- (* (* -0.5 2.0) dr13y) (K n11))))))))

# f8 = 2*(r1y + (r1y + (-dr2z)))
f8 = (* 2.0 (+ r1y (+ r1y (- 0.0 dr2z))))

# f10 = gz - dr11y + (gz - dr11y) - (gz - dr11y - dr11y) - dr11y - dr11y + (gz - dr11y - dr11y - dr11y - dr11y) + (gz - dr11y - dr11y + (gz - dr11y) - (gz - dr11y) - dr11y - dr11y)
f10 = (+ (+ (- (- (- (+ (- gz dr11y) (- gz dr11y)) (- (- gz dr11y) dr11y)) dr11y) dr11y) (- (- (- (- gz dr11y) dr11y) dr11y) dr11y)) (- (- (- (+ (- (- gz dr11y) dr11y) (- gz dr11y)) (- gz dr11y)) dr11y) dr11y))

# f12 = 2*(2*(2*(-1*H(-1*dr9y - K(n5)))) + K(n5)) + K(2*H(H(-K(n5)) - (-1 - (-1*dr9y - K(n5)))))
f12 = (+ (* 2.0 (+ (* 2.0 (* 2.0 (* (* -0.5 2.0) (H (- (* (* -0.5 2.0) dr9y) (K n5)))))) (K n5))) (K (* 2.0 (H (- (H (- (- (K n5) (K n5)) (K n5))) (- (* -0.5 2.0) (- (* (* -0.5 2.0) dr9y) (K n5))))))))

# f14 = 0
f14 = (+ (+ (+ (+ 0.0 0.0) 0.0) 0.0) 0.0)

# f16 = 2 + (dr17y + 2*dr8y + (2 + dr8y) + (dr17y + 2*dr8y) + (dr8y + (dr17y + 2*(2*dr8y) + 2)) + (2*dr8y + dr8y + (dr17y + (2*dr8y + dr8y) + 2*dr8y) + 2*dr8y))
f16 = (+ 2.0 (+ (+ (+ (+ (+ dr17y (+ 0.0 (* 2.0 dr8y))) (+ 2.0 dr8y)) (+ dr17y (* 2.0 dr8y))) (+ (+ 0.0 dr8y) (+ (+ dr17y (* 2.0 (* 2.0 dr8y))) 2.0))) (+ (+ (+ (* 2.0 dr8y) dr8y) (+ (+ dr17y (+ (* 2.0 dr8y) dr8y)) (* 2.0 dr8y))) (* 2.0 dr8y))))

# f18 = 0
f18 = (* (* (* 0.0 0.0) 0.0) 0.0)

# f20 = 0
f20 = (* (* (* 0.0 0.0) 0.0) 0.0)

# f22 = 0
f22 = (+ (+ (+ (+ 0.0 0.0) 0.0) 0.0) 0.0)

[initial]
angles = [["hip_r_flex", 0.2], ["knee_r_flex", 0.05], ["hip_l_flex", -0.15], ["knee_l_flex", 0.1]]
flat_feet = true
forward_speed = 1.2377050671994099
lateral_speed = 0.2953413063950259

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
u0 = 3.022152212362908
w = 1.3489529630617705

[[neural.oscillators]]
beta = 2.5
tau = 0.0444
tau_prime = 0.533
u0 = 5.567053977981706
w = 0.9570960955478756

[[neural.oscillators]]
beta = 2.5
tau = 0.0444
tau_prime = 0.533
u0 = 5.567053977981706
w = 0.9570960955478756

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
