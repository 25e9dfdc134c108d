//! Flat GP trees in prefix order.
//!
//! A [`Tree`] is a `Vec<Node>` in prefix (Polish) order. Every node stores the length of the
//! subtree it roots (itself included), so the subtree at `i` is `nodes[i..i + nodes[i].size]`,
//! a contiguous slice. Depth is counted as lil-gp does: a single node has depth 0.
//!
//! Invariants of a valid tree (checked by [`Tree::validate`], kept by every constructor and
//! operator in this crate):
//! - the nodes form exactly one complete prefix expression;
//! - `nodes[i].size == 1 + sum of the sizes of its children`;
//! - every `Var` index is below the number of input variables of the primitive set in use.

use crate::primitives::Func;
use serde::{Deserialize, Serialize};
use std::ops::Range;

/// What a node is.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum NodeKind {
    /// An internal node applying a function to its children.
    Func(Func),
    /// A leaf reading input-vector slot `i`.
    Var(u16),
    /// A leaf holding a constant (an ephemeral random constant once drawn).
    Const(f64),
}

impl NodeKind {
    /// Number of children.
    #[inline]
    pub fn arity(self) -> usize {
        match self {
            NodeKind::Func(f) => f.arity(),
            NodeKind::Var(_) | NodeKind::Const(_) => 0,
        }
    }

    /// True for leaves (variables and constants).
    #[inline]
    pub fn is_leaf(self) -> bool {
        self.arity() == 0
    }

    /// Equality that compares constants by bit pattern, so `NaN == NaN` and `0.0 != -0.0`.
    /// Used for duplicate detection and hashing.
    pub fn bit_eq(self, other: NodeKind) -> bool {
        match (self, other) {
            (NodeKind::Const(a), NodeKind::Const(b)) => a.to_bits() == b.to_bits(),
            (a, b) => a == b,
        }
    }
}

/// One node of a flat tree.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Node {
    /// What the node is.
    pub kind: NodeKind,
    /// Length of the subtree rooted here, this node included (1 for a leaf).
    pub size: u32,
}

/// Why a node sequence is not a valid tree.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum TreeError {
    /// The sequence is empty.
    #[error("empty tree")]
    Empty,
    /// The prefix expression ends before every function has its arguments.
    #[error("incomplete expression: node {0} is missing arguments")]
    Incomplete(usize),
    /// Nodes remain after the first complete expression.
    #[error("trailing nodes after position {0}")]
    Trailing(usize),
    /// A stored subtree size disagrees with the structure.
    #[error("node {index} stores size {stored} but roots {actual} nodes")]
    BadSize {
        /// Node position.
        index: usize,
        /// Size stored in the node.
        stored: u32,
        /// Size implied by the structure.
        actual: u32,
    },
    /// A variable index is out of range.
    #[error("node {index} reads variable {var} but only {num_vars} exist")]
    BadVar {
        /// Node position.
        index: usize,
        /// The variable index.
        var: u16,
        /// Number of input variables.
        num_vars: usize,
    },
}

/// A GP tree: nodes in prefix order, each with its subtree length.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Tree {
    nodes: Vec<Node>,
}

impl Tree {
    /// Build a tree from node kinds in prefix order, computing subtree sizes.
    pub fn from_prefix(kinds: &[NodeKind]) -> Result<Tree, TreeError> {
        if kinds.is_empty() {
            return Err(TreeError::Empty);
        }
        let sizes = subtree_sizes(kinds)?;
        let nodes = kinds
            .iter()
            .zip(sizes)
            .map(|(&kind, size)| Node { kind, size })
            .collect();
        Ok(Tree { nodes })
    }

    /// Wrap nodes that already carry sizes, checking every invariant except variable range.
    pub fn from_nodes(nodes: Vec<Node>) -> Result<Tree, TreeError> {
        let t = Tree { nodes };
        t.validate(usize::MAX)?;
        Ok(t)
    }

    /// A single-leaf tree.
    pub fn leaf(kind: NodeKind) -> Tree {
        debug_assert!(kind.is_leaf());
        Tree {
            nodes: vec![Node { kind, size: 1 }],
        }
    }

    /// The nodes, in prefix order.
    #[inline]
    pub fn nodes(&self) -> &[Node] {
        &self.nodes
    }

    /// Set the value of the constant leaf at `i` (the structure is unchanged); false, and no
    /// change, if node `i` is not a constant.
    pub fn set_const(&mut self, i: usize, value: f64) -> bool {
        match self.nodes.get_mut(i) {
            Some(n) if matches!(n.kind, NodeKind::Const(_)) => {
                n.kind = NodeKind::Const(value);
                true
            }
            _ => false,
        }
    }

    /// Number of nodes.
    #[inline]
    pub fn len(&self) -> usize {
        self.nodes.len()
    }

    /// Always false: a valid tree has at least one node.
    #[inline]
    pub fn is_empty(&self) -> bool {
        self.nodes.is_empty()
    }

    /// Index range of the subtree rooted at node `i`.
    #[inline]
    pub fn subtree(&self, i: usize) -> Range<usize> {
        i..i + self.nodes[i].size as usize
    }

    /// Indices of the children of node `i`, in order.
    pub fn children(&self, i: usize) -> impl Iterator<Item = usize> + '_ {
        let arity = self.nodes[i].kind.arity();
        let mut next = i + 1;
        (0..arity).map(move |_| {
            let c = next;
            next += self.nodes[c].size as usize;
            c
        })
    }

    /// Depth of the whole tree (a single node has depth 0).
    pub fn depth(&self) -> usize {
        self.subtree_depth(0)
    }

    /// Depth of the subtree rooted at node `i` (a leaf has depth 0).
    pub fn subtree_depth(&self, i: usize) -> usize {
        // Walk the subtree keeping, for each open function, how many arguments remain.
        let range = self.subtree(i);
        let mut pending: Vec<usize> = Vec::with_capacity(16);
        let mut max_depth = 0;
        for node in &self.nodes[range] {
            let d = pending.len();
            max_depth = max_depth.max(d);
            let arity = node.kind.arity();
            if arity > 0 {
                pending.push(arity);
            } else {
                while let Some(top) = pending.last_mut() {
                    *top -= 1;
                    if *top == 0 {
                        pending.pop();
                    } else {
                        break;
                    }
                }
            }
        }
        max_depth
    }

    /// Depth of every node (distance from the root; the root has depth 0).
    pub fn node_depths(&self) -> Vec<usize> {
        let mut depths = vec![0; self.nodes.len()];
        for i in 0..self.nodes.len() {
            let d = depths[i];
            for c in self.children(i) {
                depths[c] = d + 1;
            }
        }
        depths
    }

    /// A new tree with the subtree at `i` replaced by `replacement` (a whole tree's nodes).
    /// Sizes of the ancestors of `i` are updated; nothing else changes.
    pub fn replace_subtree(&self, i: usize, replacement: &[Node]) -> Tree {
        let range = self.subtree(i);
        let old = range.len() as i64;
        let new = replacement.len() as i64;
        let mut nodes = Vec::with_capacity(self.nodes.len() + replacement.len() - range.len());
        nodes.extend_from_slice(&self.nodes[..range.start]);
        nodes.extend_from_slice(replacement);
        nodes.extend_from_slice(&self.nodes[range.end..]);
        // Ancestors of i are exactly the earlier nodes whose subtree contains i.
        for (j, node) in self.nodes[..i].iter().enumerate() {
            if j + node.size as usize > i {
                nodes[j].size = (node.size as i64 - old + new) as u32;
            }
        }
        Tree { nodes }
    }

    /// Evaluate against an input vector by recursive tree walking. This is the reference
    /// semantics; compiled forms must agree with it bit for bit.
    pub fn eval(&self, inputs: &[f64]) -> f64 {
        eval_at(&self.nodes, 0, inputs).0
    }

    /// Check the structural invariants; `num_vars` bounds variable indices.
    pub fn validate(&self, num_vars: usize) -> Result<(), TreeError> {
        if self.nodes.is_empty() {
            return Err(TreeError::Empty);
        }
        let kinds: Vec<NodeKind> = self.nodes.iter().map(|n| n.kind).collect();
        let sizes = subtree_sizes(&kinds)?;
        for (index, (node, actual)) in self.nodes.iter().zip(sizes).enumerate() {
            if node.size != actual {
                return Err(TreeError::BadSize {
                    index,
                    stored: node.size,
                    actual,
                });
            }
            if let NodeKind::Var(var) = node.kind {
                if var as usize >= num_vars {
                    return Err(TreeError::BadVar {
                        index,
                        var,
                        num_vars,
                    });
                }
            }
        }
        Ok(())
    }

    /// Structural equality comparing constants by bit pattern.
    pub fn bit_eq(&self, other: &Tree) -> bool {
        self.nodes.len() == other.nodes.len()
            && self
                .nodes
                .iter()
                .zip(&other.nodes)
                .all(|(a, b)| a.kind.bit_eq(b.kind))
    }
}

fn eval_at(nodes: &[Node], i: usize, inputs: &[f64]) -> (f64, usize) {
    match nodes[i].kind {
        NodeKind::Var(v) => (inputs[v as usize], i + 1),
        NodeKind::Const(c) => (c, i + 1),
        NodeKind::Func(f) => {
            let (a, next) = eval_at(nodes, i + 1, inputs);
            if f.arity() == 1 {
                (f.apply(a, 0.0), next)
            } else {
                let (b, next) = eval_at(nodes, next, inputs);
                (f.apply(a, b), next)
            }
        }
    }
}

/// Subtree sizes of a prefix sequence, or why it is not one complete expression.
fn subtree_sizes(kinds: &[NodeKind]) -> Result<Vec<u32>, TreeError> {
    let n = kinds.len();
    let mut sizes = vec![0u32; n];
    // Scan from the back: a stack of sizes of completed subtrees.
    let mut stack: Vec<u32> = Vec::with_capacity(32);
    for i in (0..n).rev() {
        let arity = kinds[i].arity();
        if stack.len() < arity {
            return Err(TreeError::Incomplete(i));
        }
        let mut size = 1u32;
        for _ in 0..arity {
            size += stack.pop().expect("checked above");
        }
        sizes[i] = size;
        stack.push(size);
    }
    if stack.len() != 1 {
        // More than one complete expression: the first one ends at sizes[0].
        return Err(TreeError::Trailing(sizes[0] as usize));
    }
    Ok(sizes)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn v(i: u16) -> NodeKind {
        NodeKind::Var(i)
    }
    fn f(x: Func) -> NodeKind {
        NodeKind::Func(x)
    }

    #[test]
    fn sizes_and_depth_of_small_tree() {
        // (+ (* x0 x1) (H x2))
        let t =
            Tree::from_prefix(&[f(Func::Add), f(Func::Mul), v(0), v(1), f(Func::H), v(2)]).unwrap();
        let sizes: Vec<u32> = t.nodes().iter().map(|n| n.size).collect();
        assert_eq!(sizes, vec![6, 3, 1, 1, 2, 1]);
        assert_eq!(t.depth(), 2);
        assert_eq!(t.subtree_depth(4), 1);
        assert_eq!(Tree::leaf(v(0)).depth(), 0);
        assert_eq!(t.node_depths(), vec![0, 1, 2, 2, 1, 2]);
        assert_eq!(t.children(0).collect::<Vec<_>>(), vec![1, 4]);
        assert_eq!(t.eval(&[2.0, 3.0, -1.0]), 6.0);
        t.validate(3).unwrap();
        assert!(t.validate(2).is_err());
    }

    #[test]
    fn malformed_prefix_is_rejected() {
        assert_eq!(Tree::from_prefix(&[]), Err(TreeError::Empty));
        assert_eq!(
            Tree::from_prefix(&[f(Func::Add), v(0)]),
            Err(TreeError::Incomplete(0))
        );
        assert_eq!(
            Tree::from_prefix(&[v(0), v(1)]),
            Err(TreeError::Trailing(1))
        );
    }

    #[test]
    fn replace_subtree_keeps_sizes_consistent() {
        let t =
            Tree::from_prefix(&[f(Func::Add), f(Func::Mul), v(0), v(1), f(Func::H), v(2)]).unwrap();
        let r = Tree::from_prefix(&[f(Func::K), f(Func::Sub), v(2), v(2)]).unwrap();
        let u = t.replace_subtree(2, r.nodes());
        u.validate(3).unwrap();
        assert_eq!(u.len(), 9);
        assert_eq!(u.depth(), 4);
        let w = u.replace_subtree(0, Tree::leaf(v(1)).nodes());
        assert_eq!(w.len(), 1);
        w.validate(3).unwrap();
    }

    #[test]
    fn h_and_k_conventions() {
        assert_eq!(Func::H.apply(0.0, 0.0), 1.0);
        assert_eq!(Func::H.apply(-0.0, 0.0), 1.0);
        assert_eq!(Func::H.apply(-1e-300, 0.0), 0.0);
        assert_eq!(Func::H.apply(f64::NAN, 0.0), 0.0);
        assert_eq!(Func::K.apply(2.5, 0.0), 2.5);
        assert_eq!(Func::K.apply(-2.5, 0.0), 0.0);
        assert_eq!(Func::K.apply(f64::NAN, 0.0), 0.0);
        assert_eq!(Func::Div.apply(1.0, 0.0), 1.0);
        assert_eq!(Func::Div.apply(1.0, 4.0), 0.25);
    }
}
