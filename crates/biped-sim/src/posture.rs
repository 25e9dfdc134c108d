//! A joint-space PD posture controller (holds the reference posture), for tests, the benchmark
//! and as a baseline controller: `tau_j = -kp (q_j - q_ref_j) - kd_j qdot_j`.
//!
//! Optionally ([`PostureController::balance`]) the ankle pitch DOFs also feed back the horizontal
//! centre-of-mass error relative to the centre of the contact points (an "ankle strategy"):
//! joint damping alone cannot damp the whole-body sway on soft contact because the light feet cap
//! the joint damping gains, while COM-velocity feedback barely couples to the fast foot modes.
//!
//! The damping gain of each DOF is capped at `0.5 D_j / dt` (`D_j` the DOF's articulated inertia
//! in the reference posture) so that explicit integration of the damping stays stable for the
//! light feet and forearms. The cap is per DOF and ignores the coupling between DOFs: on the
//! default body at 0.5 ms, `kd` up to 20 N m s/rad is stable, 50 is not.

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
    /// Ankle-pitch COM feedback: stiffness N m/m and damping N m s/m per ankle (0 = off).
    pub com_gains: (f64, f64),
}

impl PostureController {
    /// Holds all joint angles (root DOFs excepted: gains zero) at zero with stiffness `kp` (N m/rad) and damping up to `kd`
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
        let mut kd: Vec<f64> = st
            .dinv
            .iter()
            .map(|&dinv| kd.min(0.5 / (dinv * dt)))
            .collect();
        let n = model.dofs.len();
        let mut kp = vec![kp; n];
        for j in model.segments[0].dofs.clone() {
            kp[j] = 0.0;
            kd[j] = 0.0;
        }
        PostureController {
            target: vec![0.0; n],
            kp,
            kd,
            com_gains: (0.0, 0.0),
        }
    }

    /// Sets the ankle pitch targets (the DOFs about ±y of the foot segments) so that the body,
    /// rigid in the reference posture, leans forward until its centre of mass is above the
    /// centre of the contact points: standing with the COM above the ankle puts it only 5 cm
    /// ahead of the heels, where soft contact lets the body tip backwards.
    pub fn lean_over_feet(&mut self, model: &BodyModel) {
        let st = SimState::new(model);
        let n = model.contact_points.len().max(1) as f64;
        let centre: f64 = st.contacts.iter().map(|c| c.pos.x).sum::<f64>() / n;
        let com = st.sensors.com;
        let lean = (centre - com.x) / com.z.max(1e-9);
        for (j, d) in model.dofs.iter().enumerate() {
            let is_foot = model.segments[d.segment].foot.is_some();
            if is_foot && d.is_sagittal() {
                // A foot DOF about -y rotates the shank about +y relative to the flat foot.
                self.target[j] = -lean * d.axis.y;
            }
        }
    }

    /// Turns on the ankle COM feedback with stiffness `k` (N m/m) and damping `d` (N m s/m) and
    /// leans the posture over the feet ([`PostureController::lean_over_feet`]).
    pub fn balance(mut self, model: &BodyModel, k: f64, d: f64) -> PostureController {
        self.com_gains = (k, d);
        self.lean_over_feet(model);
        self
    }

    /// Writes the generalized forces (root entries zero) for the state into `tau` (length nv).
    pub fn torques(&self, model: &BodyModel, st: &SimState, tau: &mut [f64]) {
        let (qo, vo) = (model.qpos_offset(), model.qvel_offset());
        tau[..vo].iter_mut().for_each(|x| *x = 0.0);
        for j in 0..model.dofs.len() {
            tau[vo + j] =
                -self.kp[j] * (st.qpos[qo + j] - self.target[j]) - self.kd[j] * st.qvel[vo + j];
        }
        let (k, d) = self.com_gains;
        if k != 0.0 || d != 0.0 {
            let n = st.contacts.len().max(1) as f64;
            let centre = st.contacts.iter().map(|c| c.pos.x).sum::<f64>() / n;
            let e = st.sensors.com.x - centre;
            let ed = st.sensors.com_velocity.x;
            for (j, dof) in model.dofs.iter().enumerate() {
                if model.segments[dof.segment].foot.is_some() && dof.is_sagittal() {
                    // For an axis along -y a positive torque tilts the shank backwards.
                    tau[vo + j] += dof.axis.y * (k * e + d * ed);
                }
            }
        }
    }
}
