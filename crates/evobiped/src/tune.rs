//! `evobiped tune`: CMA-ES over the numeric constants of a fixed-structure controller file
//! (the hand-designed networks keep every node; only `Const` leaves and the `--params` numbers
//! of the TOML tail change), with the evaluations spread over a rayon pool. The library part
//! (coding, objective, CMA-ES) is `controller::tune`.
//!
//! Output: the best controller, written atomically with a provenance header (structure file,
//! body, seed, evaluations, best fitness and its walk) and the structure file's tail (with the
//! tuned tail numbers, if any); one JSON line per generation on `--log FILE` or standard error.
//! Results depend only on the arguments, not on `--threads`.

use crate::fsutil::write_atomic;
use crate::simulate::{load_walker_and_controller, WalkerBody};
use anyhow::{bail, Context, Result};
use biped_sim::oscillators::LAYOUT;
use biped_sim::Walker;
use clap::Args;
use controller::tune::{self, CmaesOptions, Objective, SpaceOptions, TuneSpace};
use rayon::prelude::*;
use std::io::Write;
use std::path::PathBuf;
use std::time::Instant;

/// Arguments of `evobiped tune`.
#[derive(Args, Debug)]
pub struct TuneArgs {
    /// The structure: a controller file whose constants are the starting point.
    #[arg(long, value_name = "FILE")]
    controller: PathBuf,
    /// Where to write the best controller.
    #[arg(long, value_name = "FILE")]
    out: PathBuf,
    /// Built-in walker.
    #[arg(long, value_enum, default_value = "planar")]
    body: WalkerBody,
    /// A body model file (TOML) for the walker (the default muscles and network); overrides
    /// --body. For trying model changes before they become the defaults.
    #[arg(long, value_name = "FILE")]
    model: Option<PathBuf>,
    /// Run seed.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Generations (at most 100 000).
    #[arg(long, default_value_t = 30, value_parser = clap::builder::RangedU64ValueParser::<usize>::new().range(0..=100_000))]
    generations: usize,
    /// Candidates per generation (0 = CMA-ES default 4 + 3 ln n; at most 10 000).
    #[arg(long, default_value_t = 0, value_parser = clap::builder::RangedU64ValueParser::<usize>::new().range(0..=10_000))]
    population: usize,
    /// Initial step size, relative to each number (|value|, at least --min-scale).
    #[arg(long, default_value_t = 0.2)]
    sigma: f64,
    /// Smallest coding scale, for constants at or near zero.
    #[arg(long, default_value_t = 0.5)]
    min_scale: f64,
    /// Tune with a balance aid on the pelvis (3D only): roll stiffness N m/rad, roll damping
    /// N m s/rad, yaw stiffness, yaw damping, e.g. `400,40,100,20`; a curriculum lowers it
    /// stage by stage to none. The output controller does not carry it: `simulate` walks
    /// unaided.
    #[arg(
        long,
        value_delimiter = ',',
        value_name = "R,RD,Y,YD",
        allow_hyphen_values = true
    )]
    assist: Vec<f64>,
    /// Also walk every candidate in the planar variant of the body and score the worse of the
    /// two walks (a 3D controller that must keep walking in the planar body too).
    #[arg(long)]
    also_planar: bool,
    /// Also walk every candidate with these integrators and time steps and score the worst of
    /// its walks, so that the gait cannot depend on one discretisation's error (issue 14):
    /// `INTEGRATOR:DT`, e.g. `euler:0.00025,rk4:0.0005`.
    #[arg(long, value_delimiter = ',', value_name = "INTEGRATOR:DT,...")]
    also_step: Vec<String>,
    /// Keep the constants with these values fixed (e.g. `1` for the gates `(- 1 s_r)` of a
    /// hand-designed network, so that tuning cannot turn a swing gate into an offset).
    #[arg(long, value_delimiter = ',', value_name = "V,...")]
    keep: Vec<f64>,
    /// Robust tuning: also walk every candidate from these varied starts and score the mean
    /// over all its walks. `PATH=D1:D2` moves the tail number PATH by each offset in turn (one
    /// walk per offset), e.g. `initial.lateral_speed=-0.05:0.05,initial.forward_speed=-0.1:0.1`
    /// (five walks per candidate).
    #[arg(
        long,
        value_delimiter = ',',
        value_name = "PATH=D1:D2,...",
        allow_hyphen_values = true
    )]
    vary: Vec<String>,
    /// Simulated seconds per evaluation (the walk runs this long unless it falls).
    #[arg(long, default_value_t = 8.0)]
    seconds: f64,
    /// Worker threads (1 to 1024; default: all cores). Results do not depend on it.
    #[arg(long, value_parser = clap::builder::RangedU64ValueParser::<usize>::new().range(1..=evobiped::evolve::MAX_THREADS))]
    threads: Option<usize>,
    /// Also tune these numbers of the TOML tail (dotted paths, array elements by index), e.g.
    /// `neural.oscillators.1.tau+neural.oscillators.4.tau,initial.forward_speed` (`+` ties paths
    /// to one value).
    #[arg(long, value_delimiter = ',', value_name = "PATH,...")]
    params: Vec<String>,
    /// Tie mirror networks: `A:B` makes oscillator B's constants copies of A's (same shape
    /// required; a constant written in B with exactly the opposite sign of A's stays opposite,
    /// for the lateral terms of a left/right pair). `mirror` ties every left/right pair of the
    /// oscillator table whose joints the body has (a symmetric gait: `1:4,2:5,3:6,7:11,9:10`
    /// in 3D, without the hip rolls `9:10` in the planar body).
    #[arg(long, value_delimiter = ',', value_name = "mirror|A:B,...")]
    tie: Vec<String>,
    /// Tune only the constants of these oscillators' networks (0-11), e.g. `0,1,2,3,4,5,6,7,11`
    /// for the sagittal ones; default all.
    #[arg(long, value_delimiter = ',', value_name = "K,...")]
    networks: Option<Vec<usize>>,
    /// Objective: lower end of the speed band, m/s.
    #[arg(long, default_value_t = 0.8)]
    speed_min: f64,
    /// Objective: upper end of the speed band, m/s.
    #[arg(long, default_value_t = 1.4)]
    speed_max: f64,
    /// Objective: stride period target, s.
    #[arg(long, default_value_t = 1.0)]
    period: f64,
    /// Objective: penalty per simulated second and per m/s outside the speed band.
    #[arg(long, default_value_t = 200.0)]
    speed_penalty: f64,
    /// Objective: penalty per simulated second and per second of stride-period error.
    #[arg(long, default_value_t = 200.0)]
    period_penalty: f64,
    /// Objective: penalty per joule of positive muscle work (0 = off).
    #[arg(long, default_value_t = 0.0)]
    energy_penalty: f64,
    /// Objective: reward per simulated second before a fall.
    #[arg(long, default_value_t = 50.0)]
    survival: f64,
    /// Per-generation JSON lines to FILE (default: standard error).
    #[arg(long, value_name = "FILE")]
    log: Option<PathBuf>,
}

/// Run `evobiped tune`.
pub fn run(args: TuneArgs) -> Result<()> {
    check_args(&args)?;
    let (base, body_name, ctl) =
        load_walker_and_controller(&args.controller, args.model.as_deref(), args.body)?;
    let ties = parse_ties(&args.tie, &base)?;
    let params = tuned_params(&args, &base, &ctl)?;
    let cfg = &params.walk;
    let (space, variants) = space_and_variants(&args, &ctl, &params, &ties)?;
    let objective = objective_arg(&args);
    let opts = CmaesOptions {
        seed: args.seed,
        population: args.population,
        sigma: args.sigma,
        generations: args.generations,
    };
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(args.threads.unwrap_or(0))
        .build()
        .context("building the thread pool")?;
    let planar = planar_variant(&args, &base)?;
    let steps = parse_also_step(&args.also_step, cfg)?;
    // The candidate's fitness, and its walk in the tuned body.
    let score = |c: &controller::tune::Candidate| -> (f64, Option<biped_sim::WalkResult>) {
        let (own, walk) = tune::evaluate_robust(&base, &objective, c, &variants);
        let mut fitness = match &planar {
            Some(p) => own.min(tune::evaluate(p, &objective, c).0),
            None => own,
        };
        for &(integrator, dt) in &steps {
            let mut other = c.clone();
            other.params.walk.integrator = integrator;
            other.params.walk.dt = dt;
            fitness = fitness.min(tune::evaluate(&base, &objective, &other).0);
        }
        (fitness, walk)
    };
    let eval = |ys: &[Vec<f64>]| -> Vec<f64> {
        pool.install(|| ys.par_iter().map(|y| score(&space.decode(y)).0).collect())
    };
    let (outcome, wall) = tune_logged(&args, space.dim(), &opts, &eval)?;
    let best = space.decode(&outcome.best_y);
    let (fitness, walk) = score(&best);
    let changed = changed_numbers(&space, &outcome.best_y);
    let header = header(&Tuned {
        args: &args,
        origin: &ctl.origin,
        body_name: &body_name,
        dim: space.dim(),
        lambda: cmaes_lambda(space.dim(), &opts),
        ties: &ties,
        start_fitness: outcome.start_fitness,
        evaluations: outcome.evaluations,
        fitness,
        walk: walk.as_ref(),
        wall,
        assist: cfg.assist,
        variants: variants.len(),
        changed: &changed,
    });
    let tail = space.tail_text(&best);
    let text = controller::write_ctl(&best.networks, &ctl.prims, &header, tail.as_deref());
    write_atomic(&args.out, text.as_bytes())?;
    eprintln!(
        "wrote {} (fitness {:.3}, start {:.3}; {} evaluations in {:.1} s)",
        args.out.display(),
        fitness,
        outcome.start_fitness,
        outcome.evaluations,
        wall
    );
    Ok(())
}

/// The walk parameters every candidate starts from: the controller's tail resolved once (a bad
/// file is an error, not a run of INVALIDs), with the tuner's own walk length and balance aid
/// and no step stop rule. Each candidate edits these typed parameters.
fn tuned_params(
    args: &TuneArgs,
    base: &Walker,
    ctl: &controller::Controller,
) -> Result<controller::Params> {
    let over = controller::Overrides {
        seconds: Some(args.seconds),
        stop_after_steps: Some(0),
        assist: Some(assist_arg(&args.assist)?),
        ..controller::Overrides::default()
    };
    let (_, params) = controller::resolve(base, ctl.tail.as_ref(), &over)?;
    params
        .walk
        .validate()
        .map_err(|e| anyhow::anyhow!("--assist or --seconds: {e}"))?;
    Ok(params)
}

/// The `--also-step` pairs, each checked as a walk setting of `cfg` (a time step the walk
/// accepts).
fn parse_also_step(
    specs: &[String],
    cfg: &biped_sim::walk::WalkConfig,
) -> Result<Vec<(biped_sim::Integrator, f64)>> {
    specs
        .iter()
        .map(|spec| {
            let bad = |why: String| anyhow::anyhow!("--also-step `{spec}`: {why}");
            let (name, dt) = spec
                .split_once(':')
                .ok_or_else(|| bad("expected INTEGRATOR:DT, e.g. rk4:0.0005".into()))?;
            let integrator =
                <biped_sim::Integrator as clap::ValueEnum>::from_str(name.trim(), false)
                    .map_err(|_| bad(format!("`{name}` is not an integrator (euler or rk4)")))?;
            let dt: f64 = dt
                .trim()
                .parse()
                .map_err(|_| bad(format!("`{dt}` is not a number")))?;
            let mut walk = cfg.clone();
            walk.integrator = integrator;
            walk.dt = dt;
            walk.validate().map_err(|e| bad(e.to_string()))?;
            Ok((integrator, dt))
        })
        .collect()
}

/// With `--also-planar` every candidate also walks in the planar variant of the body, and
/// scores the worse of its two walks: the controller must walk in both.
fn planar_variant(args: &TuneArgs, base: &Walker) -> Result<Option<Walker>> {
    if !args.also_planar {
        return Ok(None);
    }
    Walker::with_body(base.body().to_planar())
        .map(Some)
        .map_err(|e| anyhow::anyhow!("--also-planar: building the planar walker: {e}"))
}

/// The tuned numbers that differ from the structure file's, as `name old -> new`.
fn changed_numbers(space: &TuneSpace, best_y: &[f64]) -> Vec<String> {
    space
        .slots
        .iter()
        .zip(space.values(best_y))
        .zip(&space.x0)
        .filter(|((_, v), x0)| v.to_bits() != x0.to_bits())
        .map(|((s, v), x0)| format!("{} {x0} -> {v}", s.name()))
        .collect()
}

/// The numbers to tune (`--networks`, `--params`, `--tie`, `--keep`, `--min-scale`) and the
/// `--vary` starts, checked against them.
fn space_and_variants(
    args: &TuneArgs,
    ctl: &controller::Controller,
    params: &controller::Params,
    ties: &[(usize, usize)],
) -> Result<(TuneSpace, Vec<tune::Variant>)> {
    let space = TuneSpace::new(
        ctl,
        params,
        &SpaceOptions {
            networks: args.networks.clone(),
            params: args.params.clone(),
            ties: ties.to_vec(),
            min_scale: args.min_scale,
            keep: args.keep.clone(),
        },
    )
    .map_err(anyhow::Error::msg)?;
    let mut variants = Vec::new();
    for spec in &args.vary {
        variants.extend(tune::Variant::parse(spec).map_err(|e| anyhow::anyhow!("--vary {e}"))?);
    }
    for v in &variants {
        v.check(&space)
            .map_err(|e| anyhow::anyhow!("--vary: {}: {e}", ctl.origin))?;
    }
    if space.dim() == 0 {
        bail!(
            "{}: nothing to tune (no constants in the chosen networks, no --params)",
            ctl.origin
        );
    }
    Ok((space, variants))
}

/// The tuning objective from the `--survival`, `--speed-*`, `--period*` and `--energy-penalty`
/// arguments.
fn objective_arg(args: &TuneArgs) -> Objective {
    Objective {
        survival: args.survival,
        speed_min: args.speed_min,
        speed_max: args.speed_max,
        period_target: args.period,
        speed_penalty: args.speed_penalty,
        period_penalty: args.period_penalty,
        energy_penalty: args.energy_penalty,
    }
}

/// The numeric arguments' ranges and the outputs' writability, checked before any walk.
fn check_args(args: &TuneArgs) -> Result<()> {
    let max = biped_sim::walk::MAX_SECONDS;
    if !(args.seconds.is_finite() && args.seconds > 0.0 && args.seconds <= max) {
        bail!("--seconds: must be in (0, {max}] s, got {}", args.seconds);
    }
    if !(args.sigma.is_finite() && args.sigma > 0.0) {
        bail!("--sigma: must be positive, got {}", args.sigma);
    }
    if args.population == 1 {
        bail!("--population: needs at least 2 candidates (or 0 for the default)");
    }
    for (name, v) in [
        ("--survival", args.survival),
        ("--speed-min", args.speed_min),
        ("--speed-max", args.speed_max),
        ("--speed-penalty", args.speed_penalty),
        ("--period-penalty", args.period_penalty),
        ("--energy-penalty", args.energy_penalty),
    ] {
        if !v.is_finite() {
            bail!("{name}: must be a finite number, got {v}");
        }
    }
    if !(args.period.is_finite() && args.period > 0.0) {
        bail!(
            "--period: must be a positive number of seconds, got {}",
            args.period
        );
    }
    if !(args.min_scale.is_finite() && args.min_scale > 0.0) {
        bail!("--min-scale: must be positive, got {}", args.min_scale);
    }
    if args.speed_min > args.speed_max {
        bail!(
            "--speed-min {} is above --speed-max {}: the speed band must be [low, high]",
            args.speed_min,
            args.speed_max
        );
    }
    if let Some(v) = args.keep.iter().find(|v| !v.is_finite()) {
        bail!("--keep: must be finite numbers, got {v}");
    }
    if let Some(v) = args.assist.iter().find(|v| !v.is_finite()) {
        bail!("--assist: must be finite numbers, got {v}");
    }
    // Outputs are checked now, not after the whole tuning.
    crate::fsutil::check_writable(&args.out, "--out")?;
    if let Some(log) = &args.log {
        crate::fsutil::check_writable(log, "--log")?;
    }
    Ok(())
}

/// `--assist ROLL,ROLL_DAMPING,YAW,YAW_DAMPING` (none: no aid).
fn assist_arg(values: &[f64]) -> Result<biped_sim::walk::Assist> {
    Ok(match values {
        [] => biped_sim::walk::Assist::default(),
        &[roll, roll_damping, yaw, yaw_damping] => biped_sim::walk::Assist {
            roll,
            roll_damping,
            yaw,
            yaw_damping,
            ..Default::default()
        },
        other => bail!(
            "--assist: expected four numbers ROLL,ROLL_DAMPING,YAW,YAW_DAMPING, got {}",
            other.len()
        ),
    })
}

/// CMA-ES over `dim` numbers with `eval`, one JSON line per generation on `--log` (or standard
/// error), each with the wall time so far; returns the outcome and the wall time.
fn tune_logged(
    args: &TuneArgs,
    dim: usize,
    opts: &CmaesOptions,
    eval: &dyn Fn(&[Vec<f64>]) -> Vec<f64>,
) -> Result<(tune::TuneOutcome, f64)> {
    let mut log_out: Box<dyn Write> = match &args.log {
        Some(p) => Box::new(
            std::fs::File::create(p).with_context(|| format!("{}: cannot create", p.display()))?,
        ),
        None => Box::new(std::io::stderr()),
    };
    let t0 = Instant::now();
    let mut log_err = None;
    let outcome = tune::run(dim, opts, eval, &mut |line| {
        let mut v = serde_json::to_value(line).expect("a log line serialises");
        if let Some(o) = v.as_object_mut() {
            o.insert("wall_s".into(), t0.elapsed().as_secs_f64().into());
        }
        if let Err(e) = writeln!(log_out, "{v}").and_then(|()| log_out.flush()) {
            log_err.get_or_insert(e);
        }
    });
    if let Some(e) = log_err {
        return Err(e).context("writing the tuning log");
    }
    Ok((outcome, t0.elapsed().as_secs_f64()))
}

/// What [`header`] reports of a finished tuning.
struct Tuned<'a> {
    args: &'a TuneArgs,
    origin: &'a str,
    body_name: &'a str,
    dim: usize,
    lambda: usize,
    ties: &'a [(usize, usize)],
    start_fitness: f64,
    evaluations: usize,
    fitness: f64,
    walk: Option<&'a biped_sim::WalkResult>,
    wall: f64,
    assist: biped_sim::walk::Assist,
    variants: usize,
    changed: &'a [String],
}

/// The provenance header of the tuned controller file.
fn header(t: &Tuned<'_>) -> Vec<String> {
    let walk_line = match t.walk {
        Some(r) => format!(
            "{:.2} m, {} steps in {:.2} s ({}), {:.3} m/s, stride period {:.3} s",
            r.distance, r.steps, r.time, r.end, r.speed, r.stride_period
        ),
        None => "not simulated".into(),
    };
    let mut header = vec![
        format!(
            "tuned by `evobiped tune` from {} (structure kept; {} numbers tuned: Const leaves{}{})",
            t.origin,
            t.dim,
            if t.args.params.is_empty() {
                String::new()
            } else {
                format!(" and tail {}", t.args.params.join(", "))
            },
            if t.ties.is_empty() {
                String::new()
            } else {
                let shown: Vec<String> = t.ties.iter().map(|(a, b)| format!("{a}:{b}")).collect();
                format!("; ties {}", shown.join(","))
            }
        ),
        format!(
            "body {}, seed {}, {} generations x {} candidates, sigma {}, {} s walks, \
             {} evaluations, {:.1} s wall",
            t.body_name,
            t.args.seed,
            t.args.generations,
            t.lambda,
            t.args.sigma,
            t.args.seconds,
            t.evaluations,
            t.wall
        ),
        format!(
            "tuning fitness: start {:.3}, best {:.3} (objective: walk fitness + {} per s \
             survived - {} per s and m/s outside [{}, {}] m/s - {} per s and s of stride \
             period off {} s)",
            t.start_fitness,
            t.fitness,
            t.args.survival,
            t.args.speed_penalty,
            t.args.speed_min,
            t.args.speed_max,
            t.args.period_penalty,
            t.args.period
        ),
        format!(
            "energy penalty {} per J of positive muscle work",
            t.args.energy_penalty
        ),
        format!("best walk ({} s): {walk_line}", t.args.seconds),
    ];
    header.extend(header_options(t));
    header
}

/// The header's lines for the options that change what the fitness means (aid, planar,
/// varied starts), the kept constants and the changed numbers.
fn header_options(t: &Tuned<'_>) -> Vec<String> {
    let mut header = Vec::new();
    if t.assist.is_on() {
        let a = t.assist;
        header.push(format!(
            "tuned WITH the balance aid (roll {} N m/rad, {} N m s/rad; yaw {} N m/rad, {} N m \
             s/rad): the fitness above is an aided walk's; `simulate` walks unaided",
            a.roll, a.roll_damping, a.yaw, a.yaw_damping
        ));
    }
    if t.args.also_planar {
        header
            .push("each candidate also walked in the planar body; fitness = the worse walk".into());
    }
    if !t.args.also_step.is_empty() {
        header.push(format!(
            "each candidate also walked with {}; fitness = the worst walk",
            t.args.also_step.join(", ")
        ));
    }
    if t.variants > 0 {
        header.push(format!(
            "robust: each candidate also walked from {} varied starts ({}); fitness = the mean \
             over its {} walks (the best walk above is from its own start)",
            t.variants,
            t.args.vary.join(", "),
            t.variants + 1
        ));
    }
    if !t.args.keep.is_empty() {
        header.push(format!("constants kept (not tuned): {:?}", t.args.keep));
    }
    if !t.changed.is_empty() && t.changed.len() <= 200 {
        header.push("changed numbers (structure file -> tuned):".into());
        header.extend(t.changed.iter().map(|c| format!("  {c}")));
    }
    header
}

/// The `--tie` pairs: `A:B` as given, `mirror` for each left/right pair of
/// `biped_sim::oscillators::LAYOUT` (right side first) whose joints `controller`'s body has.
fn parse_ties(specs: &[String], walker: &Walker) -> Result<Vec<(usize, usize)>> {
    let mut ties = Vec::new();
    for t in specs {
        if t.trim() == "mirror" {
            let body = walker.body();
            let has = |k: usize| body.dof_index(LAYOUT[k].dof).is_some();
            ties.extend(
                (0..LAYOUT.len())
                    .map(|k| (k, LAYOUT[k].mirror))
                    .filter(|&(a, b)| a < b && has(a) && has(b)),
            );
            continue;
        }
        let (a, b) = t
            .split_once(':')
            .with_context(|| format!("--tie {t}: expected A:B or `mirror`"))?;
        let pair = (a.trim().parse(), b.trim().parse());
        match pair {
            (Ok(a), Ok(b)) => ties.push((a, b)),
            _ => bail!("--tie {t}: oscillator numbers expected"),
        }
    }
    Ok(ties)
}

/// The population size CMA-ES uses for these options (for the header).
fn cmaes_lambda(dim: usize, opts: &CmaesOptions) -> usize {
    tune::Cmaes::new(vec![0.0; dim], opts).lambda()
}
