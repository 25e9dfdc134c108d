#!/usr/bin/env bash
# Success rate of the symbolic-regression example over seeds 1..30 (Koza's quartic, or the
# example's named target in SYMREG_TARGET: quintic, sextic).
#
# Usage: scripts/symreg_rate.sh [extra symreg arguments, e.g. --selection koza]
# Prints one line per seed (seed, solved, generations, seconds) and then the success rate and
# the mean wall time per run (as measured by the example itself, excluding process start-up).
#
# Measured 2026-12-18 on the shared 2-core dev machine (loaded), the example's defaults
# (linspace cases, epsilon-lexicase, elitism 5): quartic 30/30, mean 0.008 s per run; quintic
# 29/30, 0.023 s; sextic 30/30, 0.030 s. 2026-12-15, tournament 10 and elitism 5 (then the
# defaults; `--selection tournament`): quartic 30/30, mean 0.005 s per run; the
# former defaults (`--cases tenths --selection koza --elitism 0`): 30/30, 0.008 s (2026-12-13,
# per-case tape evaluation: 0.009-0.014 s). Quintic and sextic: scripts/deap_compare.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release -q -p gp-core --example symreg
bin=target/release/examples/symreg
quartic=${SYMREG_TARGET:-quartic}
solved=0
total_seconds=0
runs=30
for seed in $(seq 1 "$runs"); do
    line=$("$bin" --target "$quartic" --seed "$seed" --population 500 --generations 50 "$@")
    ok=$(sed -n 's/.*"solved":\([a-z]*\).*/\1/p' <<<"$line")
    gens=$(sed -n 's/.*"generations":\([0-9]*\).*/\1/p' <<<"$line")
    secs=$(sed -n 's/.*"seconds":\([0-9.e-]*\).*/\1/p' <<<"$line")
    printf 'seed %2d solved %-5s generations %2s seconds %s\n' "$seed" "$ok" "$gens" "$secs"
    [[ $ok == true ]] && solved=$((solved + 1))
    total_seconds=$(awk -v a="$total_seconds" -v b="$secs" 'BEGIN { printf "%.6f", a + b }')
done
awk -v s="$solved" -v n="$runs" -v t="$total_seconds" \
    'BEGIN { printf "solved %d/%d (%.1f %%), mean %.4f s per run\n", s, n, 100 * s / n, t / n }'
