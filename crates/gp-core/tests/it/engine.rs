//! Whole-run properties of the engine: determinism, exact resume, thread-count independence,
//! checkpoint integrity, frozen positions, termination.

use gp_core::checkpoint::{CheckpointProblem, FORMAT_VERSION};
use gp_core::{
    Adjust, Checkpoint, Engine, EngineError, Evaluation, Evaluator, Func, GpConfig, Group,
    PrimitiveSet, RayonEvaluator, Selection, SerialEvaluator, Termination, Tree,
};
use std::sync::Arc;

/// Three positions over two shared variables; position 2 may not read `b`.
fn prims() -> Vec<PrimitiveSet> {
    let base = PrimitiveSet::new(
        vec!["a".into(), "b".into()],
        vec![Func::Add, Func::Sub, Func::Mul, Func::H, Func::K],
        Some((-1.0, 1.0)),
    );
    let mut restricted = base.clone();
    restricted.terminal_weights = vec![1.0, 0.0, 1.0];
    vec![base.clone(), base, restricted]
}

/// A toy group problem: position k should compute (k + 1) * a * b - a. Higher is better.
fn toy(group: &Group) -> Evaluation {
    let mut err = 0.0;
    for i in 0..6 {
        let a = i as f64 * 0.4 - 1.0;
        let b = 0.5 - i as f64 * 0.3;
        for (k, t) in group.trees.iter().enumerate() {
            let want = (k as f64 + 1.0) * a * b - a;
            err += (t.eval(&[a, b]) - want).abs();
        }
    }
    let size = group.total_nodes() as f64;
    Evaluation::new(-err)
        .with_success(err < 1e-9)
        .with_score("error", err)
        .with_score("size", size)
}

fn config() -> GpConfig {
    GpConfig {
        population_size: 60,
        generations: 8,
        max_depth: 8,
        init_depth_max: 4,
        stop_on_success: false,
        ..GpConfig::default()
    }
}

fn assert_same(a: &Engine, b: &Engine) {
    let (sa, sb) = (a.state(), b.state());
    assert_eq!(sa.generation, sb.generation);
    assert_eq!(sa.population.len(), sb.population.len());
    for (i, (x, y)) in sa.population.iter().zip(&sb.population).enumerate() {
        assert!(x.bit_eq(y), "group {i} differs");
    }
    for (x, y) in sa.evaluations.iter().zip(&sb.evaluations) {
        assert_eq!(x.fitness.to_bits(), y.fitness.to_bits());
        assert_eq!(x.success, y.success);
    }
    let lines = |e: &Engine| -> Vec<String> {
        e.state().history.iter().map(|s| s.to_json_line()).collect()
    };
    assert_eq!(lines(a), lines(b));
    let (ba, bb) = (sa.best.as_ref().unwrap(), sb.best.as_ref().unwrap());
    assert!(ba.group.bit_eq(&bb.group));
    assert_eq!(
        ba.evaluation.fitness.to_bits(),
        bb.evaluation.fitness.to_bits()
    );
    assert_eq!(sa.evaluations_done, sb.evaluations_done);
}

/// A rayon pool of `threads` threads.
fn pool(threads: usize) -> Arc<rayon::ThreadPool> {
    Arc::new(
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap(),
    )
}

fn run_to_end(config: GpConfig, seed: u64) -> Engine {
    let mut e = Engine::new(config, prims(), seed).unwrap();
    let t = e.run(&mut SerialEvaluator(toy)).unwrap();
    assert_eq!(t, Termination::GenerationLimit);
    e
}

#[test]
fn same_seed_gives_bit_identical_runs() {
    let a = run_to_end(config(), 5);
    let b = run_to_end(config(), 5);
    assert_same(&a, &b);
    assert_eq!(a.state().generation, 8);
    assert_eq!(a.state().history.len(), 9);
    // The run actually evolved something, and a different seed gives a different run.
    let h = &a.state().history;
    assert!(
        h[8].best_fitness > h[0].best_fitness,
        "no progress: {:?}",
        h[8]
    );
    let c = run_to_end(config(), 6);
    assert!(!c.state().population[0].bit_eq(&a.state().population[0]));
    // Every tree respects the limits and its primitive set.
    let ps = prims();
    for g in &a.state().population {
        for (k, t) in g.trees.iter().enumerate() {
            t.validate(ps[k].num_vars()).unwrap();
            assert!(t.depth() <= 8);
            if k == 2 {
                assert!(t
                    .nodes()
                    .iter()
                    .all(|n| n.kind != gp_core::NodeKind::Var(1)));
            }
        }
    }
}

#[test]
fn resume_from_checkpoint_equals_uninterrupted_run() {
    let full = run_to_end(config(), 9);
    let dir = std::env::temp_dir().join(format!("gp-core-resume-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("run.ckpt");
    let mut first = Engine::new(config(), prims(), 9).unwrap();
    let mut ev = SerialEvaluator(toy);
    first.init(&mut ev).unwrap();
    for _ in 0..3 {
        first.step(&mut ev).unwrap();
    }
    first.checkpoint().save(&path).unwrap();
    drop(first);
    let loaded = Checkpoint::load(&path).unwrap();
    let mut resumed = Engine::from_checkpoint(loaded).unwrap();
    assert_eq!(resumed.state().generation, 3);
    assert_eq!(resumed.run(&mut ev).unwrap(), Termination::GenerationLimit);
    assert_same(&full, &resumed);
    // No temporary file is left next to the checkpoint.
    let names: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(names, vec![std::ffi::OsString::from("run.ckpt")]);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn thread_count_does_not_change_the_run() {
    let run = |threads| {
        let pool = pool(threads);
        let mut e = Engine::new(config(), prims(), 13).unwrap();
        e.run(&mut RayonEvaluator::with_pool(toy, pool)).unwrap();
        e
    };
    let one = run(1);
    let two = run(2);
    assert_same(&one, &two);
    assert_same(&one, &run_to_end(config(), 13));
}

/// Adaptive terminal selection: the weights move toward the terminals the best groups express
/// (the toy's targets all read both variables, position 2 only `a`), a weight of 0 stays 0,
/// every generation logs the largest weights, and the run is the same resumed from a
/// checkpoint and on 2 threads.
#[test]
fn adaptive_terminal_weights_are_logged_checkpointed_and_thread_independent() {
    let cfg = GpConfig {
        adaptive_terminals: Some(gp_core::adaptive::AdaptiveTerminals {
            top: 10,
            rate: 0.5,
            floor: 0.1,
        }),
        ..config()
    };
    let full = run_to_end(cfg.clone(), 21);
    let weights = |e: &Engine| -> Vec<Vec<u64>> {
        e.primitive_sets()
            .iter()
            .map(|p| p.terminal_weights.iter().map(|w| w.to_bits()).collect())
            .collect()
    };
    assert_ne!(
        weights(&full),
        weights(&Engine::new(cfg.clone(), prims(), 21).unwrap())
    );
    assert_eq!(full.primitive_sets()[2].terminal_weights[1], 0.0);
    for s in &full.state().history {
        let top = s.terminal_weights_top.as_ref().expect("logged");
        assert_eq!(top.len(), 2, "two variables");
        assert!(top[0].1 >= top[1].1);
        assert!(s.to_json_line().contains("\"terminal_weights_top\":[["));
    }
    let mut first = Engine::new(cfg.clone(), prims(), 21).unwrap();
    let mut ev = SerialEvaluator(toy);
    first.init(&mut ev).unwrap();
    first.step(&mut ev).unwrap();
    let bytes = first.checkpoint().to_bytes().unwrap();
    drop(first);
    let mut resumed = Engine::from_checkpoint(Checkpoint::from_bytes(&bytes).unwrap()).unwrap();
    resumed.run(&mut ev).unwrap();
    assert_same(&full, &resumed);
    assert_eq!(weights(&full), weights(&resumed));
    let pool = pool(2);
    let mut two = Engine::new(cfg, prims(), 21).unwrap();
    two.run(&mut RayonEvaluator::with_pool(toy, pool)).unwrap();
    assert_same(&full, &two);
    assert_eq!(weights(&full), weights(&two));
    // Without the option nothing is logged and the weights stay as given.
    let plain = run_to_end(config(), 21);
    assert!(plain.state().history[0].terminal_weights_top.is_none());
    assert_eq!(
        weights(&plain),
        weights(&Engine::new(config(), prims(), 21).unwrap())
    );
}

/// A run of `cfg` from `seed` on `cases` fitness cases with `ev`; with `cut`, checkpointed after
/// that generation and resumed from the bytes.
fn run_cases(
    cfg: &GpConfig,
    seed: u64,
    cases: usize,
    mut ev: impl Evaluator,
    cut: Option<u64>,
) -> Engine {
    let mut e = Engine::new(cfg.clone(), prims(), seed).unwrap();
    e.set_cases(cases).unwrap();
    e.init(&mut ev).unwrap();
    if let Some(g) = cut {
        while e.state().generation < g {
            e.step(&mut ev).unwrap();
        }
        let bytes = e.checkpoint().to_bytes().unwrap();
        e = Engine::from_checkpoint(Checkpoint::from_bytes(&bytes).unwrap()).unwrap();
    }
    e.run(&mut ev).unwrap();
    e
}

/// Lexicase over 3 fitness cases: every case is a job of its own (the evaluator sees
/// `Batch::cases`), every case counts in the evaluations, `Evaluation::cases` holds each case's
/// fitness with `fitness` case 0's, and the run is the same on 2 threads and resumed.
#[test]
fn lexicase_over_cases_counts_every_case_and_is_reproducible() {
    let cfg = GpConfig {
        selection: Selection::Lexicase {
            epsilon: None,
            over: Vec::new(),
        },
        memetic: Some(gp_core::memetic::MemeticConfig {
            groups: 1,
            generations: 1,
            population: 2,
            ..Default::default()
        }),
        ..config()
    };
    // Case c scales the toy's inputs by (1 + c / 2).
    let job = |b: &gp_core::Batch<'_>, i: usize| {
        let scale = 1.0 + f64::from(b.case(i)) / 2.0;
        let mut err = 0.0;
        for j in 0..6 {
            let a = (j as f64 * 0.4 - 1.0) * scale;
            let x = (0.5 - j as f64 * 0.3) * scale;
            for (k, t) in b.groups[i].trees.iter().enumerate() {
                err += (t.eval(&[a, x]) - ((k as f64 + 1.0) * a * x - a)).abs();
            }
        }
        Evaluation::new(-err).with_score("case", f64::from(b.case(i)))
    };
    let run = |threads: usize, cut: Option<u64>| {
        let pool = pool(threads);
        run_cases(&cfg, 17, 3, RayonEvaluator::per_job(job, Some(pool)), cut)
    };
    let one = run(1, None);
    let s = one.state();
    assert_eq!(s.cases, 3);
    for e in &s.evaluations {
        assert_eq!(e.cases.len(), 3);
        assert_eq!(e.cases[0].to_bits(), e.fitness.to_bits());
        assert_eq!(e.scores["case"], 0.0, "fitness and scores are case 0's");
    }
    assert!(s.evaluations.iter().any(|e| e.cases[1] != e.cases[0]));
    let h = &s.history;
    assert_eq!(
        h[0].evaluated,
        3 * 60,
        "every case of generation 0 is a walk"
    );
    let total: u64 = h
        .iter()
        .map(|g| (g.evaluated + g.tuning_evaluated) as u64)
        .sum();
    assert_eq!(s.evaluations_done, total);
    assert!(h.iter().all(|g| g.tuning_evaluated % 3 == 0));
    assert_same(&one, &run(2, None));
    assert_same(&one, &run(1, Some(3)));
    // A damaged case count in a checkpoint is refused.
    let mut ck = one.checkpoint();
    ck.state.cases = 0;
    assert!(matches!(
        Engine::from_checkpoint(ck),
        Err(EngineError::Inconsistent(_))
    ));
    let mut e = Engine::new(cfg, prims(), 17).unwrap();
    assert!(e.set_cases(0).is_err());
    assert!(e.set_cases(gp_core::engine::MAX_CASES + 1).is_err());
    e.init(&mut SerialEvaluator(toy)).unwrap();
    assert!(matches!(
        e.set_cases(2),
        Err(EngineError::AlreadyInitialised)
    ));
}

/// `case_fitness = min`: a group's evaluation is its worst case's (fitness and scores), with
/// NaN below every number, and the run is the same resumed from a checkpoint (the choice
/// travels in the checkpoint's config).
#[test]
fn min_case_fitness_takes_the_worst_case() {
    let cfg = GpConfig {
        selection: Selection::Tournament { size: 3 },
        case_fitness: gp_core::CaseFitness::Min,
        ..config()
    };
    // Case 1 costs 2 more than case 0; case 2 is NaN for groups whose first tree is a leaf.
    let job = |b: &gp_core::Batch<'_>, i: usize| {
        let t = &b.groups[i].trees[0];
        let base = -(t.len() as f64);
        let f = match b.case(i) {
            0 => base,
            1 => base - 2.0,
            _ if t.len() == 1 => f64::NAN,
            _ => base + 1.0,
        };
        Evaluation::new(f).with_score("case", f64::from(b.case(i)))
    };
    let run = |cut: Option<u64>| run_cases(&cfg, 5, 3, RayonEvaluator::per_job(job, None), cut);
    let one = run(None);
    let mut leaves = 0;
    for e in &one.state().evaluations {
        assert_eq!(e.cases.len(), 3);
        if e.cases[2].is_nan() {
            leaves += 1;
            assert!(e.fitness.is_nan());
            assert_eq!(e.scores["case"], 2.0, "the NaN case is the worst");
        } else {
            assert_eq!(e.fitness.to_bits(), e.cases[1].to_bits());
            assert_eq!(e.scores["case"], 1.0, "scores are the worst case's");
        }
    }
    assert!(leaves < one.state().evaluations.len());
    assert_same(&one, &run(Some(2)));
}

/// `case_top`: only the best groups walk the other cases, until the `case_top` best are all
/// checked (their evaluation the worst case's, every case's fitness in `cases`); the others
/// walked case 0 only (no `cases`). Every walk is counted, fewer than with every group on
/// every case, and the run is the same on 2 threads and resumed.
#[test]
fn case_top_checks_only_the_best_on_every_case() {
    use std::sync::atomic::{AtomicUsize, Ordering};
    let k = 5;
    let cfg = GpConfig {
        selection: Selection::Tournament { size: 3 },
        case_fitness: gp_core::CaseFitness::Min,
        case_top: Some(k),
        elitism: 2,
        memetic: Some(gp_core::memetic::MemeticConfig {
            groups: 1,
            generations: 1,
            population: 2,
            explore: 10,
            ..Default::default()
        }),
        ..config()
    };
    // Case 1 costs 3 more for groups whose second tree has an odd size ("fragile" ones).
    let walks = AtomicUsize::new(0);
    let job = |b: &gp_core::Batch<'_>, i: usize| {
        walks.fetch_add(1, Ordering::Relaxed);
        let g = b.groups[i];
        let base = -(g.trees[0].len() as f64);
        let f = match b.case(i) {
            0 => base,
            _ if g.trees[1].len() % 2 == 1 => base - 3.0,
            _ => base,
        };
        Evaluation::new(f)
    };
    let run = |threads: usize, cut: Option<u64>| {
        let pool = pool(threads);
        run_cases(&cfg, 6, 2, RayonEvaluator::per_job(&job, Some(pool)), cut)
    };
    let one = run(1, None);
    let counted = walks.swap(0, Ordering::Relaxed) as u64;
    let s = one.state();
    assert_eq!(s.evaluations_done, counted, "every walk is counted");
    assert!(
        s.history.iter().any(|g| g.tuning_evaluated > 0),
        "tuning ran"
    );
    let fitness: Vec<f64> = s.evaluations.iter().map(|e| e.fitness).collect();
    let order = gp_core::select::rank_order(&fitness);
    for (r, &i) in order.iter().enumerate() {
        let e = &s.evaluations[i as usize];
        if r < k {
            assert_eq!(e.cases.len(), 2, "rank {r} is checked");
            assert_eq!(e.fitness, e.cases[0].min(e.cases[1]));
        }
    }
    assert!(s.evaluations.iter().any(|e| e.cases.is_empty()));
    let best = s.best.as_ref().unwrap();
    assert_eq!(best.evaluation.cases.len(), 2, "the best so far is checked");
    let every = GpConfig {
        case_top: None,
        ..cfg.clone()
    };
    let e = run_cases(&every, 6, 2, RayonEvaluator::per_job(&job, None), None);
    let all = walks.swap(0, Ordering::Relaxed) as u64;
    assert!(
        counted * 3 < all * 2,
        "{counted} walks checking the best, {all} walking all"
    );
    // Generation 0 tunes as many candidates in both runs (the same memetic settings); walking
    // every case, each is 2 walks. With case_top the best group's (checked) walk 2 and the
    // explore groups' (most of them unchecked) 1.
    let tuned = |e: &Engine| e.state().history[0].tuning_evaluated;
    let candidates = tuned(&e) / 2;
    assert!(
        candidates < tuned(&one) && tuned(&one) < tuned(&e),
        "{candidates} candidates: {} tuning walks with case_top, {} walking all",
        tuned(&one),
        tuned(&e)
    );
    assert_same(&one, &run(2, None));
    walks.store(0, Ordering::Relaxed);
    assert_same(&one, &run(2, Some(3)));
    // Bad settings are named.
    for bad in [
        GpConfig {
            case_top: Some(0),
            ..cfg.clone()
        },
        GpConfig {
            case_fitness: gp_core::CaseFitness::First,
            ..cfg.clone()
        },
        GpConfig {
            elitism: k + 1,
            ..cfg.clone()
        },
    ] {
        let Err(e) = Engine::new(bad, prims(), 1) else {
            panic!("an invalid config");
        };
        assert!(e.to_string().contains("case_top"), "{e}");
    }
}

/// After the horizon changes, copied groups (elites, reproduction) are evaluated again at the
/// new horizon instead of keeping an evaluation made at the old one; at an unchanged horizon
/// they are reused.
#[test]
fn a_new_horizon_evaluates_copies_again() {
    let cfg = GpConfig {
        elitism: 2,
        crossover_prob: 0.7,
        reproduction_prob: 0.2,
        ..config()
    };
    let mut ev = SerialEvaluator(toy);
    let mut e = Engine::new(cfg.clone(), prims(), 9).unwrap();
    e.set_horizon(Some(1.0));
    e.init(&mut ev).unwrap();
    let reused = |e: &Engine| cfg.population_size - e.state().history.last().unwrap().evaluated;
    e.step(&mut ev).unwrap();
    assert!(reused(&e) >= 2, "elites reused at the same horizon");
    e.set_horizon(Some(2.0));
    e.step(&mut ev).unwrap();
    assert_eq!(reused(&e), 0, "every group walks at the new horizon");
    e.step(&mut ev).unwrap();
    assert!(reused(&e) >= 2);
}

/// Lexicase over named objectives (`over`): the objectives reach selection (over tree size
/// alone the trees grow far beyond those of selection over the fitness alone), and a run with
/// them is the same on 2 threads and resumed from a checkpoint (the objective list round trips
/// through the checkpoint's configuration).
#[test]
fn lexicase_over_objectives_selects_on_them_and_is_reproducible() {
    let with = |over: &[&str]| GpConfig {
        selection: Selection::Lexicase {
            epsilon: None,
            over: over.iter().map(|s| s.to_string()).collect(),
        },
        ..config()
    };
    let size = run_to_end(with(&["size"]), 4);
    let fit = run_to_end(with(&["fitness"]), 4);
    let last = |e: &Engine| -> f64 {
        let p = &e.state().history.last().unwrap().positions;
        p.iter().map(|p| p.mean_size).sum::<f64>() / p.len() as f64
    };
    assert!(
        last(&size) > 2.0 * last(&fit),
        "mean size {} over size, {} over fitness",
        last(&size),
        last(&fit)
    );
    let cfg = with(&["fitness", "size"]);
    let job = |b: &gp_core::Batch<'_>, i: usize| toy(b.groups[i]);
    let run = |threads: usize, cut: Option<u64>| {
        let pool = pool(threads);
        run_cases(&cfg, 9, 1, RayonEvaluator::per_job(job, Some(pool)), cut)
    };
    let one = run(1, None);
    assert_same(&one, &run(2, None));
    assert_same(&one, &run(2, Some(3)));
    assert_same(&one, &run_to_end(cfg.clone(), 9));
}

#[test]
fn every_selection_method_runs_deterministically() {
    let methods = [
        Selection::OverselectLilgp {
            cutoff: None,
            proportion: 0.8,
        },
        Selection::Tournament { size: 4 },
        Selection::Proportionate,
        Selection::Lexicase {
            epsilon: None,
            over: Vec::new(),
        },
        Selection::Lexicase {
            epsilon: None,
            over: vec!["fitness".into(), "size".into()],
        },
    ];
    for selection in methods {
        let c = GpConfig {
            selection,
            adjust: Adjust::InverseError,
            elitism: 2,
            ..config()
        };
        let a = run_to_end(c.clone(), 3);
        let b = run_to_end(c, 3);
        assert_same(&a, &b);
        // With elitism the best fitness never decreases.
        let h = &a.state().history;
        assert!(h.windows(2).all(|w| w[1].best_fitness >= w[0].best_fitness));
    }
}

#[test]
fn copies_reuse_evaluations_only_when_asked() {
    let reuse = run_to_end(config(), 21);
    let fresh = run_to_end(
        GpConfig {
            reuse_copied_evaluations: false,
            ..config()
        },
        21,
    );
    // Same run either way (the toy problem is deterministic), fewer evaluations with reuse.
    for (x, y) in reuse
        .state()
        .population
        .iter()
        .zip(&fresh.state().population)
    {
        assert!(x.bit_eq(y));
    }
    assert_eq!(fresh.state().evaluations_done, 60 * 9);
    assert!(reuse.state().evaluations_done < fresh.state().evaluations_done);
}

#[test]
fn frozen_positions_never_change() {
    let fixed = Tree::from_prefix(&[
        gp_core::NodeKind::Func(Func::Mul),
        gp_core::NodeKind::Var(0),
        gp_core::NodeKind::Const(0.25),
    ])
    .unwrap();
    let mut e = Engine::new(config(), prims(), 4).unwrap();
    e.freeze(1, fixed.clone()).unwrap();
    assert!(matches!(
        e.freeze(7, fixed.clone()),
        Err(EngineError::BadFrozen { position: 7, .. })
    ));
    e.run(&mut SerialEvaluator(toy)).unwrap();
    assert!(e
        .state()
        .population
        .iter()
        .all(|g| g.trees[1].bit_eq(&fixed)));
    assert!(e
        .state()
        .population
        .iter()
        .any(|g| !g.trees[0].bit_eq(&e.state().population[0].trees[0])));
    assert!(matches!(
        e.freeze(1, fixed),
        Err(EngineError::AlreadyInitialised)
    ));
}

/// `max_evaluations` stops the run at the first generation boundary where the evaluations so
/// far reach it (60 in generation 0, then up to 60 per generation).
#[test]
fn the_evaluation_budget_stops_the_run() {
    let cfg = GpConfig {
        max_evaluations: Some(100),
        ..config()
    };
    let mut e = Engine::new(cfg, prims(), 4).unwrap();
    assert_eq!(
        e.run(&mut SerialEvaluator(toy)).unwrap(),
        Termination::EvaluationLimit
    );
    let s = e.state();
    assert!(
        s.evaluations_done >= 100 && s.generation < 8,
        "{}",
        s.evaluations_done
    );
    let before = s.history[s.history.len() - 2].evaluations_total;
    assert!(
        before < 100,
        "it stopped at the first boundary past the budget"
    );
    let bad = GpConfig {
        max_evaluations: Some(0),
        ..config()
    };
    assert_eq!(bad.validate().unwrap_err().field, "max_evaluations");
}

#[test]
fn success_and_fitness_target_stop_the_run() {
    // Success as soon as any group has a tree of more than 20 nodes at position 0.
    let big =
        |g: &Group| Evaluation::new(g.trees[0].len() as f64).with_success(g.trees[0].len() > 20);
    let mut e = Engine::new(
        GpConfig {
            stop_on_success: true,
            ..config()
        },
        prims(),
        1,
    )
    .unwrap();
    assert_eq!(
        e.run(&mut SerialEvaluator(big)).unwrap(),
        Termination::Success
    );
    assert!(e.state().history.last().unwrap().successes > 0);
    // Stop as soon as the best fitness reaches what a reference run had by generation 3.
    let reference = run_to_end(config(), 1);
    let target = reference.state().history[3].best_fitness;
    let c = GpConfig {
        fitness_target: Some(target),
        ..config()
    };
    let mut e = Engine::new(c, prims(), 1).unwrap();
    assert_eq!(
        e.run(&mut SerialEvaluator(toy)).unwrap(),
        Termination::FitnessTarget
    );
    assert!(e.state().generation <= 3);
    assert!(e.state().best.as_ref().unwrap().evaluation.fitness >= target);
    assert!(
        target > reference.state().history[0].best_fitness,
        "target reached trivially"
    );
}

#[test]
fn evaluator_returning_wrong_count_is_an_error_and_leaves_state() {
    struct Short;
    impl gp_core::Evaluator for Short {
        fn evaluate(
            &mut self,
            b: &gp_core::Batch<'_>,
        ) -> Result<Vec<Evaluation>, gp_core::EvalError> {
            Ok(vec![Evaluation::new(0.0); b.groups.len().saturating_sub(1)])
        }
    }
    let mut e = Engine::new(config(), prims(), 1).unwrap();
    assert!(matches!(
        e.step(&mut Short),
        Err(EngineError::NotInitialised)
    ));
    assert!(matches!(
        e.init(&mut Short),
        Err(EngineError::WrongCount {
            expected: 60,
            got: 59
        })
    ));
    assert!(!e.is_initialised());
}

/// Found by fuzzing (fuzz/, target checkpoint): `from_checkpoint` validated the population's
/// trees but not the best group's or the frozen ones, so a damaged checkpoint whose checksum
/// fits resumed with a tree whose node sizes lie.
#[test]
fn resume_refuses_invalid_best_and_frozen_trees() {
    let mut e = Engine::new(config(), prims(), 2).unwrap();
    e.init(&mut SerialEvaluator(toy)).unwrap();
    let ck = e.checkpoint();
    assert!(Engine::from_checkpoint(ck.clone()).is_ok());
    // A tree of three nodes whose root claims one: `(+ x y)` with size 1.
    let mut bad_tree = serde_json::to_value(&ck.state.population[0].trees[0]).unwrap();
    let broken = serde_json::json!({ "nodes": [
        { "kind": { "Func": "Add" }, "size": 1 },
        { "kind": { "Var": 0 }, "size": 1 },
        { "kind": { "Var": 0 }, "size": 1 },
    ] });
    bad_tree["nodes"] = broken["nodes"].clone();
    let bad_tree: gp_core::Tree = serde_json::from_value(bad_tree).unwrap();

    let mut best = ck.clone();
    best.state.best.as_mut().unwrap().group.trees[0] = bad_tree.clone();
    let Err(err) = Engine::from_checkpoint(best) else {
        panic!("best: accepted")
    };
    let err = err.to_string();
    assert!(err.contains("best group position 0"), "{err}");

    let mut frozen = ck.clone();
    frozen.state.frozen[1] = Some(bad_tree);
    let Err(err) = Engine::from_checkpoint(frozen) else {
        panic!("frozen: accepted")
    };
    let err = err.to_string();
    assert!(err.contains("frozen tree of position 1"), "{err}");
}

/// Found by fuzzing (fuzz/, target checkpoint): a string length prefix of 892 MB in a payload
/// whose checksum fits made bincode allocate 892 MB before finding the bytes missing (and abort
/// where memory is short). The decoder now refuses text beyond `MAX_TEXT_BYTES`.
#[test]
fn a_huge_string_length_is_refused_without_allocating_it() {
    use gp_core::checkpoint::{fnv1a64, MAGIC, MAX_TEXT_BYTES};
    // The payload starts with the config's JSON text: a string with a varint length prefix
    // (0xfd: u64 follows).
    let mut payload = vec![0xfd];
    payload.extend_from_slice(&(4 * MAX_TEXT_BYTES as u64).to_le_bytes());
    payload.extend_from_slice(b"{}");
    let mut bytes = MAGIC.to_vec();
    bytes.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    bytes.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    bytes.extend_from_slice(&fnv1a64(&payload).to_le_bytes());
    bytes.extend_from_slice(&payload);
    let err = Checkpoint::from_bytes(&bytes).unwrap_err();
    assert!(matches!(err, CheckpointProblem::Encoding(_)), "{err}");
    assert!(err.to_string().contains("limit"), "{err}");
}

/// A 10-group engine after its initial generation.
fn initialised(seed: u64) -> Engine {
    let mut e = Engine::new(
        GpConfig {
            population_size: 10,
            ..config()
        },
        prims(),
        seed,
    )
    .unwrap();
    e.init(&mut SerialEvaluator(toy)).unwrap();
    e
}

#[test]
fn bad_checkpoints_give_typed_errors_naming_the_file() {
    let e = initialised(2);
    let bytes = e.checkpoint().to_bytes().unwrap();
    let back = Checkpoint::from_bytes(&bytes).unwrap();
    assert_eq!(back, e.checkpoint());

    let dir = std::env::temp_dir().join(format!("gp-core-bad-ckpt-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let check = |name: &str, data: &[u8], want: fn(&CheckpointProblem) -> bool| {
        let p = dir.join(name);
        std::fs::write(&p, data).unwrap();
        let err = Checkpoint::load(&p).unwrap_err();
        assert!(want(&err.problem), "{name}: {err}");
        assert!(err.to_string().contains(name), "{err}");
    };
    check("truncated.ckpt", &bytes[..bytes.len() - 7], |p| {
        matches!(p, CheckpointProblem::Truncated { .. })
    });
    check("header-only.ckpt", &bytes[..20], |p| {
        matches!(p, CheckpointProblem::Truncated { .. })
    });
    let mut flipped = bytes.clone();
    let mid = flipped.len() / 2;
    flipped[mid] ^= 0x10;
    check("flipped.ckpt", &flipped, |p| {
        matches!(p, CheckpointProblem::Checksum { .. })
    });
    let mut version = bytes.clone();
    version[16..20].copy_from_slice(&(FORMAT_VERSION + 1).to_le_bytes());
    check(
        "version.ckpt",
        &version,
        |p| matches!(p, CheckpointProblem::WrongVersion { found, .. } if *found == FORMAT_VERSION + 1),
    );
    check("other.ckpt", b"not a checkpoint at all, just text", |p| {
        matches!(p, CheckpointProblem::BadMagic)
    });
    let err = Checkpoint::load(&dir.join("missing.ckpt")).unwrap_err();
    assert!(matches!(err.problem, CheckpointProblem::Io(_)));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn initial_trees_are_unique_per_position() {
    let mut e = Engine::new(config(), prims(), 8).unwrap();
    e.init(&mut SerialEvaluator(toy)).unwrap();
    assert_eq!(e.state().init_duplicates, 0);
    let s = e.last_stats().unwrap();
    for p in &s.positions {
        assert_eq!(p.distinct, 1.0);
        assert!(p.max_depth <= 4);
    }
    assert_eq!(s.distinct_groups, 1.0);
}

#[test]
fn nan_and_infinite_fitness_do_not_break_the_run() {
    // Every group scores NaN or minus infinity except a few; selection must still work.
    let odd = |g: &Group| {
        let n = g.total_nodes();
        Evaluation::new(match n % 3 {
            0 => f64::NAN,
            1 => f64::NEG_INFINITY,
            _ => n as f64,
        })
    };
    for selection in [
        Selection::default(),
        Selection::OverselectLilgp {
            cutoff: None,
            proportion: 0.8,
        },
        Selection::Proportionate,
        Selection::Tournament { size: 2 },
    ] {
        let mut e = Engine::new(
            GpConfig {
                selection,
                ..config()
            },
            prims(),
            3,
        )
        .unwrap();
        assert_eq!(
            e.run(&mut SerialEvaluator(odd)).unwrap(),
            Termination::GenerationLimit
        );
        let best = e.state().best.as_ref().unwrap();
        assert!(best.evaluation.fitness.is_finite());
        let all_nan = |_: &Group| Evaluation::new(f64::NAN);
        let mut e = Engine::new(config(), prims(), 3).unwrap();
        assert_eq!(
            e.run(&mut SerialEvaluator(all_nan)).unwrap(),
            Termination::GenerationLimit
        );
    }
}

#[test]
fn terminal_weights_can_change_between_generations() {
    let c = GpConfig {
        mutation_prob: 0.5,
        crossover_prob: 0.4,
        ..config()
    };
    let mut ev = SerialEvaluator(toy);
    let mut baseline = Engine::new(c.clone(), prims(), 5).unwrap();
    let mut e = Engine::new(c, prims(), 5).unwrap();
    baseline.init(&mut ev).unwrap();
    e.init(&mut ev).unwrap();
    // Only `b` may be drawn at position 0 from now on; the ERC and `a` may not.
    e.set_terminal_weights(0, vec![0.0, 1.0, 0.0]).unwrap();
    assert!(e.set_terminal_weights(0, vec![1.0]).is_err());
    assert!(e.set_terminal_weights(0, vec![-1.0, 1.0, 1.0]).is_err());
    assert!(e.set_terminal_weights(9, vec![1.0; 3]).is_err());
    assert_eq!(e.primitive_sets()[0].terminal_weights, vec![0.0, 1.0, 0.0]);
    for _ in 0..4 {
        e.step(&mut ev).unwrap();
        baseline.step(&mut ev).unwrap();
    }
    // Same seed and start: the only difference is which terminals mutation drew.
    assert!(
        count_b(&e) > count_b(&baseline),
        "mutation did not use the new weights"
    );
    // The weights travel with the checkpoint.
    let resumed = Engine::from_checkpoint(e.checkpoint()).unwrap();
    assert_eq!(
        resumed.primitive_sets()[0].terminal_weights,
        vec![0.0, 1.0, 0.0]
    );
}

fn count_b(e: &Engine) -> usize {
    e.state()
        .population
        .iter()
        .flat_map(|g| g.trees[0].nodes())
        .filter(|n| n.kind == gp_core::NodeKind::Var(1))
        .count()
}

#[test]
fn checkpoint_keeps_config_floats_bit_for_bit() {
    // Values whose shortest decimal form needs 17 digits, or is subnormal.
    // The last two are values serde_json's default (not float_roundtrip) parser reads back
    // one ulp off.
    let awkward: [f64; 7] = [
        0.1 + 0.2,
        1.0 / 3.0,
        2.225_073_858_507_201e-308,
        5e-324,
        0.123_456_789_012_345_68,
        0.981_845_338_734_477_7,
        0.438_515_440_131_815_65,
    ];
    for (i, &x) in awkward.iter().enumerate() {
        let c = GpConfig {
            grow_function_prob: x.min(1.0),
            internal_point_prob: 1.0 - x.min(1.0),
            fitness_target: Some(-x * 1e10),
            selection: Selection::OverselectLilgp {
                cutoff: Some(x.min(1.0)),
                proportion: 0.8,
            },
            ..config()
        };
        let e = Engine::new(c.clone(), prims(), i as u64).unwrap();
        let back = Checkpoint::from_bytes(&e.checkpoint().to_bytes().unwrap()).unwrap();
        let (a, b) = (
            serde_json::to_value(&c).unwrap(),
            serde_json::to_value(&back.config).unwrap(),
        );
        assert_eq!(a, b);
        assert_eq!(
            back.config.grow_function_prob.to_bits(),
            c.grow_function_prob.to_bits()
        );
        assert_eq!(
            back.config.internal_point_prob.to_bits(),
            c.internal_point_prob.to_bits()
        );
        assert_eq!(
            back.config.fitness_target.unwrap().to_bits(),
            c.fitness_target.unwrap().to_bits()
        );
    }
}

/// Issue 12: `checkpoint.bin` as a symbolic link is written through (its target replaced
/// atomically, the link kept), as every other output is.
#[cfg(unix)]
#[test]
fn checkpoint_save_follows_a_symbolic_link_and_keeps_it() {
    let e = initialised(3);
    let dir = std::env::temp_dir().join(format!("gp-core-ckpt-link-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(dir.join("store")).unwrap();
    let target = dir.join("store/real.bin");
    std::fs::write(&target, b"old").unwrap();
    let link = dir.join("checkpoint.bin");
    std::os::unix::fs::symlink("store/real.bin", &link).unwrap();
    e.checkpoint().save(&link).unwrap();
    assert!(std::fs::symlink_metadata(&link)
        .unwrap()
        .file_type()
        .is_symlink());
    assert_eq!(Checkpoint::load(&target).unwrap(), e.checkpoint());
    let leftovers: Vec<_> = std::fs::read_dir(dir.join("store"))
        .unwrap()
        .flatten()
        .collect();
    assert_eq!(leftovers.len(), 1, "no temporary file left");
    std::fs::remove_dir_all(&dir).unwrap();
}

/// The island model's breeding rules: an island's offspring come from its own members only,
/// each island keeps its own elites, and in a migration generation island `i` holds copies of
/// the best `migrants` of island `i - 1` right after its elites (and none otherwise).
#[test]
fn islands_breed_apart_and_migrate_along_a_ring() {
    use gp_core::engine::breed;
    use gp_core::islands::Islands;
    use gp_core::sexpr::parse;
    let names: Vec<String> = (0..4).map(|i| format!("x{i}")).collect();
    let ps = PrimitiveSet::new(names, vec![Func::Add, Func::Mul], None);
    // Island i (slots 10i..10i+10) reads only x_i; fitness rises with the slot within it.
    let shapes = [
        "{v}",
        "(+ {v} {v})",
        "(* {v} (+ {v} {v}))",
        "(+ (* {v} {v}) {v})",
    ];
    let mut parents = Vec::new();
    let mut fitness = Vec::new();
    for island in 0..4 {
        for j in 0..10 {
            let v = format!("x{island}");
            let text = shapes[j % shapes.len()].replace("{v}", &v);
            let t = parse(&text, &ps).unwrap();
            parents.push(Group::new(vec![t.clone(), t]));
            fitness.push((island * 100 + j) as f64);
        }
    }
    let cfg = GpConfig {
        population_size: 40,
        max_depth: 8,
        elitism: 1,
        crossover_prob: 0.9,
        reproduction_prob: 0.1,
        mutation_prob: 0.0,
        selection: Selection::Tournament { size: 3 },
        islands: Some(Islands {
            count: 4,
            every: 5,
            migrants: 2,
        }),
        ..GpConfig::default()
    };
    cfg.validate().unwrap();
    let reads = |g: &Group| -> Vec<usize> {
        let mut v: Vec<usize> = g
            .trees
            .iter()
            .flat_map(|t| t.nodes().iter())
            .filter_map(|n| match n.kind {
                gp_core::NodeKind::Var(i) => Some(i as usize),
                _ => None,
            })
            .collect();
        v.sort_unstable();
        v.dedup();
        v
    };
    let prims = [ps.clone(), ps];
    for generation in [4u64, 5] {
        let out = breed(
            &cfg,
            &prims,
            &[false, false],
            &parents,
            &fitness,
            77,
            generation,
        );
        assert_eq!(out.len(), 40);
        for island in 0..4 {
            let slots = &out[10 * island..10 * island + 10];
            // The elite: the island's best, slot 9.
            assert_eq!(slots[0].copy_of, Some(10 * island + 9));
            let from = (island + 3) % 4;
            let migrants = if generation == 5 { 2 } else { 0 };
            for (j, o) in slots.iter().enumerate() {
                if j >= 1 && j < 1 + migrants {
                    // The best two of the island before it, best first.
                    assert_eq!(o.copy_of, Some(10 * from + 10 - j), "gen {generation}");
                    assert_eq!(reads(&o.group), vec![from]);
                } else {
                    assert_eq!(reads(&o.group), vec![island], "gen {generation} slot {j}");
                    if let Some(p) = o.copy_of {
                        assert_eq!(p / 10, island);
                    }
                }
            }
        }
    }
    // Without islands the same parents mix across the whole population.
    let one = GpConfig {
        islands: None,
        ..cfg.clone()
    };
    let out = breed(&one, &prims, &[false, false], &parents, &fitness, 77, 4);
    assert!(out.iter().any(|o| reads(&o.group).len() > 1));
}

/// The run of `cfg` from `seed` to its end, after checking that it is the same run on 2 threads
/// and resumed from a checkpoint written after generation 3 (in a temporary folder named
/// after `tag`).
fn same_on_two_threads_and_resumed(cfg: &GpConfig, seed: u64, tag: &str) -> Engine {
    let full = run_to_end(cfg.clone(), seed);
    let mut two = Engine::new(cfg.clone(), prims(), seed).unwrap();
    two.run(&mut RayonEvaluator::with_pool(toy, pool(2)))
        .unwrap();
    assert_same(&full, &two);
    let dir = std::env::temp_dir().join(format!("gp-core-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("run.ckpt");
    let mut first = Engine::new(cfg.clone(), prims(), seed).unwrap();
    let mut ev = SerialEvaluator(toy);
    first.init(&mut ev).unwrap();
    for _ in 0..3 {
        first.step(&mut ev).unwrap();
    }
    first.checkpoint().save(&path).unwrap();
    let mut resumed = Engine::from_checkpoint(Checkpoint::load(&path).unwrap()).unwrap();
    assert_eq!(resumed.config(), cfg);
    resumed.run(&mut ev).unwrap();
    assert_same(&full, &resumed);
    std::fs::remove_dir_all(&dir).unwrap();
    full
}

/// `with` (a run with the option `what`) draws generation 0 as `plain` (the run without it)
/// does, and ends elsewhere.
fn same_start_other_end(plain: &Engine, with: &Engine, what: &str) {
    let line = |e: &Engine, g: usize| e.state().history[g].to_json_line();
    assert_eq!(
        line(plain, 0),
        line(with, 0),
        "generation 0 is drawn as without {what}"
    );
    assert_ne!(line(plain, 8), line(with, 8), "{what} changed nothing");
}

/// A run with islands is the same run on 1 and 2 threads, resumed from a checkpoint, and it is
/// a different run from the same seed without them.
#[test]
fn island_runs_are_reproducible_resumable_and_thread_independent() {
    let cfg = GpConfig {
        elitism: 1,
        islands: Some(gp_core::islands::Islands {
            count: 3,
            every: 2,
            migrants: 2,
        }),
        ..config()
    };
    let full = same_on_two_threads_and_resumed(&cfg, 21, "islands");
    let plain = run_to_end(
        GpConfig {
            islands: None,
            ..cfg
        },
        21,
    );
    same_start_other_end(&plain, &full, "islands");
}

/// Restarts (`gp.restart`): an attempt that spent `walks` walks with its next horizon below
/// `horizon` is replaced by a new random population walked at the first horizon; an attempt
/// that reached the horizon is kept; the rule is replayed from the history, so a run resumed
/// just before a restart is the uninterrupted run.
#[test]
fn restarts_replace_a_stalled_attempt_and_resume_exactly() {
    let cfg = GpConfig {
        elitism: 1,
        restart: Some(gp_core::Restart {
            walks: 100,
            horizon: Some(2.0),
            score: None,
        }),
        ..config()
    };
    let mut ev = SerialEvaluator(toy);
    let start = |cfg: &GpConfig| {
        let mut e = Engine::new(cfg.clone(), prims(), 31).unwrap();
        e.set_horizon(Some(1.0));
        e
    };
    // 60 walks in generation 0, up to 60 in each next (copies reuse their evaluation): after
    // generation 1 (over 100 walks) the attempt is due.
    let mut e = start(&cfg);
    e.init(&mut ev).unwrap();
    assert_eq!(e.restarts(), (0, false));
    e.step(&mut ev).unwrap();
    assert_eq!(e.restarts(), (0, true));
    e.set_horizon(Some(1.5)); // grown, but still below 2 s
    let dir = std::env::temp_dir().join(format!("gp-core-restart-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("run.ckpt");
    e.checkpoint().save(&path).unwrap();
    let bred = {
        let mut plain = start(&GpConfig {
            restart: None,
            ..cfg.clone()
        });
        plain.init(&mut ev).unwrap();
        plain.step(&mut ev).unwrap();
        plain.set_horizon(Some(1.5));
        plain.step(&mut ev).unwrap();
        plain.state().population.clone()
    };
    e.step(&mut ev).unwrap();
    let s = e.state();
    assert_eq!(s.horizon, Some(1.0), "a restart walks at the first horizon");
    assert_eq!(s.history[2].horizon, Some(1.0));
    assert_eq!(
        s.history[2].evaluated, 60,
        "every group of a restart is walked"
    );
    assert_eq!(e.restarts(), (1, false));
    // A new population: not the bred one, and the best elite of generation 1 is not carried.
    assert!(s.population.iter().zip(&bred).any(|(a, b)| !a.bit_eq(b)));
    assert!(s.best.as_ref().unwrap().generation <= 2);
    // The next attempt gets its own 100 walks: due again after generation 3.
    e.step(&mut ev).unwrap();
    assert_eq!(e.restarts(), (1, true));
    // Reaching the horizon in time keeps the attempt.
    e.set_horizon(Some(2.0));
    assert_eq!(e.restarts(), (1, false));
    e.set_horizon(Some(1.0));
    let full = {
        let mut f = e.clone();
        f.run(&mut ev).unwrap();
        f
    };
    assert!(full.restarts().0 >= 2);
    // Resumed from the checkpoint taken just before the first restart: the same run.
    let mut resumed = Engine::from_checkpoint(Checkpoint::load(&path).unwrap()).unwrap();
    assert_eq!(resumed.restarts(), (0, true));
    resumed.step(&mut ev).unwrap();
    resumed.step(&mut ev).unwrap();
    resumed.set_horizon(Some(2.0));
    resumed.set_horizon(Some(1.0));
    resumed.run(&mut ev).unwrap();
    assert_same(&full, &resumed);
    std::fs::remove_dir_all(&dir).unwrap();
    // A rule that never fires leaves the run as it is without one.
    let never = GpConfig {
        restart: Some(gp_core::Restart {
            walks: u64::MAX,
            horizon: Some(2.0),
            score: None,
        }),
        ..cfg.clone()
    };
    let plain = GpConfig {
        restart: None,
        ..cfg.clone()
    };
    let (mut a, mut b) = (start(&never), start(&plain));
    a.run(&mut ev).unwrap();
    b.run(&mut ev).unwrap();
    assert_same(&a, &b);
    // Bad rules name their field.
    for (r, field) in [
        (
            gp_core::Restart {
                walks: 0,
                horizon: Some(2.0),
                score: None,
            },
            "restart.walks",
        ),
        (
            gp_core::Restart {
                walks: 10,
                horizon: Some(f64::NAN),
                score: None,
            },
            "restart.horizon",
        ),
        (
            gp_core::Restart {
                walks: 10,
                horizon: Some(0.0),
                score: None,
            },
            "restart.horizon",
        ),
    ] {
        let bad = GpConfig {
            restart: Some(r),
            ..config()
        };
        assert_eq!(bad.validate().unwrap_err().field, field);
    }
}

/// A restart's score bar (`gp.restart.score`): with no horizon bar, an attempt whose best
/// groups never reached `min` of the score is abandoned once it spent `walks` walks, each new
/// attempt judged on its own generations; a bar every best reaches never fires (the run is
/// the one without a rule); a score no group reports counts as below; the checkpoint replays
/// the rule; bad bars name their field.
#[test]
fn a_score_bar_restarts_an_attempt_whose_best_stayed_below_it() {
    let rule = |name: &str, min: f64| GpConfig {
        elitism: 1,
        restart: Some(gp_core::Restart {
            walks: 100,
            horizon: None,
            score: Some(gp_core::RestartScore {
                name: name.to_string(),
                min,
            }),
        }),
        ..config()
    };
    let mut ev = SerialEvaluator(toy);
    // Below the bar (no group is that large): due after generation 1, as the horizon rule.
    let mut e = Engine::new(rule("size", 1e9), prims(), 31).unwrap();
    e.init(&mut ev).unwrap();
    assert_eq!(e.restarts(), (0, false));
    e.step(&mut ev).unwrap();
    assert_eq!(e.restarts(), (0, true));
    let resumed = Engine::from_checkpoint(e.checkpoint()).unwrap();
    assert_eq!(resumed.restarts(), (0, true));
    e.step(&mut ev).unwrap();
    assert_eq!(e.restarts(), (1, false));
    assert_eq!(e.state().history[2].evaluated, 60, "a new population");
    e.step(&mut ev).unwrap();
    assert_eq!(
        e.restarts(),
        (1, true),
        "the new attempt is judged on its own walks"
    );
    // A score no group reports is below any bar.
    let mut n = Engine::new(rule("no-such-score", -1e9), prims(), 31).unwrap();
    n.init(&mut ev).unwrap();
    n.step(&mut ev).unwrap();
    assert_eq!(n.restarts(), (0, true));
    // Reached (every group has size >= 1): never fires, the run without a rule.
    let (mut a, mut b) = (
        Engine::new(rule("size", 1.0), prims(), 31).unwrap(),
        Engine::new(
            GpConfig {
                restart: None,
                ..rule("size", 1.0)
            },
            prims(),
            31,
        )
        .unwrap(),
    );
    a.run(&mut ev).unwrap();
    b.run(&mut ev).unwrap();
    assert_eq!(a.restarts().0, 0);
    assert_same(&a, &b);
    // Bad bars.
    let bad = |r: gp_core::Restart| {
        GpConfig {
            restart: Some(r),
            ..config()
        }
        .validate()
        .unwrap_err()
        .field
    };
    let score = |name: &str, min: f64| {
        Some(gp_core::RestartScore {
            name: name.to_string(),
            min,
        })
    };
    let none = gp_core::Restart {
        walks: 10,
        horizon: None,
        score: None,
    };
    assert_eq!(bad(none.clone()), "restart");
    assert_eq!(
        bad(gp_core::Restart {
            score: score("size", f64::NAN),
            ..none.clone()
        }),
        "restart.score.min"
    );
    assert_eq!(
        bad(gp_core::Restart {
            score: score("", 1.0),
            ..none
        }),
        "restart.score.name"
    );
}

/// Niches (`gp.niches`): a grid over the toy's `error` and `size` scores. Each occupied cell's
/// best is copied into the next generation; the run is the same on 1 and 2 threads and resumed
/// from a checkpoint, and it differs from the same seed without niches after generation 0.
#[test]
fn niche_elites_survive_and_runs_are_reproducible_resumable_and_thread_independent() {
    use gp_core::niches::{elites, Axis, Niches};
    let niches = Niches {
        x: Axis {
            score: "error".into(),
            edges: vec![2.0, 4.0, 8.0],
            per_horizon: false,
        },
        y: Axis {
            score: "size".into(),
            edges: vec![5.0, 12.0],
            per_horizon: false,
        },
        parents: 0.3,
    };
    let cfg = GpConfig {
        elitism: 1,
        niches: Some(niches.clone()),
        ..config()
    };
    let mut e = Engine::new(cfg.clone(), prims(), 31).unwrap();
    let mut ev = SerialEvaluator(toy);
    e.init(&mut ev).unwrap();
    for _ in 0..3 {
        let before = e.state().clone();
        let fitness: Vec<f64> = before.evaluations.iter().map(|x| x.fitness).collect();
        let kept = elites(&fitness, &niches.cell_of(&before.evaluations, None));
        assert!(kept.len() >= 3, "the toy fills several cells: {kept:?}");
        e.step(&mut ev).unwrap();
        let after = e.state();
        for &i in &kept {
            assert!(
                after
                    .population
                    .iter()
                    .any(|g| g.bit_eq(&before.population[i])),
                "niche elite {i} was lost"
            );
        }
    }
    let full = same_on_two_threads_and_resumed(&cfg, 31, "niches");
    let plain = run_to_end(
        GpConfig {
            niches: None,
            ..cfg.clone()
        },
        31,
    );
    same_start_other_end(&plain, &full, "niches");
    // Niches and islands together are refused, naming the field.
    let both = GpConfig {
        islands: Some(gp_core::islands::Islands {
            count: 2,
            every: 2,
            migrants: 1,
        }),
        ..cfg
    };
    assert_eq!(both.validate().unwrap_err().field, "niches");
}
