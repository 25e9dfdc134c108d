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
use crate::rng::{mix64, Purpose};
use crate::select::{rank_key, rank_order};
use crate::tree::{NodeKind, Tree};
use serde::{Deserialize, Serialize};
use std::collections::HashSet;

/// The random-stream purpose of memetic tuning's samples.
pub const MEMETIC: Purpose = Purpose(8 << 32);

/// Memetic constant tuning settings (`[gp.memetic]`); see the module doc.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct MemeticConfig {
    /// Groups tuned per generation: the best this many distinct groups that have at least one
    /// constant in an evolved position. Default 2.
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
        }
    }
}

impl MemeticConfig {
    /// Checks the settings; the error names the field (below `memetic.`) and the problem.
    pub fn validate(&self) -> Result<(), (&'static str, String)> {
        if self.groups == 0 {
            return Err(("memetic.groups", "must be >= 1".into()));
        }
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
        self.groups * self.generations * self.population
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
    slots: Vec<Slot>,
    es: Cmaes,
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

/// `group` with every evolved tree in affine form (module doc), where the limits allow.
fn affine(group: &Group, frozen: &[bool], limits: &Limits) -> Group {
    let mut g = group.clone();
    for (k, t) in g.trees.iter_mut().enumerate() {
        if frozen[k] || is_affine(t) {
            continue;
        }
        if t.depth() + 2 > limits.max_depth || limits.max_nodes.is_some_and(|m| t.len() + 4 > m) {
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

/// Tune the constants of the best groups of `population` (module doc) in place. `frozen[k]`
/// marks positions that are never tuned; `limits` are the run's tree limits (for the affine
/// wrapping). The population and evaluations are unchanged if the evaluator fails.
#[allow(clippy::too_many_arguments)]
pub fn tune(
    config: &MemeticConfig,
    limits: &Limits,
    frozen: &[bool],
    population: &mut [Group],
    evaluations: &mut [Evaluation],
    seed: u64,
    generation: u64,
    horizon: Option<f64>,
    evaluator: &mut dyn Evaluator,
) -> Result<TuningReport, EvalError> {
    let fitness: Vec<f64> = evaluations.iter().map(|e| e.fitness).collect();
    let mut seen = HashSet::new();
    let mut searches: Vec<Search> = Vec::new();
    for i in rank_order(&fitness) {
        let i = i as usize;
        if searches.len() == config.groups {
            break;
        }
        if !rank_key(fitness[i]).is_finite() || !seen.insert(group_hash(&population[i])) {
            continue;
        }
        let start = if config.affine {
            affine(&population[i], frozen, limits)
        } else {
            population[i].clone()
        };
        let slots = slots(&start, frozen, config.max_constants);
        if slots.is_empty() {
            continue;
        }
        let opts = CmaesOptions {
            seed: seed ^ mix64(generation.wrapping_mul(0x9E37_79B9) ^ mix64(i as u64)),
            population: config.population,
            sigma: config.sigma,
            generations: config.generations,
        };
        searches.push(Search {
            index: i,
            start,
            es: Cmaes::with_purpose(vec![0.0; slots.len()], &opts, MEMETIC),
            slots,
            best: None,
            best_key: rank_key(fitness[i]),
        });
    }
    let mut report = TuningReport::default();
    for _ in 0..config.generations {
        let asked: Vec<Vec<Vec<f64>>> = searches.iter().map(|s| s.es.ask()).collect();
        let mut groups = Vec::new();
        let mut indices = Vec::new();
        for (s, ys) in searches.iter().zip(&asked) {
            for y in ys {
                groups.push(decode(&s.start, &s.slots, y, config.min_scale));
                indices.push(s.index);
            }
        }
        if groups.is_empty() {
            break;
        }
        let refs: Vec<&Group> = groups.iter().collect();
        let batch = Batch {
            seed,
            generation,
            indices: &indices,
            groups: &refs,
            horizon,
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
        let mut at = 0;
        let mut groups = groups.into_iter();
        for (s, ys) in searches.iter_mut().zip(&asked) {
            let evs = &out[at..at + ys.len()];
            at += ys.len();
            let fs: Vec<f64> = evs.iter().map(|e| e.fitness).collect();
            for e in evs {
                let g = groups.next().expect("one group per candidate");
                if rank_key(e.fitness) > s.best_key {
                    s.best_key = rank_key(e.fitness);
                    s.best = Some((g, e.clone()));
                }
            }
            s.es.tell(ys, &fs);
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

    fn lim() -> Limits {
        Limits {
            max_depth: 10,
            max_nodes: None,
        }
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
            &lim(),
            &[false],
            &mut pop,
            &mut evs,
            5,
            3,
            None,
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
            &lim(),
            &[false],
            &mut pop2,
            &mut evs2,
            5,
            3,
            None,
            &mut ev,
        )
        .unwrap();
        assert_eq!(pop, pop2);
        // Frozen positions are never tuned.
        let (mut pop3, mut evs3) = population();
        let r3 = tune(
            &cfg,
            &lim(),
            &[true],
            &mut pop3,
            &mut evs3,
            5,
            3,
            None,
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
        let mut evs: Vec<Evaluation> = pop.iter().map(|g| Evaluation::new(score(g))).collect();
        let cfg = MemeticConfig {
            groups: 1,
            generations: 30,
            population: 6,
            ..MemeticConfig::default()
        };
        let mut ev = SerialEvaluator(|g: &Group| Evaluation::new(score(g)));
        let r = tune(
            &cfg,
            &lim(),
            &[false],
            &mut pop,
            &mut evs,
            1,
            0,
            None,
            &mut ev,
        )
        .unwrap();
        assert_eq!(r.improved, 1);
        assert!(is_affine(&pop[0].trees[0]), "{:?}", pop[0].trees[0]);
        assert_eq!(pop[0].trees[0].len(), 5);
        assert!(evs[0].fitness > -1e-3, "{:?}", evs[0]);
        tune(
            &cfg,
            &lim(),
            &[false],
            &mut pop,
            &mut evs,
            1,
            1,
            None,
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
        let mut evs2: Vec<Evaluation> = pop2.iter().map(|g| Evaluation::new(score(g))).collect();
        let r2 = tune(
            &cfg,
            &tight,
            &[false],
            &mut pop2,
            &mut evs2,
            1,
            0,
            None,
            &mut ev,
        )
        .unwrap();
        assert_eq!(r2.evaluated, 0);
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
