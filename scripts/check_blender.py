"""Import `evobiped simulate --bvh` into Blender, headless, and check the imported armature
against the walk (issue 21; not part of CI). Blender's own BVH importer (`import_anim.bvh`,
Y-up, scale 0.01: the file's cm to Blender's m) reads the file; the script then compares the
world position of every bone's head (a segment's origin) with `--positions` at every frame.
Blender stores poses in 32-bit floats, so the tolerance is 1e-4 m.

Setup once:  apt-get install blender   (Debian 12: Blender 3.4)
Run:         blender -b --python scripts/check_blender.py -- WALK.bvh WALK-positions.csv
             (both from one `evobiped simulate --bvh WALK.bvh --positions
             WALK-positions.csv` run)
Exit status 1 if a bone is missing, the frame count differs or a head is off by more than the
tolerance.
"""
import builtins
import csv
import sys

import bpy

# Debian's Blender 3.4 importer opens the file with mode 'rU', which Python 3.11 refuses.
_open = builtins.open


def _open_without_u(file, mode="r", *args, **kwargs):
    return _open(file, mode.replace("U", ""), *args, **kwargs)


builtins.open = _open_without_u

TOL = 1e-4


def main():
    bvh_path, positions_path = sys.argv[sys.argv.index("--") + 1:][:2]
    bpy.ops.wm.read_factory_settings(use_empty=True)
    bpy.ops.import_anim.bvh(filepath=bvh_path, axis_forward="-Z", axis_up="Y",
                            global_scale=0.01, frame_start=1, use_fps_scale=False,
                            rotate_mode="NATIVE")
    arm = next(o for o in bpy.data.objects if o.type == "ARMATURE")
    with open(positions_path, newline="") as f:
        rows = list(csv.DictReader(f))
    segments = sorted({k[:-2] for k in rows[0] if k != "time"})
    bones = {b.name: b for b in arm.pose.bones}
    missing = [s for s in segments if s not in bones]
    first, last = arm.animation_data.action.frame_range
    frames = int(round(last - first)) + 1
    print(f"blender {bpy.app.version_string}: {len(bones)} bones (walk: {len(segments)} "
          f"segments), {frames} frames (walk: {len(rows)})")
    ok = not missing and frames == len(rows) and len(bones) == len(segments)
    worst = (0.0, None, None)
    scene = bpy.context.scene
    for i, row in enumerate(rows):
        scene.frame_set(int(first) + i)
        for name in segments:
            if name not in bones:
                continue
            head = arm.matrix_world @ bones[name].head
            # Blender's axes after the Y-up import: X = walk y, Y = -walk x, Z = walk z.
            want = (float(row[name + "_y"]), -float(row[name + "_x"]), float(row[name + "_z"]))
            err = max(abs(a - b) for a, b in zip(want, head))
            if err > worst[0]:
                worst = (err, name, row["time"])
    print(f"worst bone head error {worst[0]:.3e} m (segment {worst[1]}, t = {worst[2]} s)")
    if missing:
        print("missing bones:", missing)
    ok = ok and worst[0] <= TOL
    print("blender import check:", "ok" if ok else "FAILED")
    sys.exit(0 if ok else 1)


main()
