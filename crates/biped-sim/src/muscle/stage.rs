//! The muscle stage ([`muscles`]) and its mutable state ([`MuscleState`]): neuron output ->
//! activation -> fibre force -> joint torques, with the damping stabilisation of the [`super`]
//! module doc.

use super::{Musculature, ResolvedMusculature};
use crate::model::BodyModel;
use crate::state::SimState;

/// Mutable muscle state and outputs, allocated once ([`MuscleState::new`]).
#[derive(Clone, Debug, PartialEq)]
pub struct MuscleState {
    /// Activation per muscle, dimensionless in [0, 1] (written by [`muscles`]).
    pub activation: Vec<f64>,
    /// Muscle force per muscle, N (written by [`muscles`]).
    pub force: Vec<f64>,
    /// Normalised fibre length `l_ce / l_opt` per muscle (written by [`muscles`]).
    pub fibre_length: Vec<f64>,
    /// Muscle-tendon shortening velocity `-l'` per muscle, m/s (written by [`muscles`]).
    pub shortening_velocity: Vec<f64>,
    /// Positive mechanical work done by all muscles since the reset, J (written by [`muscles`]).
    pub positive_work: f64,
    /// Scratch: each span's moment arm this step (m), in the order of
    /// `ResolvedMusculature::joint_spans`.
    arm: Vec<f64>,
    /// Per muscle: `rho / l_opt` (1/m), `rho / (v_max l_opt)` (s/m), `F_max rho / (v_max
    /// l_opt)` (N s/m), so the stage does not divide.
    coef: Vec<[f64; 3]>,
    /// Per joint DOF: the muscles' damping `D_j = sum r_j^2 dF/dl'`, N m s/rad (written by
    /// [`muscles`]; zero when the musculature's `stabilize_damping` is off). The walk passes it
    /// to the body step ([`crate::SimState::dof_damping`]), which treats it implicitly.
    pub damping: Vec<f64>,
}

impl MuscleState {
    /// A state for `mus` on `body`, activations at the minimum.
    pub fn new(mus: &Musculature, body: &BodyModel) -> MuscleState {
        let n = mus.len();
        let nd = body.dofs.len();
        let mut s = MuscleState {
            activation: vec![0.0; n],
            force: vec![0.0; n],
            fibre_length: vec![1.0; n],
            shortening_velocity: vec![0.0; n],
            positive_work: 0.0,
            arm: vec![0.0; mus.muscles.iter().map(|m| m.spans.len()).sum()],
            coef: mus
                .muscles
                .iter()
                .map(|m| {
                    let kv = m.rho / (m.v_max * m.l_opt);
                    [m.rho / m.l_opt, kv, m.f_max * kv]
                })
                .collect(),
            damping: vec![0.0; nd],
        };
        s.reset(mus);
        s
    }

    /// Activations back to the minimum, work to zero, without allocating.
    pub fn reset(&mut self, mus: &Musculature) {
        self.activation
            .iter_mut()
            .for_each(|a| *a = mus.activation.min);
        self.force.iter_mut().for_each(|f| *f = 0.0);
        self.positive_work = 0.0;
    }
}

/// Muscle stage: advances activations one Euler step of `dt` (s) from the neuron outputs `y`,
/// computes muscle forces from the body state `st`, and writes the joint torques into `tau`
/// (length `body.nv()`; root entries set to zero). `mus` is resolved against `body`.
pub fn muscles(
    mus: &ResolvedMusculature,
    body: &BodyModel,
    st: &SimState,
    y: &[f64],
    ms: &mut MuscleState,
    tau: &mut [f64],
    dt: f64,
) {
    let (qo, vo) = (body.qpos_offset(), body.qvel_offset());
    let c = &mus.curves;
    tau.iter_mut().for_each(|x| *x = 0.0);
    ms.damping.iter_mut().for_each(|x| *x = 0.0);
    let k_act = dt / c.tau_activation;
    let ln_c = c.c.ln();
    let inv_width = 1.0 / c.width;
    let mut power = 0.0;
    let mut start = 0;
    for (i, m) in mus.muscles.iter().enumerate() {
        let end = mus.span_end[i];
        let spans = &mus.joint_spans[start..end];
        // 1-2. Excitation and activation dynamics.
        let e = mus.activation.excitation(y[m.neuron]);
        let a = ms.activation[i] + k_act * (e - ms.activation[i]);
        ms.activation[i] = a;
        // 3. Muscle-tendon length change and velocity from the spanned joints.
        let mut dl = 0.0;
        let mut ldot = 0.0;
        let arms = &mut ms.arm[start..end];
        for (s, arm) in spans.iter().zip(arms.iter_mut()) {
            let (d, r) = s.eval(st.qpos[qo + s.dof]);
            dl += d;
            ldot -= r * st.qvel[vo + s.dof];
            *arm = r;
        }
        // 4. Fibre state and force (rigid tendon).
        let [kl, kv, kd] = ms.coef[i];
        let l = 1.0 + kl * dl;
        let v = kv * ldot;
        let fl = c.force_length_ln_c(l, ln_c, inv_width);
        let fpe = c.passive(l);
        let (fv, slope) = c.force_velocity_and_slope(v);
        let f = m.f_max * (a * fl * fv + fpe);
        // dF/dl' (N s/m): the muscle's damping along its own length.
        let dfdl = kd * a * fl * slope;
        ms.force[i] = f;
        ms.fibre_length[i] = l;
        ms.shortening_velocity[i] = -ldot;
        power += (f * -ldot).max(0.0);
        // 5. Joint torques, and the damping each DOF gets for the implicit step: the muscle's
        // damping matrix is dF/dl' r r^T (rank one); its Gershgorin bound |r_j| sum_k |r_k|
        // dF/dl' on the diagonal dominates it, which keeps the step stable for two-joint
        // muscles too (module doc). For a one-joint muscle it is r^2 dF/dl' exactly.
        let arms = &ms.arm[start..end];
        let sum_abs: f64 = arms.iter().map(|r| r.abs()).sum();
        for (s, &r) in spans.iter().zip(arms) {
            tau[vo + s.dof] += r * f;
            ms.damping[s.dof] += r.abs() * sum_abs * dfdl;
        }
        start = end;
    }
    ms.positive_work += power * dt;
    if !mus.stabilize_damping {
        ms.damping.iter_mut().for_each(|x| *x = 0.0);
    }
}
