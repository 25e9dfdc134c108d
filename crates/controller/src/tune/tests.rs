//! Tests of the tuning space, its ties and kept constants, and the varied starts.

use super::space::tail_number;
use super::*;
use crate::ctl::Controller;
use crate::params::{Params, Tail};
use gp_core::{NodeKind, Tree};

/// The parameters of a test controller with `n` oscillators: defaults, then its tail.
fn params(ctl: &Controller, n: usize) -> Params {
    let p = Params {
        neural: biped_sim::NeuralModel::uniform(n),
        muscles: biped_sim::Musculature::default(),
        initial: biped_sim::InitialPosture::default(),
        walk: biped_sim::WalkConfig::default(),
    };
    match &ctl.tail {
        Some(t) => p.with_tail(t).unwrap(),
        None => p,
    }
}

#[test]
fn tail_paths_read_and_write_typed_numbers() {
    let names: Vec<String> = vec!["a".into()];
    let src = "f0 = a\nf2 = a\n[neural]\noscillators = [{ tau = 0.05 }, { tau = 0.025 }]\n\
               [initial]\nforward_speed = 1\n";
    let ctl = crate::parse_ctl(src, "test", &names, 2).unwrap();
    let mut p = params(&ctl, 2);
    let tail = ctl.tail.as_ref().unwrap();
    assert_eq!(
        tail_number(Some(tail), &p, "neural.oscillators.1.tau"),
        Ok(0.025)
    );
    assert_eq!(
        tail_number(Some(tail), &p, "initial.forward_speed"),
        Ok(1.0)
    );
    assert!(tail_number(Some(tail), &p, "neural.oscillators.2.tau").is_err());
    assert!(tail_number(Some(tail), &p, "neural.oscillators").is_err());
    assert!(
        tail_number(Some(tail), &p, "initial.lateral_speed").is_err(),
        "not in the file"
    );
    *p.number_mut("neural.oscillators.0.tau").unwrap() = 0.07;
    let edited = tail.with_numbers(&["neural.oscillators.0.tau".into()], &p);
    assert_eq!(edited.number("neural.oscillators.0.tau"), Some(0.07));
    assert_eq!(edited.number("initial.forward_speed"), Some(1.0));
    assert_eq!(
        tail.text(),
        "[neural]\noscillators = [{ tau = 0.05 }, { tau = 0.025 }]\n[initial]\nforward_speed = 1\n"
    );
}

/// The constants of `t` in prefix order.
fn tree_consts(t: &Tree) -> Vec<f64> {
    t.nodes()
        .iter()
        .filter_map(|n| match n.kind {
            NodeKind::Const(c) => Some(c),
            _ => None,
        })
        .collect()
}

#[test]
fn space_ties_mirror_networks_and_keeps_the_structure() {
    let names: Vec<String> = ["a", "b"].iter().map(|s| s.to_string()).collect();
    let src = "f0 = (+ (* 2.0 a) 0.5)\nf2 = (+ (* 7.0 b) 9.0)\nf4 = (* a b)\n\
               [neural]\nsigmoid = { gain = 1.0 }\n";
    let ctl = crate::parse_ctl(src, "test", &names, 3).unwrap();
    let opts = SpaceOptions {
        networks: None,
        params: vec!["neural.sigmoid.gain".into()],
        ties: vec![(0, 1)],
        min_scale: 0.5,
        keep: Vec::new(),
    };
    let space = TuneSpace::new(&ctl, &params(&ctl, 3), &opts).unwrap();
    // f0's two constants (f2 tied to them), f4 has none, one tail number.
    assert_eq!(space.dim(), 3);
    assert_eq!(space.x0, vec![2.0, 0.5, 1.0]);
    assert_eq!(space.scale, vec![2.0, 0.5, 1.0]);
    let c = space.decode(&[0.5, 1.0, -0.25]);
    assert_eq!(tree_consts(&c.networks[0]), vec![3.0, 1.0]);
    assert_eq!(tree_consts(&c.networks[1]), vec![3.0, 1.0], "the tied copy");
    for (k, t) in c.networks.iter().enumerate() {
        assert_eq!(t.len(), ctl.networks[k].len());
    }
    assert_eq!(c.params.neural.sigmoid.gain, 0.75);
    let tail = Tail::parse(&space.tail_text(&c).unwrap(), "t", 1).unwrap();
    assert_eq!(tail.number("neural.sigmoid.gain"), Some(0.75));
    // Networks of different shape cannot be tied.
    let bad = SpaceOptions {
        ties: vec![(0, 2)],
        ..opts
    };
    assert!(TuneSpace::new(&ctl, &params(&ctl, 3), &bad).is_err());
}

/// A mirror network written with some constants' signs flipped keeps them opposite: the
/// lateral terms of a left/right pair tuned as one.
#[test]
fn ties_keep_opposite_signs_of_mirror_constants() {
    let names: Vec<String> = ["a", "b"].iter().map(|s| s.to_string()).collect();
    let src = "f0 = (+ (* 2.0 a) 0.5)\nf2 = (+ (* -2.0 b) 0.5)\n";
    let ctl = crate::parse_ctl(src, "test", &names, 2).unwrap();
    let opts = SpaceOptions {
        networks: None,
        params: Vec::new(),
        ties: vec![(0, 1)],
        min_scale: 0.5,
        keep: Vec::new(),
    };
    let space = TuneSpace::new(&ctl, &params(&ctl, 2), &opts).unwrap();
    assert_eq!(space.x0, vec![2.0, 0.5]);
    assert_eq!(space.slots[0].name(), "f0[2]=-f2[2]");
    assert_eq!(space.slots[1].name(), "f0[4]=f2[4]");
    let c = space.decode(&[0.5, 2.0]);
    let consts: Vec<Vec<f64>> = c.networks.iter().map(tree_consts).collect();
    assert_eq!(consts, vec![vec![3.0, 1.5], vec![-3.0, 1.5]]);
    // Zeros: `0.0` against `-0.0` is opposite, `0.0` against `0.0` the same.
    let src = "f0 = (+ (* 0.0 a) (* 0.0 b))\nf2 = (+ (* -0.0 a) (* 0.0 b))\n";
    let ctl = crate::parse_ctl(src, "test", &names, 2).unwrap();
    let space = TuneSpace::new(&ctl, &params(&ctl, 2), &opts).unwrap();
    let c = space.decode(&[1.0, 1.0]);
    let consts: Vec<Vec<f64>> = c.networks.iter().map(tree_consts).collect();
    assert_eq!(consts, vec![vec![0.5, 0.5], vec![-0.5, 0.5]]);
}

#[test]
fn kept_constants_are_not_tuned() {
    let names: Vec<String> = ["a", "s"].iter().map(|s| s.to_string()).collect();
    let src = "f0 = (* (- 1 s) (* 2.0 a))\nf2 = (+ (* 1 a) 3.0)\n";
    let ctl = crate::parse_ctl(src, "test", &names, 2).unwrap();
    let opts = SpaceOptions {
        networks: None,
        params: Vec::new(),
        ties: Vec::new(),
        min_scale: 0.5,
        keep: vec![1.0],
    };
    let space = TuneSpace::new(&ctl, &params(&ctl, 2), &opts).unwrap();
    assert_eq!(space.x0, vec![2.0, 3.0]);
    let c = space.decode(&[1.0, -1.0]);
    let consts: Vec<Vec<f64>> = c.networks.iter().map(tree_consts).collect();
    assert_eq!(consts, vec![vec![1.0, 4.0], vec![1.0, 0.0]]);
}

#[test]
fn variants_parse_check_and_move_one_tail_number() {
    let vs = Variant::parse("initial.lateral_speed=-0.05:0.1").unwrap();
    assert_eq!(
        vs,
        vec![
            Variant {
                path: "initial.lateral_speed".into(),
                delta: -0.05
            },
            Variant {
                path: "initial.lateral_speed".into(),
                delta: 0.1
            },
        ]
    );
    for bad in [
        "initial.lateral_speed",
        "=0.1",
        "a=x",
        "a=0",
        "a=inf",
        "a=0.1:",
    ] {
        assert!(Variant::parse(bad).is_err(), "{bad} accepted");
    }
    let names: Vec<String> = ["a"].iter().map(|s| s.to_string()).collect();
    let src = "f0 = (* 2.0 a)\n[initial]\nlateral_speed = 0.25\nforward_speed = 1.2\n";
    let ctl = crate::parse_ctl(src, "test", &names, 1).unwrap();
    let space = TuneSpace::new(
        &ctl,
        &params(&ctl, 1),
        &SpaceOptions {
            networks: None,
            params: Vec::new(),
            ties: Vec::new(),
            min_scale: 0.5,
            keep: Vec::new(),
        },
    )
    .unwrap();
    vs[0].check(&space).unwrap();
    let missing = Variant {
        path: "initial.sideways".into(),
        delta: 1.0,
    };
    assert!(missing.check(&space).is_err());
    let no_tail = crate::parse_ctl("f0 = a\n", "test", &names, 1).unwrap();
    let bare = TuneSpace::new(
        &no_tail,
        &params(&no_tail, 1),
        &SpaceOptions {
            min_scale: 0.5,
            ..SpaceOptions::default()
        },
    )
    .unwrap();
    assert!(
        vs[0].check(&bare).is_err(),
        "a file without a tail has nothing to vary"
    );
    let c = space.decode(&[0.5]);
    let moved = vs[1].apply(&c).unwrap();
    assert_eq!(moved.params.initial.lateral_speed, 0.25 + 0.1);
    assert_eq!(moved.params.initial.forward_speed, 1.2, "the rest stays");
    assert_eq!(tree_consts(&moved.networks[0]), tree_consts(&c.networks[0]));
    assert_eq!(tree_consts(&c.networks[0]), vec![3.0]);
}
