//! `evobiped-master`: an evolution run under MPI (`mpirun -np N evobiped-master --config FILE
//! ...`, the same options as `evobiped evolve`). Rank 0 breeds and writes the run folder; ranks
//! 1..N-1 evaluate (the same code as `evobiped-worker`, which exists for MPMD launches).
//! Results equal `evobiped evolve`'s bit for bit, whatever N.

use clap::Parser;
use std::process::ExitCode;

/// Evolve under MPI: rank 0 breeds, the other ranks simulate.
#[derive(Parser, Debug)]
#[command(version)]
struct Cli {
    /// More log output on stderr (-v info, -vv debug); `EVOBIPED_LOG` overrides.
    #[arg(short, long, action = clap::ArgAction::Count)]
    verbose: u8,
    #[command(flatten)]
    args: evobiped::evolve::EvolveArgs,
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    evobiped::init_tracing(cli.verbose);
    let result = evobiped::dist::master::init().and_then(|universe| {
        let world = universe.world();
        if mpi::traits::Communicator::rank(&world) == 0 {
            evobiped::dist::master::run(&world, &cli.args)
        } else {
            evobiped::dist::worker::run(&world)
        }
    });
    evobiped::exit(result)
}
