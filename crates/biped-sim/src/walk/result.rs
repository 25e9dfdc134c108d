//! A walk's outcome: why it ended ([`EndReason`]) and its score and gait measures
//! ([`WalkResult`]), built from the walk's data by [`WalkData::result`].

use super::gait::HeelStrike;
use super::push::PushReport;
use super::{ConfigError, FeedbackError, WalkConfig, WalkData, Walker};
use crate::objective::{self, Objective};
use crate::sim::Divergence;
use serde::Serialize;

/// Why a walk ended.
#[derive(Clone, Debug, PartialEq)]
pub enum EndReason {
    /// The time limit was reached.
    TimeLimit,
    /// `stop_after_steps` steps were counted.
    Steps,
    /// A fall rule fired (which, and the numbers).
    Fell(Fall),
    /// A NaN sensor, a feedback error, a diverged body step or an invalid configuration (which,
    /// with the body's own [`Divergence`] where it was the body).
    Diverged(WalkDivergence),
}

/// The fall rule ([`FallRules`](super::FallRules)) that ended a walk.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum Fall {
    /// The pelvis frame origin sank below `min`, m.
    #[error("pelvis at {height:.3} m, below {min} m")]
    PelvisLow {
        /// Pelvis height, m.
        height: f64,
        /// The rule's `min_pelvis_height`, m.
        min: f64,
    },
    /// The upper torso tilted beyond `max`, rad.
    #[error("trunk tilted {tilt:.3} rad, beyond {max} rad")]
    TrunkTilted {
        /// Angle of the upper-torso axis from the vertical, rad.
        tilt: f64,
        /// The rule's `max_trunk_tilt`, rad.
        max: f64,
    },
    /// The pelvis rolled beyond `max` either way, rad.
    #[error("pelvis rolled {roll:.3} rad, beyond {max} rad")]
    PelvisRolled {
        /// The pelvic obliquity ([`FallRules::max_pelvis_roll`](super::FallRules)), rad.
        roll: f64,
        /// The rule's `max_pelvis_roll`, rad.
        max: f64,
    },
    /// A segment other than a foot touched the ground.
    #[error("{segment} touched the ground")]
    SegmentOnGround {
        /// The segment's name.
        segment: String,
    },
}

/// What made a walk diverge.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum WalkDivergence {
    /// The walk settings are invalid; nothing was simulated.
    #[error("invalid config: {0}")]
    InvalidConfig(ConfigError),
    /// A sensor was NaN or infinite.
    #[error("sensor {name} is {value}")]
    Sensor {
        /// The sensor's name ([`Walker::sensor_names`]).
        name: String,
        /// Its value.
        value: f64,
    },
    /// The feedback networks failed.
    #[error("feedback: {0}")]
    Feedback(FeedbackError),
    /// The body step diverged ([`crate::StepOutcome::Diverged`]).
    #[error("body step at t = {time:.4} s: {divergence:?}")]
    Body {
        /// Simulated time after the step, s.
        time: f64,
        /// The body's report.
        divergence: Divergence,
    },
    /// The body step rejected the torques ([`crate::StepOutcome::BadInput`]).
    #[error("muscle torques at t = {time:.4} s: {reason}")]
    Torques {
        /// Simulated time, s.
        time: f64,
        /// What is wrong with them.
        reason: String,
    },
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
            EndReason::Fell(d) => d.to_string(),
            EndReason::Diverged(d) => d.to_string(),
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
/// Outcome and gait measures of one walk.
#[derive(Clone, Debug, Serialize)]
pub struct WalkResult {
    /// Forward (x) displacement of the centre of mass from the start to the end (for a fall:
    /// to the moment the fall was detected; for a divergence: the last good step), m.
    pub distance: f64,
    /// Counted steps (alternating heel strikes, [`StepRules`](super::StepRules)).
    pub steps: u32,
    /// Forward-step credit of the counted steps ([`crate::objective::forward_steps`], with the
    /// forward objective's `min_progress`, or its default under the paper's objective): about
    /// `steps` for a walk, about 0 for stepping in place.
    pub forward_steps: f64,
    /// Fitness ([`FitnessWeights`](super::FitnessWeights)), from the same measures.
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
    /// Mean angle of the upper torso's long axis from the vertical over the walk's steps, rad
    /// (the angle the fall rule's `max_trunk_tilt` bounds; people walk nearly upright).
    pub trunk_lean_mean: f64,
    /// Largest such angle, rad.
    pub trunk_lean_max: f64,
    /// The balance aid's size ([`super::Assist`]: the pelvis torque's norm plus the trunk's
    /// plus each hinge's) integrated over the walk, N m s; 0 for an unaided walk, and then left
    /// out of the JSON.
    #[serde(skip_serializing_if = "super::is_zero")]
    pub aid_impulse: f64,
    /// Every heel strike, counted or not.
    pub heel_strikes: Vec<HeelStrike>,
    /// The pushes ([`WalkConfig::pushes`], in order): when each started and its impulse.
    /// Left out of the JSON when there are none.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub pushes: Vec<PushReport>,
}
impl WalkData {
    /// The outcome and gait measures of the walk so far (module doc of [`super`]). While the
    /// walk still runs, it is the result of a walk stopped now by its time limit.
    pub fn result(&self, walker: &Walker, cfg: &WalkConfig) -> WalkResult {
        let end = self.end.clone().unwrap_or(EndReason::TimeLimit);
        let distance = self.distance();
        let steps = self.counter.steps;
        let energy = self.muscles.positive_work;
        let time = self.state.time;
        let counted: Vec<&HeelStrike> = self.strikes.iter().filter(|h| h.counted).collect();
        let (stride_length, stride_period) = strides(&counted);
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
                    aid_impulse: self.aid_impulse,
                    strikes: &self.strikes,
                },
            ),
        };
        let forward_steps = objective::forward_credit(&cfg.objective, &self.strikes);
        let weight = walker.body().total_mass() * walker.body().gravity;
        WalkResult {
            distance,
            steps,
            forward_steps,
            fitness,
            fell: matches!(end, EndReason::Fell(_)),
            diverged: matches!(end, EndReason::Diverged(_)),
            time,
            end,
            speed: if time > 0.0 { distance / time } else { 0.0 },
            cadence: cadence(&counted),
            stride_length,
            stride_period,
            step_width,
            time_to_fall: self.fall_time,
            energy,
            cost_of_transport: if distance > 0.0 {
                energy / (weight * distance)
            } else {
                0.0
            },
            trunk_lean_mean: self.lean.mean(),
            trunk_lean_max: self.lean.max(),
            aid_impulse: self.aid_impulse,
            heel_strikes: self.strikes.clone(),
            pushes: self
                .pushes
                .iter()
                .zip(&cfg.pushes)
                .map(|(run, spec)| run.report(spec, cfg.dt))
                .collect(),
        }
    }
}

/// Counted steps per minute between the first and the last counted strike, 1/min.
fn cadence(counted: &[&HeelStrike]) -> f64 {
    if counted.len() >= 2 {
        let span = counted[counted.len() - 1].time - counted[0].time;
        if span > 0.0 {
            return 60.0 * (counted.len() - 1) as f64 / span;
        }
    }
    0.0
}

/// Mean length (m) and period (s) between successive counted strikes of the same foot.
fn strides(counted: &[&HeelStrike]) -> (f64, f64) {
    let (mut sl, mut sp, mut n) = (0.0, 0.0, 0usize);
    for side in 0..2 {
        let same: Vec<&&HeelStrike> = counted.iter().filter(|h| h.side == side).collect();
        for w in same.windows(2) {
            sl += w[1].x - w[0].x;
            sp += w[1].time - w[0].time;
            n += 1;
        }
    }
    if n > 0 {
        (sl / n as f64, sp / n as f64)
    } else {
        (0.0, 0.0)
    }
}
