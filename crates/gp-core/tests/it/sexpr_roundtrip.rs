//! Printing and parsing s-expressions: random trees round-trip bit for bit, and no input makes
//! the parser panic.

use crate::common::{prims_for, random_tree, Consts, Gen};
use gp_core::sexpr::{parse, parse_with, to_sexpr, ParseErrorKind, ParseOptions};
use gp_core::{Func, PrimitiveSet};
use proptest::prelude::*;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

fn any_gen() -> Gen {
    Gen {
        num_vars: 12,
        functions: Func::ALL.to_vec(),
        max_depth: 9,
        leaf_prob: 0.3,
        const_prob: 0.5,
        consts: Consts::Any,
    }
}

#[test]
fn random_trees_round_trip_bit_for_bit() {
    let prims = prims_for(12);
    let g = any_gen();
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    let mut constants = 0;
    for _ in 0..2000 {
        let t = random_tree(&mut rng, &g);
        let s = to_sexpr(&t, &prims);
        let back = parse(&s, &prims).unwrap_or_else(|e| panic!("{s}: {e}"));
        assert!(back.bit_eq(&t), "{s}");
        assert_eq!(to_sexpr(&back, &prims), s);
        constants += t
            .nodes()
            .iter()
            .filter(|n| matches!(n.kind, gp_core::NodeKind::Const(_)))
            .count();
    }
    // The generator must actually have exercised constants.
    assert!(constants > 2000, "only {constants} constants drawn");
}

#[test]
fn depth_limit_matches_tree_depth() {
    let prims = prims_for(12);
    let g = any_gen();
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    for _ in 0..300 {
        let t = random_tree(&mut rng, &g);
        let s = to_sexpr(&t, &prims);
        let d = t.depth();
        let at = |max_depth| ParseOptions {
            max_depth: Some(max_depth),
            max_nodes: Some(t.len()),
            ..ParseOptions::default()
        };
        assert!(parse_with(&s, &prims, &at(d)).is_ok(), "{s}");
        if d > 0 {
            let e = parse_with(&s, &prims, &at(d - 1)).unwrap_err();
            assert!(matches!(e.kind, ParseErrorKind::TooDeep { .. }), "{e}");
        }
        let fewer = ParseOptions {
            max_nodes: Some(t.len() - 1),
            ..ParseOptions::default()
        };
        let e = parse_with(&s, &prims, &fewer).unwrap_err();
        assert!(matches!(e.kind, ParseErrorKind::TooManyNodes { .. }), "{e}");
    }
}

/// Pieces that make parser-relevant soup: parentheses, symbols, numbers, near-numbers.
fn token() -> impl Strategy<Value = String> {
    prop_oneof![
        Just("(".to_string()),
        Just(")".to_string()),
        Just(" ".to_string()),
        Just("\n".to_string()),
        prop::sample::select(vec![
            "+",
            "-",
            "*",
            "%",
            "H",
            "K",
            "sin",
            "v0",
            "v11",
            "v99",
            "inf",
            "NaN",
            "NaN:0x7ff0000000000001",
            "-inf",
            "e",
            "."
        ])
        .prop_map(str::to_string),
        "[-+]?[0-9]{0,3}(\\.[0-9]{0,3})?([eE][-+]?[0-9]{0,3})?",
        "\\PC{1,3}",
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    #[test]
    fn parser_never_panics_on_bytes(bytes in prop::collection::vec(any::<u8>(), 0..200)) {
        let prims = prims_for(12);
        let src = String::from_utf8_lossy(&bytes);
        let _ = parse(&src, &prims);
    }

    #[test]
    fn parser_never_panics_on_token_soup(tokens in prop::collection::vec(token(), 0..40)) {
        let prims = prims_for(12);
        let src = tokens.join(" ");
        let opts = ParseOptions { max_depth: Some(4), max_nodes: Some(20), allow_unlisted_functions: true };
        match parse(&src, &prims) {
            // Whatever parses must print and parse back to the same tree.
            Ok(t) => {
                let again = parse(&to_sexpr(&t, &prims), &prims).unwrap();
                prop_assert!(again.bit_eq(&t));
            }
            Err(e) => {
                // Positions are inside the source (or at its end) and consistent with it.
                prop_assert!(e.offset <= src.len());
                prop_assert!(src.is_char_boundary(e.offset));
                let line = 1 + src[..e.offset].matches('\n').count();
                prop_assert_eq!(e.line, line);
            }
        }
        let _ = parse_with(&src, &prims, &opts);
    }

    #[test]
    fn random_trees_survive_print_and_parse(seed in any::<u64>()) {
        let prims = prims_for(12);
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let t = random_tree(&mut rng, &any_gen());
        let back = parse(&to_sexpr(&t, &prims), &prims).unwrap();
        prop_assert!(back.bit_eq(&t));
    }

    #[test]
    fn finite_constants_round_trip(bits in any::<u64>()) {
        let c = f64::from_bits(bits);
        let prims = PrimitiveSet::new(vec![], vec![], None);
        let t = gp_core::Tree::leaf(gp_core::NodeKind::Const(c));
        let back = parse(&to_sexpr(&t, &prims), &prims).unwrap();
        prop_assert!(back.bit_eq(&t), "{:?}", c);
    }
}
