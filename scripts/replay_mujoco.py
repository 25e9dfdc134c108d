#!/usr/bin/env python3
"""Replay a walk in MuJoCo from `evobiped simulate --qpos` (issue 21; not part of CI).

The qpos CSV (`time`, then MuJoCo's qpos order for the MJCF of `evobiped model --mjcf` of the
same body) is replayed kinematically: each row is set as `qpos` and `mj_kinematics` places the
bodies (no dynamics, so the replay is the walk exactly, whatever MuJoCo's own physics would do).

Setup once:  python3 -m venv /tmp/mjvenv && /tmp/mjvenv/bin/pip install mujoco numpy
Files:       evobiped model --body 3d --mjcf body.xml
             evobiped simulate --controller configs/reference-3d.ctl --body 3d \\
                 --qpos walk.qpos.csv --positions walk.pos.csv [--fps 100]
Viewer:      /tmp/mjvenv/bin/python scripts/replay_mujoco.py --mjcf body.xml --qpos walk.qpos.csv
             (MuJoCo's passive viewer, in real time times --speed, looping until closed)
Frames:      ... --render DIR [--width 640 --height 480]: offscreen, one PPM image per frame
             (DIR/frame00000.ppm, ...; needs an offscreen GL, e.g. MUJOCO_GL=egl or osmesa)
Check:       ... --check walk.pos.csv: every body's xpos after mj_kinematics against the
             segment positions the project wrote for the same frames; prints the worst error
             (m) and exits 1 above --tol (default 1e-9).
One command: /tmp/mjvenv/bin/python scripts/replay_mujoco.py --run configs/reference-3d.ctl
             [--body 3d] [--seconds 20] [--fps 100]: builds the three files with the release
             binary (cargo run) in a temporary folder, then checks.
"""
import argparse
import csv
import os
import subprocess
import sys
import tempfile
import time

import mujoco
import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def qpos_names(m):
    """Column names of the qpos CSV for model m, in qpos order (as biped_sim::qpos_names)."""
    names = []
    for j in range(m.njnt):
        name = mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_JOINT, j)
        if m.jnt_type[j] == mujoco.mjtJoint.mjJNT_FREE:
            names += [f"{name}_{c}" for c in ("x", "y", "z", "qw", "qx", "qy", "qz")]
        else:
            names.append(name)
    # Joints are listed in qpos order in a compiled model; check it.
    assert list(m.jnt_qposadr) == sorted(m.jnt_qposadr)
    return names


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], np.array([[float(x) for x in r] for r in rows[1:]])


def load(mjcf, qpos_csv):
    m = mujoco.MjModel.from_xml_path(mjcf)
    head, rows = read_csv(qpos_csv)
    want = ["time"] + qpos_names(m)
    if head != want:
        sys.exit(f"{qpos_csv}: columns {head[:8]}... do not match {mjcf}'s qpos {want[:8]}... "
                 "(same --body/--model for simulate and model --mjcf?)")
    return m, rows


def check(m, rows, pos_csv, tol):
    head, pos = read_csv(pos_csv)
    if len(pos) != len(rows) or not np.array_equal(pos[:, 0], rows[:, 0]):
        sys.exit(f"{pos_csv}: its frames (times) are not those of the qpos file")
    segs = [h[:-2] for h in head[1::3]]
    ids = [mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, s) for s in segs]
    if min(ids) < 0:
        sys.exit(f"{pos_csv}: segment {segs[ids.index(-1)]} is not a body of the MJCF")
    d = mujoco.MjData(m)
    worst, where = 0.0, None
    for k, row in enumerate(rows):
        d.qpos[:] = row[1:]
        mujoco.mj_kinematics(m, d)
        ours = pos[k, 1:].reshape(-1, 3)
        err = np.abs(d.xpos[ids] - ours)
        if err.max() > worst:
            b = int(err.max(axis=1).argmax())
            worst, where = float(err.max()), (row[0], segs[b])
    print(f"frames {len(rows)}, bodies {len(ids)}, mujoco {mujoco.__version__}")
    if where:
        print(f"worst body position error {worst:.3e} m (t = {where[0]:.4f} s, {where[1]})")
    else:
        print("worst body position error 0 m")
    return worst <= tol


def add_bones(m, d, scn):
    """Capsules from every body's origin to its parent's: the exported MJCF has only a small
    sphere per segment, so the figure is drawn as a stick figure."""
    for b in range(2, m.nbody):
        p = m.body_parentid[b]
        if p < 1 or scn.ngeom >= scn.maxgeom:
            continue
        g = scn.geoms[scn.ngeom]
        mujoco.mjv_initGeom(g, mujoco.mjtGeom.mjGEOM_CAPSULE, np.zeros(3), np.zeros(3),
                            np.zeros(9), np.array([0.8, 0.6, 0.4, 1.0], dtype=np.float32))
        mujoco.mjv_connector(g, mujoco.mjtGeom.mjGEOM_CAPSULE, 0.02, d.xpos[p], d.xpos[b])
        scn.ngeom += 1


def render(m, rows, out, width, height):
    os.makedirs(out, exist_ok=True)
    d = mujoco.MjData(m)
    r = mujoco.Renderer(m, height=height, width=width)
    cam = mujoco.MjvCamera()
    cam.type = mujoco.mjtCamera.mjCAMERA_FREE
    cam.distance, cam.elevation, cam.azimuth = 3.0, -10.0, 90.0
    for k, row in enumerate(rows):
        d.qpos[:] = row[1:]
        mujoco.mj_kinematics(m, d)
        cam.lookat[:] = d.xpos[1]  # follow the pelvis (body 0 is the world)
        r.update_scene(d, camera=cam)
        add_bones(m, d, r.scene)
        img = r.render()
        with open(os.path.join(out, f"frame{k:05d}.ppm"), "wb") as f:
            f.write(b"P6\n%d %d\n255\n" % (img.shape[1], img.shape[0]))
            f.write(np.ascontiguousarray(img, dtype=np.uint8).tobytes())
    print(f"{len(rows)} frames written to {out}")


def view(m, rows, speed):
    import mujoco.viewer

    d = mujoco.MjData(m)
    with mujoco.viewer.launch_passive(m, d) as v:
        while v.is_running():
            start = time.time()
            for row in rows:
                if not v.is_running():
                    break
                d.qpos[:] = row[1:]
                d.time = row[0]
                mujoco.mj_kinematics(m, d)
                with v.lock():
                    v.user_scn.ngeom = 0
                    add_bones(m, d, v.user_scn)
                v.sync()
                lag = row[0] / speed - (time.time() - start)
                if lag > 0:
                    time.sleep(lag)


def run_cli(ctl, body, seconds, fps, folder):
    base = ["cargo", "run", "--quiet", "--release", "-p", "evobiped", "--"]
    files = {k: os.path.join(folder, n) for k, n in
             [("mjcf", "body.xml"), ("qpos", "walk.qpos.csv"), ("pos", "walk.pos.csv")]}
    subprocess.run(base + ["model", "--body", body, "--mjcf", files["mjcf"]], cwd=ROOT, check=True,
                   stdout=subprocess.DEVNULL)
    sim = base + ["simulate", "--controller", ctl, "--body", body, "--qpos", files["qpos"],
                  "--positions", files["pos"], "--fps", str(fps)]
    if seconds is not None:
        sim += ["--seconds", str(seconds)]
    out = subprocess.run(sim, cwd=ROOT, check=True, capture_output=True, text=True).stdout
    print(" ".join(l.strip() for l in out.splitlines() if l.split()[:1] in (["distance"], ["time"])))
    return files


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--mjcf", help="MJCF of `evobiped model --mjcf`")
    ap.add_argument("--qpos", help="CSV of `evobiped simulate --qpos`")
    ap.add_argument("--check", metavar="POSITIONS_CSV", help="compare with `simulate --positions`")
    ap.add_argument("--tol", type=float, default=1e-9, help="worst allowed error of --check, m")
    ap.add_argument("--render", metavar="DIR", help="write the frames as PPM images offscreen")
    ap.add_argument("--width", type=int, default=640)
    ap.add_argument("--height", type=int, default=480)
    ap.add_argument("--speed", type=float, default=1.0, help="viewer playback speed")
    ap.add_argument("--run", metavar="CTL", help="make the files from this controller, then --check")
    ap.add_argument("--body", default="3d", choices=["3d", "planar"])
    ap.add_argument("--seconds", type=float)
    ap.add_argument("--fps", type=float, default=100.0)
    a = ap.parse_args()
    if a.run:
        with tempfile.TemporaryDirectory() as tmp:
            f = run_cli(a.run, a.body, a.seconds, a.fps, tmp)
            m, rows = load(f["mjcf"], f["qpos"])
            sys.exit(0 if check(m, rows, f["pos"], a.tol) else 1)
    if not (a.mjcf and a.qpos):
        ap.error("--mjcf and --qpos are required (or --run CTL)")
    m, rows = load(a.mjcf, a.qpos)
    if a.check:
        sys.exit(0 if check(m, rows, a.check, a.tol) else 1)
    if a.render:
        render(m, rows, a.render, a.width, a.height)
    else:
        view(m, rows, a.speed)


if __name__ == "__main__":
    main()
