# evobiped controller v1
# body: 3d
# best of evobiped evolve: seed 3, generation 285, fitness 340.63527636112775, steps 3, distance 1.9265276361128947 m
# run hash abbdef22134a1b4a
# scored over the run's horizon then, 4 s ([walk] seconds below); `evobiped simulate --seconds 20` walks the full time
# symmetric run: the partner networks are the evolved ones mirrored (walker::mirror)
#
# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified
# infix formula, for reading only.

# f0 = 0
f0 = (* (* 0.0 0.0) 0.0)

# f2 = -0.5*(K(dr5y) - ax_r + (r1z + (r11x + n20)) + daz_r*ax_r + (r11x + n20 + K(dr5y) + daz_r*(daz_r*ax_r)) + (n14 - ax_r + K(dr5y) + (r1z + dr9x) - ax_r) - ((r11x + n20)*(daz_r*ax_r) - (ax_r + (daz_r*ax_r + (r1z + dr9x) + K(dr5y) + daz_r*(daz_r*ax_r)))) + (K(dr5y) - (dr5y + n20)*(r1z + dr9x + (r11x + n20)*(daz_r*ax_r)))) + K(((r11x + n20)*(daz_r*ax_r) + dr5y)*ax_r)
f2 = (+ (* -0.5 (+ (- (+ (+ (+ (+ (- (K dr5y) ax_r) (+ r1z (+ r11x n20))) (* daz_r ax_r)) (+ (+ (+ r11x n20) (K dr5y)) (* daz_r (* daz_r ax_r)))) (- (+ (+ (- n14 ax_r) (K dr5y)) (+ r1z dr9x)) ax_r)) (- (* (+ r11x n20) (* daz_r ax_r)) (+ ax_r (+ (+ (+ (* daz_r ax_r) (+ r1z dr9x)) (K dr5y)) (* daz_r (* daz_r ax_r)))))) (- (K dr5y) (* (+ dr5y n20) (+ (+ r1z dr9x) (* (+ r11x n20) (* daz_r ax_r))))))) (K (* (+ (* (+ r11x n20) (* daz_r ax_r)) dr5y) ax_r)))

# f4 = 0
f4 = (+ (* 0.5 (* 0.5 (+ 0.0 0.0))) 0.0)

# f6 = K(r17y)
f6 = (K (+ (K (K r17y)) 0.0))

# f8 = -0.5*(K(dr5y) - (0 - ax_l) + (0 - r1z + (r7x + n18)) + (0 - daz_l)*(0 - ax_l) + (r7x + n18 + K(dr5y) + (0 - daz_l)*((0 - daz_l)*(0 - ax_l))) + (n22 - (0 - ax_l) + K(dr5y) + (0 - r1z + dr13x) - (0 - ax_l)) - ((r7x + n18)*((0 - daz_l)*(0 - ax_l)) - (0 - ax_l + ((0 - daz_l)*(0 - ax_l) + (0 - r1z + dr13x) + K(dr5y) + (0 - daz_l)*((0 - daz_l)*(0 - ax_l))))) + (K(dr5y) - (dr5y + n18)*(0 - r1z + dr13x + (r7x + n18)*((0 - daz_l)*(0 - ax_l))))) + K(((r7x + n18)*((0 - daz_l)*(0 - ax_l)) + dr5y)*(0 - ax_l))
f8 = (+ (* -0.5 (+ (- (+ (+ (+ (+ (- (K dr5y) (- 0.0 ax_l)) (+ (- 0.0 r1z) (+ r7x n18))) (* (- 0.0 daz_l) (- 0.0 ax_l))) (+ (+ (+ r7x n18) (K dr5y)) (* (- 0.0 daz_l) (* (- 0.0 daz_l) (- 0.0 ax_l))))) (- (+ (+ (- n22 (- 0.0 ax_l)) (K dr5y)) (+ (- 0.0 r1z) dr13x)) (- 0.0 ax_l))) (- (* (+ r7x n18) (* (- 0.0 daz_l) (- 0.0 ax_l))) (+ (- 0.0 ax_l) (+ (+ (+ (* (- 0.0 daz_l) (- 0.0 ax_l)) (+ (- 0.0 r1z) dr13x)) (K dr5y)) (* (- 0.0 daz_l) (* (- 0.0 daz_l) (- 0.0 ax_l))))))) (- (K dr5y) (* (+ dr5y n18) (+ (+ (- 0.0 r1z) dr13x) (* (+ r7x n18) (* (- 0.0 daz_l) (- 0.0 ax_l)))))))) (K (* (+ (* (+ r7x n18) (* (- 0.0 daz_l) (- 0.0 ax_l))) dr5y) (- 0.0 ax_l))))

# f10 = 0
f10 = (+ (* 0.5 (* 0.5 (+ 0.0 0.0))) 0.0)

# f12 = K(r15y)
f12 = (K (+ (K (K r15y)) 0.0))

# f14 = 1.36816
f14 = (+ (K 0.3681586084576387) (H (K (H (K 0.3681586084576387)))))

# f16 = 2 + (3498.37*(-4*r8y + H(2 + H(r8y))) + 8)
f16 = (+ 2.0 (+ (* 3498.374229369094 (+ (* -4.0 r8y) (H (+ 2.0 (H r8y))))) (* 4.0 2.0)))

# f18 = dgy - n8 + (K(n0) + ((-3.24439*n0 + (-8*(-3.24439*n0) + (dgy - n8 + n0)))*(-0.5*(dgy - n8)) + (n0 + (dgy - n8 + (-3.24439)*n0)*n0)))*(-3.24439) + 10.7093*(10.7093*(10.7093*(10.7093*(-0.5*(dgy - n8 + n0)))))
f18 = (+ (+ (- dgy n8) (* (+ (K n0) (+ (* (+ (* -3.2443910167440615 n0) (+ (* -8.0 (* -3.2443910167440615 n0)) (+ (- dgy n8) n0))) (* -0.5 (- dgy n8))) (+ n0 (* (+ (- dgy n8) (* -3.2443910167440615 n0)) n0)))) -3.2443910167440615)) (* 10.709314367873766 (* 10.709314367873766 (* 10.709314367873766 (* 10.709314367873766 (* -0.5 (+ (- dgy n8) n0)))))))

# f20 = 0 - dgy - n2 + (K(n0) + ((-3.24439*n0 + (-8*(-3.24439*n0) + (0 - dgy - n2 + n0)))*(-0.5*(0 - dgy - n2)) + (n0 + (0 - dgy - n2 + (-3.24439)*n0)*n0)))*(-3.24439) + 10.7093*(10.7093*(10.7093*(10.7093*(-0.5*(0 - dgy - n2 + n0)))))
f20 = (+ (+ (- (- 0.0 dgy) n2) (* (+ (K n0) (+ (* (+ (* -3.2443910167440615 n0) (+ (* -8.0 (* -3.2443910167440615 n0)) (+ (- (- 0.0 dgy) n2) n0))) (* -0.5 (- (- 0.0 dgy) n2))) (+ n0 (* (+ (- (- 0.0 dgy) n2) (* -3.2443910167440615 n0)) n0)))) -3.2443910167440615)) (* 10.709314367873766 (* 10.709314367873766 (* 10.709314367873766 (* 10.709314367873766 (* -0.5 (+ (- (- 0.0 dgy) n2) n0)))))))

# f22 = 1.36816
f22 = (+ (K 0.3681586084576387) (H (K (H (K 0.3681586084576387)))))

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
speed_min = 0.5
speed_max = 1.8
speed = 100.0
energy = 0.0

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
