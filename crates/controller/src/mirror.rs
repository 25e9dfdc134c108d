//! Left/right symmetry of feedback networks: the sensor mirror, the tree mirror and the
//! symmetric group (`problem.symmetric`).
//!
//! Under the body's left/right mirror (y -> -y) every sensor maps onto one sensor, possibly
//! with its sign changed ([`SensorMirror`]):
//!
//! | sensors | mirror | sign |
//! |---|---|---|
//! | `n{2k}`, `n{2k+1}` | the partner oscillator's flexor, extensor ([`LAYOUT`]`[k].mirror`); for a [`Mirror::Negated`] oscillator (waist roll) flexor and extensor swap | + |
//! | `a{x,y,z}_r`, `da{x,y,z}_r` | the `_l` one (and back) | - for `x` (roll) and `z` (yaw), + for `y` |
//! | `r{i}{a}`, `dr{i}{a}` of a side joint (hip, knee, ankle, shoulder, elbow) | the other side's joint ([`JOINTS`], `_r` <-> `_l`) | + (each hinge in its own positive sense, so both sides read the same in mirrored motion) |
//! | `r{i}{a}`, `dr{i}{a}` of a central joint (root `r1`, waist `r2`, trunk `r5`) | itself | - for `x` and `z`, + for `y` |
//! | `s_r`, `s_l` | each other | + |
//! | `g{x,y,z}`, `dg{x,y,z}` | itself | - for `y`, + otherwise |
//!
//! [`mirror_tree`] rewrites a network for its partner oscillator: each variable becomes its
//! mirror, a sign change is written `(- 0 x)` and the whole output is negated the same way
//! where [`LAYOUT`] says [`Mirror::Negated`]. Negations toggle chains of `(- 0 ...)`
//! wrappers (one more on an even chain, one fewer on an odd one), so mirroring twice gives back
//! the original tree node for node ([`mirror_tree`] is an involution).
//!
//! [`Symmetry`] is the symmetric group: the GP evolves one tree per pair (and per central
//! oscillator), positions in [`Symmetry::sources`] order, and [`Symmetry::expand`] writes out
//! all twelve networks, the partners' as mirrored trees. The walk, `best.ctl` and `simulate`
//! all use the expanded trees, so a symmetric group and the ordinary controller file written
//! from it walk identically.

use biped_sim::oscillators::{Mirror, LAYOUT};
use biped_sim::terminals::{Axis, Sensor, JOINTS};
use gp_core::{Func, Group, NodeKind, PrimitiveSet, Tree};

/// The sensor mirror over a list of sensor names: for each variable its mirror and whether the
/// sign changes.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SensorMirror {
    /// `map[v]` = (mirror variable, sign changes).
    map: Vec<(u16, bool)>,
}

/// A sensor name the mirror does not know.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("sensor `{0}` has no known left/right mirror (controller::mirror's table)")]
pub struct UnknownSensor(pub String);

/// The mirror of one sensor name: (name, sign changes).
fn mirror_name(name: &str) -> Option<(String, bool)> {
    let (mirrored, flip) = match Sensor::parse(name)? {
        Sensor::Neuron(i) => {
            let (k, side) = (i / 2, i % 2);
            let o = LAYOUT.get(k)?;
            let side = match o.mirror_sign {
                Mirror::Same => side,
                Mirror::Negated => 1 - side,
            };
            (Sensor::Neuron(2 * o.mirror + side), false)
        }
        Sensor::Thigh { rate, axis, side } => (
            Sensor::Thigh {
                rate,
                axis,
                side: 1 - side,
            },
            axis.is_lateral(),
        ),
        Sensor::Contact { side } => (Sensor::Contact { side: 1 - side }, false),
        // The sideways position and velocity change sign.
        s @ Sensor::Com { axis, .. } => (s, axis == Axis::Y),
        // The trunk's world orientation, a central measure like the pelvis's r1.
        s @ Sensor::Joint { index: 5, axis, .. } => (s, axis.is_lateral()),
        s @ Sensor::Joint { rate, index, axis } => {
            let (_, joint, _) = JOINTS.iter().find(|(i, _, _)| *i == index)?;
            let partner = if let Some(j) = joint.strip_suffix("_r") {
                format!("{j}_l")
            } else if let Some(j) = joint.strip_suffix("_l") {
                format!("{j}_r")
            } else {
                return Some((s.name(), axis.is_lateral()));
            };
            let (j, _, _) = JOINTS.iter().find(|(_, n, _)| *n == partner)?;
            (
                Sensor::Joint {
                    rate,
                    index: *j,
                    axis,
                },
                false,
            )
        }
    };
    Some((mirrored.name(), flip))
}

impl SensorMirror {
    /// The mirror over `names` (a primitive set's variables); every name's mirror must be in
    /// the list.
    pub fn new(names: &[String]) -> Result<SensorMirror, UnknownSensor> {
        let map = names
            .iter()
            .map(|n| {
                let (m, flip) = mirror_name(n).ok_or_else(|| UnknownSensor(n.clone()))?;
                let j = names
                    .iter()
                    .position(|x| *x == m)
                    .ok_or_else(|| UnknownSensor(n.clone()))?;
                Ok((j as u16, flip))
            })
            .collect::<Result<Vec<_>, _>>()?;
        Ok(SensorMirror { map })
    }

    /// The mirror of variable `v` and whether its sign changes.
    pub fn of(&self, v: u16) -> (u16, bool) {
        self.map[v as usize]
    }
}

/// True for `(- 0 x)` at node `i`: the negation [`mirror_tree`] writes (`+0.0` only).
fn is_negation(nodes: &[gp_core::Node], i: usize) -> bool {
    matches!(nodes[i].kind, NodeKind::Func(Func::Sub))
        && matches!(nodes[i + 1].kind, NodeKind::Const(c) if c.to_bits() == 0)
}

/// Append the mirror of the subtree at `i`, negated when `negate`.
fn mirror_into(
    nodes: &[gp_core::Node],
    i: usize,
    negate: bool,
    mirror: &SensorMirror,
    out: &mut Vec<NodeKind>,
) {
    // The chain of negation wrappers and the node under it.
    let mut wrappers = 0usize;
    let mut core = i;
    while is_negation(nodes, core) {
        wrappers += 1;
        core += 2;
    }
    let (kind, flip) = match nodes[core].kind {
        NodeKind::Var(v) => {
            let (m, flip) = mirror.of(v);
            (NodeKind::Var(m), flip)
        }
        k => (k, false),
    };
    let wrappers = if negate ^ flip {
        wrappers ^ 1
    } else {
        wrappers
    };
    for _ in 0..wrappers {
        out.push(NodeKind::Func(Func::Sub));
        out.push(NodeKind::Const(0.0));
    }
    out.push(kind);
    if let NodeKind::Func(_) = kind {
        let children: Vec<usize> = child_indices(nodes, core);
        for c in children {
            mirror_into(nodes, c, false, mirror, out);
        }
    }
}

fn child_indices(nodes: &[gp_core::Node], i: usize) -> Vec<usize> {
    let mut c = Vec::new();
    let mut j = i + 1;
    for _ in 0..nodes[i].kind.arity() {
        c.push(j);
        j += nodes[j].size as usize;
    }
    c
}

/// `tree` rewritten for the mirror oscillator: variables mirrored ([`SensorMirror`]), sign
/// changes as `(- 0 x)`, the output negated when `negate` (the oscillator's
/// [`Mirror::Negated`]). An involution: `mirror_tree(&mirror_tree(t, m, n), m, n)` is `t`.
pub fn mirror_tree(tree: &Tree, mirror: &SensorMirror, negate: bool) -> Tree {
    let mut out = Vec::with_capacity(tree.len() + 8);
    mirror_into(tree.nodes(), 0, negate, mirror, &mut out);
    Tree::from_prefix(&out).expect("a mirrored tree is a complete expression")
}

/// Where each oscillator's network comes from in a symmetric group: evolved position
/// `position`, mirrored or not.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Source {
    /// The group position (evolved tree) it is built from.
    pub position: usize,
    /// True for the partner of a pair: the tree mirrored ([`mirror_tree`]).
    pub mirrored: bool,
    /// True when the mirror also negates the output ([`Mirror::Negated`]).
    pub negate: bool,
}

/// The symmetric group: one evolved tree per mirror pair and per central oscillator.
#[derive(Clone, Debug, PartialEq)]
pub struct Symmetry {
    /// Oscillator of each evolved position (the first of each pair in [`LAYOUT`] order).
    pub oscillators: Vec<usize>,
    /// For each oscillator, where its network comes from.
    pub sources: Vec<Source>,
    mirror: SensorMirror,
}

impl Symmetry {
    /// The symmetry of [`LAYOUT`] over these sensor names: 12 oscillators, 5 pairs and 2
    /// central ones, so 7 evolved positions (the same on the planar body, whose lateral
    /// sensors read 0).
    pub fn new(names: &[String]) -> Result<Symmetry, UnknownSensor> {
        let mirror = SensorMirror::new(names)?;
        let mut oscillators = Vec::new();
        let mut sources = Vec::with_capacity(LAYOUT.len());
        for (k, o) in LAYOUT.iter().enumerate() {
            if o.mirror >= k {
                // A central oscillator is evolved as it stands (the waist roll's network
                // would ideally be odd under the mirror; nothing enforces it).
                sources.push(Source {
                    position: oscillators.len(),
                    mirrored: false,
                    negate: false,
                });
                oscillators.push(k);
            } else {
                let position = sources[o.mirror].position;
                sources.push(Source {
                    position,
                    mirrored: true,
                    negate: o.mirror_sign == Mirror::Negated,
                });
            }
        }
        Ok(Symmetry {
            oscillators,
            sources,
            mirror,
        })
    }

    /// Number of evolved positions (7).
    pub fn positions(&self) -> usize {
        self.oscillators.len()
    }

    /// The sensor mirror.
    pub fn sensor_mirror(&self) -> &SensorMirror {
        &self.mirror
    }

    /// All oscillators' networks of a symmetric group (`trees` in position order).
    pub fn expand(&self, trees: &[Tree]) -> Vec<Tree> {
        self.sources
            .iter()
            .map(|s| {
                let t = &trees[s.position];
                if s.mirrored {
                    mirror_tree(t, &self.mirror, s.negate)
                } else {
                    t.clone()
                }
            })
            .collect()
    }

    /// [`Symmetry::expand`] of a group.
    pub fn expand_group(&self, group: &Group) -> Group {
        Group::new(self.expand(&group.trees))
    }

    /// The primitive sets of the evolved positions (`prims` has one per oscillator).
    pub fn positions_of(&self, prims: &[PrimitiveSet]) -> Vec<PrimitiveSet> {
        self.oscillators.iter().map(|&k| prims[k].clone()).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use biped_sim::walk::Walker;
    use biped_sim::BodyKind;
    use gp_core::rng::{stream, Purpose};

    fn names() -> Vec<String> {
        Walker::builtin(BodyKind::ThreeD).sensor_names().to_vec()
    }

    fn check(name: &str, mirror: &str, flip: bool) {
        assert_eq!(
            mirror_name(name),
            Some((mirror.to_string(), flip)),
            "{name}"
        );
    }

    #[test]
    fn sensor_table_rows() {
        check("n2", "n8", false);
        check("n9", "n3", false);
        check("n0", "n0", false);
        check("n16", "n17", false);
        check("n14", "n22", false);
        check("ax_r", "ax_l", true);
        check("day_l", "day_r", false);
        check("daz_r", "daz_l", true);
        check("r7x", "r11x", false);
        check("dr13y", "dr9y", false);
        check("r16z", "r14z", false);
        check("dr17y", "dr15y", false);
        check("r1x", "r1x", true);
        check("r2y", "r2y", false);
        check("dr2z", "dr2z", true);
        check("r5x", "r5x", true);
        check("s_r", "s_l", false);
        check("gy", "gy", true);
        check("dgx", "dgx", false);
        assert_eq!(mirror_name("q7"), None);
    }

    /// Every sensor has a mirror, and the mirror of the mirror is the sensor with its sign.
    #[test]
    fn sensor_mirror_is_an_involution_over_every_sensor() {
        let n = names();
        let m = SensorMirror::new(&n).unwrap();
        for v in 0..n.len() as u16 {
            let (w, f) = m.of(v);
            assert_eq!(m.of(w), (v, f), "{}", n[v as usize]);
        }
        // The terminal set without r5 mirrors onto itself too.
        let t = Walker::builtin(BodyKind::ThreeD).terminal_names().to_vec();
        SensorMirror::new(&t).unwrap();
    }

    #[test]
    fn seven_positions_and_partners_mirrored() {
        let s = Symmetry::new(&names()).unwrap();
        assert_eq!(s.oscillators, vec![0, 1, 2, 3, 7, 8, 9]);
        for (k, src) in s.sources.iter().enumerate() {
            let o = LAYOUT[k];
            assert_eq!(s.oscillators[src.position], k.min(o.mirror), "{}", o.name);
            assert_eq!(src.mirrored, o.mirror < k, "{}", o.name);
        }
    }

    /// The 3D sensor names, their mirror, the paper's primitive set over them and the parse
    /// options of the tests below.
    fn mirror_setup() -> (
        Vec<String>,
        SensorMirror,
        PrimitiveSet,
        gp_core::sexpr::ParseOptions,
    ) {
        let n = names();
        let m = SensorMirror::new(&n).unwrap();
        let prims = PrimitiveSet::new(
            n.clone(),
            PrimitiveSet::paper_functions(),
            Some((-1.0, 1.0)),
        );
        (n, m, prims, gp_core::sexpr::ParseOptions::default())
    }

    fn random_tree(i: u64, prims: &PrimitiveSet) -> Tree {
        let b = gp_core::init::TreeBuilder::new(prims, 0.5);
        let rng = &mut stream(7, 0, i, Purpose::INIT);
        b.grow(rng, 1 + (i as usize) % 6)
    }

    /// Mirroring twice gives the original tree node for node, with and without the output
    /// negation, on random trees and on the negation chains the mirror writes and removes.
    #[test]
    fn mirror_of_mirror_is_the_original() {
        let (_, m, prims, opts) = mirror_setup();
        let mut trees: Vec<Tree> = (0..300).map(|i| random_tree(i, &prims)).collect();
        for s in [
            "(- 0.0 (- 0.0 ax_r))",
            "(- 0.0 (- 0.0 (- 0.0 gy)))",
            "(- 0.0 (* r7x (- 0.0 0.0)))",
            "(- -0.0 ax_r)",
            "ax_r",
        ] {
            trees.push(gp_core::sexpr::parse_with(s, &prims, &opts).unwrap());
        }
        for t in &trees {
            for negate in [false, true] {
                let once = mirror_tree(t, &m, negate);
                assert!(mirror_tree(&once, &m, negate).bit_eq(t), "{t:?}");
            }
        }
    }

    /// The mirrored tree computes the original on mirrored sensors (negated where asked).
    #[test]
    fn mirrored_tree_reads_mirrored_sensors() {
        let (n, m, prims, opts) = mirror_setup();
        let t = gp_core::sexpr::parse_with("(+ (* 2.0 ax_r) (- r7x (* gy n16)))", &prims, &opts)
            .unwrap();
        let s: Vec<f64> = (0..n.len()).map(|i| 0.1 + i as f64 * 0.01).collect();
        let mut ms = vec![0.0; n.len()];
        for (v, x) in s.iter().enumerate() {
            let (w, flip) = m.of(v as u16);
            ms[w as usize] = if flip { -x } else { *x };
        }
        for negate in [false, true] {
            let want = t.eval(&s) * if negate { -1.0 } else { 1.0 };
            let got = mirror_tree(&t, &m, negate).eval(&ms);
            assert!((got - want).abs() < 1e-12, "{got} {want}");
        }
    }
}
