#!/usr/bin/env python3
"""Tables of experiments/README.md from the run folders of scripts/experiments.sh.

For each run folder experiments/<name>/seed<N>/: walks to 8 steps (run.json's result: the walks
simulated, tuning included, until the first best walk with at least 8 counted steps and 4 m),
and the final best controller walked again by `evobiped simulate --stop-after-steps 8` (the
check the issue names): distance, steps, speed, time survived; wall time from timings.jsonl
(this machine, one thread per run, two runs at a time). Prints Markdown to stdout and writes
experiments/tables.md.
"""
import json
import pathlib
import statistics
import subprocess
import sys
import tomllib

ROOT = pathlib.Path(__file__).resolve().parent.parent
EXP = ROOT / "experiments"
BIN = ROOT / "target" / "release" / "evobiped"


def run_row(d):
    res = json.loads((d / "run.json").read_text()).get("result")
    if res is None:
        return None
    cfg = tomllib.loads((d / "config.toml").read_text())
    body = cfg["problem"]["body"]
    out = subprocess.run(
        [str(BIN), "simulate", "--controller", str(d / "best.ctl"), "--body", body,
         "--stop-after-steps", "8", "--json"],
        capture_output=True, text=True, check=True)
    w = json.loads(out.stdout)
    wall = 0.0
    t = d / "timings.jsonl"
    if t.exists():
        for line in t.read_text().splitlines():
            j = json.loads(line)
            wall += j.get("seconds", 0.0) + j.get("save_seconds", 0.0)
    f0 = next((l[len("# f0 = "):] for l in (d / "best.ctl").read_text().splitlines()
               if l.startswith("# f0 = ")), "")
    return {
        "seed": int(d.name.removeprefix("seed")),
        "body": body,
        "walks_to_8": res["walks_to_8_steps"],
        "walks_total": res["walks_total"],
        "distance": w["distance"],
        "steps": w["steps"],
        "speed": w["speed"],
        "time": w["time"],
        "end": w["end"]["reason"] if isinstance(w["end"], dict) else w["end"],
        "wall": wall,
        "f0": f0,
        "ok": w["steps"] >= 8 and w["distance"] >= 4.0,
    }


def main():
    groups = {}
    for d in sorted(EXP.glob("*/seed*")):
        if d.parent.name.startswith("scratch"):
            continue  # scripts/scratch_table.py
        if not d.is_dir():
            continue
        r = run_row(d)
        if r is not None:
            groups.setdefault(d.parent.name, []).append(r)
    lines = []
    for name in ["waist-only", "waist-only-3d", "quick"]:
        rows = sorted(groups.get(name, []), key=lambda r: r["seed"])
        if not rows:
            continue
        lines.append(f"### {name}\n")
        lines.append("| seed | walks to 8 steps | walks in all | best: distance (m) | steps | speed (m/s) | time (s) | end | 8 steps and 4 m | wall (s) |")
        lines.append("|---|---|---|---|---|---|---|---|---|---|")
        for r in rows:
            lines.append(
                f"| {r['seed']} | {r['walks_to_8'] if r['walks_to_8'] is not None else 'never'} | {r['walks_total']} | "
                f"{r['distance']:.2f} | {r['steps']} | {r['speed']:.2f} | {r['time']:.2f} | {r['end']} | "
                f"{'yes' if r['ok'] else 'no'} | {r['wall']:.0f} |")
        n_ok = sum(r["ok"] for r in rows)
        lines.append(f"\n{n_ok} of {len(rows)} seeds reach 8 steps and 4 m.\n")
    for body, base, prefix in [("planar", "waist-only", "off-"), ("3D", "waist-only-3d", "off3d-")]:
        variants = sorted(n for n in groups if n.startswith(prefix))
        if not variants:
            continue
        lines.append(f"### Each mechanism switched off (waist-only, {body})\n")
        lines.append("| variant | seeds reaching 8 steps and 4 m within the budget | median walks to 8 steps (those that did) | walks to 8 steps per seed (1, 2, 3) |")
        lines.append("|---|---|---|---|")
        for name in [base] + variants:
            rows = sorted(groups.get(name, []), key=lambda r: r["seed"])
            if name == base:
                rows = [r for r in rows if r["seed"] <= 3]
            if not rows:
                continue
            hit = [r["walks_to_8"] for r in rows if r["walks_to_8"] is not None]
            med = f"{statistics.median(hit):.0f}" if hit else "-"
            per = ", ".join(str(r["walks_to_8"]) if r["walks_to_8"] is not None else "never" for r in rows)
            label = "all on (seeds 1-3)" if name == base else name.removeprefix(prefix) + " off"
            lines.append(f"| {label} | {len(hit)} of {len(rows)} | {med} | {per} |")
        lines.append("")
    lines.append("### Evolved waist networks (simplified f0 of each best.ctl)\n")
    for name in ["waist-only", "waist-only-3d"]:
        for r in sorted(groups.get(name, []), key=lambda r: r["seed"]):
            lines.append(f"- {name} seed {r['seed']}: `f0 = {r['f0']}`")
    text = "\n".join(lines) + "\n"
    (EXP / "tables.md").write_text(text)
    sys.stdout.write(text)


if __name__ == "__main__":
    main()
