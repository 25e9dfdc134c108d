#!/usr/bin/env python3
"""Before/after step timings in one command (issue 15): runs `BIN bench --json` for two
evobiped binaries alternately N times (default 6) and prints the best of each figure and the
ratio before/after. On a shared machine only such interleaved ratios mean something.

    python3 scripts/bench_ab.py OLD_BIN NEW_BIN [N] [STEPS]

(build the old binary from another commit into a copy, e.g. `git archive COMMIT | tar -x -C
/tmp/old && cd /tmp/old && cargo build --release -p evobiped`).
"""
import json
import subprocess
import sys

KEYS = ["us_per_step", "us_per_step_no_contact", "walk_us_per_step", "walk_us_per_step_1000_nodes",
        "feedback_ns_per_node"]


def main():
    bins = sys.argv[1:3]
    n = int(sys.argv[3]) if len(sys.argv) > 3 else 6
    steps = sys.argv[4] if len(sys.argv) > 4 else "10000"
    best = {b: {k: float("inf") for k in KEYS} for b in bins}
    for _ in range(n):
        for b in bins:
            out = subprocess.run([b, "bench", "--json", "--steps", steps], capture_output=True,
                                 text=True, check=True).stdout
            d = json.loads(out)
            for k in KEYS:
                best[b][k] = min(best[b][k], d[k])
    for k in KEYS:
        x, y = best[bins[0]][k], best[bins[1]][k]
        print(f"{k:30s} before {x:8.3f}  after {y:8.3f}  before/after {x / y:.3f}")


if __name__ == "__main__":
    main()
