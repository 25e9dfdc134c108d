#!/usr/bin/env bash
# Walks a controller with the default integrator (semi-implicit Euler, 0.5 ms) and with a
# smaller step and RK4, so that one sees whether its gait depends on the integrator's error:
# a gait does not, a walk that survives only on one discretisation's exact trajectory does.
#
#   scripts/integrators.sh CONTROLLER BODY [SECONDS] [STOP_AFTER_STEPS]
#       (defaults: 20 s, 0 = walk the whole time)
# Prints one line per variant: distance, steps, time and why the walk ended.
# FINE=1 adds Euler at 0.0625 ms and RK4 at 0.125 ms. Where they agree with Euler at 0.125 ms
# and RK4 at 0.25 ms, the walk has converged in the step and shows what the body itself does.
set -euo pipefail
cd "$(dirname "$0")/.."
ctl="$1"; body="$2"; seconds="${3:-20}"; stop="${4:-0}"
cargo build --release -q -p evobiped
bin=target/release/evobiped
variants=("euler 0.0005" "euler 0.00025" "euler 0.000125" "rk4 0.0005" "rk4 0.00025")
[ "${FINE:-0}" = 0 ] || variants+=("euler 0.0000625" "rk4 0.000125")
for v in "${variants[@]}"; do
  set -- $v
  "$bin" simulate --controller "$ctl" --body "$body" --seconds "$seconds" \
    --stop-after-steps "$stop" --integrator "$1" --dt "$2" --json |
    python3 -c "import json,sys; d=json.load(sys.stdin); print('%-6s dt %-9s %7.2f m %3d steps %6.2f s  %s' % ('$1', '$2', d['distance'], d['steps'], d['time'], d['end']['detail']))"
done
