//! The group tape and `cases::eval_cases` agree with `Tree::eval` on random groups and random
//! inputs, including NaN, infinities and signed zeros.

use crate::common::{random_inputs, random_tree, random_tree_of_size, Consts, Gen};
use gp_core::cases::{eval_cases, CasesScratch, CHUNK};
use gp_core::tape::{GroupTape, Kernel, Tape, TapeScratch};
use gp_core::{Func, PrimitiveSet, Tree};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

/// Same bits, NaN payloads and signs included. (IEEE 754 does not say which payload an operation
/// on two NaNs returns, so this also checks that the compiler orders the operands of commutative
/// instructions the same way in both evaluators; it does in every build measured so far.)
fn same(a: f64, b: f64) -> bool {
    a.to_bits() == b.to_bits()
}

/// [`same`], except that the native kernel may return another NaN where the interpreter returns
/// a NaN: Cranelift, like any compiler, may swap the operands of `+` and `*` (to take one from
/// memory), and which of two NaN operands' payloads an x86 instruction returns depends on their
/// order. Nothing downstream reads a NaN's payload (every comparison, `H` and `K` treat all
/// NaNs alike, and a walk ends on the first NaN whatever its bits), so no walk can differ.
fn same_for(kernel: Kernel, a: f64, b: f64) -> bool {
    #[cfg(feature = "jit")]
    if kernel == Kernel::Native && a.is_nan() && b.is_nan() {
        return true;
    }
    let _ = kernel;
    same(a, b)
}

fn check_group(rng: &mut ChaCha8Rng, trees: &[Tree], num_vars: usize, calls: usize) -> usize {
    let refs: Vec<&Tree> = trees.iter().collect();
    #[allow(unused_mut)]
    let mut tapes = vec![
        GroupTape::compile_with(trees, Kernel::Sequential),
        GroupTape::compile_with(&refs, Kernel::Batched),
        GroupTape::compile(trees),
    ];
    #[cfg(feature = "jit")]
    {
        let native = GroupTape::compile_with(trees, Kernel::Native);
        assert_eq!(
            native.kernel(),
            Kernel::Native,
            "this host compiles natively"
        );
        tapes.push(native);
    }
    // One scratch for all tapes, as a worker thread would use it.
    let mut scratch = TapeScratch::new();
    let mut out = vec![0.0; trees.len()];
    let mut nans = 0;
    for call in 0..calls {
        let inputs = random_inputs(rng, num_vars, call % 2 == 1);
        for tape in &tapes {
            tape.eval(&inputs, &mut out, &mut scratch).unwrap();
            for (k, t) in trees.iter().enumerate() {
                let want = t.eval(&inputs);
                let got = out[k];
                let kernel = tape.kernel();
                assert!(
                    same_for(kernel, got, want),
                    "{kernel:?} tree {k}: {got:?} vs {want:?}"
                );
                nans += usize::from(want.is_nan());
            }
        }
    }
    nans
}

#[test]
fn tape_matches_tree_eval_on_random_groups() {
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    let sets = [PrimitiveSet::paper_functions(), Func::ALL.to_vec()];
    let mut nans = 0;
    for functions in sets {
        for consts in [Consts::Moderate, Consts::Any] {
            let g = Gen {
                num_vars: 121,
                functions: functions.clone(),
                max_depth: 10,
                leaf_prob: 0.25,
                const_prob: 0.2,
                consts,
            };
            for _ in 0..60 {
                let trees: Vec<Tree> = (0..12).map(|_| random_tree(&mut rng, &g)).collect();
                nans += check_group(&mut rng, &trees, 121, 40);
            }
        }
    }
    // The special inputs and constants must have produced NaN results to compare.
    assert!(nans > 1000, "only {nans} NaN results");
}

#[test]
fn tape_matches_tree_eval_on_large_unbalanced_trees() {
    let mut rng = ChaCha8Rng::seed_from_u64(2);
    let g = Gen {
        num_vars: 121,
        functions: Func::ALL.to_vec(),
        max_depth: usize::MAX,
        leaf_prob: 0.0,
        const_prob: 0.3,
        consts: Consts::Any,
    };
    for size in [1, 2, 3, 50, 400, 2500] {
        let trees: Vec<Tree> = (0..3)
            .map(|_| random_tree_of_size(&mut rng, &g, size))
            .collect();
        check_group(&mut rng, &trees, 121, 30);
        for t in &trees {
            let tape = Tape::compile(t);
            let inputs = random_inputs(&mut rng, 121, true);
            let got = tape.eval(&inputs, &mut TapeScratch::new()).unwrap();
            assert!(same(got, t.eval(&inputs)));
        }
    }
}

/// `eval_cases` over `cases` random input vectors (as columns) against `Tree::eval` of each.
fn check_cases(rng: &mut ChaCha8Rng, tree: &Tree, num_vars: usize, cases: usize) {
    let rows: Vec<Vec<f64>> = (0..cases)
        .map(|i| random_inputs(rng, num_vars, i % 2 == 1))
        .collect();
    let columns: Vec<Vec<f64>> = (0..num_vars)
        .map(|v| rows.iter().map(|r| r[v]).collect())
        .collect();
    let cols: Vec<&[f64]> = columns.iter().map(Vec::as_slice).collect();
    let mut out = vec![0.0; cases];
    eval_cases(tree, &cols, &mut out, &mut CasesScratch::new()).unwrap();
    for (i, row) in rows.iter().enumerate() {
        let want = tree.eval(row);
        assert!(same(out[i], want), "case {i}: {:?} vs {want:?}", out[i]);
    }
}

#[test]
fn eval_cases_matches_tree_eval_on_random_and_large_trees() {
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    for (max_depth, leaf_prob) in [(10, 0.25), (usize::MAX, 0.0)] {
        let g = Gen {
            num_vars: 5,
            functions: Func::ALL.to_vec(),
            max_depth,
            leaf_prob,
            const_prob: 0.3,
            consts: Consts::Any,
        };
        for size in [1, 2, 3, 50, 400, 2500] {
            let t = if max_depth == usize::MAX {
                random_tree_of_size(&mut rng, &g, size)
            } else {
                random_tree(&mut rng, &g)
            };
            for cases in [1, 20, CHUNK, 2 * CHUNK + 3] {
                check_cases(&mut rng, &t, 5, cases);
            }
        }
    }
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig::with_cases(256))]

    /// Any seed: a random group of every function and constant class, special inputs.
    #[test]
    fn tape_matches_tree_eval_for_any_seed(seed in proptest::prelude::any::<u64>()) {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let g = Gen {
            num_vars: 20,
            functions: Func::ALL.to_vec(),
            max_depth: 7,
            leaf_prob: 0.3,
            const_prob: 0.3,
            consts: Consts::Any,
        };
        let trees: Vec<Tree> = (0..12).map(|_| random_tree(&mut rng, &g)).collect();
        check_group(&mut rng, &trees, 20, 4);
    }
}

/// A group over `jit::MAX_NATIVE_NODES` function nodes stays on the batched kernel (and
/// evaluates as it does), one under it compiles natively; both give the interpreter's values.
#[cfg(feature = "jit")]
#[test]
fn native_kernel_keeps_to_its_size_limit() {
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    let g = Gen::paper(121);
    // About half of a tree's nodes are leaves: three such trees hold about 1.5 times the limit.
    let big: Vec<Tree> = (0..3)
        .map(|_| random_tree_of_size(&mut rng, &g, gp_core::jit::MAX_NATIVE_NODES))
        .collect();
    let tape = GroupTape::compile_with(&big, Kernel::Native);
    assert!(
        tape.len() > gp_core::jit::MAX_NATIVE_NODES,
        "{}",
        tape.len()
    );
    assert_eq!(tape.kernel(), Kernel::Batched);
    let small = vec![random_tree_of_size(&mut rng, &g, 20_001)];
    let tape = GroupTape::compile_with(&small, Kernel::Native);
    assert_eq!(tape.kernel(), Kernel::Native);
    check_group(&mut rng, &small, 121, 5);
}
