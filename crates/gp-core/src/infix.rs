//! Readable infix formulas (the way the paper prints its feedback networks) and algebraic
//! simplification for display and analysis.
//!
//! [`to_infix`] prints a tree exactly as it is: `134.505*(r5y - r2y) + 10.8311*(dr5y - dr2y)`,
//! `H(x)`, `K(x)`. Parentheses are the minimum that still show the tree's grouping: `*` and `/`
//! bind tighter than `+` and `-`, both levels associate to the left, and a right operand of the
//! same level keeps its parentheses (`a - (b - c)`, and also `a + (b + c)`, because
//! floating-point addition is not associative and the printed formula should say which sum the
//! tree computes). Protected division prints as `/`. A negative constant that does not open the
//! formula or a parenthesised group is wrapped, `x*(-3.2)`. A difference from zero, `0 - x`
//! (how a mirrored lateral term is written, [`crate`]'s users' symmetric groups), prints as the
//! negation `-x`, which it equals but for the sign of a zero result. Constants print with at most 6
//! significant digits by default: this is for people, not for storage (use
//! [`crate::sexpr`] for exact text).
//!
//! [`simplify`] folds constants and removes algebraic no-ops; see its documentation for exactly
//! which rewrites are exact and which assume finite values.

use crate::primitives::{Func, PrimitiveSet};
use crate::tree::{NodeKind, Tree};
use std::fmt::Write as _;

/// How [`to_infix_with`] prints.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct InfixOptions {
    /// Significant digits of constants; `None` prints the exact shortest round-trip form
    /// (as [`crate::sexpr`] does). Default `Some(6)`.
    pub significant_digits: Option<usize>,
}

impl Default for InfixOptions {
    fn default() -> Self {
        InfixOptions {
            significant_digits: Some(6),
        }
    }
}

/// Print a tree as an infix formula with default [`InfixOptions`] (6 significant digits).
pub fn to_infix(tree: &Tree, prims: &PrimitiveSet) -> String {
    to_infix_with(tree, prims, &InfixOptions::default())
}

/// Print [`simplify`]`(tree)` as an infix formula with default options.
pub fn to_infix_simplified(tree: &Tree, prims: &PrimitiveSet) -> String {
    to_infix(&simplify(tree), prims)
}

/// Binding strength: higher binds tighter.
fn precedence(kind: NodeKind) -> u8 {
    match kind {
        NodeKind::Func(Func::Add | Func::Sub) => 1,
        NodeKind::Func(Func::Mul | Func::Div) => 2,
        // Leaves and function calls `H(...)` are atoms.
        _ => 3,
    }
}

fn operator(f: Func) -> &'static str {
    match f {
        Func::Add => " + ",
        Func::Sub => " - ",
        Func::Mul => "*",
        Func::Div => "/",
        // Unary functions print as calls, never as operators.
        Func::H | Func::K | Func::Sin | Func::Cos => "",
    }
}

enum Task {
    Node(usize),
    Text(&'static str),
}

/// Print a tree as an infix formula.
///
/// The tree is printed as given (no simplification); the printer is iterative, so any depth is
/// fine. A variable index outside `prims.var_names` prints as `?var<i>`.
pub fn to_infix_with(tree: &Tree, prims: &PrimitiveSet, opts: &InfixOptions) -> String {
    let nodes = tree.nodes();
    let mut out = String::with_capacity(nodes.len() * 6);
    let mut tasks = vec![Task::Node(0)];
    while let Some(task) = tasks.pop() {
        let i = match task {
            Task::Text(s) => {
                out.push_str(s);
                continue;
            }
            Task::Node(i) => i,
        };
        match nodes[i].kind {
            NodeKind::Var(v) => match prims.var_names.get(v as usize) {
                Some(name) => out.push_str(name),
                None => {
                    let _ = write!(out, "?var{v}");
                }
            },
            NodeKind::Const(c) => {
                let text = match opts.significant_digits {
                    Some(d) => compact_number(c, d),
                    None => crate::sexpr::format_const(c),
                };
                // `a - -3` reads badly and `a*-3` worse; a leading minus is fine at the start.
                let opens = out.is_empty() || out.ends_with('(');
                if text.starts_with('-') && !opens {
                    out.push('(');
                    out.push_str(&text);
                    out.push(')');
                } else {
                    out.push_str(&text);
                }
            }
            NodeKind::Func(f) if f.arity() == 1 => {
                out.push_str(f.symbol());
                out.push('(');
                tasks.push(Task::Text(")"));
                tasks.push(Task::Node(i + 1));
            }
            NodeKind::Func(Func::Sub) if matches!(nodes[i + 1].kind, NodeKind::Const(c) if c == 0.0) =>
            {
                // `0 - x` as `-x` (wrapped by its parent like any difference).
                let right = i + 2;
                let wrap = precedence(nodes[right].kind) <= precedence(nodes[i].kind);
                out.push('-');
                if wrap {
                    tasks.push(Task::Text(")"));
                }
                tasks.push(Task::Node(right));
                if wrap {
                    tasks.push(Task::Text("("));
                }
            }
            NodeKind::Func(f) => {
                let p = precedence(nodes[i].kind);
                let left = i + 1;
                let right = left + nodes[left].size as usize;
                let wrap_left = precedence(nodes[left].kind) < p;
                let wrap_right = precedence(nodes[right].kind) <= p;
                // Tasks run last-pushed first, so push the pieces in reverse.
                if wrap_right {
                    tasks.push(Task::Text(")"));
                }
                tasks.push(Task::Node(right));
                if wrap_right {
                    tasks.push(Task::Text("("));
                }
                tasks.push(Task::Text(operator(f)));
                if wrap_left {
                    tasks.push(Task::Text(")"));
                }
                tasks.push(Task::Node(left));
                if wrap_left {
                    tasks.push(Task::Text("("));
                }
            }
        }
    }
    out
}

/// A constant with at most `digits` significant digits (at least 1), trailing zeros removed:
/// `134.505`, `0.001`, `-2`, `1.5e-7`; exponents only outside `[1e-5, 1e6)`.
pub fn compact_number(c: f64, digits: usize) -> String {
    if !c.is_finite() {
        return if c.is_nan() {
            "NaN".to_string()
        } else if c > 0.0 {
            "inf".to_string()
        } else {
            "-inf".to_string()
        };
    }
    if c == 0.0 {
        return if c.is_sign_negative() { "-0" } else { "0" }.to_string();
    }
    let digits = digits.max(1);
    // Round once in scientific form, then lay the rounded digits out.
    let sci = format!("{:.*e}", digits - 1, c);
    let (mantissa, exp) = sci.split_once('e').expect("`{:e}` always has an exponent");
    let exp: i32 = exp.parse().expect("`{:e}` exponent is an integer");
    let negative = mantissa.starts_with('-');
    let ds: String = mantissa.chars().filter(|ch| ch.is_ascii_digit()).collect();
    let mut s = String::new();
    if negative {
        s.push('-');
    }
    if (-5..6).contains(&exp) {
        if exp < 0 {
            s.push_str("0.");
            s.extend(std::iter::repeat_n('0', (-exp - 1) as usize));
            s.push_str(ds.trim_end_matches('0'));
        } else {
            let int_len = exp as usize + 1;
            let padded = format!("{ds:0<int_len$}");
            let (int, frac) = padded.split_at(int_len);
            s.push_str(int);
            let frac = frac.trim_end_matches('0');
            if !frac.is_empty() {
                s.push('.');
                s.push_str(frac);
            }
        }
    } else {
        let (first, rest) = ds.split_at(1);
        s.push_str(first);
        let rest = rest.trim_end_matches('0');
        if !rest.is_empty() {
            s.push('.');
            s.push_str(rest);
        }
        let _ = write!(s, "e{exp}");
    }
    s
}

/// Fold constants and remove algebraic no-ops, bottom up, in one pass (the result is a fixed
/// point: simplifying it again changes nothing).
///
/// Rewrites, where `x` and `y` are (already simplified) subtrees and `0` means `+0.0` or
/// `-0.0`:
///
/// | rewrite | exactness |
/// |---|---|
/// | `f(c1, c2)` → `f.apply(c1, c2)` (constant folding) | exact, bit for bit, for all inputs: it is the same [`Func::apply`] |
/// | `x*1`, `1*x`, `x/1` → `x`; `x + (-0)`, `(-0) + x`, `x - (+0)` → `x` | exact for all inputs |
/// | `K(K x)` → `K x`; `K(H x)` → `H x` | exact for all inputs |
/// | `H(K x)` → `1`; `H(H x)` → `1` | exact for all inputs (`K` and `H` never return a negative or NaN value; `K(NaN) = 0`) |
/// | `x + (+0)`, `(+0) + x`, `x - (-0)` → `x` | exact except the sign of a zero result (`-0 + +0 = +0`) |
/// | `x*0`, `0*x` → `0` | needs `x` finite: `inf*0` and `NaN*0` are NaN; also the sign of zero may differ |
/// | `x - x` → `0` (identical subtrees) | needs `x` finite: `inf - inf` is NaN |
/// | `x / x` → `1` (identical subtrees) | needs `x` finite (`0/0` is `1` by protection, `inf/inf` is NaN) |
///
/// With this crate's functions the sign of a zero can only ever change the sign of a later zero
/// (protected division maps both zeros to `1`, `H(-0) = H(+0) = 1`), so "exact except the sign
/// of zero" means equal under `==`. Hence: simplification is exact (`==`, NaN matching NaN) for
/// every input whenever no intermediate value of the original tree is infinite or NaN; with
/// finite inputs that only fails on overflow. It is meant for display and analysis (dead code,
/// expressed terminals), not for changing what evolution evaluates.
pub fn simplify(tree: &Tree) -> Tree {
    let nodes = tree.nodes();
    // Simplified subtrees in prefix order; processing nodes back to front leaves a node's first
    // child on top of the stack.
    let mut stack: Vec<Vec<NodeKind>> = Vec::with_capacity(32);
    for node in nodes.iter().rev() {
        let simplified = match node.kind {
            NodeKind::Func(f) => {
                let a = stack.pop().expect("children are simplified before parents");
                let b = if f.arity() == 2 {
                    stack.pop().expect("children are simplified before parents")
                } else {
                    Vec::new()
                };
                rewrite(f, a, b)
            }
            leaf => vec![leaf],
        };
        stack.push(simplified);
    }
    let kinds = stack.pop().expect("a tree has a root");
    Tree::from_prefix(&kinds).expect("rewrites keep one complete prefix expression")
}

fn constant(v: &[NodeKind]) -> Option<f64> {
    match v {
        [NodeKind::Const(c)] => Some(*c),
        _ => None,
    }
}

fn same(a: &[NodeKind], b: &[NodeKind]) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| x.bit_eq(*y))
}

fn root(v: &[NodeKind]) -> Option<Func> {
    match v.first() {
        Some(NodeKind::Func(f)) => Some(*f),
        _ => None,
    }
}

/// One rewrite step at a node whose children `a` (and `b`) are already simplified.
fn rewrite(f: Func, a: Vec<NodeKind>, b: Vec<NodeKind>) -> Vec<NodeKind> {
    let ca = constant(&a);
    let cb = constant(&b);
    let zero = |c: Option<f64>| c == Some(0.0);
    let one = |c: Option<f64>| c == Some(1.0);
    match f {
        _ if ca.is_some() && (f.arity() == 1 || cb.is_some()) => {
            let value = f.apply(ca.unwrap_or(0.0), cb.unwrap_or(0.0));
            return vec![NodeKind::Const(value)];
        }
        Func::Add if zero(cb) => return a,
        Func::Add if zero(ca) => return b,
        Func::Sub if zero(cb) => return a,
        Func::Sub if same(&a, &b) => return vec![NodeKind::Const(0.0)],
        Func::Mul if one(cb) => return a,
        Func::Mul if one(ca) => return b,
        Func::Mul if zero(ca) || zero(cb) => return vec![NodeKind::Const(0.0)],
        Func::Div if one(cb) => return a,
        Func::Div if same(&a, &b) => return vec![NodeKind::Const(1.0)],
        Func::K if matches!(root(&a), Some(Func::K | Func::H)) => return a,
        Func::H if matches!(root(&a), Some(Func::K | Func::H)) => {
            return vec![NodeKind::Const(1.0)]
        }
        _ => {}
    }
    let mut v = Vec::with_capacity(1 + a.len() + b.len());
    v.push(NodeKind::Func(f));
    v.extend(a);
    v.extend(b);
    v
}

/// Number of nodes that can affect the output: the size of [`simplify`]`(tree)` (see its
/// exactness notes; dead code under `x*0`, `x - x` and `H(K x)` is not counted).
pub fn expressed_len(tree: &Tree) -> usize {
    simplify(tree).len()
}

/// How often each input variable occurs in the expressed code (the leaves of
/// [`simplify`]`(tree)`), indexed by variable; the vector has `num_vars` entries and occurrences
/// of out-of-range indices are ignored. This is what adaptive terminal weighting should count.
pub fn expressed_var_counts(tree: &Tree, num_vars: usize) -> Vec<u32> {
    let mut counts = vec![0u32; num_vars];
    for node in simplify(tree).nodes() {
        if let NodeKind::Var(v) = node.kind {
            if let Some(c) = counts.get_mut(v as usize) {
                *c += 1;
            }
        }
    }
    counts
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sexpr::{parse_with, ParseOptions};

    fn prims() -> PrimitiveSet {
        let names = ["r5y", "r2y", "dr5y", "dr2y", "n2", "n9", "x", "y", "z"];
        PrimitiveSet::new(
            names.iter().map(|s| s.to_string()).collect(),
            Func::ALL.to_vec(),
            None,
        )
    }

    fn tree(src: &str) -> Tree {
        parse_with(src, &prims(), &ParseOptions::default()).unwrap()
    }

    fn check_infix(src: &str, expected: &str) {
        assert_eq!(to_infix(&tree(src), &prims()), expected, "source {src}");
    }

    fn check_simplify(src: &str, expected: &str) {
        let s = simplify(&tree(src));
        assert_eq!(
            crate::sexpr::to_sexpr(&s, &prims()),
            expected,
            "source {src}"
        );
        // A fixed point: a second pass changes nothing.
        assert!(simplify(&s).bit_eq(&s), "{src}");
    }

    #[test]
    fn prints_the_papers_formula() {
        check_infix(
            "(- (+ (* 134.5054 (- r5y r2y)) (* 10.8311 (- dr5y dr2y))) (+ n2 n9))",
            "134.505*(r5y - r2y) + 10.8311*(dr5y - dr2y) - (n2 + n9)",
        );
        check_infix("(* (+ x y) (K (- x (H z))))", "(x + y)*K(x - H(z))");
    }

    #[test]
    fn parentheses_follow_precedence_and_left_associativity() {
        check_infix("(- x (- y z))", "x - (y - z)");
        check_infix("(- (- x y) z)", "x - y - z");
        check_infix("(+ x (+ y z))", "x + (y + z)");
        check_infix("(+ x (* y z))", "x + y*z");
        check_infix("(* x (* y z))", "x*(y*z)");
        check_infix("(* (* x y) z)", "x*y*z");
        check_infix("(% x (* y z))", "x/(y*z)");
        check_infix("(* (% x y) z)", "x/y*z");
        check_infix("(- (* x y) (* y z))", "x*y - y*z");
        check_infix("(* (- x y) (+ y z))", "(x - y)*(y + z)");
        check_infix("(sin (cos x))", "sin(cos(x))");
        check_infix("x", "x");
    }

    #[test]
    fn negative_constants_are_wrapped_unless_they_open_a_group() {
        check_infix("(* -1.8263 x)", "-1.8263*x");
        check_infix("(* x -3.0)", "x*(-3)");
        check_infix("(- x -3.0)", "x - (-3)");
        check_infix("(+ x (* -2.5 y))", "x + (-2.5)*y");
        check_infix("(* x (* -2.5 y))", "x*(-2.5*y)");
        check_infix("(H -0.0)", "H(-0)");
    }

    /// `0 - x` (a mirrored lateral term) prints as `-x`, parenthesised as a difference would be.
    #[test]
    fn a_difference_from_zero_prints_as_a_negation() {
        check_infix("(- 0.0 x)", "-x");
        check_infix("(- -0.0 x)", "-x");
        check_infix("(- 0.0 (+ x y))", "-(x + y)");
        check_infix("(- 0.0 (* x y))", "-x*y");
        check_infix("(* x (- 0.0 y))", "x*(-y)");
        check_infix("(+ (- 0.0 x) y)", "-x + y");
        check_infix("(- x (- 0.0 y))", "x - (-y)");
        check_infix("(H (- 0.0 x))", "H(-x)");
        check_infix("(- 0.0 -3.0)", "-(-3)");
        check_infix("(- 1.0 x)", "1 - x");
    }

    #[test]
    fn compact_numbers() {
        let cases = [
            (134.5054, "134.505"),
            (10.8311, "10.8311"),
            (3.0, "3"),
            (-2.5, "-2.5"),
            (0.001234567, "0.00123457"),
            (1e-5, "0.00001"),
            (1.5e-7, "1.5e-7"),
            (999999.7, "1e6"),
            (123456.0, "123456"),
            (2e20, "2e20"),
            (0.0, "0"),
            (f64::NEG_INFINITY, "-inf"),
            (f64::NAN, "NaN"),
        ];
        for (c, s) in cases {
            assert_eq!(compact_number(c, 6), s, "{c:?}");
        }
        assert_eq!(compact_number(134.5054, 3), "135");
        let exact = InfixOptions {
            significant_digits: None,
        };
        assert_eq!(
            to_infix_with(&tree("(* 134.5054 x)"), &prims(), &exact),
            "134.5054*x"
        );
    }

    #[test]
    fn simplification_rules() {
        check_simplify("(+ x 0.0)", "x");
        check_simplify("(+ -0.0 x)", "x");
        check_simplify("(- x 0.0)", "x");
        check_simplify("(- 0.0 x)", "(- 0.0 x)");
        check_simplify("(* x 1.0)", "x");
        check_simplify("(* 1.0 (H x))", "(H x)");
        check_simplify("(* (+ x y) 0.0)", "0.0");
        check_simplify("(* -0.0 x)", "0.0");
        check_simplify("(- (* x y) (* x y))", "0.0");
        check_simplify("(- (* x y) (* y x))", "(- (* x y) (* y x))");
        check_simplify("(% (+ x 1.0) (+ x 1.0))", "1.0");
        check_simplify("(% x 1.0)", "x");
        check_simplify("(K (K x))", "(K x)");
        check_simplify("(K (H x))", "(H x)");
        check_simplify("(H (K x))", "1.0");
        check_simplify("(H (H x))", "1.0");
        check_simplify("(+ (* 2.0 3.0) (H -1.0))", "6.0");
        check_simplify("(% 1.0 0.0)", "1.0");
        // Cascades: children are simplified first, so parents see the result.
        check_simplify("(* x (H (K (K y))))", "x");
        check_simplify("(+ (* x (- y y)) (K (K (K z))))", "(K z)");
        check_simplify("(H (+ (* x 0.0) -1.0))", "0.0");
    }

    /// Rewrites documented as exact for all inputs, checked bit for bit on non-finite inputs.
    #[test]
    fn exact_rewrites_are_exact_for_non_finite_inputs() {
        let exact = [
            "(* x 1.0)",
            "(* 1.0 x)",
            "(% x 1.0)",
            "(+ x -0.0)",
            "(+ -0.0 x)",
            "(- x 0.0)",
            "(K (K x))",
            "(K (H x))",
            "(H (K x))",
            "(H (H x))",
            "(+ (* 2.0 inf) (- inf inf))",
        ];
        let specials = [
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            -0.0,
            0.0,
            -1.0,
            2.0,
        ];
        for src in exact {
            let t = tree(src);
            let s = simplify(&t);
            assert!(s.len() < t.len(), "{src} was not simplified");
            for x in specials {
                let inputs = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, x, 0.0, 0.0];
                let (a, b) = (t.eval(&inputs), s.eval(&inputs));
                assert_eq!(
                    a.to_bits(),
                    b.to_bits(),
                    "{src} at x = {x:?}: {a:?} vs {b:?}"
                );
            }
        }
        // And the documented exceptions really are exceptions.
        let t = tree("(* x 0.0)");
        let inputs = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, f64::INFINITY, 0.0, 0.0];
        assert!(t.eval(&inputs).is_nan());
        assert_eq!(simplify(&t).eval(&inputs), 0.0);
    }

    #[test]
    fn expressed_counts_skip_dead_code() {
        let t = tree("(+ (* x (- y y)) (K (H (+ z z))))");
        assert_eq!(expressed_len(&t), 4);
        assert_eq!(expressed_var_counts(&t, 9), vec![0, 0, 0, 0, 0, 0, 0, 0, 2]);
    }
}
