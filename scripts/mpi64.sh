#!/usr/bin/env bash
# 64 ranks for real (issue 19): `mpirun -np 64 evobiped-master` (rank 0 breeds, 63 workers)
# oversubscribed on this machine, end to end on a tiny configuration, and the run folder checked
# against local mode (`evobiped evolve`, same configuration and seed): stats.jsonl, best.ctl,
# config.toml and checkpoint.bin byte for byte, and walks.jsonl naming workers 1..63.
# Not a CI test (a minute or more on 2 cores); its output is quoted in cluster/README.md.
#
#   scripts/mpi64.sh [NP] [CONFIG] [--set key=value ...]
#
# Defaults: NP=64, CONFIG=configs/smoke.toml with 128 groups (two jobs per worker per
# generation) and 3 generations of 0.5 s planar walks. Run folders stay in $OUT.
set -euo pipefail
cd "$(dirname "$0")/.."

NP=${1:-64}
CONFIG=${2:-configs/smoke.toml}
shift 2 || shift $# || true
SETS=(--set gp.population_size=128 --set gp.generations=3 "$@")
OUT=${OUT:-target/mpi64}
BIN=${BIN:-target/release}

export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export OMPI_MCA_rmaps_base_oversubscribe=1
export OMPI_MCA_btl=self,vader OMPI_MCA_oob_tcp_if_include=lo OMPI_MCA_btl_tcp_if_include=lo
export EVOBIPED_LOG=${EVOBIPED_LOG:-warn}

nice -n 5 cargo build --release -p evobiped --features mpi --quiet
rm -rf "$OUT"
mkdir -p "$OUT"

echo "local:   evobiped evolve --config $CONFIG ${SETS[*]}"
t0=$(date +%s.%N)
nice -n 5 "$BIN/evobiped" evolve --config "$CONFIG" --out "$OUT/local" "${SETS[@]}" >/dev/null
t1=$(date +%s.%N)
echo "mpirun:  -np $NP evobiped-master (oversubscribed on $(nproc) cores, --bind-to none)"
# --bind-to none: 64 ranks on 2 cores must be free to move between them.
nice -n 5 mpirun --bind-to none -np "$NP" "$BIN/evobiped-master" \
  --config "$CONFIG" --out "$OUT/np$NP" "${SETS[@]}" >"$OUT/np$NP.log" 2>&1 \
  || { cat "$OUT/np$NP.log"; exit 1; }
t2=$(date +%s.%N)

fail=0
for f in stats.jsonl best.ctl config.toml checkpoint.bin; do
  if cmp -s "$OUT/local/$f" "$OUT/np$NP/$f"; then
    echo "same     $f ($(wc -c <"$OUT/local/$f") bytes, sha256 $(sha256sum <"$OUT/local/$f" | cut -c1-16))"
  else
    echo "DIFFERENT $f"
    fail=1
  fi
done
python3 - "$OUT/np$NP" "$NP" <<'EOF'
import json, sys
run, np = sys.argv[1], int(sys.argv[2])
walks = [json.loads(l) for l in open(f"{run}/walks.jsonl")]
workers = {w for b in walks for w in b["worker"]}
n = sum(len(b["us"]) for b in walks)
stats = [json.loads(l) for l in open(f"{run}/stats.jsonl")]
t = [json.loads(l) for l in open(f"{run}/timings.jsonl")]
assert n == stats[-1]["walks_total"], (n, stats[-1]["walks_total"])
assert workers <= set(range(1, np)), workers
print(f"walks    {n} walks recorded, run by {len(workers)} of the {np - 1} workers; "
      f"generations {len(stats)}; mode {t[0]['mode']}, parallelism {t[0]['parallelism']}")
EOF
python3 -c "print(f'wall     local {$t1 - $t0:.1f} s, mpirun -np $NP {$t2 - $t1:.1f} s')"
if [ $fail = 0 ]; then
  echo "OK: mpirun -np $NP equals local mode"
else
  echo "FAILED: the MPI run differs from local mode"
  exit 1
fi
