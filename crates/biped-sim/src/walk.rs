//! The walking evaluation: the body ([`BodyModel`]) driven by 32 Hill muscles
//! ([`Musculature`]) whose excitations are the outputs of a 12-oscillator Matsuoka network
//! ([`NeuralModel`]) fed back by 12 feedback networks ([`Feedback`]) reading the sensor vector
//! ([`crate::terminals`]); [`simulate`] runs it from a documented initial posture until a fall,
//! a time limit or the paper's termination rule, and scores it ([`WalkResult`]).
//!
//! ## One control step (0.5 ms), in order
//! 1. sensors: [`SensorLayout::fill`] from the body state after the last step and the neuron
//!    outputs (a NaN ends the run as diverged);
//! 2. feedback: `fb.feedback(sensors, f)` writes `f_{2k}` of each oscillator (an `Err` ends
//!    the run as diverged);
//! 3. neural network: [`neural::step`] (Euler; the extensor receives `-f_{2k}`);
//! 4. muscles: [`muscle::muscles`] turns the new neuron outputs into joint torques;
//! 5. body: [`crate::step`]; a diverged step ends the run as diverged;
//! 6. gait: heel strikes ([`StepCounter`]), fall rules ([`FallRules`]), stop rules.
//!
//! ## Oscillators (one per actuated DOF)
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

pub use crate::model::BodyModel;
use crate::model::{RootKind, Side};
pub use crate::muscle::Musculature;
use crate::muscle::{self, MuscleState};
pub use crate::neural::NeuralModel;
use crate::neural::{self, NeuralState};
use crate::objective::{self, Objective};
use crate::sim::StepOutcome;
use crate::state::{SimConfig, SimState};
use crate::terminals::{sensor_table, SensorLayout, NUM_SENSORS};
use serde::{Deserialize, Serialize};
use std::time::Instant;

/// The oscillator names, in index order (table in the module doc).
pub const OSCILLATORS: [&str; 12] = [
    "waist_pitch",
    "hip_r_pitch",
    "knee_r",
    "ankle_r_pitch",
    "hip_l_pitch",
    "knee_l",
    "ankle_l_pitch",
    "shoulder_r_pitch",
    "waist_roll",
    "hip_r_roll",
    "hip_l_roll",
    "shoulder_l_pitch",
];

/// A controller's feedback networks.
pub trait Feedback {
    /// Write the flexor feedback f_{2k} of every oscillator k into `out` (len = number of
    /// oscillators) from the sensor vector (ordered as Walker::sensor_names()). Err ends the
    /// simulation as a diverged result carrying the message.
    fn feedback(&mut self, sensors: &[f64], out: &mut [f64]) -> Result<(), String>;
}

/// No feedback at all: every oscillator runs free.
#[derive(Clone, Copy, Debug, Default)]
pub struct ZeroFeedback;

impl Feedback for ZeroFeedback {
    fn feedback(&mut self, _sensors: &[f64], out: &mut [f64]) -> Result<(), String> {
        out.iter_mut().for_each(|x| *x = 0.0);
        Ok(())
    }
}

/// The start of a walk.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct InitialPosture {
    /// Joint angles by DOF name, rad (DOFs not listed, or absent from the body, stay at 0).
    /// Default: `hip_r_flex` 0.2, `knee_r_flex` 0.05, `hip_l_flex` -0.15, `knee_l_flex` 0.1.
    pub angles: Vec<(String, f64)>,
    /// Set each ankle's dorsiflexion so that the foot is flat (`knee - hip` in the sagittal
    /// plane), overriding `angles` for the ankles. Default true.
    pub flat_feet: bool,
    /// Initial forward velocity of the whole body, m/s. Default 0.3.
    pub forward_speed: f64,
    /// Initial sideways velocity of the whole body, m/s, positive to the left (+y). Default 0.
    /// Mid-gait, the body moves towards the stance foot when the other foot lifts off; a start
    /// from rest sideways leaves the first stance with the centre of mass falling away from the
    /// stance foot. The planar body has no sideways motion and ignores it.
    pub lateral_speed: f64,
}

impl Default for InitialPosture {
    fn default() -> Self {
        InitialPosture {
            angles: vec![
                ("hip_r_flex".into(), 0.2),
                ("knee_r_flex".into(), 0.05),
                ("hip_l_flex".into(), -0.15),
                ("knee_l_flex".into(), 0.1),
            ],
            flat_feet: true,
            forward_speed: 0.3,
            lateral_speed: 0.0,
        }
    }
}

/// A complete walker: body, muscles, nervous system, start posture, and the lookup tables built
/// from them. Immutable during a simulation; `Send + Sync`.
#[derive(Clone, Debug)]
pub struct Walker {
    /// The body.
    pub body: BodyModel,
    /// The muscles (resolved against `body`).
    pub muscles: Musculature,
    /// The oscillator network.
    pub neural: NeuralModel,
    /// The start of every walk.
    pub initial: InitialPosture,
    sensor_names: Vec<String>,
    oscillator_names: Vec<String>,
    layout: SensorLayout,
    /// Per segment: false for feet; the distal end of the segment in its own frame, m.
    tips: Vec<(bool, nalgebra::Vector3<f64>)>,
    trunk: usize,
}

impl Walker {
    /// The paper's 3D walker: [`BodyModel::default_3d`], [`Musculature::default_walker`], 12
    /// default oscillators.
    pub fn default_3d() -> Walker {
        Walker::with_body(BodyModel::default_3d()).expect("the default walker is valid")
    }

    /// The sagittal-plane walker (module doc).
    pub fn planar() -> Walker {
        Walker::with_body(BodyModel::planar()).expect("the planar walker is valid")
    }

    /// The walker's defaults on another body (a model file, or a body's planar variant):
    /// [`Musculature::default_walker`], 12 default oscillators, the default start. Errors if the
    /// muscles do not fit the body.
    pub fn with_body(body: BodyModel) -> Result<Walker, String> {
        Walker::new(
            body,
            Musculature::default_walker(),
            NeuralModel::uniform(12),
            InitialPosture::default(),
        )
    }

    /// Builds a walker from its parts: resolves the muscles against the body and validates the
    /// network (12 oscillators, as the sensor vector has 24 neuron outputs).
    pub fn new(
        body: BodyModel,
        mut muscles: Musculature,
        neural: NeuralModel,
        initial: InitialPosture,
    ) -> Result<Walker, String> {
        if neural.num_oscillators() != OSCILLATORS.len() {
            return Err(format!(
                "neural.oscillators: the walker needs {} oscillators, got {}",
                OSCILLATORS.len(),
                neural.num_oscillators()
            ));
        }
        neural.validate().map_err(|e| format!("neural.{e}"))?;
        muscles.resolve(&body, neural.num_neurons())?;
        if !initial.forward_speed.is_finite() {
            return Err("initial.forward_speed: must be finite".into());
        }
        if !initial.lateral_speed.is_finite() {
            return Err("initial.lateral_speed: must be finite".into());
        }
        for (name, v) in &initial.angles {
            if !v.is_finite() {
                return Err(format!("initial.angles: `{name}` must be finite"));
            }
        }
        for (side, name) in [(Side::Right, "right"), (Side::Left, "left")] {
            let Some(foot) = body.segments.iter().position(|s| s.foot == Some(side)) else {
                return Err(format!(
                    "the body has no {name} foot (a segment with foot = \"{name}\")"
                ));
            };
            if !body.contact_points.iter().any(|c| c.segment == foot) {
                return Err(format!(
                    "the {name} foot `{}` has no contact points: the walker would sink through the ground",
                    body.segments[foot].name
                ));
            }
        }
        let layout = SensorLayout::new(&body)?;
        let tips = body
            .segments
            .iter()
            .map(|s| {
                let n = s.com.norm();
                let tip = if n > 1e-12 {
                    s.com * (s.length / n)
                } else {
                    s.com
                };
                (s.foot.is_none(), tip)
            })
            .collect();
        let trunk = body
            .segment_index("upper_torso")
            .ok_or("the body has no segment `upper_torso`")?;
        Ok(Walker {
            body,
            muscles,
            neural,
            initial,
            sensor_names: sensor_table().into_iter().map(|s| s.name).collect(),
            oscillator_names: OSCILLATORS.iter().map(|s| s.to_string()).collect(),
            layout,
            tips,
            trunk,
        })
    }

    /// GP terminals, input-vector order ([`crate::terminals`]; the same for every body).
    pub fn sensor_names(&self) -> &[String] {
        &self.sensor_names
    }

    /// Number of oscillators (12).
    pub fn num_oscillators(&self) -> usize {
        self.neural.num_oscillators()
    }

    /// Oscillator names ([`OSCILLATORS`]).
    pub fn oscillator_names(&self) -> &[String] {
        &self.oscillator_names
    }

    /// Puts `st` into the initial posture (module doc), refreshed.
    pub fn initial_state(&self, st: &mut SimState) {
        let body = &self.body;
        st.reset(body);
        let qo = body.qpos_offset();
        for (name, v) in &self.initial.angles {
            if let Some(j) = body.dof_index(name) {
                st.qpos[qo + j] = *v;
            }
        }
        if self.initial.flat_feet {
            for s in ["r", "l"] {
                let get = |n: String| body.dof_index(&n).map(|j| st.qpos[qo + j]).unwrap_or(0.0);
                let hip = get(format!("hip_{s}_flex"));
                let knee = get(format!("knee_{s}_flex"));
                if let Some(j) = body.dof_index(&format!("ankle_{s}_dorsi")) {
                    st.qpos[qo + j] = knee - hip;
                }
            }
        }
        st.refresh(body);
        let low = st
            .contacts
            .iter()
            .map(|c| c.pos.z)
            .fold(f64::INFINITY, f64::min);
        let dz = if low.is_finite() { -low } else { 0.0 };
        let v = self.initial.forward_speed;
        match body.root {
            RootKind::Free => {
                st.qpos[2] += dz;
                st.qvel[0] = v;
                st.qvel[1] = self.initial.lateral_speed;
            }
            RootKind::Planar => {
                for (j, d) in body.dofs[body.segments[0].dofs.clone()].iter().enumerate() {
                    if d.kind == crate::model::DofKind::Slide {
                        if d.axis.z.abs() > 0.5 {
                            st.qpos[j] += dz * d.axis.z.signum();
                        } else if d.axis.x.abs() > 0.5 {
                            st.qvel[j] = v * d.axis.x.signum();
                        }
                    }
                }
            }
            RootKind::Fixed => {}
        }
        st.refresh(body);
    }
}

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

/// When the walker has fallen (each rule can be switched off with a non-finite value or false).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct FallRules {
    /// Pelvis frame origin (mid-hip) below this height, m. Default 0.65 (about 70 % of the
    /// standing 0.92 m).
    pub min_pelvis_height: f64,
    /// Upper-torso axis more than this from the vertical, rad. Default 1.0 (57 deg).
    pub max_trunk_tilt: f64,
    /// A segment other than a foot (its origin or distal end) at or below the ground. Default
    /// true.
    pub non_foot_contact: bool,
}

impl Default for FallRules {
    fn default() -> Self {
        FallRules {
            min_pelvis_height: 0.65,
            max_trunk_tilt: 1.0,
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

/// Longest walk [`WalkConfig::validate`] accepts, simulated seconds (an hour; the paper's
/// walks last 20 s).
pub const MAX_SECONDS: f64 = 3600.0;
/// Smallest time step [`WalkConfig::validate`] accepts, s.
pub const MIN_DT: f64 = 1e-6;
/// Largest time step [`WalkConfig::validate`] accepts, s.
pub const MAX_DT: f64 = 0.01;
/// Most simulation steps of one walk (`seconds / dt`) [`WalkConfig::validate`] accepts.
pub const MAX_WALK_STEPS: f64 = 1e8;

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
    /// A balance aid for tuning curricula; off (all zero) by default. A walk with it on is not
    /// an unaided walk.
    pub assist: Assist,
}

/// A balance aid for tuning curricula ("a hand on the pelvis"): a torque on the root segment
/// about the world's forward (x) and vertical (z) axes, `-roll * phi - roll_damping * w_x` and
/// `-yaw * psi - yaw_damping * w_z`, with `phi`, `psi` the pelvis roll and yaw (the sensors'
/// `r1x`, `r1z`) and `w` its angular velocity in the world. Tuning a 3D controller first with the
/// aid and then with less of it, down to none, lets the search find lateral balance a step at a
/// time. Only the 3D (free-root) body has these rotations; the planar body ignores it.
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
}

impl Assist {
    /// Whether the aid does anything.
    pub fn is_on(&self) -> bool {
        *self != Assist::default()
    }

    /// Adds the aid's generalized forces to `tau` (free root only: its angular DOFs 3..6 are in
    /// the root frame).
    fn apply(&self, body: &BodyModel, st: &SimState, tau: &mut [f64]) {
        if !self.is_on() || body.root != RootKind::Free {
            return;
        }
        let ang = st.sensors.segment_angle[0];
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
            assist: Assist::default(),
        }
    }
}

impl WalkConfig {
    /// Checks the settings; the error names the field.
    pub fn validate(&self) -> Result<(), String> {
        if !(self.seconds.is_finite() && self.seconds > 0.0 && self.seconds <= MAX_SECONDS) {
            return Err(format!(
                "seconds: must be in (0, {MAX_SECONDS}] s, got {}",
                self.seconds
            ));
        }
        if !(self.dt.is_finite() && (MIN_DT..=MAX_DT).contains(&self.dt)) {
            return Err(format!(
                "dt: must be in [{MIN_DT}, {MAX_DT}] s, got {}",
                self.dt
            ));
        }
        let steps = self.seconds / self.dt;
        if steps > MAX_WALK_STEPS {
            return Err(format!(
                "seconds / dt: a walk of {} s at dt {} s is {steps:.3e} steps, at most {MAX_WALK_STEPS:e} (shorten seconds or raise dt)",
                self.seconds, self.dt
            ));
        }
        let f = &self.fitness;
        for (n, v) in [
            ("distance", f.distance),
            ("steps", f.steps),
            ("time", f.time),
            ("energy", f.energy),
        ] {
            if !v.is_finite() {
                return Err(format!("fitness.{n}: must be finite, got {v}"));
            }
        }
        self.objective.validate()?;
        if self.fall.min_pelvis_height.is_nan() || self.fall.max_trunk_tilt.is_nan() {
            return Err("fall: min_pelvis_height and max_trunk_tilt must not be NaN".into());
        }
        let a = &self.assist;
        for (n, v) in [
            ("roll", a.roll),
            ("roll_damping", a.roll_damping),
            ("yaw", a.yaw),
            ("yaw_damping", a.yaw_damping),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(format!("assist.{n}: must be a number >= 0, got {v}"));
            }
        }
        let s = &self.steps;
        if !(s.min_air_time.is_finite() && s.min_air_time >= 0.0) {
            return Err(format!(
                "steps.min_air_time: must be >= 0, got {}",
                s.min_air_time
            ));
        }
        if !(s.confirm_time.is_finite() && s.confirm_time >= 0.0) {
            return Err(format!(
                "steps.confirm_time: must be >= 0, got {}",
                s.confirm_time
            ));
        }
        if !s.min_step_length.is_finite() {
            return Err(format!(
                "steps.min_step_length: must be finite, got {}",
                s.min_step_length
            ));
        }
        Ok(())
    }
}

/// A simulation observer, called at the start, then every `interval()` seconds, and once more
/// with the final state (unless that was just recorded).
pub trait Recorder {
    /// Seconds between frames; 0 = every step.
    fn interval(&self) -> f64;
    /// Receives one frame.
    fn record(&mut self, frame: &Frame<'_>);
}

/// What a [`Recorder`] sees.
pub struct Frame<'a> {
    /// Simulated time, s.
    pub time: f64,
    /// The walker.
    pub walker: &'a Walker,
    /// The body state.
    pub state: &'a SimState,
    /// The sensor vector (as [`Walker::sensor_names`]).
    pub sensors: &'a [f64],
    /// Muscle activations (as `walker.muscles.muscles`), 0-1.
    pub activations: &'a [f64],
    /// Neuron outputs `y` (24).
    pub neurons: &'a [f64],
}

impl<'a> Frame<'a> {
    /// The frame of the state as it is now (its time is the state's).
    fn now(
        walker: &'a Walker,
        state: &'a SimState,
        sensors: &'a [f64],
        activations: &'a [f64],
        neurons: &'a [f64],
    ) -> Frame<'a> {
        Frame {
            time: state.time,
            walker,
            state,
            sensors,
            activations,
            neurons,
        }
    }
}

/// Why a walk ended.
#[derive(Clone, Debug, PartialEq)]
pub enum EndReason {
    /// The time limit was reached.
    TimeLimit,
    /// `stop_after_steps` steps were counted.
    Steps,
    /// A fall rule fired (detail says which).
    Fell(String),
    /// A NaN sensor, a feedback error or a diverged body step (detail says which).
    Diverged(String),
}

impl EndReason {
    /// Short machine-readable reason: `time_limit`, `steps`, `fell`, `diverged`.
    pub fn reason(&self) -> &'static str {
        match self {
            EndReason::TimeLimit => "time_limit",
            EndReason::Steps => "steps",
            EndReason::Fell(_) => "fell",
            EndReason::Diverged(_) => "diverged",
        }
    }

    /// Human-readable detail.
    pub fn detail(&self) -> String {
        match self {
            EndReason::TimeLimit => "time limit reached".into(),
            EndReason::Steps => "step count reached".into(),
            EndReason::Fell(d) | EndReason::Diverged(d) => d.clone(),
        }
    }
}

impl std::fmt::Display for EndReason {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}: {}", self.reason(), self.detail())
    }
}

impl Serialize for EndReason {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeStruct;
        let mut st = s.serialize_struct("EndReason", 2)?;
        st.serialize_field("reason", self.reason())?;
        st.serialize_field("detail", &self.detail())?;
        st.end()
    }
}

/// One touchdown of a foot after a swing.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct HeelStrike {
    /// Time, s.
    pub time: f64,
    /// 0 right, 1 left.
    pub side: usize,
    /// Landing foot's ankle position x, y (m, world).
    pub x: f64,
    /// See `x`.
    pub y: f64,
    /// Forward distance of the landing ankle ahead of the other ankle, m.
    pub length: f64,
    /// Lateral distance between the ankles, m.
    pub width: f64,
    /// True if it counted as a step (alternating side, long enough, not followed by a fall
    /// within `confirm_time`).
    pub counted: bool,
}

/// Detects heel strikes from the per-foot contact flags (usable on synthetic sequences).
#[derive(Clone, Debug, PartialEq)]
pub struct StepCounter {
    rules: StepRules,
    contact: [bool; 2],
    lift_off: [f64; 2],
    last_side: Option<usize>,
    /// Counted steps so far.
    pub steps: u32,
}

impl StepCounter {
    /// A counter with the feet's contact flags at the start. A foot that starts in the air has
    /// not lifted off, so its first touchdown is not a heel strike.
    pub fn new(rules: StepRules, contact: [bool; 2], time: f64) -> StepCounter {
        let lift = |c: bool| if c { time } else { f64::INFINITY };
        StepCounter {
            rules,
            contact,
            lift_off: [lift(contact[0]), lift(contact[1])],
            last_side: None,
            steps: 0,
        }
    }

    /// Feeds one sample: time (s), contact flags, ankle positions (m, world) of the two feet.
    /// Returns the heel strike if a foot touched down after at least `min_air_time` in the air.
    pub fn update(
        &mut self,
        time: f64,
        contact: [bool; 2],
        ankle: [[f64; 2]; 2],
    ) -> Option<HeelStrike> {
        let mut out = None;
        for side in 0..2 {
            let was = self.contact[side];
            let now = contact[side];
            if was && !now {
                self.lift_off[side] = time;
            }
            if !was && now && time - self.lift_off[side] >= self.rules.min_air_time {
                let o = 1 - side;
                let length = ankle[side][0] - ankle[o][0];
                let width = (ankle[side][1] - ankle[o][1]).abs();
                let counted = self.last_side != Some(side) && length >= self.rules.min_step_length;
                if counted {
                    self.last_side = Some(side);
                    self.steps += 1;
                }
                out = Some(HeelStrike {
                    time,
                    side,
                    x: ankle[side][0],
                    y: ankle[side][1],
                    length,
                    width,
                    counted,
                });
            }
        }
        self.contact = contact;
        out
    }
}

/// Outcome and gait measures of one walk.
#[derive(Clone, Debug, Serialize)]
pub struct WalkResult {
    /// Forward (x) displacement of the centre of mass from the start to the end (for a fall:
    /// to the moment the fall was detected; for a divergence: the last good step), m.
    pub distance: f64,
    /// Counted steps (alternating heel strikes, [`StepRules`]).
    pub steps: u32,
    /// Forward-step credit of the counted steps ([`crate::objective::forward_steps`], with the
    /// forward objective's `min_progress`, or its default under the paper's objective): about
    /// `steps` for a walk, about 0 for stepping in place.
    pub forward_steps: f64,
    /// Fitness ([`FitnessWeights`]), from the same measures.
    pub fitness: f64,
    /// True if a fall rule ended the walk.
    pub fell: bool,
    /// True if the walk ended as diverged (NaN sensor, feedback error, body divergence).
    pub diverged: bool,
    /// Simulated time at the end, s.
    pub time: f64,
    /// Why it ended.
    pub end: EndReason,
    /// `distance / time`, m/s.
    pub speed: f64,
    /// Counted steps per minute between the first and the last counted step (0 with fewer
    /// than 2 steps), 1/min.
    pub cadence: f64,
    /// Mean forward distance between successive counted strikes of the same foot (0 if none),
    /// m.
    pub stride_length: f64,
    /// Mean time between successive counted strikes of the same foot (0 if none), s.
    pub stride_period: f64,
    /// Mean lateral distance between the ankles at counted strikes (0 if none), m.
    pub step_width: f64,
    /// Time of the fall, s (`None` if it did not fall).
    pub time_to_fall: Option<f64>,
    /// Positive mechanical work of all muscles, J.
    pub energy: f64,
    /// `energy / (m g distance)` (0 if distance <= 0), dimensionless.
    pub cost_of_transport: f64,
    /// Every heel strike, counted or not.
    pub heel_strikes: Vec<HeelStrike>,
}

/// Wall-clock split of a walk ([`bench_walk`]).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct WalkBenchReport {
    /// Steps timed.
    pub steps: usize,
    /// Whole walking simulation (sensors, feedback, neurons, muscles, body, gait checks) per
    /// step, untimed run, microseconds.
    pub us_per_step_walk: f64,
    /// The body step alone ([`crate::step`]) per step, timed inside the walk, microseconds.
    pub us_per_body_step: f64,
    /// Everything else per step (sensors, feedback, neurons, muscles, gait), microseconds.
    pub us_per_neuromuscular: f64,
    /// `us_per_step_walk / us_per_body_step`.
    pub ratio: f64,
    /// Mean time per step of each stage in the timed runs (sensors, feedback, neural, muscles,
    /// body, gait; best of 5), microseconds (clock reads add about 0.03 us each).
    pub stages_us: Vec<(String, f64)>,
}

/// Stage names of [`WalkBenchReport::stages_us`].
const STAGES: [&str; 6] = ["sensors", "feedback", "neural", "muscles", "body", "gait"];

/// Per-stage wall-clock accumulators (s) and the step count.
#[derive(Default)]
struct Timers {
    stage: [f64; 6],
    steps: usize,
    last: Option<Instant>,
}

impl Timers {
    #[inline]
    fn lap(t: &mut Option<&mut Timers>, stage: usize) {
        if let Some(t) = t.as_deref_mut() {
            let now = Instant::now();
            if let Some(last) = t.last {
                t.stage[stage] += (now - last).as_secs_f64();
            }
            t.last = Some(now);
        }
    }
}

/// Runs one walk (module doc). Never panics on a bad controller: a NaN sensor, a feedback error
/// or a diverged body step ends the walk with [`EndReason::Diverged`]; an invalid `cfg` too.
pub fn simulate(
    walker: &Walker,
    cfg: &WalkConfig,
    fb: &mut dyn Feedback,
    rec: Option<&mut dyn Recorder>,
) -> WalkResult {
    run(walker, cfg, fb, rec, None)
}

/// Times walks with zero feedback until at least `steps` steps ran: the whole simulation per
/// step against the body step alone. Each figure is the best of 5 repetitions (the machine is
/// shared; the minimum is the least disturbed).
pub fn bench_walk(walker: &Walker, steps: usize) -> WalkBenchReport {
    let cfg = WalkConfig {
        stop_after_steps: 0,
        ..WalkConfig::default()
    };
    let mut total = 0usize;
    let mut us_walk = f64::INFINITY;
    for _ in 0..5 {
        let mut n = 0usize;
        let t0 = Instant::now();
        while n < steps.max(1) {
            let r = run(walker, &cfg, &mut ZeroFeedback, None, None);
            n += (r.time / cfg.dt).round() as usize;
        }
        us_walk = us_walk.min(t0.elapsed().as_secs_f64() * 1e6 / n as f64);
        total = n;
    }
    let mut stages = [f64::INFINITY; 6];
    for _ in 0..5 {
        let mut t = Timers::default();
        while t.steps < steps.max(1) {
            run(walker, &cfg, &mut ZeroFeedback, None, Some(&mut t));
        }
        for (best, x) in stages.iter_mut().zip(t.stage) {
            *best = best.min(x * 1e6 / t.steps as f64);
        }
    }
    let us_body = stages[4];
    WalkBenchReport {
        steps: total,
        us_per_step_walk: us_walk,
        us_per_body_step: us_body,
        us_per_neuromuscular: us_walk - us_body,
        ratio: us_walk / us_body,
        stages_us: STAGES
            .iter()
            .zip(stages)
            .map(|(n, x)| (n.to_string(), x))
            .collect(),
    }
}

fn run(
    walker: &Walker,
    cfg: &WalkConfig,
    fb: &mut dyn Feedback,
    mut rec: Option<&mut dyn Recorder>,
    mut timing: Option<&mut Timers>,
) -> WalkResult {
    let body = &walker.body;
    let mut st = SimState::with_config(
        body,
        SimConfig {
            dt: cfg.dt,
            ..SimConfig::default()
        },
    );
    let mut neurons = NeuralState::new(&walker.neural);
    let mut ms = MuscleState::new(&walker.muscles, body);
    let mut sensors = vec![0.0; NUM_SENSORS];
    let mut f = vec![0.0; walker.num_oscillators()];
    let mut tau = vec![0.0; body.nv()];
    let mut strikes = Vec::with_capacity(64);
    if let Err(e) = cfg.validate() {
        return finish(
            walker,
            cfg,
            &st,
            0.0,
            0,
            strikes,
            0.0,
            None,
            EndReason::Diverged(format!("invalid config: {e}")),
            0.0,
        );
    }
    walker.initial_state(&mut st);
    let x0 = st.sensors.com.x;
    let mut last_good_x = x0;
    let foot = [
        body.segment_index("foot_r").unwrap_or(0),
        body.segment_index("foot_l").unwrap_or(0),
    ];
    let ankles = |st: &SimState| {
        [
            [st.xpos[foot[0]].x, st.xpos[foot[0]].y],
            [st.xpos[foot[1]].x, st.xpos[foot[1]].y],
        ]
    };
    let mut counter = StepCounter::new(cfg.steps.clone(), st.sensors.foot_contact, 0.0);
    let mut next_frame = 0.0;
    let mut last_frame = f64::NEG_INFINITY;
    let n_steps = (cfg.seconds / cfg.dt).round() as u64;
    let mut end = EndReason::TimeLimit;
    let mut fall_time = None;
    for _ in 0..n_steps {
        if let Some(t) = timing.as_deref_mut() {
            t.last = Some(Instant::now());
            t.steps += 1;
        }
        // 1. Sensors.
        walker.layout.fill(body, &st, &neurons.y, &mut sensors);
        if let Some(i) = sensors.iter().position(|x| !x.is_finite()) {
            end = EndReason::Diverged(format!(
                "sensor {} is {}",
                walker.sensor_names[i], sensors[i]
            ));
            break;
        }
        if let Some(r) = rec.as_deref_mut() {
            if st.time >= next_frame - 1e-12 {
                r.record(&Frame::now(
                    walker,
                    &st,
                    &sensors,
                    &ms.activation,
                    &neurons.y,
                ));
                next_frame += r.interval().max(0.0);
                last_frame = st.time;
            }
        }
        Timers::lap(&mut timing, 0);
        // 2. Feedback networks.
        if let Err(e) = fb.feedback(&sensors, &mut f) {
            end = EndReason::Diverged(format!("feedback: {e}"));
            break;
        }
        Timers::lap(&mut timing, 1);
        // 3. Neural oscillators.
        neural::step(&walker.neural, &mut neurons, &f, cfg.dt);
        Timers::lap(&mut timing, 2);
        // 4. Muscles.
        muscle::muscles(
            &walker.muscles,
            body,
            &st,
            &neurons.y,
            &mut ms,
            &mut tau,
            cfg.dt,
        );
        cfg.assist.apply(body, &st, &mut tau);
        // 5. Body.
        Timers::lap(&mut timing, 3);
        let outcome = crate::sim::step(body, &mut st, &tau);
        Timers::lap(&mut timing, 4);
        match outcome {
            StepOutcome::Ok => {}
            StepOutcome::Diverged(d) => {
                end = EndReason::Diverged(format!("body step at t = {:.4} s: {d:?}", st.time));
                break;
            }
            StepOutcome::BadInput { reason } => {
                end = EndReason::Diverged(format!(
                    "muscle torques at t = {:.4} s: {reason}",
                    st.time
                ));
                break;
            }
        }
        last_good_x = st.sensors.com.x;
        // 6. Gait: heel strikes, falls, stop rule.
        if let Some(h) = counter.update(st.time, st.sensors.foot_contact, ankles(&st)) {
            strikes.push(h);
        }
        if let Some(why) = fallen(walker, &cfg.fall, &st) {
            fall_time = Some(st.time);
            end = EndReason::Fell(why);
            // Strikes just before the fall are part of the collapse, not steps.
            for h in strikes.iter_mut() {
                if h.counted && h.time > st.time - cfg.steps.confirm_time {
                    h.counted = false;
                    counter.steps -= 1;
                }
            }
            break;
        }
        let confirmed = strikes
            .iter()
            .filter(|h| h.counted && h.time <= st.time - cfg.steps.confirm_time)
            .count() as u32;
        Timers::lap(&mut timing, 5);
        if cfg.stop_after_steps > 0 && confirmed >= cfg.stop_after_steps {
            end = EndReason::Steps;
            break;
        }
    }
    // A last frame with the final state, so a recording shows the end (the fall).
    if let Some(r) = rec {
        if st.time > last_frame {
            walker.layout.fill(body, &st, &neurons.y, &mut sensors);
            r.record(&Frame::now(
                walker,
                &st,
                &sensors,
                &ms.activation,
                &neurons.y,
            ));
        }
    }
    finish(
        walker,
        cfg,
        &st,
        last_good_x - x0,
        counter.steps,
        strikes,
        ms.positive_work,
        fall_time,
        end,
        st.time,
    )
}

fn fallen(walker: &Walker, rules: &FallRules, st: &SimState) -> Option<String> {
    let z = st.xpos[0].z;
    if z < rules.min_pelvis_height {
        return Some(format!(
            "pelvis at {z:.3} m, below {} m",
            rules.min_pelvis_height
        ));
    }
    let tilt = st.xrot[walker.trunk][(2, 2)].clamp(-1.0, 1.0).acos();
    if tilt > rules.max_trunk_tilt {
        return Some(format!(
            "trunk tilted {tilt:.3} rad, beyond {} rad",
            rules.max_trunk_tilt
        ));
    }
    if rules.non_foot_contact {
        for (b, (check, tip)) in walker.tips.iter().enumerate() {
            if *check {
                let end = st.xpos[b] + st.xrot[b] * tip;
                let low = st.xpos[b].z.min(end.z);
                if low <= 0.0 {
                    return Some(format!(
                        "{} touched the ground",
                        walker.body.segments[b].name
                    ));
                }
            }
        }
    }
    None
}

#[allow(clippy::too_many_arguments)]
fn finish(
    walker: &Walker,
    cfg: &WalkConfig,
    _st: &SimState,
    distance: f64,
    steps: u32,
    strikes: Vec<HeelStrike>,
    energy: f64,
    time_to_fall: Option<f64>,
    end: EndReason,
    time: f64,
) -> WalkResult {
    let counted: Vec<&HeelStrike> = strikes.iter().filter(|h| h.counted).collect();
    let cadence = if counted.len() >= 2 {
        let span = counted[counted.len() - 1].time - counted[0].time;
        if span > 0.0 {
            60.0 * (counted.len() - 1) as f64 / span
        } else {
            0.0
        }
    } else {
        0.0
    };
    let (mut sl, mut sp, mut n) = (0.0, 0.0, 0usize);
    for side in 0..2 {
        let same: Vec<&&HeelStrike> = counted.iter().filter(|h| h.side == side).collect();
        for w in same.windows(2) {
            sl += w[1].x - w[0].x;
            sp += w[1].time - w[0].time;
            n += 1;
        }
    }
    let (stride_length, stride_period) = if n > 0 {
        (sl / n as f64, sp / n as f64)
    } else {
        (0.0, 0.0)
    };
    let step_width = if counted.is_empty() {
        0.0
    } else {
        counted.iter().map(|h| h.width).sum::<f64>() / counted.len() as f64
    };
    let fitness = match &cfg.objective {
        Objective::Paper => {
            let w = &cfg.fitness;
            w.distance * distance + w.steps * steps as f64 + w.time * time - w.energy * energy
        }
        Objective::Forward(w) => objective::forward_fitness(
            w,
            &objective::Measures {
                distance,
                steps,
                time,
                horizon: cfg.seconds,
                fell: !matches!(end, EndReason::Steps | EndReason::TimeLimit),
                energy,
                strikes: &strikes,
            },
        ),
    };
    let forward_steps = objective::forward_credit(&cfg.objective, &strikes);
    let weight = walker.body.total_mass() * walker.body.gravity;
    let diverged = matches!(end, EndReason::Diverged(_));
    WalkResult {
        distance,
        steps,
        forward_steps,
        fitness,
        fell: matches!(end, EndReason::Fell(_)),
        diverged,
        time,
        end,
        speed: if time > 0.0 { distance / time } else { 0.0 },
        cadence,
        stride_length,
        stride_period,
        step_width,
        time_to_fall,
        energy,
        cost_of_transport: if distance > 0.0 {
            energy / (weight * distance)
        } else {
            0.0
        },
        heel_strikes: strikes,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Rotation3, Vector3};

    /// The aid's torque, rotated into the root frame, is the PD law in world axes; the planar
    /// body and a zero aid get nothing.
    #[test]
    fn assist_is_a_world_frame_pd_torque_on_the_pelvis() {
        let w = Walker::default_3d();
        let mut st = SimState::new(&w.body);
        w.initial_state(&mut st);
        // Roll the pelvis by 0.1 rad and yaw it by -0.2 rad, spinning at (0.5, 0, 1) rad/s.
        let r = Rotation3::from_euler_angles(0.1, 0.0, -0.2);
        let q = nalgebra::UnitQuaternion::from_rotation_matrix(&r);
        st.qpos[3..7].copy_from_slice(&[q.w, q.i, q.j, q.k]);
        let w_world = Vector3::new(0.5, 0.0, 1.0);
        let w_local = r.inverse() * w_world;
        st.qvel[3..6].copy_from_slice(w_local.as_slice());
        st.refresh(&w.body);
        let a = Assist {
            roll: 400.0,
            roll_damping: 40.0,
            yaw: 100.0,
            yaw_damping: 20.0,
        };
        let mut tau = vec![0.0; w.body.nv()];
        a.apply(&w.body, &st, &mut tau);
        let world = Vector3::new(-400.0 * 0.1 - 40.0 * 0.5, 0.0, -100.0 * -0.2 - 20.0 * 1.0);
        let got = r * Vector3::new(tau[3], tau[4], tau[5]);
        assert!((got - world).norm() < 1e-9, "{got} vs {world}");
        assert!(tau[..3].iter().chain(&tau[6..]).all(|&x| x == 0.0));
        let mut none = vec![0.0; w.body.nv()];
        Assist::default().apply(&w.body, &st, &mut none);
        assert!(none.iter().all(|&x| x == 0.0));
        let p = Walker::planar();
        let mut sp = SimState::new(&p.body);
        p.initial_state(&mut sp);
        let mut tp = vec![0.0; p.body.nv()];
        a.apply(&p.body, &sp, &mut tp);
        assert!(tp.iter().all(|&x| x == 0.0));
        let bad = WalkConfig {
            assist: Assist { roll: -1.0, ..a },
            ..WalkConfig::default()
        };
        assert!(bad.validate().unwrap_err().contains("assist.roll"));
    }

    /// Pushed sideways, the 3D body with zero feedback rolls far less with a strong aid (the
    /// aid acts in the walk loop).
    #[test]
    fn assist_acts_in_the_walk() {
        struct MaxRoll(f64);
        impl Recorder for MaxRoll {
            fn interval(&self) -> f64 {
                0.0
            }
            fn record(&mut self, frame: &Frame<'_>) {
                let roll = frame.state.sensors.segment_angle[0].x.abs();
                self.0 = self.0.max(roll);
            }
        }
        let mut w = Walker::default_3d();
        w.initial.lateral_speed = 0.5;
        let roll = |assist: Assist| {
            let cfg = WalkConfig {
                seconds: 0.4,
                assist,
                ..WalkConfig::default()
            };
            let mut rec = MaxRoll(0.0);
            simulate(&w, &cfg, &mut ZeroFeedback, Some(&mut rec));
            rec.0
        };
        let free = roll(Assist::default());
        let held = roll(Assist {
            roll: 2000.0,
            roll_damping: 200.0,
            yaw: 500.0,
            yaw_damping: 50.0,
        });
        assert!(free > 0.05, "{free}");
        assert!(held < 0.5 * free, "{held} vs {free}");
    }
}
