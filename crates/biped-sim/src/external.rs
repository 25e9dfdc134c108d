//! External forces on segments as generalized forces: `tau += J^T F` for a force `F` (N, world)
//! applied at a world point `p` of a segment (what a push is; [`crate::walk`] uses it).
//!
//! [`crate::step`] takes generalized forces only, so an external force is mapped exactly with
//! the kinematics of the current state: the force is the spatial force `f = [p x F; F]` (world
//! coordinates about the world origin, as the contact stage writes `xfrc`), and each DOF on
//! the path from the segment to the root receives `S_j . f`, with `S_j` its motion subspace
//! (`dof_s`); a free root receives `F` on its translations and `R^T (p - p_root) x F` on its
//! rotations (its angular velocity is in its own frame). This is the virtual-work identity: the
//! power `F . v_p` equals `tau . qvel` for every `qvel`.
//!
//! The mapping holds for the configuration it was computed at: with the semi-implicit Euler
//! step (the default) the forces of a step are all evaluated there, so a step with `J^T F`
//! equals a step with `F` added to `xfrc`; RK4's later stages keep the generalized force of
//! the step's start.

use crate::model::{BodyModel, RootKind};
use crate::spatial::join;
use crate::state::SimState;
use nalgebra::{Vector3, Vector6};

/// Adds to `tau` (length `model.nv()`) the generalized forces of the force `force` (N, world)
/// applied at the world point `point` (m) of segment `segment`, for the kinematics currently
/// in `st` (after [`crate::step`] or [`SimState::refresh`]).
pub fn add_point_force(
    model: &BodyModel,
    st: &SimState,
    segment: usize,
    point: &Vector3<f64>,
    force: &Vector3<f64>,
    tau: &mut [f64],
) {
    let f = join(&point.cross(force), force);
    let about_root = (point - st.xpos[0]).cross(force);
    add_spatial(model, st, segment, &f, force, &about_root, tau);
}

/// Adds to `tau` the generalized forces of a pure torque `torque` (N m, world) on segment
/// `segment` (a couple: no net force), for the kinematics currently in `st`: the spatial force
/// `[torque; 0]`, mapped as [`add_point_force`] maps a force.
pub fn add_torque(
    model: &BodyModel,
    st: &SimState,
    segment: usize,
    torque: &Vector3<f64>,
    tau: &mut [f64],
) {
    let f = join(torque, &Vector3::zeros());
    add_spatial(model, st, segment, &f, &Vector3::zeros(), torque, tau);
}

/// The spatial force `f` (world, about the world origin) on `segment`: `S_j . f` on each DOF
/// from the segment to the root; a free root gets the net force `force` on its translations
/// and `about_root` (the moment about its origin, world) in its own frame on its rotations.
fn add_spatial(
    model: &BodyModel,
    st: &SimState,
    segment: usize,
    f: &Vector6<f64>,
    force: &Vector3<f64>,
    about_root: &Vector3<f64>,
    tau: &mut [f64],
) {
    let vo = model.qvel_offset();
    // The segment's last DOF or, for a segment without DOFs, its nearest ancestor's.
    let mut b = Some(segment);
    let mut dof = None;
    while let Some(s) = b {
        let seg = &model.segments[s];
        if !seg.dofs.is_empty() {
            dof = Some(seg.dofs.end - 1);
            break;
        }
        b = seg.parent;
    }
    while let Some(j) = dof {
        tau[vo + j] += st.dof_s[j].dot(f);
        dof = model.dofs[j].parent;
    }
    if model.root == RootKind::Free {
        let moment = st.xrot[0].transpose() * about_root;
        for k in 0..3 {
            tau[k] += force[k];
            tau[3 + k] += moment[k];
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sensors::momentum;
    use crate::state::SimConfig;

    /// An airborne body in a moving, bent posture (contact never touches it).
    fn airborne(model: &BodyModel, seed: u64) -> SimState {
        let mut st = SimState::with_config(
            model,
            SimConfig {
                contact: false,
                ..SimConfig::default()
            },
        );
        let mut x = seed;
        let mut rand = || {
            x = x
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((x >> 11) as f64 / (1u64 << 53) as f64) - 0.5
        };
        let qo = model.qpos_offset();
        for i in qo..st.qpos.len() {
            st.qpos[i] += 0.6 * rand();
        }
        for v in st.qvel.iter_mut() {
            *v = 2.0 * rand();
        }
        if model.root == RootKind::Free {
            let n = (st.qpos[3..7].iter().map(|q| q * q).sum::<f64>()).sqrt();
            st.qpos[3..7].iter_mut().for_each(|q| *q /= n);
            st.qpos[2] += 2.0;
        }
        st.refresh(model);
        st
    }

    /// Newton-Euler for the whole body: a force F at a segment's point changes the rate of the
    /// linear momentum by F and of the angular momentum about the centre of mass by
    /// (p - com) x F, and a pure torque T changes only the angular momentum's, by T, whatever
    /// the state (momentum is linear in qvel, so P(qvel + h dqacc) - P(qvel) = h J_P dqacc
    /// exactly).
    #[test]
    fn point_force_and_torque_change_momentum_rate_by_force_and_moment() {
        for (model, seed) in [(BodyModel::default_3d(), 1), (BodyModel::planar(), 2)] {
            let planar = model.root == RootKind::Planar;
            for (b, seg) in model.segments.iter().enumerate() {
                for torque_only in [false, true] {
                    let mut st = airborne(&model, seed + b as u64);
                    let tau0: Vec<f64> = (0..model.nv())
                        .map(|i| ((i * 7) % 5) as f64 - 2.0)
                        .collect();
                    st.qfrc_applied.copy_from_slice(&tau0);
                    crate::sim::forward(&model, &mut st, false);
                    let acc0 = st.qacc.clone();
                    // (A torque on the planar body keeps its x and z parts: the constraint
                    // takes them up.)
                    let load = if planar && !torque_only {
                        Vector3::new(40.0, 0.0, -25.0)
                    } else {
                        Vector3::new(40.0, -30.0, 25.0)
                    };
                    let point = st.xcom[b] + Vector3::new(0.01, 0.02, -0.03) * seg.length;
                    let mut tau = tau0.clone();
                    if torque_only {
                        add_torque(&model, &st, b, &load, &mut tau);
                    } else {
                        add_point_force(&model, &st, b, &point, &load, &mut tau);
                    }
                    st.qfrc_applied.copy_from_slice(&tau);
                    crate::sim::forward(&model, &mut st, false);
                    let dacc: Vec<f64> = st.qacc.iter().zip(&acc0).map(|(a, b)| a - b).collect();
                    let (p0, l0) = momentum(&model, &st);
                    let v0 = st.qvel.clone();
                    let h = 1.0;
                    for (v, d) in st.qvel.iter_mut().zip(&dacc) {
                        *v += h * d;
                    }
                    st.refresh(&model);
                    let (p1, l1) = momentum(&model, &st);
                    st.qvel.copy_from_slice(&v0);
                    st.refresh(&model);
                    let (dp, dl) = ((p1 - p0) / h, (l1 - l0) / h);
                    let com = st.sensors.com;
                    let (force, moment) = if torque_only {
                        (Vector3::zeros(), load)
                    } else {
                        (load, (point - com).cross(&load))
                    };
                    // The planar body's root moves in x-z and turns about y only: the
                    // constraint takes up the rest (its side-by-side legs have momentum about x
                    // and z too).
                    let (fw, mw, dl) = if planar {
                        let y = Vector3::new(0.0, 1.0, 0.0);
                        (Vector3::new(force.x, 0.0, force.z), y * moment.y, y * dl.y)
                    } else {
                        (force, moment, dl)
                    };
                    let what = if torque_only { "torque" } else { "force" };
                    assert!((dp - fw).norm() < 1e-9, "{} {what}: {dp} vs {fw}", seg.name);
                    assert!((dl - mw).norm() < 1e-9, "{} {what}: {dl} vs {mw}", seg.name);
                }
            }
        }
    }
}
