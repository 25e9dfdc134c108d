//! Loading, validating and rejecting model files.

use biped_sim::model::DEFAULT_BODY_TOML;
use biped_sim::{BodyModel, DofKind, ModelError, RootKind};

fn load(src: &str) -> Result<BodyModel, ModelError> {
    BodyModel::from_toml_str(src, "body.toml")
}

/// Replaces exactly one occurrence of `from` in the default file.
fn edited(from: &str, to: &str) -> String {
    assert_eq!(
        DEFAULT_BODY_TOML.matches(from).count(),
        1,
        "pattern {from:?} must be unique"
    );
    DEFAULT_BODY_TOML.replace(from, to)
}

fn check_err(src: &str, expected_parts: &[&str]) {
    let e = load(src).expect_err("model must be rejected").to_string();
    for part in expected_parts {
        assert!(e.contains(part), "error {e:?} does not mention {part:?}");
    }
}

#[test]
fn default_body_matches_table_1() {
    let m = BodyModel::default_3d();
    assert_eq!(m.segments.len(), 12);
    assert_eq!(m.root, RootKind::Free);
    assert_eq!(m.nv(), 29);
    assert_eq!(m.nq(), 30);
    assert!(
        (m.total_mass() - 64.8).abs() < 0.05,
        "total mass {}",
        m.total_mass()
    );
    let thigh = &m.segments[m.segment_index("thigh_r").unwrap()];
    assert_eq!(thigh.mass, 6.523);
    assert_eq!(thigh.inertia.as_slice(), &[0.1137, 0.1157, 0.0224]);
    assert_eq!(m.contact_points.len(), 8);
    let names: Vec<&str> = m.dofs.iter().map(|d| d.joint.as_str()).collect();
    for (joint, n) in [
        ("waist", 3),
        ("hip_r", 3),
        ("hip_l", 3),
        ("shoulder_r", 3),
        ("shoulder_l", 3),
    ] {
        assert_eq!(names.iter().filter(|j| **j == joint).count(), n, "{joint}");
    }
    for (joint, n) in [
        ("knee_r", 1),
        ("elbow_l", 1),
        ("ankle_r", 2),
        ("ankle_l", 2),
    ] {
        assert_eq!(names.iter().filter(|j| **j == joint).count(), n, "{joint}");
    }
    // Feet touch the ground in the reference posture: ankle 0.08 m + shank + thigh.
    assert!((m.standing_root_height() - (0.08 + 0.4238 + 0.4123)).abs() < 1e-12);
}

#[test]
fn planar_variant_keeps_only_sagittal_dofs() {
    let p = BodyModel::planar();
    assert_eq!(p.root, RootKind::Planar);
    assert_eq!(p.nv(), 14);
    assert_eq!(p.nq(), 14);
    let root: Vec<_> = p.dofs[p.segments[0].dofs.clone()]
        .iter()
        .map(|d| (d.kind, d.axis))
        .collect();
    assert_eq!(root[0], (DofKind::Slide, nalgebra::Vector3::x()));
    assert_eq!(root[1], (DofKind::Slide, nalgebra::Vector3::z()));
    assert_eq!(root[2], (DofKind::Hinge, nalgebra::Vector3::y()));
    assert!(p
        .dofs
        .iter()
        .all(|d| d.axis.y.abs() == 1.0 || d.kind == DofKind::Slide));
    assert_eq!(p.total_mass(), BodyModel::default_3d().total_mass());
}

#[test]
fn negative_mass_is_rejected_with_file_field_and_value() {
    let src = edited("name = \"thigh_r\"\nparent = \"pelvis\"\njoint = \"hip_r\"\npos = [0.0, -0.085, 0.0]\nmass = 6.523",
        "name = \"thigh_r\"\nparent = \"pelvis\"\njoint = \"hip_r\"\npos = [0.0, -0.085, 0.0]\nmass = -6.5");
    let e = load(&src).unwrap_err().to_string();
    assert_eq!(
        e,
        "body.toml: segments.thigh_r.mass: must be positive, got -6.5"
    );
}

#[test]
fn table_1_upper_torso_inertia_violates_triangle_inequality() {
    let src = edited(
        "inertia = [1.46, 1.0876, 0.3785]",
        "inertia = [1.6193, 1.0876, 0.3785]",
    );
    check_err(
        &src,
        &[
            "body.toml",
            "segments.upper_torso.inertia",
            "triangle inequality",
        ],
    );
}

#[test]
fn non_positive_inertia_is_rejected() {
    let src = edited("inertia = [0.0391, 0.0392, 0.0029]\ncom = [0.0, 0.0, -0.1890]\nlength = 0.4238\n[[segments.dofs]]\nname = \"knee_r_flex\"",
        "inertia = [0.0391, 0.0392, 0.0]\ncom = [0.0, 0.0, -0.1890]\nlength = 0.4238\n[[segments.dofs]]\nname = \"knee_r_flex\"");
    check_err(
        &src,
        &["body.toml", "segments.shank_r.inertia", "positive definite"],
    );
}

#[test]
fn unknown_parent_is_rejected() {
    let src = edited("parent = \"thigh_r\"", "parent = \"thigh_x\"");
    check_err(
        &src,
        &[
            "body.toml",
            "segments.shank_r.parent",
            "unknown parent segment \"thigh_x\"",
        ],
    );
}

#[test]
fn parent_listed_after_child_is_rejected() {
    let src = edited("parent = \"thigh_l\"", "parent = \"upper_arm_l\"");
    check_err(&src, &["segments.shank_l.parent", "must be listed before"]);
}

#[test]
fn non_depth_first_order_is_rejected() {
    // foot_l attached to shank_r although shank_l's subtree is open: not depth-first.
    let src = edited("parent = \"shank_l\"", "parent = \"shank_r\"");
    check_err(&src, &["segments.foot_l.parent", "depth-first"]);
}

#[test]
fn missing_field_is_rejected() {
    let src = edited("mass = 8.500               # kg (Table 1)\n", "");
    check_err(&src, &["body.toml", "missing field `mass`"]);
}

#[test]
fn unknown_field_is_rejected() {
    let src = edited(
        "length = 0.1423            # m, mid-hip to waist joint (de Leva LPT)",
        "length = 0.1423\ncolour = \"red\"",
    );
    check_err(&src, &["body.toml", "unknown field `colour`"]);
}

#[test]
fn bad_axis_range_and_root_are_rejected() {
    check_err(
        &edited(
            "name = \"knee_r_flex\"\naxis = [0.0, 1.0, 0.0]",
            "name = \"knee_r_flex\"\naxis = [0.0, 2.0, 0.0]",
        ),
        &["segments.shank_r.dofs[0].axis", "unit vector"],
    );
    check_err(
        &edited(
            "name = \"knee_r_flex\"\naxis = [0.0, 1.0, 0.0]\nrange = [-0.13, 2.4]",
            "name = \"knee_r_flex\"\naxis = [0.0, 1.0, 0.0]\nrange = [2.4, -0.13]",
        ),
        &["segments.shank_r.dofs[0].range", "lo < hi"],
    );
    check_err(
        &edited("root = \"free\"", "root = \"floating\""),
        &["model.root", "\"floating\""],
    );
    check_err(
        &edited("friction = 1.0", "friction = -1.0"),
        &["contact.friction", "got -1"],
    );
    check_err(
        &edited("name = \"knee_r_flex\"", "name = \"hip_r_flex\""),
        &["duplicate DOF name"],
    );
}

#[test]
fn file_errors_name_the_file() {
    let e = BodyModel::from_toml_file("/nonexistent/dir/body.toml")
        .unwrap_err()
        .to_string();
    assert!(
        e.starts_with("/nonexistent/dir/body.toml: cannot read file"),
        "{e}"
    );
    let dir = std::env::temp_dir().join(format!("biped-sim-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("bad.toml");
    // The first `mass = 2.685` in the file is shank_r.
    std::fs::write(
        &path,
        DEFAULT_BODY_TOML.replacen("mass = 2.685", "mass = 0.0", 1),
    )
    .unwrap();
    let e = BodyModel::from_toml_file(&path).unwrap_err().to_string();
    assert!(
        e.starts_with(&format!(
            "{}: segments.shank_r.mass: must be positive",
            path.display()
        )),
        "{e}"
    );
    std::fs::write(&path, DEFAULT_BODY_TOML).unwrap();
    assert_eq!(
        BodyModel::from_toml_file(&path).unwrap(),
        BodyModel::default_3d()
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// Found by fuzzing (fuzz/, target body_model): a TOML error echoed the offending line whole, so
/// a 100 KB line made a 100 KB message; serde's unknown-key message names the key whole.
#[test]
fn long_lines_and_keys_are_cut_in_messages() {
    let long = "x".repeat(100_000);
    for src in [
        DEFAULT_BODY_TOML.replacen(
            "description = \"",
            &format!("description = \"{long}\" ?"),
            1,
        ),
        format!("{long} = 1\n{DEFAULT_BODY_TOML}"),
        // A validation error names the segment as written.
        DEFAULT_BODY_TOML.replacen("parent = \"pelvis\"", &format!("parent = \"{long}\""), 1),
    ] {
        let e = load(&src).unwrap_err().to_string();
        assert!(e.len() < 2_000, "{} characters: {}", e.len(), &e[..300]);
        assert!(e.contains("xxx..."), "{e}");
    }
}

/// Found by fuzzing (fuzz/, target state_json): `forward --batch` answered a state with a long
/// misspelt key with an error echoing the key whole; `forward --state` reads the same way.
#[test]
fn long_state_keys_are_cut_in_forward_errors() {
    let long = "q".repeat(30_000);
    let line = format!("{{\"{long}\": []}}\n");
    let mut out = Vec::new();
    let model = BodyModel::default_3d();
    let n = biped_sim::forward_batch_json(
        &model,
        line.as_bytes(),
        &mut out,
        biped_sim::ForwardOptions {
            contact: true,
            passive: true,
        },
    )
    .unwrap();
    assert_eq!(n, 1);
    let out = String::from_utf8(out).unwrap();
    assert!(
        out.len() < 2_000 && out.contains("qqq..."),
        "{} bytes",
        out.len()
    );
    let e = biped_sim::mjcf::StateJson::from_json(&line).unwrap_err();
    assert!(e.len() < 2_000, "{} bytes", e.len());
}
