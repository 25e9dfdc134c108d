# evobiped controller v1
# body: planar
# best of evobiped evolve: seed 3, generation 36, fitness 345.5904127816198, steps 3, distance 2.37737680457141 m
# run hash 969b0b07e6444023
# scored over the run's horizon then, 4 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = -0.666203*dr17y + (-0.246624)
f0 = (+ (* -0.6662033912315252 dr17y) -0.24662356694293297)

# f2 = 10.6233*(-0.858674*((dr11y - dr1y)*r17y)) + 0.0498671
f2 = (+ (* 10.623280977701308 (* -0.8586741445547086 (* (- dr11y dr1y) r17y))) 0.04986708855967999)

# f4 = 11.4559*(11.4559*(-0.408296*H(n6) + 9.50218*(-0.408296*H(n6) + dr15y*r2y)) + 0.120902)
f4 = (* 11.455934435682952 (+ (* 11.455934435682952 (+ (* -0.40829640748987006 (K (H n6))) (* 9.502179459989495 (+ (* -0.40829640748987006 (K (H n6))) (* dr15y r2y))))) 0.12090195773267089))

# f6 = 0.89771
f6 = (+ (* 1.0962818838073622 (+ (* 1.0962818838073622 (H (H (K n6)))) -0.14507761064678085)) -0.14507761064678085)

# f8 = 10.6233*(-0.858674*((dr7y - dr1y)*r15y)) + 0.0498671
f8 = (+ (* 10.623280977701308 (* -0.8586741445547086 (* (- dr7y dr1y) r15y))) 0.04986708855967999)

# f10 = 11.4559*(11.4559*(-0.408296*H(n12) + 9.50218*(-0.408296*H(n12) + dr17y*r2y)) + 0.120902)
f10 = (* 11.455934435682952 (+ (* 11.455934435682952 (+ (* -0.40829640748987006 (K (H n12))) (* 9.502179459989495 (+ (* -0.40829640748987006 (K (H n12))) (* dr17y r2y))))) 0.12090195773267089))

# f12 = 0.89771
f12 = (+ (* 1.0962818838073622 (+ (* 1.0962818838073622 (H (H (K n12)))) -0.14507761064678085)) -0.14507761064678085)

# f14 = 0
f14 = (K (+ (+ (K (* -0.5549871287618346 8.27286461715381)) -0.10449467147703839) -0.10449467147703839))

# f16 = 0.136226
f16 = (+ (+ (* 0.9926326608280132 0.2629858140665643) (+ (* 0.9926326608280132 0.2629858140665643) -0.19293537490057278)) -0.19293537490057278)

# f18 = 0.536186
f18 = 0.5361855341478812

# f20 = 0.536186
f20 = 0.5361855341478812

# f22 = 0
f22 = (K (+ (+ (K (* -0.5549871287618346 8.27286461715381)) -0.10449467147703839) -0.10449467147703839))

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
