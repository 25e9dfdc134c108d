//! Genetic operators on single trees: subtree crossover, subtree mutation, point choice.
//!
//! Crossover and mutation follow lil-gp: a point is an internal (function) node with probability
//! `internal_prob` (0.9) and a leaf otherwise, uniformly within the chosen class; a tree without
//! internal nodes always gives its leaf. A crossover child that would break the depth or node
//! limit is replaced by a copy of its parent (the one whose subtree was cut out). Mutation
//! replaces the subtree at a point by a grown tree whose depth is capped so the result stays
//! within the depth limit; if the node limit is broken the parent is copied instead.
//!
//! Precondition: parents are within the limits (every tree this crate builds is). The limit
//! checks use that to avoid building a child just to measure it: a child's depth is the parent's
//! or `depth(point) + depth(inserted subtree)`, whichever is larger.

use crate::init::TreeBuilder;
use crate::rng::GpRng;
use crate::tree::Tree;
use rand::Rng;

/// Size limits every tree in the population must respect.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Limits {
    /// Largest depth allowed (a single node has depth 0).
    pub max_depth: usize,
    /// Largest number of nodes allowed, if any.
    pub max_nodes: Option<usize>,
}

impl Limits {
    /// True if a tree of `len` nodes is within the node limit.
    #[inline]
    pub fn admits_len(&self, len: usize) -> bool {
        self.max_nodes.is_none_or(|m| len <= m)
    }

    /// True if `tree` is within both limits.
    pub fn admits(&self, tree: &Tree) -> bool {
        self.admits_len(tree.len()) && tree.depth() <= self.max_depth
    }
}

/// Depth of node `i` (distance from the root), found by walking down from the root without
/// allocating.
pub fn node_depth(tree: &Tree, i: usize) -> usize {
    let nodes = tree.nodes();
    let mut j = 0;
    let mut d = 0;
    while j != i {
        // Step into the child of j whose subtree contains i.
        j += 1;
        while i >= j + nodes[j].size as usize {
            j += nodes[j].size as usize;
        }
        d += 1;
    }
    d
}

/// Choose a crossover or mutation point: an internal node with probability `internal_prob`
/// (when the tree has any), else a leaf; uniform within the class.
pub fn pick_point(rng: &mut GpRng, tree: &Tree, internal_prob: f64) -> usize {
    let nodes = tree.nodes();
    let internal = nodes.iter().filter(|n| !n.kind.is_leaf()).count();
    let leaves = nodes.len() - internal;
    let want_internal = internal > 0 && rng.random_bool(internal_prob);
    let (count, is_internal) = if want_internal {
        (internal, true)
    } else {
        (leaves, false)
    };
    let k = rng.random_range(0..count);
    nodes
        .iter()
        .enumerate()
        .filter(|(_, n)| n.kind.is_leaf() != is_internal)
        .nth(k)
        .map(|(i, _)| i)
        .expect("k is below the class size")
}

/// `a` with the subtree at `i` replaced by the subtree of `b` at `j`, or `None` if that child
/// would break `limits`.
pub fn splice(a: &Tree, i: usize, b: &Tree, j: usize, limits: &Limits) -> Option<Tree> {
    let removed = a.nodes()[i].size as usize;
    let inserted = b.subtree(j);
    if !limits.admits_len(a.len() - removed + inserted.len()) {
        return None;
    }
    if node_depth(a, i) + b.subtree_depth(j) > limits.max_depth {
        return None;
    }
    Some(a.replace_subtree(i, &b.nodes()[inserted]))
}

/// Which crossover children are real offspring and which are copies of their parent.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct CrossoverPoints {
    /// Point in parent `a`.
    pub a: usize,
    /// Point in parent `b`.
    pub b: usize,
    /// The first child broke a limit and is a copy of `a`.
    pub a_copied: bool,
    /// The second child broke a limit and is a copy of `b`.
    pub b_copied: bool,
}

/// Subtree crossover at given points: `(a with a[i] := b[j], b with b[j] := a[i])`, each child
/// replaced by a copy of its own parent if it breaks `limits`.
pub fn crossover_at(a: &Tree, i: usize, b: &Tree, j: usize, limits: &Limits) -> (Tree, Tree) {
    let c1 = splice(a, i, b, j, limits).unwrap_or_else(|| a.clone());
    let c2 = splice(b, j, a, i, limits).unwrap_or_else(|| b.clone());
    (c1, c2)
}

/// Subtree crossover with random points (lil-gp's internal/leaf rule for each parent).
/// Returns both children and the points used.
pub fn crossover(
    rng: &mut GpRng,
    a: &Tree,
    b: &Tree,
    internal_prob: f64,
    limits: &Limits,
) -> (Tree, Tree, CrossoverPoints) {
    let i = pick_point(rng, a, internal_prob);
    let j = pick_point(rng, b, internal_prob);
    let c1 = splice(a, i, b, j, limits);
    let c2 = splice(b, j, a, i, limits);
    let points = CrossoverPoints {
        a: i,
        b: j,
        a_copied: c1.is_none(),
        b_copied: c2.is_none(),
    };
    (
        c1.unwrap_or_else(|| a.clone()),
        c2.unwrap_or_else(|| b.clone()),
        points,
    )
}

/// Depth range of subtrees grown by mutation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MutationSpec {
    /// Smallest grown depth.
    pub min_depth: usize,
    /// Largest grown depth (lil-gp default 4).
    pub max_depth: usize,
    /// Probability that the mutation point is an internal node.
    pub internal_prob: f64,
}

/// Subtree mutation: replace the subtree at a random point by a grown tree of depth drawn from
/// `spec`, capped at what the depth limit leaves below the point. Returns the child and the
/// point; the child is a copy of `a` if the node limit would be broken.
pub fn mutate(
    rng: &mut GpRng,
    a: &Tree,
    builder: &TreeBuilder<'_>,
    spec: &MutationSpec,
    limits: &Limits,
) -> (Tree, usize) {
    let i = pick_point(rng, a, spec.internal_prob);
    let room = limits.max_depth.saturating_sub(node_depth(a, i));
    let depth = rng.random_range(spec.min_depth..=spec.max_depth).min(room);
    let new = builder.grow(rng, depth);
    let len = a.len() - a.nodes()[i].size as usize + new.len();
    if !limits.admits_len(len) {
        return (a.clone(), i);
    }
    (a.replace_subtree(i, new.nodes()), i)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::primitives::PrimitiveSet;
    use crate::rng::{stream, Purpose};

    fn prims() -> PrimitiveSet {
        let names = (0..5).map(|i| format!("v{i}")).collect();
        PrimitiveSet::new(names, PrimitiveSet::paper_functions(), Some((-1.0, 1.0)))
    }

    /// True if `child` equals `a` with one subtree replaced by some subtree of `b`.
    fn is_one_swap(child: &Tree, a: &Tree, b: &Tree) -> bool {
        (0..a.len()).any(|i| {
            (0..b.len()).any(|j| a.replace_subtree(i, &b.nodes()[b.subtree(j)]).bit_eq(child))
        })
    }

    #[test]
    fn node_depth_matches_node_depths() {
        let p = prims();
        let b = TreeBuilder::new(&p, 0.6);
        let mut rng = stream(1, 0, 0, Purpose::BREED);
        for _ in 0..50 {
            let t = b.grow(&mut rng, 6);
            let all = t.node_depths();
            for (i, &d) in all.iter().enumerate() {
                assert_eq!(node_depth(&t, i), d);
            }
        }
    }

    #[test]
    fn crossover_swaps_whole_subtrees_within_limits() {
        let p = prims();
        let b = TreeBuilder::new(&p, 0.6);
        let limits = Limits {
            max_depth: 6,
            max_nodes: Some(60),
        };
        let mut rng = stream(2, 0, 0, Purpose::BREED);
        let mut copies = 0;
        for _ in 0..300 {
            let x = b.grow(&mut rng, 5);
            let y = b.full(&mut rng, 4);
            let (c1, c2, pts) = crossover(&mut rng, &x, &y, 0.9, &limits);
            for c in [&c1, &c2] {
                c.validate(5).unwrap();
                assert!(limits.admits(c));
            }
            if pts.a_copied {
                copies += 1;
                assert!(c1.bit_eq(&x));
                // The rejected child really did break a limit.
                let raw = x.replace_subtree(pts.a, &y.nodes()[y.subtree(pts.b)]);
                assert!(!limits.admits(&raw));
            } else {
                let expect = x.replace_subtree(pts.a, &y.nodes()[y.subtree(pts.b)]);
                assert!(expect.bit_eq(&c1));
                assert!(is_one_swap(&c1, &x, &y));
            }
            if !pts.b_copied {
                assert!(is_one_swap(&c2, &y, &x));
            } else {
                assert!(c2.bit_eq(&y));
            }
        }
        assert!(copies > 0, "the limits were never exercised");
    }

    #[test]
    fn point_choice_is_ninety_percent_internal() {
        let p = prims();
        let b = TreeBuilder::new(&p, 0.6);
        let mut rng = stream(3, 0, 0, Purpose::BREED);
        let t = b.full(&mut rng, 3);
        let n = 20_000;
        let internal = (0..n)
            .filter(|_| !t.nodes()[pick_point(&mut rng, &t, 0.9)].kind.is_leaf())
            .count();
        // Binomial(n, 0.9): sd = sqrt(n * 0.09) ~ 42; allow 5 sd.
        assert!(
            (internal as f64 - 0.9 * n as f64).abs() < 5.0 * 42.5,
            "{internal}"
        );
        let leaf = Tree::leaf(crate::tree::NodeKind::Var(0));
        assert_eq!(pick_point(&mut rng, &leaf, 0.9), 0);
    }

    #[test]
    fn mutation_replaces_one_subtree_within_limits() {
        let p = prims();
        let b = TreeBuilder::new(&p, 0.6);
        let limits = Limits {
            max_depth: 7,
            max_nodes: Some(80),
        };
        let spec = MutationSpec {
            min_depth: 0,
            max_depth: 4,
            internal_prob: 0.9,
        };
        let mut rng = stream(4, 0, 0, Purpose::BREED);
        for _ in 0..300 {
            let x = b.full(&mut rng, 5);
            let (c, i) = mutate(&mut rng, &x, &b, &spec, &limits);
            c.validate(5).unwrap();
            assert!(limits.admits(&c));
            // Everything outside the mutated subtree is unchanged.
            let r = x.subtree(i);
            let new_len = c.len() - (x.len() - r.len());
            assert!(x.nodes()[..i]
                .iter()
                .zip(c.nodes())
                .all(|(p, q)| p.kind.bit_eq(q.kind)));
            assert!(x.nodes()[r.end..]
                .iter()
                .zip(&c.nodes()[i + new_len..])
                .all(|(p, q)| p.kind.bit_eq(q.kind)));
            let inserted = Tree::from_nodes(c.nodes()[i..i + new_len].to_vec()).unwrap();
            assert!(inserted.depth() <= 4);
        }
    }
}
