#!/usr/bin/env bash
# The evolution experiments of experiments/README.md (issue 13: waist-only planar and 3D, the
# README's main job, and each search mechanism switched off), each a run folder
# experiments/<name>/seed<N>/. Resumable: a finished run is skipped, an interrupted one is
# continued with --resume (bit-identical to an uninterrupted run), so a session that ends
# mid-way loses nothing. Two runs go at a time, each on one thread (results do not depend on the
# thread count). Then scripts/experiments_table.py writes the tables.
#
#   bash scripts/experiments.sh            # everything
#   bash scripts/experiments.sh waist-only # only the runs whose name starts with this
#   bash scripts/experiments.sh "=scratch-3d scratchoff-o"  # several, in this order; "=NAME"
#                                          # is that run alone (not scratch-3d-aid, ...)
#   bash scripts/experiments.sh "=scratchoff-adaptive:3,4"  # ":SEEDS": only these seeds
set -euo pipefail
cd "$(dirname "$0")/.."
# A copy, so that rebuilding the project while the experiments run cannot touch their binary;
# EXPERIMENTS_BIN=PATH uses that binary as it is (no build; a driver calling this per run).
B=${EXPERIMENTS_BIN:-target/experiments/evobiped}
if [ -z "${EXPERIMENTS_BIN:-}" ]; then
  cargo build --release -p evobiped >/dev/null
  mkdir -p target/experiments
  cp target/release/evobiped "$B.new" && mv "$B.new" "$B"
fi
JOBS=${JOBS:-2}
FILTERS=${1:-}

# The runs on configs/scratch-planar.toml made before it restarted stalled attempts (every
# scratch-planar* and scratchoff-* run but the restart ones): a rule that never fires is the
# run without one, walk for walk (tested in gp-core), so these reproduce as they were made.
NO_RESTART='gp.restart={walks=1000000000,horizon=12.0}'
# Taga's inter-oscillator connections on this walker's neurons (flexor 2k, extensor 2k + 1 of
# oscillator k): hip_r <-> hip_l flexors (0, 1) and extensors (2, 3); each hip's extensor onto
# its knee's and ankle's flexor, its flexor onto their extensors (4-7 right, 8-11 left).
TAGA='problem.connections=[{from=8,to=2,weight=-1.0},{from=2,to=8,weight=-1.0},{from=9,to=3,weight=-1.0},{from=3,to=9,weight=-1.0},{from=3,to=4,weight=-1.0},{from=2,to=5,weight=-1.0},{from=3,to=6,weight=-1.0},{from=2,to=7,weight=-1.0},{from=9,to=10,weight=-1.0},{from=8,to=11,weight=-1.0},{from=9,to=12,weight=-1.0},{from=8,to=13,weight=-1.0}]'
COUPLED='problem.evolved_params=[{path="initial.alternate",min=0.0,max=1.0},{path="neural.connections.0.weight+neural.connections.1.weight+neural.connections.2.weight+neural.connections.3.weight",min=-2.0,max=0.0},{path="neural.connections.4.weight+neural.connections.5.weight+neural.connections.8.weight+neural.connections.9.weight",min=-2.0,max=0.0},{path="neural.connections.6.weight+neural.connections.7.weight+neural.connections.10.weight+neural.connections.11.weight",min=-2.0,max=0.0}]'
LATERAL='problem.evolved_params=[{path="neural.oscillators.9.w+neural.oscillators.10.w",min=0.3,max=2.5},{path="neural.oscillators.9.u0+neural.oscillators.10.u0",min=0.0,max=8.0},{path="neural.oscillators.9.beta+neural.oscillators.10.beta",min=-0.5,max=3.0},{path="neural.oscillators.8.w",min=0.3,max=2.5},{path="neural.oscillators.8.u0",min=0.0,max=8.0},{path="neural.oscillators.8.beta",min=-0.5,max=3.0}]'
# Restart an attempt whose best group has not made 4 forward steps (`forward_steps`, the step
# credit) within 25 000 walks. In the 28 3D runs of 100 000 walks finished before this rule
# (scratch-3d*), 8 had made 4 by 25 000 walks, and 6 of them ended at 5 or more (4.8-8.3); of
# the 20 below 4 then, 19 ended below 5 (lateral seed 1: 3.4 then, 5.9 at the end).
RESTART4='gp.restart={walks=25000,score={name="forward_steps",min=4.0}}'
# Both gene sets in one list (one `problem.evolved_params`): the coupling's and the lateral
# oscillators' constants.
BOTH="${COUPLED%]},${LATERAL#problem.evolved_params=[}"

# A balance aid that fades as the horizon grows (`[problem.horizon] assist`: full at the first
# horizon, none at the full 20 s): LOCK holds the pelvis's roll and yaw and every hinge the
# planar body locks (the 3D body moves nearly as the planar one); HARNESS also holds the
# trunk's pitch against the forward fall.
LOCK='problem.horizon.assist={roll=2000.0,roll_damping=200.0,yaw=500.0,yaw_damping=50.0,joints=4000.0,joints_damping=100.0}'
HARNESS='problem.horizon.assist={roll=2000.0,roll_damping=200.0,yaw=500.0,yaw_damping=50.0,joints=4000.0,joints_damping=100.0,pitch=2000.0,pitch_damping=200.0}'
# HARNESS at half strength.
HALF='problem.horizon.assist={roll=1000.0,roll_damping=100.0,yaw=250.0,yaw_damping=25.0,joints=2000.0,joints_damping=50.0,pitch=1000.0,pitch_damping=100.0}'

# name | config | seeds | extra --set overrides (the mechanism switched off)
RUNS=(
  "waist-only|configs/waist-only.toml|1 2 3 4 5|"
  "waist-only-3d|configs/waist-only-3d.toml|1 2 3 4 5|"
  "quick|configs/quick.toml|1|"
  "off-trunk-terminals|configs/waist-only.toml|1 2 3|problem.trunk_terminals=false"
  "off-memetic|configs/waist-only.toml|1 2 3|gp.generations=40 gp.memetic.groups=0 gp.memetic.explore=0 gp.memetic.explore_first=0"
  "off-gain-sweep|configs/waist-only.toml|1 2 3|gp.generations=38 gp.memetic.sweep=[] gp.memetic.explore=0 gp.memetic.explore_first=0"
  "off-forward-objective|configs/waist-only.toml|1 2 3|walk.objective={kind=\"paper\"}"
  "off-horizon|configs/waist-only.toml|1 2 3|problem.horizon.start=20"
  "off3d-trunk-terminals|configs/waist-only-3d.toml|1 2 3|problem.trunk_terminals=false"
  "off3d-memetic|configs/waist-only-3d.toml|1 2 3|gp.generations=40 gp.memetic.groups=0 gp.memetic.explore=0 gp.memetic.explore_first=0"
  # Issue 16: all twelve networks from scratch (100 000 walks each), then each mechanism off
  # in turn on scratch-planar, 3 seeds at half the budget (scripts/scratch_table.py).
  "scratch-planar|configs/scratch-planar.toml|1 2 3 4 5|$NO_RESTART"
  "scratch-3d|configs/scratch-3d.toml|1 2 3 4 5|"
  # The 3D runs with a balance aid that fades as the horizon grows (problem.horizon.assist).
  "scratch-3d-aid|configs/scratch-3d-aid.toml|1 2 3 4 5|"
  # The survival factor (walk.objective.survival = 1): a fallen walk's step and distance credit
  # scaled by the fraction of the horizon it survived. 3D at the full budget; planar at half,
  # compared with the plain runs' stats at 50 000 walks (scripts/at_budget.py); seeds 3-5
  # first, where the plain runs stalled.
  "scratch-3d-survival|configs/scratch-3d.toml|1 2 3 4 5|walk.objective.survival=1.0"
  "scratch-planar-survival|configs/scratch-planar.toml|3 4 5 1 2 6|gp.max_evaluations=50000 walk.objective.survival=1.0 $NO_RESTART"
  # Lexicase over objectives (gp.selection.over): parents chosen over the fitness, time
  # survived, forward steps and distance in a random order each pick, so walkers that survive
  # the horizon and walkers that step far before falling both stay parents. Planar at half the
  # budget against the plain runs at 50 000 walks (scripts/at_budget.py), seeds 3-5 (where
  # the plain runs stalled): it lost diversity and ended below them on all three.
  "scratch-planar-lexobj|configs/scratch-planar.toml|3 4 5|gp.max_evaluations=50000 gp.selection={method=\"lexicase\",over=[\"fitness\",\"time\",\"forward_steps\",\"distance\"]} $NO_RESTART"
  # Robustness asked of the best only (gp.case_top): the 5 best groups of each generation
  # also walk at 0.25 ms and with RK4 and score their worst walk (issue 14: a gait must not
  # depend on the integrator's error), at a few walks per generation.
  "scratch-planar-robust|configs/scratch-planar.toml|1 2 3 4 5|problem.cases=[{dt=0.00025},{integrator=\"rk4\"}] gp.case_fitness=\"min\" gp.case_top=5 $NO_RESTART"
  "scratchoff-all-on|configs/scratch-planar.toml|1 2 3|gp.max_evaluations=50000 $NO_RESTART"
  "scratchoff-symmetric|configs/scratch-planar.toml|1 2 3|gp.max_evaluations=50000 problem.symmetric=false $NO_RESTART"
  "scratchoff-adaptive|configs/scratch-planar.toml|1 2 3|gp.max_evaluations=50000 gp.adaptive_terminals.rate=1e-9 $NO_RESTART"
  "scratchoff-exclude-constant|configs/scratch-planar.toml|1 2 3|gp.max_evaluations=50000 problem.exclude_constant_sensors=false $NO_RESTART"
  "scratchoff-memetic|configs/scratch-planar.toml|1 2 3|gp.max_evaluations=50000 gp.memetic.groups=0 gp.memetic.explore=0 gp.memetic.explore_first=0 $NO_RESTART"
  "scratchoff-lexicase-on|configs/scratch-planar.toml|1 2 3|gp.max_evaluations=50000 gp.selection={method=\"lexicase\"} problem.cases=[{forward_speed=0.8},{forward_speed=1.2}] $NO_RESTART"
  # The paper's selection (greedy over-selection, configs/paper.toml) in place of tournament.
  "scratchoff-overselect|configs/scratch-planar.toml|1 2 3|gp.max_evaluations=50000 gp.selection={method=\"overselect_koza\",proportion=0.8} $NO_RESTART"
  # The trunk's world orientation r5 (the paper's r_5) out of the terminal set.
  "scratchoff-trunk-terminals|configs/scratch-planar.toml|1 2 3|gp.max_evaluations=50000 problem.trunk_terminals=false $NO_RESTART"
  # Weaker selection pressure: tournaments of 4 instead of 7 (every stronger or narrower
  # selection measured, over-selection and lexicase, did worse than 7).
  "scratch-planar-t4|configs/scratch-planar.toml|1 2 3 4 5|gp.max_evaluations=50000 gp.selection={method=\"tournament\",size=4} $NO_RESTART"
  # The island model (gp.islands): 4 islands of 75 that select and keep elites apart, the 2
  # best of each copied to the next island along a ring every 10 generations, so a lineage
  # stuck on a gait that cannot last (the 4 s / 8 s stalls) does not take the others with it.
  "scratch-planar-islands|configs/scratch-planar.toml|1 2 3 4 5|gp.islands={count=4,every=10,migrants=2} $NO_RESTART"
  # More memetic tuning, the mechanism whose absence costs most after symmetry: CMA-ES on the
  # 2 best groups instead of 1, and the gain sweep on 8 random groups per generation instead
  # of 4 (about 126 tuning walks per generation instead of 63).
  "scratch-planar-memetic2|configs/scratch-planar.toml|1 2 3 4 5|gp.memetic.groups=2 gp.memetic.explore=8 $NO_RESTART"
  # Restarts (gp.restart): an attempt whose horizon has not reached 8 s after 50 000 walks
  # starts again from a new random population (every 20 s walker of 36 earlier planar runs had
  # reached 8 s by 42 300 walks; none of the runs without it by 45 000 found one). Before the
  # rule fires the run is the plain one, so seeds 1-3 (8 s at 24 724, 35 276, 44 943 walks)
  # are scratch-planar's runs.
  "scratch-planar-restart|configs/scratch-planar.toml|4 5 1 2 3 6 7 8|gp.restart={walks=50000,horizon=8.0}"
  # Restarts keyed to the 12 s horizon: an attempt that has not reached 12 s after 40 000
  # walks starts again. Of 12 earlier planar runs that found a 20 s walker, 10 had reached
  # 12 s by 40 000 walks (the other two at 57 400 and 57 500); of the runs that had not, few
  # found one later. Seeds 1, 2 and 7 reach 12 s before 40 000 walks, so they are the plain runs.
  # This is now configs/scratch-planar.toml's own rule, so the runs take the config as it is.
  "scratch-planar-restart12|configs/scratch-planar.toml|3 4 5 6 8 1 2 9 10 11 12 13 14 15 16 17|"
  # 3D never reaches the 8 s horizon (its bests fall at 1.7-3.7 s) and gains little after its
  # first 40 000 walks, so this rule makes three attempts of about 33 000 walks each; the
  # adaptive terminal weights carry over from one attempt to the next.
  "scratch-3d-restart|configs/scratch-3d.toml|1 2 3 4 5|gp.restart={walks=33000,horizon=8.0}"
  # Niches (gp.niches, a MAP-Elites grid inside the population): the best group of each cell
  # over the fraction of the horizon survived (below 1/2, 1/2-3/4, 3/4-1, all of it) x the
  # speed (m/s: below 0.25, 0.25-0.5, 0.5-0.8, 0.8-1.1, 1.1-1.4, above) is kept and is a
  # parent in a fifth of the picks, so a walker that stays up at 0.3 m/s is not lost to the
  # divers that outscore it. On today's config (the 12 s restart rule too), paired with
  # scratch-planar-restart12 seed for seed.
  "scratch-planar-niches|configs/scratch-planar.toml|1 2 3 4 5 6|gp.niches={x={score=\"time\",edges=[0.5,0.75,0.999],per_horizon=true},y={score=\"speed\",edges=[0.25,0.5,0.8,1.1,1.4]},parents=0.2}"
  # The same grid in 3D, where every best falls within 4 s: does keeping the walkers that stay
  # up longest reach 8 steps (target 2) more often than scratch-3d?
  "scratch-3d-niches|configs/scratch-3d.toml|1 2|gp.niches={x={score=\"time\",edges=[0.5,0.75,0.999],per_horizon=true},y={score=\"speed\",edges=[0.25,0.5,0.8,1.1,1.4]},parents=0.2}"
  # Smaller attempts: half the population (150) and the restart rule at half the walks (12 s
  # by 20 000), so the same number of generations per attempt and twice the attempts in the
  # budget. Each attempt of today's config finds a walker about a quarter of the time; does a
  # half-size attempt keep most of that? Paired with scratch-planar-restart12 seed for seed.
  "scratch-planar-pop150|configs/scratch-planar.toml|1 2|gp.population_size=150 gp.restart={walks=20000,horizon=12.0}"
  # Evolved walker parameters (problem.evolved_params), 3D: the start speeds and the lateral
  # oscillators' inhibition and tonic drive (waist roll; both hip rolls, tied) are genes. The
  # hand-designed 3D walker needs a sideways start speed and lateral units that do not
  # oscillate (w below 1 + tau/tau'); the model's defaults (0.3 m/s, no sideways speed, every
  # oscillator at 1 Hz) give it neither. Paired with scratch-3d seed for seed.
  "scratch-3d-params|configs/scratch-3d.toml|1 2|problem.evolved_params=[{path=\"initial.forward_speed\",min=0.0,max=1.5},{path=\"initial.lateral_speed\",min=-0.3,max=0.3},{path=\"neural.oscillators.9.w+neural.oscillators.10.w\",min=0.5,max=2.5},{path=\"neural.oscillators.9.u0+neural.oscillators.10.u0\",min=0.0,max=8.0},{path=\"neural.oscillators.8.w\",min=0.5,max=2.5},{path=\"neural.oscillators.8.u0\",min=0.0,max=8.0}]"
  # Planar, the start speed alone as a gene (0-1.5 m/s): a walker that starts at its own
  # speed need not find a gait that accelerates from 0.3 m/s. Paired with
  # scratch-planar-restart12 seed for seed.
  "scratch-planar-params|configs/scratch-planar.toml|1 2 3 4 5 6 7 8|problem.evolved_params=[{path=\"initial.forward_speed\",min=0.0,max=1.5}]"
  # Upright: a walk ends as a fall once the upper torso leans more than 0.6 rad (34 deg) from
  # the vertical, not 1 rad. The evolved 3D bests thrash, the trunk swinging 0.5-0.8 rad in
  # roll and pitch within 0.3 s before they fall at 1.7-2.8 s; the hand-designed walkers lean at
  # most 0.39 (3D) and 0.50 rad (planar) in 20 s. Does a search that cannot use the thrash
  # find balance? Paired with scratch-3d seed for seed. A walker that passes this rule passes
  # the default one, so the issue's check (default rules) is unchanged.
  "scratch-3d-upright|configs/scratch-3d.toml|1 2 3 4 5|walk.fall.max_trunk_tilt=0.6"
  # The same rule planar, where the 20 s walkers found stoop (trunk lean 0.6-0.76 rad on
  # average, up to the 1 rad rule): can the search find upright walkers? Paired with
  # scratch-planar-restart12.
  "scratch-planar-upright|configs/scratch-planar.toml|1 2|walk.fall.max_trunk_tilt=0.6"
  # Level: a walk ends as a fall once the pelvis rolls more than 0.35 rad (20 deg) either way
  # (walk.fall.max_pelvis_roll, off by default). The evolved 3D bests waddle, the pelvis
  # rolling +-0.5-0.6 rad; the hand-designed 3D walker stays within 0.21 (it walks 20 s
  # under a 0.3 rule). Paired with scratch-3d; seeds 1-2 were stopped at about 50 000 walks
  # (at 2 steps each, against 5 and 5); --resume continues them.
  "scratch-3d-level|configs/scratch-3d.toml|1 2|walk.fall.max_pelvis_roll=0.35"
  # The alternating neural start as a gene (initial.alternate, 0-1): with the default network
  # (no inter-oscillator connections) and the standard start (every flexor excited alike)
  # all twelve oscillators run in phase, both legs flexing together; at 1 the left leg's
  # sagittal oscillators and the right shoulder's start half a cycle out. The search sets it.
  # Paired with scratch-3d and scratch-planar-restart12.
  "scratch-3d-alternate|configs/scratch-3d.toml|1 2 3 4 5|problem.evolved_params=[{path=\"initial.alternate\",min=0.0,max=1.0}]"
  "scratch-planar-alternate|configs/scratch-planar.toml|1 2|problem.evolved_params=[{path=\"initial.alternate\",min=0.0,max=1.0}]"
  # The lateral oscillators' constants as genes (waist roll, and the hip-roll pair tied), with
  # no start-speed gene (scratch-3d-params had both and spent the speeds on momentum). The
  # hand-designed 3D walker's lateral units do not oscillate (w below 1 + tau/tau'); the
  # default ones do, at full amplitude.
  "scratch-3d-lateral|configs/scratch-3d.toml|1 2 3 4 5 6|$LATERAL"
  # Taga's coupling (the paper's ref. [10]) as structure, its weights evolved: left and right
  # hip neurons of the same type inhibit each other, each hip's neurons inhibit its own knee's
  # and ankle's; three genes in [-2, 0] (0 is no connection), mirrored pairs tied, plus the
  # alternating start as in scratch-3d-alternate, the run it is compared with.
  "scratch-3d-coupled|configs/scratch-3d.toml|1 2 3 4 5 6|$TAGA $COUPLED"
  # Both: Taga's coupling with its weights, the alternating start and the lateral constants.
  "scratch-3d-both|configs/scratch-3d.toml|1 2 3 4 5|$TAGA $BOTH"
  # The coupled runs with the score restart above. Seeds 1 and 4 are not run: their first
  # attempts pass the bar (5.0 and 4.8 forward steps by 25 000 walks), so the rule never fires
  # and they are the coupled runs walk for walk (a rule that never fires is the run without
  # one, tested in gp-core).
  "scratch-3d-coupled-restart|configs/scratch-3d.toml|2 3 5|$TAGA $COUPLED $RESTART4"
  # 2026-12-25, sixth session: the fading aids (experiments/README.md, "A fading harness").
  "scratch-3d-lock|configs/scratch-3d.toml|1 2|$LOCK"
  "scratch-3d-harness|configs/scratch-3d.toml|1 2 3 4 5|$HARNESS"
  # The same with the horizon (and so the aid) in 2 s steps; at half strength; with the aid
  # charged (`walk.objective.aid`, per N m of mean aid over the horizon).
  "scratch-3d-harness-fine|configs/scratch-3d.toml|1|$HARNESS problem.horizon.step=2.0"
  "scratch-3d-harness-half|configs/scratch-3d.toml|1|$HALF problem.horizon.step=2.0"
  "scratch-3d-harness-charged|configs/scratch-3d.toml|1|$HARNESS problem.horizon.step=2.0 walk.objective.aid=0.1"
)

one() {
  local name=$1 cfg=$2 seed=$3 sets=$4
  local out=experiments/$name/seed$seed
  if [ -f "$out/run.json" ] && grep -q '"result"' "$out/run.json"; then
    echo "$out: done"
    return
  fi
  local args=()
  for s in $sets; do args+=(--set "$s"); done
  if [ -f "$out/checkpoint.bin" ]; then
    echo "$out: resuming"
    $B evolve --resume "$out" --threads 1 >"$out.log" 2>&1
  else
    rm -rf "$out"
    mkdir -p "$(dirname "$out")"
    echo "$out: starting"
    $B evolve --config "$cfg" --seed "$seed" --out "$out" --threads 1 "${args[@]}" >"$out.log" 2>&1
  fi
  tail -n 1 "$out.log"
}

# Does run NAME match filter F: "=NAME" exactly, anything else as a prefix ("" matches all).
matches() {
  case "$2" in
    =*) [ "$1" = "${2#=}" ] ;;
    *) case "$1" in "$2"*) return 0 ;; *) return 1 ;; esac ;;
  esac
}

read -ra filters <<<"$FILTERS"
[ ${#filters[@]} -gt 0 ] || filters=("")
declare -A started=()  # a run two filters match starts once
for spec in "${filters[@]}"; do
  filter=${spec%%:*}
  only=""
  [ "$filter" = "$spec" ] || only=",${spec#*:},"
  for r in "${RUNS[@]}"; do
    IFS='|' read -r name cfg seeds sets <<<"$r"
    matches "$name" "$filter" || continue
    for seed in $seeds; do
      [ -z "$only" ] || [[ "$only" == *",$seed,"* ]] || continue
      [ -z "${started[$name/$seed]:-}" ] || continue
      started[$name/$seed]=1
      one "$name" "$cfg" "$seed" "$sets" &
      while [ "$(jobs -rp | wc -l)" -ge "$JOBS" ]; do sleep 1; done
    done
  done
done
wait
# TABLES=0 leaves the tables alone (a driver that calls this once per run writes them at its end).
if [ "${TABLES:-1}" != 0 ]; then
  python3 scripts/experiments_table.py
  python3 scripts/scratch_table.py
fi
