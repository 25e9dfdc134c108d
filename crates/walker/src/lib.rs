//! # walker: the walking problem, gluing gp-core to biped-sim
//!
//! gp-core knows nothing of physics and biped-sim nothing of genetic programming; this crate
//! depends on both and holds everything that needs the two together:
//!
//! - [`ctl`]: the controller file (`.ctl`), 12 feedback networks as s-expressions over the
//!   walker's sensor names plus an optional TOML tail of parameters; reading, writing, errors
//!   with file and line.
pub mod ctl;
