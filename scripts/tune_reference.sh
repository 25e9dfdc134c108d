#!/usr/bin/env bash
# Reproduces configs/reference.ctl from the hand-designed structure configs/reference-structure.ctl
# with `evobiped tune` (CMA-ES over the constants only; the networks keep every node). Each stage
# starts from the previous stage's output; logs (one JSON line per generation) and the
# intermediate controllers go to configs/reference-tuning/. Deterministic: the same build gives
# the same files whatever --threads is.
#
#   scripts/tune_reference.sh [THREADS]      (default 2)
set -euo pipefail
cd "$(dirname "$0")/.."
threads="${1:-2}"
cargo build --release -q -p evobiped
bin=target/release/evobiped
dir=configs/reference-tuning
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
cp "$dir/planar3.ctl" configs/reference.ctl
echo "configs/reference.ctl <- $dir/planar3.ctl"

# Stage 4, 3D: every network (the sagittal ones still tied left to right; the lateral ones
# f16, f18, f20 have mirrored signs and are tuned each on their own), the lateral oscillators'
# tonic input and the start speed; 5 s walks, survival weighted double. This does not reach
# 3D walking (about 4 steps; see the report in configs/reference-tuning/README.md), so
# configs/reference.ctl stays the planar stage's controller.
params3d="initial.forward_speed,neural.oscillators.8.u0,neural.oscillators.9.u0+neural.oscillators.10.u0"
$bin tune --controller "$dir/planar3.ctl" --out "$dir/3d1.ctl" --body 3d \
  --tie 1:4,2:5,3:6,7:11 --params "$params3d" $common --survival 100 --seed 3 --seconds 5 \
  --generations 100 --population 32 --sigma 0.25 --log "$dir/3d1.jsonl"
