#!/usr/bin/env bash
# Wall time per simulated second of one full walk of the reference walker (release build):
# runs `evobiped simulate --json` RUNS times and prints each run and the median. The planar body
# walks configs/reference.ctl, the 3D body configs/reference-3d.ctl (both walk the 20 s; a walk
# that falls is timed per simulated second of the walk it made).
#
#   scripts/bench_reference.sh [planar|3d] [SECONDS] [RUNS]     (default planar 20 7)
set -euo pipefail
cd "$(dirname "$0")/.."
body="${1:-planar}"; seconds="${2:-20}"; runs="${3:-7}"
ctl=configs/reference.ctl
if [ "$body" = 3d ]; then ctl=configs/reference-3d.ctl; fi
cargo build --release -q -p evobiped
for _ in $(seq "$runs"); do
  target/release/evobiped simulate --controller "$ctl" --body "$body" \
    --seconds "$seconds" --stop-after-steps 0 --json
done | python3 -c '
import json, sys, statistics
rows = [json.loads(l) for l in sys.stdin]
per = [r["wall_time_s"] / r["time"] for r in rows]
for r, p in zip(rows, per):
    print("%s: %.2f s simulated (%s), %d steps, wall %.1f ms = %.2f ms per simulated s"
          % (r["body"], r["time"], r["end"]["reason"], r["steps"], r["wall_time_s"] * 1e3, p * 1e3))
print(f"median {statistics.median(per)*1e3:.2f} ms wall per simulated second ({1/statistics.median(per):.0f} x real time), {len(per)} runs")
'
