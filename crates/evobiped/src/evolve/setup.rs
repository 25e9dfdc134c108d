//! Setting a run up: the fixed controller, the walking problem, the memory check and a fresh
//! engine.

use super::*;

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
pub(super) fn read_fixed_text(cfg: &RunConfig, builtin: bool) -> Result<Option<String>> {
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
    let walker = cfg.problem.with_connections(walker)?;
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
        .and_then(|p| p.with_horizon_assist(cfg.problem.horizon.as_ref().and_then(|h| h.aid())))
        .map_err(|e| anyhow!("cannot build the walking problem: {e}"))?;
    // On the walker the run resolved (`fixed_from`'s tail included), named as the key.
    let genes = cfg
        .problem
        .evolved_params
        .iter()
        .map(|e| e.gene())
        .collect();
    let problem = problem.with_evolved_params(genes).map_err(|e| match e {
        controller::WalkProblemError::EvolvedParam(m) => {
            anyhow!("invalid configuration: `problem.evolved_params`: {m}")
        }
        e => anyhow!("cannot build the walking problem: {e}"),
    })?;
    if cfg.problem.symmetric {
        return problem
            .with_symmetry()
            .map_err(|e| anyhow!("`problem.symmetric`: {e}"));
    }
    Ok(problem)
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
    // Group positions: the evolved parameters' genes first, then the networks.
    let genes = problem.evolved_params().len();
    let mut out = Vec::new();
    for (pos, tree) in ctl.networks.iter().enumerate() {
        if !evolved[pos] {
            out.push((genes + pos, tree.clone()));
        }
    }
    Ok(out)
}

pub(super) fn default_out(args: &EvolveArgs, seed: u64) -> PathBuf {
    let name = args
        .config
        .as_deref()
        .and_then(Path::file_stem)
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "quick".to_string());
    PathBuf::from("runs").join(format!("{name}-seed{seed}"))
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

pub(super) fn fresh_engine(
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
