//! # gp-core: genetic programming over flat trees, in groups
//!
//! A tree is a flat vector of [`Node`]s in prefix order; each node carries its subtree length,
//! so a subtree is a slice and crossover is a splice. A *group* holds one tree from each of K
//! sub-populations (the paper's heterogeneous populations); selection and evaluation act on
//! groups.
//!
//! This crate knows nothing of physics or MPI: problems plug in through an evaluator interface
//! that scores a batch of groups.

pub mod infix;
pub mod primitives;
pub mod sexpr;
pub mod tree;

pub use primitives::{Func, PrimitiveSet, Terminal};
pub use tree::{Node, NodeKind, Tree, TreeError};
