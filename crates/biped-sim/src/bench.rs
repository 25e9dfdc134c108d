//! Speed measurement ([`bench_standing`]): the full body standing on the ground under a PD
//! posture controller, against baselines measured in the same call.

use crate::model::BodyModel;
use crate::posture::PostureController;
use crate::state::{SimConfig, SimState};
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
        crate::dynamics::aba(model, &mut st3);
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
