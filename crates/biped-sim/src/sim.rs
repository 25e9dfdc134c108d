//! The step function: reads like a table of contents of the stages, and the typed outcome of a
//! step ([`StepOutcome`]).

use crate::model::BodyModel;
use crate::state::{Integrator, SimState};
use crate::timers::{Stage, StageTimers};
use crate::{contact, dynamics, integrate, kinematics, passive, sensors};

/// Why a simulation stopped being physical.
#[derive(Debug, Clone, PartialEq)]
pub enum Divergence {
    /// A position, velocity or acceleration became NaN or infinite.
    NonFinite,
    /// Kinetic energy exceeded `SimConfig::max_kinetic_energy`.
    EnergyBlowUp {
        /// Kinetic energy, J.
        kinetic: f64,
    },
    /// A generalized velocity exceeded `SimConfig::max_speed` after the step.
    SpeedBlowUp {
        /// Index into qvel.
        dof: usize,
        /// The velocity, rad/s or m/s.
        speed: f64,
    },
    /// A contact point or a segment frame origin sank deeper than `SimConfig::max_penetration`
    /// below the ground (the body fell through it).
    BelowGround {
        /// Index of the segment found below the ground.
        segment: usize,
        /// Height of the point found, m (negative).
        z: f64,
    },
}

/// Result of one step.
#[derive(Debug, Clone, PartialEq)]
pub enum StepOutcome {
    /// The step succeeded.
    Ok,
    /// The step produced an unphysical state (the state is left as computed).
    Diverged(Divergence),
    /// The torque slice had the wrong length or a non-finite entry; nothing was simulated.
    BadInput {
        /// What is wrong.
        reason: String,
    },
}

impl StepOutcome {
    /// True for [`StepOutcome::Ok`].
    pub fn is_ok(&self) -> bool {
        matches!(self, StepOutcome::Ok)
    }
}

/// Evaluates the generalized accelerations at the current `qpos`, `qvel` with the applied forces
/// in `st.qfrc_applied` (kinematics, contact, passive, dynamics). `commit` lets the contact
/// stage update the friction anchors.
pub fn forward(model: &BodyModel, st: &mut SimState, commit: bool) {
    forward_implicit(model, st, commit, 0.0);
}

/// [`forward`] with the joint dampings treated implicitly over a step of `implicit_dt` (see
/// [`dynamics::aba`]): what a step uses.
fn forward_implicit(model: &BodyModel, st: &mut SimState, commit: bool, implicit_dt: f64) {
    let timing = st.config.timers;
    // 1. Kinematics: poses, velocities, inertias, motion subspaces (skipped if current).
    let t = StageTimers::start(timing);
    kinematics::ensure_kinematics(model, st);
    st.timers.stop(Stage::Kinematics, t);
    // 2. Ground contact forces on the feet.
    let t = StageTimers::start(timing);
    if st.config.contact {
        contact::contact(model, st, commit);
    } else {
        contact::no_contact(st);
    }
    st.timers.stop(Stage::Contact, t);
    // 3. Passive joint moments (ligaments, range limits, damping).
    let t = StageTimers::start(timing);
    if st.config.passive {
        passive::passive(model, st);
    } else {
        passive::no_passive(st);
    }
    st.timers.stop(Stage::Passive, t);
    // 4. Articulated-body algorithm: qacc from all forces.
    let t = StageTimers::start(timing);
    for i in 0..st.qfrc_total.len() {
        st.qfrc_total[i] = st.qfrc_applied[i] + st.qfrc_passive[i];
    }
    dynamics::aba(model, st, implicit_dt);
    st.timers.stop(Stage::Dynamics, t);
}

/// Advances the simulation by `st.config.dt` with the generalized forces `tau` (length
/// `model.nv()`: N for the free root's translations, N m about its own axes, then joint torques
/// in N m in DOF order) held constant over the step.
pub fn step(model: &BodyModel, st: &mut SimState, tau: &[f64]) -> StepOutcome {
    if tau.len() != model.nv() {
        return StepOutcome::BadInput {
            reason: format!(
                "torque vector has length {}, the model has nv = {}",
                tau.len(),
                model.nv()
            ),
        };
    }
    if let Some(i) = tau.iter().position(|x| !x.is_finite()) {
        return StepOutcome::BadInput {
            reason: format!("torque {i} is not finite: {}", tau[i]),
        };
    }
    st.qfrc_applied.copy_from_slice(tau);
    let timing = st.config.timers;
    match st.config.integrator {
        Integrator::SemiImplicitEuler => {
            // 1-4. Forces and accelerations at the start of the step (dampings implicit).
            forward_implicit(model, st, true, st.config.dt);
            // 5. Semi-implicit Euler.
            let t = StageTimers::start(timing);
            integrate::semi_implicit_euler(model, st);
            st.timers.stop(Stage::Integrate, t);
        }
        Integrator::Rk4 => rk4(model, st),
    }
    // 6. Kinematics and outputs of the new state (reused by the next step's forward).
    let t = StageTimers::start(timing);
    kinematics::kinematics(model, st);
    sensors::sensors(model, st);
    st.timers.stop(Stage::Sensors, t);
    if timing {
        st.timers.steps += 1;
    }
    // 7. Divergence checks.
    check(model, st)
}

fn rk4(model: &BodyModel, st: &mut SimState) {
    let h = st.config.dt;
    let nq = st.qpos.len();
    let nv = st.qvel.len();
    st.rk_q0.copy_from_slice(&st.qpos);
    st.rk_v0.copy_from_slice(&st.qvel);
    st.rk_sq.iter_mut().for_each(|x| *x = 0.0);
    st.rk_sv.iter_mut().for_each(|x| *x = 0.0);
    let weights = [1.0, 2.0, 2.0, 1.0];
    let fracs = [0.5, 0.5, 1.0];
    for stage in 0..4 {
        // Each stage with the dampings implicit over the whole step: RK4 for the rest of the
        // dynamics, the stiff dampers stable (the torques are held over the step anyway).
        forward_implicit(model, st, stage == 0, h);
        let timing = st.config.timers;
        let t = StageTimers::start(timing);
        integrate::qpos_derivative(model, &st.qpos, &st.qvel, &mut st.rk_dq);
        st.rk_dv.copy_from_slice(&st.qacc);
        for i in 0..nq {
            st.rk_sq[i] += weights[stage] * st.rk_dq[i];
        }
        for i in 0..nv {
            st.rk_sv[i] += weights[stage] * st.rk_dv[i];
        }
        if stage < 3 {
            let f = fracs[stage] * h;
            for i in 0..nq {
                st.qpos[i] = st.rk_q0[i] + f * st.rk_dq[i];
            }
            for i in 0..nv {
                st.qvel[i] = st.rk_v0[i] + f * st.rk_dv[i];
            }
        }
        st.timers.stop(Stage::Integrate, t);
    }
    for i in 0..nq {
        st.qpos[i] = st.rk_q0[i] + h / 6.0 * st.rk_sq[i];
    }
    for i in 0..nv {
        st.qvel[i] = st.rk_v0[i] + h / 6.0 * st.rk_sv[i];
    }
    integrate::normalize_quaternion(model, &mut st.qpos);
    st.time += h;
}

fn check(model: &BodyModel, st: &SimState) -> StepOutcome {
    let finite = st
        .qpos
        .iter()
        .chain(st.qvel.iter())
        .chain(st.qacc.iter())
        .all(|x| x.is_finite());
    if !finite {
        return StepOutcome::Diverged(Divergence::NonFinite);
    }
    // Checked on the new state: a huge finite torque can blow the state up within one step,
    // which the energy check below (one step behind) would only see on the next step, after
    // the caller has already read the blown-up positions.
    if let Some(dof) = st.qvel.iter().position(|v| v.abs() > st.config.max_speed) {
        return StepOutcome::Diverged(Divergence::SpeedBlowUp {
            dof,
            speed: st.qvel[dof],
        });
    }
    if st.config.contact {
        let limit = -st.config.max_penetration;
        // Below the ground under the point (a step's lower level is below z = 0); `z` in the
        // divergence is the height above that ground.
        let ground = |x: f64| st.config.step.map_or(0.0, |s| s.height_at(x).min(0.0));
        for pt in &model.contact_points {
            let b = pt.segment;
            let p = st.xpos[b] + st.xrot[b] * pt.pos;
            let z = p.z - ground(p.x);
            if z < limit {
                return StepOutcome::Diverged(Divergence::BelowGround { segment: b, z });
            }
        }
        for (b, p) in st.xpos.iter().enumerate() {
            let z = p.z - ground(p.x);
            if z < limit {
                return StepOutcome::Diverged(Divergence::BelowGround { segment: b, z });
            }
        }
    }
    // Kinetic energy from the step's force evaluation (one step behind the state: cheaper
    // than recomputing, and a blow-up lasts longer than a step).
    let kinetic = st.kinetic_energy;
    if kinetic.is_nan() || kinetic > st.config.max_kinetic_energy {
        return StepOutcome::Diverged(Divergence::EnergyBlowUp { kinetic });
    }
    StepOutcome::Ok
}
