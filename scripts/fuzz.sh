#!/usr/bin/env bash
# Fuzz every parser (fuzz/: .ctl, s-expression, run config, body model, forward state,
# checkpoint) for N mutated inputs each (default 10000, about 3 minutes) after its committed corpus, on stable
# Rust (bolero under `cargo test`), and print the inputs per target. The mutants are bolero's
# random draws (FUZZ_RANDOM=1), new on every run, and a failure is shrunk. Not part of CI:
# `cargo test` runs the same targets for 250 mutants each of a fixed seeded stream (FUZZ_SEED,
# default 0), the same inputs every time. Set FUZZ_SEED=S to run stream S here instead of random
# draws. Extra arguments go to the test binary (e.g. a target name: `scripts/fuzz.sh 20000 ctl`).
#
# A failure leaves the input in target/fuzz/<target>/ (crash-<hash> for a panic, last-input for
# an abort or a hang). FUZZ_TIMEOUT_S bounds one input (default 60 s); BOLERO_RANDOM_SEED=S
# replays one seed that bolero printed.
set -euo pipefail
cd "$(dirname "$0")/.."
n="${1:-10000}"
shift || true
case "$n" in '' | *[!0-9]*) echo "usage: scripts/fuzz.sh [N] [target...]" >&2; exit 2 ;; esac

log="$(mktemp)"
trap 'rm -f "$log"' EXIT
start=$(date +%s)
set +e
if [ -n "${FUZZ_SEED:-}" ]; then random=(); else random=(FUZZ_RANDOM=1); fi
env "${random[@]}" FUZZ_INPUTS="$n" nice -n 19 cargo test -p evobiped-fuzz --test fuzz --locked -- \
  --nocapture --test-threads 2 "$@" 2>&1 | tee "$log"
status=${PIPESTATUS[0]}
set -e
echo
echo "=== fuzz: $n mutants per target after the corpus, $(( $(date +%s) - start )) s"
grep -E '^fuzz [a-z_]+: [0-9]+ inputs' "$log" || true
if [ "$status" -ne 0 ]; then
  echo "FAILED (exit $status): see above; the inputs are in target/fuzz/<target>/" >&2
  exit "$status"
fi
