#!/usr/bin/env python3
"""The scratch tables of experiments/README.md (issue 16) from the run folders
experiments/scratch-*/seed<N>/ of `evobiped evolve --config configs/scratch-*.toml`.

Per run: walks to 8 steps and to 20 s (run.json's result: every walk simulated until the first
generation whose best reached it, tuning walks included), the walks spent in all, and the final
best controller walked again as the issue checks it (`evobiped simulate --seconds 20
--stop-after-steps 0 --unaided`, so a fading aid the file still carries is off): distance, counted steps, speed, stride period, time survived, why it
ended, the time it survives at dt 0.25 ms and with RK4, and the upper torso's mean and largest lean from the
vertical (posture: people walk nearly upright); wall time from timings.jsonl (this 2-core machine, one thread per run, two runs at a
time). With a fading balance aid (`[problem.horizon] assist`) the final best is `unaided.ctl`
where the run left one (the latest full-length generation's best group: best.ctl, the best
fitness of the run, is then often an aided walker), marked in the seed column. Prints Markdown
to stdout and writes experiments/scratch-tables.md.

    python3 scripts/scratch_table.py [NAME_PREFIX]
"""
import json
import pathlib
import subprocess
import sys
import tomllib

from target import is_target_walk

ROOT = pathlib.Path(__file__).resolve().parent.parent
EXP = ROOT / "experiments"
BIN = ROOT / "target" / "release" / "evobiped"


def row(d):
    run = json.loads((d / "run.json").read_text())
    res = run.get("result") or {}
    cfg = tomllib.loads((d / "config.toml").read_text())
    body = cfg["problem"]["body"]
    ctl = d / "unaided.ctl" if (d / "unaided.ctl").exists() else d / "best.ctl"
    out = subprocess.run(
        [str(BIN), "simulate", "--controller", str(ctl), "--body", body,
         "--seconds", "20", "--stop-after-steps", "0", "--unaided", "--json"],
        capture_output=True, text=True, check=True)
    w = json.loads(out.stdout)
    # The same walk at half the time step and with RK4 (issue 14: a gait must not depend on
    # the integrator): the time survived.
    other = []
    for extra in (["--dt", "0.00025"], ["--integrator", "rk4"]):
        o = subprocess.run(
            [str(BIN), "simulate", "--controller", str(ctl), "--body", body,
             "--seconds", "20", "--stop-after-steps", "0", "--unaided", "--json", *extra],
            capture_output=True, text=True, check=True)
        other.append(json.loads(o.stdout)["time"])
    wall = 0.0
    walks = None
    t = d / "timings.jsonl"
    if t.exists():
        for line in t.read_text().splitlines():
            j = json.loads(line)
            wall += j.get("seconds", 0.0) + j.get("save_seconds", 0.0)
    # run.json's walks_to_20_s counts any best walk that lasted 20 s, standing still included
    # (seed 3 of scratch-planar stood for 20 s after 3 977 walks); the target is a walk
    # of 20 s at 0.8-1.4 m/s, read here from the generations' best walks.
    to20walk = None
    for line in (d / "stats.jsonl").read_text().splitlines():
        g = json.loads(line)
        walks = g.get("walks_total", walks)
        b = g.get("best_scores", {})
        if to20walk is None and is_target_walk(b):
            to20walk = g["walks_total"]
    end = w["end"]
    return {
        "seed": int(d.name.removeprefix("seed")),
        "file": ctl.name,
        "finished": "result" in run,
        "to8": res.get("walks_to_8_steps"),
        "to20": res.get("walks_to_20_s"),
        "to20walk": to20walk,
        "walks": res.get("walks_total", walks),
        "distance": w["distance"],
        "steps": w["steps"],
        "speed": w["speed"],
        "stride": w["stride_period"],
        "time": w["time"],
        "end": end.get("detail", end.get("reason")) if isinstance(end, dict) else end,
        "wall": wall,
        "other": other,
        "lean": (w["trunk_lean_mean"], w["trunk_lean_max"]),
    }


def fmt(v, spec="{:.2f}"):
    return "-" if v is None else spec.format(v)


def main():
    prefix = sys.argv[1] if len(sys.argv) > 1 else "scratch"
    lines = []
    for cfg_dir in sorted(EXP.glob(prefix + "*")):
        runs = sorted((p for p in cfg_dir.glob("seed*") if p.is_dir()), key=lambda p: int(p.name.removeprefix("seed")))
        rows = [row(d) for d in runs if (d / "run.json").exists() and (d / "best.ctl").exists()]
        if not rows:
            continue
        lines.append(f"### {cfg_dir.name}\n")
        lines.append("| seed | walks to 8 steps and 4 m | walks to 20 s (any speed) | walks to 20 s at 0.8-1.4 m/s | walks spent | distance (m) | steps "
                     "| speed (m/s) | stride period (s) | time survived (s) | end | survived at 0.25 ms / RK4 (s) "
                     "| trunk lean mean / max (rad) | wall (min) |")
        lines.append("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
        for r in rows:
            spent = fmt(r["walks"], "{}") + ("" if r["finished"] else " (running)")
            lines.append(
                f"| {r['seed']}{'' if r['file'] == 'best.ctl' else ' (' + r['file'] + ')'} "
                f"| {fmt(r['to8'], '{}')} | {fmt(r['to20'], '{}')} "
                f"| {fmt(r['to20walk'], '{}')} | {spent} "
                f"| {r['distance']:.2f} | {r['steps']} | {r['speed']:.2f} | {r['stride']:.2f} "
                f"| {r['time']:.2f} | {r['end']} | {r['other'][0]:.2f} / {r['other'][1]:.2f} "
                f"| {r['lean'][0]:.2f} / {r['lean'][1]:.2f} | {r['wall'] / 60:.1f} |")
        n20 = sum(1 for r in rows if r["time"] >= 20.0 - 1e-9 and 0.8 <= r["speed"] <= 1.4)
        n8 = sum(1 for r in rows if r["steps"] >= 8)
        lines.append(f"\nFinal best walks 20 s at 0.8-1.4 m/s: {n20} of {len(rows)}; "
                     f"at least 8 counted steps: {n8} of {len(rows)}.\n")
    text = "\n".join(lines)
    print(text)
    (EXP / "scratch-tables.md").write_text(text + "\n")


if __name__ == "__main__":
    main()
