//! Opt-in per-stage timers. When `SimConfig::timers` is false no clock is read (one predictable
//! branch per stage).

use serde::Serialize;
use std::time::Instant;

/// The stages of a step, for timing.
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
}

/// Accumulated wall-clock time per stage over `steps` steps.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize)]
pub struct StageTimers {
    /// Steps timed.
    pub steps: u64,
    /// Total time in kinematics, s.
    pub kinematics: f64,
    /// Total time in contact, s.
    pub contact: f64,
    /// Total time in passive, s.
    pub passive: f64,
    /// Total time in dynamics (ABA), s.
    pub dynamics: f64,
    /// Total time in integrate, s.
    pub integrate: f64,
    /// Total time in sensors (post-step kinematics and outputs), s.
    pub sensors: f64,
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
            let dt = t0.elapsed().as_secs_f64();
            *self.slot(stage) += dt;
        }
    }

    fn slot(&mut self, stage: Stage) -> &mut f64 {
        match stage {
            Stage::Kinematics => &mut self.kinematics,
            Stage::Contact => &mut self.contact,
            Stage::Passive => &mut self.passive,
            Stage::Dynamics => &mut self.dynamics,
            Stage::Integrate => &mut self.integrate,
            Stage::Sensors => &mut self.sensors,
        }
    }

    /// Mean time per step of each stage, microseconds, in [`Stage`] order.
    pub fn per_step_us(&self) -> [(&'static str, f64); 6] {
        let n = self.steps.max(1) as f64 / 1e6;
        [
            ("kinematics", self.kinematics / n),
            ("contact", self.contact / n),
            ("passive", self.passive / n),
            ("dynamics", self.dynamics / n),
            ("integrate", self.integrate / n),
            ("sensors", self.sensors / n),
        ]
    }
}
