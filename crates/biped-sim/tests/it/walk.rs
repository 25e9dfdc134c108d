//! The walking evaluation: falls and scores, step counting, determinism, typed divergence,
//! sensors against finite differences and geometry, muscle moment-arm signs, configuration.

use biped_sim::muscle::{muscles, MuscleState, Musculature};
use biped_sim::terminals::{
    offset, sensor_table, JOINTS, NUM_READABLE_SENSORS, NUM_SENSORS, PAPER_TERMINAL_COUNT,
};
use biped_sim::walk::{HeelStrike, StepCounter};
use biped_sim::*;

/// Records every frame's sensor vector and time.
struct Tape {
    interval: f64,
    frames: Vec<(f64, Vec<f64>)>,
}

impl Recorder for Tape {
    fn interval(&self) -> f64 {
        self.interval
    }
    fn record(&mut self, frame: &Frame<'_>) {
        self.frames.push((frame.time, frame.sensors.to_vec()));
    }
}

/// Constant feedback on every oscillator, different per oscillator (moves the body around).
struct Constant(Vec<f64>);

impl Feedback for Constant {
    fn feedback(&mut self, _s: &[f64], out: &mut [f64]) -> Result<(), walk::FeedbackError> {
        out.copy_from_slice(&self.0);
        Ok(())
    }
}

/// Records `f` of every frame (one per control step at the default 0.5 ms).
struct Probe<T, F: FnMut(&Frame<'_>) -> T> {
    f: F,
    out: Vec<T>,
}

impl<T, F: FnMut(&Frame<'_>) -> T> Probe<T, F> {
    fn new(f: F) -> Self {
        Probe { f, out: Vec::new() }
    }
}

impl<T, F: FnMut(&Frame<'_>) -> T> Recorder for Probe<T, F> {
    fn interval(&self) -> f64 {
        0.0005
    }
    fn record(&mut self, frame: &Frame<'_>) {
        let v = (self.f)(frame);
        self.out.push(v);
    }
}

fn index(w: &Walker, name: &str) -> usize {
    w.sensor_names().iter().position(|n| n == name).unwrap()
}

#[test]
fn zero_feedback_falls_and_scores_low() {
    for w in [Walker::default_3d(), Walker::planar()] {
        let r = simulate(&w, &WalkConfig::default(), &mut ZeroFeedback, None);
        assert!(r.fell, "{}: {:?}", w.body().name, r.end);
        assert_eq!(r.steps, 0, "{:?}", r.heel_strikes);
        assert!(r.time < 3.0, "fell late: {}", r.time);
        assert_eq!(r.time_to_fall, Some(r.time));
        // No steps, a few centimetres at most: far below one step's 100 points.
        assert!(r.fitness < 10.0, "fitness {}", r.fitness);
        assert!((r.fitness - 10.0 * r.distance).abs() < 1e-12);
        assert!(r.energy > 0.0);
    }
}

#[test]
fn two_runs_are_bit_identical() {
    let w = Walker::default_3d();
    let fb: Vec<f64> = (0..12).map(|k| 0.3 * (k as f64 - 5.5)).collect();
    let run = || {
        let mut tape = Tape {
            interval: 0.01,
            frames: Vec::new(),
        };
        let r = simulate(
            &w,
            &WalkConfig::default(),
            &mut Constant(fb.clone()),
            Some(&mut tape),
        );
        (r, tape.frames)
    };
    let (a, fa) = run();
    let (b, fb2) = run();
    assert_eq!(a.fitness.to_bits(), b.fitness.to_bits());
    assert_eq!(a.distance.to_bits(), b.distance.to_bits());
    assert_eq!(a.energy.to_bits(), b.energy.to_bits());
    assert_eq!(a.time.to_bits(), b.time.to_bits());
    assert!(fa.len() > 10);
    // The last frame is the final state.
    assert_eq!(fa.last().unwrap().0, a.time);
    let bits = |f: &[(f64, Vec<f64>)]| -> Vec<u64> {
        f.iter()
            .flat_map(|(_, s)| s.iter().map(|x| x.to_bits()))
            .collect()
    };
    assert_eq!(bits(&fa), bits(&fb2));
}

fn strike_sides(seq: &[(f64, [bool; 2], [f64; 2])], rules: StepRules) -> (u32, Vec<HeelStrike>) {
    let mut c = StepCounter::new(rules, seq[0].1, seq[0].0);
    let mut out = Vec::new();
    for &(t, contact, x) in &seq[1..] {
        if let Some(h) = c.update(t, contact, [[x[0], -0.1], [x[1], 0.1]]) {
            out.push(h);
        }
    }
    (c.steps, out)
}

/// A synthetic gait: double support, then alternately one foot swings for `swing` s and lands
/// `step` m ahead of the other.
fn gait(n: usize, swing: f64, step: f64, alternate: bool) -> Vec<(f64, [bool; 2], [f64; 2])> {
    let mut seq = vec![(0.0, [true, true], [0.0, 0.0])];
    let mut t = 0.0;
    let mut x = [0.0, 0.0];
    for k in 0..n {
        let side = if alternate { k % 2 } else { 0 };
        let other = 1 - side;
        t += 0.2;
        let mut c = [true, true];
        c[side] = false;
        seq.push((t, c, x));
        t += swing;
        x[side] = x[other] + step;
        seq.push((t, [true, true], x));
    }
    seq
}

#[test]
fn steps_are_counted_on_a_synthetic_gait() {
    let rules = StepRules::default();
    let (n, strikes) = strike_sides(&gait(8, 0.4, 0.6, true), rules.clone());
    assert_eq!(n, 8);
    assert_eq!(strikes.len(), 8);
    assert!(strikes
        .iter()
        .all(|h| h.counted && (h.length - 0.6).abs() < 1e-12));
    assert_eq!(strikes[0].side, 0);
    assert_eq!(strikes[1].side, 1);
    // The same foot stepping again and again: only the first counts.
    let (n, strikes) = strike_sides(&gait(6, 0.4, 0.6, false), rules.clone());
    assert_eq!((n, strikes.len()), (1, 6));
    // Chatter: swings shorter than min_air_time are not heel strikes.
    let (n, strikes) = strike_sides(&gait(6, 0.05, 0.6, true), rules.clone());
    assert_eq!((n, strikes.len()), (0, 0));
    // Stepping in place (less than min_step_length ahead) is not a step.
    let (n, strikes) = strike_sides(&gait(6, 0.4, 0.01, true), rules.clone());
    assert_eq!((n, strikes.len()), (0, 6));
    // A foot that starts in the air has not lifted off: its landing is no heel strike.
    let seq = vec![
        (0.0, [true, false], [0.0, 0.0]),
        (0.5, [true, true], [0.0, 0.3]),
    ];
    assert_eq!(strike_sides(&seq, rules).0, 0);
}

#[test]
fn walk_result_measures_are_consistent_with_its_heel_strikes() {
    // Untuned feedback does not walk; check that the result's counts and speed agree with its
    // own heel-strike list whatever it did.
    let w = Walker::default_3d();
    let cfg = WalkConfig {
        seconds: 1.0,
        ..WalkConfig::default()
    };
    let r = simulate(&w, &cfg, &mut ZeroFeedback, None);
    let counted = r.heel_strikes.iter().filter(|h| h.counted).count() as u32;
    assert_eq!(counted, r.steps);
    assert!((r.speed - r.distance / r.time).abs() < 1e-12);
}

struct FailAfter(usize);

impl Feedback for FailAfter {
    fn feedback(&mut self, _s: &[f64], out: &mut [f64]) -> Result<(), walk::FeedbackError> {
        if self.0 == 0 {
            return Err("tape exploded".into());
        }
        self.0 -= 1;
        out.iter_mut().for_each(|x| *x = 0.0);
        Ok(())
    }
}

struct Huge;

impl Feedback for Huge {
    fn feedback(&mut self, _s: &[f64], out: &mut [f64]) -> Result<(), walk::FeedbackError> {
        out.iter_mut().for_each(|x| *x = f64::NAN);
        Ok(())
    }
}

#[test]
fn errors_and_bad_configs_are_diverged_results_not_panics() {
    let w = Walker::default_3d();
    let r = simulate(&w, &WalkConfig::default(), &mut FailAfter(100), None);
    assert!(r.diverged && !r.fell);
    assert_eq!(r.end.reason(), "diverged");
    assert!(r.end.detail().contains("tape exploded"), "{}", r.end);
    assert!((r.time - 100.0 * 0.0005).abs() < 1e-12);
    let json = serde_json::to_value(&r).unwrap();
    assert_eq!(json["end"]["reason"], "diverged");
    // NaN feedback is mapped to zero by the sigmoid: the run is the zero-feedback run.
    let a = simulate(&w, &WalkConfig::default(), &mut Huge, None);
    let b = simulate(&w, &WalkConfig::default(), &mut ZeroFeedback, None);
    assert_eq!(a.fitness.to_bits(), b.fitness.to_bits());
    let bad = WalkConfig {
        dt: -1.0,
        ..WalkConfig::default()
    };
    assert!(bad.validate().unwrap_err().to_string().starts_with("dt"));
    let r = simulate(&w, &bad, &mut ZeroFeedback, None);
    assert!(r.diverged && r.end.detail().contains("dt"), "{}", r.end);
}

#[test]
fn sensor_table_names_and_count() {
    let t = sensor_table();
    assert_eq!(t.len(), NUM_SENSORS);
    assert_eq!(NUM_SENSORS, 116);
    assert_eq!(PAPER_TERMINAL_COUNT, 121);
    let w = Walker::default_3d();
    let p = Walker::planar();
    assert_eq!(w.sensor_names(), p.sensor_names());
    assert_eq!(w.num_oscillators(), 12);
    assert_eq!(w.oscillator_names()[1], "hip_r_pitch");
    for (name, at) in [
        ("n0", 0),
        ("n23", 23),
        ("ax_r", offset::ABS_ANGLE),
        ("dax_r", offset::ABS_RATE),
        ("r1x", offset::REL_ANGLE),
        ("r7y", offset::REL_ANGLE + 3 * 2 + 1),
        ("dr1x", offset::REL_RATE),
        ("dr17z", offset::REL_RATE + 35),
        ("s_r", offset::CONTACT),
        ("gx", offset::COM),
        ("dgz", offset::COM_VEL + 2),
    ] {
        assert_eq!(index(&w, name), at, "{name}");
    }
    // The GP terminals are the paper's 116; the extra sensors (r5) follow them.
    assert_eq!(w.terminal_names().len(), NUM_SENSORS);
    assert!(w.terminal_names().iter().zip(&t).all(|(n, s)| *n == s.name));
    assert_eq!(index(&w, "r5x"), offset::TRUNK_ANGLE);
    assert_eq!(index(&w, "dr5z"), offset::TRUNK_RATE + 2);
    let mut names = w.sensor_names().to_vec();
    names.sort();
    names.dedup();
    assert_eq!(names.len(), NUM_READABLE_SENSORS);
    assert!(t
        .iter()
        .all(|s| !s.unit.is_empty() && !s.description.is_empty()));
    assert_eq!(JOINTS.len(), 12);
}

/// Sensor values of the first frame of a walk.
fn first_frame(w: &Walker) -> Vec<f64> {
    let mut tape = Tape {
        interval: 1.0,
        frames: Vec::new(),
    };
    let cfg = WalkConfig {
        seconds: 0.001,
        ..WalkConfig::default()
    };
    simulate(w, &cfg, &mut ZeroFeedback, Some(&mut tape));
    tape.frames[0].1.clone()
}

#[test]
fn sensors_match_the_initial_posture_geometry() {
    for w in [Walker::default_3d(), Walker::planar()] {
        let s = first_frame(&w);
        let g = |n: &str| s[index(&w, n)];
        // Relative angles are the hinge angles of the initial posture.
        assert_eq!(g("r7y"), 0.2);
        assert_eq!(g("r8y"), 0.05);
        assert_eq!(g("r11y"), -0.15);
        assert_eq!(g("r12y"), 0.1);
        assert!((g("r9y") - (0.05 - 0.2)).abs() < 1e-15);
        assert!((g("r13y") - (0.1 + 0.15)).abs() < 1e-15);
        // No DOF: reads 0.
        assert_eq!(g("r8x"), 0.0);
        assert_eq!(g("r9z"), 0.0);
        // Pelvis upright: r1 = 0. Thigh pitch about +y: hip flexion (about -y) pitches the
        // thigh forward, i.e. negative pitch.
        assert!(g("r1y").abs() < 1e-12 && g("r1x").abs() < 1e-12);
        assert!((g("ay_r") + 0.2).abs() < 1e-12, "{}", g("ay_r"));
        assert!((g("ay_l") - 0.15).abs() < 1e-12);
        assert!(g("ax_r").abs() < 1e-12 && g("az_l").abs() < 1e-12);
        // Moving forward at 0.3 m/s without rotation.
        assert!((g("dgx") - 0.3).abs() < 1e-9, "{}", g("dgx"));
        assert!(g("dax_r").abs() < 1e-12 && g("dr7y").abs() < 1e-12);
        // The lowest contact point is exactly at the ground, not yet pressed in: no contact
        // until the first step; the COM is about 0.9 m up, between the feet in y.
        assert_eq!((g("s_r"), g("s_l")), (0.0, 0.0));
        assert!(
            g("gz") > 0.8 && g("gz") < 1.1 && g("gy").abs() < 0.02,
            "{}",
            g("gz")
        );
        assert!(s[..24]
            .iter()
            .enumerate()
            .all(|(i, &y)| y == if i % 2 == 0 { 0.1 } else { 0.0 }));
    }
}

#[test]
fn sensor_rates_match_finite_differences_of_the_angles() {
    let w = Walker::default_3d();
    let fb: Vec<f64> = (0..12).map(|k| 0.8 * ((k * 7 % 5) as f64 - 2.0)).collect();
    let mut tape = Tape {
        interval: 0.0,
        frames: Vec::new(),
    };
    let cfg = WalkConfig {
        seconds: 0.3,
        ..WalkConfig::default()
    };
    simulate(&w, &cfg, &mut Constant(fb), Some(&mut tape));
    let f = &tape.frames;
    assert!(f.len() > 400);
    let dt = f[1].0 - f[0].0;
    let pairs: Vec<(usize, usize)> = (0..6)
        .map(|k| (offset::ABS_ANGLE + k, offset::ABS_RATE + k))
        .chain((0..36).map(|k| (offset::REL_ANGLE + k, offset::REL_RATE + k)))
        .chain((0..3).map(|k| (offset::COM + k, offset::COM_VEL + k)))
        .collect();
    let mut moved = 0;
    for &(a, r) in &pairs {
        let (mut worst, mut scale, mut sq): (f64, f64, f64) = (0.0, 0.0, 0.0);
        // Semi-implicit Euler moves the positions with the new velocities, q_{k+1} = q_k + dt
        // v_{k+1}: compare the forward difference with the rate after the step.
        for k in 1..f.len() - 1 {
            let fd = (f[k + 1].1[a] - f[k].1[a]) / dt;
            let e = (fd - f[k + 1].1[r]).abs();
            worst = worst.max(e);
            sq += e * e;
            scale = scale.max(f[k].1[r].abs());
        }
        let rms = (sq / (f.len() - 2) as f64).sqrt();
        // Largest rate of the same triple (x, y, z of one segment or joint): the within-step
        // nonlinearity of composed rotations is O(dt w^2).
        let nl = if r >= offset::COM_VEL {
            // The COM moves with every segment, turning at up to 10 rad/s here: dt w^2 times
            // a lever of about 0.3 m.
            dt * 100.0 * 0.3
        } else {
            let first = r - (r - offset::ABS_RATE) % 3;
            let wmax = (1..f.len())
                .flat_map(|k| (first..first + 3).map(move |c| f[k].1[c].abs()))
                .fold(0.0, f64::max);
            dt * wmax * wmax
        };
        if scale > 0.05 {
            moved += 1;
        }
        eprintln!(
            "{:6} worst {worst:.2e} rms {rms:.2e} scale {scale:.2e} dt w^2 {nl:.2e}",
            w.sensor_names()[a]
        );
        // Exact for hinges; for Euler angles of a segment and the COM the kinematics is
        // nonlinear within the step (error O(dt * rate^2)). A wrong axis, sign or unit fails by
        // far.
        assert!(
            worst <= 0.01 * scale + 2.0 * nl + 1e-4 && rms <= 0.001 * scale + nl + 1e-5,
            "{}: worst {worst}, rms {rms}, against max rate {scale}",
            w.sensor_names()[a]
        );
        // Hinge angles: semi-implicit Euler makes the forward difference equal the new rate.
        let slot = a.wrapping_sub(offset::REL_ANGLE);
        if (3..36).contains(&slot) {
            for k in 0..f.len() - 1 {
                let fd = (f[k + 1].1[a] - f[k].1[a]) / dt;
                assert!(
                    (fd - f[k + 1].1[r]).abs() < 1e-9 * (1.0 + scale),
                    "{}",
                    w.sensor_names()[a]
                );
            }
        }
    }
    assert!(
        moved > 20,
        "too few sensors moved ({moved}) for a meaningful check"
    );
}

fn airborne(model: &BodyModel) -> SimState {
    SimState::with_config(
        model,
        SimConfig {
            contact: false,
            passive: false,
            ..SimConfig::default()
        },
    )
}

/// What `muscle` alone, fully excited, does on the weightless airborne body in 50 ms from
/// rest: per spanned DOF (name, r_max, first-step generalized force, change of the angle), and
/// the change of the muscle-tendon length.
struct Motion {
    spans: Vec<(String, f64, f64, f64)>,
    shortening: f64,
}

fn single_muscle_motion(model: &BodyModel, name: &str) -> Motion {
    let all = Musculature::default_walker();
    let m = all.muscles[all.index(name).unwrap()].clone();
    let mus = Musculature {
        muscles: vec![m],
        ..all
    }
    .resolve(model, 24)
    .unwrap();
    let mut st = airborne(model);
    let mut ms = MuscleState::new(&mus, model);
    let y = vec![6.2; 24];
    let mut tau = vec![0.0; model.nv()];
    let q0 = st.qpos.clone();
    let (qo, vo) = (model.qpos_offset(), model.qvel_offset());
    let length = |st: &SimState| -> f64 {
        mus.muscles[0]
            .spans
            .iter()
            .map(|s| s.length_change(st.qpos[qo + s.index.unwrap()]))
            .sum()
    };
    let l0 = length(&st);
    let mut tau0 = Vec::new();
    for k in 0..100 {
        muscles(&mus, model, &st, &y, &mut ms, &mut tau, 0.0005);
        if k == 0 {
            tau0 = tau.clone();
        }
        assert!(step(model, &mut st, &tau).is_ok());
    }
    // (The force may be back at zero by now: the unloaded light foot reaches v_max.)
    Motion {
        spans: mus.muscles[0]
            .spans
            .iter()
            .map(|s| {
                let j = s.index.unwrap();
                (
                    s.dof.clone(),
                    s.r_max,
                    tau0[vo + j],
                    st.qpos[qo + j] - q0[qo + j],
                )
            })
            .collect(),
        shortening: l0 - length(&st),
    }
}

#[test]
fn each_muscle_turns_its_joints_the_way_its_moment_arms_say() {
    let mut model = BodyModel::default_3d();
    model.gravity = 0.0;
    // Expected torque sign per spanned DOF, in the DOF conventions of model.rs (flexion,
    // adduction, dorsiflexion, inversion, forward bend, bend right positive).
    let legs: [(&str, &[f64]); 12] = [
        ("iliopsoas", &[1.0]),
        ("gluteus_max", &[-1.0]),
        ("hamstrings", &[-1.0, 1.0]),     // hip extension, knee flexion
        ("rectus_femoris", &[1.0, -1.0]), // hip flexion, knee extension
        ("vasti", &[-1.0]),
        ("biceps_short", &[1.0]),
        ("gastrocnemius", &[1.0, -1.0]), // knee flexion, plantarflexion
        ("soleus", &[-1.0]),
        ("tibialis_ant", &[1.0, 1.0]), // dorsiflexion, inversion
        ("peroneus", &[-1.0, -1.0]),   // plantarflexion, eversion
        ("gluteus_med", &[-1.0]),
        ("adductors", &[1.0]),
    ];
    let mut cases: Vec<(String, Vec<f64>)> = Vec::new();
    for side in ["r", "l"] {
        for (name, signs) in legs {
            cases.push((format!("{name}_{side}"), signs.to_vec()));
        }
    }
    for (name, sign) in [
        ("rectus_abdominis", 1.0),
        ("erector_spinae", -1.0),
        ("obliques_r", 1.0),
        ("obliques_l", -1.0),
        ("deltoid_ant_r", 1.0),
        ("deltoid_post_r", -1.0),
        ("deltoid_ant_l", 1.0),
        ("deltoid_post_l", -1.0),
    ] {
        cases.push((name.to_string(), vec![sign]));
    }
    assert_eq!(cases.len(), 32);
    for (name, signs) in cases {
        let m = single_muscle_motion(&model, &name);
        assert_eq!(m.spans.len(), signs.len(), "{name}");
        for ((dof, _, tau, dq), &sign) in m.spans.iter().zip(&signs) {
            // The muscle's torque turns the joint the expected way.
            assert!(
                tau * sign > 0.0,
                "{name}: torque {tau} on {dof}, expected sign {sign}"
            );
            // A one-joint muscle moves its joint that way (for two-joint muscles the light
            // distal segment's reaction can turn the proximal joint the other way).
            if signs.len() == 1 {
                assert!(
                    dq * sign > 1e-4,
                    "{name} moved {dof} by {dq}, expected sign {sign}"
                );
            }
        }
        // Starting from rest with nothing else acting, the muscle's work is the body's kinetic
        // energy: it must have shortened.
        assert!(m.shortening > 0.0, "{name}: shortening {}", m.shortening);
    }
}

#[test]
fn planar_walker_drops_the_lateral_spans() {
    let w = Walker::planar();
    let m = &w.muscles().muscles[w.muscles().index("gluteus_med_r").unwrap()];
    assert!(m.spans.iter().all(|s| s.index.is_none()));
    let m = &w.muscles().muscles[w.muscles().index("tibialis_ant_r").unwrap()];
    assert_eq!(m.spans.iter().filter(|s| s.index.is_some()).count(), 1);
    let s = first_frame(&w);
    for n in ["ax_r", "r7x", "r7z", "r2x", "gy", "dgy"] {
        assert!(s[index(&w, n)].abs() < 1e-12, "{n}: {}", s[index(&w, n)]);
    }
}

#[test]
fn configs_override_partially_from_toml_and_reject_unknown_keys() {
    let c: WalkConfig = toml::from_str("seconds = 5.0\n[fitness]\nsteps = 50.0\n").unwrap();
    assert_eq!(c.seconds, 5.0);
    assert_eq!(c.fitness.steps, 50.0);
    assert_eq!(c.fitness.distance, 10.0);
    assert_eq!(c.stop_after_steps, 8);
    assert!(toml::from_str::<WalkConfig>("secs = 5.0").is_err());
    let n: NeuralModel = toml::from_str("[sigmoid]\ngain = 2.0\n").unwrap();
    assert_eq!(n.num_oscillators(), 12);
    assert_eq!(n.sigmoid.gain, 2.0);
    assert_eq!(n.sigmoid.range, 5.0);
    assert!(toml::from_str::<NeuralModel>("[sigmoid]\ngian = 2.0\n").is_err());
    let m: Musculature = toml::from_str("[activation]\ny_ref = 3.1\n").unwrap();
    assert_eq!(m.len(), 32);
    assert_eq!(m.activation.y_ref, 3.1);
}

#[test]
fn walker_is_send_and_sync() {
    fn check<T: Send + Sync>() {}
    check::<Walker>();
    check::<WalkResult>();
}

/// Co-contraction of the ankle muscles on the airborne foot (gravity off) at step `dt`: returns
/// the largest ankle rate over the last 0.2 s of 0.5 s, or None if the body step diverged.
fn ankle_cocontraction(stabilize: bool, dt: f64) -> Option<f64> {
    let mut model = BodyModel::default_3d();
    model.gravity = 0.0;
    let all = Musculature::default_walker();
    let pick = ["soleus_r", "tibialis_ant_r", "gastrocnemius_r"];
    let mus = Musculature {
        muscles: all
            .muscles
            .iter()
            .filter(|m| pick.contains(&m.name.as_str()))
            .cloned()
            .collect(),
        stabilize_damping: stabilize,
        ..all
    }
    .resolve(&model, 24)
    .unwrap();
    let mut st = SimState::with_config(
        &model,
        SimConfig {
            contact: false,
            dt,
            ..SimConfig::default()
        },
    );
    let mut ms = MuscleState::new(&mus, &model);
    let y = vec![6.2; 24];
    let mut tau = vec![0.0; model.nv()];
    let j = model.qvel_offset() + model.dof_index("ankle_r_dorsi").unwrap();
    let mut peak: f64 = 0.0;
    let n = (0.5 / dt).round() as usize;
    for k in 0..n {
        muscles(&mus, &model, &st, &y, &mut ms, &mut tau, dt);
        // The muscles' damping goes with their torques (what walk_step does).
        st.dof_damping.copy_from_slice(&ms.damping);
        if !step(&model, &mut st, &tau).is_ok() {
            return None;
        }
        // After the initial swing to the muscles' equilibrium (0.3 s).
        if k >= 6 * n / 10 {
            peak = peak.max(st.qvel[j].abs());
        }
    }
    Some(peak)
}

#[test]
fn muscle_damping_on_the_light_foot_needs_the_implicit_step() {
    // Fully activated ankle muscles are a stiff damper (over 100 N m s/rad) on the foot's
    // 0.007 kg m^2: an explicit step of 0.5 ms is unstable there and the force-velocity
    // saturation bounds the instability to a chatter. The reference is the explicit step at
    // 1/32 of that (h D / I about 0.3, stable and converged): the foot still drifts towards the
    // muscles' equilibrium at 0.43 rad/s. The implicit step at 0.5 ms must match it; the plain
    // explicit one must not (measured: implicit 0.4292, explicit 1.19, converged 0.4305; the
    // per-DOF factor this replaced gave 0.012, a foot wrongly held still).
    let converged = ankle_cocontraction(false, 0.0005 / 32.0).expect("fine explicit diverged");
    let implicit = ankle_cocontraction(true, 0.0005).expect("implicit step diverged");
    assert!(
        (implicit - converged).abs() < 0.01 * converged,
        "implicit {implicit} rad/s, converged {converged} rad/s"
    );
    if let Some(explicit) = ankle_cocontraction(false, 0.0005) {
        assert!(
            (explicit - converged).abs() > 0.5 * converged,
            "the explicit step at 0.5 ms should chatter: {explicit} rad/s"
        );
    }
}

#[test]
fn each_fall_rule_fires_and_without_them_the_body_sinks_as_a_diverged_result() {
    let w = Walker::default_3d();
    let only = |fall: FallRules| WalkConfig {
        seconds: 5.0,
        fall,
        ..WalkConfig::default()
    };
    let off = FallRules {
        min_pelvis_height: f64::NEG_INFINITY,
        max_trunk_tilt: f64::INFINITY,
        max_pelvis_roll: f64::INFINITY,
        non_foot_contact: false,
    };
    let r = simulate(&w, &WalkConfig::default(), &mut ZeroFeedback, None);
    assert!(r.end.detail().starts_with("pelvis at"), "{}", r.end);
    let r = simulate(
        &w,
        &only(FallRules {
            non_foot_contact: true,
            ..off.clone()
        }),
        &mut ZeroFeedback,
        None,
    );
    assert!(
        r.fell && r.end.detail().contains("touched the ground"),
        "{}",
        r.end
    );
    let r = simulate(
        &w,
        &only(FallRules {
            max_trunk_tilt: 0.3,
            ..off.clone()
        }),
        &mut ZeroFeedback,
        None,
    );
    assert!(
        r.fell && r.end.detail().starts_with("trunk tilted"),
        "{}",
        r.end
    );
    // The pelvis-roll rule (off by default) reads the obliquity, either way: the roll r1x
    // while the pitch is small.
    let mut tape = Tape {
        interval: 0.0005,
        frames: Vec::new(),
    };
    // Per frame: the pelvic obliquity (the angle of the pelvis's y axis from the horizontal)
    // and the pelvis's Euler pitch.
    let mut sideways = Probe::new(|f: &Frame<'_>| {
        let r = f.state.xrot[0];
        (r[(2, 1)].asin(), (-r[(2, 0)]).asin())
    });
    let cfg = only(FallRules {
        max_pelvis_roll: 0.05,
        ..off.clone()
    });
    let r = simulate(&w, &cfg, &mut ZeroFeedback, Some(&mut tape));
    simulate(&w, &cfg, &mut ZeroFeedback, Some(&mut sideways));
    match &r.end {
        walk::EndReason::Fell(walk::Fall::PelvisRolled { roll, max }) => {
            assert_eq!(*max, 0.05);
            assert!(roll.abs() > 0.05, "{roll}");
            // The frames before the fall are within the bound; the final frame is the state
            // that broke the rule, and its roll r1x is the obliquity's sign and about its
            // size (asin(cos(pitch) sin(roll))).
            let (last, before) = sideways.out.split_last().unwrap();
            assert!(before.iter().all(|(o, _)| o.abs() <= 0.05));
            assert_eq!(last.0.to_bits(), roll.to_bits());
            let (r1x, pitch) = (tape.frames.last().unwrap().1[index(&w, "r1x")], last.1);
            assert!(
                ((r1x.sin() * pitch.cos()).asin() - roll).abs() < 1e-12,
                "{r1x} {pitch}"
            );
        }
        e => panic!("{e}"),
    }
    // The planar body has no roll: the rule never fires there.
    let p = simulate(&Walker::planar(), &cfg, &mut ZeroFeedback, None);
    assert!(!p.end.detail().contains("rolled"), "{}", p.end);
    // Files leave the rule out while it is off, and carry it when set.
    let text = |c: &WalkConfig| toml::to_string(c).unwrap();
    assert!(!text(&WalkConfig::default()).contains("max_pelvis_roll"));
    let back: WalkConfig = toml::from_str(&text(&cfg)).unwrap();
    assert_eq!(back.fall.max_pelvis_roll, 0.05);
    // An upper bound at or below 0, -inf or NaN is refused, naming the key; so is a NaN
    // pelvis height.
    for bad in [0.0, -0.2, f64::NEG_INFINITY, f64::NAN] {
        for (key, rules) in [
            (
                "max_pelvis_roll",
                FallRules {
                    max_pelvis_roll: bad,
                    ..off.clone()
                },
            ),
            (
                "max_trunk_tilt",
                FallRules {
                    max_trunk_tilt: bad,
                    ..off.clone()
                },
            ),
        ] {
            let e = only(rules).validate().unwrap_err();
            assert!(e.to_string().contains(key), "{e}");
        }
    }
    let e = only(FallRules {
        min_pelvis_height: f64::NAN,
        ..off.clone()
    })
    .validate()
    .unwrap_err();
    assert!(e.to_string().contains("min_pelvis_height"), "{e}");
    // No fall rule: the collapsed body (contact only on the feet) sinks through the ground and
    // the body step reports it; the walk ends as diverged, scored, without a panic.
    let r = simulate(&w, &only(off), &mut ZeroFeedback, None);
    assert!(r.diverged && !r.fell, "{}", r.end);
    assert!(r.end.detail().contains("BelowGround"), "{}", r.end);
    // The body's own divergence reaches the end reason typed.
    assert!(
        matches!(
            r.end,
            EndReason::Diverged(walk::WalkDivergence::Body {
                divergence: Divergence::BelowGround { .. },
                ..
            })
        ),
        "{:?}",
        r.end
    );
    assert!(r.fitness.is_finite());
}

/// A scripted kinematic gait on the planar body: the pelvis moves forward at 0.5 m/s, the hips
/// swing +-0.3 rad in antiphase with a 1 s stride, the swing knee flexes by 0.8 sin(pi s) over
/// the half-cycle s, the feet stay flat, and the pelvis height puts the stance foot 1 mm into
/// the ground (the swing foot lands when it comes down to the stance foot's level, with the
/// knee still bent and the shank vertical, about 0.1 s before the half-cycle ends). Contact comes from
/// the real contact stage; the step counter sees its flags and the real ankle positions.
#[test]
fn steps_are_counted_on_a_scripted_gait_with_real_contact_detection() {
    let model = BodyModel::planar();
    let mut st = SimState::new(&model);
    let dof = |n: &str| model.dof_index(n).unwrap();
    let (hr, kr, ar) = (dof("hip_r_flex"), dof("knee_r_flex"), dof("ankle_r_dorsi"));
    let (hl, kl, al) = (dof("hip_l_flex"), dof("knee_l_flex"), dof("ankle_l_dorsi"));
    let (rx, rz) = (dof("root_x"), dof("root_z"));
    let foot = [
        model.segment_index("foot_r").unwrap(),
        model.segment_index("foot_l").unwrap(),
    ];
    let side_of = |i: usize| match model.contact_points[i].side {
        Some(Side::Right) => 0,
        Some(Side::Left) => 1,
        None => 2,
    };
    let pi = std::f64::consts::PI;
    let dt = 0.0005;
    let mut counter: Option<StepCounter> = None;
    let mut strikes = Vec::new();
    for k in 0..=8000 {
        let t = k as f64 * dt;
        // Half-cycle s in [0, 1): the right leg swings in the first half of each stride.
        let half = (2.0 * t).floor() as i64;
        let s = 2.0 * t - half as f64;
        let swing_right = half % 2 == 0;
        let knee = 0.8 * (pi * s).sin();
        let (knee_r, knee_l) = if swing_right {
            (knee, 0.0)
        } else {
            (0.0, knee)
        };
        // The swing leg's hip goes from -0.3 to +0.3 rad during its half-cycle.
        let hip_r = -0.3 * (2.0 * pi * t).cos();
        st.qpos.iter_mut().for_each(|q| *q = 0.0);
        st.qpos[rx] = 0.5 * t;
        st.qpos[hr] = hip_r;
        st.qpos[hl] = -hip_r;
        st.qpos[kr] = knee_r;
        st.qpos[kl] = knee_l;
        st.qpos[ar] = knee_r - hip_r;
        st.qpos[al] = knee_l + hip_r;
        st.refresh(&model);
        let stance = if swing_right { 1 } else { 0 };
        let low = st
            .contacts
            .iter()
            .enumerate()
            .filter(|(i, _)| side_of(*i) == stance)
            .map(|(_, c)| c.pos.z)
            .fold(f64::INFINITY, f64::min);
        st.qpos[rz] = -low - 0.001;
        st.refresh(&model);
        forward(&model, &mut st, true);
        let mut contact = [false; 2];
        for (i, c) in st.contacts.iter().enumerate() {
            if side_of(i) < 2 && c.active {
                contact[side_of(i)] = true;
            }
        }
        let ankle = [
            [st.xpos[foot[0]].x, st.xpos[foot[0]].y],
            [st.xpos[foot[1]].x, st.xpos[foot[1]].y],
        ];
        match counter.as_mut() {
            None => counter = Some(StepCounter::new(StepRules::default(), contact, t)),
            Some(c) => {
                if let Some(h) = c.update(t, contact, ankle) {
                    strikes.push(h);
                }
            }
        }
    }
    let c = counter.unwrap();
    // Eight half-cycles in 4 s, each ending with the swing foot landing ahead: 8 steps,
    // alternating, right first, in the second half of each half-cycle; same-foot strikes are a
    // stride (0.5 m, 1 s) apart.
    assert_eq!(c.steps, 8, "{strikes:?}");
    assert!(strikes.iter().all(|h| h.counted), "{strikes:?}");
    for (i, h) in strikes.iter().enumerate() {
        assert_eq!(h.side, i % 2, "{strikes:?}");
        let end = 0.5 * (i + 1) as f64;
        assert!(h.time > end - 0.25 && h.time <= end, "{strikes:?}");
        assert!(h.length > 0.1 && h.length < 0.55, "{strikes:?}");
        if i >= 2 {
            let prev = &strikes[i - 2];
            assert!((h.x - prev.x - 0.5).abs() < 1e-3, "{strikes:?}");
            assert!((h.time - prev.time - 1.0).abs() < 1e-3, "{strikes:?}");
        }
    }
}

#[test]
fn initial_posture_puts_both_flat_feet_at_the_ground() {
    for w in [Walker::default_3d(), Walker::planar()] {
        let mut st = SimState::new(w.body());
        w.initial_state(&mut st);
        let mut low = [f64::INFINITY; 2];
        let mut high = [f64::NEG_INFINITY; 2];
        for (c, p) in st.contacts.iter().zip(&w.body().contact_points) {
            let side = match p.side {
                Some(Side::Right) => 0,
                _ => 1,
            };
            low[side] = low[side].min(c.pos.z);
            high[side] = high[side].max(c.pos.z);
        }
        let lowest = low[0].min(low[1]);
        assert!(lowest.abs() < 1e-12, "{lowest}");
        for s in 0..2 {
            // Flat: heel and toe points at one height; the two feet within 1 cm of each other.
            assert!(
                high[s] - low[s] < 1e-9,
                "foot {s} not flat: {} .. {}",
                low[s],
                high[s]
            );
            assert!(
                low[s] - lowest < 0.01,
                "foot {s} {} m above the ground",
                low[s]
            );
        }
    }
}

#[test]
fn initial_speeds_set_the_centre_of_mass_velocity() {
    for planar in [false, true] {
        let w = if planar {
            Walker::planar()
        } else {
            Walker::default_3d()
        };
        let initial = InitialPosture {
            forward_speed: 1.1,
            lateral_speed: -0.2,
            ..w.initial().clone()
        };
        let w = w.with_initial(initial).unwrap();
        let mut st = SimState::new(w.body());
        w.initial_state(&mut st);
        let v = st.sensors.com_velocity;
        assert!((v.x - 1.1).abs() < 1e-12, "{v}");
        // The planar body cannot move sideways and ignores the lateral speed.
        let vy = if planar { 0.0 } else { -0.2 };
        assert!((v.y - vy).abs() < 1e-12, "{v}");
        assert!(v.z.abs() < 1e-12, "{v}");
    }
    let (body, muscles, neural, mut initial) = Walker::default_3d().into_parts();
    initial.lateral_speed = f64::NAN;
    assert!(Walker::new(body, muscles, neural, initial).is_err());
}

/// Reads `r5y` and `dr5y` (the trunk pitch and its rate) and the pelvis and waist pitches at
/// every step; drives nothing.
struct TrunkProbe(Vec<[f64; 6]>);

impl Feedback for TrunkProbe {
    fn feedback(&mut self, s: &[f64], out: &mut [f64]) -> Result<(), walk::FeedbackError> {
        let at = |o: usize| s[o + 1];
        self.0.push([
            at(offset::TRUNK_ANGLE),
            at(offset::TRUNK_RATE),
            at(offset::REL_ANGLE),
            at(offset::REL_RATE),
            at(offset::REL_ANGLE + 3),
            at(offset::REL_RATE + 3),
        ]);
        out.iter_mut().for_each(|x| *x = 0.0);
        Ok(())
    }
}

/// `r5` is the upper torso's orientation in the world: in the planar body, where pitches add,
/// the trunk pitch is the pelvis pitch plus the waist flexion (`r5y = r1y + r2y`), and its rate
/// likewise; a controller reading it changes nothing in the walk.
#[test]
fn r5_is_the_trunk_orientation_and_reading_it_changes_nothing() {
    let w = Walker::planar();
    let cfg = WalkConfig {
        seconds: 0.3,
        ..WalkConfig::default()
    };
    let mut probe = TrunkProbe(Vec::new());
    let r = simulate(&w, &cfg, &mut probe, None);
    assert!(probe.0.len() > 100);
    let moved = probe.0.iter().any(|v| v[0].abs() > 1e-3);
    assert!(moved, "the trunk never pitched");
    for v in &probe.0 {
        assert!((v[0] - (v[2] + v[4])).abs() < 1e-9, "{v:?}");
        assert!((v[1] - (v[3] + v[5])).abs() < 1e-9, "{v:?}");
    }
    let zero = simulate(&w, &cfg, &mut ZeroFeedback, None);
    assert_eq!(r.distance.to_bits(), zero.distance.to_bits());
    assert_eq!(r.time.to_bits(), zero.time.to_bits());
}

#[test]
fn trunk_lean_is_the_angle_the_tilt_rule_reads() {
    for w in [Walker::default_3d(), Walker::planar()] {
        let name = &w.body().name;
        let fb: Vec<f64> = (0..12).map(|k| 0.3 * (k as f64 - 5.5)).collect();
        let mut tape = Probe::new(|f: &Frame<'_>| {
            let r = f.state.xrot[f.walker.trunk()];
            r[(2, 2)].clamp(-1.0, 1.0).acos()
        });
        let free = simulate(
            &w,
            &WalkConfig::default(),
            &mut Constant(fb.clone()),
            Some(&mut tape),
        );
        // Frames see the state before each step; the walk's measure sees it after each. They
        // share every state but the first and the last.
        let shared = &tape.out[1..];
        let frame_max = shared.iter().cloned().fold(0.0, f64::max);
        let frame_mean = shared.iter().sum::<f64>() / shared.len() as f64;
        assert!(free.trunk_lean_max >= frame_max, "{name}: {free:?}");
        assert!(free.trunk_lean_max > 0.0 && free.trunk_lean_mean > 0.0);
        assert!(free.trunk_lean_mean <= free.trunk_lean_max);
        let n = shared.len() as f64;
        assert!(
            (free.trunk_lean_mean - frame_mean).abs() <= 2.0 * free.trunk_lean_max / n,
            "{name}: mean {} against the frames' {frame_mean}",
            free.trunk_lean_mean
        );
        // A tilt rule below the walk's largest lean ends it as tilted, and the lean it
        // reports is the tilt the rule saw at the fall.
        let mut cfg = WalkConfig::default();
        cfg.fall.max_trunk_tilt = 0.5 * free.trunk_lean_max;
        let strict = simulate(&w, &cfg, &mut Constant(fb), None);
        match &strict.end {
            EndReason::Fell(walk::Fall::TrunkTilted { tilt, max }) => {
                assert_eq!(*max, cfg.fall.max_trunk_tilt);
                assert_eq!(tilt.to_bits(), strict.trunk_lean_max.to_bits(), "{name}");
            }
            e => panic!("{name}: {e:?} (lean {})", free.trunk_lean_max),
        }
        assert!(strict.time < free.time);
    }
}

#[test]
fn an_alternating_start_puts_the_left_leg_and_right_arm_half_a_cycle_out() {
    use biped_sim::oscillators::{alternate_indices, by_name, ALTERNATE};
    let neurons = |w: &Walker| {
        let mut tape = Probe::new(|f: &Frame<'_>| f.neurons.to_vec());
        let cfg = WalkConfig {
            seconds: 0.3,
            ..WalkConfig::default()
        };
        simulate(w, &cfg, &mut ZeroFeedback, Some(&mut tape));
        tape.out
    };
    let with = |a: f64| {
        let w = Walker::planar();
        let initial = InitialPosture {
            alternate: a,
            ..w.initial().clone()
        };
        w.with_initial(initial)
    };
    let (hip_r, hip_l) = (
        by_name("hip_r_pitch").unwrap(),
        by_name("hip_l_pitch").unwrap(),
    );
    let (sh_r, sh_l) = (
        by_name("shoulder_r_pitch").unwrap(),
        by_name("shoulder_l_pitch").unwrap(),
    );
    // With zero feedback and no connections every oscillator runs alone, and an oscillator
    // whose flexor and extensor start swapped runs as its partner with the two swapped: bit
    // for bit, since the two neurons' equations are the same.
    let standard = neurons(&with(0.0).unwrap());
    let alternate = neurons(&with(1.0).unwrap());
    assert!(standard.len() > 500);
    for (y0, y1) in standard.iter().zip(&alternate) {
        // The standard start: the legs in phase.
        assert_eq!(y0[hip_l.flexor].to_bits(), y0[hip_r.flexor].to_bits());
        // The alternating start: the left hip is the right one swapped, the right shoulder
        // the left one swapped; the others are as in the standard start.
        assert_eq!(y1[hip_l.flexor].to_bits(), y1[hip_r.extensor].to_bits());
        assert_eq!(y1[hip_l.extensor].to_bits(), y1[hip_r.flexor].to_bits());
        assert_eq!(y1[sh_r.flexor].to_bits(), y1[sh_l.extensor].to_bits());
        assert_eq!(y1[hip_r.flexor].to_bits(), y0[hip_r.flexor].to_bits());
    }
    // The outputs really differ over time (the oscillators are not at rest).
    assert!(alternate
        .iter()
        .any(|y| (y[hip_l.flexor] - y[hip_r.flexor]).abs() > 0.5));
    assert_eq!(alternate_indices().len(), ALTERNATE.len());
    // The default is 0, left out of files; values outside 0-1 do not build a walker.
    assert_eq!(InitialPosture::default().alternate, 0.0);
    assert!(!toml::to_string(&InitialPosture::default())
        .unwrap()
        .contains("alternate"));
    for bad in [-0.1, 1.5, f64::NAN] {
        let e = with(bad).unwrap_err();
        assert!(e.to_string().contains("initial.alternate"), "{e}");
    }
}
