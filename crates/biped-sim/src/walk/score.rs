//! The names of a walk's scores, defined once: the keys under which the walking problem
//! (`walker::problem::scores`) reports a [`WalkResult`](super::WalkResult)'s measures and which
//! the run files (`stats.jsonl`, `best.ctl`, `run.json`) and reports read back.

/// Forward distance of the centre of mass, m ([`WalkResult::distance`](super::WalkResult)).
pub const DISTANCE: &str = "distance";
/// Counted steps.
pub const STEPS: &str = "steps";
/// Simulated time at the end, s.
pub const TIME: &str = "time";
/// 1 if a fall rule ended the walk, else 0.
pub const FELL: &str = "fell";
/// Mean forward speed, m/s.
pub const SPEED: &str = "speed";
/// Counted steps per minute, 1/min.
pub const CADENCE: &str = "cadence";
/// Mean stride length, m.
pub const STRIDE_LENGTH: &str = "stride_length";
/// Mean stride period, s.
pub const STRIDE_PERIOD: &str = "stride_period";
/// Mean step width, m.
pub const STEP_WIDTH: &str = "step_width";
/// Positive muscle work, J.
pub const ENERGY: &str = "energy";
/// Time of the fall, s (only reported when it fell).
pub const TIME_TO_FALL: &str = "time_to_fall";
/// 1 for an evaluation that failed outright (a panic caught by the evaluator); no walk
/// measures then.
pub const FAILED: &str = "failed";

/// Forward-step credit of the counted steps ([`WalkResult::forward_steps`](super::WalkResult)).
pub const FORWARD_STEPS: &str = "forward_steps";

/// 1 if the walk ended as diverged, else 0.
pub const DIVERGED: &str = "diverged";

/// The fraction of the balance aid the walk had (0-1]; only reported when it had some (a
/// fading aid, `[problem.horizon] assist`): such a walk is not an unaided one.
pub const AIDED: &str = "aided";

/// The balance aid the walk used, N m s (`WalkResult::aid_impulse`); reported with `aided`.
pub const AID_IMPULSE: &str = "aid_impulse";

/// The scores reported for every walk (`time_to_fall` and `aided` only for some), which an
/// objective such as `gp.selection.over` may name.
pub const EVERY_WALK: [&str; 12] = [
    DISTANCE,
    STEPS,
    FORWARD_STEPS,
    TIME,
    FELL,
    SPEED,
    CADENCE,
    STRIDE_LENGTH,
    STRIDE_PERIOD,
    STEP_WIDTH,
    ENERGY,
    DIVERGED,
];

/// Of [`EVERY_WALK`], the scores where lower is better (an objective names them `-fell`, ...).
pub const LOWER_IS_BETTER: [&str; 3] = [FELL, DIVERGED, ENERGY];
