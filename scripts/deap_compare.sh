#!/usr/bin/env bash
# gp-core's symbolic-regression example against DEAP 1.4.4 (issue 18), in one command.
#
# Usage: scripts/deap_compare.sh [--rates] [--full] [--reps N]
#   Makes a Python virtual environment (DEAP_VENV, default target/deap-venv) with
#   `pip install deap==1.4.4 numpy` if it is missing, builds the example, then:
#   - speed: the same 5 quintic runs (seeds 1..5, population 500 x 50 generations, DEAP's
#     cases np.linspace(-1, 1, 20), both stopping when solved), end to end (process start-up,
#     imports and everything), DEAP (scripts/deap_symreg.py, one process for the 5 runs) and
#     gp-core (`symreg` with its defaults, one process per run) alternating N times (default
#     3); prints each repetition's times and ratio, then the median ratio.
#   - with --rates, first the success counts of both over seeds 1..30 on the quintic and the
#     sextic (DEAP takes several minutes for these).
#   - with --full, both run all 50 generations of the 5 runs instead (`--no-early-stop`): the
#     same work on both sides, without the help of gp-core solving sooner.
# Extra symreg arguments can be given in SYMREG_ARGS (e.g. SYMREG_ARGS='--eval tape').
set -euo pipefail
cd "$(dirname "$0")/.."
rates=false
full=()
reps=3
while [[ $# -gt 0 ]]; do
    case $1 in
        --rates) rates=true ;;
        --full) full=(--no-early-stop) ;;
        --reps) reps=$2; shift ;;
        *) echo "usage: $0 [--rates] [--full] [--reps N]" >&2; exit 2 ;;
    esac
    shift
done
venv=${DEAP_VENV:-target/deap-venv}
if ! "$venv/bin/python" -c 'import deap, numpy' 2>/dev/null; then
    python3 -m venv "$venv"
    "$venv/bin/pip" install -q deap==1.4.4 numpy
fi
py="$venv/bin/python"
nice -n 19 cargo build --release -q -p gp-core --example symreg
bin=target/release/examples/symreg
read -ra extra <<<"${SYMREG_ARGS:-}"

gp_rate() { # target -> solved count over seeds 1..30
    local n=0
    for seed in $(seq 1 30); do
        [[ $("$bin" --target "$1" --seed "$seed" "${extra[@]}") == *'"solved":true'* ]] && n=$((n + 1))
    done
    echo "$n"
}

if $rates; then
    for target in quintic sextic; do
        echo "gp-core $target: solved $(gp_rate "$target")/30"
        "$py" scripts/deap_symreg.py --target "$target" --seeds 1-30 | tail -1
    done
fi

now() { date +%s.%N; }
ratios=()
for rep in $(seq 1 "$reps"); do
    t0=$(now)
    deap_out=$("$py" scripts/deap_symreg.py --target quintic --seeds 1-5 "${full[@]}")
    t1=$(now)
    gp_solved=0
    for seed in 1 2 3 4 5; do
        [[ $("$bin" --target quintic --seed "$seed" "${full[@]}" "${extra[@]}") == *'"solved":true'* ]] &&
            gp_solved=$((gp_solved + 1))
    done
    t2=$(now)
    deap_solved=$(grep -c '"solved": true' <<<"$deap_out" || true)
    ratio=$(awk -v a="$t0" -v b="$t1" -v c="$t2" 'BEGIN { printf "%.1f", (b - a) / (c - b) }')
    ratios+=("$ratio")
    awk -v a="$t0" -v b="$t1" -v c="$t2" -v r="$rep" -v ds="$deap_solved" -v gs="$gp_solved" \
        -v x="$ratio" 'BEGIN { printf "rep %d: 5 quintic runs: DEAP %.2f s (solved %d/5), gp-core %.3f s (solved %d/5): %sx\n", r, b - a, ds, c - b, gs, x }'
done
median=$(printf '%s\n' "${ratios[@]}" | sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }')
echo "median ratio DEAP / gp-core over $reps repetitions: ${median}x"
