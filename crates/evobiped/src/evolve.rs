//! Evolution end to end: configuration, run folder, engine, evaluation, progress.
//!
//! ```text
//! prepare:  config (file, embedded quick.toml, or the run folder's on --resume)
//!           -> walking problem -> engine (fresh, with frozen networks, or from the checkpoint)
//! drive:    init / step one generation -> checkpoint, stats.jsonl, best.ctl, timings.jsonl
//!           -> progress (bar on a terminal, tracing lines otherwise) -> until termination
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
}

/// Name of the copy of `problem.fixed_from` kept in the run folder.
pub const FIXED_CTL: &str = "fixed.ctl";

/// Hash of everything a worker needs to agree on: the canonical configuration (with the build
/// version) and the fixed controller's text.
pub fn run_hash(cfg: &RunConfig, fixed_ctl: Option<&str>) -> u64 {
    let text = format!(
        "{:016x}\n{}",
        cfg.hash(),
        fixed_ctl.unwrap_or("(no fixed controller)")
    );
    gp_core::checkpoint::fnv1a64(text.as_bytes())
}

/// Read the controller file `problem.fixed_from` names, if any; the built-in configuration's
/// `reference.ctl` is the copy built into the binary.
fn read_fixed_text(cfg: &RunConfig, builtin: bool) -> Result<Option<String>> {
    let Some(path) = &cfg.problem.fixed_from else {
        return Ok(None);
    };
    if builtin && path == &Path::new(BUILTIN_DIR).join("reference.ctl") {
        return Ok(Some(REFERENCE_CTL.to_string()));
    }
    std::fs::read_to_string(path).map(Some).with_context(|| {
        format!(
            "`problem.fixed_from` = {}: cannot read the controller file",
            path.display()
        )
    })
}

/// Parse the fixed controller's text against the sensors of the run's walker, once per run
/// (or per MPI worker).
pub fn parse_fixed(cfg: &RunConfig, text: Option<&str>) -> Result<Option<controller::Controller>> {
    let Some(text) = text else {
        return Ok(None);
    };
    let walker = biped_sim::walk::Walker::builtin(cfg.problem.body);
    let origin = cfg
        .problem
        .fixed_from
        .as_ref()
        .map(|p| p.display().to_string())
        .unwrap_or_else(|| FIXED_CTL.to_string());
    controller::ctl::parse_ctl(
        text,
        &origin,
        walker.sensor_names(),
        walker.num_oscillators(),
    )
    .map(Some)
    .with_context(|| format!("`problem.fixed_from` = {origin}"))
}

/// Build the walking problem a configuration describes (also what an MPI worker does). With a
/// fixed controller, its parameter tail (`[neural]`, `[muscles]`, `[initial]`) configures the
/// walker, since the fixed networks were designed for those oscillators; its `[walk]` table is
/// ignored (the run's `[walk]` defines the experiment).
pub fn build_problem(
    cfg: &RunConfig,
    fixed: Option<&controller::Controller>,
) -> Result<WalkProblem> {
    let base = biped_sim::walk::Walker::builtin(cfg.problem.body);
    let over = controller::Overrides {
        walk: Some(cfg.walk.clone()),
        ..controller::Overrides::default()
    };
    let (walker, _) = controller::resolve(&base, fixed.and_then(|c| c.tail.as_ref()), &over)
        .with_context(|| "`problem.fixed_from`: its parameter tail".to_string())?;
    let [lo, hi] = cfg.problem.erc_range;
    let mut prims = if cfg.problem.trunk_terminals {
        WalkProblem::with_trunk_terminals(&walker, (lo, hi))
    } else {
        WalkProblem::paper_primitives(&walker, (lo, hi))
    };
    let constant = controller::problem::constant_sensors(&walker);
    for p in &mut prims {
        for (t, w) in p.terminals.iter().zip(p.terminal_weights.iter_mut()) {
            match *t {
                gp_core::Terminal::Erc => *w = cfg.problem.erc_weight,
                gp_core::Terminal::Var(v) => {
                    if cfg.problem.exclude_constant_sensors && constant[v as usize] {
                        *w = 0.0;
                    }
                }
            }
        }
    }
    let mut cases = Vec::with_capacity(cfg.problem.cases.len());
    for (i, c) in cfg.problem.cases.iter().enumerate() {
        let mut initial = walker.initial().clone();
        if let Some(v) = c.forward_speed {
            initial.forward_speed = v;
        }
        let w = walker
            .clone()
            .with_initial(initial)
            .map_err(|e| anyhow!("`problem.cases[{i}]`: {e}"))?;
        cases.push((w, c.walk(&cfg.walk)));
    }
    let problem = WalkProblem::new(walker, cfg.walk.clone(), prims)
        .and_then(|p| p.with_cases(cases))
        .map(|p| p.with_diverged_last(cfg.problem.diverged_last))
        .map_err(|e| anyhow!("cannot build the walking problem: {e}"))?;
    if cfg.problem.symmetric {
        return problem
            .with_symmetry()
            .map_err(|e| anyhow!("`problem.symmetric`: {e}"));
    }
    Ok(problem)
}

/// The evaluation of a group that could not be scored (its simulation panicked): NaN fitness,
/// which ranks below every other, and the score `failed = 1`.
pub fn failed_evaluation() -> Evaluation {
    Evaluation::new(f64::NAN).with_score(score::FAILED, 1.0)
}

/// Evaluate one group with the batch's horizon, turning a panic into [`failed_evaluation`]
/// and its message.
pub fn guarded_evaluate(
    problem: &WalkProblem,
    group: &Group,
    horizon: Option<f64>,
    case: u32,
) -> (Evaluation, Option<String>) {
    guarded(|| problem.evaluate_case(group, horizon, case))
}

/// Run an evaluation, turning a panic into [`failed_evaluation`] and the panic's message.
pub fn guarded(evaluate: impl FnOnce() -> Evaluation) -> (Evaluation, Option<String>) {
    match catch_unwind(AssertUnwindSafe(evaluate)) {
        Ok(e) => (e, None),
        Err(payload) => {
            let msg = payload
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| payload.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "non-string panic".to_string());
            (failed_evaluation(), Some(msg))
        }
    }
}

fn read_fixed(
    cfg: &RunConfig,
    fixed: Option<&controller::Controller>,
    problem: &WalkProblem,
) -> Result<Vec<(usize, gp_core::Tree)>> {
    let (Some(ctl), Some(names)) = (fixed, &cfg.problem.evolve) else {
        return Ok(Vec::new());
    };
    let prims = problem.primitive_sets();
    let k = prims.len();
    let mut evolved = vec![false; k];
    for n in names {
        let p = network_position(n, k).ok_or_else(|| {
            anyhow!(
                "invalid configuration: `problem.evolve`: `{n}` is not a network name (f0, f2, ... f{})",
                2 * (k - 1)
            )
        })?;
        evolved[p] = true;
    }
    // A fixed network is not evolved, so it is read against every function gp-core knows (as
    // any controller file is: `parse_fixed`), not against the evolved positions' function set;
    // parse errors keep the controller file's own lines and columns. Its variables are the
    // walker's sensors in order, which are the GP's variables (checked by `WalkProblem::new`),
    // so the tree is used as parsed.
    let mut out = Vec::new();
    for (pos, tree) in ctl.networks.iter().enumerate() {
        if !evolved[pos] {
            out.push((pos, tree.clone()));
        }
    }
    Ok(out)
}

fn default_out(args: &EvolveArgs, seed: u64) -> PathBuf {
    let name = args
        .config
        .as_deref()
        .and_then(Path::file_stem)
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "quick".to_string());
    PathBuf::from("runs").join(format!("{name}-seed{seed}"))
}

/// Resolve the configuration, open or create the run folder and build the engine. Nothing is
/// written on an error.
pub fn prepare(args: &EvolveArgs) -> Result<Session> {
    if let Some(dir) = &args.resume {
        let (rd, text, recorded, config_hash) = RunDir::open(dir)?;
        let origin = rd.path.join("config.toml").display().to_string();
        let config = RunConfig::parse(&text, &origin, &[], &rd.path)?;
        let resolves_same = config.to_toml() == text;
        if !resolves_same {
            tracing::warn!(
                "{origin}: this build resolves the configuration differently from the build that started the run (new or changed defaults); results may differ from an uninterrupted run"
            );
        }
        let fixed_ctl = match &config.problem.fixed_from {
            None => None,
            Some(_) => {
                let p = rd.path.join(FIXED_CTL);
                Some(std::fs::read_to_string(&p).with_context(|| {
                    format!(
                        "{}: cannot read the run's copy of the fixed controller",
                        p.display()
                    )
                })?)
            }
        };
        let fixed = parse_fixed(&config, fixed_ctl.as_deref())?;
        let problem = build_problem(&config, fixed.as_ref())?;
        let now = Depends::of(&text, fixed_ctl.as_deref(), problem.walker());
        for w in recorded.check_against(&now, &rd.path)? {
            tracing::warn!("{w}");
        }
        let expected_hash = format!("{:016x}", run_hash(&config, fixed_ctl.as_deref()));
        if resolves_same && config_hash != expected_hash {
            bail!(
                "{}: `config_hash` {config_hash} does not match the run's config.toml and fixed controller ({expected_hash}); refusing to resume",
                rd.path.join("run.json").display()
            );
        }
        let run_tag = recorded.tag();
        rd.clean_temporaries()?;
        let engine = match rd.load_checkpoint()? {
            Some(ck) => {
                let p = rd.checkpoint_path();
                if ck.run_tag != run_tag {
                    bail!(
                        "{}: the checkpoint belongs to another run (its run tag {:016x}, this run's {run_tag:016x}: written with another configuration, fixed controller or model, e.g. copied from another run folder); refusing to resume (the file is left as it is)",
                        p.display(),
                        ck.run_tag
                    );
                }
                if ck.config != config.gp {
                    bail!(
                        "{}: the checkpoint's [gp] settings differ from {origin}; refusing to resume",
                        p.display()
                    );
                }
                if ck.state.seed != config.run.seed {
                    bail!(
                        "{}: checkpoint seed {} but {origin} says {}; refusing to resume",
                        p.display(),
                        ck.state.seed,
                        config.run.seed
                    );
                }
                let gp_prims = problem.gp_primitive_sets();
                if ck.prims.len() != gp_prims.len()
                    || ck
                        .prims
                        .iter()
                        .zip(&gp_prims)
                        .any(|(a, b)| a.var_names != b.var_names || a.functions != b.functions)
                {
                    bail!(
                        "{}: the checkpoint's primitive sets (sensors, functions) differ from this build's walker; refusing to resume",
                        p.display()
                    );
                }
                if ck.state.cases != problem.num_cases() {
                    bail!(
                        "{}: the checkpoint has {} fitness cases, {origin} {}; refusing to resume",
                        p.display(),
                        ck.state.cases,
                        problem.num_cases()
                    );
                }
                Engine::from_checkpoint(ck)
                    .with_context(|| format!("{}: cannot restore the run", p.display()))?
            }
            None => {
                // No generation finished (killed during generation 0) is a fresh start; a run
                // that has statistics but no checkpoint lost it.
                for f in ["stats.jsonl", "best.ctl"] {
                    if rd.path.join(f).exists() {
                        bail!(
                            "{}: missing, but the run has finished generations ({f} exists); cannot resume. Start afresh with `evobiped evolve --config {origin} --out NEW_DIR`",
                            rd.checkpoint_path().display()
                        );
                    }
                }
                fresh_engine(&config, fixed.as_ref(), &problem)?
            }
        };
        return Ok(Session {
            config,
            dir: rd,
            engine,
            problem: Arc::new(problem),
            resumed: true,
            fixed_ctl,
            fixed,
            run_tag,
        });
    }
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
    })
}

/// A low estimate of the memory a population of `config` holds, bytes: two generations (the
/// current one and the one being bred) of groups of `positions` trees, each tree at least a
/// full binary tree of half the initial depth (24-byte nodes), plus each group's evaluation.
pub fn population_bytes(config: &RunConfig, positions: usize) -> f64 {
    let depth = (config.gp.init_depth_min + config.gp.init_depth_max) as f64 / 2.0;
    let nodes = 2f64.powf(depth.min(30.0) + 1.0) - 1.0;
    let tree = 24.0 + 24.0 * nodes;
    let group = positions as f64 * tree + 256.0;
    2.0 * config.gp.population_size as f64 * group
}

/// Memory this machine has available (Linux `MemAvailable`), bytes; `None` where unknown.
fn available_memory() -> Option<f64> {
    let text = std::fs::read_to_string("/proc/meminfo").ok()?;
    let line = text.lines().find(|l| l.starts_with("MemAvailable:"))?;
    let kb: f64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kb * 1024.0)
}

/// Refuse a population that cannot fit in memory, before anything is allocated or written
/// (an allocation failure aborts the process, leaving a run folder behind).
fn check_memory(config: &RunConfig, positions: usize) -> Result<()> {
    let need = population_bytes(config, positions);
    let gb = |b: f64| b / 1e9;
    if let Some(have) = available_memory() {
        if need > have {
            bail!(
                "invalid configuration: `gp.population_size` = {} needs at least {:.3} GB for the population ({positions} trees per group, two generations), more than the {:.3} GB this machine has available; use a smaller population or the MPI master on a larger machine",
                config.gp.population_size,
                gb(need),
                gb(have)
            );
        }
    }
    Ok(())
}

fn fresh_engine(
    config: &RunConfig,
    fixed_ctl: Option<&controller::Controller>,
    problem: &WalkProblem,
) -> Result<Engine> {
    let prims = problem.gp_primitive_sets();
    check_memory(config, prims.len())?;
    let fixed = read_fixed(config, fixed_ctl, problem)?;
    let mut engine = Engine::new(config.gp.clone(), prims, config.run.seed)
        .map_err(|e| anyhow!("cannot start the GP engine: {e}"))?;
    for (pos, tree) in fixed {
        engine
            .freeze(pos, tree)
            .map_err(|e| anyhow!("`problem.fixed_from`: {e}"))?;
    }
    engine
        .set_cases(problem.num_cases())
        .map_err(|e| anyhow!("`problem.cases`: {e}"))?;
    engine.set_horizon(
        config
            .problem
            .horizon
            .as_ref()
            .map(|h| h.start.min(config.walk.seconds)),
    );
    Ok(engine)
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

/// An evaluator that also reports wall-clock figures for `timings.jsonl`.
pub trait RunEvaluator: Evaluator {
    /// `local` or `mpi`.
    fn mode(&self) -> &'static str;
    /// Threads (local) or worker ranks (MPI).
    fn parallelism(&self) -> usize;
    /// Figures gathered since the last call (e.g. the master's busy time), as JSON fields.
    fn take_timing(&mut self) -> serde_json::Map<String, serde_json::Value>;
}

/// The per-job function of [`LocalEvaluator`].
type GuardedJob = Box<dyn Fn(&Batch<'_>, usize) -> Evaluation + Send + Sync>;

/// Local evaluation: gp-core's [`gp_core::RayonEvaluator`] on a pool of its own, each group
/// under [`guarded_evaluate`].
pub struct LocalEvaluator {
    inner: gp_core::RayonEvaluator<GuardedJob>,
    threads: usize,
}

impl LocalEvaluator {
    /// A pool of `threads` threads (default: all cores).
    pub fn new(problem: Arc<WalkProblem>, threads: Option<usize>) -> Result<LocalEvaluator> {
        let threads = threads.unwrap_or_else(|| {
            std::thread::available_parallelism()
                .map(|n| n.get())
                .unwrap_or(1)
        });
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .thread_name(|i| format!("eval-{i}"))
            .build()
            .context("cannot start the evaluation thread pool")?;
        let job: GuardedJob = Box::new(move |batch: &Batch<'_>, i: usize| {
            let (e, failure) =
                guarded_evaluate(&problem, batch.groups[i], batch.horizon, batch.case(i));
            if let Some(msg) = failure {
                tracing::warn!(
                    "generation {} group {}: simulation panicked ({msg}); scored as failed",
                    batch.generation,
                    batch.indices[i]
                );
            }
            e
        });
        Ok(LocalEvaluator {
            inner: gp_core::RayonEvaluator::per_job(job, Some(Arc::new(pool))),
            threads,
        })
    }
}

impl Evaluator for LocalEvaluator {
    fn evaluate(&mut self, batch: &Batch<'_>) -> Result<Vec<Evaluation>, EvalError> {
        self.inner.evaluate(batch)
    }
}

impl RunEvaluator for LocalEvaluator {
    fn mode(&self) -> &'static str {
        "local"
    }
    fn parallelism(&self) -> usize {
        self.threads
    }
    fn take_timing(&mut self) -> serde_json::Map<String, serde_json::Value> {
        serde_json::Map::new()
    }
}

/// The best group so far as controller file text (no wall-clock content).
pub fn best_ctl(session: &Session) -> String {
    let state = session.engine.state();
    let prims = &session.engine.primitive_sets()[0];
    let Some(best) = &state.best else {
        return String::new();
    };
    let ev = &best.evaluation;
    let shown = |k: &str| {
        ev.scores
            .get(k)
            .map(|v| format!("{v}"))
            .unwrap_or_else(|| "-".into())
    };
    let body = session.config.problem.body.name();
    let horizon = best_horizon(session);
    let mut header = vec![
        format!("body: {body}"),
        format!(
            "best of evobiped evolve: seed {}, generation {}, fitness {}, steps {}, distance {} m",
            state.seed,
            best.generation,
            ev.fitness,
            shown(score::STEPS),
            shown(score::DISTANCE)
        ),
        format!(
            "run hash {:016x}",
            run_hash(&session.config, session.fixed_ctl.as_deref())
        ),
    ];
    if let Some(h) = horizon {
        header.push(format!(
            "scored over the run's horizon then, {h} s ([walk] seconds below); `evobiped simulate --seconds {}` walks the full time",
            session.config.walk.seconds
        ));
    }
    if session.config.problem.symmetric {
        header.push(
            "symmetric run: the partner networks are the evolved ones mirrored (controller::mirror)"
                .to_string(),
        );
    }
    controller::ctl::write_ctl(
        &session.problem.networks(&best.group),
        prims,
        &header,
        Some(&best_tail(session, horizon)),
    )
}

/// The growing horizon the best group was scored over, when it was shorter than `walk.seconds`.
fn best_horizon(session: &Session) -> Option<f64> {
    let state = session.engine.state();
    let g = state.best.as_ref()?.generation as usize;
    let h = state.history.get(g)?.horizon?;
    (h < session.config.walk.seconds).then_some(h)
}

/// The parameter tail of `best.ctl`, so the file reproduces its walk without the run's
/// configuration: the fixed controller's tail (its `[neural]`, `[muscles]`, `[initial]`
/// tables, which configured the walker) with the run's `[walk]` in place of its own.
fn best_tail(session: &Session, horizon: Option<f64>) -> String {
    let mut walk_cfg = session.config.walk.clone();
    if let Some(h) = horizon {
        walk_cfg.seconds = h;
    }
    match session.fixed.as_ref().and_then(|c| c.tail.as_ref()) {
        Some(tail) => tail.with_walk(&walk_cfg),
        None => {
            controller::params::tail_toml(None, Some(&walk_cfg)).expect("walk settings serialize")
        }
    }
}

/// Progress display: a bar on a terminal, `tracing` lines otherwise.
struct Progress {
    bar: Option<indicatif::ProgressBar>,
}

impl Progress {
    fn new(total: u64, at: u64) -> Progress {
        if !std::io::stderr().is_terminal() {
            return Progress { bar: None };
        }
        let bar = indicatif::ProgressBar::new(total);
        bar.set_style(
            indicatif::ProgressStyle::with_template(
                "{elapsed_precise} [{bar:30}] gen {pos}/{len} {msg} ETA {eta}",
            )
            .expect("valid template")
            .progress_chars("=> "),
        );
        bar.set_position(at);
        Progress { bar: Some(bar) }
    }

    fn update(&self, session: &Session) {
        let s = session.engine.state();
        let Some(stats) = s.history.last() else {
            return;
        };
        let best = s
            .best
            .as_ref()
            .map(|b| b.evaluation.fitness)
            .unwrap_or(f64::NAN);
        let steps = stats
            .best_scores
            .get(score::STEPS)
            .copied()
            .unwrap_or(f64::NAN);
        let dist = stats
            .best_scores
            .get(score::DISTANCE)
            .copied()
            .unwrap_or(f64::NAN);
        match &self.bar {
            Some(bar) => {
                bar.set_position(s.generation);
                bar.set_message(format!(
                    "evals {} best {best:.2} (this gen {:.2}, steps {steps}, {dist:.2} m)",
                    s.evaluations_done, stats.best_fitness
                ));
            }
            None => tracing::info!(
                "generation {} evals {} best {best:.3} this generation {:.3} steps {steps} distance {dist:.3} mean {:.3}",
                s.generation,
                s.evaluations_done,
                stats.best_fitness,
                stats.mean_fitness
            ),
        }
    }

    fn finish(&self) {
        if let Some(bar) = &self.bar {
            bar.finish();
        }
    }
}

/// Run generations until a termination criterion holds, saving after each one. A new run that
/// fails before its first checkpoint leaves no run folder behind.
pub fn drive(session: &mut Session, evaluator: &mut dyn RunEvaluator) -> Result<Termination> {
    let result = drive_generations(session, evaluator);
    if result.is_err() && !session.resumed && !session.dir.checkpoint_path().exists() {
        session.dir.remove_unstarted();
    }
    result
}

fn drive_generations(
    session: &mut Session,
    evaluator: &mut dyn RunEvaluator,
) -> Result<Termination> {
    let progress = Progress::new(
        session.config.gp.generations,
        session.engine.state().generation,
    );
    if session.engine.is_initialised() {
        // Resumed: rewrite stats.jsonl and best.ctl from the checkpoint (a kill may have
        // fallen between the checkpoint and them), leaving the checkpoint itself alone.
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
        tracing::info!(
            "resuming {} after generation {}",
            session.dir.path.display(),
            session.engine.state().generation
        );
    }
    loop {
        if session.engine.is_initialised() {
            if let Some(t) = session.engine.termination() {
                progress.finish();
                return Ok(t);
            }
        }
        let t0 = Instant::now();
        let before = session.engine.state().evaluations_done;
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
        session.dir.save_generation(&ck, &best_ctl(session))?;
        let save_seconds = t1.elapsed().as_secs_f64();
        let s = session.engine.state();
        let evaluated = s.evaluations_done - before;
        let mut line = serde_json::Map::new();
        line.insert("generation".into(), s.generation.into());
        line.insert("mode".into(), evaluator.mode().into());
        line.insert("parallelism".into(), evaluator.parallelism().into());
        line.insert("evaluated".into(), evaluated.into());
        line.insert("seconds".into(), seconds.into());
        line.insert(
            "evals_per_second".into(),
            (evaluated as f64 / seconds.max(1e-9)).into(),
        );
        line.insert("save_seconds".into(), save_seconds.into());
        line.extend(evaluator.take_timing());
        session
            .dir
            .append_timing(&serde_json::Value::Object(line))?;
        progress.update(session);
    }
}

/// Walks simulated (tuning included) up to the first generation whose best walk satisfied
/// `reached`, from the run's statistics; `None` if none did.
fn walks_until(session: &Session, reached: impl Fn(&GenerationStats) -> bool) -> Option<u64> {
    session
        .engine
        .state()
        .history
        .iter()
        .find(|s| reached(s))
        .map(|s| s.evaluations_total)
}

/// The run's milestones: `walks_to_8_steps` (the first best walk with at least 8 counted steps
/// and 4 m forward) and `walks_to_20_s` (the first best walk that lasted 20 s without falling),
/// each the walks simulated until then, tuning included, or null.
pub fn milestones(session: &Session) -> serde_json::Value {
    let score = |s: &GenerationStats, k: &str| s.best_scores.get(k).copied().unwrap_or(f64::NAN);
    let eight = walks_until(session, |s| {
        score(s, "steps") >= 8.0 && score(s, "distance") >= 4.0
    });
    let twenty = walks_until(session, |s| {
        score(s, "time") >= 20.0 - 1e-9 && score(s, "fell") == 0.0 && score(s, "diverged") == 0.0
    });
    serde_json::json!({
        "generation": session.engine.state().generation,
        "walks_total": session.engine.state().evaluations_done,
        "walks_to_8_steps": eight,
        "walks_to_20_s": twenty,
    })
}

/// Record the milestones in `run.json` and return the summary line (both binaries call this
/// when a run ends).
pub fn finish(session: &Session, t: Termination) -> Result<String> {
    let m = milestones(session);
    session.dir.write_result(m.clone())?;
    let show = |k: &str| match m[k].as_u64() {
        Some(w) => format!("{w} walks"),
        None => "never".to_string(),
    };
    Ok(format!(
        "{}\n8 steps and 4 m: {}; 20 s: {}\nreport: evobiped report {}",
        summary(session, t),
        show("walks_to_8_steps"),
        show("walks_to_20_s"),
        session.dir.path.display()
    ))
}

/// One-line summary of a finished run for standard output.
pub fn summary(session: &Session, t: Termination) -> String {
    let s = session.engine.state();
    let best = s.best.as_ref();
    let shown = |k: &str| {
        best.and_then(|b| b.evaluation.scores.get(k).copied())
            .map(|v| format!("{v}"))
            .unwrap_or_else(|| "-".into())
    };
    format!(
        "{}: stopped after generation {} ({}); {} evaluations; best fitness {} (steps {}, distance {}) from generation {}; controller {}",
        session.dir.path.display(),
        s.generation,
        match t {
            Termination::Success => "a group walked the target steps",
            Termination::FitnessTarget => "fitness target reached",
            Termination::GenerationLimit => "generation limit",
            Termination::EvaluationLimit => "walk budget (gp.max_evaluations) spent",
        },
        s.evaluations_done,
        best.map(|b| b.evaluation.fitness).unwrap_or(f64::NAN),
        shown(score::STEPS),
        shown(score::DISTANCE),
        best.map(|b| b.generation).unwrap_or(0),
        session.dir.path.join("best.ctl").display()
    )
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_panicking_evaluation_is_scored_as_failed() {
        let (e, failure) = guarded(|| Evaluation::new(3.0));
        assert_eq!((e.fitness, failure), (3.0, None));
        let (e, failure) = guarded(|| panic!("simulation blew up at step {}", 7));
        assert!(e.fitness.is_nan());
        assert_eq!(e.scores["failed"], 1.0);
        assert_eq!(failure.as_deref(), Some("simulation blew up at step 7"));
        let (_, failure) = guarded(|| std::panic::panic_any(5u8));
        assert_eq!(failure.as_deref(), Some("non-string panic"));
    }
}
