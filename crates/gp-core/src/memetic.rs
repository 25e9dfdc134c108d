//! Memetic constant tuning: after a generation is evaluated, a short CMA-ES
//! ([`crate::cmaes`]) tunes the numeric constants (`Const` leaves) of the best few groups, and
//! an improved group replaces the original in the population with its evaluation (Lamarckian:
//! the tuned constants are inherited). The structure of a tree never changes here.
//!
//! This is the walk-less equivalent of Kommenda et al. (GPEM 21, 2020), who fit every tree's
//! constants by nonlinear least squares: a fitness with no gradient gets a derivative-free
//! local search instead.
//!
//! ## Coding
//! Constant `c_i` of a tuned group is coded as `c_i = c0_i + s_i y_i` with `c0_i` its value
//! before tuning and `s_i = max(|c0_i|, min_scale)`; CMA-ES starts at `y = 0` with step size
//! `sigma`, so `sigma` is the relative change and a sign flip is reachable. Frozen positions
//! are never tuned.
//!
//! ## Jobs and determinism
//! The searches of all tuned groups advance in lockstep: each CMA-ES generation is one batch
//! of `groups x population` candidate groups for the ordinary [`Evaluator`], so under MPI the
//! tuning walks run on the workers like any other job. The search of the group at population
//! index `i` in generation `g` samples from `stream(seed ^ mix(g, i), t, j, MEMETIC)` (its
//! CMA-ES generation `t`, candidate `j`), and results are placed by index, so tuning is a pure
//! function of the population and its evaluations, whatever the evaluation order.

use crate::cmaes::{Cmaes, CmaesOptions};
use crate::engine::{Batch, EvalError, Evaluation, Evaluator};
use crate::group::{group_hash, Group};
use crate::ops::Limits;
use crate::primitives::Func;
use crate::rng::{mix64, stream, Purpose};
use crate::select::{rank_key, rank_order};
use crate::tree::{NodeKind, Tree};
use rand::Rng;
use serde::{Deserialize, Serialize};
use std::collections::HashSet;

/// The random-stream purpose of memetic tuning's samples.
pub const MEMETIC: Purpose = Purpose(8 << 32);

/// Memetic constant tuning settings (`[gp.memetic]`); see the module doc.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct MemeticConfig {
    /// Groups tuned per generation: the best this many distinct groups that have at least one
    /// constant in an evolved position (0 with `explore` 0: no tuning). Default 2.
    pub groups: usize,
    /// CMA-ES generations per tuned group. Default 4.
    pub generations: usize,
    /// Candidates per CMA-ES generation (lambda, at least 2). Default 8.
    pub population: usize,
    /// Initial step size, relative to each constant (coded units). Default 0.3.
    pub sigma: f64,
    /// Smallest coding scale, for constants at or near zero. Default 0.5.
    pub min_scale: f64,
    /// At most this many constants of a group are tuned (the first ones in position and prefix
    /// order); 0 = all. Default 24.
    pub max_constants: usize,
    /// Also tune a gain and an offset of each evolved tree: a tree `T` is tuned as
    /// `(+ (* a T) b)` from `a = 1, b = 0` (a tree already of that form keeps its own `a` and
    /// `b`), and the wrapped tree is written back if it won. A tree without constants (most
    /// trees, when one terminal in a hundred is a constant) gets a search space this way.
    /// Skipped where the wrapped tree would break the depth or node limit. Default true.
    pub affine: bool,
    /// Gain factors tried on each tuned group before CMA-ES (affine trees only): the group's
    /// wrapper gains all multiplied by each factor; the best (or the original) is CMA-ES's
    /// start. A gain's useful range is unknown in advance (a tree's output scale is arbitrary)
    /// and a feedback often works only in a narrow band of gains, so local search alone rarely
    /// reaches it. Empty = no sweep. Default `[-8, -4, -2, -1, -0.5, 0.5, 2, 4, 8]`.
    pub sweep: Vec<f64>,
    /// Besides the best `groups`, this many other distinct groups drawn at random get the gain
    /// sweep (no CMA-ES): a structure that needs another gain to work ranks low until then.
    /// Default 0.
    pub explore: usize,
    /// `explore` in generation 0, whose random groups are the most varied the run will see
    /// (`None` = `explore`). A whole first generation swept is an initialisation that calibrates
    /// each random tree's gain. Default `None`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub explore_first: Option<usize>,
}

impl Default for MemeticConfig {
    fn default() -> Self {
        MemeticConfig {
            groups: 2,
            generations: 4,
            population: 8,
            sigma: 0.3,
            min_scale: 0.5,
            max_constants: 24,
            affine: true,
            sweep: vec![-8.0, -4.0, -2.0, -1.0, -0.5, 0.5, 2.0, 4.0, 8.0],
            explore: 0,
            explore_first: None,
        }
    }
}

impl MemeticConfig {
    /// Checks the settings; the error names the field (below `memetic.`) and the problem.
    pub fn validate(&self) -> Result<(), (&'static str, String)> {
        if self.generations == 0 {
            return Err(("memetic.generations", "must be >= 1".into()));
        }
        if !(2..=10_000).contains(&self.population) {
            return Err((
                "memetic.population",
                format!("must be in 2..=10000, got {}", self.population),
            ));
        }
        if !(self.sigma.is_finite() && self.sigma > 0.0) {
            return Err((
                "memetic.sigma",
                format!("must be positive, got {}", self.sigma),
            ));
        }
        if self.sweep.iter().any(|f| !f.is_finite()) {
            return Err(("memetic.sweep", "factors must be finite".into()));
        }
        if !(self.min_scale.is_finite() && self.min_scale > 0.0) {
            return Err((
                "memetic.min_scale",
                format!("must be positive, got {}", self.min_scale),
            ));
        }
        Ok(())
    }

    /// Walks one generation's tuning costs at most.
    pub fn evaluations_per_generation(&self) -> usize {
        let sweep = if self.affine { self.sweep.len() } else { 0 };
        self.groups * (sweep + self.generations * self.population) + self.explore * sweep
    }
}

/// Where a tuned constant lives: tree position and node index.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Slot {
    position: usize,
    node: usize,
    value: f64,
}

/// One group's search.
struct Search {
    index: usize,
    start: Group,
    cma: bool,
    slots: Vec<Slot>,
    es: Option<Cmaes>,
    best: Option<(Group, Evaluation)>,
    best_key: f64,
}

/// Whether `tree` is `(+ (* Const T) Const)`: the form [`MemeticConfig::affine`] writes.
fn is_affine(tree: &Tree) -> bool {
    let n = tree.nodes();
    n.len() >= 5
        && matches!(n[0].kind, NodeKind::Func(Func::Add))
        && matches!(n[1].kind, NodeKind::Func(Func::Mul))
        && matches!(n[2].kind, NodeKind::Const(_))
        && n[1].size as usize + 2 == n.len()
        && matches!(n[n.len() - 1].kind, NodeKind::Const(_))
}

/// `group` with every evolved tree in affine form (module doc), where the limits and the
/// position's functions ([`Context::wrap`]) allow.
fn affine(group: &Group, frozen: &[bool], wrap: &[bool], limits: &Limits) -> Group {
    let mut g = group.clone();
    for (k, t) in g.trees.iter_mut().enumerate() {
        if frozen[k] || !wrap[k] || is_affine(t) {
            continue;
        }
        if !wrappable(t, limits) {
            continue;
        }
        let mut kinds = vec![
            NodeKind::Func(Func::Add),
            NodeKind::Func(Func::Mul),
            NodeKind::Const(1.0),
        ];
        kinds.extend(t.nodes().iter().map(|n| n.kind));
        kinds.push(NodeKind::Const(0.0));
        *t = Tree::from_prefix(&kinds).expect("a wrapped valid tree is valid");
    }
    g
}

/// Whether wrapping `t` as `(+ (* a T) b)` stays within the limits (two levels, four nodes more).
fn wrappable(t: &Tree, limits: &Limits) -> bool {
    t.depth() + 2 <= limits.max_depth && limits.max_nodes.is_none_or(|m| t.len() + 4 <= m)
}

/// Whether `group` has something to tune: a finite constant in an evolved tree, or (with
/// `affine`) an evolved tree that [`affine`] can wrap. The same as `slots` of the start group
/// being non-empty, without building it.
fn tunable(group: &Group, frozen: &[bool], wrap: &[bool], limits: &Limits, affine: bool) -> bool {
    group.trees.iter().enumerate().any(|(k, t)| {
        !frozen[k]
            && ((affine && wrap[k] && !is_affine(t) && wrappable(t, limits))
                || t.nodes()
                    .iter()
                    .any(|n| matches!(n.kind, NodeKind::Const(c) if c.is_finite())))
    })
}

/// The constants of `group` outside the frozen positions, at most `max` (0 = all).
fn slots(group: &Group, frozen: &[bool], max: usize) -> Vec<Slot> {
    let mut out = Vec::new();
    for (position, tree) in group.trees.iter().enumerate() {
        if frozen[position] {
            continue;
        }
        for (node, n) in tree.nodes().iter().enumerate() {
            if let NodeKind::Const(value) = n.kind {
                if value.is_finite() {
                    out.push(Slot {
                        position,
                        node,
                        value,
                    });
                }
            }
        }
    }
    if max > 0 {
        out.truncate(max);
    }
    out
}

/// `group` with its slots set from the coded vector `y`.
fn decode(group: &Group, slots: &[Slot], y: &[f64], min_scale: f64) -> Group {
    let mut g = group.clone();
    for (s, &yi) in slots.iter().zip(y) {
        let scale = s.value.abs().max(min_scale);
        g.trees[s.position].set_const(s.node, s.value + scale * yi);
    }
    g
}

/// What one generation's tuning did.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct TuningReport {
    /// Candidate groups evaluated.
    pub evaluated: usize,
    /// Candidates whose fitness was not finite (NaN: diverged or failed).
    pub nonfinite: usize,
    /// Groups replaced by a better tuned copy.
    pub improved: usize,
}

/// Where a generation's tuning happens: the run's tree limits (for the affine wrapping), the
/// frozen positions (never tuned), and what every batch carries.
#[derive(Clone, Copy, Debug)]
pub struct Context<'a> {
    /// The run's tree limits.
    pub limits: Limits,
    /// `frozen[k]`: position `k` is fixed.
    pub frozen: &'a [bool],
    /// `wrap[k]`: position `k`'s primitive set has `+` and `*`, the functions of the affine
    /// wrapper ([`MemeticConfig::affine`]); a position without them (e.g. a set of constants
    /// only) is never wrapped, so tuning never puts a function in a tree its set does not
    /// have. Its constants are still tuned.
    pub wrap: &'a [bool],
    /// Run seed.
    pub seed: u64,
    /// The generation being tuned.
    pub generation: u64,
    /// The evaluation horizon of the generation ([`Batch::horizon`]).
    pub horizon: Option<f64>,
    /// The population was just drawn at random (generation 0, or a restart's first
    /// generation): `explore_first` applies instead of `explore`.
    pub fresh: bool,
}

/// Tune the constants of the best groups of `population` (module doc) in place. The population
/// and evaluations are unchanged if the evaluator fails.
pub fn tune(
    config: &MemeticConfig,
    ctx: &Context<'_>,
    population: &mut [Group],
    evaluations: &mut [Evaluation],
    evaluator: &mut dyn Evaluator,
) -> Result<TuningReport, EvalError> {
    let Context {
        frozen,
        seed,
        generation,
        ..
    } = *ctx;
    let mut report = TuningReport::default();
    let chosen = choose(config, ctx, population, evaluations);
    let mut searches: Vec<Search> = chosen
        .into_iter()
        .map(|(index, start, cma)| {
            let key = rank_key(evaluations[index].fitness);
            Search {
                index,
                start,
                cma,
                slots: Vec::new(),
                es: None,
                best: None,
                best_key: key,
            }
        })
        .collect();
    // 1. The gain sweep: every chosen group with each wrapper gain scaled by each sweep factor.
    if config.affine && !config.sweep.is_empty() {
        let mut groups = Vec::new();
        let mut owner = Vec::new();
        for (k, s) in searches.iter().enumerate() {
            for &f in &config.sweep {
                groups.push(scale_gains(&s.start, frozen, f));
                owner.push(k);
            }
        }
        evaluate_candidates(ctx, evaluator, &mut searches, &owner, groups, &mut report)?;
        for s in &mut searches {
            if let Some((g, _)) = &s.best {
                s.start = g.clone();
            }
        }
    }
    // 2. CMA-ES on the constants of the best groups, from the sweep's winner.
    for s in searches.iter_mut().filter(|s| s.cma) {
        s.slots = slots(&s.start, frozen, config.max_constants);
        if s.slots.is_empty() {
            continue;
        }
        let opts = CmaesOptions {
            seed: seed ^ mix64(generation.wrapping_mul(0x9E37_79B9) ^ mix64(s.index as u64)),
            population: config.population,
            sigma: config.sigma,
            generations: config.generations,
        };
        s.es = Some(Cmaes::with_purpose(
            vec![0.0; s.slots.len()],
            &opts,
            MEMETIC,
        ));
    }
    for _ in 0..config.generations {
        let mut asked: Vec<Vec<Vec<f64>>> = Vec::with_capacity(searches.len());
        let mut groups = Vec::new();
        let mut owner = Vec::new();
        for (k, s) in searches.iter().enumerate() {
            let ys = s.es.as_ref().map(Cmaes::ask).unwrap_or_default();
            for y in &ys {
                groups.push(decode(&s.start, &s.slots, y, config.min_scale));
                owner.push(k);
            }
            asked.push(ys);
        }
        if groups.is_empty() {
            break;
        }
        let fitness =
            evaluate_candidates(ctx, evaluator, &mut searches, &owner, groups, &mut report)?;
        let mut fits: Vec<Vec<f64>> = vec![Vec::new(); searches.len()];
        for (f, &k) in fitness.into_iter().zip(&owner) {
            fits[k].push(f);
        }
        for ((s, ys), fs) in searches.iter_mut().zip(&asked).zip(&fits) {
            if let Some(es) = &mut s.es {
                es.tell(ys, fs);
            }
        }
    }
    for s in searches {
        if let Some((g, e)) = s.best {
            population[s.index] = g;
            evaluations[s.index] = e;
            report.improved += 1;
        }
    }
    Ok(report)
}

/// The groups tuned this generation: `(index, start group, gets CMA-ES)`, the best `groups`
/// distinct groups with something to tune first, then `explore` others drawn at random.
fn choose(
    config: &MemeticConfig,
    ctx: &Context<'_>,
    population: &[Group],
    evaluations: &[Evaluation],
) -> Vec<(usize, Group, bool)> {
    let (limits, frozen, wrap) = (&ctx.limits, ctx.frozen, ctx.wrap);
    let fitness: Vec<f64> = evaluations.iter().map(|e| e.fitness).collect();
    // Only the chosen groups are wrapped (copied); the rest are only looked at.
    let start = |i: usize| {
        if config.affine {
            affine(&population[i], frozen, wrap, limits)
        } else {
            population[i].clone()
        }
    };
    let mut seen = HashSet::new();
    let mut out = Vec::new();
    let mut rest = Vec::new();
    for i in rank_order(&fitness) {
        let i = i as usize;
        if !rank_key(fitness[i]).is_finite() || !seen.insert(group_hash(&population[i])) {
            continue;
        }
        if !tunable(&population[i], frozen, wrap, limits, config.affine) {
            continue;
        }
        if out.len() < config.groups {
            out.push((i, start(i), true));
        } else {
            rest.push(i);
        }
    }
    let mut rng = stream(ctx.seed, ctx.generation, 0, MEMETIC.at(1));
    let explore = match (ctx.fresh, config.explore_first) {
        (true, Some(n)) => n,
        _ => config.explore,
    };
    for _ in 0..explore.min(rest.len()) {
        let k = rng.random_range(0..rest.len());
        let i = rest.swap_remove(k);
        out.push((i, start(i), false));
    }
    out
}

/// `group` with the gain `a` of every affine evolved tree multiplied by `factor`.
fn scale_gains(group: &Group, frozen: &[bool], factor: f64) -> Group {
    let mut g = group.clone();
    for (k, t) in g.trees.iter_mut().enumerate() {
        if !frozen[k] && is_affine(t) {
            if let NodeKind::Const(a) = t.nodes()[2].kind {
                t.set_const(2, a * factor);
            }
        }
    }
    g
}

/// Evaluate one batch of tuning candidates (`owner[j]` is the search candidate `j` belongs to),
/// keep each search's best, and return every candidate's fitness in order.
fn evaluate_candidates(
    ctx: &Context<'_>,
    evaluator: &mut dyn Evaluator,
    searches: &mut [Search],
    owner: &[usize],
    groups: Vec<Group>,
    report: &mut TuningReport,
) -> Result<Vec<f64>, EvalError> {
    let refs: Vec<&Group> = groups.iter().collect();
    let indices: Vec<usize> = owner.iter().map(|&k| searches[k].index).collect();
    let batch = Batch {
        seed: ctx.seed,
        generation: ctx.generation,
        indices: &indices,
        groups: &refs,
        horizon: ctx.horizon,
        cases: &[],
    };
    let out = evaluator.evaluate(&batch)?;
    if out.len() != groups.len() {
        return Err(EvalError(format!(
            "memetic tuning: evaluator returned {} evaluations for {} groups",
            out.len(),
            groups.len()
        )));
    }
    report.evaluated += out.len();
    report.nonfinite += out.iter().filter(|e| !e.fitness.is_finite()).count();
    let fitness = out.iter().map(|e| e.fitness).collect();
    for ((g, e), &k) in groups.into_iter().zip(out).zip(owner) {
        let s = &mut searches[k];
        if rank_key(e.fitness) > s.best_key {
            s.best_key = rank_key(e.fitness);
            s.best = Some((g, e));
        }
    }
    Ok(fitness)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::engine::SerialEvaluator;
    use crate::tree::Tree;
    use crate::Func;

    /// One tree `c * x` per group; fitness is minus the squared error of `c` against 2.5 (the
    /// constant the tuning should find), read through the tree at x = 1.
    fn population() -> (Vec<Group>, Vec<Evaluation>) {
        let g = |c: f64| {
            Group::new(vec![Tree::from_prefix(&[
                NodeKind::Func(Func::Mul),
                NodeKind::Const(c),
                NodeKind::Var(0),
            ])
            .unwrap()])
        };
        let pop = vec![g(0.3), g(-0.2), g(1.0)];
        let evs = pop.iter().map(|x| Evaluation::new(score(x))).collect();
        (pop, evs)
    }

    fn ctx<'a>(limits: &Limits, frozen: &'a [bool], seed: u64, generation: u64) -> Context<'a> {
        Context {
            limits: *limits,
            frozen,
            wrap: &[true; 8][..frozen.len()],
            seed,
            generation,
            horizon: None,
            fresh: generation == 0,
        }
    }

    fn lim() -> Limits {
        Limits {
            max_depth: 10,
            max_nodes: None,
        }
    }

    /// One group tuned by 30 CMA-ES generations of 6, the other settings the defaults.
    fn thirty_by_six() -> MemeticConfig {
        MemeticConfig {
            groups: 1,
            generations: 30,
            population: 6,
            ..MemeticConfig::default()
        }
    }

    /// Each group's evaluation by [`score`].
    fn scored(pop: &[Group]) -> Vec<Evaluation> {
        pop.iter().map(|g| Evaluation::new(score(g))).collect()
    }

    fn score(g: &Group) -> f64 {
        let v = g.trees[0].eval(&[1.0]);
        -(v - 2.5).powi(2)
    }

    #[test]
    fn tuning_improves_the_best_groups_and_keeps_the_rest() {
        let (mut pop, mut evs) = population();
        let before = evs.clone();
        let cfg = MemeticConfig {
            groups: 1,
            generations: 30,
            population: 6,
            affine: false,
            ..MemeticConfig::default()
        };
        let mut ev = SerialEvaluator(|g: &Group| Evaluation::new(score(g)));
        let r = tune(
            &cfg,
            &ctx(&lim(), &[false], 5, 3),
            &mut pop,
            &mut evs,
            &mut ev,
        )
        .unwrap();
        assert_eq!(r.evaluated, 30 * 6);
        assert_eq!(r.improved, 1);
        // Group 2 (c = 1.0) was the best and is now close to 2.5; the others are untouched.
        assert!(evs[2].fitness > -1e-4, "{:?}", evs[2]);
        assert_eq!(
            evs[2].fitness,
            score(&pop[2]),
            "evaluation belongs to the tuned tree"
        );
        assert_eq!(&evs[..2], &before[..2]);
        // Same inputs, same bits.
        let (mut pop2, mut evs2) = population();
        tune(
            &cfg,
            &ctx(&lim(), &[false], 5, 3),
            &mut pop2,
            &mut evs2,
            &mut ev,
        )
        .unwrap();
        assert_eq!(pop, pop2);
        // Frozen positions are never tuned.
        let (mut pop3, mut evs3) = population();
        let r3 = tune(
            &cfg,
            &ctx(&lim(), &[true], 5, 3),
            &mut pop3,
            &mut evs3,
            &mut ev,
        )
        .unwrap();
        assert_eq!(r3.evaluated, 0);
        assert_eq!(pop3, population().0);
    }

    /// A tree without constants is tuned through its gain and offset: `x` becomes
    /// `(+ (* a x) b)` with `a + b` near 2.5; tuning it again reuses that wrapper.
    #[test]
    fn affine_wrapping_tunes_a_tree_without_constants() {
        let x = Group::new(vec![Tree::leaf(NodeKind::Var(0))]);
        let mut pop = vec![x.clone(), x];
        let mut evs = scored(&pop);
        let cfg = thirty_by_six();
        let mut ev = SerialEvaluator(|g: &Group| Evaluation::new(score(g)));
        let r = tune(
            &cfg,
            &ctx(&lim(), &[false], 1, 0),
            &mut pop,
            &mut evs,
            &mut ev,
        )
        .unwrap();
        assert_eq!(r.improved, 1);
        assert!(is_affine(&pop[0].trees[0]), "{:?}", pop[0].trees[0]);
        assert_eq!(pop[0].trees[0].len(), 5);
        assert!(evs[0].fitness > -1e-3, "{:?}", evs[0]);
        tune(
            &cfg,
            &ctx(&lim(), &[false], 1, 1),
            &mut pop,
            &mut evs,
            &mut ev,
        )
        .unwrap();
        assert_eq!(
            pop[0].trees[0].len(),
            5,
            "the wrapper is reused, not nested"
        );
        // No room under the depth limit: nothing to tune.
        let tight = Limits {
            max_depth: 1,
            max_nodes: None,
        };
        let mut pop2 = vec![Group::new(vec![Tree::leaf(NodeKind::Var(0))]); 2];
        let mut evs2 = scored(&pop2);
        let r2 = tune(
            &cfg,
            &ctx(&tight, &[false], 1, 0),
            &mut pop2,
            &mut evs2,
            &mut ev,
        )
        .unwrap();
        assert_eq!(r2.evaluated, 0);
    }

    /// A position whose set lacks `+` and `*` (`Context::wrap` false) is never wrapped: a
    /// constant-only tree stays one leaf, and its constant is still tuned (here toward 2.5).
    #[test]
    fn a_position_without_the_wrapper_functions_keeps_its_shape() {
        let c = |v: f64| Group::new(vec![Tree::leaf(NodeKind::Const(v))]);
        let mut pop = vec![c(1.0), c(0.5)];
        let mut evs = scored(&pop);
        let cfg = thirty_by_six();
        let mut ev = SerialEvaluator(|g: &Group| Evaluation::new(score(g)));
        let mut at = ctx(&lim(), &[false], 1, 0);
        at.wrap = &[false];
        let r = tune(&cfg, &at, &mut pop, &mut evs, &mut ev).unwrap();
        assert_eq!(r.improved, 1);
        assert_eq!(pop[0].trees[0].len(), 1, "{:?}", pop[0].trees[0]);
        assert!(evs[0].fitness > -1e-3, "{:?}", evs[0]);
        // With the wrapper allowed, the same leaf is wrapped (the behaviour above guards).
        let mut pop2 = vec![c(1.0), c(0.5)];
        let mut evs2 = scored(&pop2);
        tune(
            &cfg,
            &ctx(&lim(), &[false], 1, 0),
            &mut pop2,
            &mut evs2,
            &mut ev,
        )
        .unwrap();
        assert!(is_affine(&pop2[0].trees[0]), "{:?}", pop2[0].trees[0]);
    }

    #[test]
    fn bad_settings_are_named() {
        let bad = MemeticConfig {
            population: 1,
            ..MemeticConfig::default()
        };
        assert_eq!(bad.validate().unwrap_err().0, "memetic.population");
        assert!(MemeticConfig::default().validate().is_ok());
    }
}
