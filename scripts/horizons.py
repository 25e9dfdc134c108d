#!/usr/bin/env python3
"""When each run first reached each walk horizon, and whether it found a 20 s walker: the data
behind a restart rule (`gp.restart = { walks, horizon }`).

    python3 scripts/horizons.py                      # every experiments/scratch-planar*/seed*
    python3 scripts/horizons.py scratch-planar scratchoff-memetic ...   # these run groups
    python3 scripts/horizons.py --rule 40000 12      # also: which runs that rule would restart

Reads each run's stats.jsonl (one line per generation). A run "found a 20 s walker" when a
generation's best walked 20 s without falling at 0.8-1.4 m/s (issue 16's target,
scripts/target.py, as scripts/scratch_table.py reads it); its walks
count is the `evaluations_total` of that generation. With --rule W H it prints, of the runs that found a
20 s walker, how many had reached horizon H by W walks (those the rule leaves alone), and of the
runs that had not, how many found one later (those the rule would have given up on too soon).
"""
import argparse
import glob
import json
import os
import sys

from target import is_target_walk

HORIZONS = (8.0, 12.0, 16.0, 20.0)


def first_reached(path):
    """(walks at which each horizon was first reached, walks to a 20 s walker or None, walks
    spent, restarts seen)."""
    reached = {}
    found = None
    last = None
    restarts = 0
    previous = None
    previous_best = None
    with open(path) as f:
        for n, line in enumerate(f, 1):
            try:
                s = json.loads(line)
            except json.JSONDecodeError as e:
                sys.exit(f"{path}:{n}: not JSON ({e})")
            h = s.get("horizon_s", s.get("horizon")) or 0.0
            # A restart puts the horizon back to its start, and its new random population's
            # best is below the last one's (with elitism the best never falls at one horizon).
            best = s.get("best_fitness")
            if previous is not None and (
                h < previous or (h == previous and best is not None and previous_best is not None and best < previous_best)
            ):
                restarts += 1
            previous, previous_best = h, best
            for target in HORIZONS:
                if h >= target and target not in reached:
                    reached[target] = s["evaluations_total"]
            b = s.get("best_scores", {})
            if found is None and is_target_walk(b):
                found = s["evaluations_total"]
            last = s
    if last is None:
        sys.exit(f"{path}: empty")
    return reached, found, last["evaluations_total"], restarts


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("groups", nargs="*", help="run groups under experiments/ (default: every scratch-planar*)")
    ap.add_argument("--rule", nargs=2, type=float, metavar=("WALKS", "HORIZON"))
    args = ap.parse_args()
    root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "experiments")
    if args.groups:
        paths = []
        for g in args.groups:
            found = sorted(glob.glob(os.path.join(root, g, "seed*", "stats.jsonl")))
            if not found:
                sys.exit(f"experiments/{g}: no seed*/stats.jsonl")
            paths += found
    else:
        paths = sorted(glob.glob(os.path.join(root, "scratch-planar*", "seed*", "stats.jsonl")))
    print("| run | 8 s | 12 s | 16 s | 20 s walker | walks spent | restarts |")
    print("|---|---|---|---|---|---|---|")
    rows = []
    for p in paths:
        reached, found, spent, restarts = first_reached(p)
        name = os.path.relpath(os.path.dirname(p), root)
        cells = [str(reached.get(h, "-")) for h in HORIZONS[:3]]
        print(f"| {name} | {' | '.join(cells)} | {found if found is not None else '-'} | {spent} | {restarts} |")
        rows.append((name, reached, found, spent, restarts))
    if args.rule:
        walks, horizon = args.rule
        # Only first attempts say what the rule would do: a restarted run's later horizons
        # belong to its second attempt.
        first = [r for r in rows if r[4] == 0]
        wins = [r for r in first if r[2] is not None]
        kept = [r for r in wins if r[1].get(horizon, float("inf")) <= walks]
        below = [r for r in first if r[1].get(horizon, float("inf")) > walks and r[3] >= walks]
        late = [r for r in below if r[2] is not None]
        print()
        print(f"runs without a restart: {len(first)}; with a 20 s walker: {len(wins)}, "
              f"{len(kept)} of them at a {horizon:g} s horizon by {walks:g} walks")
        print(f"runs still below {horizon:g} s at {walks:g} walks: {len(below)}; "
              f"found a 20 s walker later: {len(late)} ({', '.join(r[0] for r in late) or 'none'})")


if __name__ == "__main__":
    main()
