#!/usr/bin/env bash
# HISTORY, not today's references: the curriculum that made the references of commit 776ea92
# (before the linearly implicit damping) from the hand-designed structure. Under today's physics
# it stalls at planar3 (6.7 s); today's references come from scripts/tune_reference.sh, which
# starts from this curriculum's results as they were at 776ea92. Kept because its stage files
# in configs/reference-tuning/ and `evobiped ctl`'s tests (crates/evobiped/tests/it/ctl.rs) are
# its output.
#
# Reproduced (at 776ea92) configs/reference.ctl from the hand-designed structure configs/reference-structure.ctl
# with `evobiped tune` (CMA-ES over the constants only; the networks keep every node). Each stage
# starts from the previous stage's output; logs (one JSON line per generation) and the
# intermediate controllers go to configs/reference-tuning/. Deterministic: the same build gives
# the same files whatever --threads is.
#
#   scripts/tune_reference_structure.sh [THREADS]      (default 2; 14.7 minutes measured with 2)
#
# Two results: configs/reference.ctl (stage planar3, the planar walker) and
# configs/reference-3d.ctl (stage 3d6, the 3D walker: walks 20 s, and 60 s and 120 s without
# falling, on a straight course). A stage that tuned one
# controller for both bodies at once (`--also-planar`, 100 x 32, 8 s, on an earlier structure)
# reached 12 steps in 3D and 14 s in the planar body; it is not part of the script.
# REFERENCE_TUNING_DIR, REFERENCE_OUT and REFERENCE_OUT_3D redirect the stage files and the two
# results (default configs/reference-tuning/, configs/reference.ctl, configs/reference-3d.ctl),
# e.g. to check that a rerun reproduces the committed files.
set -euo pipefail
cd "$(dirname "$0")/.."
threads="${1:-2}"
cargo build --release -q -p evobiped
bin=target/release/evobiped
dir="${REFERENCE_TUNING_DIR:-configs/reference-tuning}"
mkdir -p "$dir"
# Sagittal oscillators only for the planar stages (the lateral ones drive nothing there); the
# left leg and arm are tied to the right (symmetric gait); the start speed is tuned with the
# constants. The oscillators keep Taga's time constants: tuning them too (possible with
# --params neural.oscillators.1.tau+neural.oscillators.4.tau,...) walks as well but drives the
# hips out of Matsuoka's oscillation range (tau > tau'), i.e. turns the CPG into a pure reflex
# loop, which is not the model.
sagittal="--networks 0,1,2,3,7 --tie mirror"   # 1:4,2:5,3:6,7:11 (no hip rolls in the planar body)
params="initial.forward_speed"
common="--threads $threads --period-penalty 1500"

# Stage 1, planar: 8 s walks, broad search (seed 3 of seeds 1-4 tried; 1, 2 and 4 end in
# controllers that fall within 4 s).
$bin tune --controller configs/reference-structure.ctl --out "$dir/planar1.ctl" --body planar \
  $sagittal --params "$params" $common --population 20 --seed 3 --seconds 8 --generations 120 \
  --sigma 0.3 --log "$dir/planar1.jsonl"
# Stage 2, planar: 15 s walks, finer steps.
$bin tune --controller "$dir/planar1.ctl" --out "$dir/planar2.ctl" --body planar \
  $sagittal --params "$params" $common --population 20 --seed 1 --seconds 15 --generations 50 \
  --sigma 0.15 --log "$dir/planar2.jsonl"
# Stage 3, planar: full 20 s walks, the speed band enforced harder (stage 2 walks at 1.48 m/s).
$bin tune --controller "$dir/planar2.ctl" --out "$dir/planar3.ctl" --body planar \
  $sagittal --params "$params" $common --population 20 --seed 1 --seconds 20 --generations 40 \
  --sigma 0.1 --speed-penalty 1000 --log "$dir/planar3.jsonl"
# Stage 4, planar: a start at 1.2 m/s instead of the tuned 1.84 (a gentler first step, which
# the 3D body needs), not tuned; the top of the speed band at 1.2 m/s and a small energy
# penalty.
$bin ctl set "$dir/planar3.ctl" initial.forward_speed 1.2 --out "$dir/planar3-slow-start.ctl"
$bin tune --controller "$dir/planar3-slow-start.ctl" --out "$dir/planar4.ctl" --body planar \
  $sagittal $common --population 20 --seed 1 --seconds 15 --generations 60 --sigma 0.15 \
  --energy-penalty 0.05 --speed-max 1.2 --log "$dir/planar4.jsonl"

# 3D stages: the leg networks (f2-f12) stay as the planar stages left them, which walk the
# planar body from starts of 1.1-1.6 m/s (planar3's walk only from its own 1.84 m/s); only
# the waist, arm and lateral networks (oscillators 0, 7, 8, 9, 10, 11) are tuned (tuning every
# network, as an earlier version of this script did, turned the swing-leg servo of f2 off and
# ended in a 3D gait that lost speed and fell after 8.5 s). The arms and the hip rolls are tied
# left to right (the left hip roll's lateral constants are written with flipped signs and stay
# opposite); the lateral networks' gates (the constants 1) kept; the lateral servos' u0, beta,
# w (hips tied) and the sideways start speed tuned with the constants; survival weighted
# double. The horizon grows stage by stage (5, 8, 12, 16, 20, 25 s): each stage's controller walks
# little longer than the walks it was tuned on, so a stage starts where the previous one falls.
lateral="--networks 0,7,8,9,10,11 --tie mirror"   # 1:4,2:5,3:6,7:11,9:10
p3d="initial.lateral_speed,neural.oscillators.8.u0,neural.oscillators.9.u0+neural.oscillators.10.u0"
p3d="$p3d,neural.oscillators.8.beta,neural.oscillators.9.beta+neural.oscillators.10.beta"
p3d="$p3d,neural.oscillators.8.w,neural.oscillators.9.w+neural.oscillators.10.w"
c3d="--body 3d $lateral --params $p3d $common --survival 100 --population 32"
stage3d() { # name, from, seconds, generations, sigma, seed
  $bin tune --controller "$dir/$2.ctl" --out "$dir/$1.ctl" $c3d --seconds "$3" \
    --generations "$4" --sigma "$5" --seed "$6" --keep "${KEEP:-1,0}" --log "$dir/$1.jsonl"
}
# The velocities of the structure are rotated into the pelvis heading frame. Stage 3d1 alone
# tunes the unrotated (world-frame) variant, the structure as it was before the rotation was
# designed in, and its output is rotated before stage 3d2 (a curriculum found by experiment:
# starting the heading-frame 3D stages from planar4 directly, seeds 3-6, led to chains whose
# 12 s and 20 s stages walk at most 17.3 s). `ctl rotate` rewrites only the velocity terms
# (the infix comments are left as they were); the two rotations are exact inverses on these
# files.
$bin ctl rotate "$dir/planar4.ctl" --to world --out "$dir/planar4-world.ctl"
stage3d 3d1-world planar4-world 5 150 0.25 3
$bin ctl rotate "$dir/3d1-world.ctl" --to heading --out "$dir/3d1.ctl"
stage3d 3d2 3d1 8 200 0.15 5
stage3d 3d3 3d2 12 150 0.1 5
stage3d 3d4 3d3 16 150 0.1 6   # seed 5: 13.6 s
stage3d 3d5 3d4 20 150 0.1 5   # seed 6: 19.7 s
# Stage 3d6: the heading terms of the hip rolls (the pelvis yaw and its rate in the stance
# part, 0 until here and kept) switched on at 1e-06 (the mirror -1e-06) and tuned, 25 s walks.
# Tuned from 0 instead (seed 6; seed 5 found nothing in 100 generations) the result walks 28.4 s.
$bin ctl switch-on "$dir/3d5.ctl" --terms r1z,dr1z --value 1e-06 --out "$dir/3d5-heading-on.ctl"
KEEP=1 stage3d 3d6 3d5-heading-on 25 100 0.1 5
out_planar="${REFERENCE_OUT:-configs/reference.ctl}"
out_3d="${REFERENCE_OUT_3D:-configs/reference-3d.ctl}"
cp "$dir/planar3.ctl" "$out_planar"
cp "$dir/3d6.ctl" "$out_3d"
echo "$out_planar <- $dir/planar3.ctl (planar: walks 20 s)"
echo "$out_3d <- $dir/3d6.ctl (3D: walks 20 s, and 60 s)"
