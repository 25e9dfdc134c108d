//! Per-generation statistics, one JSON line each.
//!
//! Everything here is a function of the population and its evaluations, never of the wall
//! clock, so two runs with the same seed write byte-identical statistics (and a resumed run
//! continues the same log). Non-finite values serialize as JSON `null`.

use crate::engine::Evaluation;
use crate::group::{fold_group_hash, tree_hash, Group, GROUP_HASH_SEED};
use crate::select::{rank_key, rank_order};
use serde::{Deserialize, Serialize};
use std::collections::{BTreeMap, HashSet};

/// Tree shape and diversity of one sub-population position.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PositionStats {
    /// Mean number of nodes.
    pub mean_size: f64,
    /// Largest number of nodes.
    pub max_size: usize,
    /// Mean depth.
    pub mean_depth: f64,
    /// Largest depth.
    pub max_depth: usize,
    /// Fraction of distinct trees at this position (1 = all different).
    pub distinct: f64,
}

/// Summary of one evaluated generation.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct GenerationStats {
    /// Generation number (0 = the initial population).
    pub generation: u64,
    /// Evaluations (walks) made for this generation's groups outside tuning: one per group
    /// evaluated and fitness case walked, the best's extra cases with `GpConfig::case_top`
    /// included (copies may reuse their parent's evaluation and then count none).
    pub evaluated: usize,
    /// Best fitness in this generation.
    pub best_fitness: f64,
    /// Mean fitness (NaN counted as minus infinity).
    pub mean_fitness: f64,
    /// Median fitness (NaN counted as minus infinity).
    pub median_fitness: f64,
    /// Population index of the best group.
    pub best_index: usize,
    /// Whether the best group reports success.
    pub best_success: bool,
    /// Number of groups reporting success.
    pub successes: usize,
    /// The best group's named extra scores.
    pub best_scores: BTreeMap<String, f64>,
    /// Fraction of distinct groups.
    pub distinct_groups: f64,
    /// Shape and diversity per position.
    pub positions: Vec<PositionStats>,
    /// Extra evaluations of memetic constant tuning this generation
    /// ([`crate::memetic`]; 0 when it is off).
    pub tuning_evaluated: usize,
    /// Groups that tuning replaced by a better copy this generation.
    pub tuning_improved: usize,
    /// Evaluations this generation (tuning included) whose fitness was not finite (failed or
    /// diverged): per group as its cases' fitness picks it, and per walk for the extra cases
    /// `GpConfig::case_top` walks.
    pub nonfinite: usize,
    /// Every evaluation of the run so far, this generation's and tuning's included.
    pub evaluations_total: u64,
    /// The evaluation horizon this generation ran with ([`crate::engine::Batch::horizon`]).
    pub horizon: Option<f64>,
    /// With adaptive terminal selection ([`crate::adaptive`]): the ten largest terminal
    /// weights after this generation's update, for the whole group
    /// ([`crate::adaptive::top_weights`]), as `[name, weight]`; `None` when it is off.
    pub terminal_weights_top: Option<Vec<(String, f64)>>,
}

impl GenerationStats {
    /// Statistics of `population` (non-empty) with its `evaluations` (same order).
    pub fn compute(
        generation: u64,
        population: &[Group],
        evaluations: &[Evaluation],
        evaluated: usize,
    ) -> GenerationStats {
        let n = population.len();
        let fitness: Vec<f64> = evaluations.iter().map(|e| e.fitness).collect();
        let order = rank_order(&fitness);
        let best_index = order[0] as usize;
        let keys: Vec<f64> = order
            .iter()
            .map(|&i| rank_key(fitness[i as usize]))
            .collect();
        // keys is sorted best first; the median is the middle of the sorted list.
        let median_fitness = if n % 2 == 1 {
            keys[n / 2]
        } else {
            0.5 * (keys[n / 2 - 1] + keys[n / 2])
        };
        let mean_fitness = keys.iter().sum::<f64>() / n as f64;
        let k = population[0].len();
        // One pass over the trees: each tree is hashed once, for its position's diversity and
        // (folded as `group_hash` does) for the group's.
        let mut seen: Vec<HashSet<u64>> = (0..k).map(|_| HashSet::with_capacity(n)).collect();
        let mut sums = vec![(0, 0, 0, 0); k]; // size sum, depth sum, max size, max depth
        let mut groups: HashSet<u64> = HashSet::with_capacity(n);
        for g in population {
            let mut group = GROUP_HASH_SEED;
            for ((t, seen), sum) in g.trees.iter().zip(&mut seen).zip(&mut sums) {
                let d = t.depth();
                *sum = (sum.0 + t.len(), sum.1 + d, sum.2.max(t.len()), sum.3.max(d));
                let h = tree_hash(t);
                seen.insert(h);
                group = fold_group_hash(group, h);
            }
            groups.insert(group);
        }
        let positions = seen
            .iter()
            .zip(&sums)
            .map(
                |(seen, &(size_sum, depth_sum, max_size, max_depth))| PositionStats {
                    mean_size: size_sum as f64 / n as f64,
                    max_size,
                    mean_depth: depth_sum as f64 / n as f64,
                    max_depth,
                    distinct: seen.len() as f64 / n as f64,
                },
            )
            .collect();
        GenerationStats {
            generation,
            evaluated,
            best_fitness: fitness[best_index],
            mean_fitness,
            median_fitness,
            best_index,
            best_success: evaluations[best_index].success,
            successes: evaluations.iter().filter(|e| e.success).count(),
            best_scores: evaluations[best_index].scores.clone(),
            distinct_groups: groups.len() as f64 / n as f64,
            positions,
            tuning_evaluated: 0,
            tuning_improved: 0,
            nonfinite: 0,
            evaluations_total: 0,
            horizon: None,
            terminal_weights_top: None,
        }
    }

    /// The statistics as one line of JSON (no trailing newline).
    pub fn to_json_line(&self) -> String {
        serde_json::to_string(self).expect("statistics always serialize")
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tree::{NodeKind, Tree};

    #[test]
    fn small_population_summary() {
        let leaf = |v| Tree::leaf(NodeKind::Var(v));
        let pair = Tree::from_prefix(&[
            NodeKind::Func(crate::Func::Add),
            NodeKind::Var(0),
            NodeKind::Var(1),
        ])
        .unwrap();
        let pop = vec![
            Group::new(vec![leaf(0), pair.clone()]),
            Group::new(vec![leaf(0), leaf(1)]),
            Group::new(vec![leaf(0), pair]),
            Group::new(vec![leaf(1), leaf(1)]),
        ];
        let ev = |f: f64, s| Evaluation {
            fitness: f,
            success: s,
            scores: BTreeMap::from([("steps".to_string(), f * 2.0)]),
            cases: Vec::new(),
        };
        let evals = vec![
            ev(1.0, false),
            ev(f64::NAN, false),
            ev(5.0, true),
            ev(2.0, false),
        ];
        let s = GenerationStats::compute(3, &pop, &evals, 4);
        assert_eq!(s.best_index, 2);
        assert_eq!(s.best_fitness, 5.0);
        assert_eq!(s.median_fitness, 1.5);
        assert_eq!(s.mean_fitness, f64::NEG_INFINITY);
        assert!(s.best_success);
        assert_eq!(s.successes, 1);
        assert_eq!(s.best_scores["steps"], 10.0);
        assert_eq!(s.distinct_groups, 0.75);
        assert_eq!(s.positions[0].distinct, 0.5);
        assert_eq!(s.positions[1].max_size, 3);
        assert_eq!(s.positions[1].mean_depth, 0.5);
        let line = s.to_json_line();
        assert!(!line.contains('\n'));
        assert!(line.contains("\"mean_fitness\":null"));
    }
}
