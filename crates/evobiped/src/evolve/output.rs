//! What a run shows and leaves: `best.ctl`, the progress display, the milestones and the
//! summary line.

use super::*;

/// The best group so far as controller file text (no wall-clock content).
pub fn best_ctl(session: &Session) -> String {
    let state = session.engine.state();
    let Some(best) = &state.best else {
        return String::new();
    };
    let title = format!("best of evobiped evolve: seed {}", state.seed);
    group_ctl(
        session,
        &title,
        &best.group,
        &best.evaluation,
        best.generation,
        best_horizon(session),
    )
}

/// With a fading balance aid (`problem.horizon.assist`): the best group of the latest
/// generation, as controller file text, when that generation walked unaided (its horizon the
/// full walk, so its best walk has no `aided` score). `best.ctl` is the best fitness of the
/// whole run, and aided walks score higher than unaided ones, so it can be an aided walker
/// that falls at once without the aid; this is the walker the run has without it (`unaided.ctl`,
/// rewritten at each such generation). `None` without the aid or while the walks are aided.
pub fn unaided_ctl(session: &Session) -> Option<String> {
    session.config.problem.horizon.as_ref()?.aid()?;
    let state = session.engine.state();
    let stats = state.history.last()?;
    if stats.best_scores.contains_key(score::AIDED) {
        return None;
    }
    let i = stats.best_index;
    let title = format!(
        "best unaided group of evobiped evolve (the latest generation at full length): seed {}",
        state.seed
    );
    Some(group_ctl(
        session,
        &title,
        state.population.get(i)?,
        state.evaluations.get(i)?,
        stats.generation,
        None,
    ))
}

/// One group of the run as controller file text: its networks, a header naming the run and
/// the walk it was scored on, and its parameter tail.
fn group_ctl(
    session: &Session,
    title: &str,
    group: &gp_core::Group,
    ev: &gp_core::Evaluation,
    generation: u64,
    horizon: Option<f64>,
) -> String {
    // The networks' names (every position shares them, the genes' too).
    let prims = &session.problem.primitive_sets()[0];
    let shown = |k: &str| {
        ev.scores
            .get(k)
            .map(|v| format!("{v}"))
            .unwrap_or_else(|| "-".into())
    };
    let body = session.config.problem.body.name();
    let mut header = vec![
        format!("body: {body}"),
        format!(
            "{title}, generation {generation}, fitness {}, steps {}, distance {} m",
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
        &session.problem.networks(group),
        prims,
        &header,
        Some(&best_tail(session, group, horizon)),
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
/// tables, which configured the walker) with the run's `[walk]` in place of its own, and the
/// tables the evolved parameters lie in written with the group's values.
fn best_tail(session: &Session, group: &gp_core::Group, horizon: Option<f64>) -> String {
    // The walk as the run scored it: cut to the horizon, with the fading aid at its fraction.
    let walk_cfg = session.problem.walk_config_at(horizon);
    let fixed_tail = session.fixed.as_ref().and_then(|c| c.tail.as_ref());
    let genes = session.problem.evolved_params();
    if !genes.is_empty() {
        let paths: Vec<String> = genes.iter().flat_map(|g| g.paths.clone()).collect();
        let params = session.problem.params_for(group);
        return controller::params::tail_with_params(fixed_tail, &params, &paths, &walk_cfg);
    }
    match fixed_tail {
        Some(tail) => tail.with_walk(&walk_cfg),
        None => {
            controller::params::tail_toml(None, Some(&walk_cfg)).expect("walk settings serialize")
        }
    }
}

/// Progress display: a bar on a terminal, `tracing` lines otherwise.
pub(super) struct Progress {
    bar: Option<indicatif::ProgressBar>,
}

impl Progress {
    pub(super) fn new(total: u64, at: u64) -> Progress {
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

    pub(super) fn update(&self, session: &Session) {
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

    pub(super) fn finish(&self) {
        if let Some(bar) = &self.bar {
            bar.finish();
        }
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
/// each the walks simulated until then, tuning included, or null; with `gp.restart`, also
/// `restarts`, the number of restarts.
pub fn milestones(session: &Session) -> serde_json::Value {
    let best = |s: &GenerationStats, k: &str| s.best_scores.get(k).copied().unwrap_or(f64::NAN);
    // A walk with the fading balance aid (`problem.horizon.assist`) is no milestone.
    let unaided = |s: &GenerationStats| !s.best_scores.contains_key(score::AIDED);
    let eight = walks_until(session, |s| {
        unaided(s) && best(s, score::STEPS) >= 8.0 && best(s, score::DISTANCE) >= 4.0
    });
    let twenty = walks_until(session, |s| {
        unaided(s)
            && best(s, score::TIME) >= 20.0 - 1e-9
            && best(s, score::FELL) == 0.0
            && best(s, score::DIVERGED) == 0.0
    });
    let mut m = serde_json::json!({
        "generation": session.engine.state().generation,
        "walks_total": session.engine.state().evaluations_done,
        "walks_to_8_steps": eight,
        "walks_to_20_s": twenty,
    });
    // With restarts on (`gp.restart`): how many the run made (other runs' files unchanged).
    if session.config.gp.restart.is_some() {
        m["restarts"] = session.engine.restarts().0.into();
    }
    m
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
