# evobiped controller v1
# body: 3d
# best of evobiped evolve: seed 3, generation 180, fitness 544.756631928112, steps 5, distance 2.5582891239565355 m
# run hash 17ea6567ed5e5af5
# scored over the run's horizon then, 4 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = 2*(-4*dr5y)
f0 = (* 2.0 (+ (+ (* -4.0 dr5y) 0.0) 0.0))

# f2 = az_l + (az_l + az_l) + (az_l + az_l*(az_l + (az_l + az_l)*az_l + az_l + (az_l + az_l + az_l*az_l)))
f2 = (+ (+ az_l (+ (+ (+ az_l 0.0) (+ az_l 0.0)) (+ 0.0 0.0))) (+ az_l (* (+ az_l 0.0) (+ (+ (+ az_l (* (+ (+ az_l 0.0) (+ az_l 0.0)) az_l)) (+ az_l 0.0)) (+ (+ (+ (+ az_l 0.0) (+ az_l 0.0)) (+ 0.0 0.0)) (* (+ az_l 0.0) az_l))))))

# f4 = r11x + (-n18 + (r11x + (r11x - n18) + (r11x - n18 - n18 - n18))) - n18 + (r11x + (n18 + (r11x - n18)) + (r11x + (r11x - n18)))
f4 = (+ (- (+ (+ r11x (+ (- (- r11x r11x) n18) (+ (+ r11x (- r11x n18)) (- (- (- r11x n18) n18) n18)))) 0.0) n18) (+ (+ r11x (+ n18 (- r11x n18))) (+ (+ r11x (- r11x n18)) 0.0)))

# f6 = n21*(n21*n21)
f6 = (* n21 (* n21 n21))

# f8 = -az_r + (-az_r + (-az_r)) + (-az_r + (-az_r)*(-az_r + (-az_r + (-az_r))*(-az_r) + (-az_r) + (-az_r + (-az_r) + (-az_r)*(-az_r))))
f8 = (+ (+ (- 0.0 az_r) (+ (+ (+ (- 0.0 az_r) 0.0) (+ (- 0.0 az_r) 0.0)) (+ 0.0 0.0))) (+ (- 0.0 az_r) (* (+ (- 0.0 az_r) 0.0) (+ (+ (+ (- 0.0 az_r) (* (+ (+ (- 0.0 az_r) 0.0) (+ (- 0.0 az_r) 0.0)) (- 0.0 az_r))) (+ (- 0.0 az_r) 0.0)) (+ (+ (+ (+ (- 0.0 az_r) 0.0) (+ (- 0.0 az_r) 0.0)) (+ 0.0 0.0)) (* (+ (- 0.0 az_r) 0.0) (- 0.0 az_r)))))))

# f10 = r7x + (-n20 + (r7x + (r7x - n20) + (r7x - n20 - n20 - n20))) - n20 + (r7x + (n20 + (r7x - n20)) + (r7x + (r7x - n20)))
f10 = (+ (- (+ (+ r7x (+ (- (- r7x r7x) n20) (+ (+ r7x (- r7x n20)) (- (- (- r7x n20) n20) n20)))) 0.0) n20) (+ (+ r7x (+ n20 (- r7x n20))) (+ (+ r7x (- r7x n20)) 0.0)))

# f12 = n19*(n19*n19)
f12 = (* n19 (* n19 n19))

# f14 = 0
f14 = (* (K (* (* 0.0 0.0) r15y)) r15y)

# f16 = n18
f16 = n18

# f18 = ((((r1y - daz_r)*r1y - daz_r)*r1y - daz_r)*r1y*(r1y - daz_r)*r1y - daz_r)*r1y
f18 = (* (- (* (* (* (- (* (- (* (- r1y daz_r) r1y) daz_r) r1y) daz_r) r1y) (- r1y daz_r)) r1y) daz_r) r1y)

# f20 = ((((r1y - (-daz_l))*r1y - (-daz_l))*r1y - (-daz_l))*r1y*(r1y - (-daz_l))*r1y - (-daz_l))*r1y
f20 = (* (- (* (* (* (- (* (- (* (- r1y (- 0.0 daz_l)) r1y) (- 0.0 daz_l)) r1y) (- 0.0 daz_l)) r1y) (- r1y (- 0.0 daz_l))) r1y) (- 0.0 daz_l)) r1y)

# f22 = 0
f22 = (* (K (* (* 0.0 0.0) r17y)) r17y)

[initial]
alternate = 0.6353378613606866
angles = [["hip_r_flex", 0.2], ["knee_r_flex", 0.05], ["hip_l_flex", -0.15], ["knee_l_flex", 0.1]]
flat_feet = true
forward_speed = 0.3
lateral_speed = 0.0

[[neural.connections]]
from = 8
to = 2
weight = -1.9878408223184763

[[neural.connections]]
from = 2
to = 8
weight = -1.9878408223184763

[[neural.connections]]
from = 9
to = 3
weight = -1.9878408223184763

[[neural.connections]]
from = 3
to = 9
weight = -1.9878408223184763

[[neural.connections]]
from = 3
to = 4
weight = -0.6127160196023194

[[neural.connections]]
from = 2
to = 5
weight = -0.6127160196023194

[[neural.connections]]
from = 3
to = 6
weight = -1.4699720226142352

[[neural.connections]]
from = 2
to = 7
weight = -1.4699720226142352

[[neural.connections]]
from = 9
to = 10
weight = -0.6127160196023194

[[neural.connections]]
from = 8
to = 11
weight = -0.6127160196023194

[[neural.connections]]
from = 9
to = 12
weight = -1.4699720226142352

[[neural.connections]]
from = 8
to = 13
weight = -1.4699720226142352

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
