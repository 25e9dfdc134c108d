//! Stage 4, forward dynamics: Featherstone's articulated-body algorithm in reduced (joint)
//! coordinates, all spatial quantities in world coordinates about the world origin (so no
//! link-to-link transforms are needed).
//!
//! Each joint DOF is one step of the recursion; several DOFs of one segment act as massless
//! intermediate links (the segment's inertia sits on its last DOF). A free root is a 6-DOF joint
//! solved with a 6x6 Cholesky factorisation of its articulated inertia. Gravity enters as an upward acceleration of the
//! world. Reads the kinematics buffers, `xfrc` and `qfrc_total`; writes `qacc`.

use crate::model::{BodyModel, RootKind};
use crate::spatial::{bottom, cross_force, join, top};
use crate::state::SimState;
use nalgebra::{Matrix6, Vector3, Vector6};

/// Computes `qacc` from the generalized forces in `st.qfrc_total` and the external forces in
/// `st.xfrc`. On a singular or non-finite system `qacc` becomes NaN (detected by the caller).
///
/// With `implicit_dt = h > 0` it solves `(M + h D) qacc = f` instead of `M qacc = f`, `D` the
/// diagonal of the joint dampings (`st.dof_damping + st.passive_damping`): the linearly
/// implicit Euler step of the velocity-dependent forces (their value at the step's start
/// minus `D` times the velocity change over the step), MuJoCo's implicit joint damping. It is
/// exact for the recursion at no cost, since a diagonal term on a joint is the joint's
/// armature: it adds to `s^T I^A s` of that DOF. It keeps a stiff damper (an activated muscle
/// on a light segment) stable and accurate at any step, where an explicit step is unstable
/// beyond `h D / I = 2`. `h = 0` (forward dynamics, the MuJoCo check) is the plain ABA.
pub fn aba(model: &BodyModel, st: &mut SimState, implicit_dt: f64) {
    let vo = model.qvel_offset();
    let n = model.dofs.len();
    // World acceleration that reproduces gravity on every body.
    let a_world = Vector6::new(0.0, 0.0, 0.0, 0.0, 0.0, model.gravity);
    let mut root_ia = Matrix6::<f64>::zeros();
    let mut root_pa = Vector6::<f64>::zeros();

    // Initialise: each segment's inertia and bias force on its last DOF (or the root). The
    // other DOFs of a segment are massless intermediate links with exactly one child, the next
    // DOF, which assigns rather than adds its articulated inertia (no zeroing needed).
    let mut kinetic = 0.0;
    for (b, seg) in model.segments.iter().enumerate() {
        let iv = st.xinertia[b] * st.xvel[b];
        kinetic += 0.5 * st.xvel[b].dot(&iv);
        let bias = cross_force(&st.xvel[b], &iv) - st.xfrc[b];
        if seg.dofs.is_empty() {
            root_ia += st.xinertia[b];
            root_pa += bias;
        } else {
            let j = seg.dofs.end - 1;
            st.ia[j] = st.xinertia[b];
            st.pa[j] = bias;
        }
    }

    st.kinetic_energy = kinetic;

    // Backward pass: articulated inertias and bias forces, leaves to root.
    // Children before parents, the limbs interleaved and the sums into one parent in
    // decreasing index order (`crate::schedule`: the values of the depth-first order).
    for k in 0..n {
        let j = st.schedule.backward[k];
        let s = st.dof_s[j];
        let u = st.ia[j] * s;
        let d = s.dot(&u) + implicit_dt * (st.dof_damping[j] + st.passive_damping[j]);
        let dinv = 1.0 / d;
        let ub = st.qfrc_total[vo + j] - s.dot(&st.pa[j]);
        st.uvec[j] = u;
        st.dinv[j] = dinv;
        st.ubias[j] = ub;
        let ia_a = st.ia[j] - (u * dinv) * u.transpose();
        let pa_a = st.pa[j] + ia_a * st.dof_c[j] + u * (ub * dinv);
        match model.dofs[j].parent {
            Some(p) if model.dofs[p].segment == model.dofs[j].segment => {
                st.ia[p] = ia_a;
                st.pa[p] = pa_a;
            }
            Some(p) => {
                st.ia[p] += ia_a;
                st.pa[p] += pa_a;
            }
            None => {
                root_ia += ia_a;
                root_pa += pa_a;
            }
        }
    }

    // Root acceleration.
    let a_root = match model.root {
        RootKind::Free => {
            // S is invertible for a free joint, so S^T (IA a + pA) = tau gives
            // a = IA^-1 (S^-T tau - pA) with one 6x6 Cholesky solve; then qdd = S^-1 (a - a_w - c).
            // S = [[0, R], [1, p x R]]: S^-T tau = [R tau_rot + p x tau_lin; tau_lin].
            let r = st.xrot[0];
            let p = st.xpos[0];
            let t = &st.qfrc_total;
            let t_lin = Vector3::new(t[0], t[1], t[2]);
            let t_rot = Vector3::new(t[3], t[4], t[5]);
            let f = join(&(r * t_rot + p.cross(&t_lin)), &t_lin);
            match root_ia.cholesky() {
                Some(ch) => {
                    let a = ch.solve(&(f - root_pa));
                    let rel = a - a_world - st.root_c;
                    let w = top(&rel);
                    let v = bottom(&rel) - p.cross(&w);
                    let w_local = r.transpose() * w;
                    st.qacc[0..3].copy_from_slice(v.as_slice());
                    st.qacc[3..6].copy_from_slice(w_local.as_slice());
                    a
                }
                None => {
                    st.qacc.iter_mut().for_each(|x| *x = f64::NAN);
                    return;
                }
            }
        }
        RootKind::Planar | RootKind::Fixed => a_world,
    };

    // Forward pass: joint accelerations, root to leaves.
    for k in 0..n {
        let j = st.schedule.forward[k];
        let ap = match model.dofs[j].parent {
            Some(p) => st.acc[p],
            None => a_root,
        };
        let a = ap + st.dof_c[j];
        let qdd = (st.ubias[j] - st.uvec[j].dot(&a)) * st.dinv[j];
        st.qacc[vo + j] = qdd;
        st.acc[j] = a + st.dof_s[j] * qdd;
    }
}
