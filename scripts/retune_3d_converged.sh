#!/usr/bin/env bash
# Retunes the 3D reference walker under the converged physics (issue 14): every candidate walks
# at dt = 0.125 ms, where semi-implicit Euler and RK4 agree, so that the tuned gait is a gait of
# the body and not of one discretisation. Horizon curriculum 4, 8, 12, 16, 20 s (each stage
# starts from the previous stage's output), two chains with different seeds side by side, one
# thread each. Resumable: a stage whose output exists is skipped.
#
#   scripts/retune_3d_converged.sh START.ctl OUT_DIR [SEED_A SEED_B]
set -euo pipefail
cd "$(dirname "$0")/.."
start="$1"; out="$2"; seeds=("${3:-1}" "${4:-2}")
cargo build --release -q -p evobiped
bin="$PWD/target/release/evobiped"
mkdir -p "$out"
lat="--networks 0,7,8,9,10,11 --tie 1:4,2:5,3:6,7:11,9:10"
p3d=initial.lateral_speed,neural.oscillators.8.u0,neural.oscillators.9.u0+neural.oscillators.10.u0
p3d=$p3d,neural.oscillators.8.beta,neural.oscillators.9.beta+neural.oscillators.10.beta
p3d=$p3d,neural.oscillators.8.w,neural.oscillators.9.w+neural.oscillators.10.w
chain() {
  local seed="$1" prev="$out/c$1-start.ctl"
  [ -f "$prev" ] || "$bin" ctl set "$start" walk.dt 0.000125 --out "$prev"
  local g=0
  for secs in 4 8 12 16 20; do
    g=$((g + 1))
    local o="$out/c$seed-$secs.ctl"
    if [ ! -f "$o" ]; then
      nice "$bin" tune --controller "$prev" --out "$o" --body 3d $lat --params "$p3d" \
        --threads 1 --period-penalty 1500 --survival 100 --population 32 --seconds "$secs" \
        --generations 60 --sigma 0.03 --seed $((seed * 10 + g)) --keep 1 \
        --log "$out/c$seed-$secs.jsonl" 2> "$out/c$seed-$secs.err"
    fi
    prev="$o"
  done
}
for s in "${seeds[@]}"; do chain "$s" & done
wait
