#!/usr/bin/env bash
# Walks N random generation-0 groups (ramped half-and-half depth 2-6, the paper's functions and
# terminals, ERC in [-1, 1]; exactly the population `evolve` starts from) for 20 s each with the
# usual fall rules, in the 3D and the planar body, and prints how many walks diverged (NaN,
# speed or energy blow-up, sinking through the ground). Exits non-zero if any did. Issue 14's
# target: 0 of 10 000 in each body. CI runs 200 per body (crates/evobiped/tests/it/stability.rs).
#
#   scripts/stability.sh [N] [SEED...]     (default N = 10000, seed 1; about 1 minute per body
#                                           and seed on 2 cores)
# Extra `evobiped stability` options via STABILITY_ARGS, e.g.
#   STABILITY_ARGS='--set walk.dt=0.00025' scripts/stability.sh 2000
#   STABILITY_ARGS='--set gp.init_depth_min=6 --set gp.init_depth_max=10' scripts/stability.sh
# A diverged group is written to target/stability/<body>-seed<S>/group-<i>.ctl, to walk again
# with `evobiped simulate --controller FILE --body <body>`.
set -euo pipefail
cd "$(dirname "$0")/.."
n="${1:-10000}"
shift || true
seeds=("${@:-1}")
cargo build --release -q -p evobiped
bin=target/release/evobiped
status=0
for seed in "${seeds[@]}"; do
  for body in 3d planar; do
    # shellcheck disable=SC2086
    if ! "$bin" stability --body "$body" --groups "$n" --seed "$seed" \
        --save-diverged "target/stability/$body-seed$seed" ${STABILITY_ARGS:-}; then
      status=1
    fi
  done
done
exit $status
