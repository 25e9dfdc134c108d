#!/usr/bin/env python3
"""Read `evobiped simulate --bvh` with an independent parser, PyPI's `bvh` package (issue 21;
not part of CI), and check it against the walk: frame count (floor(T fps) + 1 for a walk of
T s), frame time, joint count and names (one joint per segment of the positions file), and the
root trajectory (the root channels against the pelvis positions of `--positions` and, for a
free root, the yaw/pitch/roll of the `--qpos` quaternion).

Setup once:  python3 -m venv target/bvh-venv && target/bvh-venv/bin/pip install bvh numpy
Run:         target/bvh-venv/bin/python scripts/check_bvh.py [CTL] [--body 3d] [--seconds 20]
             [--fps 100]
(walks CTL, default configs/reference-3d.ctl, with the release binary through cargo run, in
a temporary folder). Exit status 1 if a count differs or a root value is off by more than
--tol (default 1e-9, in m and rad).
"""
import argparse
import csv
import json
import math
import os
import subprocess
import sys
import tempfile

import numpy as np
from bvh import Bvh

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], np.array([[float(x) for x in r] for r in rows[1:]])


def quat_matrix(w, x, y, z):
    n = math.sqrt(w * w + x * x + y * y + z * z)
    w, x, y, z = w / n, x / n, y / n, z / n
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
        [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
        [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
    ])


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("ctl", nargs="?", default="configs/reference-3d.ctl")
    ap.add_argument("--body", default="3d", choices=["3d", "planar"])
    ap.add_argument("--seconds", type=float, default=20.0)
    ap.add_argument("--fps", type=float, default=100.0)
    ap.add_argument("--tol", type=float, default=1e-9)
    a = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        f = {k: os.path.join(tmp, k) for k in ("walk.bvh", "qpos.csv", "pos.csv")}
        cmd = ["cargo", "run", "--quiet", "--release", "-p", "evobiped", "--", "simulate",
               "--controller", a.ctl, "--body", a.body, "--seconds", str(a.seconds),
               "--fps", str(a.fps), "--bvh", f["walk.bvh"], "--qpos", f["qpos.csv"],
               "--positions", f["pos.csv"], "--json"]
        walk = json.loads(subprocess.run(cmd, cwd=ROOT, check=True, capture_output=True,
                                         text=True).stdout)
        with open(f["walk.bvh"]) as fh:
            mocap = Bvh(fh.read())
        qhead, q = read_csv(f["qpos.csv"])
        phead, p = read_csv(f["pos.csv"])

    ok = True

    def expect(what, got, want):
        nonlocal ok
        good = got == want
        ok &= good
        print(f"{what:<28} {got} (walk: {want}) {'ok' if good else 'DIFFERS'}")

    segments = [h[:-2] for h in phead[1::3]]
    expect("frames", mocap.nframes, math.floor(walk["time"] * a.fps + 1e-6) + 1)
    expect("frame time, s", mocap.frame_time, 1.0 / a.fps)
    expect("joints", len(mocap.get_joints_names()), len(segments))
    expect("joint names", mocap.get_joints_names() == segments, True)
    root = mocap.get_joints_names()[0]
    chans = mocap.joint_channels(root)
    expect("root channels", len(chans), 6)

    # Root position: BVH (X left, Y up, Z forward) cm -> world (x forward, y left, z up) m.
    bvh_pos = np.array(mocap.frames_joint_channels(root, ["Xposition", "Yposition", "Zposition"]))
    world = bvh_pos[:, [2, 0, 1]] / 100.0
    err_p = np.abs(world - p[:, 1:4]).max()
    ok &= err_p <= a.tol
    print(f"{'root position, worst error':<28} {err_p:.3e} m over {len(world)} frames; "
          f"walk from x = {p[0, 1]:.4f} to {p[-1, 1]:.4f} m, BVH Z from {bvh_pos[0, 2]:.2f} "
          f"to {bvh_pos[-1, 2]:.2f} cm")

    if qhead[1:8] == ["root_x", "root_y", "root_z", "root_qw", "root_qx", "root_qy", "root_qz"]:
        # Ry(yaw) Rx(pitch) Rz(roll) in BVH axes = the world's Rz(yaw) Ry(pitch) Rx(roll).
        ang = np.radians(mocap.frames_joint_channels(root, ["Yrotation", "Xrotation", "Zrotation"]))
        err_r = 0.0
        for (yaw, pitch, roll), row in zip(ang, q):
            r = quat_matrix(*row[4:8])
            cy, sy, cp, sp, cr, sr = (math.cos(yaw), math.sin(yaw), math.cos(pitch),
                                      math.sin(pitch), math.cos(roll), math.sin(roll))
            rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
            ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
            rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
            err_r = max(err_r, np.abs(rz @ ry @ rx - r).max())
        ok &= err_r <= a.tol
        print(f"{'root rotation, worst error':<28} {err_r:.3e} (rotation matrix entries)")
    print("bvh reader check:", "ok" if ok else "FAILED")
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
