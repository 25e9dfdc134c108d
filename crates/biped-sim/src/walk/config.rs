//! The walk's settings ([`WalkConfig`]) and their parts: fitness weights, fall and step rules,
//! and the tuning-only balance aid ([`Assist`], a stage of its own in [`super::walk_step`]).

use super::ground::Ground;
use super::push::Push;
use crate::model::{BodyModel, DofKind, RootKind};
use crate::objective::Objective;
use crate::state::SimState;
use serde::{Deserialize, Serialize};

/// Fitness weights: `F = distance * distance_m + steps * steps + time * time_s - energy *
/// energy_j`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct FitnessWeights {
    /// Per metre of walking distance. Default 10 (the paper's Table 2).
    pub distance: f64,
    /// Per counted step. Default 100 (Table 2).
    pub steps: f64,
    /// Per second simulated before the end. Default 0.
    pub time: f64,
    /// Penalty per joule of positive muscle work. Default 0.
    pub energy: f64,
}

impl Default for FitnessWeights {
    fn default() -> Self {
        FitnessWeights {
            distance: 10.0,
            steps: 100.0,
            time: 0.0,
            energy: 0.0,
        }
    }
}

/// When the walker has fallen (each rule can be switched off: the pelvis height with -inf, the
/// upper bounds with +inf, the contact rule with false).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct FallRules {
    /// Pelvis frame origin (mid-hip) below this height, m. Default 0.65 (about 70 % of the
    /// standing 0.92 m).
    pub min_pelvis_height: f64,
    /// Upper-torso axis more than this from the vertical, rad. Default 1.0 (57 deg); positive
    /// (infinite: off).
    pub max_trunk_tilt: f64,
    /// Pelvic obliquity (the angle of the pelvis's left-right axis from the horizontal, its
    /// sideways roll whatever its heading and pitch; the sensor `r1x` when the pitch is 0)
    /// beyond this either way, rad. Default off (infinite; written to files only when set).
    /// People's pelvis rolls about +-5 degrees (0.09 rad) in walking; the hand-designed 3D
    /// walker's stays within 0.21.
    #[serde(skip_serializing_if = "super::is_off")]
    pub max_pelvis_roll: f64,
    /// A segment other than a foot (its origin or distal end) at or below the ground. Default
    /// true.
    pub non_foot_contact: bool,
}

impl Default for FallRules {
    fn default() -> Self {
        FallRules {
            min_pelvis_height: 0.65,
            max_trunk_tilt: 1.0,
            max_pelvis_roll: f64::INFINITY,
            non_foot_contact: true,
        }
    }
}

/// What counts as a step (a heel strike).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct StepRules {
    /// A touchdown counts only after the foot was off the ground this long, s. Default 0.1
    /// (filters contact chatter).
    pub min_air_time: f64,
    /// The landing foot (ankle) must be at least this far ahead of the other foot, m. Default
    /// 0.05 (stepping in place does not count).
    pub min_step_length: f64,
    /// A step is confirmed only if no fall follows within this time, s; strikes in the last
    /// `confirm_time` before a fall do not count (a foot hitting the ground while the body
    /// collapses is not a step), and the stop rule waits for confirmation. Default 0.2.
    pub confirm_time: f64,
}

impl Default for StepRules {
    fn default() -> Self {
        StepRules {
            min_air_time: 0.1,
            min_step_length: 0.05,
            confirm_time: 0.2,
        }
    }
}

/// Walking-evaluation settings.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct WalkConfig {
    /// Time limit, s. Default 20.
    pub seconds: f64,
    /// Stop after this many counted steps (the paper's termination criterion); 0 = never.
    /// Default 8.
    pub stop_after_steps: u32,
    /// Fitness weights of the paper's objective.
    pub fitness: FitnessWeights,
    /// Which objective scores the walk (`paper`, the default, uses `fitness`); see
    /// [`crate::objective`].
    pub objective: Objective,
    /// Fall rules.
    pub fall: FallRules,
    /// Step detection.
    pub steps: StepRules,
    /// Time step of body, neurons and muscles, s. Default 0.0005 (the paper's).
    pub dt: f64,
    /// The body's integrator (`"euler"`, the default, or `"rk4"`; neurons and muscles always
    /// step with Euler at `dt`). Written to files only when not the default.
    #[serde(skip_serializing_if = "crate::state::Integrator::is_default")]
    pub integrator: crate::state::Integrator,
    /// A balance aid for tuning curricula; off (all zero) by default. A walk with it on is not
    /// an unaided walk.
    pub assist: Assist,
    /// Pushes, force pulses on segments (`[[walk.pushes]]`, [`super::push`]); none by default.
    /// Written to files only when there are some.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub pushes: Vec<Push>,
    /// The ground (`[walk.ground]`, [`super::ground`]); flat by default, written to files only
    /// when not flat.
    #[serde(skip_serializing_if = "Ground::is_flat")]
    pub ground: Ground,
}

/// A balance aid for tuning curricula ("a hand on the pelvis"): a torque on the root segment
/// about the world's forward (x) and vertical (z) axes, `-roll * phi - roll_damping * w_x` and
/// `-yaw * psi - yaw_damping * w_z`, with `phi`, `psi` the pelvis roll and yaw (the sensors'
/// `r1x`, `r1z`) and `w` its angular velocity in the world. Tuning a 3D controller first with the
/// aid and then with less of it, down to none, lets the search find lateral balance a step at a
/// time. Only the 3D (free-root) body has these rotations; the planar body ignores it.
///
/// `joints` and `joints_damping` add a spring-damper `-joints * q - joints_damping * qdot` on
/// every joint hinge the planar body locks (the 12 whose axis is not along y: hip adduction and
/// rotation, ankle inversion, waist bend and twist, shoulder adduction and rotation) toward 0,
/// the planar body's locked angle: at full strength the 3D body moves nearly as the planar one,
/// whose walkers evolution finds. Its damping joins the joints' damping the body step treats
/// implicitly (`SimState::dof_damping`), so a large one cannot make the step unstable. Off (0)
/// by default and left out of files while off.
///
/// `pitch` and `pitch_damping` hold the upper torso upright: a torque about the world's
/// lateral (y) axis on the trunk segment, `-pitch * theta - pitch_damping * w_y`, `theta` the
/// forward lean of its long axis in the sagittal plane (the tilt the fall rule reads, signed)
/// and `w_y` its pitch rate: a hand on the shoulders against the forward fall. It acts on both
/// bodies. Off (0) by default and left out of files while off.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Assist {
    /// Roll stiffness, N m/rad.
    pub roll: f64,
    /// Roll damping, N m s/rad.
    pub roll_damping: f64,
    /// Yaw stiffness, N m/rad.
    pub yaw: f64,
    /// Yaw damping, N m s/rad.
    pub yaw_damping: f64,
    /// Stiffness on each lateral joint hinge, N m/rad.
    #[serde(skip_serializing_if = "super::is_zero")]
    pub joints: f64,
    /// Damping on each lateral joint hinge, N m s/rad.
    #[serde(skip_serializing_if = "super::is_zero")]
    pub joints_damping: f64,
    /// Trunk pitch stiffness, N m/rad.
    #[serde(skip_serializing_if = "super::is_zero")]
    pub pitch: f64,
    /// Trunk pitch damping, N m s/rad.
    #[serde(skip_serializing_if = "super::is_zero")]
    pub pitch_damping: f64,
}

impl Assist {
    /// Whether the aid does anything.
    pub fn is_on(&self) -> bool {
        *self != Assist::default()
    }

    /// The aid with every gain multiplied by `f`.
    pub fn scaled(&self, f: f64) -> Assist {
        Assist {
            roll: self.roll * f,
            roll_damping: self.roll_damping * f,
            yaw: self.yaw * f,
            yaw_damping: self.yaw_damping * f,
            joints: self.joints * f,
            joints_damping: self.joints_damping * f,
            pitch: self.pitch * f,
            pitch_damping: self.pitch_damping * f,
        }
    }

    /// The gains by name, for validation.
    fn gains(&self) -> [(&'static str, f64); 8] {
        [
            ("roll", self.roll),
            ("roll_damping", self.roll_damping),
            ("yaw", self.yaw),
            ("yaw_damping", self.yaw_damping),
            ("joints", self.joints),
            ("joints_damping", self.joints_damping),
            ("pitch", self.pitch),
            ("pitch_damping", self.pitch_damping),
        ]
    }

    /// Adds the aid's generalized forces to `tau` (the pelvis and joint parts on the free root
    /// only: its angular DOFs 3..6 are in the root frame; the trunk's pitch on both bodies),
    /// and the joint aid's damping to `st.dof_damping` (which the walk has just set to the
    /// muscles'). `trunk` is the upper torso's segment. Returns the size of the aid, N m: the
    /// pelvis torque's norm plus the trunk torque's plus each hinge torque's magnitude (the
    /// walk integrates it over time as `aid_impulse`).
    pub(crate) fn apply(
        &self,
        body: &BodyModel,
        trunk: usize,
        st: &mut SimState,
        tau: &mut [f64],
    ) -> f64 {
        if !self.is_on() {
            return 0.0;
        }
        let mut size = 0.0;
        if self.pitch != 0.0 || self.pitch_damping != 0.0 {
            let r = st.xrot[trunk];
            let lean = r[(0, 2)].atan2(r[(2, 2)]);
            let w = st.sensors.segment_angular_velocity[trunk];
            let torque =
                nalgebra::Vector3::new(0.0, -self.pitch * lean - self.pitch_damping * w.y, 0.0);
            crate::external::add_torque(body, st, trunk, &torque, tau);
            size += torque.y.abs();
        }
        if body.root != RootKind::Free {
            return size;
        }
        let ang = st.segment_angle(0);
        let w = st.sensors.segment_angular_velocity[0];
        let world = nalgebra::Vector3::new(
            -self.roll * ang.x - self.roll_damping * w.x,
            0.0,
            -self.yaw * ang.z - self.yaw_damping * w.z,
        );
        let local = st.xrot[0].transpose() * world;
        for k in 0..3 {
            tau[3 + k] += local[k];
        }
        size += world.norm();
        if self.joints == 0.0 && self.joints_damping == 0.0 {
            return size;
        }
        let first = body.nv() - body.dofs.len();
        for (j, d) in body.dofs.iter().enumerate() {
            if d.kind != DofKind::Hinge || d.is_sagittal() {
                continue;
            }
            let (q, qd) = (st.sensors.joint_angle[j], st.sensors.joint_velocity[j]);
            let t = -self.joints * q - self.joints_damping * qd;
            tau[first + j] += t;
            st.dof_damping[j] += self.joints_damping;
            size += t.abs();
        }
        size
    }
}

impl Default for WalkConfig {
    fn default() -> Self {
        WalkConfig {
            seconds: 20.0,
            stop_after_steps: 8,
            fitness: FitnessWeights::default(),
            objective: Objective::default(),
            fall: FallRules::default(),
            steps: StepRules::default(),
            dt: 0.0005,
            integrator: crate::state::Integrator::default(),
            assist: Assist::default(),
            pushes: Vec::new(),
            ground: Ground::default(),
        }
    }
}

/// Why a [`WalkConfig`] is unusable: the field (dotted for nested ones, e.g. `steps.min_air_time`)
/// and what is wrong with it.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("{field}: {problem}")]
pub struct ConfigError {
    /// The offending field.
    pub field: String,
    /// What is wrong with it.
    pub problem: String,
}

pub(crate) fn err(field: impl Into<String>, problem: impl Into<String>) -> Result<(), ConfigError> {
    Err(ConfigError {
        field: field.into(),
        problem: problem.into(),
    })
}

/// Longest walk [`WalkConfig::validate`] accepts, simulated seconds (an hour; the paper's
/// walks last 20 s).
pub const MAX_SECONDS: f64 = 3600.0;
/// Smallest time step [`WalkConfig::validate`] accepts, s.
pub const MIN_DT: f64 = 1e-6;
/// Largest time step [`WalkConfig::validate`] accepts, s.
pub const MAX_DT: f64 = 0.01;
/// Most simulation steps of one walk (`seconds / dt`) [`WalkConfig::validate`] accepts.
pub const MAX_WALK_STEPS: f64 = 1e8;

impl WalkConfig {
    /// Checks the settings; the error names the field.
    pub fn validate(&self) -> Result<(), ConfigError> {
        if !(self.seconds.is_finite() && self.seconds > 0.0 && self.seconds <= MAX_SECONDS) {
            return err(
                "seconds",
                format!("must be in (0, {MAX_SECONDS}] s, got {}", self.seconds),
            );
        }
        if !(self.dt.is_finite() && (MIN_DT..=MAX_DT).contains(&self.dt)) {
            return err(
                "dt",
                format!("must be in [{MIN_DT}, {MAX_DT}] s, got {}", self.dt),
            );
        }
        let steps = self.seconds / self.dt;
        if steps > MAX_WALK_STEPS {
            return err(
                "seconds / dt",
                format!(
                    "a walk of {} s at dt {} s is {steps:.3e} steps, at most {MAX_WALK_STEPS:e} (shorten seconds or raise dt)",
                    self.seconds, self.dt
                ),
            );
        }
        self.objective.validate()?;
        let f = &self.fitness;
        for (n, v) in [
            ("distance", f.distance),
            ("steps", f.steps),
            ("time", f.time),
            ("energy", f.energy),
        ] {
            if !v.is_finite() {
                return err(format!("fitness.{n}"), format!("must be finite, got {v}"));
            }
        }
        let f = &self.fall;
        if f.min_pelvis_height.is_nan() {
            return err("fall.min_pelvis_height", "must not be NaN");
        }
        // An upper bound must be positive (infinite: off); at or below 0 it would end every
        // walk at its first step, and NaN would switch the rule off unseen.
        for (n, v) in [
            ("max_trunk_tilt", f.max_trunk_tilt),
            ("max_pelvis_roll", f.max_pelvis_roll),
        ] {
            if v.is_nan() || v <= 0.0 {
                return err(
                    format!("fall.{n}"),
                    format!("must be positive (or infinite, off), got {v}"),
                );
            }
        }
        for (n, v) in self.assist.gains() {
            if !(v.is_finite() && v >= 0.0) {
                return err(
                    format!("assist.{n}"),
                    format!("must be a number >= 0, got {v}"),
                );
            }
        }
        for (i, p) in self.pushes.iter().enumerate() {
            p.validate(i)?;
        }
        self.ground.validate()?;
        self.steps.validate()
    }

    /// [`WalkConfig::validate`], then what needs the body: the pushes' segment names.
    pub fn validate_for(&self, body: &BodyModel) -> Result<(), ConfigError> {
        self.validate()?;
        for (i, p) in self.pushes.iter().enumerate() {
            p.check_body(i, body)?;
        }
        Ok(())
    }
}

impl StepRules {
    fn validate(&self) -> Result<(), ConfigError> {
        if !(self.min_air_time.is_finite() && self.min_air_time >= 0.0) {
            let v = self.min_air_time;
            return err("steps.min_air_time", format!("must be >= 0, got {v}"));
        }
        if !(self.confirm_time.is_finite() && self.confirm_time >= 0.0) {
            let v = self.confirm_time;
            return err("steps.confirm_time", format!("must be >= 0, got {v}"));
        }
        if !self.min_step_length.is_finite() {
            let v = self.min_step_length;
            return err("steps.min_step_length", format!("must be finite, got {v}"));
        }
        Ok(())
    }
}
