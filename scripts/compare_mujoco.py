#!/usr/bin/env python3
"""Cross-check biped-sim's forward dynamics against MuJoCo (not part of CI).

Builds the MJCF of the body with the example binary `mjcf_tool` (crates/biped-sim/examples),
draws N random airborne states (random qpos including a random unit quaternion, hinge angles in
[-1.3, 1.3] rad by default, qvel, qfrc),
computes qacc with biped-sim (`mjcf_tool forward`, no contact, no passive elements) and with
mujoco.mj_forward, and prints the worst relative error
max_i |qacc_ours - qacc_mj|_inf / max(|qacc_mj|_inf, 1).

Setup once:  python3 -m venv /tmp/mjvenv && /tmp/mjvenv/bin/pip install mujoco numpy
Run:         /tmp/mjvenv/bin/python scripts/compare_mujoco.py [--n 2000] [--planar] [--seed 1] [--cli]
(--cli goes through `evobiped model --mjcf FILE` and `evobiped forward --batch` instead.)
Exit status 1 if the worst relative error exceeds --tol (default 1e-9).
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

import mujoco
import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def tool(args, **kw):
    cmd = ["cargo", "run", "--quiet", "--release", "-p", "biped-sim", "--example", "mjcf_tool", "--"] + args
    return subprocess.run(cmd, cwd=ROOT, check=True, **kw)


def cli(args, **kw):
    cmd = ["cargo", "run", "--quiet", "--release", "-p", "evobiped", "--"] + args
    return subprocess.run(cmd, cwd=ROOT, check=True, **kw)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--n", type=int, default=2000)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--planar", action="store_true")
    ap.add_argument("--cli", action="store_true",
                    help="use `evobiped model --mjcf` and `evobiped forward --batch` instead of the example")
    ap.add_argument("--tol", type=float, default=1e-9)
    # Hinge angles are drawn in [-A, A]. Three hinges in sequence are singular (gimbal lock) when
    # the middle angle is +-pi/2: the mass matrix loses rank there and qacc grows without bound
    # in both engines, so A < pi/2 keeps the comparison about the dynamics, not conditioning.
    ap.add_argument("--angle-range", type=float, default=1.3)
    a = ap.parse_args()
    extra = ["--planar"] if a.planar else []

    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "body.xml")
        if a.cli:
            cli(["model", "--mjcf", path] + (["--body", "planar"] if a.planar else []))
        else:
            tool(["mjcf", path] + extra)
        m = mujoco.MjModel.from_xml_path(path)
    d = mujoco.MjData(m)
    free = m.jnt_type[0] == mujoco.mjtJoint.mjJNT_FREE
    rng = np.random.default_rng(a.seed)
    states = []
    for _ in range(a.n):
        qpos = np.zeros(m.nq)
        off = 0
        if free:
            qpos[0:3] = rng.normal(0, 1, 3)
            q = rng.normal(0, 1, 4)
            qpos[3:7] = q / np.linalg.norm(q)
            off = 7
        qpos[off:] = rng.uniform(-a.angle_range, a.angle_range, m.nq - off)
        qvel = rng.normal(0, 2, m.nv)
        qfrc = rng.normal(0, 20, m.nv)
        states.append((qpos, qvel, qfrc))

    lines = "".join(
        json.dumps({"qpos": s[0].tolist(), "qvel": s[1].tolist(), "qfrc": s[2].tolist()}) + "\n"
        for s in states
    )
    if a.cli:
        fwd = ["forward", "--batch", "--no-contact", "--no-passive"] + (["--body", "planar"] if a.planar else [])
        out = cli(fwd, input=lines, capture_output=True, text=True).stdout.splitlines()
    else:
        out = tool(["forward"] + extra, input=lines, capture_output=True, text=True).stdout.splitlines()
    assert len(out) == len(states), f"expected {len(states)} answers, got {len(out)}"

    worst, worst_i, worst_abs = 0.0, -1, 0.0
    for i, ((qpos, qvel, qfrc), line) in enumerate(zip(states, out)):
        ans = json.loads(line)
        if "qacc" not in ans:
            sys.exit(f"state {i}: biped-sim error: {ans}")
        ours = np.array(ans["qacc"])
        d.qpos[:] = qpos
        d.qvel[:] = qvel
        d.qfrc_applied[:] = qfrc
        mujoco.mj_forward(m, d)
        ref = d.qacc.copy()
        err = np.max(np.abs(ours - ref))
        rel = err / max(np.max(np.abs(ref)), 1.0)
        if rel > worst:
            worst, worst_i, worst_abs = rel, i, err
    kind = "planar" if a.planar else "3d"
    print(f"model {kind}: nq={m.nq} nv={m.nv} states={a.n} mujoco={mujoco.__version__}")
    print(f"hinge angles in [-{a.angle_range}, {a.angle_range}] rad, qvel ~ N(0, 2), qfrc ~ N(0, 20)")
    print(f"worst relative error {worst:.3e} (state {worst_i}, abs {worst_abs:.3e})")
    sys.exit(0 if worst <= a.tol else 1)


if __name__ == "__main__":
    main()
