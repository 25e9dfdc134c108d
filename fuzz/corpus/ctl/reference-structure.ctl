# evobiped controller v1
# The reference walker's STRUCTURE (hand-designed; issue 5). configs/reference.ctl is this file
# with its constants tuned by `evobiped tune` (scripts/tune_reference.sh); no term is added or
# removed by the tuner. Conventions (crates/biped-sim/src/terminals.rs): ay_r/ay_l thigh pitch
# from the vertical, positive when the thigh is BEHIND the hip; r8y/r12y knee flexion; r1y/r1x
# pelvis pitch (forward +) / roll (right +); r2y/r2x waist flexion / bend right; s_r, s_l foot
# contact 0/1; dgx, dgy centre-of-mass velocity (world); r1z pelvis yaw. The velocities enter in
# the pelvis heading frame: forward dgx cos r1z + dgy sin r1z, sideways dgy cos r1z - dgx sin r1z
# (the 3D walk turns, and a world-frame velocity then reads as a slow-down and a sideways drift;
# on the planar body r1z = dgy = 0 and these are dgx and 0 exactly). A positive fN excites
# oscillator k's flexor (flexion, adduction, bend right) and inhibits its extensor. The leg
# networks f2-f12 are tuned in the planar body only: the 3D stages tune the waist, arm and
# lateral networks (f0, f14, f16, f18, f20, f22) and keep the lateral swing gates `(- 1 s_r)`
# (`tune --keep 1`; the hip rolls' heading terms, 0 here, are kept too until the last stage);
# the sagittal gates were tuned with the other constants in the planar
# stages (a tuned gate `(- c s_r)` adds a stance term).

# waist pitch: hold the upper torso upright (its pitch r1y + r2y and rate), extensor when leaning forward.
f0 = (- (* -2.0 (+ r1y r2y)) (* 0.3 (+ dr1y dr2y)))

# right hip (Taga's hip terms): swing: drive the thigh towards a target angle that moves
# forward with speed (foot placement, Raibert-like); stance: hold the pelvis pitch (trunk
# balance through the stance hip); both: thigh against the other thigh (a1, a2); double
# support with this leg behind: pre-swing flexion (a4, the other leg's contact).
f2 = (+ (+ (* (- 1.0 s_r) (* 2.0 (+ (+ ay_r 0.3) (* 0.1 (+ (* dgx (cos r1z)) (* dgy (sin r1z))))))) (* s_r (+ (* -3.0 (- r1y 0.05)) (* -0.5 dr1y)))) (+ (* 1.0 (- ay_r ay_l)) (* (* s_r s_l) (* 1.0 (H (- ay_r ay_l))))))

# right knee: stance: extend; double support with this leg behind: release into flexion;
# swing: flex while the thigh is behind, extend as it comes forward (ready to land).
f4 = (+ (+ (* s_r -1.5) (* (* s_r s_l) (* 2.0 (H (- ay_r ay_l))))) (* (- 1.0 s_r) (* 3.0 (+ ay_r 0.1))))

# right ankle: swing: dorsiflex (toe clearance); stance: push (plantarflex) by the shank
# angle (thigh angle - knee flexion) and its rate (Taga a6-a8), plus a tonic stance push.
f6 = (+ (* (- 1.0 s_r) 1.5) (* s_r (+ (+ (* -2.0 (+ ay_r r8y)) (* -0.2 (+ day_r dr8y))) -0.5)))

# left hip: the mirror of f2.
f8 = (+ (+ (* (- 1.0 s_l) (* 2.0 (+ (+ ay_l 0.3) (* 0.1 (+ (* dgx (cos r1z)) (* dgy (sin r1z))))))) (* s_l (+ (* -3.0 (- r1y 0.05)) (* -0.5 dr1y)))) (+ (* 1.0 (- ay_l ay_r)) (* (* s_l s_r) (* 1.0 (H (- ay_l ay_r))))))

# left knee: the mirror of f4.
f10 = (+ (+ (* s_l -1.5) (* (* s_l s_r) (* 2.0 (H (- ay_l ay_r))))) (* (- 1.0 s_l) (* 3.0 (+ ay_l 0.1))))

# left ankle: the mirror of f6.
f12 = (+ (* (- 1.0 s_l) 1.5) (* s_l (+ (+ (* -2.0 (+ ay_l r12y)) (* -0.2 (+ day_l dr12y))) -0.5)))

# right shoulder: swing the arm with the opposite leg (thigh-angle difference).
f14 = (* 1.0 (- ay_r ay_l))

# waist roll: hold the upper torso vertical in the frontal plane (roll r1x + r2x and rate).
f16 = (- (* -2.0 (+ r1x r2x)) (* 0.3 (+ dr1x dr2x)))

# right hip roll: stance: a tonic abductor drive (the stance hip carries the pelvis, trunk and
# swing leg) plus the pelvis roll and its rate (hold the pelvis level); swing: servo the
# thigh's absolute roll ax_r (knee towards the left +) to a foot-placement target: slightly
# abducted, moved with the lateral COM velocity and with the stance thigh's roll ax_l (how far
# the COM is beside the stance foot): SIMBICON's d and v terms, the lateral Raibert rule; with
# the thigh's roll rate dax_r as damping (without it the swing thigh overshoots the target).
# Stance also: the pelvis yaw r1z and its rate (heading: the stance abductor, acting on a hip
# flexed or extended, has a moment about the vertical). These two start switched off (0.0; the
# mirror writes -0.0 so that `tune --tie` keeps them opposite) and are tuned only in the last
# 3D stage: the earlier stages keep every 0 (`--keep 1,0`).
f18 = (+ (* s_r (+ (+ (+ (+ (* 0.0 r1z) (* 0.0 dr1z)) (* 3.0 r1x)) (* 0.3 dr1x)) -1.5)) (* (- 1 s_r) (* 3.0 (- (- (- (- (* 0.3 (- (* dgy (cos r1z)) (* dgx (sin r1z)))) (* 0.5 ax_l)) 0.05) (* 1 ax_r)) (* 0.3 dax_r)))))

# left hip roll: the mirror of f18, written in its shape with the lateral constants' signs
# flipped (`tune --tie 9:10` keeps them opposite).
f20 = (+ (* s_l (+ (+ (+ (+ (* -0.0 r1z) (* -0.0 dr1z)) (* -3.0 r1x)) (* -0.3 dr1x)) -1.5)) (* (- 1 s_l) (* 3.0 (- (- (- (- (* -0.3 (- (* dgy (cos r1z)) (* dgx (sin r1z)))) (* -0.5 ax_r)) 0.05) (* -1 ax_l)) (* -0.3 dax_l)))))

# left shoulder: the mirror of f14.
f22 = (* 1.0 (- ay_l ay_r))

# `evobiped simulate` walks the whole time limit (20 s) instead of stopping at the paper's 8 steps;
# the tuner sets its own walk length and never stops at a step count.
[walk]
stop_after_steps = 0

# Start: the walker's default posture at a walking speed; in 3D moving sideways towards the
# first stance foot (the right), as mid-gait at the other foot's lift-off (the planar body
# ignores it).
[initial]
forward_speed = 0.8
lateral_speed = -0.2

# Oscillators (Taga 1991): hips tau 0.05 s / tau' 0.6 s, knees and ankles 0.025 / 0.3, the rest the
# walker's defaults (about 1 s per cycle). The lateral ones (8 waist roll, 9 and 10 hip rolls) are
# set up as servos of their balance feedback rather than rhythm generators: low tonic input
# u0 = 2, weak mutual inhibition w = 0.5 and weak adaptation beta = 0.3 (below Matsuoka's
# oscillation condition, so they do not oscillate on their own; with beta 2.5 the adaptation
# cuts a held stance abduction to a third within half a second, and w = 2 makes the pair
# winner-take-all: the swing thigh then overshoots its placement target). With u0 = 5.5 and the
# rhythm on, they throw the 3D body sideways within 0.7 s. Connections (Taga): -1 between the left and right hip
# neurons of the same type; from the same-side hip onto knee and ankle, -1 from the hip extensor
# onto their flexors and from the hip flexor onto their extensors (so the knee and ankle follow the
# hip: swing = flexion, stance = extension).
[neural]
oscillators = [
  { tau = 0.0444, tau_prime = 0.533, beta = 2.5, u0 = 5.5, w = 2.0 },
  { tau = 0.05, tau_prime = 0.6, beta = 2.5, u0 = 5.5, w = 2.0 },
  { tau = 0.025, tau_prime = 0.3, beta = 2.5, u0 = 5.5, w = 2.0 },
  { tau = 0.025, tau_prime = 0.3, beta = 2.5, u0 = 5.5, w = 2.0 },
  { tau = 0.05, tau_prime = 0.6, beta = 2.5, u0 = 5.5, w = 2.0 },
  { tau = 0.025, tau_prime = 0.3, beta = 2.5, u0 = 5.5, w = 2.0 },
  { tau = 0.025, tau_prime = 0.3, beta = 2.5, u0 = 5.5, w = 2.0 },
  { tau = 0.0444, tau_prime = 0.533, beta = 2.5, u0 = 5.5, w = 2.0 },
  { tau = 0.0444, tau_prime = 0.533, beta = 0.3, u0 = 2.0, w = 0.5 },
  { tau = 0.0444, tau_prime = 0.533, beta = 0.3, u0 = 2.0, w = 0.5 },
  { tau = 0.0444, tau_prime = 0.533, beta = 0.3, u0 = 2.0, w = 0.5 },
  { tau = 0.0444, tau_prime = 0.533, beta = 2.5, u0 = 5.5, w = 2.0 },
]
[[neural.connections]]
to = 2
from = 8
weight = -1.0
[[neural.connections]]
to = 8
from = 2
weight = -1.0
[[neural.connections]]
to = 3
from = 9
weight = -1.0
[[neural.connections]]
to = 9
from = 3
weight = -1.0
[[neural.connections]]
to = 4
from = 3
weight = -1.0
[[neural.connections]]
to = 5
from = 2
weight = -1.0
[[neural.connections]]
to = 6
from = 3
weight = -1.0
[[neural.connections]]
to = 7
from = 2
weight = -1.0
[[neural.connections]]
to = 10
from = 9
weight = -1.0
[[neural.connections]]
to = 11
from = 8
weight = -1.0
[[neural.connections]]
to = 12
from = 9
weight = -1.0
[[neural.connections]]
to = 13
from = 8
weight = -1.0
