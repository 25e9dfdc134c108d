//! # controller: the walking problem and the controller file, gluing gp-core to biped-sim
//!
//! (Named `controller`, not `walker`, so that the crate and `biped_sim::Walker`, the body
//! model, no longer share a name.)
//!
//! gp-core knows nothing of physics and biped-sim nothing of genetic programming; this crate
//! depends on both and holds everything that needs the two together:
//!
//! - [`ctl`]: the controller file (`.ctl`), 12 feedback networks as s-expressions over the
//!   walker's sensor names plus an optional TOML tail of parameters; reading, writing, errors
//!   with file and line.
//! - [`params`]: applying that tail (`[neural]`, `[muscles]`, `[initial]`, `[walk]`) to a
//!   `Walker` and a `WalkConfig`.
//! - [`feedback`]: [`TapeFeedback`], a compiled group of networks as the simulator's
//!   `Feedback`.
//! - [`problem`]: [`WalkProblem`], the GP problem (`evaluate(&Group) -> Evaluation`).
//! - [`evolved`]: walker parameters (start speeds, oscillator constants) evolved as genes of
//!   each group, next to its networks.
//! - [`record`]: trajectory outputs as `Recorder`s, [`CsvRecorder`], [`SvgRecorder`] (a
//!   filmstrip drawn by [`svg`]) and [`MotionRecorder`] (BVH, MuJoCo qpos, positions).
//! - [`tune`]: CMA-ES over the constants of a fixed-structure controller (`evobiped tune`).
//!
//! Invariant: this is the only crate that knows both trees and bodies; the sensor names of
//! `Walker::sensor_names` are the variable names of every primitive set used here, in order.

pub mod ctl;
pub mod ctl_edit;
pub mod evolved;
pub mod feedback;
pub mod mirror;
pub mod params;
pub mod problem;
pub mod record;
pub mod svg;
pub mod tune;

pub use ctl::{parse_ctl, read_ctl, write_ctl, Controller, CtlError, CtlErrorKind};
pub use evolved::EvolvedParam;
pub use feedback::TapeFeedback;
pub use params::{resolve, tail_toml, Overrides, Params, Tail};
pub use problem::{HorizonAssist, WalkProblem, WalkProblemError};
pub use record::{CsvRecorder, FrameGrid, MotionRecorder, SvgRecorder};
