//! Stage 6, outputs: joint angles and rates, absolute segment angular velocities (the angles
//! are computed when asked, [`SimState::segment_angle`]),
//! per-foot contact, ground reaction force, centre of mass; plus energy and momentum (for tests).
//! Writes `sensors` from the kinematics buffers and `contacts`.

use crate::kinematics::point_velocity;
use crate::model::{BodyModel, Side};
use crate::spatial::top;
use crate::state::SimState;
use nalgebra::Vector3;
use serde::Serialize;

/// Computes all outputs for the kinematics currently in `st`.
pub fn sensors(model: &BodyModel, st: &mut SimState) {
    let (qo, vo) = (model.qpos_offset(), model.qvel_offset());
    let nd = model.dofs.len();
    let s = &mut st.sensors;
    s.joint_angle.copy_from_slice(&st.qpos[qo..qo + nd]);
    s.joint_velocity.copy_from_slice(&st.qvel[vo..vo + nd]);
    let mut m_tot = 0.0;
    let mut mc = Vector3::zeros();
    let mut mv = Vector3::zeros();
    for (b, seg) in model.segments.iter().enumerate() {
        s.segment_angular_velocity[b] = top(&st.xvel[b]);
        m_tot += seg.mass;
        mc += st.xcom[b] * seg.mass;
        mv += point_velocity(&st.xvel[b], &st.xcom[b]) * seg.mass;
    }
    s.com = mc / m_tot;
    s.com_velocity = mv / m_tot;
    s.foot_contact = [false; 2];
    s.foot_force = [Vector3::zeros(); 2];
    s.grf = Vector3::zeros();
    for (cs, cp) in st.contacts.iter().zip(model.contact_points.iter()) {
        s.grf += cs.force;
        if let Some(side) = cp.side {
            let i = match side {
                Side::Right => 0,
                Side::Left => 1,
            };
            s.foot_force[i] += cs.force;
            s.foot_contact[i] |= cs.active;
        }
    }
}

/// Mechanical energy of the body, J (passive and contact spring energy not included).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Energy {
    /// Kinetic energy, J.
    pub kinetic: f64,
    /// Gravitational potential energy relative to z = 0, J.
    pub potential: f64,
}

impl Energy {
    /// Kinetic plus potential, J.
    pub fn total(&self) -> f64 {
        self.kinetic + self.potential
    }
}

/// Energy for the kinematics currently in `st` (call after `step` or `refresh`).
pub fn energy(model: &BodyModel, st: &SimState) -> Energy {
    let mut kinetic = 0.0;
    let mut potential = 0.0;
    for (b, seg) in model.segments.iter().enumerate() {
        let v = &st.xvel[b];
        kinetic += 0.5 * v.dot(&(st.xinertia[b] * v));
        potential += seg.mass * model.gravity * st.xcom[b].z;
    }
    Energy { kinetic, potential }
}

/// Linear momentum (kg m/s, world) and angular momentum about the centre of mass (kg m^2/s,
/// world) for the kinematics currently in `st`.
pub fn momentum(model: &BodyModel, st: &SimState) -> (Vector3<f64>, Vector3<f64>) {
    let mut m_tot = 0.0;
    let mut mc = Vector3::zeros();
    for (b, seg) in model.segments.iter().enumerate() {
        m_tot += seg.mass;
        mc += st.xcom[b] * seg.mass;
    }
    let com = mc / m_tot;
    let mut lin = Vector3::zeros();
    let mut ang = Vector3::zeros();
    for (b, seg) in model.segments.iter().enumerate() {
        let r = &st.xrot[b];
        let w = top(&st.xvel[b]);
        let vc = point_velocity(&st.xvel[b], &st.xcom[b]);
        let ic = r * nalgebra::Matrix3::from_diagonal(&seg.inertia) * r.transpose();
        lin += vc * seg.mass;
        ang += ic * w + (st.xcom[b] - com).cross(&(vc * seg.mass));
    }
    (lin, ang)
}
