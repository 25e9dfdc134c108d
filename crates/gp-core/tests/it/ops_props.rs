//! Property tests of the tree operators over random primitive sets, trees and limits.

use gp_core::init::TreeBuilder;
use gp_core::ops::{crossover, mutate, Limits, MutationSpec};
use gp_core::rng::{stream, Purpose};
use gp_core::{PrimitiveSet, Tree};
use proptest::prelude::*;

fn prims(vars: usize, erc: bool) -> PrimitiveSet {
    let names = (0..vars).map(|i| format!("v{i}")).collect();
    PrimitiveSet::new(
        names,
        gp_core::Func::ALL.to_vec(),
        erc.then_some((-2.0, 2.0)),
    )
}

/// `child` is `a` with the subtree at `i` replaced by the subtree of `b` at `j`.
fn is_swap_at(child: &Tree, a: &Tree, i: usize, b: &Tree, j: usize) -> bool {
    a.replace_subtree(i, &b.nodes()[b.subtree(j)]).bit_eq(child)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 200, ..ProptestConfig::default() })]

    #[test]
    fn crossover_children_are_valid_swaps_or_copies(
        seed in any::<u64>(),
        vars in 1usize..130,
        erc in any::<bool>(),
        da in 0usize..7,
        db in 0usize..7,
        max_depth in 1usize..9,
        max_nodes in prop::option::of(1usize..120),
        p_function in 0.0f64..1.0,
    ) {
        let p = prims(vars, erc);
        let builder = TreeBuilder::new(&p, p_function);
        let rng = &mut stream(seed, 0, 0, Purpose::BREED);
        let limits = Limits { max_depth, max_nodes };
        // Parents within the limits, as the engine guarantees.
        let a = builder.grow(rng, da.min(max_depth));
        let b = builder.full(rng, db.min(max_depth));
        prop_assume!(limits.admits(&a) && limits.admits(&b));
        let (c1, c2, pts) = crossover(rng, &a, &b, 0.9, &limits);
        for c in [&c1, &c2] {
            prop_assert!(c.validate(vars).is_ok());
            prop_assert!(limits.admits(c));
        }
        let ok1 = if pts.a_copied { c1.bit_eq(&a) } else { is_swap_at(&c1, &a, pts.a, &b, pts.b) };
        prop_assert!(ok1);
        let ok2 = if pts.b_copied { c2.bit_eq(&b) } else { is_swap_at(&c2, &b, pts.b, &a, pts.a) };
        prop_assert!(ok2);
        // A copy happens only when the swap really breaks a limit.
        if pts.a_copied {
            prop_assert!(!limits.admits(&a.replace_subtree(pts.a, &b.nodes()[b.subtree(pts.b)])));
        }
    }

    #[test]
    fn mutation_keeps_limits_and_the_rest_of_the_tree(
        seed in any::<u64>(),
        vars in 1usize..130,
        depth in 0usize..7,
        max_depth in 6usize..12,
        spec_max in 0usize..6,
    ) {
        let p = prims(vars, true);
        let builder = TreeBuilder::new(&p, 0.5);
        let rng = &mut stream(seed, 1, 0, Purpose::BREED);
        let limits = Limits { max_depth, max_nodes: None };
        let spec = MutationSpec { min_depth: 0, max_depth: spec_max, internal_prob: 0.9 };
        let a = builder.full(rng, depth);
        let (c, i) = mutate(rng, &a, &builder, &spec, &limits);
        prop_assert!(c.validate(vars).is_ok());
        prop_assert!(limits.admits(&c));
        // The child is `a` with the subtree at i replaced by some tree of depth <= spec_max.
        let inserted_len = c.len() + a.nodes()[i].size as usize - a.len();
        let inserted = Tree::from_nodes(c.nodes()[i..i + inserted_len].to_vec()).unwrap();
        prop_assert!(inserted.depth() <= spec_max);
        prop_assert!(a.replace_subtree(i, inserted.nodes()).bit_eq(&c));
    }
}
