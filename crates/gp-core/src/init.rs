//! Building random trees: grow, full and ramped half-and-half with duplicate rejection.
//!
//! **How "grow" chooses a node.** lil-gp's grow draws each node uniformly from the union of
//! functions and terminals. With the walker's 121 terminals and 5 functions that picks a terminal
//! 96 % of the time, so almost every grown tree is a single leaf. Here grow first decides
//! *function or terminal* with probability [`TreeBuilder::p_function`] (config
//! `grow_function_prob`, default 0.5), and only then which one: functions uniformly, terminals
//! by [`PrimitiveSet::terminal_weights`]. With mostly binary functions and 0.5, the expected
//! number of children per node is about 1, so grown trees have a broad spread of sizes
//! below the depth limit instead of collapsing to leaves or always filling it. Nodes at the
//! depth limit are always terminals; a set without functions builds single leaves.
//!
//! Terminals are always drawn through `terminal_weights`, so adaptive terminal selection can
//! change the weights without touching any operator. An ERC becomes a constant drawn uniformly
//! from `erc_range` when the leaf is created.

use crate::ops::Limits;
use crate::primitives::{Func, PrimitiveSet, Terminal};
use crate::rng::GpRng;
use crate::tree::{NodeKind, Tree};
use rand::Rng;
use std::collections::HashSet;

/// Draws functions and terminals from one primitive set; cheap to build (one cumulative
/// weight table), reusable for any number of trees.
#[derive(Clone, Debug)]
pub struct TreeBuilder<'a> {
    prims: &'a PrimitiveSet,
    /// Cumulative terminal weights, same order as `prims.terminals`.
    cum_weights: Vec<f64>,
    /// Probability that grow places a function at a node above the depth limit.
    pub p_function: f64,
}

impl<'a> TreeBuilder<'a> {
    /// A builder over `prims`; `p_function` is grow's function-versus-terminal probability.
    ///
    /// The primitive set must have at least one terminal with positive weight (the engine checks
    /// this when it is created; see [`check_primitive_set`]).
    pub fn new(prims: &'a PrimitiveSet, p_function: f64) -> Self {
        let mut total = 0.0;
        let cum_weights = prims
            .terminal_weights
            .iter()
            .map(|&w| {
                total += w.max(0.0);
                total
            })
            .collect();
        TreeBuilder {
            prims,
            cum_weights,
            p_function,
        }
    }

    /// The primitive set drawn from.
    pub fn prims(&self) -> &PrimitiveSet {
        self.prims
    }

    /// A leaf drawn by terminal weight (an ERC becomes a fresh constant).
    pub fn terminal(&self, rng: &mut GpRng) -> NodeKind {
        let total = *self.cum_weights.last().unwrap_or(&0.0);
        let u = rng.random::<f64>() * total;
        // First entry whose cumulative weight exceeds u; zero-weight entries are never hit.
        let i = self
            .cum_weights
            .partition_point(|&c| c <= u)
            .min(self.cum_weights.len() - 1);
        match self.prims.terminals[i] {
            Terminal::Var(v) => NodeKind::Var(v),
            Terminal::Erc => {
                let (lo, hi) = self.prims.erc_range;
                NodeKind::Const(lo + (hi - lo) * rng.random::<f64>())
            }
        }
    }

    /// A function drawn uniformly.
    pub fn function(&self, rng: &mut GpRng) -> Func {
        let fs = &self.prims.functions;
        fs[rng.random_range(0..fs.len())]
    }

    /// A "grow" tree of depth at most `max_depth`.
    pub fn grow(&self, rng: &mut GpRng, max_depth: usize) -> Tree {
        let mut kinds = Vec::with_capacity(32);
        self.build(rng, max_depth, false, &mut kinds);
        Tree::from_prefix(&kinds).expect("builder emits complete prefix expressions")
    }

    /// A "full" tree: every branch reaches exactly `depth` (unless the set has no functions).
    pub fn full(&self, rng: &mut GpRng, depth: usize) -> Tree {
        let mut kinds = Vec::with_capacity(64);
        self.build(rng, depth, true, &mut kinds);
        Tree::from_prefix(&kinds).expect("builder emits complete prefix expressions")
    }

    /// Append a random prefix expression of depth at most `depth` to `out`.
    fn build(&self, rng: &mut GpRng, depth: usize, full: bool, out: &mut Vec<NodeKind>) {
        let function = depth > 0
            && !self.prims.functions.is_empty()
            && (full || rng.random_bool(self.p_function));
        if function {
            let f = self.function(rng);
            out.push(NodeKind::Func(f));
            for _ in 0..f.arity() {
                self.build(rng, depth - 1, full, out);
            }
        } else {
            out.push(self.terminal(rng));
        }
    }
}

/// Why a primitive set cannot be used to build trees.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum PrimitiveSetError {
    /// No terminals at all.
    #[error("primitive set {position} has no terminals")]
    NoTerminals {
        /// Sub-population position.
        position: usize,
    },
    /// Weights and terminals differ in length.
    #[error("primitive set {position}: {weights} terminal weights for {terminals} terminals")]
    WeightCount {
        /// Sub-population position.
        position: usize,
        /// Number of weights.
        weights: usize,
        /// Number of terminals.
        terminals: usize,
    },
    /// A weight is negative or not finite, or all are zero.
    #[error("primitive set {position}: terminal weights must be finite, >= 0 and not all 0")]
    BadWeights {
        /// Sub-population position.
        position: usize,
    },
    /// A variable terminal is outside `var_names`.
    #[error("primitive set {position}: terminal Var({var}) but only {num_vars} variables")]
    BadVar {
        /// Sub-population position.
        position: usize,
        /// The variable index.
        var: u16,
        /// Number of variables.
        num_vars: usize,
    },
    /// The ERC range is not finite or has `lo > hi`.
    #[error("primitive set {position}: ERC range ({lo}, {hi}) must be finite with lo <= hi")]
    BadErcRange {
        /// Sub-population position.
        position: usize,
        /// Lower end.
        lo: f64,
        /// Upper end.
        hi: f64,
    },
}

/// Check that `prims` (for sub-population `position`) can build trees.
pub fn check_primitive_set(prims: &PrimitiveSet, position: usize) -> Result<(), PrimitiveSetError> {
    if prims.terminals.is_empty() {
        return Err(PrimitiveSetError::NoTerminals { position });
    }
    if prims.terminal_weights.len() != prims.terminals.len() {
        return Err(PrimitiveSetError::WeightCount {
            position,
            weights: prims.terminal_weights.len(),
            terminals: prims.terminals.len(),
        });
    }
    let w = &prims.terminal_weights;
    if w.iter().any(|&x| !x.is_finite() || x < 0.0) || w.iter().all(|&x| x == 0.0) {
        return Err(PrimitiveSetError::BadWeights { position });
    }
    for t in &prims.terminals {
        if let Terminal::Var(var) = *t {
            if var as usize >= prims.num_vars() {
                return Err(PrimitiveSetError::BadVar {
                    position,
                    var,
                    num_vars: prims.num_vars(),
                });
            }
        }
    }
    let (lo, hi) = prims.erc_range;
    if prims.terminals.contains(&Terminal::Erc) && !(lo.is_finite() && hi.is_finite() && lo <= hi) {
        return Err(PrimitiveSetError::BadErcRange { position, lo, hi });
    }
    Ok(())
}

/// Settings of ramped half-and-half initialisation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RampSpec {
    /// Smallest initial depth.
    pub min_depth: usize,
    /// Largest initial depth.
    pub max_depth: usize,
    /// Attempts at a tree not already present before a duplicate is accepted (lil-gp: 100).
    pub unique_attempts: usize,
}

impl RampSpec {
    /// Depth and method (`true` = full) of the `i`-th tree of a population. Trees cycle through
    /// the depths, two at a time, alternating full and grow, as lil-gp's ramp does.
    pub fn slot(&self, i: usize) -> (usize, bool) {
        let depths = self.max_depth - self.min_depth + 1;
        (self.min_depth + (i / 2) % depths, i % 2 == 0)
    }
}

/// Rejects duplicate trees within one sub-population during initialisation.
#[derive(Debug, Default)]
pub struct UniqueTrees {
    seen: HashSet<u64>,
    /// Trees accepted although they duplicated an earlier one (attempts ran out).
    pub duplicates_accepted: usize,
}

impl UniqueTrees {
    /// Build tree `i` of a ramped half-and-half population: redraw (up to `unique_attempts`
    /// times in all) while the tree duplicates one seen before or breaks `limits`.
    pub fn ramped_tree(
        &mut self,
        rng: &mut GpRng,
        builder: &TreeBuilder<'_>,
        spec: &RampSpec,
        limits: &Limits,
        i: usize,
    ) -> Tree {
        let (depth, full) = spec.slot(i);
        let depth = depth.min(limits.max_depth);
        let mut last = None;
        for _ in 0..spec.unique_attempts.max(1) {
            let t = if full {
                builder.full(rng, depth)
            } else {
                builder.grow(rng, depth)
            };
            if !limits.admits_len(t.len()) {
                continue;
            }
            let h = crate::group::tree_hash(&t);
            if self.seen.insert(h) {
                return t;
            }
            last = Some(t);
        }
        self.duplicates_accepted += 1;
        // Every attempt was a duplicate or too large: accept a duplicate if there was one,
        // else the smallest possible tree (a single leaf always fits).
        last.unwrap_or_else(|| Tree::leaf(builder.terminal(rng)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::{stream, Purpose};

    fn prims(n: usize) -> PrimitiveSet {
        let names = (0..n).map(|i| format!("v{i}")).collect();
        PrimitiveSet::new(names, PrimitiveSet::paper_functions(), Some((-1.0, 1.0)))
    }

    #[test]
    fn full_and_grow_respect_depth() {
        let p = prims(121);
        let b = TreeBuilder::new(&p, 0.5);
        let mut rng = stream(1, 0, 0, Purpose::INIT);
        for d in 0..7 {
            for _ in 0..50 {
                let f = b.full(&mut rng, d);
                assert_eq!(f.depth(), d);
                f.validate(121).unwrap();
                let g = b.grow(&mut rng, d);
                assert!(g.depth() <= d);
                g.validate(121).unwrap();
            }
        }
    }

    #[test]
    fn grow_is_not_mostly_leaves_with_many_terminals() {
        // The reason for choosing function-or-terminal first: with 122 terminals, half of the
        // grown trees must still have a function at the root.
        let p = prims(121);
        let b = TreeBuilder::new(&p, 0.5);
        let mut rng = stream(2, 0, 0, Purpose::INIT);
        let leaves = (0..2000).filter(|_| b.grow(&mut rng, 6).len() == 1).count();
        assert!(
            (900..1100).contains(&leaves),
            "{leaves} single leaves of 2000"
        );
    }

    #[test]
    fn terminal_weights_are_followed_and_ercs_in_range() {
        let mut p = prims(3);
        p.terminal_weights = vec![0.0, 3.0, 1.0, 0.0];
        p.erc_range = (2.0, 3.0);
        let b = TreeBuilder::new(&p, 0.5);
        let mut rng = stream(3, 0, 0, Purpose::INIT);
        let n = 40_000;
        let mut counts = [0usize; 3];
        for _ in 0..n {
            match b.terminal(&mut rng) {
                NodeKind::Var(v) => counts[v as usize] += 1,
                other => panic!("zero-weight terminal drawn: {other:?}"),
            }
        }
        assert_eq!(counts[0], 0);
        // Binomial(n, 0.75): sd = sqrt(n * 0.75 * 0.25) ~ 87; allow 5 sd.
        assert!((counts[1] as f64 - 0.75 * n as f64).abs() < 5.0 * 87.0);
        p.terminal_weights = vec![0.0, 0.0, 0.0, 1.0];
        let b = TreeBuilder::new(&p, 0.5);
        for _ in 0..1000 {
            match b.terminal(&mut rng) {
                NodeKind::Const(c) => assert!((2.0..3.0).contains(&c)),
                other => panic!("expected an ERC, got {other:?}"),
            }
        }
    }

    #[test]
    fn bad_primitive_sets_are_reported() {
        let mut p = prims(2);
        p.terminal_weights.pop();
        assert!(matches!(
            check_primitive_set(&p, 4),
            Err(PrimitiveSetError::WeightCount { position: 4, .. })
        ));
        let mut p = prims(2);
        p.terminal_weights = vec![0.0; 3];
        assert!(check_primitive_set(&p, 0).is_err());
        let mut p = prims(2);
        p.terminals.push(Terminal::Var(5));
        p.terminal_weights.push(1.0);
        assert!(matches!(
            check_primitive_set(&p, 0),
            Err(PrimitiveSetError::BadVar { var: 5, .. })
        ));
        let mut p = prims(2);
        p.erc_range = (1.0, f64::NAN);
        assert!(check_primitive_set(&p, 0).is_err());
        check_primitive_set(&prims(2), 0).unwrap();
    }
}
