//! Stage 3, passive joint structures: ligaments and soft range limits as nonlinear visco-elastic
//! moments per DOF, `T = k1 exp(k2 (q - theta2)) + k3 exp(k4 (q - theta1)) - damping qdot`.
//! The middle hinge of a three-hinge joint also gets a gimbal guard ([`guard_moment`]): a stop
//! beyond [`crate::model::GIMBAL_GUARD_ANGLE`] that keeps the chain away from its singular
//! posture. Writes `qfrc_passive` (zero for a free root).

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

/// Gimbal guard stiffness, N m/rad^2 and N m/rad^3, and damping, N m s/rad^2: see
/// [`guard_moment`].
pub const GUARD_K2: f64 = 1.0e4;
/// See [`GUARD_K2`].
pub const GUARD_K3: f64 = 1.0e5;
/// See [`GUARD_K2`].
pub const GUARD_DAMPING: f64 = 1.0e3;

/// The gimbal guard's moment at angle `q` and rate `qd` for a guard beginning at `|q| = g`:
/// zero while `|q| <= g`; beyond it, with penetration `d = |q| - g`, a stop
/// `-sign(q) (K2 d^2 + K3 d^3) - D d qd`, continuous with its slope at `d = 0` (a smooth
/// onset, no kick to the integrator) and with damping that grows with depth (the
/// Hunt-Crossley form of the contact model). Reaching the singular `|q| = pi/2` (d = 0.371 rad
/// for g = 1.2) against it takes 640 J, more than the whole body's potential energy standing
/// (about 530 J), so no bounded muscle input gets there; its stiffness there, 4.9e4 N m/rad,
/// keeps a 0.5 ms explicit step stable on the arm (natural period 17 ms, 35 steps).
#[inline]
pub fn guard_moment(g: f64, q: f64, qd: f64) -> f64 {
    let d = q.abs() - g;
    if d <= 0.0 {
        return 0.0;
    }
    -q.signum() * d * d * (GUARD_K2 + GUARD_K3 * d) - GUARD_DAMPING * d * qd
}

/// Computes all passive generalized forces.
pub fn passive(model: &BodyModel, st: &mut SimState) {
    let qo = model.qpos_offset();
    let vo = model.qvel_offset();
    for (j, d) in model.dofs.iter().enumerate() {
        let (q, qd) = (st.qpos[qo + j], st.qvel[vo + j]);
        let mut t = passive_moment(&d.passive, q, qd);
        let mut damping = d.passive.damping;
        if let Some(g) = d.guard {
            if q.abs() > g {
                t += guard_moment(g, q, qd);
                damping += GUARD_DAMPING * (q.abs() - g);
            }
        }
        st.qfrc_passive[vo + j] = t;
        st.passive_damping[j] = damping;
    }
}

/// Zeroes the passive forces (passive elements off).
pub fn no_passive(st: &mut SimState) {
    st.qfrc_passive.iter_mut().for_each(|x| *x = 0.0);
    st.passive_damping.iter_mut().for_each(|x| *x = 0.0);
}
