//! Stage 5, time integration: semi-implicit Euler (default) or RK4. The free root's quaternion
//! is advanced on the rotation group (`q <- q * exp(w dt / 2)`, `w` in the root frame, as
//! MuJoCo's `mj_integratePos`) for Euler; RK4 integrates its components and renormalises.
//! Writes `qpos`, `qvel`, `time`.

use crate::model::{BodyModel, RootKind};
use crate::state::SimState;
use nalgebra::{Quaternion, UnitQuaternion, Vector3};

/// `v += dt * qacc; q += dt * v` (positions use the updated velocities).
pub fn semi_implicit_euler(model: &BodyModel, st: &mut SimState) {
    let dt = st.config.dt;
    for (v, a) in st.qvel.iter_mut().zip(st.qacc.iter()) {
        *v += dt * a;
    }
    integrate_positions(model, &mut st.qpos, &st.qvel, dt);
    st.time += dt;
}

/// `qpos <- qpos (+) dt * qvel`, the quaternion on the rotation group.
pub fn integrate_positions(model: &BodyModel, qpos: &mut [f64], qvel: &[f64], dt: f64) {
    let (qo, vo) = (model.qpos_offset(), model.qvel_offset());
    if model.root == RootKind::Free {
        for k in 0..3 {
            qpos[k] += dt * qvel[k];
        }
        let q =
            UnitQuaternion::from_quaternion(Quaternion::new(qpos[3], qpos[4], qpos[5], qpos[6]));
        let w = Vector3::new(qvel[3], qvel[4], qvel[5]);
        let q = q * UnitQuaternion::from_scaled_axis(w * dt);
        qpos[3] = q.w;
        qpos[4] = q.i;
        qpos[5] = q.j;
        qpos[6] = q.k;
    }
    for j in 0..model.dofs.len() {
        qpos[qo + j] += dt * qvel[vo + j];
    }
}

/// Time derivative of qpos: `out[0..7]` for a free root is `(v, 0.5 q * (0, w))`.
pub fn qpos_derivative(model: &BodyModel, qpos: &[f64], qvel: &[f64], out: &mut [f64]) {
    let (qo, vo) = (model.qpos_offset(), model.qvel_offset());
    if model.root == RootKind::Free {
        out[0..3].copy_from_slice(&qvel[0..3]);
        let q = Quaternion::new(qpos[3], qpos[4], qpos[5], qpos[6]);
        let w = Quaternion::new(0.0, qvel[3], qvel[4], qvel[5]);
        let d = q * w * 0.5;
        out[3] = d.w;
        out[4] = d.i;
        out[5] = d.j;
        out[6] = d.k;
    }
    let n = model.dofs.len();
    out[qo..qo + n].copy_from_slice(&qvel[vo..vo + n]);
}

/// Normalises the free root's quaternion in place.
pub fn normalize_quaternion(model: &BodyModel, qpos: &mut [f64]) {
    if model.root == RootKind::Free {
        let n =
            (qpos[3] * qpos[3] + qpos[4] * qpos[4] + qpos[5] * qpos[5] + qpos[6] * qpos[6]).sqrt();
        if n > 0.0 {
            qpos[3..7].iter_mut().for_each(|x| *x /= n);
        }
    }
}
