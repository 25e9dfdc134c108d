//! Evolution end to end: configuration, run folder, engine, evaluation, progress.
//!
//! ```text
//! prepare:  config (file, embedded quick.toml, or the run folder's on --resume)
//!           -> walking problem -> engine (fresh, with frozen networks, or from the checkpoint)
//! drive:    init / step one generation -> snapshot to the writer thread (checkpoint,
//!           stats.jsonl, best.ctl, unaided.ctl with a fading aid, timings.jsonl, walks.jsonl,
//!           written while the next generation runs) -> progress (bar on a terminal,
//!           tracing lines otherwise)
//!           -> until termination; the writer is joined before drive returns
//! ```
//!
//! The same [`prepare`] and [`drive`] serve `evobiped evolve` (a [`LocalEvaluator`] on a
//! thread pool) and the MPI master (`crate::dist::master`), so the two modes differ only in
//! who evaluates. Evaluation is a pure function of the group and the configuration, and the
//! engine derives all randomness from (seed, generation, index): a run's `stats.jsonl` and
//! `best.ctl` are the same bit for bit whatever the thread or rank count, and a resumed run
//! equals one that never stopped.

use crate::runconfig::{network_position, RunConfig, BUILTIN_DIR, QUICK_TOML, REFERENCE_CTL};
use crate::rundir::{Depends, RunDir};
use anyhow::{anyhow, bail, Context, Result};
use biped_sim::walk::score;
use controller::problem::WalkProblem;
use gp_core::{Batch, EvalError, Evaluation, Evaluator, Group, Termination};
use gp_core::{Engine, GenerationStats};
use std::io::IsTerminal;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::Instant;

mod evaluator;
mod output;
mod resume;
mod setup;
pub mod writer;

pub use evaluator::{
    dispatch_order, failed_evaluation, guarded, guarded_evaluate, walks_lines, BatchWalks,
    LocalEvaluator, RunEvaluator,
};
use output::Progress;
pub use output::{best_ctl, finish, milestones, summary, unaided_ctl};
pub use setup::{build_problem, parse_fixed, population_bytes, run_hash};
use setup::{default_out, fresh_engine, read_fixed_text};

/// Options of `evobiped evolve` and `evobiped-master` (the same in both).
#[derive(clap::Args, Debug, Clone, Default)]
pub struct EvolveArgs {
    /// Experiment configuration (TOML); default: the built-in configs/quick.toml.
    #[arg(long, value_name = "FILE", conflicts_with = "resume")]
    pub config: Option<PathBuf>,
    /// Run seed (overrides `run.seed`).
    #[arg(long, conflicts_with = "resume")]
    pub seed: Option<u64>,
    /// Run folder to create; default runs/<config name>-seed<seed>.
    #[arg(long, value_name = "DIR", conflicts_with = "resume")]
    pub out: Option<PathBuf>,
    /// Continue the run in DIR from its last checkpoint (its own configuration is used).
    #[arg(long, value_name = "DIR")]
    pub resume: Option<PathBuf>,
    /// With --resume: the run's new walk budget (`gp.max_evaluations`), e.g. to continue a
    /// finished run; above the walks it has spent. Recorded in its run.json; the run equals
    /// one started with this budget.
    #[arg(long, value_name = "WALKS", requires = "resume", value_parser = clap::value_parser!(u64).range(1..))]
    pub max_evaluations: Option<u64>,
    /// With --resume: the run's new generation limit (`gp.generations`), above the
    /// generations it has made. Recorded in its run.json; the run equals one started with it.
    #[arg(long, value_name = "N", requires = "resume")]
    pub generations: Option<u64>,
    /// Evaluation threads in local mode (1 to 1024); default: all cores. Does not change
    /// results.
    #[arg(long, value_parser = clap::value_parser!(u64).range(1..=MAX_THREADS))]
    pub threads: Option<u64>,
    /// Override a configuration key, e.g. `--set gp.population_size=50` (repeatable).
    #[arg(long = "set", value_name = "KEY=VALUE", conflicts_with = "resume")]
    pub set: Vec<String>,
}

/// Most evaluation threads `--threads` accepts (`evolve`, `tune`).
pub const MAX_THREADS: u64 = 1024;

/// A prepared run: everything [`drive`] needs.
pub struct Session {
    /// The resolved configuration.
    pub config: RunConfig,
    /// The run folder.
    pub dir: RunDir,
    /// The engine (fresh or restored).
    pub engine: Engine,
    /// The walking problem, shared by the evaluation threads.
    pub problem: Arc<WalkProblem>,
    /// True when continuing from a checkpoint.
    pub resumed: bool,
    /// Text of the controller file the fixed networks and walker parameters come from
    /// (`problem.fixed_from`; on resume the run folder's copy `fixed.ctl`).
    pub fixed_ctl: Option<String>,
    /// That controller, parsed once when the run is prepared ([`parse_fixed`]).
    pub fixed: Option<controller::Controller>,
    /// The run's tag ([`Depends::tag`]), stored in every checkpoint it writes.
    pub run_tag: u64,
    /// Stop limits a `--resume` changed, recorded in `run.json` when the run goes on
    /// ([`drive`]), so a run that fails to start (an MPI worker refusing it) keeps its marker.
    pub new_limits: Option<crate::rundir::StopLimits>,
}

/// The bars of a restart rule, for the log: `the horizon stayed below 8 s or the best
/// forward_steps below 4`.
fn restart_bar(r: &gp_core::Restart) -> String {
    let mut bars = Vec::new();
    if let Some(h) = r.horizon {
        bars.push(format!("the horizon stayed below {h} s"));
    }
    if let Some(s) = &r.score {
        bars.push(format!("the best {} stayed below {}", s.name, s.min));
    }
    bars.join(" or ")
}

/// Name of the copy of `problem.fixed_from` kept in the run folder.
pub const FIXED_CTL: &str = "fixed.ctl";

/// Resolve the configuration, open or create the run folder and build the engine. Nothing is
/// written on an error.
pub fn prepare(args: &EvolveArgs) -> Result<Session> {
    // clap waives `requires = "resume"` when a flag that conflicts with --resume is given.
    if args.resume.is_none() && (args.generations.is_some() || args.max_evaluations.is_some()) {
        bail!("--generations and --max-evaluations change the limits of a run continued with --resume DIR; for a new run use --set gp.generations=N or --set gp.max_evaluations=N");
    }
    match &args.resume {
        Some(dir) => resume::resume(
            dir,
            crate::rundir::StopLimits {
                generations: args.generations,
                max_evaluations: args.max_evaluations,
            },
        ),
        None => start(args),
    }
}

/// A new run: the configuration from `--config` (or the built-in one) with `--seed` and
/// `--set`, a fresh engine, and the run folder created with its start files.
fn start(args: &EvolveArgs) -> Result<Session> {
    let mut sets = args.set.clone();
    if let Some(seed) = args.seed {
        sets.push(format!("run.seed={seed}"));
    }
    let config = match &args.config {
        Some(path) => RunConfig::load(path, &sets)?,
        None => RunConfig::parse(
            QUICK_TOML,
            "built-in configs/quick.toml",
            &sets,
            Path::new(BUILTIN_DIR),
        )?,
    };
    let fixed_ctl = read_fixed_text(&config, args.config.is_none())?;
    let fixed = parse_fixed(&config, fixed_ctl.as_deref())?;
    let problem = build_problem(&config, fixed.as_ref())?;
    let engine = fresh_engine(&config, fixed.as_ref(), &problem)?;
    let out = args
        .out
        .clone()
        .unwrap_or_else(|| default_out(args, config.run.seed));
    let config_toml = config.to_toml();
    let depends = Depends::of(&config_toml, fixed_ctl.as_deref(), problem.walker());
    let dir = RunDir::create(&out)?;
    let started = (|| -> Result<()> {
        if let Some(text) = &fixed_ctl {
            // The run's own copy: a resumed run must not depend on the original file staying
            // put.
            crate::fsutil::write_atomic(&dir.path.join(FIXED_CTL), text.as_bytes())?;
        }
        dir.write_start(
            &config_toml,
            run_hash(&config, fixed_ctl.as_deref()),
            &depends,
        )
    })();
    if let Err(e) = started {
        dir.remove_unstarted();
        return Err(e);
    }
    Ok(Session {
        config,
        dir,
        engine,
        problem: Arc::new(problem),
        resumed: false,
        fixed_ctl,
        fixed,
        run_tag: depends.tag(),
        new_limits: None,
    })
}

/// The growing horizon's rule (`[problem.horizon]`): after a generation whose best walk did not
/// fall (it reached the horizon or the step target) and moved at `min_speed` or faster, the
/// next generations walk `step` seconds longer, up to `walk.seconds`. A function of the engine state only, so a resumed run grows
/// it exactly as an uninterrupted one.
pub fn next_horizon(config: &RunConfig, engine: &Engine) -> Option<f64> {
    let h = config.problem.horizon.as_ref()?;
    let current = engine.state().horizon?;
    let stats = engine.last_stats()?;
    let score = |k: &str| stats.best_scores.get(k).copied().unwrap_or(1.0);
    let reached = stats.best_fitness.is_finite()
        && score("fell") == 0.0
        && score("diverged") == 0.0
        && stats.best_scores.get("speed").copied().unwrap_or(0.0) >= h.min_speed;
    Some(if reached {
        (current + h.step).min(config.walk.seconds)
    } else {
        current
    })
}

/// Run generations until a termination criterion holds, saving after each one (on the
/// [`writer`] thread, joined before this returns, on success and on error). A new run that
/// fails before its first checkpoint leaves no run folder behind.
pub fn drive(session: &mut Session, evaluator: &mut dyn RunEvaluator) -> Result<Termination> {
    let result = writer::Writer::start(session.dir.clone()).and_then(|mut writer| {
        let result = drive_generations(session, evaluator, &mut writer);
        // Every queued generation is written before anything else happens; a run that
        // failed reports its own error first.
        let written = writer.finish();
        let t = result?;
        written.map(|()| t)
    });
    if result.is_err() && !session.resumed && !session.dir.checkpoint_path().exists() {
        session.dir.remove_unstarted();
    }
    result
}

fn drive_generations(
    session: &mut Session,
    evaluator: &mut dyn RunEvaluator,
    writer: &mut writer::Writer,
) -> Result<Termination> {
    if let Some(limits) = session.new_limits.take() {
        session.dir.write_stop_limits(&limits)?;
    }
    let progress = Progress::new(
        session.config.gp.generations,
        session.engine.state().generation,
    );
    if session.engine.is_initialised() {
        rewrite_after_resume(session)?;
    }
    let mut writer_wait = 0.0;
    loop {
        if session.engine.is_initialised() {
            if let Some(t) = session.engine.termination() {
                progress.finish();
                return Ok(t);
            }
        }
        let t0 = Instant::now();
        let before = session.engine.state().evaluations_done;
        let (restarts, restart) = session.engine.restarts();
        if restart {
            tracing::info!(
                "generation {}: restart {} after {before} walks ({}): a new random population",
                session.engine.state().generation + 1,
                restarts + 1,
                session
                    .config
                    .gp
                    .restart
                    .as_ref()
                    .map_or(String::new(), restart_bar),
            );
        }
        if session.engine.is_initialised() {
            session.engine.step(evaluator)
        } else {
            session.engine.init(evaluator)
        }
        .map_err(|e| anyhow!("generation failed: {e}"))?;
        let next = next_horizon(&session.config, &session.engine);
        if next.is_some() {
            session.engine.set_horizon(next);
        }
        let seconds = t0.elapsed().as_secs_f64();
        let t1 = Instant::now();
        let mut ck = session.engine.checkpoint();
        ck.run_tag = session.run_tag;
        let best = best_ctl(session);
        let unaided = unaided_ctl(session);
        let snapshot_seconds = t1.elapsed().as_secs_f64();
        let evaluated = session.engine.state().evaluations_done - before;
        let mut line = timing_line(session, evaluator, evaluated, seconds);
        line.insert("snapshot_seconds".into(), snapshot_seconds.into());
        line.insert("writer_wait_seconds".into(), writer_wait.into());
        line.extend(evaluator.take_timing());
        let walks = walks_lines(&evaluator.take_walks());
        let t2 = Instant::now();
        writer.submit(writer::Save {
            checkpoint: ck,
            best_ctl: best,
            unaided_ctl: unaided,
            timing: line,
            walks,
        })?;
        // The writer adds `save_seconds` (its own, off the critical path). The time this
        // hand-off waited for a lagging writer goes into the next generation's line, as the
        // writer owns this one now.
        writer_wait = t2.elapsed().as_secs_f64();
        progress.update(session);
    }
}

/// Resumed: rewrite stats.jsonl, best.ctl (and unaided.ctl) from the checkpoint (a kill may
/// have fallen between the checkpoint and them), leaving the checkpoint itself alone.
fn rewrite_after_resume(session: &Session) -> Result<()> {
    let ck = session.engine.checkpoint();
    let stats: String = ck
        .state
        .history
        .iter()
        .map(|s| crate::rundir::stats_line(s) + "\n")
        .collect();
    crate::fsutil::write_atomic(&session.dir.path.join("stats.jsonl"), stats.as_bytes())?;
    crate::fsutil::write_atomic(
        &session.dir.path.join("best.ctl"),
        best_ctl(session).as_bytes(),
    )?;
    if let Some(text) = unaided_ctl(session) {
        crate::fsutil::write_atomic(&session.dir.path.join("unaided.ctl"), text.as_bytes())?;
    }
    tracing::info!(
        "resuming {} after generation {}",
        session.dir.path.display(),
        session.engine.state().generation
    );
    Ok(())
}

/// The start of a generation's `timings.jsonl` line: generation, mode, walks and their rate.
fn timing_line(
    session: &Session,
    evaluator: &dyn RunEvaluator,
    evaluated: u64,
    seconds: f64,
) -> serde_json::Map<String, serde_json::Value> {
    let mut line = serde_json::Map::new();
    line.insert(
        "generation".into(),
        session.engine.state().generation.into(),
    );
    line.insert("mode".into(), evaluator.mode().into());
    line.insert("parallelism".into(), evaluator.parallelism().into());
    line.insert("evaluated".into(), evaluated.into());
    line.insert("seconds".into(), seconds.into());
    line.insert(
        "evals_per_second".into(),
        (evaluated as f64 / seconds.max(1e-9)).into(),
    );
    line
}

/// `evobiped evolve`: local mode on a thread pool.
pub fn run_local(args: &EvolveArgs) -> Result<()> {
    let mut session = prepare(args)?;
    let mut evaluator = LocalEvaluator::new(
        Arc::clone(&session.problem),
        args.threads.map(|t| t as usize),
    )?;
    let t = drive(&mut session, &mut evaluator)?;
    println!("{}", finish(&session, t)?);
    Ok(())
}
