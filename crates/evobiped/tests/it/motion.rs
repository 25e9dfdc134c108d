//! `evobiped simulate --bvh / --qpos / --positions` (issue 21): the BVH file read back by a
//! BVH reader of this test's own (not the writer's code) and its forward kinematics compared
//! with the body's kinematics at the qpos of every frame; frame and joint counts; the qpos
//! columns against the MJCF export; bad arguments named, no file left.

use crate::common::{evobiped, fails, ok, scratch, write};
use biped_sim::{BodyKind, BodyModel, SimState};
use std::path::Path;

const CTL_3D: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../../configs/reference-3d.ctl"
);
const CTL_PLANAR: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../configs/reference.ctl");
const BODY_TOML: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../../crates/biped-sim/models/body3d.toml"
);

/// A joint of a BVH file as read here.
#[derive(Debug)]
struct Joint {
    name: String,
    parent: Option<usize>,
    offset: [f64; 3],
    channels: Vec<String>,
}

/// A BVH file as read here: joints in file order, frame time, one row of channel values per
/// frame.
#[derive(Debug)]
struct Bvh {
    joints: Vec<Joint>,
    frame_time: f64,
    frames: Vec<Vec<f64>>,
}

/// A minimal BVH reader (whitespace tokens; `End Site` blocks skipped).
fn read_bvh(text: &str) -> Bvh {
    let (hier, motion) = text.split_once("MOTION").expect("a MOTION section");
    let toks: Vec<&str> = hier.split_whitespace().collect();
    assert_eq!(toks[0], "HIERARCHY");
    let mut joints: Vec<Joint> = Vec::new();
    // Stack of open blocks: Some(joint index) or None for an End Site.
    let mut stack: Vec<Option<usize>> = Vec::new();
    let mut i = 1;
    let num = |s: &str| -> f64 { s.parse().unwrap_or_else(|e| panic!("{s:?}: {e}")) };
    while i < toks.len() {
        match toks[i] {
            "ROOT" | "JOINT" => {
                let parent = stack.iter().rev().find_map(|x| *x);
                joints.push(Joint {
                    name: toks[i + 1].to_string(),
                    parent,
                    offset: [0.0; 3],
                    channels: Vec::new(),
                });
                assert_eq!(toks[i + 2], "{");
                stack.push(Some(joints.len() - 1));
                i += 3;
            }
            "End" => {
                assert_eq!((toks[i + 1], toks[i + 2]), ("Site", "{"));
                stack.push(None);
                i += 3;
            }
            "OFFSET" => {
                let o = [num(toks[i + 1]), num(toks[i + 2]), num(toks[i + 3])];
                if let Some(Some(j)) = stack.last() {
                    joints[*j].offset = o;
                }
                i += 4;
            }
            "CHANNELS" => {
                let n: usize = toks[i + 1].parse().unwrap();
                let j = stack.last().unwrap().expect("channels in a joint");
                joints[j].channels = toks[i + 2..i + 2 + n]
                    .iter()
                    .map(|s| s.to_string())
                    .collect();
                i += 2 + n;
            }
            "}" => {
                stack.pop();
                i += 1;
            }
            t => panic!("unexpected token {t:?}"),
        }
    }
    assert!(stack.is_empty(), "unbalanced braces");
    let mut lines = motion.lines().filter(|l| !l.trim().is_empty());
    let n: usize = lines
        .next()
        .unwrap()
        .strip_prefix("Frames:")
        .unwrap()
        .trim()
        .parse()
        .unwrap();
    let frame_time = num(lines
        .next()
        .unwrap()
        .strip_prefix("Frame Time:")
        .unwrap()
        .trim());
    let frames: Vec<Vec<f64>> = lines
        .map(|l| l.split_whitespace().map(num).collect())
        .collect();
    assert_eq!(frames.len(), n, "Frames: says {n}");
    let width: usize = joints.iter().map(|j| j.channels.len()).sum();
    assert!(frames.iter().all(|f| f.len() == width));
    Bvh {
        joints,
        frame_time,
        frames,
    }
}

type M3 = [[f64; 3]; 3];

fn mul(a: &M3, b: &M3) -> M3 {
    let mut c = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            c[i][j] = (0..3).map(|k| a[i][k] * b[k][j]).sum();
        }
    }
    c
}

fn apply(a: &M3, v: &[f64; 3]) -> [f64; 3] {
    [0, 1, 2].map(|i| (0..3).map(|k| a[i][k] * v[k]).sum())
}

/// Rotation by `deg` degrees about axis 0 (X), 1 (Y) or 2 (Z).
fn rot(axis: usize, deg: f64) -> M3 {
    let (s, c) = deg.to_radians().sin_cos();
    match axis {
        0 => [[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]],
        1 => [[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]],
        _ => [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]],
    }
}

/// Global position (file units) and rotation of every joint of frame `f` (BVH's rule: a
/// joint's frame is its parent's, moved by OFFSET, then the position channels, then rotated
/// by its rotation channels in their order).
fn forward_kinematics(bvh: &Bvh, f: &[f64]) -> Vec<([f64; 3], M3)> {
    let mut out: Vec<([f64; 3], M3)> = Vec::new();
    let mut k = 0;
    for j in &bvh.joints {
        let mut t = j.offset;
        let mut r: M3 = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
        for c in &j.channels {
            let axis = match &c[..1] {
                "X" => 0,
                "Y" => 1,
                "Z" => 2,
                _ => panic!("channel {c}"),
            };
            match &c[1..] {
                "position" => t[axis] += f[k],
                "rotation" => r = mul(&r, &rot(axis, f[k])),
                _ => panic!("channel {c}"),
            }
            k += 1;
        }
        out.push(match j.parent {
            None => (t, r),
            Some(p) => {
                let (pp, pr) = &out[p];
                let d = apply(pr, &t);
                ([pp[0] + d[0], pp[1] + d[1], pp[2] + d[2]], mul(pr, &r))
            }
        });
    }
    out
}

/// A CSV file: header and rows of numbers.
fn read_csv(path: &Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    let header = lines.next().unwrap().split(',').map(String::from).collect();
    let rows = lines
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    (header, rows)
}

/// Walk `ctl` on `body` for `seconds` at `fps` writing all three files; the walk's measures.
fn walk_json(dir: &Path, ctl: &str, body: &str, seconds: &str, fps: &str) -> serde_json::Value {
    let f = |n: &str| dir.join(n).to_str().unwrap().to_string();
    let o = evobiped(&[
        "simulate",
        "--controller",
        ctl,
        "--body",
        body,
        "--seconds",
        seconds,
        "--fps",
        fps,
        "--bvh",
        &f("walk.bvh"),
        "--qpos",
        &f("walk.qpos.csv"),
        "--positions",
        &f("walk.pos.csv"),
        "--json",
    ]);
    ok(&o);
    serde_json::from_slice(&o.stdout).unwrap()
}

/// [`walk_json`]'s walk time, s.
fn walk(dir: &Path, ctl: &str, body: &str, seconds: &str, fps: &str) -> f64 {
    walk_json(dir, ctl, body, seconds, fps)["time"]
        .as_f64()
        .unwrap()
}

/// The worst differences of the BVH's joints from the body's kinematics at the qpos rows:
/// (position, m; rotation matrix entry), and of the positions file from the same kinematics.
fn round_trip(dir: &Path, kind: BodyKind, seconds: f64, fps: f64) -> (f64, f64, f64) {
    let body: BodyModel = biped_sim::Walker::builtin(kind).body().clone();
    let bvh = read_bvh(&std::fs::read_to_string(dir.join("walk.bvh")).unwrap());
    let (qhead, qrows) = read_csv(&dir.join("walk.qpos.csv"));
    let (phead, prows) = read_csv(&dir.join("walk.pos.csv"));

    // Counts: one joint per segment, named for it; floor(T fps) + 1 frames (0 included).
    assert_eq!(bvh.joints.len(), body.segments.len());
    for (j, s) in bvh.joints.iter().zip(&body.segments) {
        assert_eq!(j.name, s.name);
    }
    assert_eq!(bvh.joints[0].channels.len(), 6, "the root has 6 channels");
    // Every other joint turns about X, Y and Z once each (Blender's importer needs it).
    for j in &bvh.joints[1..] {
        let mut axes = j.channels.clone();
        axes.sort();
        assert_eq!(axes, ["Xrotation", "Yrotation", "Zrotation"], "{}", j.name);
    }
    assert_eq!(bvh.frame_time, 1.0 / fps);
    let expected = (seconds * fps + 1e-6).floor() as usize + 1;
    assert_eq!(
        bvh.frames.len(),
        expected,
        "walk of {seconds} s at {fps} fps"
    );
    assert_eq!(qrows.len(), expected);
    assert_eq!(prows.len(), expected);
    // The qpos columns: time, then MuJoCo's qpos order for the MJCF export.
    assert_eq!(qhead[0], "time");
    assert_eq!(qhead[1..], biped_sim::qpos_names(&body)[..]);
    assert_eq!(phead.len(), 1 + 3 * body.segments.len());
    assert_eq!(phead[1], format!("{}_x", body.segments[0].name));

    let dt = 0.0005;
    let mut st = SimState::new(&body);
    let (mut worst_p, mut worst_r, mut worst_file) = (0.0f64, 0.0f64, 0.0f64);
    for (k, ((f, q), p)) in bvh.frames.iter().zip(&qrows).zip(&prows).enumerate() {
        // Frame k is the first step at or after k / fps, and the same frame in every file.
        let t = q[0];
        assert_eq!(t, p[0]);
        let grid = k as f64 / fps;
        assert!(t >= grid - 1e-9 && t < grid + dt + 1e-9, "frame {k} at {t}");
        st.qpos.copy_from_slice(&q[1..]);
        biped_sim::kinematics::kinematics(&body, &mut st);
        let fk = forward_kinematics(&bvh, f);
        for (b, (pos, r)) in fk.iter().enumerate() {
            // BVH (X left, Y up, Z forward) cm -> world (x forward, y left, z up) m.
            let world = [pos[2], pos[0], pos[1]].map(|v| v / 100.0);
            let x = st.xpos[b];
            for a in 0..3 {
                worst_p = worst_p.max((world[a] - x[a]).abs());
                worst_file = worst_file.max((p[1 + 3 * b + a] - x[a]).abs());
            }
            // World rotation entry (i, j) is the BVH entry at the BVH axes of world i and j.
            const BVH_OF_WORLD: [usize; 3] = [2, 0, 1];
            for i in 0..3 {
                for j in 0..3 {
                    let e = r[BVH_OF_WORLD[i]][BVH_OF_WORLD[j]] - st.xrot[b][(i, j)];
                    worst_r = worst_r.max(e.abs());
                }
            }
        }
    }
    (worst_p, worst_r, worst_file)
}

#[test]
fn bvh_round_trip_gives_the_bodys_segment_poses_3d() {
    let dir = scratch("motion-3d");
    let t = walk(&dir, CTL_3D, "3d", "1.5", "100");
    let (p, r, file) = round_trip(&dir, BodyKind::ThreeD, t, 100.0);
    eprintln!("3d: worst BVH position error {p:e} m, rotation {r:e}; positions file {file:e}");
    assert!(p < 1e-9 && r < 1e-9, "position {p:e} m, rotation {r:e}");
    assert_eq!(file, 0.0, "the positions file is the state's kinematics");
}

#[test]
fn bvh_round_trip_gives_the_bodys_segment_poses_planar() {
    let dir = scratch("motion-planar");
    let t = walk(&dir, CTL_PLANAR, "planar", "1.0", "100");
    let (p, r, file) = round_trip(&dir, BodyKind::Planar, t, 100.0);
    assert!(p < 1e-9 && r < 1e-9, "position {p:e} m, rotation {r:e}");
    assert_eq!(file, 0.0);
}

/// 60 fps is not a whole number of 0.5 ms steps: frames are the first step at or after each
/// grid time, floor(T fps) + 1 of them.
#[test]
fn a_frame_rate_off_the_step_grid_samples_the_next_step() {
    let dir = scratch("motion-60fps");
    let t = walk(&dir, CTL_3D, "3d", "0.5", "60");
    let (p, r, _) = round_trip(&dir, BodyKind::ThreeD, t, 60.0);
    assert!(p < 1e-9 && r < 1e-9, "position {p:e} m, rotation {r:e}");
}

/// A walk that falls is recorded to its end (the fall's last grid frame), and asking for the
/// motion changes neither the walk nor the `--csv` table.
#[test]
fn a_fall_is_recorded_and_recording_changes_nothing() {
    let dir = scratch("motion-fall");
    let zero: String = (0..12).map(|k| format!("f{} = 0\n", 2 * k)).collect();
    let ctl = write(&dir, "zero.ctl", &zero);
    let v = walk_json(&dir, &ctl, "3d", "3", "100");
    assert_eq!(v["fell"], true, "the zero controller falls: {v}");
    let t = v["time"].as_f64().unwrap();
    let (p, r, _) = round_trip(&dir, BodyKind::ThreeD, t, 100.0);
    assert!(p < 1e-9 && r < 1e-9, "position {p:e} m, rotation {r:e}");

    let csv = |name: &str, extra: &[&str]| {
        let path = dir.join(name);
        let mut args = vec![
            "simulate",
            "--controller",
            CTL_3D,
            "--seconds",
            "1",
            "--json",
            "--csv",
            path.to_str().unwrap(),
        ];
        args.extend_from_slice(extra);
        let o = evobiped(&args);
        ok(&o);
        let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
        (
            v["distance"].as_f64().unwrap(),
            std::fs::read(path).unwrap(),
        )
    };
    let bvh = dir.join("also.bvh");
    let plain = csv("plain.csv", &[]);
    let with = csv("with.csv", &["--bvh", bvh.to_str().unwrap(), "--fps", "60"]);
    assert_eq!(
        plain.0.to_bits(),
        with.0.to_bits(),
        "the same walk to the last bit"
    );
    assert!(plain.1 == with.1, "the same CSV");
}

/// The qpos columns after `time` are the MJCF export's joints in document order (a free root
/// as its 7 qpos entries), so MuJoCo reads the rows as its qpos.
#[test]
fn qpos_columns_follow_the_mjcf_joints() {
    for body in ["3d", "planar"] {
        let dir = scratch(&format!("motion-mjcf-{body}"));
        let mjcf = dir.join("body.xml");
        ok(&evobiped(&[
            "model",
            "--body",
            body,
            "--mjcf",
            mjcf.to_str().unwrap(),
        ]));
        let xml = std::fs::read_to_string(&mjcf).unwrap();
        let mut expected = Vec::new();
        for part in xml.split('<').skip(1) {
            let name = |p: &str| {
                p.split("name=\"")
                    .nth(1)
                    .and_then(|s| s.split('"').next())
                    .map(String::from)
            };
            if part.starts_with("freejoint") {
                let n = name(part).unwrap();
                for c in ["x", "y", "z", "qw", "qx", "qy", "qz"] {
                    expected.push(format!("{n}_{c}"));
                }
            } else if part.starts_with("joint ") {
                expected.push(name(part).unwrap());
            }
        }
        let ctl = if body == "3d" { CTL_3D } else { CTL_PLANAR };
        let q = dir.join("q.csv");
        ok(&evobiped(&[
            "simulate",
            "--controller",
            ctl,
            "--body",
            body,
            "--seconds",
            "0.05",
            "--qpos",
            q.to_str().unwrap(),
        ]));
        let (head, rows) = read_csv(&q);
        assert_eq!(head[0], "time");
        assert_eq!(head[1..], expected[..], "{body}");
        // The default 100 fps: frames at 0, 0.01, ..., 0.05 s.
        assert_eq!(rows.len(), 6);
        if body == "3d" {
            for r in &rows {
                let n: f64 = r[4..8].iter().map(|x| x * x).sum();
                assert!((n - 1.0).abs() < 1e-12, "a unit quaternion, scalar first");
            }
        }
    }
}

/// Every bad argument is an error naming its flag, before the walk, and leaves no file.
#[test]
fn bad_motion_arguments_name_the_flag_and_leave_no_file() {
    let dir = scratch("motion-bad");
    let bvh = dir.join("out.bvh");
    let b = bvh.to_str().unwrap();
    let run = |extra: &[&str]| {
        let mut args = vec!["simulate", "--controller", CTL_3D, "--seconds", "0.05"];
        args.extend_from_slice(extra);
        fails(&evobiped(&args))
    };
    for fps in ["0", "-5", "NaN", "inf", "-0"] {
        let e = run(&["--bvh", b, "--fps", fps]);
        assert!(e.contains("--fps") && e.contains("positive"), "{fps}: {e}");
        assert!(!bvh.exists(), "{fps}: no file");
    }
    let e = run(&["--bvh", b, "--fps", "ten"]);
    assert!(e.contains("--fps"), "{e}");
    let e = run(&["--bvh", b, "--fps", "4000"]);
    assert!(e.contains("--fps") && e.contains("2000"), "{e}");
    let e = run(&["--fps", "50"]);
    assert!(e.contains("--fps") && e.contains("--bvh"), "{e}");
    assert!(!bvh.exists());

    // Unwritable outputs: a missing folder, a folder, a read-only file.
    let missing = dir.join("no/such/dir/out.bvh");
    let e = run(&["--bvh", missing.to_str().unwrap()]);
    assert!(e.contains("--bvh") && e.contains("no/such/dir"), "{e}");
    let e = run(&["--qpos", dir.to_str().unwrap()]);
    assert!(e.contains("--qpos") && e.contains("folder"), "{e}");
    let ro = dir.join("ro.csv");
    std::fs::write(&ro, "keep").unwrap();
    let mut perm = std::fs::metadata(&ro).unwrap().permissions();
    perm.set_readonly(true);
    std::fs::set_permissions(&ro, perm).unwrap();
    let e = run(&["--bvh", b, "--positions", ro.to_str().unwrap()]);
    assert!(e.contains("--positions") && e.contains("read-only"), "{e}");
    assert_eq!(std::fs::read_to_string(&ro).unwrap(), "keep");
    assert!(!bvh.exists(), "no BVH when another output fails");

    // A body BVH cannot hold: an oblique hinge axis is named before the walk.
    let text = std::fs::read_to_string(BODY_TOML).unwrap();
    let bent = text.replacen(
        "name = \"hip_r_rot\"\naxis = [0.0, 0.0, 1.0]",
        "name = \"hip_r_rot\"\naxis = [0.0, 0.6, 0.8]",
        1,
    );
    assert_ne!(
        bent, text,
        "the hip_r_rot axis line is where the test expects it"
    );
    let model = write(&dir, "bent.toml", &bent);
    let q = dir.join("q.csv");
    let e = run(&["--model", &model, "--bvh", b, "--qpos", q.to_str().unwrap()]);
    assert!(e.contains("--bvh") && e.contains("hip_r_rot"), "{e}");
    assert!(!bvh.exists() && !q.exists(), "no file at all");
}
