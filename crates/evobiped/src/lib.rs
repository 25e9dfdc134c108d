//! Library side of the `evobiped` binaries: evolution runs (local and MPI) shared by
//! `evobiped evolve`, `evobiped-master` and `evobiped-worker`.
//!
//! - [`runconfig`]: the experiment configuration (TOML, `--set` overrides, canonical form).
//! - [`rundir`]: the run folder (checkpoint, statistics, best controller, timings).
//! - [`evolve`]: prepare a run and drive it generation by generation.
//! - [`dist`]: the MPI master/worker layer and its wire format.

pub mod dist;
pub mod evolve;
pub mod fsutil;
pub mod runconfig;
pub mod rundir;
