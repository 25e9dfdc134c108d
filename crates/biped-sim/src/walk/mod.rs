//! The walking evaluation: the body ([`BodyModel`]) driven by 32 Hill muscles
//! ([`Musculature`]) whose excitations are the outputs of a 12-oscillator Matsuoka network
//! ([`NeuralModel`]) fed back by 12 feedback networks ([`Feedback`]) reading the sensor vector
//! ([`crate::terminals`]); [`simulate`] runs it from a documented initial posture until a fall,
//! a time limit or the paper's termination rule, and scores it ([`WalkResult`]).
//!
//! ## The model, the data, one step
//! A walk is a [`Walker`] (the model: immutable, shared by every walk), a [`WalkData`] (the
//! data: everything that changes during one walk, allocated once) and [`walk_step`], which
//! advances the data by one control step. [`simulate`] is the short loop over it; stepping a
//! walk yourself is the way to act on it between steps (a push, a curriculum, a viewer):
//!
//! ```
//! use biped_sim::walk::{walk_step, WalkConfig, WalkData, Walker, ZeroFeedback};
//! let walker = Walker::planar();
//! let cfg = WalkConfig { seconds: 0.05, ..WalkConfig::default() };
//! let mut data = WalkData::new(&walker, &cfg);
//! while walk_step(&walker, &cfg, &mut data, &mut ZeroFeedback).is_running() {
//!     // Read or change `data` here: `data.state` is the body, `data.neurons` the network.
//! }
//! let result = data.result(&walker, &cfg);
//! assert_eq!(result.end.reason(), "time_limit");
//! ```
//!
//! ## One control step (0.5 ms), in order ([`walk_step`])
//! 1. sensors: [`SensorLayout::fill`](crate::terminals::SensorLayout::fill) from the body state
//!    after the last step and the neuron outputs (a NaN ends the walk as diverged);
//! 2. feedback: `fb.feedback(sensors, f)` writes `f_{2k}` of each oscillator (an `Err` ends
//!    the walk as diverged);
//! 3. neural network: [`neural::step`](crate::neural::step) (Euler; the extensor receives
//!    `-f_{2k}`);
//! 4. muscles: [`muscle::muscles`](crate::muscle::muscles) turns the new neuron outputs into
//!    joint torques;
//! 5. aid, ground and pushes: the tuning-only balance aid ([`Assist`], off by default) adds its
//!    pelvis torque, a slope ([`Ground`], flat by default) its tilt of gravity, then each push
//!    active in this step ([`Push`], none by default) its `J^T F`;
//! 6. body: [`crate::step`]; a diverged step ends the walk as diverged;
//! 7. gait: heel strikes ([`StepCounter`]), fall rules ([`FallRules`]), the stop rule.
//!
//! Each stage is timed under its [`Stage`](crate::timers::Stage) when [`WalkData::timers`] is
//! set ([`crate::bench::bench_walk`]).
//!
//! ## Oscillators (one per actuated DOF)
//! The layout is [`crate::oscillators::LAYOUT`] (a test checks this table against it).
//!
//! | k | name | flexor 2k drives | extensor 2k+1 drives | DOF | paper |
//! |---|---|---|---|---|---|
//! | 0 | waist_pitch | rectus_abdominis | erector_spinae | waist_flex | f0 |
//! | 1 | hip_r_pitch | iliopsoas_r | gluteus_max_r, hamstrings_r | hip_r_flex | f2 |
//! | 2 | knee_r | biceps_short_r | vasti_r, rectus_femoris_r | knee_r_flex | f4 |
//! | 3 | ankle_r_pitch | tibialis_ant_r | soleus_r, gastrocnemius_r, peroneus_r | ankle_r_dorsi | f6 |
//! | 4 | hip_l_pitch | iliopsoas_l | gluteus_max_l, hamstrings_l | hip_l_flex | f8 |
//! | 5 | knee_l | biceps_short_l | vasti_l, rectus_femoris_l | knee_l_flex | f10 |
//! | 6 | ankle_l_pitch | tibialis_ant_l | soleus_l, gastrocnemius_l, peroneus_l | ankle_l_dorsi | f12 |
//! | 7 | shoulder_r_pitch | deltoid_ant_r | deltoid_post_r | shoulder_r_flex | f14 |
//! | 8 | waist_roll | obliques_r (bend right) | obliques_l (bend left) | waist_bend | f16 |
//! | 9 | hip_r_roll | adductors_r | gluteus_med_r | hip_r_add | f18 |
//! | 10 | hip_l_roll | adductors_l | gluteus_med_l | hip_l_add | f20 |
//! | 11 | shoulder_l_pitch | deltoid_ant_l | deltoid_post_l | shoulder_l_flex | f22 |
//!
//! Oscillators 0-6 follow the paper's hand-tuned formulas: f2 and f8 (the hips) inhibit each
//! other through `n8 - n9` and `n2 - n3`, f4, f6 (f10, f12) read the same-side hip neurons n2, n3
//! (n8, n9), so 1 and 4 are the hips and 2, 3, 5, 6 the knees and ankles. f14 reads both
//! shoulders and hips (the arm swing), f16 reads the lateral centre of gravity (a roll
//! oscillator). All other DOFs are passive (ligaments, damping). The default network has no
//! inter-oscillator connections: in the paper the coupling between oscillators is part of the
//! feedback networks (they read the neuron outputs `n_i`); [`NeuralModel::connections`] adds
//! fixed ones.
//!
//! ## Planar walker
//! [`Walker::planar`] uses [`BodyModel::planar`] with the same oscillators, muscles and sensor
//! names. The lateral oscillators (8, 9, 10) keep running; their muscles span only DOFs the
//! planar body lacks and drive nothing. Lateral sensors read 0.
//!
//! ## Initial posture ([`InitialPosture`], deterministic)
//! Taga-like: legs apart, right leg ahead (hip flexion 0.2 rad, knee 0.05 rad), left behind
//! (hip -0.15 rad, knee 0.1 rad), ankles set so that both feet are flat, everything else at the
//! reference posture; the body is lowered until its lowest contact point touches the ground
//! (the other foot is then within about 5 mm of it) and moves forward at 0.3 m/s, no rotation.
//! Neurons start at the network's standard start (flexors `u = 0.1`), activations at the
//! minimum.

mod config;
mod data;
mod gait;
pub mod ground;
pub mod push;
mod record;
mod result;
pub mod score;
mod step;
mod walker;

pub use crate::model::BodyModel;
pub use crate::muscle::Musculature;
pub use crate::neural::NeuralModel;
use crate::oscillators::{LAYOUT, NUM_OSCILLATORS};
pub use config::{
    Assist, ConfigError, FallRules, FitnessWeights, StepRules, WalkConfig, MAX_DT, MAX_SECONDS,
    MAX_WALK_STEPS, MIN_DT,
};
pub use data::WalkData;
pub use gait::{HeelStrike, StepCounter};
pub use ground::Ground;
pub use push::{PhaseStart, Push, PushReport};
pub use record::{Frame, Recorder};
pub use result::{EndReason, Fall, WalkDivergence, WalkResult};
pub use step::{record_final, walk_step, walk_step_recorded, StepStatus};
pub use walker::{InitialPosture, Walker, WalkerError};

/// For `#[serde(skip_serializing_if)]`: a number at its default 0, which files leave out.
pub(crate) fn is_zero(v: &f64) -> bool {
    *v == 0.0
}

/// For `#[serde(skip_serializing_if)]`: a bound that is off (infinite), which files leave out.
pub(crate) fn is_off(v: &f64) -> bool {
    v.is_infinite()
}

/// The oscillator names, in index order ([`crate::oscillators::LAYOUT`]; table in the module
/// doc).
pub const OSCILLATORS: [&str; NUM_OSCILLATORS] = {
    let mut names = [""; NUM_OSCILLATORS];
    let mut k = 0;
    while k < NUM_OSCILLATORS {
        names[k] = LAYOUT[k].name;
        k += 1;
    }
    names
};

/// A controller's feedback networks.
pub trait Feedback {
    /// Write the flexor feedback f_{2k} of every oscillator k into `out` (len = number of
    /// oscillators) from the sensor vector (ordered as Walker::sensor_names()). Err ends the
    /// simulation as a diverged result carrying the error.
    fn feedback(&mut self, sensors: &[f64], out: &mut [f64]) -> Result<(), FeedbackError>;

    /// How many leading entries of the sensor vector the networks read (sensors beyond it may
    /// hold stale values). Default: all. The sensor stage computes the extra sensors after the
    /// GP terminals ([`crate::terminals::NUM_EXTRA_SENSORS`], `r5`) only for a controller that
    /// reads them (or while recording).
    fn sensors_read(&self) -> usize {
        usize::MAX
    }
}

/// A controller's feedback networks failed (a tree reading a sensor the walker lacks, a group
/// of the wrong size); the message says how.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("{0}")]
pub struct FeedbackError(pub String);

impl From<String> for FeedbackError {
    fn from(message: String) -> Self {
        FeedbackError(message)
    }
}

impl From<&str> for FeedbackError {
    fn from(message: &str) -> Self {
        FeedbackError(message.to_string())
    }
}

/// No feedback at all: every oscillator runs free.
#[derive(Clone, Copy, Debug, Default)]
pub struct ZeroFeedback;

impl Feedback for ZeroFeedback {
    fn feedback(&mut self, _sensors: &[f64], out: &mut [f64]) -> Result<(), FeedbackError> {
        out.iter_mut().for_each(|x| *x = 0.0);
        Ok(())
    }

    fn sensors_read(&self) -> usize {
        0
    }
}

/// Runs one walk (module doc): [`WalkData::new`], [`walk_step`] until the walk ends, then
/// [`WalkData::result`]. Never panics on a bad controller: a NaN sensor, a feedback error or a
/// diverged body step ends the walk with [`EndReason::Diverged`]; an invalid `cfg` too.
pub fn simulate(
    walker: &Walker,
    cfg: &WalkConfig,
    fb: &mut dyn Feedback,
    rec: Option<&mut dyn Recorder>,
) -> WalkResult {
    let mut data = WalkData::new(walker, cfg);
    match rec {
        None => while walk_step(walker, cfg, &mut data, fb).is_running() {},
        Some(rec) => {
            while walk_step_recorded(walker, cfg, &mut data, fb, rec).is_running() {}
            record_final(walker, &mut data, rec);
        }
    }
    data.result(walker, cfg)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::state::SimState;
    use nalgebra::{Rotation3, Vector3};

    /// The aid's torque, rotated into the root frame, is the PD law in world axes; the planar
    /// body and a zero aid get nothing.
    #[test]
    fn assist_is_a_world_frame_pd_torque_on_the_pelvis() {
        let w = Walker::default_3d();
        let mut st = SimState::new(w.body());
        w.initial_state(&mut st);
        // Roll the pelvis by 0.1 rad and yaw it by -0.2 rad, spinning at (0.5, 0, 1) rad/s.
        let r = Rotation3::from_euler_angles(0.1, 0.0, -0.2);
        let q = nalgebra::UnitQuaternion::from_rotation_matrix(&r);
        st.qpos[3..7].copy_from_slice(&[q.w, q.i, q.j, q.k]);
        let w_world = Vector3::new(0.5, 0.0, 1.0);
        let w_local = r.inverse() * w_world;
        st.qvel[3..6].copy_from_slice(w_local.as_slice());
        st.refresh(w.body());
        let a = Assist {
            roll: 400.0,
            roll_damping: 40.0,
            yaw: 100.0,
            yaw_damping: 20.0,
            ..Assist::default()
        };
        let mut tau = vec![0.0; w.body().nv()];
        a.apply(w.body(), w.trunk(), &mut st, &mut tau);
        let world = Vector3::new(-400.0 * 0.1 - 40.0 * 0.5, 0.0, -100.0 * -0.2 - 20.0 * 1.0);
        let got = r * Vector3::new(tau[3], tau[4], tau[5]);
        assert!((got - world).norm() < 1e-9, "{got} vs {world}");
        assert!(tau[..3].iter().chain(&tau[6..]).all(|&x| x == 0.0));
        let mut none = vec![0.0; w.body().nv()];
        Assist::default().apply(w.body(), w.trunk(), &mut st, &mut none);
        assert!(none.iter().all(|&x| x == 0.0));
        let p = Walker::planar();
        let mut sp = SimState::new(p.body());
        p.initial_state(&mut sp);
        let mut tp = vec![0.0; p.body().nv()];
        a.apply(p.body(), p.trunk(), &mut sp, &mut tp);
        assert!(tp.iter().all(|&x| x == 0.0));
        let bad = WalkConfig {
            assist: Assist { roll: -1.0, ..a },
            ..WalkConfig::default()
        };
        assert!(bad
            .validate()
            .unwrap_err()
            .to_string()
            .contains("assist.roll"));
    }

    /// The largest `measure` of the state over a zero-feedback walk of `seconds` with `assist`,
    /// and the walk's result.
    fn largest_in_walk(
        w: &Walker,
        seconds: f64,
        assist: Assist,
        measure: impl Fn(&SimState) -> f64,
    ) -> (f64, WalkResult) {
        struct Largest<F>(F, f64);
        impl<F: Fn(&SimState) -> f64> Recorder for Largest<F> {
            fn interval(&self) -> f64 {
                0.0
            }
            fn record(&mut self, frame: &Frame<'_>) {
                self.1 = self.1.max((self.0)(frame.state));
            }
        }
        let cfg = WalkConfig {
            seconds,
            assist,
            ..WalkConfig::default()
        };
        let mut rec = Largest(measure, 0.0);
        let r = simulate(w, &cfg, &mut ZeroFeedback, Some(&mut rec));
        (rec.1, r)
    }

    /// The 3D walker pushed sideways at the start (lateral speed 0.5 m/s).
    fn pushed_sideways() -> Walker {
        let w = Walker::default_3d();
        let initial = InitialPosture {
            lateral_speed: 0.5,
            ..w.initial().clone()
        };
        w.with_initial(initial).unwrap()
    }

    /// Pushed sideways, the 3D body with zero feedback rolls far less with a strong aid (the
    /// aid acts in the walk loop).
    #[test]
    fn assist_acts_in_the_walk() {
        let w = pushed_sideways();
        let roll = |assist: Assist| {
            largest_in_walk(&w, 0.4, assist, |st: &SimState| st.segment_angle(0).x.abs()).0
        };
        let free = roll(Assist::default());
        let held = roll(Assist {
            roll: 2000.0,
            roll_damping: 200.0,
            yaw: 500.0,
            yaw_damping: 50.0,
            ..Assist::default()
        });
        assert!(free > 0.05, "{free}");
        assert!(held < 0.5 * free, "{held} vs {free}");
    }
    /// The joint aid: the spring-damper on every hinge the planar body locks (and no other
    /// DOF), its damping in the joints' implicit damping; in a walk it holds those hinges near
    /// 0, and a very stiff one does not make the step diverge.
    #[test]
    fn the_joint_aid_holds_the_hinges_the_planar_body_locks() {
        let w = Walker::default_3d();
        let body = w.body();
        let first = body.nv() - body.dofs.len();
        let lateral: Vec<usize> = (0..body.dofs.len())
            .filter(|&j| body.dofs[j].axis.y.abs() < 0.5)
            .collect();
        assert_eq!(
            lateral.len(),
            body.dofs.len() - (Walker::planar().body().dofs.len() - 3),
            "the hinges the planar body removes"
        );
        let mut st = SimState::new(body);
        w.initial_state(&mut st);
        for j in 0..body.dofs.len() {
            st.sensors.joint_angle[j] = 0.1 + 0.01 * j as f64;
            st.sensors.joint_velocity[j] = -0.5;
        }
        let a = Assist {
            joints: 300.0,
            joints_damping: 20.0,
            ..Assist::default()
        };
        let mut tau = vec![0.0; body.nv()];
        st.dof_damping.iter_mut().for_each(|d| *d = 1.0);
        a.apply(body, w.trunk(), &mut st, &mut tau);
        for j in 0..body.dofs.len() {
            let (want, damping) = if lateral.contains(&j) {
                (-300.0 * (0.1 + 0.01 * j as f64) + 20.0 * 0.5, 21.0)
            } else {
                (0.0, 1.0)
            };
            assert!(
                (tau[first + j] - want).abs() < 1e-12,
                "{j}: {}",
                tau[first + j]
            );
            assert_eq!(st.dof_damping[j], damping, "{j}");
        }
        assert!(tau[..first].iter().all(|&x| x == 0.0));
        let bad = WalkConfig {
            assist: Assist {
                joints_damping: f64::NAN,
                ..a
            },
            ..WalkConfig::default()
        };
        let msg = bad.validate().unwrap_err().to_string();
        assert!(msg.contains("assist.joints_damping"), "{msg}");

        // In a walk (zero feedback, pushed sideways at the start): the largest lateral hinge
        // angle over 1 s.
        let w = pushed_sideways();
        let walk = |assist: Assist| {
            largest_in_walk(&w, 1.0, assist, |st: &SimState| {
                lateral
                    .iter()
                    .map(|&j| st.sensors.joint_angle[j].abs())
                    .fold(0.0, f64::max)
            })
        };
        let (free, _) = walk(Assist::default());
        let (held, r) = walk(Assist {
            joints: 4000.0,
            joints_damping: 100.0,
            ..Assist::default()
        });
        assert!(free > 0.1, "{free}");
        assert!(held < 0.25 * free, "{held} vs {free}");
        assert!(!matches!(r.end, EndReason::Diverged(_)), "{:?}", r.end);
        let (stiff, r) = walk(Assist {
            joints: 1e6,
            joints_damping: 1e5,
            ..Assist::default()
        });
        assert!(stiff < held, "{stiff} vs {held}");
        assert!(!matches!(r.end, EndReason::Diverged(_)), "{:?}", r.end);
    }
    /// The pitch aid: on both bodies, a trunk leaning forward gets a torque about the world's
    /// y axis that leans it back (and nothing else is added where the other gains are zero);
    /// in a walk (zero feedback) it keeps the trunk nearer the vertical.
    #[test]
    fn the_pitch_aid_holds_the_trunk_upright() {
        let a = Assist {
            pitch: 3000.0,
            pitch_damping: 300.0,
            ..Assist::default()
        };
        for w in [Walker::default_3d(), Walker::planar()] {
            let mut st = SimState::new(w.body());
            w.initial_state(&mut st);
            let mut tau = vec![0.0; w.body().nv()];
            a.apply(w.body(), w.trunk(), &mut st, &mut tau);
            // Generalized forces of a torque about y: with zero velocities, the virtual power of
            // a forward pitch rate of the trunk alone is negative for a forward lean.
            let r = st.xrot[w.trunk()];
            let lean = r[(0, 2)].atan2(r[(2, 2)]);
            let mut probe = vec![0.0; w.body().nv()];
            crate::external::add_torque(
                w.body(),
                &st,
                w.trunk(),
                &Vector3::new(0.0, -3000.0 * lean, 0.0),
                &mut probe,
            );
            assert_eq!(tau, probe, "the pitch aid is that torque");
            let trunk = w.trunk();
            let walk = |assist: Assist| {
                largest_in_walk(&w, 1.5, assist, |st: &SimState| {
                    st.xrot[trunk][(2, 2)].clamp(-1.0, 1.0).acos()
                })
            };
            let (free, _) = walk(Assist::default());
            let (held, r) = walk(a);
            assert!(held < 0.5 * free, "{held} vs {free}");
            assert!(!matches!(r.end, EndReason::Diverged(_)), "{:?}", r.end);
        }
    }
    /// The aid's size integrated over the walk (`aid_impulse`): positive for an aided walk,
    /// 0 for an unaided one; the forward objective's `aid` weight takes `aid` times the mean
    /// aid times the horizon off the fitness and nothing else, and at 0 the fitness is the one
    /// without the weight.
    #[test]
    fn an_aided_walk_reports_its_aid_and_the_objective_can_charge_for_it() {
        let w = pushed_sideways();
        let aid = Assist {
            roll: 800.0,
            roll_damping: 80.0,
            joints: 1000.0,
            joints_damping: 50.0,
            pitch: 1000.0,
            pitch_damping: 100.0,
            ..Assist::default()
        };
        let walk = |assist: Assist, charge: f64| {
            let cfg = WalkConfig {
                seconds: 1.0,
                assist,
                objective: crate::objective::Objective::Forward(crate::objective::ForwardWeights {
                    aid: charge,
                    ..Default::default()
                }),
                ..WalkConfig::default()
            };
            simulate(&w, &cfg, &mut ZeroFeedback, None)
        };
        let free = walk(Assist::default(), 0.0);
        assert_eq!(free.aid_impulse, 0.0);
        let held = walk(aid, 0.0);
        assert!(held.aid_impulse > 10.0, "{}", held.aid_impulse);
        let charged = walk(aid, 0.5);
        assert_eq!(charged.aid_impulse, held.aid_impulse);
        assert_eq!(
            charged.fitness.to_bits(),
            (held.fitness - 0.5 * (held.aid_impulse / held.time) * 1.0).to_bits()
        );
        let free_charged = walk(Assist::default(), 0.5);
        assert_eq!(free_charged.fitness.to_bits(), free.fitness.to_bits());
    }
}
