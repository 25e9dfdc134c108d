#!/usr/bin/env bash
# Evaluations per second of evolution runs on this machine: local mode (1 and 2 threads) and
# under mpirun with 1, 2 and 3 workers (-np 2, 3, 4), the parallel efficiency against one
# worker and the master's own CPU time per evaluation (encode, decode, bookkeeping) and the part
# of it spent posting the non-blocking sends, both from timings.jsonl.
# A benchmark, not a test: figures depend on the machine and its load.
#
#   scripts/bench_evolve.sh [CONFIG] [extra evolve options...]
#
# Default CONFIG is configs/smoke.toml scaled up (see SETS below) so each generation has work
# for every worker. Results: a table on stdout; the run folders stay in $OUT.
set -euo pipefail
cd "$(dirname "$0")/.."

CONFIG=${1:-configs/smoke.toml}
shift || true
OUT=${OUT:-target/bench-evolve}
SETS=(--set gp.population_size=${POP:-64} --set gp.generations=${GENS:-3} --set walk.seconds=${SECONDS_SIM:-2.0} --set problem.body=${BODY:-3d} "$@")

export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export OMPI_MCA_rmaps_base_oversubscribe=1
export OMPI_MCA_btl=self,vader OMPI_MCA_oob_tcp_if_include=lo OMPI_MCA_btl_tcp_if_include=lo
export EVOBIPED_LOG=warn

cargo build --release -p evobiped --features mpi --quiet
BIN=target/release
rm -rf "$OUT"
mkdir -p "$OUT"

run() { # name, command...
  local name=$1
  shift
  "$@" --config "$CONFIG" --out "$OUT/$name" "${SETS[@]}" >/dev/null
}
run local-t1 "$BIN/evobiped" evolve --threads 1
run local-t2 "$BIN/evobiped" evolve --threads 2
for w in 1 2 3; do
  # --bind-to none: on a shared 2-core machine a rank pinned to a busy core cannot move.
  run "mpi-w$w" mpirun --bind-to none -np $((w + 1)) "$BIN/evobiped-master"
done

# Every run must give the same statistics: the benchmark doubles as a consistency check.
for d in "$OUT"/*/; do
  cmp -s "$OUT/local-t1/stats.jsonl" "$d/stats.jsonl" || { echo "stats differ: $d" >&2; exit 1; }
done

python3 - "$OUT" <<'PY'
import json, os, sys
out = sys.argv[1]
rows = {}
for name in sorted(os.listdir(out)):
    lines = [json.loads(l) for l in open(os.path.join(out, name, "timings.jsonl"))]
    ev = sum(l["evaluated"] for l in lines)
    sec = sum(l["seconds"] for l in lines)
    busy = sum(l.get("master_busy_seconds", 0.0) for l in lines)
    send = sum(l.get("master_send_seconds", 0.0) for l in lines)
    work = sum(l.get("worker_eval_seconds", 0.0) for l in lines)
    rows[name] = (ev, sec, busy, send, work, lines[0]["parallelism"])
base = rows["mpi-w1"][0] / rows["mpi-w1"][1]
print(f"{'run':10} {'evals':>6} {'seconds':>8} {'evals/s':>8} {'eff. vs 1 worker':>17} {'master us/eval':>15} {'send us/eval':>13} {'ms/eval (worker)':>17}")
for name, (ev, sec, busy, send, work, par) in rows.items():
    rate = ev / sec
    eff = f"{rate / (par * base):.2f}" if name.startswith("mpi") else "-"
    mus = f"{busy * 1e6 / ev:.1f}" if name.startswith("mpi") else "-"
    sus = f"{send * 1e6 / ev:.1f}" if name.startswith("mpi") else "-"
    per = f"{work * 1e3 / ev:.2f}" if name.startswith("mpi") else "-"
    print(f"{name:10} {ev:6d} {sec:8.3f} {rate:8.1f} {eff:>17} {mus:>15} {sus:>13} {per:>17}")
PY
