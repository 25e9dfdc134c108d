//! `evobiped-worker`: an evaluation rank for MPMD launches
//! (`mpirun -np 1 evobiped-master --config FILE : -np 63 evobiped-worker`). It takes every
//! setting from the master, so it has no options of its own.

use clap::Parser;
use std::process::ExitCode;

/// Evaluate walking simulations for an `evobiped-master` (rank 0) under MPI.
#[derive(Parser, Debug)]
#[command(version)]
struct Cli {
    /// More log output on stderr (-v info, -vv debug); `EVOBIPED_LOG` overrides.
    #[arg(short, long, action = clap::ArgAction::Count)]
    verbose: u8,
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    evobiped::init_tracing(cli.verbose);
    let result = evobiped::dist::master::init().and_then(|universe| {
        let world = universe.world();
        evobiped::dist::worker::run(&world)
    });
    evobiped::exit(result)
}
