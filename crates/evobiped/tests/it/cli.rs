//! End-to-end tests of the `evobiped` command line: real processes, real files.

use crate::common::{evobiped, scratch, stderr, stdout, write, EVOBIPED};
use std::path::Path;
use std::process::{Command, Stdio};

#[test]
fn model_exports_mjcf_with_every_segment_and_joint() {
    let dir = scratch("cli-mjcf");
    let file = dir.join("body.xml");
    let o = evobiped(&["model", "--mjcf", file.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    let xml = std::fs::read_to_string(&file).unwrap();
    assert_eq!(xml.matches("<body ").count(), 12, "12 segments");
    assert_eq!(xml.matches("<freejoint").count(), 1);
    assert_eq!(xml.matches("<joint ").count(), 23, "23 hinge DOFs");
    // The planar body: root slide x, slide z, hinge pitch, and only sagittal hinges.
    let o = evobiped(&["model", "--body", "planar", "--mjcf", "-"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(stdout(&o).matches("<freejoint").count(), 0);
}

#[test]
fn mjcf_contacts_export_foot_spheres_on_a_floor() {
    let plain = stdout(&evobiped(&["model", "--mjcf", "-"]));
    assert_eq!(plain.matches("<site ").count(), 8, "plain export: 8 sites");
    assert!(plain.contains("contact=\"disable\""));
    let o = evobiped(&["model", "--mjcf", "-", "--contacts"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let xml = stdout(&o);
    assert_eq!(xml.matches("<site ").count(), 0);
    assert_eq!(xml.matches("contype=\"1\"").count(), 8, "8 foot spheres");
    assert_eq!(xml.matches("type=\"plane\"").count(), 1, "a floor");
    assert!(!xml.contains("contact=\"disable\""));
    // --contacts alone (no export) is a usage error.
    assert!(!evobiped(&["model", "--contacts"]).status.success());
}

#[test]
fn model_summary_reports_mass_and_dofs() {
    let o = evobiped(&["model"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(v["nv"], 29);
    assert_eq!(v["nq"], 30);
    // Table 1: 29.482 + 8.5 + 2 (6.523 + 2.685 + 0.837 + 1.842 + 1.513) = 64.782 kg, the
    // paper's "64.8 kg".
    let mass = v["total_mass_kg"].as_f64().unwrap();
    assert!((mass - 64.782).abs() < 1e-9, "total mass {mass}");
    assert_eq!(v["segments"].as_array().unwrap().len(), 12);
}

#[test]
fn unwritable_output_is_an_error_and_leaves_no_file() {
    let o = evobiped(&["model", "--mjcf", "/nonexistent-evobiped-dir/body.xml"]);
    assert!(!o.status.success());
    assert!(
        stderr(&o).contains("/nonexistent-evobiped-dir/body.xml"),
        "{}",
        stderr(&o)
    );
    assert!(!Path::new("/nonexistent-evobiped-dir").exists());
}

#[test]
fn bad_model_file_names_file_field_and_reason() {
    let dir = scratch("cli-badmodel");
    let good = include_str!("../../../biped-sim/models/body3d.toml");
    // Make the first mass negative.
    let idx = good.find("mass = ").expect("model file has masses");
    let end = idx + good[idx..].find('\n').unwrap();
    let bad = format!("{}mass = -6.5{}", &good[..idx], &good[end..]);
    let file = write(&dir, "bad.toml", &bad);
    let o = evobiped(&["model", "--model", &file]);
    assert!(!o.status.success());
    let err = stderr(&o);
    assert!(err.contains("bad.toml") && err.contains("mass"), "{err}");
    assert!(!err.contains("panicked"), "{err}");
}

/// A state at rest in the air, in MuJoCo's conventions for the default body.
fn airborne_state() -> serde_json::Value {
    let mut qpos = vec![0.0; 30];
    qpos[2] = 2.0; // pelvis 2 m up
    qpos[3] = 1.0; // identity quaternion w x y z
    serde_json::json!({ "qpos": qpos, "qvel": vec![0.0; 29], "qfrc": vec![0.0; 29] })
}

#[test]
fn forward_at_rest_in_the_air_is_free_fall() {
    // Uniform gravity on a free articulated body at rest causes no internal forces: every
    // segment falls at g, so the root accelerates at -g along z and no joint accelerates.
    let dir = scratch("cli-forward");
    let file = write(&dir, "state.json", &airborne_state().to_string());
    let o = evobiped(&["forward", "--state", &file, "--no-contact", "--no-passive"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    let qacc: Vec<f64> = serde_json::from_value(v["qacc"].clone()).unwrap();
    assert_eq!(qacc.len(), 29);
    for (i, a) in qacc.iter().enumerate() {
        let expected = if i == 2 { -9.81 } else { 0.0 };
        assert!((a - expected).abs() < 1e-9, "qacc[{i}] = {a}");
    }
}

#[test]
fn forward_batch_answers_line_by_line() {
    let mut child = Command::new(EVOBIPED)
        .args(["forward", "--batch", "--no-contact", "--no-passive"])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .spawn()
        .unwrap();
    {
        use std::io::Write;
        let mut stdin = child.stdin.take().unwrap();
        writeln!(stdin, "{}", airborne_state()).unwrap();
        writeln!(stdin, "{{\"qpos\": [1, 2], \"qvel\": []}}").unwrap();
    }
    let o = child.wait_with_output().unwrap();
    assert!(o.status.success());
    let lines: Vec<&str> = std::str::from_utf8(&o.stdout).unwrap().lines().collect();
    assert_eq!(lines.len(), 2);
    assert!(lines[0].starts_with("{\"qacc\""), "{}", lines[0]);
    assert!(lines[1].contains("error"), "{}", lines[1]);
}

#[test]
fn bad_state_files_are_clear_errors() {
    let dir = scratch("cli-badstate");
    let cases = [
        ("truncated.json", "{\"qpos\": [1, 2", "line"),
        ("missing.json", "{\"qpos\": [1, 2]}", "qvel"),
        (
            "unknown.json",
            "{\"qpos\": [], \"qvel\": [], \"qfrce\": []}",
            "qfrce",
        ),
        (
            "short.json",
            "{\"qpos\": [0, 0, 1, 1, 0, 0, 0], \"qvel\": [0], \"qfrc\": [0]}",
            "qpos",
        ),
    ];
    for (name, text, needle) in cases {
        let file = write(&dir, name, text);
        let o = evobiped(&["forward", "--state", &file]);
        let err = stderr(&o);
        assert!(!o.status.success(), "{name} accepted");
        assert!(err.contains(name) && err.contains(needle), "{name}: {err}");
        assert!(!err.contains("panicked"), "{name}: {err}");
    }
    let o = evobiped(&["forward", "--state", "/nonexistent/state.json"]);
    assert!(!o.status.success());
    assert!(stderr(&o).contains("/nonexistent/state.json"));
}

#[test]
fn bench_json_reports_us_per_step_and_baseline() {
    let o = evobiped(&["bench", "--json", "--steps", "200"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    for key in [
        "us_per_step",
        "us_per_step_no_contact",
        "us_per_aba",
        "ratio_to_aba",
        "walk_us_per_step",
        "walk_us_per_step_1000_nodes",
        "feedback_ns_per_node",
    ] {
        let x = v[key]
            .as_f64()
            .unwrap_or_else(|| panic!("{key} missing: {v}"));
        assert!(x > 0.0 && x.is_finite(), "{key} = {x}");
    }
    // The padded group walks the reference walk bit for bit, with about 1 000 nodes.
    assert_eq!(v["walk_distance"], v["walk_distance_1000_nodes"]);
    let nodes = v["feedback_nodes_1000"].as_u64().unwrap();
    assert!((1000..1100).contains(&nodes), "{nodes} nodes");
}

#[test]
fn unknown_subcommand_and_flag_fail_with_usage() {
    let o = evobiped(&["walk"]);
    assert!(!o.status.success());
    let o = evobiped(&["bench", "--stepz", "3"]);
    assert!(!o.status.success());
    assert!(stderr(&o).contains("--stepz"));
}

#[test]
fn saved_populations_load_and_walk() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("benches/populations");
    for name in ["quick-gen0", "quick-gen40", "paper-gen0"] {
        let pop = dir.join(name);
        let o = evobiped(&[
            "bench",
            "--json",
            "--population",
            pop.to_str().unwrap(),
            "--limit",
            "2",
            "--reps",
            "1",
        ]);
        assert!(o.status.success(), "{name}: {}", stderr(&o));
        let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
        assert_eq!(v["groups"], 2, "{v}");
        assert!(v["walks_per_s"].as_f64().unwrap() > 0.0, "{v}");
    }
}
