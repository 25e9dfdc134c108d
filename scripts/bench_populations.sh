#!/usr/bin/env bash
# Issue 15, target 4: walks per second per core on three fixed populations.
#
#   scripts/bench_populations.sh make    # (re)create crates/evobiped/benches/populations/*/
#   scripts/bench_populations.sh [BIN..] # time them (one thread) with each evobiped binary given
#                                        # (default target/release/evobiped), alternating, so a
#                                        # before/after ratio comes from one command
#
# The populations: generations 0 and 40 of configs/quick.toml as it was when issue 15 started
# (copied with its reference.ctl to crates/evobiped/benches/populations/, since the evolution
# issues change both; 40 generations need stop_on_success off and generations = 40), and
# generation 0 of configs/paper.toml (3D). `make` runs `evobiped evolve` (deterministic:
# the same build gives the same populations) and saves each last checkpoint's population as
# text with `evobiped bench --save-population`. Set LIMIT=N to time only the first N groups,
# REPS=N for N alternations (default 2).
set -euo pipefail
cd "$(dirname "$0")/.."
P=crates/evobiped/benches/populations
if [ "${1:-}" = make ]; then
    # BIN=path uses that binary (e.g. a copy, while target/ is being rebuilt).
    if [ -z "${BIN:-}" ]; then
        nice -n 19 cargo build --release -p evobiped
        BIN=target/release/evobiped
    fi
    tmp=$(mktemp -d)
    trap 'rm -rf "$tmp"' EXIT
    # quick.toml names its fixed controller relative to itself: the copy beside it.
    "$BIN" evolve --config $P/quick.toml --out "$tmp/q0" --set gp.generations=0
    "$BIN" bench --save-population "$tmp/q0" --to $P/quick-gen0
    "$BIN" evolve --config $P/quick.toml --out "$tmp/q40" --set gp.generations=40 \
        --set gp.stop_on_success=false
    "$BIN" bench --save-population "$tmp/q40" --to $P/quick-gen40
    "$BIN" evolve --config $P/paper.toml --out "$tmp/p0" --set gp.generations=0
    "$BIN" bench --save-population "$tmp/p0" --to $P/paper-gen0
    exit 0
fi
BINS=("$@")
[ ${#BINS[@]} -eq 0 ] && BINS=(target/release/evobiped)
LIMIT_ARG=()
[ -n "${LIMIT:-}" ] && LIMIT_ARG=(--limit "$LIMIT")
for rep in $(seq ${REPS:-2}); do
    for bin in "${BINS[@]}"; do
        for pop in quick-gen0 quick-gen40 paper-gen0; do
            echo "$bin $rep $("$bin" bench --json --reps 1 "${LIMIT_ARG[@]}" --population $P/$pop)"
        done
    done
done
