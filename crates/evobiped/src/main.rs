//! `evobiped`: the command-line front end.
//!
//! Subcommands (arguments and dispatch in `cli.rs`):
//! - `evolve`: the GP on the walking evaluation, on all cores (library: `evolve`, `runconfig`,
//!   `rundir`); `evobiped-master`/`evobiped-worker` run the same under MPI.
//! - `simulate`: one walk of a controller file: measures, CSV trajectory, SVG filmstrip, motion
//!   files, the HTML viewer (`viewer`, `plot`).
//! - `report`: a run folder's plots, best formulas and best walk as one HTML page (`report`).
//! - `tune`: CMA-ES over the constants of a fixed-structure controller.
//! - `ctl`: edit a controller file (a tail key, the velocity frame, switched-off terms).
//! - `model`: check a body model and export it as MuJoCo MJCF.
//! - `forward`: generalized accelerations for one state, in MuJoCo's conventions, as JSON.
//! - `stability`: walk N random generation-0 groups, count the diverged walks.
//! - `bench`: microseconds per simulation step of the full body, against a baseline.
//!
//! Every error is printed as one `error: ...` line chain naming the file and the problem, and
//! the process exits non-zero; nothing here panics on bad input.

mod cli;
mod ctl;
mod plot;
mod report;
// The library's module, so `crate::fsutil` names the same code in the binary and the library.
use evobiped::fsutil;
mod robustness;
mod simulate;
mod stability;
mod tune;
mod viewer;

use clap::Parser;
use std::process::ExitCode;

fn main() -> ExitCode {
    let args = cli::Cli::parse();
    evobiped::init_tracing(args.verbose);
    evobiped::exit(cli::run(args))
}
