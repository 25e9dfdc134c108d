# evobiped controller v1
# body: 3d
# best of evobiped evolve: seed 3, generation 270, fitness 569.2318291906254, steps 5, distance 3.3101829190621666 m
# run hash 8e05f2ddaae0cbd9
# scored over the run's horizon then, 4 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = 4*(dr5y + 4*(4*(4*(r2z - dr5y - dr5y) - dr5y) + (r2z - (-dr5y - dr5y)) - dr5y))
f0 = (* 4.0 (+ dr5y (* 4.0 (- (+ (* 4.0 (- (* 4.0 (- (- r2z dr5y) dr5y)) dr5y)) (- r2z (- (- 0.0 dr5y) dr5y))) dr5y))))

# f2 = -5.70279
f2 = (+ -2.0 (+ -2.0 -1.7027910159877944))

# f4 = 0
f4 = (* 1.1100756491396893 (* (* 0.9520422096981179 (* -0.5706776846493213 (* -1.3560872627826517 (* (* -0.5706776846493213 (* -1.3560872627826517 0.0)) (* -0.5706776846493213 0.0))))) (* 0.9520422096981179 (* -1.3560872627826517 0.0))))

# f6 = -0.102269
f6 = (* (H (H (* (* (* 0.15856377624655735 n21) (* (* (+ -0.10226872497490667 n21) (+ -0.10226872497490667 n21)) -0.10226872497490667)) (* (* (* n21 -0.10226872497490667) (* -0.10226872497490667 (H (* (H n21) n21)))) (+ (+ -0.10226872497490667 n21) (H n21)))))) -0.10226872497490667)

# f8 = -5.70279
f8 = (+ -2.0 (+ -2.0 -1.7027910159877944))

# f10 = 0
f10 = (* 1.1100756491396893 (* (* 0.9520422096981179 (* -0.5706776846493213 (* -1.3560872627826517 (* (* -0.5706776846493213 (* -1.3560872627826517 0.0)) (* -0.5706776846493213 0.0))))) (* 0.9520422096981179 (* -1.3560872627826517 0.0))))

# f12 = -0.102269
f12 = (* (H (H (* (* (* 0.15856377624655735 n19) (* (* (+ -0.10226872497490667 n19) (+ -0.10226872497490667 n19)) -0.10226872497490667)) (* (* (* n19 -0.10226872497490667) (* -0.10226872497490667 (H (* (H n19) n19)))) (+ (+ -0.10226872497490667 n19) (H n19)))))) -0.10226872497490667)

# f14 = 13.7805
f14 = (+ (+ 1.045889519390368 (* (+ 0.1320216328086022 (* (+ 1.045889519390368 (+ (* 1.045889519390368 1.045889519390368) 1.045889519390368)) (* 1.045889519390368 1.045889519390368))) 1.045889519390368)) (* (+ 1.045889519390368 (+ (* 1.045889519390368 0.0) 1.045889519390368)) (+ (+ 1.045889519390368 (* 1.045889519390368 1.045889519390368)) (+ 1.045889519390368 (* 1.045889519390368 1.045889519390368)))))

# f16 = (n18*n18*(n18*n18) + (0.401356*n18*(0.401356*n18*n18) + n18*(n18*n18) + (n18 + 0.401356*n18)*(n18*(n18*n18)))*n18)*(n18*0.401356*(0.401356*(0.401356*n18)))
f16 = (* (+ (* (* n18 n18) (* n18 n18)) (* (+ (+ (* (* 0.4013555502713747 n18) (* (* 0.4013555502713747 n18) n18)) (* n18 (* n18 n18))) (* (+ n18 (* 0.4013555502713747 n18)) (* n18 (* n18 n18)))) n18)) (* (* n18 0.4013555502713747) (* 0.4013555502713747 (* 0.4013555502713747 n18))))

# f18 = 2*(gy + (gy + (gy + r2x)) + (gy + (gy + (gy + (gy + (gy + (gy + r2x)))) + (gy + (gy + (gy + (gy + r2x)) + (gy + (r2x + (gy + r2x))))) + (gy + (gy + (gy + (gy + r2x)))))))
f18 = (* 2.0 (+ (+ gy (+ gy (+ gy r2x))) (+ gy (+ (+ (+ gy (+ gy (+ gy (+ gy (+ gy r2x))))) (+ gy (+ (+ gy (+ gy (+ gy r2x))) (+ gy (+ r2x (+ gy r2x)))))) (+ gy (+ gy (+ gy (+ gy r2x))))))))

# f20 = 2*(-gy + (-gy + (-gy + (-r2x))) + (-gy + (-gy + (-gy + (-gy + (-gy + (-gy + (-r2x))))) + (-gy + (-gy + (-gy + (-gy + (-r2x))) + (-gy + (-r2x + (-gy + (-r2x)))))) + (-gy + (-gy + (-gy + (-gy + (-r2x))))))))
f20 = (* 2.0 (+ (+ (- 0.0 gy) (+ (- 0.0 gy) (+ (- 0.0 gy) (- 0.0 r2x)))) (+ (- 0.0 gy) (+ (+ (+ (- 0.0 gy) (+ (- 0.0 gy) (+ (- 0.0 gy) (+ (- 0.0 gy) (+ (- 0.0 gy) (- 0.0 r2x)))))) (+ (- 0.0 gy) (+ (+ (- 0.0 gy) (+ (- 0.0 gy) (+ (- 0.0 gy) (- 0.0 r2x)))) (+ (- 0.0 gy) (+ (- 0.0 r2x) (+ (- 0.0 gy) (- 0.0 r2x))))))) (+ (- 0.0 gy) (+ (- 0.0 gy) (+ (- 0.0 gy) (+ (- 0.0 gy) (- 0.0 r2x)))))))))

# f22 = 13.7805
f22 = (+ (+ 1.045889519390368 (* (+ 0.1320216328086022 (* (+ 1.045889519390368 (+ (* 1.045889519390368 1.045889519390368) 1.045889519390368)) (* 1.045889519390368 1.045889519390368))) 1.045889519390368)) (* (+ 1.045889519390368 (+ (* 1.045889519390368 0.0) 1.045889519390368)) (+ (+ 1.045889519390368 (* 1.045889519390368 1.045889519390368)) (+ 1.045889519390368 (* 1.045889519390368 1.045889519390368)))))

[initial]
alternate = 0.4222218883541258
angles = [["hip_r_flex", 0.2], ["knee_r_flex", 0.05], ["hip_l_flex", -0.15], ["knee_l_flex", 0.1]]
flat_feet = true
forward_speed = 0.3
lateral_speed = 0.0

[[neural.connections]]
from = 8
to = 2
weight = -2.0

[[neural.connections]]
from = 2
to = 8
weight = -2.0

[[neural.connections]]
from = 9
to = 3
weight = -2.0

[[neural.connections]]
from = 3
to = 9
weight = -2.0

[[neural.connections]]
from = 3
to = 4
weight = -1.3701318605665451

[[neural.connections]]
from = 2
to = 5
weight = -1.3701318605665451

[[neural.connections]]
from = 3
to = 6
weight = -1.48889151445972

[[neural.connections]]
from = 2
to = 7
weight = -1.48889151445972

[[neural.connections]]
from = 9
to = 10
weight = -1.3701318605665451

[[neural.connections]]
from = 8
to = 11
weight = -1.3701318605665451

[[neural.connections]]
from = 9
to = 12
weight = -1.48889151445972

[[neural.connections]]
from = 8
to = 13
weight = -1.48889151445972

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
