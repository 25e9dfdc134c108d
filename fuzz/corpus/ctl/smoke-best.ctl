# evobiped controller v1
# body: planar
# best of evobiped evolve: seed 7, generation 0, fitness 101.36715186414469, steps 1, distance 0.13671518641446823 m
# run hash 50c62022594dc329
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = r13x
f0 = r13x

# f2 = dr12x - n20
f2 = (- dr12x n20)

# f4 = dr17y
f4 = dr17y

# f6 = 1
f6 = (H (K r1y))

# f8 = n10 + r7y
f8 = (+ n10 r7y)

# f10 = dgz
f10 = dgz

# f12 = H(gx)
f12 = (K (H gx))

# f14 = dr11x
f14 = dr11x

# f16 = K(r7z)
f16 = (K r7z)

# f18 = H(r11x - r12y)
f18 = (H (- r11x r12y))

# f20 = r16y - ay_r
f20 = (- r16y ay_r)

# f22 = n18 - n10*r1x
f22 = (- n18 (* n10 r1x))

[walk]
seconds = 0.5
stop_after_steps = 8
dt = 0.0005

[walk.fitness]
distance = 10.0
steps = 100.0
time = 0.0
energy = 0.0

[walk.objective]
kind = "paper"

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
