# evobiped controller v1
# body: planar
# best of evobiped evolve: seed 7, generation 282, fitness 1428.1292990310815, steps 19, distance 3.7929387077101433 m
# run hash d1f2801b0a560b98
# scored over the run's horizon then, 8 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = gz + (K(gz) + (r2y*(H(gz) + (-1.77924*gz + 0.302128 + (0.911802*K(gz) + (-0.0590244)))) - gz))
f0 = (+ gz (+ (K gz) (- (* r2y (+ (H gz) (+ (+ (* -1.7792413822491107 gz) 0.30212770355554397) (+ (* 0.9118016068331716 (K gz)) -0.05902443747658563)))) gz)))

# f2 = r13y - (r13y + (-0.287771) + r15y)*(-0.842795*(r13y*(r13y - r15y + r13y + 0.143271))) + day_l + (r13y + (r13y - r15y + r13y + r13y + day_l) + 0.0542949)
f2 = (+ (+ (- r13y (* (+ (+ r13y -0.28777147142992227) r15y) (* -0.8427948937413396 (* r13y (+ (+ (- r13y r15y) r13y) 0.14327058031802956))))) day_l) (+ (+ r13y (+ (+ (+ (- r13y r15y) r13y) r13y) day_l)) 0.0542948569461761))

# f4 = 0.406278*(K(day_l)*(day_l - n6)) + 0.00843061
f4 = (+ (* 0.40627843491933363 (* (K day_l) (- day_l n6))) 0.00843061005084323)

# f6 = -6.92302*H((H(n1 - (day_r + day_r)) + (n1 - (day_r + day_r + r2y + r2y)))*(-0.884244))
f6 = (* -6.923016906422163 (K (H (* (+ (H (- n1 (+ day_r day_r))) (- n1 (+ (+ (+ day_r day_r) r2y) r2y))) -0.8842443501986037))))

# f8 = r9y - (r9y + (-0.287771) + r17y)*(-0.842795*(r9y*(r9y - r17y + r9y + 0.143271))) + day_r + (r9y + (r9y - r17y + r9y + r9y + day_r) + 0.0542949)
f8 = (+ (+ (- r9y (* (+ (+ r9y -0.28777147142992227) r17y) (* -0.8427948937413396 (* r9y (+ (+ (- r9y r17y) r9y) 0.14327058031802956))))) day_r) (+ (+ r9y (+ (+ (+ (- r9y r17y) r9y) r9y) day_r)) 0.0542948569461761))

# f10 = 0.406278*(K(day_r)*(day_r - n12)) + 0.00843061
f10 = (+ (* 0.40627843491933363 (* (K day_r) (- day_r n12))) 0.00843061005084323)

# f12 = -6.92302*H((H(n1 - (day_l + day_l)) + (n1 - (day_l + day_l + r2y + r2y)))*(-0.884244))
f12 = (* -6.923016906422163 (K (H (* (+ (H (- n1 (+ day_l day_l))) (- n1 (+ (+ (+ day_l day_l) r2y) r2y))) -0.8842443501986037))))

# f14 = 3.36169*(0.12718*dr7y - day_l) + (-0.083201)
f14 = (+ (* 3.3616861593879594 (- (* 0.12717973037478164 dr7y) day_l)) -0.08320097368884102)

# f16 = 1.31078
f16 = (+ (* 0.6073541853343126 (+ (* -0.549674172981342 (* 1.9264309628330547 (K -0.5829869856477444))) (K (+ 2.243340114484139 0.36216947887858986)))) -0.2716869673843777)

# f18 = H(0.709521*((-0.326087 + r9y)*((r9y + r13y)*(r9y + 0.5*(-0.326087 + r9y)))))
f18 = (H (* 0.7095209401407345 (* (+ -0.3260873444842258 r9y) (* (+ r9y r13y) (+ (+ r9y (* 0.5 (+ (+ -0.3260873444842258 r9y) (H -0.5061161857492442)))) (H -0.5061161857492442))))))

# f20 = H(0.709521*((-0.326087 + r13y)*((r13y + r9y)*(r13y + 0.5*(-0.326087 + r13y)))))
f20 = (H (* 0.7095209401407345 (* (+ -0.3260873444842258 r13y) (* (+ r13y r9y) (+ (+ r13y (* 0.5 (+ (+ -0.3260873444842258 r13y) (H -0.5061161857492442)))) (H -0.5061161857492442))))))

# f22 = 3.36169*(0.12718*dr11y - day_r) + (-0.083201)
f22 = (+ (* 3.3616861593879594 (- (* 0.12717973037478164 dr11y) day_r)) -0.08320097368884102)

[initial]
angles = [["hip_r_flex", 0.2], ["knee_r_flex", 0.05], ["hip_l_flex", -0.15], ["knee_l_flex", 0.1]]
flat_feet = true
forward_speed = 1.2622785373787209
lateral_speed = 0.0

[walk]
dt = 0.0005
seconds = 8.0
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
