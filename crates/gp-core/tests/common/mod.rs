//! Test-only random trees and inputs shared by the integration tests and the `group_eval`
//! benchmark (which includes this file by path). The real initialisation lives in `init.rs`;
//! this generator only has to reach every node kind, constant class and shape quickly.

// Each test binary uses a different subset of these helpers.
#![allow(dead_code)]

use gp_core::{Func, NodeKind, PrimitiveSet, Tree};
use rand::Rng;
use rand_chacha::ChaCha8Rng;

/// Which constants the generator draws.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Consts {
    /// Moderate finite values in [-10, 10], rounded to a few digits (most ERCs look like this).
    Moderate,
    /// Everything: moderate values, tiny and huge magnitudes, signed zeros, subnormals,
    /// infinities, NaNs with odd payloads and completely random bit patterns.
    Any,
}

/// Parameters of [`random_tree`].
#[derive(Clone, Debug)]
pub struct Gen {
    /// Number of input variables (`Var(0..num_vars)`).
    pub num_vars: u16,
    /// Functions to draw from.
    pub functions: Vec<Func>,
    /// Maximum depth (a single node has depth 0).
    pub max_depth: usize,
    /// Probability that a node above the depth limit is a leaf.
    pub leaf_prob: f64,
    /// Probability that a leaf is a constant rather than a variable.
    pub const_prob: f64,
    /// Constant classes.
    pub consts: Consts,
}

impl Gen {
    /// The paper's function set over `num_vars` variables.
    pub fn paper(num_vars: u16) -> Gen {
        Gen {
            num_vars,
            functions: PrimitiveSet::paper_functions(),
            max_depth: 8,
            leaf_prob: 0.3,
            const_prob: 0.3,
            consts: Consts::Moderate,
        }
    }
}

/// A primitive set matching a generator: variables `v0..`, all of `Func::ALL` listed.
pub fn prims_for(num_vars: u16) -> PrimitiveSet {
    let names = (0..num_vars).map(|i| format!("v{i}")).collect();
    PrimitiveSet::new(names, Func::ALL.to_vec(), Some((-10.0, 10.0)))
}

/// A constant of the given class.
pub fn random_const(rng: &mut ChaCha8Rng, consts: Consts) -> f64 {
    let moderate = |rng: &mut ChaCha8Rng| {
        let x: f64 = rng.random_range(-10.0..10.0);
        // Half of them short decimals, half full-precision doubles.
        if rng.random_bool(0.5) {
            (x * 1e4).round() / 1e4
        } else {
            x
        }
    };
    match consts {
        Consts::Moderate => moderate(rng),
        Consts::Any => match rng.random_range(0..12) {
            0 => 0.0,
            1 => -0.0,
            2 => rng.random_range(-1.0..1.0) * 1e-300,
            3 => rng.random_range(-1.0..1.0) * 1e300,
            4 => f64::from_bits(rng.random_range(1..1u64 << 52)), // subnormal
            5 => [
                f64::INFINITY,
                f64::NEG_INFINITY,
                f64::MAX,
                f64::MIN_POSITIVE,
            ][rng.random_range(0..4)],
            6 => f64::NAN,
            7 => f64::from_bits(
                0x7ff0_0000_0000_0000
                    | rng.random_range(1..1u64 << 52)
                    | (u64::from(rng.random_bool(0.5)) << 63),
            ),
            8 => f64::from_bits(rng.random()),
            _ => moderate(rng),
        },
    }
}

/// A random tree (grow method with a depth limit).
pub fn random_tree(rng: &mut ChaCha8Rng, g: &Gen) -> Tree {
    let mut kinds = Vec::new();
    grow(rng, g, 0, &mut kinds);
    Tree::from_prefix(&kinds).expect("grow emits one complete prefix expression")
}

fn grow(rng: &mut ChaCha8Rng, g: &Gen, depth: usize, kinds: &mut Vec<NodeKind>) {
    let leaf = g.functions.is_empty() || depth >= g.max_depth || rng.random_bool(g.leaf_prob);
    if leaf {
        kinds.push(random_leaf(rng, g));
        return;
    }
    let f = g.functions[rng.random_range(0..g.functions.len())];
    kinds.push(NodeKind::Func(f));
    for _ in 0..f.arity() {
        grow(rng, g, depth + 1, kinds);
    }
}

fn random_leaf(rng: &mut ChaCha8Rng, g: &Gen) -> NodeKind {
    if g.num_vars == 0 || rng.random_bool(g.const_prob) {
        NodeKind::Const(random_const(rng, g.consts))
    } else {
        NodeKind::Var(rng.random_range(0..g.num_vars))
    }
}

/// A random tree of exactly `size` nodes (binary children split their sizes within the middle
/// half), for benchmarks that need a given total node count.
pub fn random_tree_of_size(rng: &mut ChaCha8Rng, g: &Gen, size: usize) -> Tree {
    let unary: Vec<Func> = g
        .functions
        .iter()
        .copied()
        .filter(|f| f.arity() == 1)
        .collect();
    let binary: Vec<Func> = g
        .functions
        .iter()
        .copied()
        .filter(|f| f.arity() == 2)
        .collect();
    let mut kinds = Vec::with_capacity(size);
    // Explicit stack of subtree sizes still to build, in prefix order.
    let mut todo = vec![size.max(1)];
    while let Some(n) = todo.pop() {
        if n == 1 {
            kinds.push(random_leaf(rng, g));
            continue;
        }
        let can_unary = !unary.is_empty();
        let can_binary = !binary.is_empty() && n >= 3;
        let p_unary = unary.len() as f64 / g.functions.len() as f64;
        if can_unary && (!can_binary || rng.random_bool(p_unary)) {
            kinds.push(NodeKind::Func(unary[rng.random_range(0..unary.len())]));
            todo.push(n - 1);
        } else if can_binary {
            kinds.push(NodeKind::Func(binary[rng.random_range(0..binary.len())]));
            // Children split within the middle half, so large trees stay fairly shallow.
            let m = n - 1;
            let lo = (m / 4).max(1);
            let left = rng.random_range(lo..=m - lo);
            // Pushed in reverse: the left child is built first.
            todo.push(n - 1 - left);
            todo.push(left);
        } else {
            // No function can make a subtree of this size: a leaf (the tree comes out smaller).
            kinds.push(random_leaf(rng, g));
        }
    }
    Tree::from_prefix(&kinds).expect("the sized generator emits one complete prefix expression")
}

/// A random input vector; with `specials`, about one entry in eight is NaN, an infinity, a
/// signed zero or an extreme magnitude.
pub fn random_inputs(rng: &mut ChaCha8Rng, n: usize, specials: bool) -> Vec<f64> {
    (0..n)
        .map(|_| {
            if specials && rng.random_bool(0.125) {
                [
                    f64::NAN,
                    f64::INFINITY,
                    f64::NEG_INFINITY,
                    0.0,
                    -0.0,
                    1e308,
                    -1e308,
                    5e-324,
                    f64::from_bits(0xfff8_0000_0000_0001),
                ][rng.random_range(0..9)]
            } else {
                rng.random_range(-3.0..3.0)
            }
        })
        .collect()
}
