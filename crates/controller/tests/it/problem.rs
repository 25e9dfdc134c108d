//! The walking problem and the compiled feedback: bit-identity with the tree interpreter,
//! determinism, NaN pass-through, construction errors and the scores. Walks are short (a
//! fraction of a second) so the tests stay fast.

use biped_sim::{simulate, Feedback, WalkConfig, Walker, ZeroFeedback};
use controller::{TapeFeedback, WalkProblem, WalkProblemError};
use gp_core::init::TreeBuilder;
use gp_core::rng::{stream, Purpose};
use gp_core::{Group, NodeKind, PrimitiveSet, Tree};
use rand::Rng;

fn short(seconds: f64) -> WalkConfig {
    WalkConfig {
        seconds,
        ..WalkConfig::default()
    }
}

fn random_group(prims: &[PrimitiveSet], seed: u64) -> Group {
    let mut rng = stream(seed, 0, 0, Purpose::INIT);
    Group::new(
        prims
            .iter()
            .map(|p| TreeBuilder::new(p, 0.6).grow(&mut rng, 6))
            .collect(),
    )
}

#[test]
fn tape_feedback_is_bit_identical_to_tree_eval() {
    let w = Walker::default_3d();
    let prims = WalkProblem::paper_primitives(&w, (-10.0, 10.0));
    let mut rng = stream(5, 0, 0, Purpose::EVAL);
    for seed in 0..40 {
        let g = random_group(&prims, seed);
        let mut fb = TapeFeedback::new(&g.trees);
        let mut out = vec![0.0; g.len()];
        for _ in 0..20 {
            // Ordinary values, with the odd special one a diverging body could produce.
            let sensors: Vec<f64> = (0..w.sensor_names().len())
                .map(|_| match rng.random_range(0..40) {
                    0 => f64::NAN,
                    1 => f64::INFINITY,
                    2 => -0.0,
                    _ => rng.random_range(-3.0..3.0),
                })
                .collect();
            fb.feedback(&sensors, &mut out).unwrap();
            for (t, o) in g.trees.iter().zip(&out) {
                assert_eq!(t.eval(&sensors).to_bits(), o.to_bits(), "seed {seed}");
            }
        }
    }
}

#[test]
fn nan_feedback_acts_as_no_feedback() {
    // biped-sim's sigmoid maps NaN to 0: a NaN network is the same walk as a zero one.
    let w = Walker::default_3d();
    let cfg = short(0.3);
    let nan = vec![Tree::leaf(NodeKind::Const(f64::NAN)); 12];
    let a = simulate(&w, &cfg, &mut TapeFeedback::new(&nan), None);
    let b = simulate(&w, &cfg, &mut ZeroFeedback, None);
    assert_eq!(a.end, b.end);
    assert_eq!(a.distance.to_bits(), b.distance.to_bits());
    assert_eq!(a.energy.to_bits(), b.energy.to_bits());
}

#[test]
fn evaluation_is_deterministic_across_calls_and_threads() {
    let w = Walker::default_3d();
    let prims = WalkProblem::paper_primitives(&w, (-1.0, 1.0));
    let problem = WalkProblem::new(w, short(0.4), prims).unwrap();
    let g = random_group(problem.primitive_sets(), 3);
    let first = problem.evaluate(&g);
    let again = problem.evaluate(&g);
    let threaded = std::thread::scope(|s| s.spawn(|| problem.evaluate(&g)).join().unwrap());
    for e in [&again, &threaded] {
        assert_eq!(first.fitness.to_bits(), e.fitness.to_bits());
        assert_eq!(first.scores.len(), e.scores.len());
        for (k, v) in &first.scores {
            assert_eq!(v.to_bits(), e.scores[k].to_bits(), "{k}");
        }
    }
    for key in [
        "distance",
        "steps",
        "time",
        "fell",
        "speed",
        "stride_period",
        "energy",
    ] {
        assert!(first.scores.contains_key(key), "{key}");
    }
    // The scores are the walk's measures.
    let r = problem.simulate_group(&g, None);
    assert_eq!(first.fitness.to_bits(), r.fitness.to_bits());
    assert_eq!(first.scores["distance"].to_bits(), r.distance.to_bits());
    assert_eq!(first.scores["time"], r.time);
    assert_eq!(first.scores["fell"], if r.fell { 1.0 } else { 0.0 });
}

#[test]
fn success_needs_the_configured_steps() {
    let w = Walker::default_3d();
    let prims = WalkProblem::paper_primitives(&w, (-1.0, 1.0));
    let zero = Group::new(vec![Tree::leaf(NodeKind::Const(0.0)); 12]);
    // 0.3 s is far too short for 8 steps.
    let p = WalkProblem::new(w.clone(), short(0.3), prims.clone()).unwrap();
    let e = p.evaluate(&zero);
    assert!(!e.success);
    assert!(e.scores["steps"] < 8.0);
    // With no step target there is no success either (0 = never stop on steps).
    let cfg = WalkConfig {
        stop_after_steps: 0,
        ..short(0.3)
    };
    assert!(
        !WalkProblem::new(w, cfg, prims)
            .unwrap()
            .evaluate(&zero)
            .success
    );
}

#[test]
fn a_group_that_does_not_fit_ends_the_walk_with_a_reason() {
    let w = Walker::default_3d();
    let prims = WalkProblem::paper_primitives(&w, (-1.0, 1.0));
    let p = WalkProblem::new(w, short(0.3), prims).unwrap();
    let eleven = Group::new(vec![Tree::leaf(NodeKind::Const(0.0)); 11]);
    let r = p.simulate_group(&eleven, None);
    assert_eq!(r.end.reason(), "diverged");
    assert!(
        r.end.detail().contains("output slice of length 11"),
        "{}",
        r.end
    );
    let far = Group::new(vec![Tree::leaf(NodeKind::Var(999)); 12]);
    let r = p.simulate_group(&far, None);
    assert!(r.end.detail().contains("at least 1000 inputs"), "{}", r.end);
}

#[test]
fn construction_checks_sets_and_config() {
    let w = Walker::default_3d();
    let prims = WalkProblem::paper_primitives(&w, (-1.0, 1.0));
    assert_eq!(prims.len(), 12);
    assert_eq!(prims[0].num_vars(), w.terminal_names().len());
    assert!(prims[0].terminals.contains(&gp_core::Terminal::Erc));
    let err = WalkProblem::new(w.clone(), short(1.0), prims[..11].to_vec()).unwrap_err();
    assert_eq!(
        err,
        WalkProblemError::WrongNumberOfSets {
            expected: 12,
            found: 11
        }
    );
    let mut renamed = prims.clone();
    let mut names = renamed[4].var_names.as_ref().clone();
    names[1] = "bogus".into();
    renamed[4].var_names = std::sync::Arc::new(names);
    let err = WalkProblem::new(w.clone(), short(1.0), renamed).unwrap_err();
    assert!(
        err.to_string().starts_with("primitive set 4:") && err.to_string().contains("`bogus`"),
        "{err}"
    );
    let err = WalkProblem::new(w, short(-1.0), prims).unwrap_err();
    assert!(
        matches!(err, WalkProblemError::Config(ref m) if m.field == "seconds"),
        "{err}"
    );
}

#[test]
fn problem_is_send_and_sync() {
    fn check<T: Send + Sync>() {}
    check::<WalkProblem>();
}

/// A diverged walk ranks below every walk that did not diverge (NaN fitness, which gp-core
/// ranks last), however far it went before: search must not profit from a simulator artefact.
/// With the option off, it keeps the objective's value.
#[test]
fn diverged_walks_rank_last() {
    let w = Walker::planar();
    let mut r = simulate(&w, &short(0.5), &mut ZeroFeedback, None);
    assert!(!r.diverged && r.fitness.is_finite());
    assert_eq!(controller::problem::ranked_fitness(&r, true), r.fitness);
    let honest = r.fitness;
    r.diverged = true;
    r.fitness = 1e9;
    let ranked = controller::problem::ranked_fitness(&r, true);
    assert!(ranked.is_nan());
    assert!(gp_core::select::rank_key(ranked) < gp_core::select::rank_key(-1e300));
    assert!(gp_core::select::rank_key(ranked) < gp_core::select::rank_key(honest));
    assert_eq!(controller::problem::ranked_fitness(&r, false), 1e9);
    assert_eq!(
        controller::problem::scores(&r)
            .iter()
            .find(|(k, _)| *k == "diverged")
            .unwrap()
            .1,
        1.0
    );
}

/// The growing horizon cuts a walk's time limit (never lengthens it), and the forward objective
/// scores the walk by its forward-step credit, time survived and distance.
#[test]
fn horizon_cuts_the_walk_and_the_forward_objective_scores_it() {
    let w = Walker::planar();
    let prims = WalkProblem::paper_primitives(&w, (-1.0, 1.0));
    let zero = Group::new(vec![Tree::leaf(NodeKind::Const(0.0)); prims.len()]);
    let cfg = WalkConfig {
        objective: biped_sim::Objective::Forward(biped_sim::ForwardWeights::default()),
        stop_after_steps: 0,
        ..short(1.0)
    };
    let p = WalkProblem::new(w.clone(), cfg.clone(), prims).unwrap();
    let cut = p.evaluate_at(&zero, Some(0.1));
    let whole = p.evaluate_at(&zero, None);
    let longer = p.evaluate_at(&zero, Some(5.0));
    assert!((cut.scores["time"] - 0.1).abs() < 1e-9, "{:?}", cut.scores);
    assert_eq!(
        whole, longer,
        "a horizon beyond walk.seconds changes nothing"
    );
    assert!(whole.scores["time"] > 0.2, "{:?}", whole.scores);
    // The forward objective's value, from the walk's own measures.
    let r = simulate(&w, &cfg, &mut ZeroFeedback, None);
    let fw = biped_sim::ForwardWeights::default();
    let t_credit = if r.fell { r.time } else { cfg.seconds };
    let expected_no_band =
        fw.step * r.forward_steps + fw.distance * r.distance + fw.time * t_credit;
    assert!(r.forward_steps <= f64::from(r.steps));
    if r.forward_steps < 2.0 {
        assert_eq!(r.fitness, expected_no_band);
    }
    assert_eq!(whole.fitness, r.fitness);
    assert_eq!(whole.scores["forward_steps"], r.forward_steps);
}

/// Controller files can read the extra sensor `r5` (the trunk orientation), which the GP's
/// terminal set (`paper_primitives`) does not offer.
#[test]
fn controller_files_read_r5_which_is_no_gp_terminal() {
    let w = biped_sim::Walker::planar();
    let mut text = String::from("f0 = (* -3.0 r5y)\n");
    for k in 1..12 {
        text.push_str(&format!("f{} = (* 0.0 gx)\n", 2 * k));
    }
    let c = controller::ctl::parse_ctl(&text, "r5.ctl", w.sensor_names(), 12).unwrap();
    assert_eq!(c.networks.len(), 12);
    let prims = controller::problem::WalkProblem::paper_primitives(&w, (-1.0, 1.0));
    assert!(!prims[0].var_names.iter().any(|n| n.starts_with("r5")));
    assert!(w.sensor_names().iter().any(|n| n == "dr5y"));
    // The walk reads the trunk pitch: the feedback is not zero, so the walk differs.
    let cfg = biped_sim::WalkConfig {
        seconds: 0.3,
        ..biped_sim::WalkConfig::default()
    };
    let r = biped_sim::simulate(
        &w,
        &cfg,
        &mut controller::TapeFeedback::new(&c.networks),
        None,
    );
    let zero = biped_sim::simulate(&w, &cfg, &mut biped_sim::ZeroFeedback, None);
    assert_ne!(r.distance.to_bits(), zero.distance.to_bits());
}

/// A symmetric group (7 trees) walks bit for bit as the ordinary 12-network controller file
/// written from its expansion: evaluate the group with symmetry, write `write_ctl` of the
/// networks, read the file back and evaluate it without symmetry.
#[test]
fn symmetric_group_walks_as_its_written_controller() {
    let w = Walker::default_3d();
    let prims = WalkProblem::with_trunk_terminals(&w, (-1.0, 1.0));
    let plain = WalkProblem::new(w.clone(), short(0.4), prims.clone()).unwrap();
    let sym = plain.clone().with_symmetry().unwrap();
    let gp = sym.gp_primitive_sets();
    assert_eq!(gp.len(), 7);
    for seed in 0..6 {
        let g = random_group(&gp, seed);
        let networks = sym.networks(&g);
        assert_eq!(networks.len(), 12);
        let text = controller::write_ctl(&networks, &prims[0], &[], None);
        let ctl = controller::parse_ctl(&text, "sym.ctl", w.sensor_names(), 12).unwrap();
        let written = Group::new(ctl.networks);
        let (a, b) = (sym.evaluate(&g), plain.evaluate(&written));
        assert_eq!(a.fitness.to_bits(), b.fitness.to_bits(), "seed {seed}");
        for (k, v) in &a.scores {
            assert_eq!(v.to_bits(), b.scores[k].to_bits(), "seed {seed} {k}");
        }
        // The partners' networks are the mirrors of the evolved ones, the others the same.
        let s = sym.symmetry().unwrap();
        for (k, src) in s.sources.iter().enumerate() {
            let t = &g.trees[src.position];
            if src.mirrored {
                let m = controller::mirror::mirror_tree(t, s.sensor_mirror(), src.negate);
                assert!(written.trees[k].bit_eq(&m));
            } else {
                assert!(written.trees[k].bit_eq(t));
            }
        }
    }
}

/// The fading balance aid (`[problem.horizon] assist`): full at the first horizon, half way at
/// the middle one, none at full length (and for a walk without a horizon); a walk at a horizon
/// is bit for bit the walk of a problem whose configuration has the aid at its fraction, and
/// at full length the walk of a problem without the aid; the aided walks say so in a score.
#[test]
fn a_horizon_aid_fades_to_none_at_full_length() {
    use biped_sim::walk::{score, Assist};
    use controller::HorizonAssist;
    let aid = Assist {
        roll: 400.0,
        roll_damping: 40.0,
        yaw: 100.0,
        yaw_damping: 10.0,
        joints: 300.0,
        joints_damping: 20.0,
        pitch: 500.0,
        pitch_damping: 50.0,
    };
    let fade = HorizonAssist {
        assist: aid,
        start: 0.25,
    };
    assert_eq!(fade.fraction(Some(0.25), 0.75), 1.0);
    assert_eq!(fade.fraction(Some(0.5), 0.75), 0.5);
    assert_eq!(fade.fraction(Some(0.75), 0.75), 0.0);
    assert_eq!(fade.fraction(Some(0.9), 0.75), 0.0);
    assert_eq!(fade.fraction(None, 0.75), 0.0);

    let w = Walker::default_3d();
    let prims = WalkProblem::paper_primitives(&w, (-1.0, 1.0));
    let g = random_group(&prims, 11);
    let plain = WalkProblem::new(w.clone(), short(0.75), prims.clone()).unwrap();
    let faded = plain.clone().with_horizon_assist(Some(fade)).unwrap();
    let fixed = |seconds: f64, f: f64| {
        let cfg = WalkConfig {
            assist: aid.scaled(f),
            ..short(seconds)
        };
        WalkProblem::new(w.clone(), cfg, prims.clone())
            .unwrap()
            .evaluate(&g)
    };
    for (h, f) in [(0.25, 1.0), (0.5, 0.5)] {
        let e = faded.evaluate_at(&g, Some(h));
        let want = fixed(h, f);
        assert_eq!(e.fitness.to_bits(), want.fitness.to_bits(), "horizon {h}");
        assert_eq!(e.scores[score::AIDED], f);
        assert_ne!(
            e.fitness.to_bits(),
            plain.evaluate_at(&g, Some(h)).fitness.to_bits(),
            "the aid changes the walk at horizon {h}"
        );
    }
    for h in [Some(0.75), None] {
        let e = faded.evaluate_at(&g, h);
        assert_eq!(e, plain.evaluate_at(&g, h), "no aid at full length");
        assert!(!e.scores.contains_key(score::AIDED));
    }
    // The fading aid replaces the walk's own, which must be off.
    let own = WalkConfig {
        assist: aid,
        ..short(0.75)
    };
    let e = WalkProblem::new(w.clone(), own, prims.clone())
        .unwrap()
        .with_horizon_assist(Some(fade))
        .unwrap_err();
    assert!(e.to_string().contains("assist"), "{e}");
    // A negative gain is refused.
    let bad = HorizonAssist {
        assist: Assist { roll: -1.0, ..aid },
        start: 0.25,
    };
    let e = plain.with_horizon_assist(Some(bad)).unwrap_err();
    assert!(e.to_string().contains("assist"), "{e}");
}

/// Evolved walker parameters (`WalkProblem::with_evolved_params`): each gene is a group
/// position before the networks, a one-leaf tree of the constant-only set; the walk uses the
/// walker with the gene's value (here the start speed: the same networks with another gene
/// walk differently, and walk exactly as the plain problem on a walker built with that value),
/// and the evaluation reports the value as a `param:` score.
#[test]
fn evolved_parameters_are_genes_before_the_networks() {
    let w = Walker::default_3d();
    let prims = WalkProblem::with_trunk_terminals(&w, (-1.0, 1.0));
    let plain = WalkProblem::new(w.clone(), short(0.4), prims)
        .unwrap()
        .with_symmetry()
        .unwrap();
    let gene = controller::EvolvedParam {
        paths: vec!["initial.forward_speed".into()],
        min: 0.0,
        max: 2.0,
    };
    let genes = plain
        .clone()
        .with_evolved_params(vec![gene.clone()])
        .unwrap();
    let gp = genes.gp_primitive_sets();
    assert_eq!(gp.len(), 8);
    assert!(gp[0].functions.is_empty());
    assert_eq!(gp[1..], plain.gp_primitive_sets()[..]);
    let nets = random_group(&plain.gp_primitive_sets(), 4);
    let with = |x: f64| {
        let mut trees = vec![Tree::leaf(NodeKind::Const(x))];
        trees.extend(nets.trees.iter().cloned());
        Group::new(trees)
    };
    assert_eq!(genes.networks(&with(0.5)), plain.networks(&nets));
    assert_eq!(genes.evolved_values(&with(0.5)), vec![1.5]);
    let (slow, fast) = (genes.evaluate(&with(-0.8)), genes.evaluate(&with(0.5)));
    assert_ne!(slow.fitness.to_bits(), fast.fitness.to_bits());
    assert_eq!(fast.scores["param:initial.forward_speed"], 1.5);
    // The same walk as the plain problem on the walker started at 1.5 m/s.
    let mut init = w.initial().clone();
    init.forward_speed = 1.5;
    let at = WalkProblem::new(
        w.clone().with_initial(init).unwrap(),
        short(0.4),
        WalkProblem::with_trunk_terminals(&w, (-1.0, 1.0)),
    )
    .unwrap()
    .with_symmetry()
    .unwrap();
    assert_eq!(fast.fitness.to_bits(), at.evaluate(&nets).fitness.to_bits());
    assert_eq!(genes.params_for(&with(0.5)).initial.forward_speed, 1.5);
    // A gene that cannot be evolved is refused, naming it.
    let bad = controller::EvolvedParam {
        paths: vec!["walk.dt".into()],
        ..gene
    };
    let e = plain.with_evolved_params(vec![bad]).unwrap_err();
    assert!(e.to_string().contains("walk.dt"), "{e}");
}
