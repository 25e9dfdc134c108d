//! Adaptive terminal selection (`gp.adaptive_terminals`; the paper's ref. [9], Ok, Miyashita
//! and Nishihara 2000; the design follows Janikow's ACGP): after each generation, the terminal
//! weights of every evolved position move toward the terminals the best groups *express*.
//!
//! For position `k`, over the `top` best groups of the generation (rank order, NaN last):
//!
//! ```text
//! count_v  = occurrences of variable v in the expressed code of tree k (infix::expressed_var_counts:
//!            dead code under x*0, x - x, H(K x), ... is not counted)
//! target_v = S * count_v / sum(count)            S = sum of the variables' weights (kept fixed)
//! w_v     <- (1 - rate) * w_v + rate * target_v   (smoothing)
//! w_v     <- (1 - floor) * w_v + floor * S / n    (no terminal dies; n = number of variables)
//! ```
//!
//! Both steps keep the variables' total at `S` (so the mean sensor weight stays `S / n`), and
//! the second keeps every weight at least `floor * S / n`.
//!
//! Only the variables' weights adapt, and only those above zero: a variable the problem weighted
//! 0 (a terminal a position may not read) stays excluded; `floor > 0` keeps every other one
//! above zero for good. The constant terminal's weight is left as configured
//! (`problem.erc_weight` in evobiped), and because the variables' total is kept, it keeps its
//! meaning: the constant's weight against a sensor of mean weight. A position whose top trees
//! express no variable keeps its weights. The weights live in the primitive sets, which the
//! checkpoint stores, so a resumed run continues with exactly the same weights; mutation (and
//! any later initialisation) draws terminals by them ([`crate::init::TreeBuilder`]).

use crate::engine::Evaluation;
use crate::group::Group;
use crate::infix::expressed_var_counts;
use crate::primitives::{PrimitiveSet, Terminal};
use crate::select::rank_order;
use serde::{Deserialize, Serialize};

/// `gp.adaptive_terminals`: the settings of adaptive terminal selection.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct AdaptiveTerminals {
    /// Number of best groups whose expressed terminals are counted. Default 20.
    pub top: usize,
    /// Smoothing: the share of the new target in the updated weight, in (0, 1]. Default 0.3.
    pub rate: f64,
    /// Smallest weight, as a fraction of the mean variable weight, in (0, 1): each update
    /// mixes this share of uniform weights in. Default 0.05.
    pub floor: f64,
}

impl Default for AdaptiveTerminals {
    fn default() -> Self {
        AdaptiveTerminals {
            top: 20,
            rate: 0.3,
            floor: 0.05,
        }
    }
}

/// How many of the largest weights the statistics report ([`top_weights`]).
pub const REPORTED: usize = 10;

impl AdaptiveTerminals {
    /// Check the settings; the error names the field (below `adaptive_terminals`).
    pub fn validate(&self) -> Result<(), (&'static str, String)> {
        if self.top < 1 {
            return Err(("adaptive_terminals.top", "must be >= 1".into()));
        }
        if !(self.rate > 0.0 && self.rate <= 1.0) {
            return Err((
                "adaptive_terminals.rate",
                format!("must be in (0, 1], got {}", self.rate),
            ));
        }
        if !(self.floor > 0.0 && self.floor < 1.0) {
            return Err((
                "adaptive_terminals.floor",
                format!("must be in (0, 1), got {}", self.floor),
            ));
        }
        Ok(())
    }
}

/// The updated terminal weights of one position's primitive set, from the trees at that
/// position of the `top` best groups (`trees`, any order: the counts are sums).
pub fn updated_weights(
    cfg: &AdaptiveTerminals,
    prims: &PrimitiveSet,
    trees: &[&crate::tree::Tree],
) -> Vec<f64> {
    let mut counts = vec![0u64; prims.num_vars()];
    for t in trees {
        for (c, n) in counts
            .iter_mut()
            .zip(expressed_var_counts(t, prims.num_vars()))
        {
            *c += u64::from(n);
        }
    }
    let vars: Vec<(usize, usize)> = var_terminals(prims)
        .filter(|&(i, _)| prims.terminal_weights[i] > 0.0)
        .collect();
    let mut w = prims.terminal_weights.clone();
    let total: u64 = vars.iter().map(|&(_, v)| counts[v]).sum();
    if vars.is_empty() || total == 0 {
        return w;
    }
    let s: f64 = vars.iter().map(|&(i, _)| w[i]).sum();
    let uniform = s / vars.len() as f64;
    for &(i, v) in &vars {
        let target = s * counts[v] as f64 / total as f64;
        let smoothed = (1.0 - cfg.rate) * w[i] + cfg.rate * target;
        w[i] = (1.0 - cfg.floor) * smoothed + cfg.floor * uniform;
    }
    w
}

/// The variable terminals of `prims`: (terminal index, variable).
fn var_terminals(prims: &PrimitiveSet) -> impl Iterator<Item = (usize, usize)> + '_ {
    prims
        .terminals
        .iter()
        .enumerate()
        .filter_map(|(i, t)| match *t {
            Terminal::Var(v) => Some((i, v as usize)),
            Terminal::Erc => None,
        })
}

/// Update the weights of every evolved position (`frozen[k]` false) from the population's
/// `top` best groups.
pub fn update(
    cfg: &AdaptiveTerminals,
    prims: &mut [PrimitiveSet],
    frozen: &[bool],
    population: &[Group],
    evaluations: &[Evaluation],
) {
    let fitness: Vec<f64> = evaluations.iter().map(|e| e.fitness).collect();
    let best: Vec<usize> = rank_order(&fitness)
        .iter()
        .take(cfg.top)
        .map(|&i| i as usize)
        .collect();
    for (k, p) in prims.iter_mut().enumerate() {
        if frozen[k] {
            continue;
        }
        let trees: Vec<&crate::tree::Tree> =
            best.iter().map(|&i| &population[i].trees[k]).collect();
        p.terminal_weights = updated_weights(cfg, p, &trees);
    }
}

/// The [`REPORTED`] largest variable weights for the whole group: per variable name the mean
/// over the evolved positions of its weight divided by that position's mean variable weight (1
/// = as likely as on average), largest first (ties in variable order).
pub fn top_weights(prims: &[PrimitiveSet], frozen: &[bool]) -> Vec<(String, f64)> {
    let Some(first) = prims.first() else {
        return Vec::new();
    };
    let mut sum = vec![0.0; first.num_vars()];
    let mut positions = 0usize;
    for (p, _) in prims.iter().zip(frozen).filter(|(_, &f)| !f) {
        let vars: Vec<(usize, usize)> = var_terminals(p).collect();
        if vars.is_empty() || p.num_vars() != sum.len() {
            continue;
        }
        let mean = vars
            .iter()
            .map(|&(i, _)| p.terminal_weights[i])
            .sum::<f64>()
            / vars.len() as f64;
        for &(i, v) in &vars {
            sum[v] += p.terminal_weights[i] / mean;
        }
        positions += 1;
    }
    if positions == 0 {
        return Vec::new();
    }
    let mut v: Vec<(usize, f64)> = sum
        .iter()
        .map(|s| s / positions as f64)
        .enumerate()
        .collect();
    v.sort_by(|a, b| b.1.total_cmp(&a.1).then(a.0.cmp(&b.0)));
    v.into_iter()
        .take(REPORTED)
        .map(|(i, w)| (first.var_names[i].clone(), w))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::primitives::Func;
    use crate::sexpr::{parse_with, ParseOptions};

    fn prims() -> PrimitiveSet {
        let names = ["a", "b", "c", "d"].iter().map(|s| s.to_string()).collect();
        PrimitiveSet::new(names, Func::ALL.to_vec(), Some((-1.0, 1.0)))
    }

    fn tree(s: &str) -> crate::tree::Tree {
        parse_with(s, &prims(), &ParseOptions::default()).unwrap()
    }

    /// The weights move toward the expressed terminals of the top trees; dead code does not
    /// count; the floor keeps every terminal; the variables' total and the constant's weight
    /// stay.
    #[test]
    fn weights_follow_expressed_terminals() {
        let p = prims();
        let cfg = AdaptiveTerminals {
            top: 2,
            rate: 0.5,
            floor: 0.1,
        };
        // `b` occurs only under `* 0`, so it is not expressed.
        let t1 = tree("(+ a (* b 0.0))");
        let t2 = tree("(- a c)");
        let w = updated_weights(&cfg, &p, &[&t1, &t2]);
        let erc = p
            .terminals
            .iter()
            .position(|t| *t == Terminal::Erc)
            .unwrap();
        let var = |name: &str| {
            let v = p.var_names.iter().position(|n| n == name).unwrap() as u16;
            w[p.terminals
                .iter()
                .position(|t| *t == Terminal::Var(v))
                .unwrap()]
        };
        assert_eq!(w[erc], p.terminal_weights[erc]);
        assert!(var("a") > var("c") && var("c") > 1.0, "{w:?}");
        assert!(var("b") < 1.0 && var("d") < 1.0, "{w:?}");
        assert_eq!(var("b"), var("d"));
        let total: f64 = ["a", "b", "c", "d"].iter().map(|n| var(n)).sum();
        assert!((total - 4.0).abs() < 1e-12, "{total}");
        // Repeated updates converge on the counts but never go below the floor.
        let mut q = p.clone();
        for _ in 0..60 {
            q.terminal_weights = updated_weights(&cfg, &q, &[&t1, &t2]);
        }
        let w = &q.terminal_weights;
        let min = w
            .iter()
            .enumerate()
            .filter(|(i, _)| *i != erc)
            .map(|(_, x)| *x)
            .fold(f64::INFINITY, f64::min);
        assert!((0.1 * (1.0 - 1e-12)..0.2).contains(&min), "{w:?}");
        // Nothing expressed: unchanged.
        let constant = tree("(* b 0.0)");
        assert_eq!(updated_weights(&cfg, &p, &[&constant]), p.terminal_weights);
    }

    #[test]
    fn the_report_lists_the_largest_first() {
        let mut p = prims();
        let cfg = AdaptiveTerminals::default();
        let t = tree("(+ c (* c d))");
        p.terminal_weights = updated_weights(&cfg, &p, &[&t]);
        let top = top_weights(&[p.clone(), p], &[false, false]);
        assert_eq!(top.len(), 4);
        assert_eq!(top[0].0, "c");
        assert_eq!(top[1].0, "d");
        assert!(top.windows(2).all(|w| w[0].1 >= w[1].1));
        assert!(top_weights(&[prims()], &[true]).is_empty());
    }

    #[test]
    fn bad_settings_are_named() {
        let bad = |c: AdaptiveTerminals| c.validate().unwrap_err().0;
        let d = AdaptiveTerminals::default;
        assert_eq!(
            bad(AdaptiveTerminals { top: 0, ..d() }),
            "adaptive_terminals.top"
        );
        assert_eq!(
            bad(AdaptiveTerminals { rate: 0.0, ..d() }),
            "adaptive_terminals.rate"
        );
        assert_eq!(
            bad(AdaptiveTerminals { floor: 1.0, ..d() }),
            "adaptive_terminals.floor"
        );
        assert_eq!(
            bad(AdaptiveTerminals { floor: 0.0, ..d() }),
            "adaptive_terminals.floor"
        );
        d().validate().unwrap();
    }
}
