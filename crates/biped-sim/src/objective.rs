//! The walk's fitness: which objective scores a walk ([`Objective`], `[walk] objective`), and
//! the forward-step credit that separates walking from stepping in place.
//!
//! - [`Objective::Paper`] (default): the paper's `F = 10 x distance + 100 x steps` with the
//!   weights of [`crate::walk::FitnessWeights`] (`[walk] fitness`). It pays 100 for a counted
//!   step whether or not the body advanced, and 10 per metre: for an unstable walker, stepping
//!   on the spot is its optimum.
//! - [`Objective::Forward`]: pays for walking. Each counted step earns step credit only in
//!   proportion to the forward progress it made (its landing ankle's advance over the previous
//!   counted strike, full credit at `min_progress`), so a step in place earns nothing; time
//!   survived gives the first generations a gradient (a walk that reaches the horizon or the
//!   step target is credited the whole horizon); a speed band and effort shape the gaits that
//!   already walk. Weights in [`ForwardWeights`].

use crate::walk::{ConfigError, HeelStrike};
use serde::{Deserialize, Serialize};

/// Which objective scores a walk (module doc). TOML: `objective = { kind = "paper" }` or
/// `objective = { kind = "forward", step = 100.0, ... }`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum Objective {
    /// The paper's weighted sum (`[walk] fitness`).
    #[default]
    Paper,
    /// Forward progress per counted step, time survived, a speed band, effort.
    Forward(ForwardWeights),
}

/// Weights of [`Objective::Forward`]:
/// `F = s * (step * forward_steps + distance * d) + time * t_credit - speed * band_miss
///  - speed_over * over * t - energy * E`,
/// with `forward_steps` from [`forward_steps`], `d` the forward distance of the centre of mass
/// (m), `t_credit` the time survived (the whole horizon if the walk did not fall, s),
/// `band_miss` how far the mean speed lies outside `[speed_min, speed_max]` (m/s), `over` how
/// far it lies above `speed_max` (m/s), `t` the time walked (s; both speed terms counted only
/// once two forward steps are made), `E` the positive muscle work (J) and `s` the survival
/// factor `(t_credit / horizon)^survival` (1 for a walk that did not fall, and for every walk
/// with `survival = 0`, the default).
///
/// Why a survival factor: under the horizon, a gait that dives forward and falls after six
/// quick steps outscores one that takes four and stays up, although only the second can grow
/// the horizon; the runs that stalled below a 4 s horizon held such divers for hundreds of
/// generations. With `survival = 1` the diver's step credit for 6 steps in 2.5 of 4 s falls
/// to 375, below the 400 of four steps that stay up.
///
/// Why `speed_over` is per second walked: a walk faster by `dv` gains about `dv / L` steps
/// and `dv` metres per second (`L` the step length), `(step / L + distance) dv` of fitness per
/// second, about 175 dv at 0.6 m steps with the default weights. The flat `speed` penalty
/// cannot outweigh that over a 20 s walk (it costs 100 dv once), so with it alone the search
/// always prefers the fastest gait it finds; `speed_over` above that rate makes running past
/// the band's top unprofitable at every horizon.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ForwardWeights {
    /// Per forward step (full credit). Default 100.
    pub step: f64,
    /// Forward progress of a step that earns full credit, m. Default 0.3 (about half a
    /// person's step at 1.2 m/s).
    pub min_progress: f64,
    /// Per metre of forward distance. Default 10.
    pub distance: f64,
    /// Per second survived. Default 10.
    pub time: f64,
    /// Lower end of the speed band, m/s. Default 0.5.
    pub speed_min: f64,
    /// Upper end of the speed band, m/s. Default 1.8.
    pub speed_max: f64,
    /// Penalty per m/s outside the band. Default 100.
    pub speed: f64,
    /// Penalty per m/s above `speed_max` per second walked. Default 0 (off); the scratch
    /// configs use 250, above the ~175 a faster gait gains per m/s per second (struct doc).
    pub speed_over: f64,
    /// Penalty per joule of positive muscle work. Default 0.
    pub energy: f64,
    /// Exponent of the survival factor that scales a fallen walk's step and distance credit
    /// (struct doc). Default 0 (off).
    pub survival: f64,
    /// Penalty per N m of the balance aid's mean size over the walk (`WalkResult::aid_impulse`
    /// over the time walked), charged for the whole horizon (`aid * mean * horizon`), so that
    /// among aided walks the search prefers those that lean on the aid less, and a walk that
    /// falls early is charged as much as one that uses the same aid to the end (charging the
    /// impulse itself would pay for falling). Default 0 (off), left out of files while off.
    #[serde(skip_serializing_if = "crate::walk::is_zero")]
    pub aid: f64,
}

impl Default for ForwardWeights {
    fn default() -> Self {
        ForwardWeights {
            step: 100.0,
            min_progress: 0.3,
            distance: 10.0,
            time: 10.0,
            speed_min: 0.5,
            speed_max: 1.8,
            speed: 100.0,
            speed_over: 0.0,
            energy: 0.0,
            survival: 0.0,
            aid: 0.0,
        }
    }
}

impl Objective {
    /// Checks the weights; the error names the field.
    pub fn validate(&self) -> Result<(), ConfigError> {
        let bad = |field: &str, problem: String| {
            Err(ConfigError {
                field: format!("objective.{field}"),
                problem,
            })
        };
        let Objective::Forward(w) = self else {
            return Ok(());
        };
        let fields = [
            ("step", w.step),
            ("distance", w.distance),
            ("time", w.time),
            ("speed", w.speed),
            ("speed_over", w.speed_over),
            ("energy", w.energy),
            ("speed_min", w.speed_min),
            ("survival", w.survival),
            ("aid", w.aid),
        ];
        for (name, v) in fields {
            if !(v.is_finite() && v >= 0.0) {
                return bad(name, format!("must be finite and >= 0, got {v}"));
            }
        }
        if !(w.min_progress.is_finite() && w.min_progress > 0.0) {
            return bad(
                "min_progress",
                format!("must be positive, got {}", w.min_progress),
            );
        }
        if !(w.speed_max.is_finite() && w.speed_max >= w.speed_min) {
            return bad(
                "speed_max",
                format!(
                    "must be finite and >= speed_min ({}), got {}",
                    w.speed_min, w.speed_max
                ),
            );
        }
        Ok(())
    }
}

/// Forward-step credit of a walk: each counted strike earns `clamp(progress / min_progress, 0,
/// 1)`, where `progress` is its ankle's forward advance over the previous counted strike (the
/// other foot), or, for the first counted strike, its lead over the other ankle.
pub fn forward_steps(strikes: &[HeelStrike], min_progress: f64) -> f64 {
    let mut prev: Option<f64> = None;
    let mut credit = 0.0;
    for h in strikes.iter().filter(|h| h.counted) {
        let progress = match prev {
            Some(x) => h.x - x,
            None => h.length,
        };
        credit += (progress / min_progress).clamp(0.0, 1.0);
        prev = Some(h.x);
    }
    credit
}

/// The measures an objective reads.
#[derive(Clone, Copy, Debug)]
pub struct Measures<'a> {
    /// Forward distance of the centre of mass, m.
    pub distance: f64,
    /// Counted steps.
    pub steps: u32,
    /// Simulated time at the end, s.
    pub time: f64,
    /// The walk's horizon (time limit), s.
    pub horizon: f64,
    /// True if it fell or diverged.
    pub fell: bool,
    /// Positive muscle work, J.
    pub energy: f64,
    /// The balance aid used, N m s (0 unaided).
    pub aid_impulse: f64,
    /// Every heel strike.
    pub strikes: &'a [HeelStrike],
}

/// The forward-step credit with the default (or the forward objective's) `min_progress`.
pub fn forward_credit(objective: &Objective, strikes: &[HeelStrike]) -> f64 {
    let min_progress = match objective {
        Objective::Forward(w) => w.min_progress,
        Objective::Paper => ForwardWeights::default().min_progress,
    };
    forward_steps(strikes, min_progress)
}

/// Forward objective's fitness of a walk (module doc).
pub fn forward_fitness(w: &ForwardWeights, m: &Measures<'_>) -> f64 {
    let fwd = forward_steps(m.strikes, w.min_progress);
    let t_credit = if m.fell { m.time } else { m.horizon };
    let speed = if m.time > 0.0 {
        m.distance / m.time
    } else {
        0.0
    };
    let (miss, over) = if fwd >= 2.0 {
        let over = (speed - w.speed_max).max(0.0);
        ((w.speed_min - speed).max(0.0) + over, over)
    } else {
        (0.0, 0.0)
    };
    let credit = w.step * fwd + w.distance * m.distance;
    // Off (0) by default: left out rather than multiplied by 1, as `speed_over` below.
    let credit = if w.survival == 0.0 || !m.fell {
        credit
    } else {
        credit * (t_credit / m.horizon).clamp(0.0, 1.0).powf(w.survival)
    };
    let fitness = credit + w.time * t_credit - w.speed * miss - w.energy * m.energy;
    // Off by default, and then left out, as `speed_over` below.
    let fitness = if w.aid == 0.0 || m.time <= 0.0 {
        fitness
    } else {
        fitness - w.aid * (m.aid_impulse / m.time) * m.horizon
    };
    // Off by default: the term is left out rather than added as 0 x ..., which keeps every
    // earlier run bit-identical even when `over * m.time` is not finite.
    if w.speed_over == 0.0 {
        fitness
    } else {
        fitness - w.speed_over * over * m.time
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn strike(side: usize, x: f64, length: f64, counted: bool) -> HeelStrike {
        HeelStrike {
            time: 0.0,
            side,
            x,
            y: 0.0,
            length,
            width: 0.1,
            counted,
        }
    }

    /// Stepping in place (feet landing side by side, each a little ahead of the other) earns
    /// almost no credit; walking earns one per step.
    #[test]
    fn steps_in_place_earn_no_credit() {
        let in_place = [
            strike(0, 0.06, 0.06, true),
            strike(1, 0.0, 0.06, true),
            strike(0, 0.06, 0.06, true),
            strike(1, 0.0, 0.06, true),
        ];
        let c = forward_steps(&in_place, 0.3);
        assert!(c < 0.5, "{c}");
        let walking = [
            strike(0, 0.3, 0.3, true),
            strike(1, 0.9, 0.6, true),
            strike(0, 1.5, 0.6, true),
            strike(1, 2.1, 0.6, false),
            strike(1, 2.1, 0.6, true),
        ];
        assert_eq!(forward_steps(&walking, 0.3), 4.0);
        fn m(strikes: &[HeelStrike], distance: f64) -> Measures<'_> {
            Measures {
                distance,
                steps: 4,
                time: 2.0,
                horizon: 5.0,
                fell: true,
                energy: 0.0,
                aid_impulse: 0.0,
                strikes,
            }
        }
        let w = ForwardWeights::default();
        assert!(
            forward_fitness(&w, &m(&walking, 2.1))
                > forward_fitness(&w, &m(&in_place, 0.1)) + 300.0
        );
    }

    /// Over 20 s a faster gait (longer steps at a higher cadence) outscores a gait inside the
    /// band under the flat band penalty alone; `speed_over` at the scratch configs' 250 turns
    /// that round, and a gait inside the band scores the same with or without it.
    #[test]
    fn speed_over_makes_running_past_the_band_unprofitable() {
        fn gait(steps: usize, length: f64) -> Vec<HeelStrike> {
            (0..steps)
                .map(|k| strike(k % 2, length * (k + 1) as f64, length, true))
                .collect()
        }
        let fast = gait(53, 0.62); // 32.9 m in 20 s: 1.64 m/s
        let in_band = gait(45, 0.6); // 27 m: 1.35 m/s
        let score = |w: &ForwardWeights, strikes: &[HeelStrike]| {
            forward_fitness(
                w,
                &Measures {
                    distance: strikes.last().unwrap().x,
                    steps: strikes.len() as u32,
                    time: 20.0,
                    horizon: 20.0,
                    fell: false,
                    energy: 0.0,
                    aid_impulse: 0.0,
                    strikes,
                },
            )
        };
        let flat = ForwardWeights {
            speed_max: 1.4,
            ..ForwardWeights::default()
        };
        assert!(score(&flat, &fast) > score(&flat, &in_band) + 500.0);
        let over = ForwardWeights {
            speed_over: 250.0,
            ..flat.clone()
        };
        assert!(score(&over, &fast) < score(&over, &in_band));
        assert_eq!(score(&over, &in_band), score(&flat, &in_band));
        let bad = Objective::Forward(ForwardWeights {
            speed_over: -1.0,
            ..ForwardWeights::default()
        });
        assert_eq!(bad.validate().unwrap_err().field, "objective.speed_over");
    }

    /// The survival factor ranks a walker that stays up over one that dives forward with more
    /// steps and falls, leaves walks that did not fall and `survival = 0` untouched.
    #[test]
    fn survival_factor_prefers_staying_up() {
        let steps = |n: usize| -> Vec<HeelStrike> {
            (0..n)
                .map(|k| strike(k % 2, 0.3 * (k + 1) as f64, 0.3, true))
                .collect()
        };
        let (dive, stay) = (steps(6), steps(4));
        let score = |w: &ForwardWeights, strikes: &[HeelStrike], time: f64, fell: bool| {
            forward_fitness(
                w,
                &Measures {
                    distance: strikes.last().unwrap().x,
                    steps: strikes.len() as u32,
                    time,
                    horizon: 4.0,
                    fell,
                    energy: 0.0,
                    aid_impulse: 0.0,
                    strikes,
                },
            )
        };
        let plain = ForwardWeights::default();
        let survival = ForwardWeights {
            survival: 1.0,
            ..plain.clone()
        };
        assert!(score(&plain, &dive, 2.5, true) > score(&plain, &stay, 4.0, false));
        assert!(score(&survival, &dive, 2.5, true) < score(&survival, &stay, 4.0, false));
        assert_eq!(
            score(&survival, &stay, 4.0, false),
            score(&plain, &stay, 4.0, false)
        );
        // A fall at the horizon's half halves the credit: 6 steps and 1.8 m.
        let half = score(&survival, &dive, 2.0, true);
        assert!(
            (half - (0.5 * (600.0 + 18.0) + 20.0)).abs() < 1e-9,
            "{half}"
        );
        let bad = Objective::Forward(ForwardWeights {
            survival: f64::NAN,
            ..plain
        });
        assert_eq!(bad.validate().unwrap_err().field, "objective.survival");
    }

    #[test]
    fn bad_weights_are_named() {
        let o = Objective::Forward(ForwardWeights {
            speed_max: 0.1,
            ..ForwardWeights::default()
        });
        assert_eq!(o.validate().unwrap_err().field, "objective.speed_max");
        assert!(Objective::Paper.validate().is_ok());
    }
}
