#!/usr/bin/env python3
"""Runs compared at equal walk budgets (issue 16's on/off measurements): for every run folder
experiments/NAME/seed<N>/ whose NAME starts with one of the given prefixes, the best group of
the last generation that ended within each budget (stats.jsonl's `walks_total`, every case and
tuning walk counted): its fitness is not comparable across objectives, so the table shows
what the walk did: counted forward steps, time survived (s), distance (m) and the horizon.
A run that has not spent a budget yet shows "-" there. Reads only stats.jsonl.

    python3 scripts/at_budget.py scratch-3d scratch-3d-survival --budgets 25000 50000 100000
"""
import argparse
import json
import pathlib

EXP = pathlib.Path(__file__).resolve().parent.parent / "experiments"


def at(stats, budget):
    """The last generation's line with walks_total <= budget, if the run went past budget."""
    last = None
    for g in stats:
        if g["walks_total"] > budget:
            return last
        last = g
    # The run stopped at or before the budget: it counts only if it spent it (a finished run
    # stops just past its budget, so an unfinished one that has not reached it is "-").
    return None


def cell(g):
    if g is None:
        return "-"
    b = g["best_scores"]
    return "%.0f st, %.1f s, %.1f m (h %.0f)" % (
        g.get("best_forward_steps", 0.0), b.get("time", 0.0), b.get("distance", 0.0),
        g.get("horizon", 0.0))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("prefixes", nargs="+")
    ap.add_argument("--budgets", nargs="+", type=int, default=[25000, 50000, 100000])
    a = ap.parse_args()
    print("| run | seed | " + " | ".join("at %d walks" % b for b in a.budgets) + " |")
    print("|---|---|" + "---|" * len(a.budgets))
    for prefix in a.prefixes:
        d = EXP / prefix
        if not d.is_dir():
            continue
        seeds = sorted((p for p in d.glob("seed*") if p.is_dir() and (p / "stats.jsonl").exists()),
                       key=lambda p: int(p.name.removeprefix("seed")))
        for s in seeds:
            stats = [json.loads(l) for l in (s / "stats.jsonl").read_text().splitlines() if l]
            cells = [cell(at(stats, b)) for b in a.budgets]
            print("| %s | %s | %s |" % (prefix, s.name.removeprefix("seed"), " | ".join(cells)))


if __name__ == "__main__":
    main()
