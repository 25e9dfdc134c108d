//! Simplification preserves values on random finite inputs, as documented in `infix.rs`, and
//! the infix printer handles every random tree.

use crate::common::{prims_for, random_inputs, random_tree, Consts, Gen};
use gp_core::infix::{simplify, to_infix, to_infix_simplified};
use gp_core::{Func, NodeKind, Tree};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// Value of every node of `t` (subtree values), computed back to front.
fn node_values(t: &Tree, inputs: &[f64]) -> Vec<f64> {
    let nodes = t.nodes();
    let mut vals = vec![0.0; nodes.len()];
    for i in (0..nodes.len()).rev() {
        vals[i] = match nodes[i].kind {
            NodeKind::Var(v) => inputs[v as usize],
            NodeKind::Const(c) => c,
            NodeKind::Func(f) => {
                let a = vals[i + 1];
                let b = if f.arity() == 2 {
                    vals[i + 1 + nodes[i + 1].size as usize]
                } else {
                    0.0
                };
                f.apply(a, b)
            }
        };
    }
    vals
}

/// A generator that produces lots of simplifiable patterns: small constants 0 and 1, few
/// variables (so `x - x` happens), nested H and K.
fn patterned(functions: Vec<Func>) -> Gen {
    Gen {
        num_vars: 3,
        functions,
        max_depth: 6,
        leaf_prob: 0.35,
        const_prob: 0.35,
        consts: Consts::Moderate,
    }
}

fn with_zeros_and_ones(rng: &mut ChaCha8Rng, t: Tree) -> Tree {
    let kinds: Vec<NodeKind> = t
        .nodes()
        .iter()
        .map(|n| match n.kind {
            NodeKind::Const(_) if rng.random_bool(0.5) => {
                NodeKind::Const([0.0, -0.0, 1.0][rng.random_range(0..3)])
            }
            k => k,
        })
        .collect();
    Tree::from_prefix(&kinds).unwrap()
}

#[test]
fn simplification_preserves_values_when_intermediates_are_finite() {
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    let sets = [PaperSet::Paper, PaperSet::All];
    let (mut checked, mut shrunk, mut removed, mut total) = (0, 0, 0, 0);
    for set in sets {
        let funcs = match set {
            PaperSet::Paper => gp_core::PrimitiveSet::paper_functions(),
            PaperSet::All => Func::ALL.to_vec(),
        };
        let g = patterned(funcs);
        for _ in 0..3000 {
            let t = random_tree(&mut rng, &g);
            let t = with_zeros_and_ones(&mut rng, t);
            let s = simplify(&t);
            s.validate(3).unwrap();
            assert!(s.len() <= t.len());
            assert!(simplify(&s).bit_eq(&s), "not a fixed point");
            total += t.len();
            removed += t.len() - s.len();
            if s.len() < t.len() {
                shrunk += 1;
            }
            for _ in 0..5 {
                let inputs = random_inputs(&mut rng, 3, false);
                let vals = node_values(&t, &inputs);
                if !vals.iter().all(|v| v.is_finite()) {
                    continue;
                }
                let (a, b) = (vals[0], s.eval(&inputs));
                // Equal as numbers: the sign of a zero may differ, as documented.
                assert!(a == b, "{a:?} vs {b:?}\n{}\n{}", dbg_tree(&t), dbg_tree(&s));
                checked += 1;
            }
        }
    }
    assert!(checked > 20_000, "only {checked} comparisons");
    assert!(shrunk > 1000, "only {shrunk} trees simplified");
    eprintln!("simplify removed {removed} of {total} nodes");
}

enum PaperSet {
    Paper,
    All,
}

fn dbg_tree(t: &Tree) -> String {
    gp_core::sexpr::to_sexpr(t, &prims_for(3))
}

#[test]
fn infix_prints_every_random_tree() {
    let prims = prims_for(12);
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    let g = Gen {
        num_vars: 12,
        functions: Func::ALL.to_vec(),
        max_depth: 8,
        leaf_prob: 0.3,
        const_prob: 0.4,
        consts: Consts::Any,
    };
    for _ in 0..1000 {
        let t = random_tree(&mut rng, &g);
        let s = to_infix(&t, &prims);
        // Parentheses balance and every variable of the tree appears.
        let depth = s.chars().try_fold(0i64, |d, c| {
            let d = d + i64::from(c == '(') - i64::from(c == ')');
            (d >= 0).then_some(d)
        });
        assert_eq!(depth, Some(0), "{s}");
        for n in t.nodes() {
            if let NodeKind::Var(v) = n.kind {
                assert!(s.contains(&format!("v{v}")), "{s}");
            }
        }
        let _ = to_infix_simplified(&t, &prims);
    }
}
