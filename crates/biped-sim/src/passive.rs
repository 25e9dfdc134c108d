//! Stage 3, passive joint structures: ligaments and soft range limits as nonlinear visco-elastic
//! moments per DOF, `T = k1 exp(k2 (q - theta2)) + k3 exp(k4 (q - theta1)) - damping qdot`.
//! Writes `qfrc_passive` (zero for a free root).

use crate::model::BodyModel;
use crate::state::SimState;

/// Passive moment (N m) of one DOF at angle `q` (rad) and rate `qd` (rad/s).
#[inline(always)]
pub fn passive_moment(p: &crate::model::PassiveParams, q: f64, qd: f64) -> f64 {
    let mut t = -p.damping * qd;
    if p.k1 != 0.0 {
        t += p.k1 * (p.k2 * (q - p.theta2)).exp();
    }
    if p.k3 != 0.0 {
        t += p.k3 * (p.k4 * (q - p.theta1)).exp();
    }
    t
}

/// Computes all passive generalized forces.
pub fn passive(model: &BodyModel, st: &mut SimState) {
    let qo = model.qpos_offset();
    let vo = model.qvel_offset();
    for (j, d) in model.dofs.iter().enumerate() {
        st.qfrc_passive[vo + j] = passive_moment(&d.passive, st.qpos[qo + j], st.qvel[vo + j]);
    }
}

/// Zeroes the passive forces (passive elements off).
pub fn no_passive(st: &mut SimState) {
    st.qfrc_passive.iter_mut().for_each(|x| *x = 0.0);
}
