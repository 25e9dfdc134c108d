# evobiped controller v1
# body: planar
# best of evobiped evolve: seed 2, generation 234, fitness 2245.502986179103, steps 22, distance 6.729698438612559 m
# run hash 9d65fa61a2e6aff3
# scored over the run's horizon then, 16 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = K(ay_l - n18) + (ay_l - n18) + (-6.87681)
f0 = (+ (+ (K (- ay_l n18)) (- ay_l n18)) -6.876813406583367)

# f2 = 0.5*(n9 - n2)
f2 = (+ (+ (* 0.5 (- n9 n2)) 0.0) 0.0)

# f4 = -2.40117
f4 = (+ (* 0.5 (+ (* -3.901171632999709 (H (K (K (K (H (H r15y))))))) (+ (+ (K (H (K (H r15y)))) (+ (* -3.901171632999709 (H (K (H r15y)))) (+ (H (H (K r15y))) (H (K -3.901171632999709))))) (H -3.901171632999709)))) 0.0)

# f6 = gz*n16*(n22 + r16y) - gz*n16 - (gz*n16 + (n22 + r16y + gz*(gz*n16)*(-118.981*(gz*n16) - (-61.7044*(gz*n16) - r16y)) - (-118.981*(gz*n16) - gz*(gz*(gz*n16))))) + gz*n16
f6 = (+ (- (- (* (* gz n16) (+ n22 r16y)) (* gz n16)) (+ (* gz n16) (- (+ (+ n22 r16y) (* (* gz (* gz n16)) (- (* -118.98072865981585 (* gz n16)) (- (* -61.70437583086958 (* gz n16)) r16y)))) (- (* -118.98072865981585 (* gz n16)) (* gz (* gz (* gz n16))))))) (* gz n16))

# f8 = 0.5*(n3 - n8)
f8 = (+ (+ (* 0.5 (- n3 n8)) 0.0) 0.0)

# f10 = -2.40117
f10 = (+ (* 0.5 (+ (* -3.901171632999709 (H (K (K (K (H (H r17y))))))) (+ (+ (K (H (K (H r17y)))) (+ (* -3.901171632999709 (H (K (H r17y)))) (+ (H (H (K r17y))) (H (K -3.901171632999709))))) (H -3.901171632999709)))) 0.0)

# f12 = gz*n17*(n14 + r14y) - gz*n17 - (gz*n17 + (n14 + r14y + gz*(gz*n17)*(-118.981*(gz*n17) - (-61.7044*(gz*n17) - r14y)) - (-118.981*(gz*n17) - gz*(gz*(gz*n17))))) + gz*n17
f12 = (+ (- (- (* (* gz n17) (+ n14 r14y)) (* gz n17)) (+ (* gz n17) (- (+ (+ n14 r14y) (* (* gz (* gz n17)) (- (* -118.98072865981585 (* gz n17)) (- (* -61.70437583086958 (* gz n17)) r14y)))) (- (* -118.98072865981585 (* gz n17)) (* gz (* gz (* gz n17))))))) (* gz n17))

# f14 = K(n1)
f14 = (K n1)

# f16 = H(0.0532652 - ay_r)*((n7*(H(0.0532652 - ay_r)*((n7 - n10)*(dr7y + 1.29668))) + (dr7y + 1.29668))*((0.0532652*((0.0532652 - ay_r)*(H(0.0532652 - ay_r)*((0.0532652 - ay_r)*(dr7y + 1.29668)))) + H(0.0532652 - ay_r))*((0.0532652 - ay_r)*(dr7y + 1.29668)) + (0.0532652 - ay_r)*1.29668))
f16 = (* (H (- 0.053265179219547786 ay_r)) (* (+ (* n7 (* (H (- 0.053265179219547786 ay_r)) (* (- n7 n10) (+ dr7y 1.2966838161116852)))) (+ dr7y 1.2966838161116852)) (+ (* (+ (* 0.053265179219547786 (* (- 0.053265179219547786 ay_r) (* (H (- 0.053265179219547786 ay_r)) (* (- 0.053265179219547786 ay_r) (+ dr7y 1.2966838161116852))))) (H (- 0.053265179219547786 ay_r))) (* (- 0.053265179219547786 ay_r) (+ dr7y 1.2966838161116852))) (* (- 0.053265179219547786 ay_r) 1.2966838161116852))))

# f18 = 0.5*(r16y*r16y)
f18 = (* 0.5 (* r16y r16y))

# f20 = 0.5*(r14y*r14y)
f20 = (* 0.5 (* r14y r14y))

# f22 = K(n1)
f22 = (K n1)

[walk]
seconds = 16.0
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
