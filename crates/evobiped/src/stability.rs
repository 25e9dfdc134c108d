//! `evobiped stability`: walk N random generation-0 groups and count the walks whose body step
//! diverged (NaN, speed or energy blow-up, sinking through the ground). The groups are exactly
//! those `evolve` would start from with the same settings (the engine's ramped half-and-half
//! initialisation, the paper's functions and terminals, ERC in `problem.erc_range`), walked for
//! the whole time limit with the usual fall rules (`stop_after_steps = 0`). A body that is
//! stable for every bounded muscle input reports 0 diverged walks.

use anyhow::{anyhow, bail, Context, Result};
use biped_sim::{BodyKind, EndReason, WalkResult};
use clap::Args;
use evobiped::evolve::build_problem;
use evobiped::runconfig::RunConfig;
use gp_core::Evaluation;
use std::path::Path;
use std::sync::{Arc, Mutex};

/// Arguments of `evobiped stability`.
#[derive(Args, Debug)]
pub struct StabilityArgs {
    /// Built-in body.
    #[arg(long, value_enum, default_value = "3d")]
    body: BodyKind,
    /// Number of random groups (the generation-0 population size).
    #[arg(long, value_name = "N", default_value_t = 200)]
    groups: usize,
    /// Run seed of the generation-0 population.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Time limit of each walk, s.
    #[arg(long, value_name = "S", default_value_t = 20.0)]
    seconds: f64,
    /// Override a key of the generated run configuration, as `evolve --set` (e.g.
    /// `walk.dt=0.00025`, `walk.integrator="rk4"`, `gp.init_max_depth=8`).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    sets: Vec<String>,
    /// Worker threads (default: all cores).
    #[arg(long, value_name = "N")]
    threads: Option<usize>,
    /// Print the counts as one JSON object.
    #[arg(long)]
    json: bool,
    /// Write each diverged group as a controller file `DIR/group-<index>.ctl`, to walk again
    /// with `evobiped simulate`.
    #[arg(long, value_name = "DIR")]
    save_diverged: Option<std::path::PathBuf>,
}

/// The run configuration of the generation-0 population: the paper's defaults with the body,
/// population, seed and walk length of `args`, walks not stopped at any step count.
fn config(args: &StabilityArgs) -> Result<RunConfig> {
    if args.groups < 2 {
        bail!(
            "--groups must be at least 2 (a population), got {}",
            args.groups
        );
    }
    if !(args.seconds.is_finite() && args.seconds > 0.0) {
        bail!("--seconds must be a positive number, got {}", args.seconds);
    }
    let body = match args.body {
        BodyKind::ThreeD => "3d",
        BodyKind::Planar => "planar",
    };
    let text = format!(
        "[run]\nseed = {}\n[problem]\nbody = \"{body}\"\n[gp]\npopulation_size = {}\n\
         generations = 0\n[walk]\nseconds = {:?}\nstop_after_steps = 0\n",
        args.seed, args.groups, args.seconds
    );
    RunConfig::parse(&text, "evobiped stability", &args.sets, Path::new("."))
}

/// One diverged walk: its group's population index, when and why.
#[derive(serde::Serialize)]
struct Diverged {
    group: usize,
    time: f64,
    reason: String,
}

/// Walk the population; print the counts. Exits non-zero when any walk diverged.
pub fn run(args: StabilityArgs) -> Result<()> {
    let cfg = config(&args)?;
    let problem = Arc::new(build_problem(&cfg, None)?);
    let threads = args.threads.unwrap_or_else(|| {
        std::thread::available_parallelism()
            .map(|n| n.get())
            .unwrap_or(1)
    });
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .context("cannot start the thread pool")?;
    // Scored as `evolve` would (gp-core's parallel loop), each walk's result kept by its
    // population index.
    let results = Arc::new(Mutex::new(vec![None; cfg.gp.population_size]));
    let (p, rs) = (problem.clone(), results.clone());
    let mut eval = gp_core::RayonEvaluator::per_job(
        move |batch: &gp_core::Batch<'_>, i| {
            let r = p.simulate_group(batch.groups[i], None);
            let e = Evaluation::new(r.fitness);
            rs.lock().expect("no panics while locked")[batch.indices[i]] = Some(r);
            e
        },
        Some(Arc::new(pool)),
    );
    let mut engine = gp_core::Engine::new(
        cfg.gp.clone(),
        problem.primitive_sets().to_vec(),
        cfg.run.seed,
    )
    .map_err(|e| anyhow!("cannot start the GP engine: {e}"))?;
    let t0 = std::time::Instant::now();
    engine
        .init(&mut eval)
        .map_err(|e| anyhow!("generation 0: {e}"))?;
    let wall = t0.elapsed().as_secs_f64();
    if let Some(dir) = &args.save_diverged {
        save_diverged(
            dir,
            &args,
            &engine,
            &results.lock().expect("no panics while locked"),
        )?;
    }
    let results: Vec<WalkResult> = results
        .lock()
        .expect("no panics while locked")
        .drain(..)
        .map(|r| r.expect("every group was walked"))
        .collect();
    report(&args, &cfg, &results, wall)
}

/// Write the diverged groups as controller files (the walk settings in the tail).
fn save_diverged(
    dir: &Path,
    args: &StabilityArgs,
    engine: &gp_core::Engine,
    results: &[Option<WalkResult>],
) -> Result<()> {
    std::fs::create_dir_all(dir).with_context(|| format!("{}: cannot create", dir.display()))?;
    let prims = &engine.primitive_sets()[0];
    for (i, (group, r)) in engine.state().population.iter().zip(results).enumerate() {
        let Some(r) = r.as_ref().filter(|r| r.diverged) else {
            continue;
        };
        let header = [
            format!("body: {}", args.body.name()),
            format!(
                "evobiped stability: seed {}, group {i} of {}: {}",
                args.seed,
                args.groups,
                match &r.end {
                    EndReason::Diverged(d) => d.to_string(),
                    other => format!("{other:?}"),
                }
            ),
        ];
        let tail = format!(
            "[walk]\nseconds = {:?}\nstop_after_steps = 0\n",
            args.seconds
        );
        let text = controller::ctl::write_ctl(&group.trees, prims, &header, Some(&tail));
        let path = dir.join(format!("group-{i}.ctl"));
        crate::fsutil::write_atomic(&path, text.as_bytes())?;
    }
    Ok(())
}

fn report(args: &StabilityArgs, cfg: &RunConfig, results: &[WalkResult], wall: f64) -> Result<()> {
    let diverged: Vec<Diverged> = results
        .iter()
        .enumerate()
        .filter_map(|(group, r)| match &r.end {
            EndReason::Diverged(d) => Some(Diverged {
                group,
                time: r.time,
                reason: d.to_string(),
            }),
            _ => None,
        })
        .collect();
    let count = |f: fn(&EndReason) -> bool| results.iter().filter(|r| f(&r.end)).count();
    let fell = count(|e| matches!(e, EndReason::Fell(_)));
    let full = count(|e| matches!(e, EndReason::TimeLimit | EndReason::Steps));
    let simulated: f64 = results.iter().map(|r| r.time).sum();
    let json = serde_json::json!({
        "body": args.body.name(),
        "groups": results.len(),
        "seed": cfg.run.seed,
        "seconds": cfg.walk.seconds,
        "dt": cfg.walk.dt,
        "integrator": cfg.walk.integrator,
        "diverged": diverged.len(),
        "fell": fell,
        "walked_full_time": full,
        "simulated_s": simulated,
        "wall_s": wall,
        "diverged_walks": diverged,
    });
    if args.json {
        crate::cli::emit(&format!("{json}\n"))?;
    } else {
        let mut text = format!(
            "{} body, {} random generation-0 groups (seed {}), {} s walks at dt {} s ({:?}): \
             {} diverged, {} fell, {} walked the whole time ({:.0} s simulated in {:.1} s)\n",
            args.body,
            results.len(),
            cfg.run.seed,
            cfg.walk.seconds,
            cfg.walk.dt,
            cfg.walk.integrator,
            diverged.len(),
            fell,
            full,
            simulated,
            wall
        );
        for d in &diverged {
            text.push_str(&format!(
                "  group {}: at {:.4} s: {}\n",
                d.group, d.time, d.reason
            ));
        }
        crate::cli::emit(&text)?;
    }
    if !diverged.is_empty() {
        bail!("{} of {} walks diverged", diverged.len(), results.len());
    }
    Ok(())
}
