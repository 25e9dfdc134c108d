//! A worker rank: receives the master's configuration, builds the walking problem from it,
//! then evaluates jobs until told to stop.
//!
//! Two threads: the main thread is the only one that calls MPI (it polls for jobs and sends
//! finished outcomes back), an evaluation thread runs the simulations one after another. So a
//! job the master sends while a simulation is running is received at once, and the next one
//! is ready the moment the current one finishes. A panicking simulation becomes a failed
//! evaluation (`crate::evolve::guarded_evaluate`); the worker goes on.

use crate::dist::wire::{encode, Hello, Job, Kind, Message, Outcome, Ready};
use crate::evolve::{build_problem, guarded_evaluate, run_hash};
use crate::runconfig::RunConfig;
use anyhow::{bail, Context, Result};
use mpi::topology::SimpleCommunicator;
use mpi::traits::*;
use std::path::Path;
use std::sync::mpsc;
use std::sync::Arc;
use std::time::Instant;

/// Serve the master until it sends `Stop`.
pub fn run(world: &SimpleCommunicator) -> Result<()> {
    let rank = world.rank();
    if rank == 0 {
        bail!("evobiped-worker must not be rank 0: start evobiped-master first (mpirun -np 1 evobiped-master ... : -np N evobiped-worker)");
    }
    let root = world.process_at_rank(0);
    let mut len = 0u64;
    root.broadcast_into(&mut len);
    let mut buf = vec![0u8; len as usize];
    root.broadcast_into(&mut buf[..]);

    let problem = match Message::parse(&buf) {
        Ok(m) if m.kind == Kind::Stop => return Ok(()),
        Ok(m) => setup(&m),
        Err(e) => Err(anyhow::Error::new(e)),
    };
    let (problem, ready) = match problem {
        Ok((p, hash)) => (
            Some(p),
            Ready {
                build_version: env!("CARGO_PKG_VERSION").to_string(),
                config_hash: hash,
                error: None,
            },
        ),
        Err(e) => (
            None,
            Ready {
                build_version: env!("CARGO_PKG_VERSION").to_string(),
                config_hash: 0,
                error: Some(format!("{e:#}")),
            },
        ),
    };
    root.send(&encode(Kind::Ready, 0, &ready)[..]);

    let (job_tx, job_rx) = mpsc::channel::<(u64, Job)>();
    let (out_tx, out_rx) = mpsc::channel::<Vec<u8>>();
    let evaluator = problem.map(|problem| {
        let problem = Arc::new(problem);
        std::thread::Builder::new()
            .name(format!("eval-rank{rank}"))
            .spawn(move || {
                for (id, job) in job_rx {
                    let t = Instant::now();
                    let (evaluation, failure) =
                        guarded_evaluate(&problem, &job.group, job.horizon, job.case);
                    if let Some(f) = &failure {
                        tracing::warn!(
                            "rank {rank}: generation {} group {}: simulation panicked ({f})",
                            job.generation,
                            job.index
                        );
                    }
                    let outcome = Outcome {
                        generation: job.generation,
                        evaluation,
                        failure,
                        seconds: t.elapsed().as_secs_f64(),
                    };
                    if out_tx.send(encode(Kind::Outcome, id, &outcome)).is_err() {
                        return;
                    }
                }
            })
            .context("cannot start the evaluation thread")
    });
    let evaluator = evaluator.transpose()?;

    let mut backoff = crate::dist::Backoff::new();
    loop {
        let mut idle = true;
        while let Ok(bytes) = out_rx.try_recv() {
            root.send(&bytes[..]);
            idle = false;
        }
        if let Some((msg, status)) = root.immediate_matched_probe() {
            idle = false;
            let bytes = crate::dist::master::receive_matched(msg, &status);
            let m = Message::parse(&bytes).with_context(|| format!("rank {rank}: from master"))?;
            match m.kind {
                Kind::Stop => break,
                Kind::Job if evaluator.is_some() => {
                    let job: Job = m
                        .payload()
                        .with_context(|| format!("rank {rank}: job from master"))?;
                    // The evaluation thread only ends when this sender is dropped.
                    let _ = job_tx.send((m.job, job));
                }
                other => bail!("rank {rank}: unexpected {other:?} message from the master"),
            }
        }
        if idle {
            backoff.wait();
        } else {
            backoff.reset();
        }
    }
    drop(job_tx);
    if let Some(h) = evaluator {
        let _ = h.join();
    }
    Ok(())
}

/// Build the problem from the master's hello; returns it and the hash of the configuration as
/// this build resolves it.
fn setup(m: &Message<'_>) -> Result<(controller::problem::WalkProblem, u64)> {
    if m.kind != Kind::Hello {
        bail!("expected the master's hello, got {:?}", m.kind);
    }
    let hello: Hello = m.payload()?;
    if hello.build_version != env!("CARGO_PKG_VERSION") {
        bail!(
            "worker build {} but master build {}",
            env!("CARGO_PKG_VERSION"),
            hello.build_version
        );
    }
    let cfg = RunConfig::parse(
        &hello.config_toml,
        "the master's configuration",
        &[],
        Path::new("."),
    )?;
    let fixed = crate::evolve::parse_fixed(&cfg, hello.fixed_ctl.as_deref())?;
    let problem = build_problem(&cfg, fixed.as_ref())?;
    Ok((problem, run_hash(&cfg, hello.fixed_ctl.as_deref())))
}
