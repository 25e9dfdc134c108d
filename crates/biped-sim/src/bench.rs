//! Speed measurements: [`bench_standing`], the full body standing on the ground under a PD
//! posture controller, against baselines measured in the same call; [`bench_walk`], the walking
//! step with zero feedback against the body step inside it, stage by stage.

use crate::model::BodyModel;
use crate::posture::PostureController;
use crate::state::{SimConfig, SimState};
use crate::timers::{Stage, StageTimers};
use crate::walk::{simulate, walk_step, WalkConfig, WalkData, Walker, ZeroFeedback};
use serde::Serialize;
use std::time::Instant;

/// Result of [`bench_standing`]. Times are wall-clock on the calling thread.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BenchReport {
    /// Model name.
    pub model: String,
    /// Velocity DOFs (nv).
    pub nv: usize,
    /// Steps timed per measurement.
    pub steps: usize,
    /// Time step, s.
    pub dt: f64,
    /// Full step (contact, passive, ABA, integration, outputs, PD controller), microseconds.
    pub us_per_step: f64,
    /// The same step with contact off, microseconds.
    pub us_per_step_no_contact: f64,
    /// Plain forward dynamics (kinematics + ABA, no contact, no passive), microseconds.
    pub us_per_aba: f64,
    /// `us_per_step / us_per_aba`.
    pub ratio_to_aba: f64,
    /// Mean time per step of each stage (from the opt-in timers, a separate timed run; the
    /// clock reads add overhead), microseconds.
    pub stages_us: Vec<(String, f64)>,
    /// Vertical ground reaction force over body weight at the end of the timed run (should be
    /// about 1: a check that the body really stood).
    pub grf_over_weight: f64,
    /// The first step of the settling or the timed run that did not succeed (diverged or bad
    /// input), as `step N: outcome`; the timings of such a run mean nothing.
    pub failed_step: Option<String>,
}

/// Settles the body on the ground for 1 s under a PD posture controller, then times `steps`
/// steps with contact, the same steps with contact off, and plain kinematics + ABA.
pub fn bench_standing(model: &BodyModel, steps: usize) -> BenchReport {
    let steps = steps.max(1);
    let cfg = SimConfig::default();
    let pd = PostureController::new(model, 2000.0, 20.0, cfg.dt).balance(model, 2000.0, 1000.0);
    let mut st = SimState::with_config(model, cfg);
    let mut tau = vec![0.0; model.nv()];
    let mut failed_step = None;
    for i in 0..2000 {
        pd.torques(model, &st, &mut tau);
        let outcome = crate::sim::step(model, &mut st, &tau);
        if !outcome.is_ok() && failed_step.is_none() {
            failed_step = Some(format!("settling step {}: {outcome:?}", i + 1));
        }
    }
    let settled = st.clone();

    let run = |st: &mut SimState, tau: &mut [f64], failed: &mut Option<String>| {
        let t0 = Instant::now();
        for i in 0..steps {
            pd.torques(model, st, tau);
            let outcome = crate::sim::step(model, st, tau);
            if !outcome.is_ok() && failed.is_none() {
                *failed = Some(format!("timed step {}: {outcome:?}", i + 1));
            }
        }
        t0.elapsed().as_secs_f64() * 1e6 / steps as f64
    };
    let us_per_step = run(&mut st, &mut tau, &mut failed_step);
    let weight = model.total_mass() * model.gravity;
    let grf_over_weight = st.sensors.grf.z / weight;

    let mut st2 = settled.clone();
    st2.config.contact = false;
    let us_per_step_no_contact = run(&mut st2, &mut tau, &mut None);

    let mut st3 = settled.clone();
    st3.config.contact = false;
    st3.config.passive = false;
    crate::contact::no_contact(&mut st3);
    crate::passive::no_passive(&mut st3);
    let t0 = Instant::now();
    for _ in 0..steps {
        crate::kinematics::kinematics(model, &mut st3);
        st3.qfrc_total.copy_from_slice(&tau);
        crate::dynamics::aba(model, &mut st3, 0.0);
    }
    let us_per_aba = t0.elapsed().as_secs_f64() * 1e6 / steps as f64;

    let mut st4 = settled;
    st4.config.timers = true;
    let _ = run(&mut st4, &mut tau, &mut None);
    let stages_us = st4
        .timers
        .per_step_us()
        .iter()
        .map(|(n, t)| (n.to_string(), *t))
        .collect();

    BenchReport {
        model: model.name.clone(),
        nv: model.nv(),
        steps,
        dt: cfg.dt,
        us_per_step,
        us_per_step_no_contact,
        us_per_aba,
        ratio_to_aba: us_per_step / us_per_aba,
        stages_us,
        grf_over_weight,
        failed_step,
    }
}

/// Wall-clock split of a walk ([`bench_walk`]).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct WalkBenchReport {
    /// Steps timed.
    pub steps: usize,
    /// Whole walking simulation (sensors, feedback, neurons, muscles, body, gait checks) per
    /// step, untimed run, microseconds.
    pub us_per_step_walk: f64,
    /// The body step alone ([`crate::step`]) per step, timed inside the walk, microseconds.
    pub us_per_body_step: f64,
    /// Everything else per step (sensors, feedback, neurons, muscles, aid, gait), microseconds.
    pub us_per_neuromuscular: f64,
    /// `us_per_step_walk / us_per_body_step`.
    pub ratio: f64,
    /// Mean time per step of each stage in the timed runs ([`Stage::WALK_STEP`]: terminals,
    /// feedback, neural, muscles, aid, body, gait; best of 5), microseconds (clock reads add
    /// about 0.03 us each).
    pub stages_us: Vec<(String, f64)>,
}

/// Times walks with zero feedback until at least `steps` steps ran: the whole simulation per
/// step against the body step alone. Each figure is the best of 5 repetitions (the machine is
/// shared; the minimum is the least disturbed).
pub fn bench_walk(walker: &Walker, steps: usize) -> WalkBenchReport {
    let cfg = WalkConfig {
        stop_after_steps: 0,
        ..WalkConfig::default()
    };
    let mut total = 0usize;
    let mut us_walk = f64::INFINITY;
    for _ in 0..5 {
        let mut n = 0usize;
        let t0 = Instant::now();
        while n < steps.max(1) {
            let r = simulate(walker, &cfg, &mut ZeroFeedback, None);
            n += (r.time / cfg.dt).round() as usize;
        }
        us_walk = us_walk.min(t0.elapsed().as_secs_f64() * 1e6 / n as f64);
        total = n;
    }
    let mut stages = [f64::INFINITY; Stage::WALK_STEP.len()];
    for _ in 0..5 {
        let mut t = StageTimers::default();
        while (t.steps as usize) < steps.max(1) {
            let mut data = WalkData::new(walker, &cfg);
            data.timers = Some(t);
            while walk_step(walker, &cfg, &mut data, &mut ZeroFeedback).is_running() {}
            t = data.timers.expect("set above");
        }
        for (best, s) in stages.iter_mut().zip(Stage::WALK_STEP) {
            *best = best.min(t.per_step_us_of(s));
        }
    }
    let us_body = stages[5];
    WalkBenchReport {
        steps: total,
        us_per_step_walk: us_walk,
        us_per_body_step: us_body,
        us_per_neuromuscular: us_walk - us_body,
        ratio: us_walk / us_body,
        stages_us: Stage::WALK_STEP
            .iter()
            .zip(stages)
            .map(|(s, x)| (s.name().to_string(), x))
            .collect(),
    }
}
