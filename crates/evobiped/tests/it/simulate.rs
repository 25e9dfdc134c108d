//! End-to-end tests of `evobiped simulate`: real processes, hand-written controller files.
//! Walks are short (at most a second of simulated time).

use crate::common::{evobiped, scratch, stderr, stdout, write};
use std::process::Output;

/// A controller with every network 0 except those given, plus an optional tail.
fn ctl(overrides: &[(usize, &str)], tail: &str) -> String {
    let mut s = String::from("# hand-written test controller\n");
    for k in 0..12 {
        let n = 2 * k;
        let expr = overrides
            .iter()
            .find(|(m, _)| *m == n)
            .map_or("0", |(_, e)| e);
        s.push_str(&format!("f{n} = {expr}\n"));
    }
    s.push_str(tail);
    s
}

fn json(o: &Output) -> serde_json::Value {
    assert!(o.status.success(), "{}", stderr(o));
    serde_json::from_str(&stdout(o)).unwrap_or_else(|e| panic!("{e}: {}", stdout(o)))
}

#[test]
fn zero_controller_walks_and_reports_json() {
    let dir = scratch("sim-zero");
    let file = write(&dir, "zero.ctl", &ctl(&[], ""));
    let v = json(&evobiped(&[
        "simulate",
        "--controller",
        &file,
        "--seconds",
        "1",
        "--json",
    ]));
    for key in [
        "distance",
        "steps",
        "fitness",
        "fell",
        "time",
        "speed",
        "cadence",
        "stride_length",
        "stride_period",
        "step_width",
        "energy",
        "trunk_lean_mean",
        "trunk_lean_max",
        "end",
    ] {
        assert!(v.get(key).is_some(), "{key} missing in {v}");
    }
    let time = v["time"].as_f64().unwrap();
    assert!(time > 0.0 && time <= 1.0 + 1e-9, "{time}");
    assert!(v["end"]["reason"].is_string());
    assert_eq!(v["body"], "3d");
    // Fitness is the paper's 10 x distance + 100 x steps with the default weights (no time or
    // energy terms).
    let f = 10.0 * v["distance"].as_f64().unwrap() + 100.0 * v["steps"].as_f64().unwrap();
    assert!((v["fitness"].as_f64().unwrap() - f).abs() < 1e-9, "{v}");
    // The human-readable form names the same measures.
    let o = evobiped(&["simulate", "--controller", &file, "--seconds", "1"]);
    assert!(o.status.success(), "{}", stderr(&o));
    for word in [
        "distance",
        "steps",
        "fitness",
        "stride period",
        "trunk lean",
        "wall time",
    ] {
        assert!(stdout(&o).contains(word), "{word}: {}", stdout(&o));
    }
}

#[test]
fn the_file_tail_and_the_command_line_set_the_walk() {
    let dir = scratch("sim-tail");
    let file = write(
        &dir,
        "tail.ctl",
        &ctl(&[(0, "(* 0.5 (- n0 n1))")], "\n[walk]\nseconds = 0.1\n"),
    );
    let v = json(&evobiped(&["simulate", "--controller", &file, "--json"]));
    assert!(v["time"].as_f64().unwrap() <= 0.1 + 1e-9, "{v}");
    assert_eq!(v["end"]["reason"], "time_limit");
    let v = json(&evobiped(&[
        "simulate",
        "--controller",
        &file,
        "--json",
        "--seconds",
        "0.2",
        "--body",
        "planar",
    ]));
    assert_eq!(v["body"], "planar");
    assert_eq!(v["seconds_limit"], 0.2);
}

/// Run on a bad file; expect failure with `file:line` and `needle` on stderr, and no panic.
fn check_bad(name: &str, text: &str, line: usize, needle: &str) {
    let dir = scratch(&format!("sim-{name}"));
    let file = write(&dir, "bad.ctl", text);
    let csv = dir.join("out.csv");
    let o = evobiped(&[
        "simulate",
        "--controller",
        &file,
        "--csv",
        csv.to_str().unwrap(),
    ]);
    let err = stderr(&o);
    assert!(!o.status.success());
    assert!(!err.contains("panicked"), "{err}");
    assert!(err.contains(&format!("bad.ctl:{line}")), "{err}");
    assert!(err.contains(needle), "`{err}` lacks `{needle}`");
    assert!(!csv.exists(), "no output file after a failure");
}

#[test]
fn bad_controller_files_give_file_line_and_reason() {
    check_bad(
        "terminal",
        &ctl(&[(4, "(+ r7y\n   (* 2.0 dr7yy))")], ""),
        5,
        "unknown terminal `dr7yy` (did you mean `dr7y`?)",
    );
    check_bad(
        "missing",
        "f0 = 0\nf2 = 0\n",
        3,
        "missing networks f4, f6, f8, f10, f12, f14, f16, f18, f20, f22",
    );
    check_bad(
        "dup",
        &format!("{}f6 = 1\n", ctl(&[], "")),
        14,
        "f6 given twice",
    );
    check_bad("odd", "f1 = 0\n", 1, "f1: number is odd");
    check_bad("range", "f24 = 0\n", 1, "f24: out of range");
    check_bad("paren", &ctl(&[(0, "(+ gx 1")], ""), 2, "f0: expected ')'");
    check_bad("empty", "\n# nothing\n", 3, "empty controller file");
    check_bad(
        "param",
        &ctl(&[], "\n[walk]\nseconds = 1.0\nsecond = 2\n"),
        17,
        "bad parameter: unknown field `second`",
    );
}

#[test]
fn unreadable_controller_is_an_error() {
    let o = evobiped(&["simulate", "--controller", "/nonexistent/x.ctl"]);
    assert!(!o.status.success());
    assert!(stderr(&o).contains("/nonexistent/x.ctl"), "{}", stderr(&o));
}

#[test]
fn csv_and_svg_outputs_have_header_and_svg_root() {
    let dir = scratch("sim-outputs");
    let file = write(&dir, "zero.ctl", &ctl(&[], ""));
    let csv = dir.join("walk.csv");
    let svg = dir.join("walk.svg");
    let o = evobiped(&[
        "simulate",
        "--controller",
        &file,
        "--seconds",
        "0.3",
        "--csv",
        csv.to_str().unwrap(),
        "--svg",
        svg.to_str().unwrap(),
        "--svg-interval",
        "0.1",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    let header = lines.next().unwrap();
    assert!(header.starts_with("time [s],hip_r_flex [rad],"), "{header}");
    for col in ["contact_r [0/1]", "com_x [m]", "act_soleus_r [0-1]"] {
        assert!(header.contains(col), "{col} not in {header}");
    }
    let cols = header.split(',').count();
    let rows: Vec<&str> = lines.collect();
    // 0.01 s apart over at most 0.3 s, starting at 0.
    assert!(rows.len() > 5 && rows.len() <= 31, "{} rows", rows.len());
    assert!(rows.iter().all(|r| r.split(',').count() == cols));
    assert!(rows[0].starts_with("0,"), "{}", rows[0]);
    let pic = std::fs::read_to_string(&svg).unwrap();
    assert!(pic.starts_with("<svg xmlns=\"http://www.w3.org/2000/svg\""));
    assert!(pic.trim_end().ends_with("</svg>"));
    assert!(pic.contains("front view") && pic.contains("t = 0.10 s"));
    // The planar walker has no front view.
    let o = evobiped(&[
        "simulate",
        "--controller",
        &file,
        "--seconds",
        "0.2",
        "--body",
        "planar",
        "--svg",
        svg.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(!std::fs::read_to_string(&svg)
        .unwrap()
        .contains("front view"));
}

/// The CSV's segment orientation columns against the joint angles of the planar body, where
/// they are known independently: the pelvis pitch is the root hinge, the upper torso's pitch is
/// the root hinge plus the waist flexion (both about +y), and nothing rolls or yaws.
#[test]
fn csv_segment_angles_follow_the_planar_joints() {
    let dir = scratch("sim-csv-angles");
    let file = write(&dir, "zero.ctl", &ctl(&[], ""));
    let csv = dir.join("walk.csv");
    let o = evobiped(&[
        "simulate",
        "--controller",
        &file,
        "--body",
        "planar",
        "--seconds",
        "0.4",
        "--csv",
        csv.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = |name: &str| {
        header
            .iter()
            .position(|h| *h == name)
            .unwrap_or_else(|| panic!("no column {name} in {header:?}"))
    };
    let (root, waist) = (col("root_pitch [rad]"), col("waist_flex [rad]"));
    let (pitch, torso) = (col("pelvis_pitch [rad]"), col("upper_torso_pitch [rad]"));
    let flat = [
        col("pelvis_roll [rad]"),
        col("pelvis_yaw [rad]"),
        col("foot_l_yaw [rad]"),
    ];
    let mut moved: f64 = 0.0;
    for line in lines {
        let v: Vec<f64> = line.split(',').map(|x| x.parse().unwrap()).collect();
        assert!((v[pitch] - v[root]).abs() < 1e-12, "{line}");
        assert!((v[torso] - (v[root] + v[waist])).abs() < 1e-12, "{line}");
        for &c in &flat {
            assert!(v[c].abs() < 1e-12, "{}: {}", header[c], v[c]);
        }
        moved = moved.max(v[root].abs());
    }
    assert!(moved > 0.01, "the pelvis never pitched ({moved})");
}

/// `--model` walks a body model file, and a bad one is an error naming the file.
#[test]
fn simulate_takes_a_model_file() {
    let dir = scratch("sim-model");
    let file = write(&dir, "zero.ctl", &ctl(&[], ""));
    let text = include_str!("../../../biped-sim/models/body3d.toml");
    let good = write(&dir, "good.toml", text);
    let base = json(&evobiped(&[
        "simulate",
        "--controller",
        &file,
        "--seconds",
        "0.5",
        "--json",
    ]));
    let same = json(&evobiped(&[
        "simulate",
        "--controller",
        &file,
        "--seconds",
        "0.5",
        "--json",
        "--model",
        &good,
    ]));
    assert_eq!(base["distance"], same["distance"]);
    assert_eq!(base["time"], same["time"]);
    let bad = write(&dir, "bad.toml", &text.replacen("mass = ", "mass = -", 1));
    let o = evobiped(&["simulate", "--controller", &file, "--model", &bad]);
    assert!(!o.status.success());
    let e = stderr(&o);
    assert!(e.contains("bad.toml") && e.contains("mass"), "{e}");
}

/// A file whose `[walk]` turns the balance aid on walks aided, and the report says so (text and
/// JSON); without it nothing is said.
#[test]
fn an_aided_walk_is_reported_as_aided() {
    let dir = scratch("sim-assist");
    let aided = write(
        &dir,
        "aided.ctl",
        &ctl(
            &[],
            "\n[walk]\nseconds = 0.2\nassist = { roll = 300.0, roll_damping = 30.0 }\n",
        ),
    );
    let plain = write(&dir, "plain.ctl", &ctl(&[], "\n[walk]\nseconds = 0.2\n"));
    let v = json(&evobiped(&["simulate", "--controller", &aided, "--json"]));
    assert_eq!(v["assist"]["roll"], 300.0, "{v}");
    let v = json(&evobiped(&["simulate", "--controller", &plain, "--json"]));
    assert!(v.get("assist").is_none(), "{v}");
    let o = evobiped(&["simulate", "--controller", &aided]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stdout(&o).contains("AIDED walk"), "{}", stdout(&o));
    let o = evobiped(&["simulate", "--controller", &plain]);
    assert!(!stdout(&o).contains("AIDED"), "{}", stdout(&o));
    // A negative aid is a bad [walk] setting, named.
    let bad = write(
        &dir,
        "bad.ctl",
        &ctl(&[], "\n[walk]\nassist = { yaw = -1.0 }\n"),
    );
    let o = evobiped(&["simulate", "--controller", &bad]);
    assert!(!o.status.success());
    assert!(stderr(&o).contains("assist.yaw"), "{}", stderr(&o));
}
