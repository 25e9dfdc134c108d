//! The tuning objective and the varied starts a robust tuning also walks from.

use super::space::tail_number;
use super::{Candidate, TailProblem, TuneError, TuneSpace};
use biped_sim::{simulate, WalkResult, Walker};
use serde::Serialize;

/// The tuning objective (maximised):
///
/// ```text
/// F = walk fitness + survival T - T (speed_penalty d_speed + period_penalty d_period)
///     - energy_penalty E
/// ```
///
/// with `T` the simulated time before the walk ended (the walk runs `seconds` with no stop
/// rule), `d_speed` how far the mean speed lies outside `[speed_min, speed_max]` (m/s),
/// `d_period = |stride period - period_target|` (s; 0 while fewer than 3 counted steps give no
/// stride period) and `E` the muscles' positive work (J). The speed and period penalties are
/// per simulated second so that they weigh the same at every walk length as the reward they
/// correct (about 100 per step plus 10 per metre). A diverged
/// walk, or one further than `1 m + 5 m/s x T`, scores [`INVALID`].
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Objective {
    /// Reward per simulated second, before a fall. Default 50.
    pub survival: f64,
    /// Lower end of the speed band, m/s. Default 0.8.
    pub speed_min: f64,
    /// Upper end of the speed band, m/s. Default 1.4.
    pub speed_max: f64,
    /// Penalty per second and per m/s outside the band. Default 200.
    pub speed_penalty: f64,
    /// Stride period target, s. Default 1.0.
    pub period_target: f64,
    /// Penalty per second and per second of stride-period error. Default 200.
    pub period_penalty: f64,
    /// Penalty per joule of positive muscle work. Default 0.
    pub energy_penalty: f64,
}

impl Default for Objective {
    fn default() -> Self {
        Objective {
            survival: 50.0,
            speed_min: 0.8,
            speed_max: 1.4,
            speed_penalty: 200.0,
            period_target: 1.0,
            period_penalty: 200.0,
            energy_penalty: 0.0,
        }
    }
}

impl Objective {
    /// The tuning fitness of a walk.
    pub fn score(&self, r: &WalkResult) -> f64 {
        let t = r.time;
        // A walk that diverged, or whose distance is physically impossible (a numerical blow-up
        // the simulator did not catch, as seen in 3D: 1e27 m in one step), must not win.
        if r.diverged || !r.distance.is_finite() || r.distance.abs() > 1.0 + 5.0 * t {
            return INVALID;
        }
        let d_speed = if r.speed < self.speed_min {
            self.speed_min - r.speed
        } else if r.speed > self.speed_max {
            r.speed - self.speed_max
        } else {
            0.0
        };
        let d_period = if r.stride_period > 0.0 {
            (r.stride_period - self.period_target).abs()
        } else {
            0.0
        };
        let f = r.fitness + self.survival * t
            - t * (self.speed_penalty * d_speed + self.period_penalty * d_period)
            - self.energy_penalty * r.energy;
        if f.is_finite() {
            f
        } else {
            INVALID
        }
    }
}

/// The fitness of a candidate that cannot be simulated (invalid tail) or gives a non-finite
/// score: far below any walk, yet finite so logs stay valid JSON.
pub const INVALID: f64 = -1e12;

/// Simulate one candidate on `base`'s body (the walker built from the candidate's
/// parameters, which also give the walk settings); the fitness and the walk (None if the
/// parameters do not build a walker).
pub fn evaluate(
    base: &Walker,
    objective: &Objective,
    cand: &Candidate,
) -> (f64, Option<WalkResult>) {
    let Ok(w) = cand.params.walker(base) else {
        return (INVALID, None);
    };
    let mut fb = crate::TapeFeedback::new(&cand.networks);
    let r = simulate(&w, &cand.params.walk, &mut fb, None);
    (objective.score(&r), Some(r))
}

/// A start variant for robust tuning: the tail number at `path` moved by `delta` (for example
/// the initial sideways speed by +-0.05 m/s). A controller tuned on one start can be a long
/// transient fitted to that start rather than a gait: the 3D reference of issue 5 walked 16
/// steps from its tuned start and 3-7 steps from starts 0.03 m/s either side. Scoring the mean
/// over several starts rewards a gait that the controller returns to.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Variant {
    /// Dotted path of a number in the TOML tail.
    pub path: String,
    /// Offset added to the candidate's value there.
    pub delta: f64,
}

impl Variant {
    /// Parse `PATH=D1:D2:...` (one variant per offset), e.g. `initial.lateral_speed=-0.05:0.05`.
    pub fn parse(spec: &str) -> Result<Vec<Variant>, TuneError> {
        let bad = |problem: String| TuneError::Vary {
            spec: spec.to_string(),
            problem,
        };
        let (path, deltas) = spec
            .split_once('=')
            .ok_or_else(|| bad("expected PATH=D1:D2:...".into()))?;
        let path = path.trim();
        if path.is_empty() {
            return Err(bad("empty path".into()));
        }
        deltas
            .split(':')
            .map(|d| {
                let delta: f64 = d
                    .trim()
                    .parse()
                    .map_err(|_| bad(format!("`{d}` is not a number")))?;
                if !delta.is_finite() || delta == 0.0 {
                    return Err(bad(format!("offset `{d}` must be finite and non-zero")));
                }
                Ok(Variant {
                    path: path.to_string(),
                    delta,
                })
            })
            .collect()
    }

    /// Checks that `path` names a number the structure file's tail writes (and a typed one).
    pub fn check(&self, space: &TuneSpace) -> Result<(), TuneError> {
        tail_number(space.tail(), space.params(), &self.path).map(|_| ())
    }

    /// The candidate with this variant's start: its tail number moved by `delta`.
    pub fn apply(&self, cand: &Candidate) -> Result<Candidate, TuneError> {
        let mut c = cand.clone();
        let v = c
            .params
            .number_mut(&self.path)
            .ok_or_else(|| TuneError::TailPath {
                path: self.path.clone(),
                problem: TailProblem::NotTunable,
            })?;
        *v += self.delta;
        Ok(c)
    }
}

/// [`evaluate`] at the candidate's own start and at each of `variants`: the mean of the scores
/// (an unbuildable variant scores [`INVALID`]) and the walk from the candidate's own start.
/// With no variants this is [`evaluate`].
pub fn evaluate_robust(
    base: &Walker,
    objective: &Objective,
    cand: &Candidate,
    variants: &[Variant],
) -> (f64, Option<WalkResult>) {
    let (own, walk) = evaluate(base, objective, cand);
    if variants.is_empty() {
        return (own, walk);
    }
    let mut sum = own;
    for v in variants {
        sum += match v.apply(cand) {
            Ok(c) => evaluate(base, objective, &c).0,
            Err(_) => INVALID,
        };
    }
    (sum / (1 + variants.len()) as f64, walk)
}
