//! Tuning the numeric constants of a fixed-structure controller: CMA-ES over the constants of
//! the 12 feedback networks (and optionally named parameters of the file's TOML tail), as Hase
//! and Yamazaki tuned their hand-designed networks. The structure (which sensors, which
//! products, which functions) is never changed: only `Const` leaves and the named tail numbers
//! move.
//!
//! ## Pieces
//! - [`TuneSpace`]: what is tuned. Each tuned number `v_i` is coded as `v_i = x0_i + s_i y_i`
//!   with `x0_i` its value in the structure file and `s_i = max(|x0_i|, min_scale)`, so CMA-ES
//!   works on `y` (start 0, step size `sigma` = relative change) and a sign flip is reachable.
//! - [`Objective`]: the walk's own fitness ([`biped_sim::WalkResult::fitness`], the paper's
//!   `10 x distance + 100 x steps` unless the tail changes the weights) plus the tuning terms
//!   documented there (survival time, a speed band, a stride-period target).
//! - [`Cmaes`]: the general CMA-ES of [`gp_core::cmaes`] (re-exported here), which maximises.
//! - [`run`]: the generation loop; the caller supplies the batch evaluator (the CLI spreads it
//!   over a rayon pool), so this crate stays free of threads.
//!
//! Files: `space.rs` (the coding), `objective.rs` (the objective, varied starts), `tests.rs`.
//!
//! ## Errors
//! [`TuneError`], typed: each says which option (`min_scale`, `networks`, a tie, a tail path, a
//! `--vary` spec) and what is wrong with it; the CLI adds the option's flag and the file.
//!
//! ## Determinism
//! Candidate `i` of generation `g` is drawn from `gp_core::rng::stream(seed, g, i, TUNE)`, the
//! evaluation is a pure function of the candidate, and all updates run serially in candidate
//! order (ties broken by index). So a run gives the same bits for a seed whatever the number of
//! threads or the order in which the batch was evaluated (tested).

mod objective;
mod space;
#[cfg(test)]
mod tests;

pub use gp_core::cmaes::TUNE;
pub use gp_core::cmaes::{run, Cmaes, CmaesOptions, GenerationLog, TuneOutcome};
pub use objective::{evaluate, evaluate_robust, Objective, Variant, INVALID};
pub use space::{Candidate, Slot, SpaceOptions, TuneSpace};

/// What is wrong with a tuning request (module doc). The messages are the CLI's.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum TuneError {
    /// `min_scale` is not positive.
    #[error("min_scale: must be positive, got {0}")]
    MinScale(f64),
    /// `networks` names an oscillator the controller lacks.
    #[error("networks: oscillator {bad} does not exist (0..{n})")]
    NoSuchNetwork {
        /// The oscillator asked for.
        bad: usize,
        /// How many the controller has.
        n: usize,
    },
    /// A tie between an oscillator and itself or one out of range.
    #[error("tie {a}:{b}: needs two different oscillators below {n}")]
    TieRange {
        /// Original.
        a: usize,
        /// Copy.
        b: usize,
        /// Oscillators.
        n: usize,
    },
    /// A network in two ties.
    #[error("tie {a}:{b}: a network can be in one tie only, as its copy")]
    TiedTwice {
        /// Original.
        a: usize,
        /// Copy.
        b: usize,
    },
    /// Tied networks of different shape.
    #[error(
        "tie {a}:{b}: networks f{} and f{} differ in shape (functions, leaves or constant positions)",
        2 * a,
        2 * b
    )]
    TieShape {
        /// Original.
        a: usize,
        /// Copy.
        b: usize,
    },
    /// A dotted tail path that cannot be tuned.
    #[error("{path}: {problem}")]
    TailPath {
        /// The path as given.
        path: String,
        /// Why not.
        problem: TailProblem,
    },
    /// A bad `PATH=D1:D2:...` variant.
    #[error("`{spec}`: {problem}")]
    Vary {
        /// The spec as given.
        spec: String,
        /// What is wrong.
        problem: String,
    },
}

/// Why a tail path cannot be tuned.
#[derive(Clone, Copy, Debug, PartialEq, Eq, thiserror::Error)]
pub enum TailProblem {
    /// The file has no TOML tail at all.
    #[error("the controller file has no TOML tail")]
    NoTail,
    /// The tail does not write this number.
    #[error("not a number the file's TOML tail writes (set it first: `evobiped ctl set`)")]
    NotWritten,
    /// Not one of the typed numbers of [`crate::params::Params`].
    #[error("not a tunable number ({}, walk.dt)", crate::params::WALKER_NUMBERS)]
    NotTunable,
}
