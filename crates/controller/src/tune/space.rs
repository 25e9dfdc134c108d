//! What is tuned and how it is coded: [`TuneSpace`] (module doc of `tune`).

use super::{TailProblem, TuneError};
use crate::ctl::Controller;
use crate::params::{Params, Tail};
use gp_core::{Node, NodeKind, Tree};

/// One tuned number: a constant leaf of a network (with the leaves tied to it) or a number in
/// the parameter tail (possibly at several tied paths).
#[derive(Clone, Debug, PartialEq)]
pub enum Slot {
    /// `Const` leaf at node index `node` of network `network`.
    Const {
        /// Oscillator (network) index.
        network: usize,
        /// Node index in the network's prefix order.
        node: usize,
        /// Leaves `(network, node, sign)` tied to this one (the mirror network of a `--tie`):
        /// they take the value times `sign` (-1 where the structure file wrote the mirror
        /// constant with the opposite sign, the lateral terms of a left/right pair).
        copies: Vec<(usize, usize, f64)>,
    },
    /// Numbers in the TOML tail, by dotted path (`neural.oscillators.1.tau`; array elements by
    /// index); several paths are tied (all set to the value of the first).
    Param(Vec<String>),
}

impl Slot {
    /// A short name for logs: `f2[5]` (network f2, node 5; `=f8[5]` for a tied copy) or the
    /// dotted path(s) joined by `+`.
    pub fn name(&self) -> String {
        match self {
            Slot::Const {
                network,
                node,
                copies,
            } => {
                let mut s = format!("f{}[{node}]", 2 * network);
                for (k, i, sign) in copies {
                    let minus = if *sign < 0.0 { "-" } else { "" };
                    s.push_str(&format!("={minus}f{}[{i}]", 2 * k));
                }
                s
            }
            Slot::Param(p) => p.join("+"),
        }
    }
}

/// What [`TuneSpace::new`] tunes.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct SpaceOptions {
    /// Tune only the constants of these oscillators' networks (all when `None`).
    pub networks: Option<Vec<usize>>,
    /// Tail numbers to tune: each entry one dotted path, or several joined by `+` that share one
    /// value (e.g. the two hips' `tau`).
    pub params: Vec<String>,
    /// Pairs `(a, b)` of mirror networks whose constants are tied: network `b` must have the
    /// same shape as `a` with its constants at the same nodes (the left leg's copy of the
    /// right's formula with the sensors swapped); its constants take `a`'s values, and it is
    /// tuned only through `a`. The tie holds from the start: `b`'s constants are set to `a`'s.
    pub ties: Vec<(usize, usize)>,
    /// Smallest coding scale (for constants at or near 0). Default used by the CLI: 0.5.
    pub min_scale: f64,
    /// Constants with exactly these values in the structure file are kept, not tuned: the
    /// structural numbers of a hand-designed network, such as the 1 of a swing gate
    /// `(- 1 s_r)`, whose tuning would turn the gate into an offset (a term active in stance).
    pub keep: Vec<f64>,
}

/// What is tuned, and how a coded vector `y` becomes a controller.
#[derive(Clone, Debug)]
pub struct TuneSpace {
    networks: Vec<Tree>,
    params: Params,
    tail: Option<Tail>,
    /// The tuned numbers, in coding order.
    pub slots: Vec<Slot>,
    /// Their values in the structure file.
    pub x0: Vec<f64>,
    /// Their coding scales `s_i`.
    pub scale: Vec<f64>,
}

/// A decoded candidate: networks and typed parameters.
#[derive(Clone, Debug)]
pub struct Candidate {
    /// The networks with the candidate's constants.
    pub networks: Vec<Tree>,
    /// The walk's parameters with the candidate's tuned numbers.
    pub params: Params,
}

impl TuneSpace {
    /// The space of `ctl` ([`SpaceOptions`]): every `Const` leaf of the chosen networks (tied
    /// mirror networks through their first network), then the tail numbers named in
    /// `opts.params` (each one the file's tail writes, and a number [`Params::number_mut`]
    /// names). `params` are the file's resolved parameters ([`crate::params::resolve`]), the
    /// start of every candidate.
    pub fn new(
        ctl: &Controller,
        params: &Params,
        opts: &SpaceOptions,
    ) -> Result<TuneSpace, TuneError> {
        let min_scale = opts.min_scale;
        if !(min_scale.is_finite() && min_scale > 0.0) {
            return Err(TuneError::MinScale(min_scale));
        }
        let n = ctl.networks.len();
        let chosen = |k: usize| opts.networks.as_ref().is_none_or(|o| o.contains(&k));
        if let Some(only) = &opts.networks {
            if let Some(bad) = only.iter().find(|&&k| k >= n) {
                return Err(TuneError::NoSuchNetwork { bad: *bad, n });
            }
        }
        let mut networks = ctl.networks.clone();
        let mut tied_to: Vec<Option<usize>> = vec![None; n];
        // Per tied copy, the sign of each node's constant relative to its original's.
        let mut tie_sign: Vec<Vec<f64>> = vec![Vec::new(); n];
        for &(a, b) in &opts.ties {
            if a >= n || b >= n || a == b {
                return Err(TuneError::TieRange { a, b, n });
            }
            if tied_to[b].is_some() || tied_to[a].is_some() {
                return Err(TuneError::TiedTwice { a, b });
            }
            let (copy, signs) = tied_copy(&networks[a], &networks[b], a, b)?;
            networks[b] = copy;
            tied_to[b] = Some(a);
            tie_sign[b] = signs;
        }
        let mut slots = Vec::new();
        let mut x0 = Vec::new();
        for (k, tree) in networks.iter().enumerate() {
            if !chosen(k) || tied_to[k].is_some() {
                continue;
            }
            let mirrors: Vec<usize> = (0..n).filter(|&b| tied_to[b] == Some(k)).collect();
            for (i, node) in tree.nodes().iter().enumerate() {
                if let NodeKind::Const(c) = node.kind {
                    if opts.keep.contains(&c) {
                        continue;
                    }
                    slots.push(Slot::Const {
                        network: k,
                        node: i,
                        copies: mirrors.iter().map(|&b| (b, i, tie_sign[b][i])).collect(),
                    });
                    x0.push(c);
                }
            }
        }
        for p in &opts.params {
            let paths: Vec<String> = p.split('+').map(|s| s.trim().to_string()).collect();
            for q in &paths {
                tail_number(ctl.tail.as_ref(), params, q)?;
            }
            x0.push(tail_number(ctl.tail.as_ref(), params, &paths[0])?);
            slots.push(Slot::Param(paths));
        }
        let scale = x0.iter().map(|v| v.abs().max(min_scale)).collect();
        Ok(TuneSpace {
            networks,
            params: params.clone(),
            tail: ctl.tail.clone(),
            slots,
            x0,
            scale,
        })
    }

    /// Number of tuned numbers.
    pub fn dim(&self) -> usize {
        self.slots.len()
    }

    /// The structure file's tail (None if it has none).
    pub fn tail(&self) -> Option<&Tail> {
        self.tail.as_ref()
    }

    /// The structure file's resolved parameters.
    pub fn params(&self) -> &Params {
        &self.params
    }

    /// The tail to write with `cand`: the structure file's, with the tuned numbers set (then
    /// re-serialised) when any tail number is tuned, else verbatim.
    pub fn tail_text(&self, cand: &Candidate) -> Option<String> {
        let paths: Vec<String> = self
            .slots
            .iter()
            .filter_map(|s| match s {
                Slot::Param(p) => Some(p.clone()),
                Slot::Const { .. } => None,
            })
            .flatten()
            .collect();
        let tail = self.tail.as_ref()?;
        Some(match paths.is_empty() {
            true => tail.text(),
            false => tail.with_numbers(&paths, &cand.params).text(),
        })
    }

    /// The values `x0 + s y`.
    pub fn values(&self, y: &[f64]) -> Vec<f64> {
        self.x0
            .iter()
            .zip(&self.scale)
            .zip(y)
            .map(|((x, s), y)| x + s * y)
            .collect()
    }

    /// The controller coded by `y`.
    pub fn decode(&self, y: &[f64]) -> Candidate {
        let values = self.values(y);
        let mut nodes: Vec<Vec<Node>> = self.networks.iter().map(|t| t.nodes().to_vec()).collect();
        let mut params = self.params.clone();
        for (slot, v) in self.slots.iter().zip(&values) {
            match slot {
                Slot::Const {
                    network,
                    node,
                    copies,
                } => {
                    nodes[*network][*node].kind = NodeKind::Const(*v);
                    for &(k, i, sign) in copies {
                        nodes[k][i].kind = NodeKind::Const(sign * *v);
                    }
                }
                Slot::Param(paths) => {
                    for p in paths {
                        // The paths were checked in `new`.
                        if let Some(slot) = params.number_mut(p) {
                            *slot = *v;
                        }
                    }
                }
            }
        }
        let networks = nodes
            .into_iter()
            .map(|n| Tree::from_nodes(n).expect("only constant values changed"))
            .collect();
        Candidate { networks, params }
    }
}

/// Network `b` tied to `a` (original `ta`, copy `tb`): the same shape, each constant the
/// original's, with the sign the copy wrote it with; and those signs per node.
fn tied_copy(ta: &Tree, tb: &Tree, a: usize, b: usize) -> Result<(Tree, Vec<f64>), TuneError> {
    let same_shape = ta.len() == tb.len()
        && ta.nodes().iter().zip(tb.nodes()).all(|(x, y)| {
            x.size == y.size
                && match (x.kind, y.kind) {
                    (NodeKind::Const(_), NodeKind::Const(_)) => true,
                    (NodeKind::Func(f), NodeKind::Func(g)) => f == g,
                    (NodeKind::Var(_), NodeKind::Var(_)) => true,
                    _ => false,
                }
        });
    if !same_shape {
        return Err(TuneError::TieShape { a, b });
    }
    let mut nodes = tb.nodes().to_vec();
    let mut signs = vec![1.0; nodes.len()];
    for (i, x) in ta.nodes().iter().enumerate() {
        if let (NodeKind::Const(c), NodeKind::Const(d)) = (x.kind, nodes[i].kind) {
            // A mirror constant written with the opposite sign stays opposite (a zero
            // too, written `0.0` against `-0.0`, for a term that starts switched off);
            // any other value is replaced by the original's (the tie holds from the
            // start).
            if d == -c && (c != 0.0 || c.is_sign_negative() != d.is_sign_negative()) {
                signs[i] = -1.0;
            }
            nodes[i].kind = NodeKind::Const(signs[i] * c);
        }
    }
    let copy = Tree::from_nodes(nodes).expect("only constants changed");
    Ok((copy, signs))
}

/// The number at a dotted path of the tail, checked: the file's tail writes it and it is a
/// typed number of [`Params`]; its value in `params`.
pub(super) fn tail_number(
    tail: Option<&Tail>,
    params: &Params,
    path: &str,
) -> Result<f64, TuneError> {
    let bad = |problem| TuneError::TailPath {
        path: path.to_string(),
        problem,
    };
    let tail = tail.ok_or_else(|| bad(TailProblem::NoTail))?;
    if tail.number(path).is_none() {
        return Err(bad(TailProblem::NotWritten));
    }
    params
        .number(path)
        .ok_or_else(|| bad(TailProblem::NotTunable))
}
