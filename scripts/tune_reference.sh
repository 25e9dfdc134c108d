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
# left leg and arm are tied to the right (symmetric gait); the hips' time constants and the
# start speed are tuned with the constants.
sagittal="--networks 0,1,2,3,7 --tie 1:4,2:5,3:6,7:11"
params="initial.forward_speed,neural.oscillators.1.tau+neural.oscillators.4.tau,neural.oscillators.1.tau_prime+neural.oscillators.4.tau_prime"
common="--threads $threads --population 20 --period-penalty 1500"

# Stage 1, planar: 8 s walks, broad search.
$bin tune --controller configs/reference-structure.ctl --out "$dir/planar1.ctl" --body planar \
  $sagittal --params "$params" $common --seed 1 --seconds 8 --generations 80 --sigma 0.3 \
  --log "$dir/planar1.jsonl"
# Stage 2, planar: 15 s walks, finer steps.
$bin tune --controller "$dir/planar1.ctl" --out "$dir/planar2.ctl" --body planar \
  $sagittal --params "$params" $common --seed 1 --seconds 15 --generations 50 --sigma 0.15 \
  --log "$dir/planar2.jsonl"
cp "$dir/planar2.ctl" configs/reference.ctl
echo "configs/reference.ctl <- $dir/planar2.ctl"
