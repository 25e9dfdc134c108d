//! The walker, the walk's model: body, muscles, oscillator network and start posture, plus the
//! lookup tables derived from them once in [`Walker::new`]. Immutable: a change (a new start
//! posture, say) builds a new walker through the same constructor, so the caches can never
//! disagree with the parts.

use super::OSCILLATORS;
use crate::model::{BodyKind, BodyModel, RootKind};
use crate::muscle::{MuscleError, Musculature, ResolvedMusculature};
use crate::neural::{NeuralModel, NeuralModelError};
use crate::state::SimState;
use crate::terminals::{
    extra_sensor_table, sensor_table, MissingSegment, SensorLayout, NUM_SENSORS,
};
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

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
    /// How far the oscillators of [`crate::oscillators::ALTERNATE`] (the left leg's sagittal
    /// joints and the right shoulder) start from the standard start, 0-1. At 0, the default,
    /// every oscillator starts alike (flexor at `u = 0.1`, extensor at rest); with no
    /// inter-oscillator connections the twelve then run in phase, both legs flexing together.
    /// At 1 those four start with the extensor excited instead (`u = 0.1` on the extensor),
    /// half a cycle from their partners: the legs alternate and each arm swings with the other
    /// leg from the first step. Between, `u = 0.1 (1 - a)` on the flexor and `0.1 a` on the
    /// extensor. Written to files only when not 0.
    #[serde(skip_serializing_if = "super::is_zero")]
    pub alternate: f64,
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
            alternate: 0.0,
        }
    }
}

/// Why the parts of a [`Walker`] do not make one.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum WalkerError {
    /// The network has the wrong number of oscillators.
    #[error("neural.oscillators: the walker needs {expected} oscillators, got {found}")]
    Oscillators {
        /// [`OSCILLATORS`]`.len()`.
        expected: usize,
        /// Oscillators of the network given.
        found: usize,
    },
    /// The network is invalid.
    #[error("neural.{0}")]
    Neural(NeuralModelError),
    /// The muscles do not fit the body or the network.
    #[error(transparent)]
    Muscles(#[from] MuscleError),
    /// A start speed is not finite.
    #[error("initial.{field}: must be finite")]
    InitialSpeed {
        /// `forward_speed` or `lateral_speed`.
        field: &'static str,
    },
    /// `initial.alternate` is outside 0-1 (or NaN).
    #[error("initial.alternate: must be in 0-1, got {value}")]
    InitialAlternate {
        /// The value given.
        value: f64,
    },
    /// A start angle is not finite.
    #[error("initial.angles: `{dof}` must be finite")]
    InitialAngle {
        /// The DOF it is for.
        dof: String,
    },
    /// The sensors need a segment the body lacks.
    #[error("sensors: {0}")]
    Sensors(MissingSegment),
    /// The fall rules or the step counter need a segment the body lacks.
    #[error("{0}")]
    Segment(MissingSegment),
    /// A foot without contact points: the walker would sink through the ground.
    #[error("the foot `{0}` has no contact points: the walker would sink through the ground")]
    FootWithoutContacts(String),
}

/// A complete walker: body, muscles, nervous system, start posture, and the lookup tables built
/// from them. Immutable (fields private, read through the accessors); `Send + Sync`.
#[derive(Clone, Debug)]
pub struct Walker {
    body: BodyModel,
    /// Resolved against `body`.
    muscles: ResolvedMusculature,
    neural: NeuralModel,
    initial: InitialPosture,
    sensor_names: Vec<String>,
    oscillator_names: Vec<String>,
    layout: SensorLayout,
    /// Per segment: false for feet; the distal end of the segment in its own frame, m.
    tips: Vec<(bool, Vector3<f64>)>,
    /// Segment index of `upper_torso` (the trunk-tilt fall rule).
    trunk: usize,
    /// Segment indices of `foot_r`, `foot_l` (the ankles of the step counter).
    feet: [usize; 2],
}

impl Walker {
    /// The paper's 3D walker: [`BodyModel::default_3d`], [`Musculature::default_walker`], 12
    /// default oscillators.
    pub fn default_3d() -> Walker {
        Walker::with_body(BodyModel::default_3d()).expect("the default walker is valid")
    }

    /// The sagittal-plane walker (module doc of [`crate::walk`]).
    pub fn planar() -> Walker {
        Walker::with_body(BodyModel::planar()).expect("the planar walker is valid")
    }

    /// The built-in walker on `kind`'s body: [`Walker::default_3d`] or [`Walker::planar`].
    pub fn builtin(kind: BodyKind) -> Walker {
        match kind {
            BodyKind::ThreeD => Walker::default_3d(),
            BodyKind::Planar => Walker::planar(),
        }
    }

    /// The walker's defaults on another body (a model file, or a body's planar variant):
    /// [`Musculature::default_walker`], 12 default oscillators, the default start. Errors if the
    /// muscles do not fit the body.
    pub fn with_body(body: BodyModel) -> Result<Walker, WalkerError> {
        Walker::new(
            body,
            Musculature::default_walker(),
            NeuralModel::uniform(OSCILLATORS.len()),
            InitialPosture::default(),
        )
    }

    /// Builds a walker from its parts: resolves the muscles against the body, validates the
    /// network (one oscillator per entry of [`crate::oscillators::LAYOUT`], as the sensor vector has their neuron outputs) and the start, and
    /// looks up the segments the walk needs (`upper_torso`, `foot_r`, `foot_l`, the thighs of
    /// the sensors): a body without them is an error, never a silent default.
    pub fn new(
        body: BodyModel,
        muscles: Musculature,
        neural: NeuralModel,
        initial: InitialPosture,
    ) -> Result<Walker, WalkerError> {
        if neural.num_oscillators() != OSCILLATORS.len() {
            return Err(WalkerError::Oscillators {
                expected: OSCILLATORS.len(),
                found: neural.num_oscillators(),
            });
        }
        neural.validate().map_err(WalkerError::Neural)?;
        let muscles = muscles.resolve(&body, neural.num_neurons())?;
        for (field, v) in [
            ("forward_speed", initial.forward_speed),
            ("lateral_speed", initial.lateral_speed),
        ] {
            if !v.is_finite() {
                return Err(WalkerError::InitialSpeed { field });
            }
        }
        if !(0.0..=1.0).contains(&initial.alternate) {
            return Err(WalkerError::InitialAlternate {
                value: initial.alternate,
            });
        }
        if let Some((dof, _)) = initial.angles.iter().find(|(_, v)| !v.is_finite()) {
            let dof = dof.clone();
            return Err(WalkerError::InitialAngle { dof });
        }
        let layout = SensorLayout::new(&body).map_err(WalkerError::Sensors)?;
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
        let segment = |name: &str| {
            body.segment_index(name)
                .ok_or_else(|| WalkerError::Segment(MissingSegment(name.to_string())))
        };
        let trunk = segment("upper_torso")?;
        let feet = [segment("foot_r")?, segment("foot_l")?];
        for &f in &feet {
            if !body.contact_points.iter().any(|c| c.segment == f) {
                return Err(WalkerError::FootWithoutContacts(
                    body.segments[f].name.clone(),
                ));
            }
        }
        Ok(Walker {
            body,
            muscles,
            neural,
            initial,
            sensor_names: sensor_table()
                .into_iter()
                .chain(extra_sensor_table())
                .map(|s| s.name)
                .collect(),
            oscillator_names: OSCILLATORS.iter().map(|s| s.to_string()).collect(),
            layout,
            tips,
            trunk,
            feet,
        })
    }

    /// The same walker starting from `initial` (checked as in [`Walker::new`]).
    pub fn with_initial(self, initial: InitialPosture) -> Result<Walker, WalkerError> {
        let (body, muscles, neural, _) = self.into_parts();
        Walker::new(body, muscles, neural, initial)
    }

    /// The parts, for building a changed walker with [`Walker::new`].
    pub fn into_parts(self) -> (BodyModel, Musculature, NeuralModel, InitialPosture) {
        (
            self.body,
            self.muscles.into_spec(),
            self.neural,
            self.initial,
        )
    }

    /// The body.
    pub fn body(&self) -> &BodyModel {
        &self.body
    }

    /// The muscles as data ([`Walker::resolved_muscles`] is what the muscle stage runs).
    pub fn muscles(&self) -> &Musculature {
        self.muscles.spec()
    }

    /// The muscles resolved against [`Walker::body`], for the muscle stage
    /// ([`crate::muscle::muscles`]).
    pub fn resolved_muscles(&self) -> &ResolvedMusculature {
        &self.muscles
    }

    /// The oscillator network.
    pub fn neural(&self) -> &NeuralModel {
        &self.neural
    }

    /// The start of every walk.
    pub fn initial(&self) -> &InitialPosture {
        &self.initial
    }

    /// The sensors a controller file can read, sensor-vector order ([`crate::terminals`]; the
    /// same for every body): the GP terminals ([`Walker::terminal_names`]), then the extra
    /// sensors (`r5`).
    pub fn sensor_names(&self) -> &[String] {
        &self.sensor_names
    }

    /// The GP's terminal set: the first [`NUM_SENSORS`] sensors, the paper's Table 3.
    pub fn terminal_names(&self) -> &[String] {
        &self.sensor_names[..NUM_SENSORS]
    }

    /// Number of oscillators (12).
    pub fn num_oscillators(&self) -> usize {
        self.neural.num_oscillators()
    }

    /// Oscillator names ([`OSCILLATORS`]).
    pub fn oscillator_names(&self) -> &[String] {
        &self.oscillator_names
    }

    /// Segment indices of the right and left foot.
    pub fn feet(&self) -> [usize; 2] {
        self.feet
    }

    /// Segment index of the upper torso (the trunk of the tilt rule).
    pub fn trunk(&self) -> usize {
        self.trunk
    }

    /// The sensor-vector layout for this body.
    pub(crate) fn layout(&self) -> &SensorLayout {
        &self.layout
    }

    /// Per segment: whether touching the ground is a fall (not a foot), and the distal end of
    /// the segment in its own frame, m.
    pub(crate) fn tips(&self) -> &[(bool, Vector3<f64>)] {
        &self.tips
    }

    /// Puts `st` into the initial posture ([`crate::walk`] module doc), refreshed.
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
                if let Some((j, sign)) = body.root_slide(2) {
                    st.qpos[j] += dz * sign;
                }
                if let Some((j, sign)) = body.root_slide(0) {
                    st.qvel[j] = v * sign;
                }
            }
            RootKind::Fixed => {}
        }
        st.refresh(body);
    }
}
