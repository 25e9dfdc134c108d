//! Stage 1, kinematics: segment poses, spatial velocities, world inertias and the motion
//! subspace of every DOF from `qpos`/`qvel`.
//!
//! A hinge DOF rotates about its axis through the segment frame origin; several DOFs of one
//! segment compose in order, `R = R_parent * R(a1, q1) * R(a2, q2) ...` (MuJoCo's rule for several
//! joints in one body). Writes `xpos`, `xrot`, `xvel`, `xcom`, `xinertia`, `dof_s`, `dof_c`,
//! `root_c`.

use crate::model::{BodyModel, DofKind, RootKind};
use crate::spatial::{axis_rotation, cross_motion, join, spatial_inertia};
use crate::state::SimState;
use nalgebra::{Matrix3, Quaternion, UnitQuaternion, Vector3, Vector6};

/// Computes kinematics unless it was already computed for exactly the current qpos and qvel.
pub fn ensure_kinematics(model: &BodyModel, st: &mut SimState) {
    if st.kin_qpos != st.qpos || st.kin_qvel != st.qvel {
        kinematics(model, st);
    }
}

/// Computes all kinematic quantities for the current `qpos`/`qvel`.
pub fn kinematics(model: &BodyModel, st: &mut SimState) {
    let qo = model.qpos_offset();
    let vo = model.qvel_offset();
    // Parents before children, the limbs interleaved (`crate::schedule`: same values).
    for k in 0..st.schedule.segments.len() {
        let b = st.schedule.segments[k];
        let seg = &model.segments[b];
        let (mut p, mut r, mut v) = match seg.parent {
            Some(pb) => (
                st.xpos[pb] + st.xrot[pb] * seg.pos,
                st.xrot[pb],
                st.xvel[pb],
            ),
            None => match model.root {
                RootKind::Free => {
                    let q = &st.qpos;
                    let quat =
                        UnitQuaternion::from_quaternion(Quaternion::new(q[3], q[4], q[5], q[6]));
                    let r: Matrix3<f64> = quat.to_rotation_matrix().into_inner();
                    let p = Vector3::new(q[0], q[1], q[2]);
                    let vp = Vector3::new(st.qvel[0], st.qvel[1], st.qvel[2]);
                    let w = r * Vector3::new(st.qvel[3], st.qvel[4], st.qvel[5]);
                    // Velocity-product term of the free joint's motion subspace (MuJoCo's
                    // convention: world translations, rotations about the root's own axes).
                    st.root_c = join(&Vector3::zeros(), &vp.cross(&w));
                    (p, r, join(&w, &(vp + p.cross(&w))))
                }
                RootKind::Planar | RootKind::Fixed => {
                    (Vector3::zeros(), Matrix3::identity(), Vector6::zeros())
                }
            },
        };
        for j in seg.dofs.clone() {
            let d = &model.dofs[j];
            let q = st.qpos[qo + j];
            let qd = st.qvel[vo + j];
            let a = r * d.axis;
            let s = match d.kind {
                DofKind::Hinge => {
                    let s = join(&a, &p.cross(&a));
                    r *= axis_rotation(&d.axis, q);
                    s
                }
                DofKind::Slide => {
                    p += a * q;
                    join(&Vector3::zeros(), &a)
                }
            };
            let sq = s * qd;
            v += sq;
            st.dof_s[j] = s;
            st.dof_c[j] = cross_motion(&v, &sq);
        }
        st.xpos[b] = p;
        st.xrot[b] = r;
        st.xvel[b] = v;
        let com = p + r * seg.com;
        let ic = r * Matrix3::from_diagonal(&seg.inertia) * r.transpose();
        st.xcom[b] = com;
        st.xinertia[b] = spatial_inertia(seg.mass, &com, &ic);
    }
    st.kin_qpos.copy_from_slice(&st.qpos);
    st.kin_qvel.copy_from_slice(&st.qvel);
}

/// World velocity (m/s) of a point `p` (m, world) fixed to a segment with spatial velocity `v`.
#[inline(always)]
pub fn point_velocity(v: &Vector6<f64>, p: &Vector3<f64>) -> Vector3<f64> {
    let w = Vector3::new(v[0], v[1], v[2]);
    Vector3::new(v[3], v[4], v[5]) + w.cross(p)
}
