//! Library side of the `evobiped` binaries: evolution runs (local and MPI) shared by
//! `evobiped evolve`, `evobiped-master` and `evobiped-worker`.
//!
//! - [`runconfig`]: the experiment configuration (TOML, `--set` overrides, canonical form).
//! - [`rundir`]: the run folder (checkpoint, statistics, best controller, timings).
//! - [`evolve`]: prepare a run and drive it generation by generation.
//! - [`dist`]: the MPI master/worker layer and its wire format.

pub mod bench;
pub mod dist;
pub mod evolve;
pub mod fsutil;
pub mod runconfig;
pub mod rundir;

/// Logging for all three binaries: stderr, `EVOBIPED_LOG` or `-v`; evolution progress lines
/// (info level, shown when no progress bar is drawn) are on by default; no colour codes when
/// stderr is not a terminal (log files, pipes).
pub fn init_tracing(verbose: u8) {
    let default = match verbose {
        0 => "warn,evobiped::evolve=info",
        1 => "info",
        _ => "debug",
    };
    let filter = tracing_subscriber::EnvFilter::try_from_env("EVOBIPED_LOG")
        .unwrap_or_else(|_| tracing_subscriber::EnvFilter::new(default));
    tracing_subscriber::fmt()
        .with_env_filter(filter)
        .with_writer(std::io::stderr)
        .with_ansi(std::io::IsTerminal::is_terminal(&std::io::stderr()))
        .init();
}

/// Print an error chain (`error: ...` then `  caused by: ...` lines) and turn the result into
/// an exit code: every binary reports bad input this way, never by panicking.
pub fn exit(result: anyhow::Result<()>) -> std::process::ExitCode {
    match result {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(err) => {
            eprintln!("error: {err}");
            for cause in err.chain().skip(1) {
                eprintln!("  caused by: {cause}");
            }
            std::process::ExitCode::FAILURE
        }
    }
}
