//! `evobiped evolve --resume DIR`: the run folder's own configuration, checked against this
//! build, and the engine restored from its checkpoint (or started afresh if generation 0 never
//! finished). Every refusal names the file and leaves the folder as it is.

use super::*;
use crate::rundir::StopLimits;
use gp_core::checkpoint::Checkpoint;

/// Reopen the run in `dir` (module doc), with the stop limits `limits` sets (`--generations`,
/// `--max-evaluations`) in place of the run's.
pub(super) fn resume(dir: &Path, limits: StopLimits) -> Result<Session> {
    let (rd, text, recorded, config_hash) = RunDir::open(dir)?;
    let origin = rd.path.join("config.toml").display().to_string();
    let mut config = RunConfig::parse(&text, &origin, &[], &rd.path)?;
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
    // The limits of earlier resumes, then this one's.
    let before = rd.stop_limits()?;
    let limits = before.then(limits);
    limits.apply(&mut config.gp);
    rd.clean_temporaries()?;
    let mut engine = restore_engine(&rd, &config, fixed.as_ref(), &problem, run_tag, &origin)?;
    // Also when unchanged: a checkpoint saved before an earlier resume changed the limits
    // has the old ones.
    engine
        .set_stop_limits(config.gp.generations, config.gp.max_evaluations)
        .map_err(|e| {
            anyhow!(
                "{}: invalid stop limits (`limits` there, then --generations/--max-evaluations): {e}",
                rd.path.join("run.json").display()
            )
        })?;
    let new_limits = if limits != before {
        check_new_limits(&engine, &config, &before, &limits, &rd)?;
        Some(limits)
    } else {
        None
    };
    Ok(Session {
        config,
        dir: rd,
        engine,
        problem: Arc::new(problem),
        resumed: true,
        fixed_ctl,
        fixed,
        run_tag,
        new_limits,
    })
}

/// The engine of the run in `rd`: restored from its checkpoint (checked against the
/// configuration and this build), or a fresh one if generation 0 never finished.
fn restore_engine(
    rd: &RunDir,
    config: &RunConfig,
    fixed: Option<&controller::Controller>,
    problem: &WalkProblem,
    run_tag: u64,
    origin: &str,
) -> Result<Engine> {
    match rd.load_checkpoint()? {
        Some(ck) => {
            check_checkpoint(&ck, rd, config, problem, run_tag, origin)?;
            Engine::from_checkpoint(ck).with_context(|| {
                format!("{}: cannot restore the run", rd.checkpoint_path().display())
            })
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
            fresh_engine(config, fixed, problem)
        }
    }
}

/// Refuse new stop limits under which the run would stop at once: it has already gone as far
/// (or ended by success), so it is not the run those limits make. The error names where each
/// binding limit comes from: the flag, an earlier resume (`run.json`'s `limits`) or config.toml.
fn check_new_limits(
    engine: &Engine,
    config: &RunConfig,
    before: &StopLimits,
    limits: &StopLimits,
    rd: &RunDir,
) -> Result<()> {
    let s = engine.state();
    let source = |flag: &str, now: Option<u64>, recorded: Option<u64>| {
        if now != recorded {
            flag.to_string()
        } else if recorded.is_some() {
            format!("`limits` in {}", rd.path.join("run.json").display())
        } else {
            rd.path.join("config.toml").display().to_string()
        }
    };
    let why = match engine.termination() {
        None => {
            tracing::info!(
                "{}: continuing to generation {} or {} walks",
                rd.path.display(),
                config.gp.generations,
                config
                    .gp
                    .max_evaluations
                    .map_or("unlimited".to_string(), |m| m.to_string())
            );
            return Ok(());
        }
        Some(Termination::GenerationLimit) => format!(
            "it has made generation {} and its generation limit is {} (from {})",
            s.generation,
            config.gp.generations,
            source("--generations", limits.generations, before.generations)
        ),
        Some(Termination::EvaluationLimit) => format!(
            "it has spent {} walks and its walk budget is {} (from {})",
            s.evaluations_done,
            config.gp.max_evaluations.unwrap_or(0),
            source(
                "--max-evaluations",
                limits.max_evaluations,
                before.max_evaluations
            )
        ),
        Some(t) => format!("it ended by {t:?}, which no stop limit changes"),
    };
    bail!(
        "{}: with these limits the run would stop at once: {why}; give larger limits (--generations N, --max-evaluations N)",
        rd.path.display()
    )
}

/// Refuse a checkpoint that does not belong to this run: another run's tag, other `[gp]`
/// settings (the stop limits aside: a resume may change them), seed, primitive sets or number
/// of fitness cases.
fn check_checkpoint(
    ck: &Checkpoint,
    rd: &RunDir,
    config: &RunConfig,
    problem: &WalkProblem,
    run_tag: u64,
    origin: &str,
) -> Result<()> {
    let p = rd.checkpoint_path();
    if ck.run_tag != run_tag {
        bail!(
            "{}: the checkpoint belongs to another run (its run tag {:016x}, this run's {run_tag:016x}: written with another configuration, fixed controller or model, e.g. copied from another run folder); refusing to resume (the file is left as it is)",
            p.display(),
            ck.run_tag
        );
    }
    let same_limits = |gp: &gp_core::GpConfig| gp_core::GpConfig {
        generations: config.gp.generations,
        max_evaluations: config.gp.max_evaluations,
        ..gp.clone()
    };
    if same_limits(&ck.config) != config.gp {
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
    Ok(())
}
