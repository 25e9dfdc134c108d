# evobiped controller v1
# body: 3d
# best of evobiped evolve: seed 1, generation 77, fitness 4301.317051070908, steps 53, distance 27.685156473421312 m
# run hash f2bc6648dd6a7c1a
# scored over the run's horizon then, 16 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = -7.91161*(dr13x + r5z + (dr13x + r5z) + H(H(K(ay_l) + (-0.421608))*dr12y + K(dr13x + r5z)) + (K(ay_l) - (dr13x + r5z))) + K(dr5y - K(dr5y + H(K(ay_l) + (-0.643086))))
f0 = (+ (* -7.911610888698538 (+ (+ (+ (+ dr13x r5z) (+ dr13x r5z)) (H (+ (* (H (+ (K ay_l) -0.42160793466990854)) dr12y) (K (+ dr13x r5z))))) (- (K ay_l) (+ (K -4.716912468712629) (+ dr13x r5z))))) (+ (K (- dr5y (K (+ dr5y (H (+ (K ay_l) -0.6430856166111998)))))) (K -1.048909818934008)))

# f2 = K(n10) - (dr9x + (-0.206154)) - K(K(r1x)*K(n10)) + K(K(n10) - ((-0.201658 - K(dr9x + r14z)*n4)*K(n10) + 0.0992282)) + (-9.30461)*(K(n10)*K(dr11y*K(n10)*K(n10)))
f2 = (+ (+ (- (- (K n10) (+ dr9x -0.20615376733602916)) (K (* (K (K (K r1x))) (K n10)))) (K (- (K n10) (+ (* (- -0.20165814803018156 (* (K (+ dr9x r14z)) n4)) (K n10)) 0.09922822488717777)))) (* -9.30461425147038 (* (K n10) (K (K (* (* dr11y (K n10)) (K n10)))))))

# f4 = s_r - n10 + (dr14y - dr14z - (dr14y - (0.050331*(s_r - n10) + (dr14y - dr14z))) + (s_r - n10 + (s_r - n10 + (-0.192469) + (s_r - n10) + dr11z) + (-0.215803) + (s_r - n10) + dr11z))
f4 = (+ (- s_r n10) (+ (- (- dr14y dr14z) (- dr14y (+ (* 0.05033095427336452 (- s_r n10)) (- dr14y dr14z)))) (+ (+ (+ (+ (- s_r n10) (+ (+ (+ (- s_r n10) -0.19246941458213915) (- s_r n10)) dr11z)) -0.21580334218931443) (- s_r n10)) dr11z)))

# f6 = -0.502062*(r16y + (K(dr1y) + K(dr1y) + (s_l + n0)) + (dr16x + (-0.668699))) + (-1.39367) + (dr16x*(dr7z + K(dax_l) + K(dax_l) + (r16y + (K(dr1y) + K(dax_l))) + (r16y + (s_l + n0 + (s_l + n0) + (dr7z + K(dax_l)))) + (K(dr1y) + K(dr1y))) + (-0.629085))
f6 = (+ (+ (* -0.5020617244726266 (+ (+ r16y (+ (+ (K dr1y) (K dr1y)) (+ s_l n0))) (+ dr16x -0.6686986808564936))) -1.393668546431447) (+ (* dr16x (+ (+ (+ (+ (+ dr7z (K dax_l)) (K dax_l)) (+ r16y (+ (K dr1y) (K dax_l)))) (+ r16y (+ (+ (+ s_l n0) (+ s_l n0)) (+ dr7z (K dax_l))))) (+ (K dr1y) (K dr1y)))) -0.6290849110026968))

# f8 = K(n4) - (dr13x + (-0.206154)) - K(K(-r1x)*K(n4)) + K(K(n4) - ((-0.201658 - K(dr13x + r16z)*n10)*K(n4) + 0.0992282)) + (-9.30461)*(K(n4)*K(dr7y*K(n4)*K(n4)))
f8 = (+ (+ (- (- (K n4) (+ dr13x -0.20615376733602916)) (K (* (K (K (K (- 0.0 r1x)))) (K n4)))) (K (- (K n4) (+ (* (- -0.20165814803018156 (* (K (+ dr13x r16z)) n10)) (K n4)) 0.09922822488717777)))) (* -9.30461425147038 (* (K n4) (K (K (* (* dr7y (K n4)) (K n4)))))))

# f10 = s_l - n4 + (dr16y - dr16z - (dr16y - (0.050331*(s_l - n4) + (dr16y - dr16z))) + (s_l - n4 + (s_l - n4 + (-0.192469) + (s_l - n4) + dr7z) + (-0.215803) + (s_l - n4) + dr7z))
f10 = (+ (- s_l n4) (+ (- (- dr16y dr16z) (- dr16y (+ (* 0.05033095427336452 (- s_l n4)) (- dr16y dr16z)))) (+ (+ (+ (+ (- s_l n4) (+ (+ (+ (- s_l n4) -0.19246941458213915) (- s_l n4)) dr7z)) -0.21580334218931443) (- s_l n4)) dr7z)))

# f12 = -0.502062*(r14y + (K(dr1y) + K(dr1y) + (s_r + n0)) + (dr14x + (-0.668699))) + (-1.39367) + (dr14x*(dr11z + K(-dax_r) + K(-dax_r) + (r14y + (K(dr1y) + K(-dax_r))) + (r14y + (s_r + n0 + (s_r + n0) + (dr11z + K(-dax_r)))) + (K(dr1y) + K(dr1y))) + (-0.629085))
f12 = (+ (+ (* -0.5020617244726266 (+ (+ r14y (+ (+ (K dr1y) (K dr1y)) (+ s_r n0))) (+ dr14x -0.6686986808564936))) -1.393668546431447) (+ (* dr14x (+ (+ (+ (+ (+ dr11z (K (- 0.0 dax_r))) (K (- 0.0 dax_r))) (+ r14y (+ (K dr1y) (K (- 0.0 dax_r))))) (+ r14y (+ (+ (+ s_r n0) (+ s_r n0)) (+ dr11z (K (- 0.0 dax_r)))))) (+ (K dr1y) (K dr1y)))) -0.6290849110026968))

# f14 = 1 - r9y
f14 = (- (H (H (H (* (- 0.091075063801698 r9y) (H (- (- (- n8 daz_r) (H dr14y)) (- 0.263200910116646 r9y))))))) r9y)

# f16 = 0.643394
f16 = (+ (* -3.098894159304106 (+ 0.5747311274543258 -0.7908483890467544)) -0.02633025136648863)

# f18 = -1.49645*(H((H(n9)*H(n9) + (-0.0751576))*(1.28792*(0.554233*H(n9)))) + 0.943052)
f18 = (+ (* -1.496451821279244 (+ (H (* (+ (* (H n9) (H n9)) -0.07515764928109499) (* 1.2879224920084764 (* 0.5542331637201185 (H n9))))) (* (H (H n9)) (* 0.5 1.8861039015334615)))) 0.0)

# f20 = -1.49645*(H((H(n3)*H(n3) + (-0.0751576))*(1.28792*(0.554233*H(n3)))) + 0.943052)
f20 = (+ (* -1.496451821279244 (+ (H (* (+ (* (H n3) (H n3)) -0.07515764928109499) (* 1.2879224920084764 (* 0.5542331637201185 (H n3))))) (* (H (H n3)) (* 0.5 1.8861039015334615)))) 0.0)

# f22 = 1 - r13y
f22 = (- (H (H (H (* (- 0.091075063801698 r13y) (H (- (- (- n2 (- 0.0 daz_l)) (H dr16y)) (- 0.263200910116646 r13y))))))) r13y)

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
roll = 250.0
roll_damping = 25.0
yaw = 62.5
yaw_damping = 6.25
joints = 500.0
joints_damping = 12.5
pitch = 250.0
pitch_damping = 25.0
