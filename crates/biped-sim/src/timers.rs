//! Opt-in per-stage timers, one [`Stage`] enum for the stages of the body step
//! ([`crate::step`]) and of the walking step ([`crate::walk::walk_step`]). When timing is off no
//! clock is read (one predictable branch per stage).

use serde::Serialize;
use std::time::Instant;

/// The stages of a step, for timing: the body step's (`Kinematics` .. `Sensors`) and the walk
/// step's (`Terminals` .. `Gait`, with `Body` the whole body step).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stage {
    /// kinematics.rs
    Kinematics,
    /// contact.rs
    Contact,
    /// passive.rs
    Passive,
    /// dynamics.rs
    Dynamics,
    /// integrate.rs
    Integrate,
    /// sensors.rs (including the post-step kinematics)
    Sensors,
    /// Walk: the sensor vector (terminals.rs).
    Terminals,
    /// Walk: the feedback networks.
    Feedback,
    /// Walk: the oscillators (neural.rs).
    Neural,
    /// Walk: the muscles (muscle.rs).
    Muscles,
    /// Walk: the balance aid (`Assist`).
    Aid,
    /// Walk: the whole body step (sim.rs).
    Body,
    /// Walk: heel strikes, fall and stop rules.
    Gait,
}

impl Stage {
    /// Number of stages.
    pub const COUNT: usize = 13;
    /// The body step's stages, in order.
    pub const BODY_STEP: [Stage; 6] = [
        Stage::Kinematics,
        Stage::Contact,
        Stage::Passive,
        Stage::Dynamics,
        Stage::Integrate,
        Stage::Sensors,
    ];
    /// The walking step's stages, in order.
    pub const WALK_STEP: [Stage; 7] = [
        Stage::Terminals,
        Stage::Feedback,
        Stage::Neural,
        Stage::Muscles,
        Stage::Aid,
        Stage::Body,
        Stage::Gait,
    ];

    /// Name in reports (snake case).
    pub fn name(self) -> &'static str {
        match self {
            Stage::Kinematics => "kinematics",
            Stage::Contact => "contact",
            Stage::Passive => "passive",
            Stage::Dynamics => "dynamics",
            Stage::Integrate => "integrate",
            Stage::Sensors => "sensors",
            Stage::Terminals => "terminals",
            Stage::Feedback => "feedback",
            Stage::Neural => "neural",
            Stage::Muscles => "muscles",
            Stage::Aid => "aid",
            Stage::Body => "body",
            Stage::Gait => "gait",
        }
    }
}

/// Accumulated wall-clock time per stage over `steps` steps.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize)]
pub struct StageTimers {
    /// Steps timed.
    pub steps: u64,
    /// Total time per stage, s, indexed by `Stage as usize`.
    total: [f64; Stage::COUNT],
    /// The clock at the last [`StageTimers::lap`] (or [`StageTimers::begin_step`]).
    #[serde(skip)]
    last: Option<Instant>,
}

impl StageTimers {
    /// Starts timing a stage if `enabled`.
    #[inline(always)]
    pub fn start(enabled: bool) -> Option<Instant> {
        if enabled {
            Some(Instant::now())
        } else {
            None
        }
    }

    /// Adds the time since `t0` (if any) to `stage`.
    #[inline(always)]
    pub fn stop(&mut self, stage: Stage, t0: Option<Instant>) {
        if let Some(t0) = t0 {
            self.total[stage as usize] += t0.elapsed().as_secs_f64();
        }
    }

    /// Counts a step and starts its clock (for stages timed back to back with
    /// [`StageTimers::lap`]).
    #[inline(always)]
    pub fn begin_step(&mut self) {
        self.last = Some(Instant::now());
        self.steps += 1;
    }

    /// Adds the time since the last lap to `stage`: one clock read per stage boundary.
    #[inline(always)]
    pub fn lap(&mut self, stage: Stage) {
        let now = Instant::now();
        if let Some(last) = self.last {
            self.total[stage as usize] += (now - last).as_secs_f64();
        }
        self.last = Some(now);
    }

    /// Total time in `stage`, s.
    pub fn total(&self, stage: Stage) -> f64 {
        self.total[stage as usize]
    }

    /// Mean time per step of `stage`, microseconds.
    pub fn per_step_us_of(&self, stage: Stage) -> f64 {
        self.total(stage) * 1e6 / self.steps.max(1) as f64
    }

    /// Mean time per step of each body-step stage, microseconds, in [`Stage::BODY_STEP`] order.
    pub fn per_step_us(&self) -> [(&'static str, f64); 6] {
        Stage::BODY_STEP.map(|s| (s.name(), self.per_step_us_of(s)))
    }
}
