//! A joint-space PD posture controller (holds the reference posture), for tests, the benchmark
//! and as a baseline controller: `tau_j = -kp (q_j - q_ref_j) - kd_j qdot_j`.
//!
//! The damping gain of each DOF is capped at `0.5 D_j / dt` (`D_j` the DOF's articulated inertia
//! in the reference posture) so that explicit integration of the damping stays stable for the
//! light feet and forearms.

use crate::model::BodyModel;
use crate::state::{SimConfig, SimState};

/// PD gains per DOF.
#[derive(Debug, Clone, PartialEq)]
pub struct PostureController {
    /// Target joint angles, rad, one per joint DOF.
    pub target: Vec<f64>,
    /// Stiffness, N m/rad, one per joint DOF.
    pub kp: Vec<f64>,
    /// Damping, N m s/rad, one per joint DOF.
    pub kd: Vec<f64>,
}

impl PostureController {
    /// Holds all joint angles at zero with stiffness `kp` (N m/rad) and damping up to `kd`
    /// (N m s/rad), capped per DOF for stability at time step `dt` (s).
    pub fn new(model: &BodyModel, kp: f64, kd: f64, dt: f64) -> PostureController {
        let mut st = SimState::with_config(
            model,
            SimConfig {
                contact: false,
                ..SimConfig::default()
            },
        );
        crate::sim::forward(model, &mut st, false);
        let kd = st
            .dinv
            .iter()
            .map(|&dinv| kd.min(0.5 / (dinv * dt)))
            .collect();
        let n = model.dofs.len();
        PostureController {
            target: vec![0.0; n],
            kp: vec![kp; n],
            kd,
        }
    }

    /// Writes the generalized forces (root entries zero) for the state into `tau` (length nv).
    pub fn torques(&self, model: &BodyModel, st: &SimState, tau: &mut [f64]) {
        let (qo, vo) = (model.qpos_offset(), model.qvel_offset());
        tau[..vo].iter_mut().for_each(|x| *x = 0.0);
        for j in 0..model.dofs.len() {
            tau[vo + j] =
                -self.kp[j] * (st.qpos[qo + j] - self.target[j]) - self.kd[j] * st.qvel[vo + j];
        }
    }
}
