//! `evobiped`: the command-line front end.
//!
//! Subcommands (each a module of its own in `cmd/`):
//! - `model`: load (or take the default) body model, check it, export it as MuJoCo MJCF or as
//!   the TOML model file.
//! - `forward`: generalized accelerations for one state, in MuJoCo's conventions, as JSON.
//! - `bench`: microseconds per simulation step of the full body, against a baseline.
//!
//! Every error is printed as one `error: ...` line chain naming the file and the problem, and
//! the process exits non-zero; nothing here panics on bad input.

mod cli;
mod fsutil;
mod simulate;
mod tune;

use clap::Parser;
use std::process::ExitCode;

fn main() -> ExitCode {
    let args = cli::Cli::parse();
    init_tracing(args.verbose);
    match cli::run(args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(err) => {
            eprintln!("error: {err}");
            for cause in err.chain().skip(1) {
                eprintln!("  caused by: {cause}");
            }
            ExitCode::FAILURE
        }
    }
}

fn init_tracing(verbose: u8) {
    let default = match verbose {
        // Evolution progress lines (when no progress bar is drawn) are info-level.
        0 => "warn,evobiped::evolve=info",
        1 => "info",
        _ => "debug",
    };
    let filter = tracing_subscriber::EnvFilter::try_from_env("EVOBIPED_LOG")
        .unwrap_or_else(|_| tracing_subscriber::EnvFilter::new(default));
    tracing_subscriber::fmt()
        .with_env_filter(filter)
        .with_writer(std::io::stderr)
        // No colour codes in log files and pipes (evolve's progress lines end up there).
        .with_ansi(std::io::IsTerminal::is_terminal(&std::io::stderr()))
        .init();
}
