#!/usr/bin/env bash
# Reproduces configs/reference.ctl from the hand-designed structure configs/reference-structure.ctl
# with `evobiped tune` (CMA-ES over the constants only; the networks keep every node). Each stage
# starts from the previous stage's output; logs (one JSON line per generation) and the
# intermediate controllers go to configs/reference-tuning/. Deterministic: the same build gives
# the same files whatever --threads is.
#
#   scripts/tune_reference.sh [THREADS]      (default 2; 7.3 minutes measured with 1)
#
# Two results: configs/reference.ctl (stage 3, the planar walker) and configs/reference-3d.ctl
# (stage 6, the 3D walker; its sagittal constants no longer walk the planar body). A stage that
# tuned one controller for both bodies at once (`--also-planar`, 100 x 32, 8 s) reached 12 steps
# in 3D and 14 s in the planar body, worse than either; it is not part of the script.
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
sagittal="--networks 0,1,2,3,7 --tie 1:4,2:5,3:6,7:11"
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
sed 's/^forward_speed = .*/forward_speed = 1.2/' "$dir/planar3.ctl" > "$dir/planar3-slow-start.ctl"
$bin tune --controller "$dir/planar3-slow-start.ctl" --out "$dir/planar4.ctl" --body planar \
  $sagittal $common --population 20 --seed 1 --seconds 15 --generations 60 --sigma 0.15 \
  --energy-penalty 0.05 --speed-max 1.2 --log "$dir/planar4.jsonl"

# 3D stages: every network; the sagittal ones and the hip rolls tied left to right (the left
# hip roll's lateral constants are written with flipped signs and stay opposite); the
# lateral networks' gates (the constants 1) kept; the lateral servos' u0, beta, w (hips tied)
# and the sideways start speed tuned with the constants; survival weighted double.
lateral="--tie 1:4,2:5,3:6,7:11,9:10 --keep 1"
p3d="initial.lateral_speed,neural.oscillators.8.u0,neural.oscillators.9.u0+neural.oscillators.10.u0"
p3d="$p3d,neural.oscillators.8.beta,neural.oscillators.9.beta+neural.oscillators.10.beta"
p3d="$p3d,neural.oscillators.8.w,neural.oscillators.9.w+neural.oscillators.10.w"
c3d="--body 3d $lateral --params $p3d $common --survival 100 --population 32"
# Stage 5, 3D: 5 s walks, broad.
$bin tune --controller "$dir/planar4.ctl" --out "$dir/3d1.ctl" $c3d --seed 3 --seconds 5 \
  --generations 150 --sigma 0.25 --log "$dir/3d1.jsonl"
# Stage 6, 3D: 8 s walks.
$bin tune --controller "$dir/3d1.ctl" --out "$dir/3d2.ctl" $c3d --seed 5 --seconds 8 \
  --generations 200 --sigma 0.15 --log "$dir/3d2.jsonl"
out_planar="${REFERENCE_OUT:-configs/reference.ctl}"
out_3d="${REFERENCE_OUT_3D:-configs/reference-3d.ctl}"
cp "$dir/planar3.ctl" "$out_planar"
cp "$dir/3d2.ctl" "$out_3d"
echo "$out_planar <- $dir/planar3.ctl (planar: walks 20 s)"
echo "$out_3d <- $dir/3d2.ctl (3D: 16 steps, falls after 8.5 s)"
