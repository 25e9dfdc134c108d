//! The reference walker (`configs/reference.ctl`, issue 5) really walks: 20 s in the planar body
//! without falling, with the step count, distance, speed and stride period it was measured at
//! (`evobiped simulate --controller configs/reference.ctl --body planar --seconds 20
//! --stop-after-steps 0`). And it is the hand-designed structure
//! (`configs/reference-structure.ctl`) with only its constants changed.

use biped_sim::{simulate, WalkConfig, WalkResult, Walker};
use gp_core::NodeKind;
use std::path::PathBuf;
use walker::{apply_params, read_ctl, Controller, TapeFeedback};

/// Measured with the committed controller (see the module doc); the tolerances below allow for
/// small model changes, not for a different gait.
const MEASURED_PLANAR_STEPS: u32 = 40;
const MEASURED_PLANAR_DISTANCE_M: f64 = 27.089;

fn config(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../configs")
        .join(name)
}

fn load(name: &str, base: &Walker) -> Controller {
    read_ctl(&config(name), base.sensor_names(), base.num_oscillators())
        .unwrap_or_else(|e| panic!("{e}"))
}

/// Walks `configs/reference.ctl` for `seconds` with no step stop rule.
fn walk(base: Walker, seconds: f64) -> WalkResult {
    let ctl = load("reference.ctl", &base);
    let mut cfg = WalkConfig::default();
    let walker = match &ctl.params {
        Some(p) => apply_params(p, &ctl.origin, &base, &mut cfg).unwrap_or_else(|e| panic!("{e}")),
        None => base,
    };
    cfg.seconds = seconds;
    cfg.stop_after_steps = 0;
    simulate(&walker, &cfg, &mut TapeFeedback::new(&ctl.networks), None)
}

#[test]
fn reference_walker_walks_20_s_in_the_planar_body() {
    let r = walk(Walker::planar(), 20.0);
    let summary = format!(
        "{}: {} steps, {:.3} m, {:.3} m/s, stride {:.3} s, fell at {:?}",
        r.end, r.steps, r.distance, r.speed, r.stride_period, r.time_to_fall
    );
    assert!(!r.fell && !r.diverged, "{summary}");
    assert!((r.time - 20.0).abs() < 1e-6, "{summary}");
    assert!(
        r.steps.abs_diff(MEASURED_PLANAR_STEPS) <= 3,
        "steps off the measured {MEASURED_PLANAR_STEPS}: {summary}"
    );
    assert!(
        (r.distance / MEASURED_PLANAR_DISTANCE_M - 1.0).abs() < 0.15,
        "distance off the measured {MEASURED_PLANAR_DISTANCE_M} m: {summary}"
    );
    assert!((0.8..=1.4).contains(&r.speed), "speed: {summary}");
    assert!(
        (0.85..=1.15).contains(&r.stride_period),
        "stride period: {summary}"
    );
    // Steady: the second half walks as far as the first, within 25 %.
    let counted: Vec<_> = r.heel_strikes.iter().filter(|h| h.counted).collect();
    let first = counted.iter().filter(|h| h.time < 10.0).count() as f64;
    let second = counted.iter().filter(|h| h.time >= 10.0).count() as f64;
    assert!(
        (second / first - 1.0).abs() < 0.25,
        "unsteady: {first} steps in the first 10 s, {second} in the second; {summary}"
    );
}

#[test]
fn reference_walker_is_the_hand_designed_structure_with_tuned_constants() {
    let base = Walker::planar();
    let tuned = load("reference.ctl", &base);
    let structure = load("reference-structure.ctl", &base);
    let mut changed = 0;
    for (k, (a, b)) in tuned.networks.iter().zip(&structure.networks).enumerate() {
        assert_eq!(a.len(), b.len(), "network f{}: node count", 2 * k);
        for (i, (x, y)) in a.nodes().iter().zip(b.nodes()).enumerate() {
            match (x.kind, y.kind) {
                (NodeKind::Const(p), NodeKind::Const(q)) => {
                    changed += usize::from(p.to_bits() != q.to_bits());
                }
                (p, q) => assert_eq!(p, q, "network f{}: node {i} differs", 2 * k),
            }
        }
    }
    assert!(changed > 0, "no constant was tuned");
}
