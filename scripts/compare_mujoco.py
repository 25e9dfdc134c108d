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

Timing:      /tmp/mjvenv/bin/python scripts/compare_mujoco.py --bench [--steps 20000]
exports the 3D body with `evobiped model --mjcf FILE --contacts` (the 8 foot points as collision
spheres on a floor), times MuJoCo's physics-only step (Euler, 0.5 ms, `mj_step` with `nstep` so
the loop runs inside C) standing on them, with contact and with contact off, interleaved with
`evobiped bench --json` in the same command, and prints the ratios (best of 5 each; the issue 15
targets: body step 10x, walking step 8x faster than MuJoCo's step with contacts).
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

import mujoco
import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def tool(args, **kw):
    cmd = ["cargo", "run", "--quiet", "--release", "-p", "biped-sim", "--example", "mjcf_tool", "--"] + args
    return subprocess.run(cmd, cwd=ROOT, check=True, **kw)


def cli(args, **kw):
    cmd = ["cargo", "run", "--quiet", "--release", "-p", "evobiped", "--"] + args
    return subprocess.run(cmd, cwd=ROOT, check=True, **kw)


def mujoco_step_us(m, steps, block=200):
    """Best of 5: microseconds per mj_step standing on the foot spheres. The unactuated body
    would fall, so the state goes back to the standing one every `block` steps (0.1 s), which
    keeps all 8 spheres on the floor; returns (us per step, mean contacts)."""
    d = mujoco.MjData(m)
    mujoco.mj_forward(m, d)
    feet = [g for g in range(m.ngeom) if m.geom_type[g] == mujoco.mjtGeom.mjGEOM_SPHERE and m.geom_contype[g] == 1]
    low = min(d.geom_xpos[g][2] - m.geom_size[g][0] for g in feet) if feet else 0.0
    qpos0 = d.qpos.copy()
    qpos0[2] -= low + 0.001  # 1 mm into the floor
    best, ncon, nblocks = float("inf"), 0, max(steps // block, 1)
    for _ in range(5):
        t = 0.0
        for _ in range(nblocks):
            mujoco.mj_resetData(m, d)
            d.qpos[:] = qpos0
            t0 = time.perf_counter()
            mujoco.mj_step(m, d, nstep=block)
            t += time.perf_counter() - t0
            ncon += d.ncon
        best = min(best, t * 1e6 / (nblocks * block))
    return best, ncon / (5 * nblocks)


def bench(a):
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "body.xml")
        cli(["model", "--mjcf", path, "--contacts"])
        m = mujoco.MjModel.from_xml_path(path)
    m_off = m  # the same model, contact disabled through the option flag
    results, ours = [], None
    for rep in range(2):
        m.opt.disableflags &= ~int(mujoco.mjtDisableBit.mjDSBL_CONTACT)
        with_c, ncon = mujoco_step_us(m, a.steps)
        m_off.opt.disableflags |= int(mujoco.mjtDisableBit.mjDSBL_CONTACT)
        no_c, _ = mujoco_step_us(m_off, a.steps)
        results.append((with_c, no_c, ncon))
        if rep == 0:
            out = cli(["bench", "--json", "--steps", str(a.steps)], capture_output=True, text=True).stdout
            ours = json.loads(out)
    with_c = min(r[0] for r in results)
    no_c = min(r[1] for r in results)
    ncon = results[0][2]
    print(f"mujoco {mujoco.__version__}: step with contact {with_c:.3f} us ({ncon:.1f} contacts), contact off {no_c:.3f} us")
    print(f"evobiped: body step {ours['us_per_step']:.3f} us, walking step {ours['walk_us_per_step']:.3f} us, "
          f"with {ours['feedback_nodes_1000']} nodes {ours['walk_us_per_step_1000_nodes']:.3f} us, "
          f"feedback {ours['feedback_ns_per_node']:.3f} ns/node")
    print(f"ratio mujoco / body step:    {with_c / ours['us_per_step']:.2f}x (target 10)")
    print(f"ratio mujoco / walking step: {with_c / ours['walk_us_per_step']:.2f}x (target 8)")
    print(json.dumps({"mujoco_us_per_step": with_c, "mujoco_us_per_step_no_contact": no_c,
                      "mujoco_contacts": ncon, "ratio_body": with_c / ours["us_per_step"],
                      "ratio_walk": with_c / ours["walk_us_per_step"], "evobiped": ours}))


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
    ap.add_argument("--bench", action="store_true",
                    help="time MuJoCo's step with the foot contacts against `evobiped bench` and print the ratios")
    ap.add_argument("--steps", type=int, default=20000, help="steps timed per measurement (--bench)")
    a = ap.parse_args()
    if a.bench:
        return bench(a)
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
