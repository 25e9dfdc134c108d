//! `evobiped stability`: random generation-0 groups never make the body diverge (issue 14).

use crate::common::*;

fn stability(body: &str, groups: &str, seed: &str) -> serde_json::Value {
    let out = evobiped(&[
        "stability",
        "--body",
        body,
        "--groups",
        groups,
        "--seed",
        seed,
        "--json",
    ]);
    let v: serde_json::Value = serde_json::from_str(&stdout(&out))
        .unwrap_or_else(|e| panic!("{e}: {}{}", stdout(&out), stderr(&out)));
    assert_eq!(out.status.success(), v["diverged"] == 0, "{}", stderr(&out));
    v
}

/// 200 random groups in each body (the full 10 000 are `scripts/stability.sh`).
#[test]
fn two_hundred_random_groups_never_diverge() {
    for body in ["3d", "planar"] {
        let v = stability(body, "200", "1");
        assert_eq!(v["groups"], 200);
        assert_eq!(v["diverged"], 0, "{body}: {}", v["diverged_walks"]);
        // The walks are real 20 s walks with the fall rules: they all ended by falling or time.
        let fell = v["fell"].as_u64().unwrap();
        let full = v["walked_full_time"].as_u64().unwrap();
        assert_eq!(fell + full, 200, "{v}");
        assert_eq!(v["seconds"], 20.0);
    }
}

/// A group that diverged at the left shoulder before the gimbal guard walks until it falls.
#[test]
fn the_shoulder_that_diverged_now_falls_instead() {
    let ctl = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fixtures/diverged-before-guard-3d.ctl");
    let out = evobiped(&[
        "simulate",
        "--controller",
        ctl.to_str().unwrap(),
        "--body",
        "3d",
        "--json",
    ]);
    ok(&out);
    let v: serde_json::Value = serde_json::from_str(&stdout(&out)).unwrap();
    assert_eq!(v["end"]["reason"], "fell", "{v}");
    assert!(v["time"].as_f64().unwrap() > 0.7365, "{v}");
}

#[test]
fn bad_arguments_are_clear_errors() {
    let out = evobiped(&["stability", "--groups", "0"]);
    assert!(fails(&out).contains("--groups must be at least 2"));
    let out = evobiped(&["stability", "--seconds=-1"]);
    assert!(fails(&out).contains("--seconds must be a positive number"));
    let out = evobiped(&["stability", "--set", "walk.dt=1.0", "--groups", "2"]);
    assert!(fails(&out).contains("dt"), "{}", stderr(&out));
}
