//! The reference walkers (issue 5). `configs/reference.ctl` really walks: 20 s in the planar body
//! without falling, with the step count, distance, speed and stride period it was measured at
//! (`evobiped simulate --controller configs/reference.ctl --body planar --seconds 20
//! --stop-after-steps 0`). `configs/reference-3d.ctl` walks the 20 s of the second 3D target in
//! the 3D body (`evobiped simulate --controller configs/reference-3d.ctl --body 3d`), and on: 60 s
//! without falling, heading straight (configs/reference-tuning/README.md). Both
//! are the hand-designed structure (`configs/reference-structure.ctl`) with only their constants
//! changed.

use biped_sim::{simulate, Integrator, WalkResult, Walker};
use controller::{read_ctl, resolve, Controller, Overrides, TapeFeedback};
use gp_core::NodeKind;
use std::path::PathBuf;

/// Measured with the committed controller (see the module doc); the tolerances below allow for
/// small model changes, not for a different gait.
const MEASURED_PLANAR_STEPS: u32 = 40;
const MEASURED_PLANAR_DISTANCE_M: f64 = 24.503;
const MEASURED_3D_STEPS: u32 = 39;
const MEASURED_3D_DISTANCE_M: f64 = 26.755;
const MEASURED_3D_60_S_DISTANCE_M: f64 = 81.508;

fn config(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../configs")
        .join(name)
}

fn load(name: &str, base: &Walker) -> Controller {
    read_ctl(&config(name), base.sensor_names(), base.num_oscillators())
        .unwrap_or_else(|e| panic!("{e}"))
}

/// Walks the controller file `name` for `seconds` with no step stop rule.
fn walk(name: &str, base: Walker, seconds: f64) -> WalkResult {
    walk_with(name, base, seconds, None, None)
}

/// [`walk`] with another time step or integrator than the default's (semi-implicit Euler at
/// 0.5 ms).
fn walk_with(
    name: &str,
    base: Walker,
    seconds: f64,
    dt: Option<f64>,
    integrator: Option<Integrator>,
) -> WalkResult {
    walk_with_feedback(name, base, seconds, dt, integrator, |ctl| {
        TapeFeedback::new(&ctl.networks)
    })
    .0
}

/// [`walk_with`] with the feedback `make` builds from the controller; the walk and the feedback
/// after it.
fn walk_with_feedback<F: biped_sim::Feedback>(
    name: &str,
    base: Walker,
    seconds: f64,
    dt: Option<f64>,
    integrator: Option<Integrator>,
    make: impl FnOnce(&Controller) -> F,
) -> (WalkResult, F) {
    let ctl = load(name, &base);
    let over = Overrides {
        seconds: Some(seconds),
        stop_after_steps: Some(0),
        dt,
        integrator,
        ..Overrides::default()
    };
    let (walker, params) =
        resolve(&base, ctl.tail.as_ref(), &over).unwrap_or_else(|e| panic!("{e}"));
    let mut feedback = make(&ctl);
    let r = simulate(&walker, &params.walk, &mut feedback, None);
    (r, feedback)
}

#[test]
fn reference_walker_walks_20_s_in_the_planar_body() {
    let r = walk("reference.ctl", Walker::planar(), 20.0);
    let summary = assert_walked(&r, 20.0, MEASURED_PLANAR_DISTANCE_M);
    assert_gait(&r, MEASURED_PLANAR_STEPS, &summary);
}

/// The 3D reference walks the 20 s of the second 3D target without falling (so also the 8
/// steps of the first), at the measured steps and distance, within the speed band and near a
/// 1 s stride, and steadily.
#[test]
fn reference_walker_walks_20_s_in_3d() {
    let r = walk("reference-3d.ctl", Walker::default_3d(), 20.0);
    let summary = assert_walked(&r, 20.0, MEASURED_3D_DISTANCE_M);
    assert_gait(&r, MEASURED_3D_STEPS, &summary);
}

/// The planar gait is the body's, not one discretisation's (issue 14): the reference walks the
/// same 20 s at a quarter of the time step and with RK4, within 2 % of the default's distance
/// (`scripts/integrators.sh configs/reference.ctl planar`).
#[test]
fn planar_reference_walks_under_every_integrator() {
    for (dt, integrator) in [
        (0.000125, Integrator::SemiImplicitEuler),
        (0.0005, Integrator::Rk4),
    ] {
        let r = walk_with(
            "reference.ctl",
            Walker::planar(),
            20.0,
            Some(dt),
            Some(integrator),
        );
        let summary = assert_walked(&r, 20.0, MEASURED_PLANAR_DISTANCE_M);
        assert!(
            (r.distance / MEASURED_PLANAR_DISTANCE_M - 1.0).abs() < 0.02,
            "{integrator:?} at {dt} s: {summary}"
        );
        assert_gait(&r, MEASURED_PLANAR_STEPS, &summary);
    }
}

/// Not fitted to the 20 s: the 3D reference walks 60 s (its last tuning stage walked 25 s), on
/// a straight course (the heading terms of the hip rolls): 81.5 m along +x at 1.36 m/s, which a
/// walk that turned away from +x would not cover.
#[test]
fn reference_walker_walks_on_for_60_s_in_3d() {
    let r = walk("reference-3d.ctl", Walker::default_3d(), 60.0);
    assert_walked(&r, 60.0, MEASURED_3D_60_S_DISTANCE_M);
}

/// The walk lasted all `seconds` without falling or diverging and covered the measured
/// `distance` within 15 %; returns its summary for further messages.
fn assert_walked(r: &WalkResult, seconds: f64, distance: f64) -> String {
    let summary = format!(
        "{}: {} steps, {:.3} m, {:.3} m/s, stride {:.3} s, width {:.3} m, fell at {:?}",
        r.end, r.steps, r.distance, r.speed, r.stride_period, r.step_width, r.time_to_fall
    );
    assert!(!r.fell && !r.diverged, "{summary}");
    assert!((r.time - seconds).abs() < 1e-6, "{summary}");
    assert!(
        (r.distance / distance - 1.0).abs() < 0.15,
        "distance off the measured {distance} m: {summary}"
    );
    summary
}

/// The measured step count within 3, the speed band, a stride near 1 s, and a steady walk.
fn assert_gait(r: &WalkResult, steps: u32, summary: &str) {
    assert!(
        r.steps.abs_diff(steps) <= 3,
        "steps off the measured {steps}: {summary}"
    );
    assert!((0.8..=1.4).contains(&r.speed), "speed: {summary}");
    assert!(
        (0.85..=1.15).contains(&r.stride_period),
        "stride period: {summary}"
    );
    assert_steady(r, summary);
}

/// The second 10 s of a 20 s walk take as many steps as the first, within 25 %.
fn assert_steady(r: &WalkResult, summary: &str) {
    let counted: Vec<_> = r.heel_strikes.iter().filter(|h| h.counted).collect();
    let first = counted.iter().filter(|h| h.time < 10.0).count() as f64;
    let second = counted.iter().filter(|h| h.time >= 10.0).count() as f64;
    assert!(
        (second / first - 1.0).abs() < 0.25,
        "unsteady: {first} steps in the first 10 s, {second} in the second; {summary}"
    );
}

#[test]
fn reference_walkers_are_the_hand_designed_structure_with_tuned_constants() {
    for name in ["reference.ctl", "reference-3d.ctl"] {
        check_structure(name);
    }
}

fn check_structure(name: &str) {
    let base = Walker::planar();
    let tuned = load(name, &base);
    let structure = load("reference-structure.ctl", &base);
    let mut changed = 0;
    for (k, (a, b)) in tuned.networks.iter().zip(&structure.networks).enumerate() {
        assert_eq!(a.len(), b.len(), "network f{}: node count", 2 * k);
        for (i, (x, y)) in a.nodes().iter().zip(b.nodes()).enumerate() {
            match (x.kind, y.kind) {
                (NodeKind::Const(p), NodeKind::Const(q)) => {
                    changed += usize::from(p.to_bits() != q.to_bits());
                }
                (p, q) => assert_eq!(p, q, "{name}: network f{}: node {i} differs", 2 * k),
            }
        }
    }
    assert!(changed > 0, "{name}: no constant was tuned");
}

/// Robust tuning's score (`tune --vary`) is the mean of the tuning objective over the walks
/// from the candidate's own start and each varied start, and each varied walk is a real walk
/// from the moved start: the planar reference walks 20 s from its own start; a start 1 m/s
/// faster is a different walk with a different score.
#[test]
fn robust_score_is_the_mean_over_the_varied_starts() {
    use controller::tune::{evaluate, evaluate_robust, Candidate, Objective, Variant};
    let base = Walker::planar();
    let ctl = load("reference.ctl", &base);
    // What `tune` walks: 3 s, no step stop rule.
    let over = Overrides {
        seconds: Some(3.0),
        stop_after_steps: Some(0),
        ..Overrides::default()
    };
    let (_, params) = resolve(&base, ctl.tail.as_ref(), &over).unwrap();
    let cand = Candidate {
        networks: ctl.networks.clone(),
        params,
    };
    let obj = Objective::default();
    let variants = Variant::parse("initial.forward_speed=-0.6:1.0").unwrap();
    let (own, walk) = evaluate(&base, &obj, &cand);
    let moved: Vec<f64> = variants
        .iter()
        .map(|v| evaluate(&base, &obj, &v.apply(&cand).unwrap()).0)
        .collect();
    let (robust, robust_walk) = evaluate_robust(&base, &obj, &cand, &variants);
    assert_eq!(
        robust.to_bits(),
        ((own + moved[0] + moved[1]) / 3.0).to_bits()
    );
    assert_eq!(
        walk.unwrap().distance,
        robust_walk.unwrap().distance,
        "own start's walk"
    );
    assert!(
        moved.iter().all(|m| (m - own).abs() > 1.0),
        "{own} vs {moved:?}"
    );
    let none = evaluate_robust(&base, &obj, &cand, &[]);
    assert_eq!(none.0.to_bits(), own.to_bits());
}

/// Records the largest |value| of every sensor the networks see.
struct Watch {
    inner: TapeFeedback,
    largest: Vec<f64>,
}

impl biped_sim::Feedback for Watch {
    fn feedback(
        &mut self,
        sensors: &[f64],
        out: &mut [f64],
    ) -> Result<(), biped_sim::walk::FeedbackError> {
        for (m, s) in self.largest.iter_mut().zip(sensors) {
            *m = m.max(s.abs());
        }
        self.inner.feedback(sensors, out)
    }
}

/// `controller::problem::constant_sensors` names sensors that read 0 throughout the reference walks
/// (5 s, each body, with every sensor computed; the planar body's sideways centre of mass is
/// rounding noise, below 1e-15 m), and no sensor the walks move.
#[test]
fn constant_sensors_read_zero_in_the_reference_walks() {
    for (name, base) in [
        ("reference.ctl", Walker::planar()),
        ("reference-3d.ctl", Walker::default_3d()),
    ] {
        let ctl = load(name, &base);
        let over = Overrides {
            seconds: Some(5.0),
            stop_after_steps: Some(0),
            ..Overrides::default()
        };
        let (walker, params) = resolve(&base, ctl.tail.as_ref(), &over).unwrap();
        let n = walker.sensor_names().len();
        let mut watch = Watch {
            inner: TapeFeedback::new(&ctl.networks),
            largest: vec![0.0; n],
        };
        let r = simulate(&walker, &params.walk, &mut watch, None);
        assert!(!r.fell, "{name}");
        let constant = controller::problem::constant_sensors(&walker);
        let names = walker.sensor_names();
        for i in 0..n {
            if constant[i] {
                assert!(watch.largest[i] < 1e-15, "{name}: {} moves", names[i]);
            } else {
                assert!(watch.largest[i] > 1e-6, "{name}: {} never moves", names[i]);
            }
        }
        let count = constant.iter().filter(|&&c| c).count();
        assert!(count >= 10, "{name}: {count}");
    }
}

/// The feedback of the batched kernel alone, never switching to native code.
#[cfg(feature = "jit")]
struct BatchedOnly {
    tape: gp_core::tape::GroupTape,
    scratch: gp_core::tape::TapeScratch,
}

#[cfg(feature = "jit")]
impl biped_sim::Feedback for BatchedOnly {
    fn feedback(
        &mut self,
        sensors: &[f64],
        out: &mut [f64],
    ) -> Result<(), biped_sim::walk::FeedbackError> {
        self.tape
            .eval(sensors, out, &mut self.scratch)
            .map_err(|e| biped_sim::walk::FeedbackError(e.to_string()))
    }

    fn sensors_read(&self) -> usize {
        self.tape.num_inputs()
    }
}

/// With the `jit` feature, a 20 s walk switches its feedback to native code after
/// `NATIVE_AFTER_CALLS` steps, and walks exactly as the batched kernel alone does: every
/// number of the result the same bits.
#[cfg(feature = "jit")]
#[test]
fn a_long_walk_switches_to_native_code_and_walks_the_same() {
    let name = "reference-3d.ctl";
    let (a, native) = walk_with_feedback(name, Walker::default_3d(), 20.0, None, None, |ctl| {
        let fb = TapeFeedback::new(&ctl.networks);
        assert_eq!(fb.tape().kernel(), gp_core::tape::Kernel::Batched);
        fb
    });
    assert_eq!(native.tape().kernel(), gp_core::tape::Kernel::Native);
    let (b, _) = walk_with_feedback(name, Walker::default_3d(), 20.0, None, None, |ctl| {
        let tape = gp_core::tape::GroupTape::compile(&ctl.networks);
        let scratch = gp_core::tape::TapeScratch::for_tape(&tape);
        BatchedOnly { tape, scratch }
    });
    assert!(a.time > 10.0, "the walk lasts past the switch: {}", a.time);
    let bits = |r: &WalkResult| {
        [
            r.distance,
            r.forward_steps,
            r.fitness,
            r.time,
            r.speed,
            r.stride_period,
        ]
        .map(f64::to_bits)
    };
    assert_eq!(bits(&a), bits(&b));
    assert_eq!((a.steps, a.fell, a.diverged), (b.steps, b.fell, b.diverged));
}
