#!/usr/bin/env bash
# Regenerates both reference walkers, configs/reference.ctl (planar) and configs/reference-3d.ctl
# (3D), with `evobiped tune` under today's physics, from the committed start files of the retune
# chain that followed the linearly implicit damping (experiments/implicit-damping-retune/README.md):
#
#   planar: stage p5 from p4.ctl, which is configs/reference.ctl of commit 776ea92 (the last
#           reference that scripts/tune_reference_structure.sh made from the hand-designed
#           structure, under the physics before the implicit damping);
#   3D:     stage d12 from d10-s9.ctl, the end of stages d7-d10, which were tuned from
#           configs/reference-3d.ctl of 776ea92 by an intermediate build (their commands are in
#           the README; that build is gone, so the chain is rerun from d10-s9).
#
# Deterministic: the same build gives the same numbers whatever THREADS is. Only the comment
# lines a tuned file starts with (the input's path, the wall time) can differ between reruns.
#
#   scripts/tune_reference.sh [THREADS]          writes both references (default 2 threads;
#                                                about 4 minutes with 2)
#   scripts/tune_reference.sh --check [THREADS]  regenerates both into a temporary directory
#                                                and compares every line that is not a comment
#                                                with the committed files; exit status 1 and
#                                                the differences when they differ
#
# REFERENCE_TUNING_DIR redirects the stage files and logs (default
# experiments/implicit-damping-retune/); REFERENCE_OUT and REFERENCE_OUT_3D the two results.
set -euo pipefail
cd "$(dirname "$0")/.."
check=0
if [ "${1:-}" = "--check" ]; then
  check=1
  shift
fi
threads="${1:-2}"
cargo build --release -q -p evobiped
bin=target/release/evobiped
start=experiments/implicit-damping-retune
dir="${REFERENCE_TUNING_DIR:-$start}"
out_planar="${REFERENCE_OUT:-configs/reference.ctl}"
out_3d="${REFERENCE_OUT_3D:-configs/reference-3d.ctl}"
if [ "$check" = 1 ]; then
  tmp=$(mktemp -d)
  trap 'rm -rf "$tmp"' EXIT
  dir="$tmp"
fi
mkdir -p "$dir"

# Planar: the sagittal networks (the left leg and arm tied to the right) and the start speed;
# 20 s walks, the speed band 0.8-1.4 m/s and a stride period of 1 s asked for.
$bin tune --controller "$start/p4.ctl" --out "$dir/p5.ctl" --body planar \
  --networks 0,1,2,3,7 --tie mirror --params initial.forward_speed --threads "$threads" \
  --period-penalty 1500 --population 20 --seed 1 --seconds 20 --generations 80 --sigma 0.1 \
  --speed-penalty 1000 --log "$dir/p5.jsonl"

# 3D: the leg networks stay as the planar tuning left them; the waist, arm and lateral networks
# are tuned, with the lateral oscillators' u0, beta and w (the hips tied) and the sideways start
# speed; survival weighted double; 25 s walks.
p3d="initial.lateral_speed,neural.oscillators.8.u0,neural.oscillators.9.u0+neural.oscillators.10.u0"
p3d="$p3d,neural.oscillators.8.beta,neural.oscillators.9.beta+neural.oscillators.10.beta"
p3d="$p3d,neural.oscillators.8.w,neural.oscillators.9.w+neural.oscillators.10.w"
$bin tune --controller "$start/d10-s9.ctl" --out "$dir/d12.ctl" --body 3d \
  --networks 0,7,8,9,10,11 --tie mirror --params "$p3d" --threads "$threads" \
  --period-penalty 1500 --survival 100 --population 32 --seconds 25 --generations 60 \
  --sigma 0.03 --seed 12 --keep 1 --log "$dir/d12.jsonl"

if [ "$check" = 1 ]; then
  # Every line but the comments (the input's path, the wall time) must be the committed one.
  same=1
  compare() { # committed, regenerated
    if diff <(grep -v '^#' "$1") <(grep -v '^#' "$2") >"$tmp/diff"; then
      echo "$1: regenerated bit for bit (every line but the comments)"
    else
      echo "$1: DIFFERS from the regenerated file:"
      cat "$tmp/diff"
      same=0
    fi
  }
  compare configs/reference.ctl "$dir/p5.ctl"
  compare configs/reference-3d.ctl "$dir/d12.ctl"
  [ "$same" = 1 ]
else
  cp "$dir/p5.ctl" "$out_planar"
  cp "$dir/d12.ctl" "$out_3d"
  echo "$out_planar <- $dir/p5.ctl (planar)"
  echo "$out_3d <- $dir/d12.ctl (3D)"
fi
