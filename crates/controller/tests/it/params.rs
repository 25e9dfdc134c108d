//! The controller file's TOML tail applied to a real walker: overrides merge key by key, and
//! every bad parameter is reported with its file line.

use biped_sim::{WalkConfig, Walker};
use controller::ctl::{parse_ctl, write_ctl, CtlErrorKind};
use controller::{resolve, tail_toml, Overrides, WalkProblem};

/// A controller with all-zero networks and the given tail.
fn ctl(tail: &str) -> String {
    let mut s = String::from("# test\n");
    for k in 0..12 {
        s.push_str(&format!("f{} = 0\n", 2 * k));
    }
    s.push('\n');
    s.push_str(tail);
    s
}

fn apply(tail: &str) -> Result<(Walker, WalkConfig), controller::CtlError> {
    let w = Walker::default_3d();
    let c = parse_ctl(&ctl(tail), "t.ctl", w.sensor_names(), 12)?;
    let (w, p) = resolve(&w, c.tail.as_ref(), &Overrides::default())?;
    Ok((w, p.walk))
}

/// The tail starts at file line 15 (comment, 12 networks, blank line).
fn check_err(tail: &str, line: usize, needle: &str) {
    let err = apply(tail).expect_err("expected an error");
    let msg = err.to_string();
    assert!(matches!(err.kind, CtlErrorKind::BadParameter(_)), "{msg}");
    assert_eq!(err.line, line, "{msg}");
    assert!(
        msg.starts_with(&format!("t.ctl:{line}: bad parameter")),
        "{msg}"
    );
    assert!(msg.contains(needle), "`{msg}` lacks `{needle}`");
}

#[test]
fn keys_given_override_and_the_rest_keep_their_values() {
    let (w, cfg) = apply(
        "[walk]\nseconds = 3.5\n[walk.fitness]\nsteps = 50.0\n\n[neural.sigmoid]\ngain = 2.0\n",
    )
    .unwrap();
    let d = WalkConfig::default();
    assert_eq!(cfg.seconds, 3.5);
    assert_eq!(cfg.fitness.steps, 50.0);
    assert_eq!(cfg.fitness.distance, d.fitness.distance);
    assert_eq!(cfg.stop_after_steps, d.stop_after_steps);
    let base = Walker::default_3d();
    assert_eq!(w.neural().sigmoid.gain, 2.0);
    assert_eq!(w.neural().sigmoid.range, base.neural().sigmoid.range);
    assert_eq!(w.neural().oscillators, base.neural().oscillators);
    assert_eq!(w.muscles(), base.muscles());
}

#[test]
fn unknown_keys_and_tables_name_their_line() {
    check_err(
        "[walk]\nseconds = 3.0\nsecnods = 2.0\n",
        17,
        "unknown field `secnods`",
    );
    check_err(
        "[walk]\nseconds = 3.0\n\n[neurall]\nx = 1\n",
        18,
        "unknown field `neurall`",
    );
    check_err(
        "[walk.fitness]\ndistnce = 1.0\n",
        16,
        "unknown field `distnce`",
    );
}

/// A key of any length gives a short message (the fuzz target's promise, found by it in CI):
/// toml echoes the key, so the message is cut.
#[test]
fn a_very_long_unknown_key_gives_a_short_message() {
    for tail in [
        format!("[walk]\n{} = 1.0\n", "oscillato".repeat(30_000)),
        format!("[{}]\nx = 1\n", "n".repeat(100_000)),
    ] {
        let err = apply(&tail).expect_err("expected an error");
        let msg = err.to_string();
        assert!(msg.starts_with("t.ctl:"), "{}", &msg[..200]);
        assert!(msg.contains("unknown field"), "{}", &msg[..200]);
        assert!(
            msg.chars().count() < 1000,
            "{} characters",
            msg.chars().count()
        );
        assert!(msg.contains("..."), "{msg}");
    }
}

#[test]
fn wrong_types_syntax_and_invalid_values_name_their_line() {
    check_err("[walk]\nseconds = \"long\"\n", 16, "invalid type");
    check_err("[walk]\nseconds = \n", 16, "");
    check_err(
        "[walk]\nstop_after_steps = 8\nseconds = -2.0\n",
        17,
        "seconds: must be in (0, 3600] s",
    );
    // Semantic errors of [neural] name the offending key's line (issue 12), not the header's.
    check_err(
        "[neural]\noscillators = [{ tau = 0.05 }]\n",
        16,
        "the walker needs 12 oscillators, got 1",
    );
    let mut twelve = String::from("[neural]\nsigmoid = { gain = 1.0 }\noscillators = [\n");
    for k in 0..12 {
        let tau = if k == 3 { -0.05 } else { 0.05 };
        twelve.push_str(&format!("  {{ tau = {tau}, tau_prime = 0.6 }},\n"));
    }
    twelve.push_str("]\n");
    // Header 15, sigmoid 16, `oscillators = [` 17, element k on line 18 + k.
    check_err(
        &twelve,
        21,
        "oscillators[3]: time constants must be positive",
    );
    check_err(
        "[neural]\nsigmoid = { gain = 1.0 }\n[[neural.connections]]\nto = 2\nfrom = 8\n\
         weight = -1.0\n[[neural.connections]]\nto = 99\nfrom = 2\nweight = -1.0\n",
        21,
        "connections[1]: neurons must be below 24",
    );
}

#[test]
fn the_written_tail_reads_back_to_the_same_parameters() {
    let w = Walker::default_3d();
    let mut cfg = WalkConfig {
        seconds: 7.25,
        stop_after_steps: 4,
        ..WalkConfig::default()
    };
    cfg.fitness.distance = 0.1 + 0.2; // Not exactly representable in short decimal.
    let mut neural = w.neural().clone();
    neural.oscillators[3].tau = 0.041;
    let tail = tail_toml(Some(&neural), Some(&cfg)).unwrap();
    assert!(tail.contains("[walk.fitness]"), "{tail}");
    let prims = &WalkProblem::paper_primitives(&w, (-1.0, 1.0))[0];
    let zero = vec![gp_core::Tree::leaf(gp_core::NodeKind::Const(0.0)); 12];
    let text = write_ctl(&zero, prims, &["round trip".into()], Some(&tail));
    let c = parse_ctl(&text, "rt.ctl", w.sensor_names(), 12).unwrap();
    let (w2, read) = resolve(&w, c.tail.as_ref(), &Overrides::default()).unwrap();
    assert_eq!(read.walk, cfg);
    assert_eq!(w2.neural(), &neural);
    // The walk alone, as `evobiped evolve` writes it into best.ctl.
    let tail = tail_toml(None, Some(&cfg)).unwrap();
    assert!(!tail.contains("[neural"), "{tail}");
    let text = write_ctl(&zero, prims, &[], Some(&tail));
    let c = parse_ctl(&text, "rt.ctl", w.sensor_names(), 12).unwrap();
    let (_, read) = resolve(&w, c.tail.as_ref(), &Overrides::default()).unwrap();
    assert_eq!(read.walk, cfg);
}

#[test]
fn walk_config_serialized_under_a_bare_walk_line_is_rejected() {
    // `[walk]` + toml::to_string(&cfg) puts the sub-tables at the top level: the parser names
    // the first of them, so such a file is caught, not silently misread.
    let tail = format!(
        "[walk]\n{}",
        toml::to_string(&WalkConfig::default()).unwrap()
    );
    let err = apply(&tail).unwrap_err();
    assert!(err.to_string().contains("unknown field `fitness`"), "{err}");
}
