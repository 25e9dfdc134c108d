//! Groups: one tree from each of K sub-populations, the unit of selection and evaluation.
//!
//! The paper's "heterogeneous populations" are K = 12 sub-populations whose members at the same
//! index form one feedback network. Here a population is a `Vec<Group>` and a group holds its K
//! trees in position order; position `k` of every group belongs to sub-population `k` and is
//! built from primitive set `k`. Team operators ([`crate::engine::breed`]) act position-wise.

use crate::rng::mix64;
use crate::tree::{NodeKind, Tree};
use serde::{Deserialize, Serialize};

/// One individual of the engine: a tree for each sub-population position.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Group {
    /// The trees, indexed by position `0..K`.
    pub trees: Vec<Tree>,
}

impl Group {
    /// A group of these trees.
    pub fn new(trees: Vec<Tree>) -> Group {
        Group { trees }
    }

    /// Number of positions K.
    pub fn len(&self) -> usize {
        self.trees.len()
    }

    /// True for a group of no trees (never built by the engine).
    pub fn is_empty(&self) -> bool {
        self.trees.is_empty()
    }

    /// Structural equality of every tree, comparing constants by bit pattern.
    pub fn bit_eq(&self, other: &Group) -> bool {
        self.trees.len() == other.trees.len()
            && self
                .trees
                .iter()
                .zip(&other.trees)
                .all(|(a, b)| a.bit_eq(b))
    }

    /// Total number of nodes over all positions.
    pub fn total_nodes(&self) -> usize {
        self.trees.iter().map(Tree::len).sum()
    }
}

/// A 64-bit structural hash of a tree (constants by bit pattern), stable across runs, builds
/// and platforms. Used for duplicate rejection and diversity statistics, where a collision
/// (probability about n^2 / 2^65) would only miscount one tree.
pub fn tree_hash(tree: &Tree) -> u64 {
    let mut h = 0x243F_6A88_85A3_08D3u64;
    for node in tree.nodes() {
        let word = match node.kind {
            NodeKind::Func(f) => 1 | (f as u64) << 8,
            NodeKind::Var(v) => 2 | (v as u64) << 8,
            NodeKind::Const(c) => {
                h = mix64(h ^ 3);
                c.to_bits()
            }
        };
        h = mix64(h ^ word);
    }
    h
}

/// A 64-bit structural hash of a whole group (order of positions matters).
pub fn group_hash(group: &Group) -> u64 {
    group
        .trees
        .iter()
        .fold(GROUP_HASH_SEED, |h, t| fold_group_hash(h, tree_hash(t)))
}

/// The start of [`group_hash`]'s fold over its trees' hashes.
pub const GROUP_HASH_SEED: u64 = 0x1319_8A2E_0370_7344;

/// One step of [`group_hash`]: the hash so far `h` and the next tree's [`tree_hash`].
#[inline]
pub fn fold_group_hash(h: u64, tree: u64) -> u64 {
    mix64(h ^ tree)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::primitives::Func;

    #[test]
    fn hash_separates_structure_and_constant_bits() {
        let a = Tree::from_prefix(&[
            NodeKind::Func(Func::Add),
            NodeKind::Var(0),
            NodeKind::Var(1),
        ])
        .unwrap();
        let b = Tree::from_prefix(&[
            NodeKind::Func(Func::Add),
            NodeKind::Var(1),
            NodeKind::Var(0),
        ])
        .unwrap();
        assert_ne!(tree_hash(&a), tree_hash(&b));
        assert_eq!(tree_hash(&a), tree_hash(&a.clone()));
        let z = Tree::leaf(NodeKind::Const(0.0));
        let nz = Tree::leaf(NodeKind::Const(-0.0));
        assert_ne!(tree_hash(&z), tree_hash(&nz));
        let g1 = Group::new(vec![a.clone(), b.clone()]);
        let g2 = Group::new(vec![b, a]);
        assert_ne!(group_hash(&g1), group_hash(&g2));
        assert!(g1.bit_eq(&g1.clone()));
        assert!(!g1.bit_eq(&g2));
    }
}
