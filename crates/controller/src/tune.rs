//! Tuning the numeric constants of a fixed-structure controller: CMA-ES over the constants of
//! the 12 feedback networks (and optionally named parameters of the file's TOML tail), as Hase
//! and Yamazaki tuned their hand-designed networks. The structure (which sensors, which
//! products, which functions) is never changed: only `Const` leaves and the named tail numbers
//! move.
//!
//! ## Pieces
//! - [`TuneSpace`]: what is tuned. Each tuned number `v_i` is coded as `v_i = x0_i + s_i y_i`
//!   with `x0_i` its value in the structure file and `s_i = max(|x0_i|, min_scale)`, so CMA-ES
//!   works on `y` (start 0, step size `sigma` = relative change) and a sign flip is reachable.
//! - [`Objective`]: the walk's own fitness ([`biped_sim::WalkResult::fitness`], the paper's
//!   `10 x distance + 100 x steps` unless the tail changes the weights) plus the tuning terms
//!   documented there (survival time, a speed band, a stride-period target).
//! - [`Cmaes`]: the general CMA-ES of [`gp_core::cmaes`] (re-exported here), which maximises.
//! - [`run`]: the generation loop; the caller supplies the batch evaluator (the CLI spreads it
//!   over a rayon pool), so this crate stays free of threads.
//!
//! ## Determinism
//! Candidate `i` of generation `g` is drawn from `gp_core::rng::stream(seed, g, i, TUNE)`, the
//! evaluation is a pure function of the candidate, and all updates run serially in candidate
//! order (ties broken by index). So a run gives the same bits for a seed whatever the number of
//! threads or the order in which the batch was evaluated (tested).

use crate::ctl::Controller;
use crate::params::{Params, Tail};
use biped_sim::{simulate, WalkResult, Walker};
pub use gp_core::cmaes::{run, Cmaes, CmaesOptions, GenerationLog, TuneOutcome};
use gp_core::{Node, NodeKind, Tree};
use serde::Serialize;

pub use gp_core::cmaes::TUNE;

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
    ) -> Result<TuneSpace, String> {
        let min_scale = opts.min_scale;
        if !(min_scale.is_finite() && min_scale > 0.0) {
            return Err(format!("min_scale: must be positive, got {min_scale}"));
        }
        let n = ctl.networks.len();
        let chosen = |k: usize| opts.networks.as_ref().is_none_or(|o| o.contains(&k));
        if let Some(only) = &opts.networks {
            if let Some(bad) = only.iter().find(|&&k| k >= n) {
                return Err(format!(
                    "networks: oscillator {bad} does not exist (0..{n})"
                ));
            }
        }
        let mut networks = ctl.networks.clone();
        let mut tied_to: Vec<Option<usize>> = vec![None; n];
        // Per tied copy, the sign of each node's constant relative to its original's.
        let mut tie_sign: Vec<Vec<f64>> = vec![Vec::new(); n];
        for &(a, b) in &opts.ties {
            if a >= n || b >= n || a == b {
                return Err(format!(
                    "tie {a}:{b}: needs two different oscillators below {n}"
                ));
            }
            if tied_to[b].is_some() || tied_to[a].is_some() {
                return Err(format!(
                    "tie {a}:{b}: a network can be in one tie only, as its copy"
                ));
            }
            let (ta, tb) = (&networks[a], &networks[b]);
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
                return Err(format!(
                    "tie {a}:{b}: networks f{} and f{} differ in shape (functions, leaves \
                     or constant positions)",
                    2 * a,
                    2 * b
                ));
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
            networks[b] = Tree::from_nodes(nodes).expect("only constants changed");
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

/// The number at a dotted path of the tail, checked: the file's tail writes it and it is a
/// typed number of [`Params`]; its value in `params`.
fn tail_number(tail: Option<&Tail>, params: &Params, path: &str) -> Result<f64, String> {
    let tail = tail.ok_or_else(|| format!("{path}: the controller file has no TOML tail"))?;
    if tail.number(path).is_none() {
        return Err(format!(
            "{path}: not a number the file's TOML tail writes (set it first: `evobiped ctl set`)"
        ));
    }
    params.number(path).ok_or_else(|| {
        format!(
            "{path}: not a tunable number (initial.forward_speed, initial.lateral_speed, \
             neural.oscillators.K.{{tau,tau_prime,beta,u0,w}}, neural.sigmoid.{{gain,range}}, \
             neural.connections.K.weight, walk.dt)"
        )
    })
}

/// The tuning objective (maximised):
///
/// ```text
/// F = walk fitness + survival T - T (speed_penalty d_speed + period_penalty d_period)
///     - energy_penalty E
/// ```
///
/// with `T` the simulated time before the walk ended (the walk runs `seconds` with no stop
/// rule), `d_speed` how far the mean speed lies outside `[speed_min, speed_max]` (m/s),
/// `d_period = |stride period - period_target|` (s; 0 while fewer than 3 counted steps give no
/// stride period) and `E` the muscles' positive work (J). The speed and period penalties are
/// per simulated second so that they weigh the same at every walk length as the reward they
/// correct (about 100 per step plus 10 per metre). A diverged
/// walk, or one further than `1 m + 5 m/s x T`, scores [`INVALID`].
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Objective {
    /// Reward per simulated second, before a fall. Default 50.
    pub survival: f64,
    /// Lower end of the speed band, m/s. Default 0.8.
    pub speed_min: f64,
    /// Upper end of the speed band, m/s. Default 1.4.
    pub speed_max: f64,
    /// Penalty per second and per m/s outside the band. Default 200.
    pub speed_penalty: f64,
    /// Stride period target, s. Default 1.0.
    pub period_target: f64,
    /// Penalty per second and per second of stride-period error. Default 200.
    pub period_penalty: f64,
    /// Penalty per joule of positive muscle work. Default 0.
    pub energy_penalty: f64,
}

impl Default for Objective {
    fn default() -> Self {
        Objective {
            survival: 50.0,
            speed_min: 0.8,
            speed_max: 1.4,
            speed_penalty: 200.0,
            period_target: 1.0,
            period_penalty: 200.0,
            energy_penalty: 0.0,
        }
    }
}

impl Objective {
    /// The tuning fitness of a walk.
    pub fn score(&self, r: &WalkResult) -> f64 {
        let t = r.time;
        // A walk that diverged, or whose distance is physically impossible (a numerical blow-up
        // the simulator did not catch, as seen in 3D: 1e27 m in one step), must not win.
        if r.diverged || !r.distance.is_finite() || r.distance.abs() > 1.0 + 5.0 * t {
            return INVALID;
        }
        let d_speed = if r.speed < self.speed_min {
            self.speed_min - r.speed
        } else if r.speed > self.speed_max {
            r.speed - self.speed_max
        } else {
            0.0
        };
        let d_period = if r.stride_period > 0.0 {
            (r.stride_period - self.period_target).abs()
        } else {
            0.0
        };
        let f = r.fitness + self.survival * t
            - t * (self.speed_penalty * d_speed + self.period_penalty * d_period)
            - self.energy_penalty * r.energy;
        if f.is_finite() {
            f
        } else {
            INVALID
        }
    }
}

/// The fitness of a candidate that cannot be simulated (invalid tail) or gives a non-finite
/// score: far below any walk, yet finite so logs stay valid JSON.
pub const INVALID: f64 = -1e12;

/// Simulate one candidate on `base`'s body (the walker built from the candidate's
/// parameters, which also give the walk settings); the fitness and the walk (None if the
/// parameters do not build a walker).
pub fn evaluate(
    base: &Walker,
    objective: &Objective,
    cand: &Candidate,
) -> (f64, Option<WalkResult>) {
    let Ok(w) = cand.params.walker(base) else {
        return (INVALID, None);
    };
    let mut fb = crate::TapeFeedback::new(&cand.networks);
    let r = simulate(&w, &cand.params.walk, &mut fb, None);
    (objective.score(&r), Some(r))
}

/// A start variant for robust tuning: the tail number at `path` moved by `delta` (for example
/// the initial sideways speed by +-0.05 m/s). A controller tuned on one start can be a long
/// transient fitted to that start rather than a gait: the 3D reference of issue 5 walked 16
/// steps from its tuned start and 3-7 steps from starts 0.03 m/s either side. Scoring the mean
/// over several starts rewards a gait that the controller returns to.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Variant {
    /// Dotted path of a number in the TOML tail.
    pub path: String,
    /// Offset added to the candidate's value there.
    pub delta: f64,
}

impl Variant {
    /// Parse `PATH=D1:D2:...` (one variant per offset), e.g. `initial.lateral_speed=-0.05:0.05`.
    pub fn parse(spec: &str) -> Result<Vec<Variant>, String> {
        let (path, deltas) = spec
            .split_once('=')
            .ok_or_else(|| format!("`{spec}`: expected PATH=D1:D2:..."))?;
        let path = path.trim();
        if path.is_empty() {
            return Err(format!("`{spec}`: empty path"));
        }
        deltas
            .split(':')
            .map(|d| {
                let delta: f64 = d
                    .trim()
                    .parse()
                    .map_err(|_| format!("`{spec}`: `{d}` is not a number"))?;
                if !delta.is_finite() || delta == 0.0 {
                    return Err(format!(
                        "`{spec}`: offset `{d}` must be finite and non-zero"
                    ));
                }
                Ok(Variant {
                    path: path.to_string(),
                    delta,
                })
            })
            .collect()
    }

    /// Checks that `path` names a number the structure file's tail writes (and a typed one).
    pub fn check(&self, space: &TuneSpace) -> Result<(), String> {
        tail_number(space.tail(), space.params(), &self.path).map(|_| ())
    }

    /// The candidate with this variant's start: its tail number moved by `delta`.
    pub fn apply(&self, cand: &Candidate) -> Result<Candidate, String> {
        let mut c = cand.clone();
        let v = c
            .params
            .number_mut(&self.path)
            .ok_or_else(|| format!("{}: not a tunable number", self.path))?;
        *v += self.delta;
        Ok(c)
    }
}

/// [`evaluate`] at the candidate's own start and at each of `variants`: the mean of the scores
/// (an unbuildable variant scores [`INVALID`]) and the walk from the candidate's own start.
/// With no variants this is [`evaluate`].
pub fn evaluate_robust(
    base: &Walker,
    objective: &Objective,
    cand: &Candidate,
    variants: &[Variant],
) -> (f64, Option<WalkResult>) {
    let (own, walk) = evaluate(base, objective, cand);
    if variants.is_empty() {
        return (own, walk);
    }
    let mut sum = own;
    for v in variants {
        sum += match v.apply(cand) {
            Ok(c) => evaluate(base, objective, &c).0,
            Err(_) => INVALID,
        };
    }
    (sum / (1 + variants.len()) as f64, walk)
}

#[cfg(test)]
mod tests {
    use super::*;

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
        assert_eq!(tail.text(), "[neural]\noscillators = [{ tau = 0.05 }, { tau = 0.025 }]\n[initial]\nforward_speed = 1\n");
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
}
