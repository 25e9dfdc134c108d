//! Evaluating one tree over many fitness cases at once (Operon's way), for symbolic regression
//! and any problem whose fitness is a sum over a data set.
//!
//! [`Tree::eval`] and the tapes ([`crate::tape`]) evaluate a tree against one input vector: the
//! dispatch on every node's function is paid once per case. [`eval_cases`] walks the tree once
//! per *chunk* of up to [`CHUNK`] cases instead, and every node becomes one tight loop over the
//! chunk's lanes (which the compiler vectorises for `+ - * %`, `H` and `K`), so the dispatch is
//! paid once per node per chunk. No compilation step: the prefix nodes are read back to front
//! (a postfix order in which each function finds its first operand on top of the stack), with a
//! stack of chunk-wide rows in caller-owned scratch ([`CasesScratch`]).
//!
//! Inputs are columns: `columns[v][i]` is variable `v` at case `i`. Results are bit-identical
//! to [`Tree::eval`] at every case (NaN, infinities and signed zeros included): each lane of a
//! function node is exactly one [`Func::apply`] on the same operand values in the same order.
//!
//! Measured (`examples/symreg.rs`, trees of the quintic runs, 20 cases): see the crate README.

use crate::primitives::Func;
use crate::tree::{NodeKind, Tree};

/// Cases per chunk: the width of every row of the stack. A tree's walk is repeated once per
/// chunk; the last chunk may be narrower.
pub const CHUNK: usize = 64;

/// Why [`eval_cases`] could not evaluate a tree.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum CasesError {
    /// The tree reads a variable with no column.
    #[error("the tree reads variable {var} but only {columns} columns were given")]
    MissingColumn {
        /// The variable index read.
        var: usize,
        /// Number of columns given.
        columns: usize,
    },
    /// A column the tree reads has fewer values than there are cases (outputs).
    #[error("column {var} has {got} values but {cases} cases were asked for")]
    ShortColumn {
        /// The variable index.
        var: usize,
        /// Length of its column.
        got: usize,
        /// Number of cases (`out.len()`).
        cases: usize,
    },
}

/// Scratch memory of [`eval_cases`]: the rows of its stack. Allocate one per thread and reuse
/// it; it grows to the deepest stack met (about the tree depth) and its contents between calls
/// mean nothing.
#[derive(Clone, Debug, Default)]
pub struct CasesScratch {
    rows: Vec<f64>,
}

impl CasesScratch {
    /// Empty scratch; grown on first use.
    pub fn new() -> Self {
        Self::default()
    }
}

/// Evaluate `tree` at every case: `out[i]` becomes the tree's value with variable `v` set to
/// `columns[v][i]`, for `i` in `0..out.len()` (columns may be longer). Bit-identical to
/// `tree.eval(&[columns[0][i], columns[1][i], ...])`; see the module doc.
///
/// Nothing allocates once `scratch` has grown to the tree's stack depth.
pub fn eval_cases(
    tree: &Tree,
    columns: &[&[f64]],
    out: &mut [f64],
    scratch: &mut CasesScratch,
) -> Result<(), CasesError> {
    let cases = out.len();
    for node in tree.nodes() {
        if let NodeKind::Var(v) = node.kind {
            let var = usize::from(v);
            let Some(col) = columns.get(var) else {
                return Err(CasesError::MissingColumn {
                    var,
                    columns: columns.len(),
                });
            };
            if col.len() < cases {
                return Err(CasesError::ShortColumn {
                    var,
                    got: col.len(),
                    cases,
                });
            }
        }
    }
    for (start, chunk) in (0..).step_by(CHUNK).zip(out.chunks_mut(CHUNK)) {
        eval_chunk(tree, columns, start, chunk, &mut scratch.rows);
    }
    Ok(())
}

/// One chunk: cases `start..start + out.len()`, `out.len() <= CHUNK`. Row `k` of the stack is
/// `rows[k * CHUNK..][..w]`.
fn eval_chunk(tree: &Tree, columns: &[&[f64]], start: usize, out: &mut [f64], rows: &mut Vec<f64>) {
    let w = out.len();
    let mut top = 0; // rows in use
    for node in tree.nodes().iter().rev() {
        match node.kind {
            NodeKind::Var(v) => {
                let row = push(rows, top, w);
                row.copy_from_slice(&columns[usize::from(v)][start..start + w]);
                top += 1;
            }
            NodeKind::Const(c) => {
                push(rows, top, w).fill(c);
                top += 1;
            }
            NodeKind::Func(f) if f.arity() == 1 => {
                let a = &mut rows[(top - 1) * CHUNK..][..w];
                match f {
                    Func::H => unary(a, |x| Func::H.apply(x, 0.0)),
                    Func::K => unary(a, |x| Func::K.apply(x, 0.0)),
                    Func::Sin => unary(a, |x| Func::Sin.apply(x, 0.0)),
                    Func::Cos => unary(a, |x| Func::Cos.apply(x, 0.0)),
                    _ => unary(a, |x| f.apply(x, 0.0)),
                }
            }
            NodeKind::Func(f) => {
                // Top row: the first operand; the row below: the second, overwritten by the
                // result.
                let (below, above) = rows.split_at_mut((top - 1) * CHUNK);
                let a = &above[..w];
                let b = &mut below[(top - 2) * CHUNK..][..w];
                match f {
                    Func::Add => binary(a, b, |x, y| Func::Add.apply(x, y)),
                    Func::Sub => binary(a, b, |x, y| Func::Sub.apply(x, y)),
                    Func::Mul => binary(a, b, |x, y| Func::Mul.apply(x, y)),
                    Func::Div => binary(a, b, |x, y| Func::Div.apply(x, y)),
                    _ => binary(a, b, |x, y| f.apply(x, y)),
                }
                top -= 1;
            }
        }
    }
    debug_assert_eq!(top, 1, "a valid tree leaves one row");
    out.copy_from_slice(&rows[..w]);
}

/// Row `top` (`w` lanes), growing the stack if needed.
#[inline(always)]
fn push(rows: &mut Vec<f64>, top: usize, w: usize) -> &mut [f64] {
    if rows.len() < (top + 1) * CHUNK {
        rows.resize((top + 1) * CHUNK, 0.0);
    }
    &mut rows[top * CHUNK..][..w]
}

#[inline(always)]
fn unary(a: &mut [f64], f: impl Fn(f64) -> f64) {
    for x in a {
        *x = f(*x);
    }
}

/// `b[i] = f(a[i], b[i])`.
#[inline(always)]
fn binary(a: &[f64], b: &mut [f64], f: impl Fn(f64, f64) -> f64) {
    for (y, &x) in b.iter_mut().zip(a) {
        *y = f(x, *y);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::primitives::PrimitiveSet;
    use crate::sexpr::{parse_with, ParseOptions};

    fn tree(src: &str) -> Tree {
        let p = PrimitiveSet::new(vec!["x".into(), "y".into()], Func::ALL.to_vec(), None);
        parse_with(src, &p, &ParseOptions::default()).unwrap()
    }

    #[test]
    fn matches_tree_eval_bit_for_bit_across_chunks() {
        let specials = [
            0.0,
            -0.0,
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            1e-300,
        ];
        let xs: Vec<f64> = (0..150)
            .map(|i| specials.get(i % 9).copied().unwrap_or(i as f64 / 7.0 - 9.0))
            .collect();
        let ys: Vec<f64> = xs.iter().map(|x| 0.5 - x * 1.5).rev().collect();
        let mut scratch = CasesScratch::new();
        for src in [
            "x",
            "2.5",
            "(% x y)",
            "(- (* x (* y x)) (+ y (% x 0.0)))",
            "(sin (cos (H (K (- y x)))))",
            "(+ (* (* x x) (* x x)) (+ (* (* x x) x) (+ (* x x) x)))",
            "(% (- (K x) (H y)) (* (sin x) (cos (% y x))))",
        ] {
            let t = tree(src);
            for n in [0, 1, 20, CHUNK, CHUNK + 1, 150] {
                let mut out = vec![0.0; n];
                eval_cases(&t, &[&xs, &ys], &mut out, &mut scratch).unwrap();
                for (i, got) in out.iter().enumerate() {
                    let want = t.eval(&[xs[i], ys[i]]);
                    assert_eq!(got.to_bits(), want.to_bits(), "{src} case {i}");
                }
            }
        }
    }

    #[test]
    fn missing_or_short_columns_are_errors() {
        let t = tree("(+ x y)");
        let mut s = CasesScratch::new();
        let mut out = [0.0; 3];
        assert_eq!(
            eval_cases(&t, &[&[1.0; 3]], &mut out, &mut s),
            Err(CasesError::MissingColumn { var: 1, columns: 1 })
        );
        assert_eq!(
            eval_cases(&t, &[&[1.0; 3], &[2.0; 2]], &mut out, &mut s),
            Err(CasesError::ShortColumn {
                var: 1,
                got: 2,
                cases: 3
            })
        );
        assert!(eval_cases(&t, &[&[1.0; 4], &[2.0; 3]], &mut out, &mut s).is_ok());
        assert_eq!(out, [3.0; 3]);
    }
}
