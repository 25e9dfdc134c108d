# evobiped controller v1
# body: planar
# best of evobiped evolve: seed 2, generation 99, fitness 229.26700751254486, steps 2, distance 0.7984603186365186 m
# run hash 934c15003021ad17
# scored over the run's horizon then, 4 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = 2*day_l
f0 = (+ (+ (* 2.0 day_l) 0.0) 0.0)

# f2 = 1.20257*(1.47467*(2.30316*n7*(2.30316*n7))*((-0.2721 + 2.30316*n7)*(-0.2721 + 2.30316*n7)*n7 + ((3.04662*n7 + 3.04662*n7)*(3.04662*(2.30316*n7)*n7) + (-0.2721)))) + (-0.2721)
f2 = (+ (* (+ 1.4746706329438837 (+ 0.0 -0.272100256729774)) (* (* 1.4746706329438837 (* (+ (* 2.3031624454729975 n7) 0.0) (* 2.3031624454729975 n7))) (+ (* (* (+ -0.272100256729774 (* 2.3031624454729975 n7)) (+ -0.272100256729774 (* 2.3031624454729975 n7))) n7) (+ (* (+ (* 3.0466241700178682 n7) (* 3.0466241700178682 n7)) (* (* 3.0466241700178682 (* 2.3031624454729975 n7)) n7)) (+ 0.0 -0.272100256729774))))) (+ 0.0 -0.272100256729774))

# f4 = 1.5191*dr11y + (1.5191*dr11y + 0.0648779)
f4 = (+ (* 1.5190987557812101 dr11y) (+ (* 1.5190987557812101 dr11y) 0.0648779214799455))

# f6 = 2.38847*dr13y
f6 = (* 2.3884665160393133 dr13y)

# f8 = 1.20257*(1.47467*(2.30316*n13*(2.30316*n13))*((-0.2721 + 2.30316*n13)*(-0.2721 + 2.30316*n13)*n13 + ((3.04662*n13 + 3.04662*n13)*(3.04662*(2.30316*n13)*n13) + (-0.2721)))) + (-0.2721)
f8 = (+ (* (+ 1.4746706329438837 (+ 0.0 -0.272100256729774)) (* (* 1.4746706329438837 (* (+ (* 2.3031624454729975 n13) 0.0) (* 2.3031624454729975 n13))) (+ (* (* (+ -0.272100256729774 (* 2.3031624454729975 n13)) (+ -0.272100256729774 (* 2.3031624454729975 n13))) n13) (+ (* (+ (* 3.0466241700178682 n13) (* 3.0466241700178682 n13)) (* (* 3.0466241700178682 (* 2.3031624454729975 n13)) n13)) (+ 0.0 -0.272100256729774))))) (+ 0.0 -0.272100256729774))

# f10 = 1.5191*dr7y + (1.5191*dr7y + 0.0648779)
f10 = (+ (* 1.5190987557812101 dr7y) (+ (* 1.5190987557812101 dr7y) 0.0648779214799455))

# f12 = 2.38847*dr9y
f12 = (* 2.3884665160393133 dr9y)

# f14 = 1.88279*n1
f14 = (* 1.882793108928877 n1)

# f16 = 2*K(2*K(day_l*n5))
f16 = (+ (* 2.0 (K (+ (* 2.0 (K (K (* day_l n5)))) 0.0))) 0.0)

# f18 = dr16y*(dr16y*K(r9y))
f18 = (* dr16y (* dr16y (K (K (K r9y)))))

# f20 = dr14y*(dr14y*K(r13y))
f20 = (* dr14y (* dr14y (K (K (K r13y)))))

# f22 = 1.88279*n1
f22 = (* 1.882793108928877 n1)

[walk]
seconds = 4.0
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
