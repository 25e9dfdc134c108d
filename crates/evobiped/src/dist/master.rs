//! Rank 0 of an MPI run: prepares the run exactly as `evobiped evolve` does, checks every
//! worker, and evaluates each generation by handing groups out dynamically.
//!
//! Order of work: longest-expected first by total node count
//! ([`crate::evolve::dispatch_order`], carried by the batch's [`BatchWalks`] record). The order
//! changes only how long a generation takes, never its results.

use crate::dist::wire::{encode, Hello, Job, Kind, Message, Outcome, Ready};
use crate::evolve::{drive, prepare, BatchWalks, EvolveArgs, RunEvaluator};
use anyhow::{anyhow, bail, Result};
use gp_core::{Batch, EvalError, Evaluation, Evaluator};
use mpi::topology::SimpleCommunicator;
use mpi::traits::*;
use std::cell::OnceCell;
use std::time::{Duration, Instant};

/// Receive the next message from any rank, polling gently (see [`crate::dist::Backoff`]).
/// Returns the bytes and the source.
pub fn receive_any(world: &SimpleCommunicator) -> (Vec<u8>, i32) {
    let mut backoff = crate::dist::Backoff::new();
    loop {
        if let Some((msg, status)) = world.any_process().immediate_matched_probe() {
            return (receive_matched(msg, &status), status.source_rank());
        }
        backoff.wait();
    }
}

/// Receive a probed message of bytes into a vector of its size.
pub fn receive_matched(
    msg: mpi::point_to_point::Message,
    status: &mpi::point_to_point::Status,
) -> Vec<u8> {
    let len = status.count(u8::equivalent_datatype()).max(0) as usize;
    let mut bytes = vec![0u8; len];
    msg.matched_receive_into(&mut bytes[..]);
    bytes
}

/// Send `bytes` to every worker (ranks 1..size).
fn send_all(world: &SimpleCommunicator, bytes: &[u8]) {
    for r in 1..world.size() {
        world.process_at_rank(r).send(bytes);
    }
}

/// Broadcast a message from rank 0: its length, then its bytes.
fn broadcast(world: &SimpleCommunicator, bytes: &[u8]) {
    let root = world.process_at_rank(0);
    let mut len = bytes.len() as u64;
    root.broadcast_into(&mut len);
    let mut buf = bytes.to_vec();
    root.broadcast_into(&mut buf[..]);
}

/// Evaluates batches on the worker ranks.
pub struct MpiEvaluator<'a> {
    world: &'a SimpleCommunicator,
    workers: usize,
    depth: usize,
    /// Master CPU time per batch: encoding jobs, decoding outcomes, bookkeeping.
    busy: Duration,
    /// Time spent posting the non-blocking job sends (part of `busy`).
    sending: Duration,
    worker_seconds: f64,
    jobs: u64,
    /// The clock `walks.jsonl` times are measured on.
    origin: Instant,
    /// Batches evaluated since the last [`RunEvaluator::take_walks`].
    walks: Vec<BatchWalks>,
}

impl<'a> MpiEvaluator<'a> {
    /// Evaluate on ranks 1..size with `depth` jobs in flight per worker.
    pub fn new(world: &'a SimpleCommunicator, depth: usize) -> MpiEvaluator<'a> {
        MpiEvaluator {
            world,
            workers: world.size() as usize - 1,
            depth: depth.max(1),
            busy: Duration::ZERO,
            sending: Duration::ZERO,
            worker_seconds: 0.0,
            jobs: 0,
            origin: Instant::now(),
            walks: Vec::new(),
        }
    }
}

/// A protocol violation in the middle of a generation (a bug or a foreign process): jobs are in
/// flight, so the only safe way out is to end the whole job; the last checkpoint is on disk.
fn protocol_failure(world: &SimpleCommunicator, problem: String) -> ! {
    eprintln!("error: MPI protocol: {problem}");
    world.abort(3)
}

impl Evaluator for MpiEvaluator<'_> {
    fn evaluate(&mut self, batch: &Batch<'_>) -> Result<Vec<Evaluation>, EvalError> {
        let n = batch.groups.len();
        let start = Instant::now();
        let mut waiting = Duration::ZERO;
        let mut record = BatchWalks::for_batch(batch, self.origin.elapsed().as_secs_f64());
        let order: Vec<usize> = record.order.iter().map(|&i| i as usize).collect();
        let encode_job = |&slot: &usize| {
            let job = Job {
                generation: batch.generation,
                index: batch.indices[slot] as u64,
                group: batch.groups[slot].clone(),
                horizon: batch.horizon,
                case: batch.case(slot),
            };
            encode(Kind::Job, slot as u64, &job)
        };
        // Jobs are encoded before they are sent so that sends can be non-blocking (the buffers
        // outlive the request scope below): the master never waits for a worker to take a job,
        // only for results. Only the first wave (`depth` per worker) is encoded before the
        // first send; the rest is encoded while the workers walk, off the critical path, into
        // a cell that outlives the scope.
        let wave = (self.depth * self.workers).min(n);
        let first: Vec<Vec<u8>> = order[..wave].iter().map(encode_job).collect();
        let rest: OnceCell<Vec<Vec<u8>>> = OnceCell::new();
        let world = self.world;
        let mut results: Vec<Option<Evaluation>> = vec![None; n];
        let mut worker_seconds = 0.0;
        let origin = self.origin;
        let sending = mpi::request::scope(|scope| {
            let mut requests = Vec::with_capacity(n);
            let mut sending = Duration::ZERO;
            let mut next = 0;
            let mut send = |rank: i32, next: &mut usize| {
                let t = Instant::now();
                let bytes = match first.get(*next) {
                    Some(b) => b,
                    None => &rest.get().expect("encoded after the first wave")[*next - wave],
                };
                requests.push(
                    world
                        .process_at_rank(rank)
                        .immediate_send(scope, &bytes[..]),
                );
                sending += t.elapsed();
                *next += 1;
            };
            let mut pending = 0;
            // Jobs sent to each worker (by rank) and not answered yet.
            let mut outstanding = vec![0usize; self.workers + 1];
            record.dispatch = origin.elapsed().as_secs_f64();
            for _ in 0..self.depth {
                for (w, queued) in outstanding.iter_mut().enumerate().skip(1) {
                    if next < n {
                        send(w as i32, &mut next);
                        *queued += 1;
                        pending += 1;
                    }
                }
            }
            let _ = rest.set(order[wave..].iter().map(encode_job).collect());
            while pending > 0 {
                let t = Instant::now();
                let (source, slot, outcome) = receive_outcome(world, batch.generation, &results);
                waiting += t.elapsed();
                if let Some(f) = &outcome.failure {
                    tracing::warn!(
                        "generation {} group {}: simulation panicked on rank {source} ({f}); scored as failed",
                        batch.generation,
                        batch.indices[slot]
                    );
                }
                worker_seconds += outcome.seconds;
                record.micros[slot] = (outcome.seconds * 1e6).round() as u64;
                record.worker[slot] = source as u32;
                results[slot] = Some(outcome.evaluation);
                pending -= 1;
                let w = source as usize;
                outstanding[w] = outstanding[w].saturating_sub(1);
                // The tail of a batch: once fewer jobs are left than there are workers, a job
                // goes only to a worker with nothing queued, so no job waits behind a long walk
                // while another worker idles (a round trip per job is far shorter than a walk).
                if next < n && (n - next >= self.workers || outstanding[w] == 0) {
                    send(source, &mut next);
                    outstanding[w] += 1;
                    pending += 1;
                }
            }
            record.end = origin.elapsed().as_secs_f64();
            // Every job was answered, so every send has completed; this only frees them.
            for r in requests {
                r.wait();
            }
            sending
        });
        self.sending += sending;
        self.worker_seconds += worker_seconds;
        self.busy += start.elapsed().saturating_sub(waiting);
        self.jobs += n as u64;
        self.walks.push(record);
        Ok(results
            .into_iter()
            .map(|r| r.expect("every job answered"))
            .collect())
    }
}

/// The next worker's answer: its rank, the job's slot and the outcome. Anything but the
/// outcome of a pending job (`results[slot]` still empty) of `generation` is a protocol
/// failure, which aborts the run.
fn receive_outcome(
    world: &SimpleCommunicator,
    generation: u64,
    results: &[Option<Evaluation>],
) -> (i32, usize, Outcome) {
    let (bytes, source) = receive_any(world);
    let msg = Message::parse(&bytes)
        .and_then(|m| m.expect(Kind::Outcome))
        .unwrap_or_else(|e| protocol_failure(world, format!("from rank {source}: {e}")));
    let slot = msg.job as usize;
    let outcome: Outcome = msg
        .payload()
        .unwrap_or_else(|e| protocol_failure(world, format!("from rank {source}: {e}")));
    if results.get(slot).is_none_or(Option::is_some) || outcome.generation != generation {
        protocol_failure(
            world,
            format!(
                "rank {source} answered job {slot} of generation {} (expected a pending job of generation {generation})",
                outcome.generation
            ),
        );
    }
    (source, slot, outcome)
}

impl RunEvaluator for MpiEvaluator<'_> {
    fn mode(&self) -> &'static str {
        "mpi"
    }
    fn parallelism(&self) -> usize {
        self.workers
    }
    fn take_timing(&mut self) -> serde_json::Map<String, serde_json::Value> {
        let mut m = serde_json::Map::new();
        let busy = std::mem::take(&mut self.busy).as_secs_f64();
        let jobs = std::mem::take(&mut self.jobs);
        m.insert("master_busy_seconds".into(), busy.into());
        m.insert(
            "master_send_seconds".into(),
            std::mem::take(&mut self.sending).as_secs_f64().into(),
        );
        m.insert(
            "master_us_per_eval".into(),
            (if jobs > 0 {
                busy * 1e6 / jobs as f64
            } else {
                0.0
            })
            .into(),
        );
        m.insert(
            "worker_eval_seconds".into(),
            std::mem::take(&mut self.worker_seconds).into(),
        );
        m
    }
    fn take_walks(&mut self) -> Vec<BatchWalks> {
        std::mem::take(&mut self.walks)
    }
}

/// Check the workers' answers to the hello; the error names every rank that disagrees.
fn gather_ready(world: &SimpleCommunicator, hash: u64) -> Result<()> {
    let mut problems = Vec::new();
    for _ in 1..world.size() {
        let (bytes, source) = receive_any(world);
        let ready: Result<Ready, _> = Message::parse(&bytes)
            .and_then(|m| m.expect(Kind::Ready))
            .and_then(|m| m.payload());
        match ready {
            Err(e) => problems.push(format!("rank {source}: {e}")),
            Ok(r) if r.build_version != env!("CARGO_PKG_VERSION") => problems.push(format!(
                "rank {source}: worker build {} but master build {}",
                r.build_version,
                env!("CARGO_PKG_VERSION")
            )),
            Ok(Ready {
                error: Some(e), ..
            }) => problems.push(format!("rank {source}: {e}")),
            Ok(r) if r.config_hash != hash => problems.push(format!(
                "rank {source}: configuration hash {:016x}, master {hash:016x} (the worker resolves the configuration differently: another build?)",
                r.config_hash
            )),
            Ok(_) => {}
        }
    }
    if problems.is_empty() {
        Ok(())
    } else {
        bail!("workers refused the run:\n  {}", problems.join("\n  "))
    }
}

/// `evobiped-master` on rank 0 (other ranks must call [`crate::dist::worker::run`]).
pub fn run(world: &SimpleCommunicator, args: &EvolveArgs) -> Result<()> {
    if world.size() < 2 {
        bail!("evobiped-master needs at least 2 MPI ranks (rank 0 breeds, the others evaluate); use `evobiped evolve` on one machine without MPI");
    }
    let mut session = match prepare(args) {
        Ok(s) => s,
        Err(e) => {
            // Release the workers waiting for the hello before reporting.
            broadcast(world, &encode(Kind::Stop, 0, &()));
            return Err(e);
        }
    };
    let hello = Hello {
        build_version: env!("CARGO_PKG_VERSION").to_string(),
        config_toml: session.config.to_toml(),
        fixed_ctl: session.fixed_ctl.clone(),
        config_hash: crate::evolve::run_hash(&session.config, session.fixed_ctl.as_deref()),
    };
    broadcast(world, &encode(Kind::Hello, 0, &hello));
    if let Err(e) = gather_ready(world, hello.config_hash) {
        send_all(world, &encode(Kind::Stop, 0, &()));
        return Err(e);
    }
    tracing::info!(
        "master: {} workers, {} jobs in flight each",
        world.size() - 1,
        session.config.run.jobs_per_worker
    );
    let mut evaluator = MpiEvaluator::new(world, session.config.run.jobs_per_worker);
    match drive(&mut session, &mut evaluator) {
        Ok(t) => {
            send_all(world, &encode(Kind::Stop, 0, &()));
            println!("{}", crate::evolve::finish(&session, t)?);
            Ok(())
        }
        Err(e) => {
            // Jobs may still be in flight; a clean shutdown could hang, so end the whole job.
            // The checkpoint of the last finished generation is on disk.
            eprintln!("error: {e:#}");
            world.abort(1)
        }
    }
}

/// Initialise MPI for the master and worker binaries (the worker's evaluation thread never
/// calls MPI, so `Funneled` suffices).
pub fn init() -> Result<mpi::environment::Universe> {
    let (universe, _) = mpi::initialize_with_threading(mpi::Threading::Funneled)
        .ok_or_else(|| anyhow!("MPI could not be initialised (already initialised?)"))?;
    Ok(universe)
}
