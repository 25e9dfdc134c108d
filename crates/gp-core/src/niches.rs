//! Niches: a MAP-Elites grid kept inside the population, so that stepping stones survive.
//!
//! Why: greedy selection keeps only what scores best now. In this project's from-scratch
//! walkers, a gait that dives forward and falls after seven quick steps outscores one that
//! takes four and stays up, although only the second can grow the horizon; the stalled runs
//! held such divers for hundreds of generations and lost every walker that stayed up.
//! MAP-Elites (Mouret and Clune, "Illuminating search spaces by mapping elites",
//! arXiv:1504.04909, 2015; Cully, Clune, Tarapore and Mouret, Nature 521:503-507, 2015) keeps
//! the best individual of each cell of a grid over behaviour descriptors and breeds from the
//! cells, so a behaviour that does not score best yet is kept as long as it is the best of
//! its kind.
//!
//! The rules ([`crate::engine::breed_with_cases`] applies them):
//! - each group's cell is given by two of its evaluation's scores ([`Evaluation::scores`]),
//!   `x` and `y`, each binned by its increasing `edges` (`k` edges make `k + 1` bins: below
//!   the first, between each pair, from the last up). An axis with `per_horizon` reads its
//!   score divided by the horizon the group was walked at (for a walker: the fraction of the
//!   horizon survived). A group with a missing or non-finite score has no cell;
//! - the best group of each occupied cell (highest fitness, NaN lowest, the lowest index of
//!   equals) is a niche elite: copied unchanged into the next generation after the
//!   `elitism` best, in cell order (row-major, `x` fastest), unless it is one of those;
//! - each parent pick is, with probability `parents`, a niche elite drawn uniformly, and
//!   otherwise the configured selection's pick.
//!
//! The grid lives in the population (no archive), so a checkpoint of the population is a
//! checkpoint of the grid and a resumed run breeds as an uninterrupted one. The copies reuse
//! their evaluations (no walk) while the horizon stays the same, as every copy does.
//! Not combined with islands (refused by [`crate::GpConfig::validate`]).

use crate::engine::Evaluation;
use crate::select::rank_order;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// One axis of the grid.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Axis {
    /// The score it reads ([`Evaluation::scores`]).
    pub score: String,
    /// Increasing, finite bin edges (at least one).
    pub edges: Vec<f64>,
    /// Read the score divided by the group's horizon ([`crate::Engine::set_horizon`]); a
    /// run without a horizon reads the score itself.
    #[serde(default)]
    pub per_horizon: bool,
}

impl Axis {
    fn bins(&self) -> usize {
        self.edges.len() + 1
    }

    /// The bin of `e` on this axis, if its score is there and finite.
    fn bin(&self, e: &Evaluation, horizon: Option<f64>) -> Option<usize> {
        let mut v = *e.scores.get(&self.score)?;
        if self.per_horizon {
            if let Some(h) = horizon {
                v /= h;
            }
        }
        v.is_finite()
            .then(|| self.edges.iter().take_while(|&&edge| v >= edge).count())
    }

    /// The fields are named `score` and `edges` (dotted paths for the error).
    fn validate(
        &self,
        score: &'static str,
        edges: &'static str,
    ) -> Result<(), (&'static str, String)> {
        if self.score.is_empty() {
            return Err((score, "must name a score".into()));
        }
        if self.edges.is_empty() {
            return Err((edges, "must give at least one edge".into()));
        }
        if let Some(e) = self.edges.iter().find(|e| !e.is_finite()) {
            return Err((edges, format!("must be finite, got {e}")));
        }
        if self.edges.windows(2).any(|w| w[0] >= w[1]) {
            return Err((
                edges,
                format!("must increase strictly, got {:?}", self.edges),
            ));
        }
        Ok(())
    }
}

/// Niche settings (`gp.niches = { x = {...}, y = {...}, parents = 0.2 }`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Niches {
    /// The first descriptor.
    pub x: Axis,
    /// The second descriptor.
    pub y: Axis,
    /// Probability that a parent pick is a niche elite, in [0, 1].
    pub parents: f64,
}

impl Niches {
    /// Number of cells of the grid.
    pub fn cells(&self) -> usize {
        self.x.bins() * self.y.bins()
    }

    /// The cell of each evaluation (`None`: a score missing or not finite), the groups walked
    /// at `horizon`.
    pub fn cell_of(&self, evaluations: &[Evaluation], horizon: Option<f64>) -> Vec<Option<u32>> {
        evaluations
            .iter()
            .map(|e| {
                let x = self.x.bin(e, horizon)?;
                let y = self.y.bin(e, horizon)?;
                Some((y * self.x.bins() + x) as u32)
            })
            .collect()
    }

    /// Check the settings for a population of `n` with `elitism` elites: the offending field
    /// and the problem.
    pub(crate) fn validate(&self, n: usize, elitism: usize) -> Result<(), (&'static str, String)> {
        self.x.validate("niches.x.score", "niches.x.edges")?;
        self.y.validate("niches.y.score", "niches.y.edges")?;
        if !(0.0..=1.0).contains(&self.parents) {
            return Err((
                "niches.parents",
                format!("must be in [0, 1], got {}", self.parents),
            ));
        }
        if elitism + self.cells() >= n {
            return Err((
                "niches",
                format!(
                    "{} cells + elitism ({elitism}) must be smaller than population_size ({n}), \
                     so that some groups are bred",
                    self.cells()
                ),
            ));
        }
        Ok(())
    }
}

/// The niche elites of a population with `fitness` and cells `cells`: the best of each
/// occupied cell, in cell order (module doc).
pub fn elites(fitness: &[f64], cells: &[Option<u32>]) -> Vec<usize> {
    // Visited best first, so the first group seen in a cell is its best; a map keeps the
    // cells in order.
    let mut best = BTreeMap::new();
    for &i in &rank_order(fitness) {
        if let Some(c) = cells[i as usize] {
            best.entry(c).or_insert(i as usize);
        }
    }
    best.into_values().collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn grid() -> Niches {
        Niches {
            x: Axis {
                score: "time".into(),
                edges: vec![0.5, 1.0],
                per_horizon: true,
            },
            y: Axis {
                score: "speed".into(),
                edges: vec![0.5],
                per_horizon: false,
            },
            parents: 0.2,
        }
    }

    fn eval(fitness: f64, time: f64, speed: f64) -> Evaluation {
        Evaluation::new(fitness)
            .with_score("time", time)
            .with_score("speed", speed)
    }

    #[test]
    fn cells_bin_each_axis_by_its_edges_and_the_horizon() {
        let g = grid();
        assert_eq!(g.cells(), 6);
        let es = [
            eval(1.0, 1.0, 0.1),      // 1/4 of the horizon, slow: x 0, y 0
            eval(1.0, 2.0, 0.1),      // half: x 1 (an edge belongs to the bin above)
            eval(1.0, 4.0, 0.9),      // all of it, fast: x 2, y 1
            eval(1.0, f64::NAN, 0.9), // no cell
            Evaluation::new(1.0).with_score("time", 4.0), // no speed: no cell
        ];
        let cells = g.cell_of(&es, Some(4.0));
        assert_eq!(cells, vec![Some(0), Some(1), Some(5), None, None]);
        // Without a horizon the score is read as it is: 2.0 and 4.0 are both past 1.0.
        assert_eq!(g.cell_of(&es[..3], None), vec![Some(2), Some(2), Some(5)]);
    }

    #[test]
    fn the_best_of_each_cell_is_its_elite_in_cell_order() {
        let fitness = [5.0, 9.0, 7.0, f64::NAN, 7.0, 1.0];
        let cells = [Some(3), Some(0), Some(3), Some(1), Some(3), None];
        // Cell 0: group 1; cell 1: group 3 (its only member, NaN); cell 3: group 2 (7.0, the
        // lower index of the two 7.0s); group 5 has no cell.
        assert_eq!(elites(&fitness, &cells), vec![1, 3, 2]);
        assert!(elites(&fitness, &[None; 6]).is_empty());
    }

    #[test]
    fn bad_settings_name_their_field() {
        assert!(grid().validate(300, 2).is_ok());
        let f = |g: Niches| g.validate(300, 2).unwrap_err().0;
        let mut g = grid();
        g.x.edges = vec![1.0, 1.0];
        assert_eq!(f(g), "niches.x.edges");
        let mut g = grid();
        g.y.edges = vec![];
        assert_eq!(f(g), "niches.y.edges");
        let mut g = grid();
        g.y.edges = vec![f64::INFINITY];
        assert_eq!(f(g), "niches.y.edges");
        let mut g = grid();
        g.x.score = String::new();
        assert_eq!(f(g), "niches.x.score");
        let mut g = grid();
        g.parents = 1.5;
        assert_eq!(f(g), "niches.parents");
        // 6 cells + 2 elites leave nothing to breed in a population of 8.
        assert_eq!(grid().validate(8, 2).unwrap_err().0, "niches");
        assert!(grid().validate(9, 2).is_ok());
    }
}
