//! Parent selection: greedy over-selection (two forms), tournament, fitness-proportionate.
//!
//! **Fitness convention.** The engine maximises [`crate::Evaluation::fitness`] (higher is
//! better; any real value, negative included). A NaN fitness ranks below everything. Rank-based
//! methods (tournament, the over-selection group boundary by count) use that order directly,
//! ties broken by population index so the order is deterministic. Proportionate methods need
//! non-negative weights, given by [`Adjust`]:
//! - [`Adjust::ShiftMin`] (default): `a = f - min f` over the population, so the worst gets 0
//!   and the scale of `f` (e.g. the walker's `10 x distance + 100 x steps`) is kept;
//! - [`Adjust::InverseError`]: for problems whose fitness is minus an error
//!   (`f = -standardized`), Koza's adjusted fitness `a = 1 / (1 + standardized)`.
//!
//! Non-finite adjusted values become 0. If every weight in a wheel (or wheel segment) is zero,
//! that wheel picks uniformly.
//!
//! **Greedy over-selection, two forms.** Both sort the population best first, split it into a
//! "group I" and the rest, and spin one roulette wheel whose intervals are the adjusted fitness
//! scaled so group I holds `proportion` (0.8) of the wheel and the rest `1 - proportion` —
//! i.e. group I is chosen 80 % of the time and selection inside each group is proportionate.
//! They differ only in where group I ends:
//! - [`Selection::OverselectKoza`] (Koza 1992, ECJ): the best `cutoff x N` individuals *by count*;
//! - [`Selection::OverselectLilgp`] (lil-gp 1.0's `fitness_overselect`): the best individuals
//!   holding the first `cutoff` fraction of the total adjusted fitness *mass* (the individual
//!   that crosses the boundary is included).
//!
//! In both, `cutoff` defaults to lil-gp's `320 / N` (0.32 at N = 1000), capped at 1.
//!
//! **Epsilon-lexicase** ([`Selection::Lexicase`]; Spector 2012, La Cava et al. 2016), over the
//! per-case fitness of each individual ([`crate::Evaluation::cases`], [`Selector::with_cases`];
//! without cases, the fitness is the one case): the cases in a random order; for each, keep
//! the candidates within `epsilon` of the best candidate on that case (NaN ranks last); stop
//! when one is left or the cases run out, then pick uniformly among those left. `epsilon`
//! absent = per case the median absolute deviation of the population's finite values on it
//! (the usual automatic epsilon for continuous fitness). It keeps specialists, such as a group
//! that walks well only from a fast start, that every fitness-ranked method discards.
//! Prepared once per generation: individuals with bit-identical case values form one class
//! (filtered as one, the pick uniform over the members left), and each case's survivors when
//! it comes first; the picks are those of the plain algorithm, draw for draw.
//!
//! **Lexicase over objectives** (`over`, [`objective_cases`]): the "cases" are named measures
//! of one evaluation (for the walker: time survived, forward steps, distance, the fitness)
//! rather than evaluations on several cases. A random order of the objectives then picks the
//! best at one objective among those near the best at another, so parents come from every
//! corner of the population's Pareto front (La Cava, Helmuth, Spector and Moore, Evol.
//! Comput. 27(3), 2019, show lexicase selects only Pareto-front members over its cases): a
//! walker that survives the horizon standing and one that steps far before falling both stay
//! parents, where one weighted sum keeps only the higher of the two.

use crate::rng::GpRng;
use rand::Rng;
use serde::{Deserialize, Serialize};
use std::collections::HashMap;

/// A parent selection method.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "method", rename_all = "snake_case", deny_unknown_fields)]
pub enum Selection {
    /// Koza's greedy over-selection: the top `cutoff` fraction by count gets `proportion` of the
    /// picks; proportionate within each group.
    OverselectKoza {
        /// Fraction of the population in group I; `None` = `320 / population` (capped at 1).
        #[serde(default)]
        cutoff: Option<f64>,
        /// Share of picks from group I (default 0.8).
        #[serde(default = "default_proportion")]
        proportion: f64,
    },
    /// lil-gp's greedy over-selection: group I holds the top `cutoff` of the total adjusted
    /// fitness; wheel intervals scaled to `proportion` / `1 - proportion`; one spin.
    OverselectLilgp {
        /// Fraction of the total adjusted fitness in group I; `None` = `320 / population`.
        #[serde(default)]
        cutoff: Option<f64>,
        /// Share of the wheel given to group I (default 0.8).
        #[serde(default = "default_proportion")]
        proportion: f64,
    },
    /// Tournament: the best of `size` individuals drawn uniformly with replacement.
    Tournament {
        /// Tournament size k (>= 1).
        size: usize,
    },
    /// Fitness-proportionate (roulette wheel) over adjusted fitness.
    Proportionate,
    /// Epsilon-lexicase over the fitness cases, or over named objectives (module doc).
    Lexicase {
        /// Tolerance on every case, >= 0; `None` = per case the median absolute deviation.
        #[serde(default)]
        epsilon: Option<f64>,
        /// Objectives to select over instead of the fitness cases: names of
        /// [`crate::Evaluation::scores`] (higher is better; `-name` for a score where lower is
        /// better), `fitness` for the fitness itself. Empty (the default) = the fitness cases.
        /// A NaN fitness, or a missing score, ranks last.
        #[serde(default, skip_serializing_if = "Vec::is_empty")]
        over: Vec<String>,
    },
}

fn default_proportion() -> f64 {
    0.8
}

impl Default for Selection {
    fn default() -> Self {
        Selection::OverselectKoza {
            cutoff: None,
            proportion: 0.8,
        }
    }
}

/// How raw fitness (higher is better) maps to non-negative proportionate weights.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Adjust {
    /// `a = f - min f`.
    #[default]
    ShiftMin,
    /// `a = 1 / (1 + max(0, -f))`: Koza's adjusted fitness when `f` is minus an error.
    InverseError,
}

/// The sort key of a fitness: NaN ranks below everything.
#[inline]
pub fn rank_key(f: f64) -> f64 {
    if f.is_nan() {
        f64::NEG_INFINITY
    } else {
        f
    }
}

/// The objective name [`Selection::Lexicase`]'s `over` uses for the fitness itself.
pub const FITNESS_OBJECTIVE: &str = "fitness";

/// An objective name of [`Selection::Lexicase`]'s `over`: the score (or
/// [`FITNESS_OBJECTIVE`]) it reads and whether lower is better (a leading `-`).
pub fn objective_name(name: &str) -> (&str, bool) {
    match name.strip_prefix('-') {
        Some(base) => (base, true),
        None => (name, false),
    }
}

/// Each evaluation's values of the objectives `over` ([`Selection::Lexicase`]), in order, as
/// higher-is-better values: [`FITNESS_OBJECTIVE`] is the fitness, any other name that score,
/// negated for a `-name`. A NaN fitness (a diverged or failed evaluation) makes every objective
/// NaN, and a missing score is NaN, so such an evaluation ranks last on every objective, as it
/// does on the fitness.
pub fn objective_cases(over: &[String], evaluations: &[crate::Evaluation]) -> Vec<Vec<f64>> {
    evaluations
        .iter()
        .map(|e| {
            over.iter()
                .map(|name| {
                    let (base, lower) = objective_name(name);
                    let v = if e.fitness.is_nan() {
                        f64::NAN
                    } else if base == FITNESS_OBJECTIVE {
                        e.fitness
                    } else {
                        e.scores.get(base).copied().unwrap_or(f64::NAN)
                    };
                    if lower {
                        -v
                    } else {
                        v
                    }
                })
                .collect()
        })
        .collect()
}

/// Adjusted (non-negative, finite) fitness of every individual.
pub fn adjusted_fitness(adjust: Adjust, fitness: &[f64]) -> Vec<f64> {
    let clean = |a: f64| if a.is_finite() && a > 0.0 { a } else { 0.0 };
    match adjust {
        Adjust::ShiftMin => {
            let min = fitness
                .iter()
                .map(|&f| rank_key(f))
                .filter(|f| f.is_finite())
                .fold(f64::INFINITY, f64::min);
            fitness.iter().map(|&f| clean(rank_key(f) - min)).collect()
        }
        Adjust::InverseError => fitness
            .iter()
            .map(|&f| clean(1.0 / (1.0 + (-rank_key(f)).max(0.0))))
            .collect(),
    }
}

/// Indices sorted best first (ties by index).
pub fn rank_order(fitness: &[f64]) -> Vec<u32> {
    let mut order: Vec<u32> = (0..fitness.len() as u32).collect();
    order.sort_by(|&a, &b| {
        rank_key(fitness[b as usize])
            .total_cmp(&rank_key(fitness[a as usize]))
            .then(a.cmp(&b))
    });
    order
}

/// A selection method prepared for one generation's fitness values; `pick` is O(log N).
#[derive(Clone, Debug)]
pub struct Selector {
    method: Prepared,
}

#[derive(Clone, Debug)]
enum Prepared {
    /// Roulette wheel over `order` with cumulative interval ends `cum`.
    Wheel { order: Vec<u32>, cum: Vec<f64> },
    /// Tournament of `size` using each individual's rank (0 = best).
    Tournament { size: usize, rank: Vec<u32> },
    /// Lexicase over classes of individuals with bit-identical case values (filtering never
    /// separates them): `cases[c][k]` is class k's rank key on case c, `epsilon[c]` case c's
    /// tolerance, `members[k]` the individuals of class k (ascending), `first[c]` the classes
    /// that survive case c when it comes first, i.e. filters the whole population (the same
    /// for every pick, so computed once).
    Lexicase {
        cases: Vec<Vec<f64>>,
        epsilon: Vec<f64>,
        members: Vec<Vec<u32>>,
        first: Vec<Vec<u32>>,
    },
}

/// Median of a non-empty slice (sorted in place).
fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

/// Median absolute deviation of the finite values (0 if there are none).
fn mad(values: &[f64]) -> f64 {
    let mut finite: Vec<f64> = values.iter().copied().filter(|x| x.is_finite()).collect();
    if finite.is_empty() {
        return 0.0;
    }
    let m = median(&mut finite);
    let mut dev: Vec<f64> = finite.iter().map(|x| (x - m).abs()).collect();
    median(&mut dev)
}

impl Selector {
    /// Prepare `selection` for a population with these fitness values.
    ///
    /// # Panics
    /// If `fitness` is empty (there is nothing to select; the engine never asks).
    pub fn new(selection: &Selection, adjust: Adjust, fitness: &[f64]) -> Selector {
        Selector::with_cases(selection, adjust, fitness, &[])
    }

    /// [`Selector::new`] with each individual's per-case fitness (`cases[i]`), which lexicase
    /// selects over; the other methods use `fitness` only. Empty `cases`, or vectors of unequal
    /// length, mean one case: the fitness.
    ///
    /// # Panics
    /// If `fitness` is empty.
    pub fn with_cases(
        selection: &Selection,
        adjust: Adjust,
        fitness: &[f64],
        cases: &[&[f64]],
    ) -> Selector {
        let n = fitness.len();
        assert!(n > 0, "selection from an empty population");
        let method = match *selection {
            Selection::Lexicase { epsilon, .. } => {
                let c = cases.first().map_or(0, |v| v.len());
                let columns: Vec<Vec<f64>> =
                    if c > 0 && cases.len() == n && cases.iter().all(|v| v.len() == c) {
                        (0..c)
                            .map(|k| cases.iter().map(|v| rank_key(v[k])).collect())
                            .collect()
                    } else {
                        vec![fitness.iter().map(|&f| rank_key(f)).collect()]
                    };
                let epsilon: Vec<f64> = columns
                    .iter()
                    .map(|col| epsilon.unwrap_or_else(|| mad(col)))
                    .collect();
                // Classes of equal rows, numbered in order of their first member.
                let mut class_of: HashMap<Vec<u64>, u32> = HashMap::new();
                let mut members: Vec<Vec<u32>> = Vec::new();
                for i in 0..n {
                    let row: Vec<u64> = columns.iter().map(|col| col[i].to_bits()).collect();
                    let next = members.len() as u32;
                    let k = *class_of.entry(row).or_insert(next);
                    if k == next {
                        members.push(Vec::new());
                    }
                    members[k as usize].push(i as u32);
                }
                let cases: Vec<Vec<f64>> = columns
                    .iter()
                    .map(|col| members.iter().map(|m| col[m[0] as usize]).collect())
                    .collect();
                let first = cases
                    .iter()
                    .zip(&epsilon)
                    .map(|(col, &eps)| {
                        let best = col.iter().copied().fold(f64::NEG_INFINITY, f64::max);
                        let threshold = best - eps;
                        (0..col.len() as u32)
                            .filter(|&k| col[k as usize] >= threshold)
                            .collect()
                    })
                    .collect();
                Prepared::Lexicase {
                    cases,
                    epsilon,
                    members,
                    first,
                }
            }
            Selection::Tournament { size } => {
                let order = rank_order(fitness);
                let mut rank = vec![0u32; n];
                for (r, &i) in order.iter().enumerate() {
                    rank[i as usize] = r as u32;
                }
                Prepared::Tournament {
                    size: size.max(1),
                    rank,
                }
            }
            Selection::Proportionate => {
                let order: Vec<u32> = (0..n as u32).collect();
                let adj = adjusted_fitness(adjust, fitness);
                Prepared::Wheel {
                    cum: wheel(&adj, &[(0..n, 1.0)]),
                    order,
                }
            }
            Selection::OverselectKoza { cutoff, proportion }
            | Selection::OverselectLilgp { cutoff, proportion } => {
                let order = rank_order(fitness);
                let adj_raw = adjusted_fitness(adjust, fitness);
                let adj: Vec<f64> = order.iter().map(|&i| adj_raw[i as usize]).collect();
                let cutoff = cutoff.unwrap_or(320.0 / n as f64).clamp(0.0, 1.0);
                let split = if matches!(selection, Selection::OverselectKoza { .. }) {
                    ((cutoff * n as f64).round() as usize).clamp(1, n)
                } else {
                    mass_split(&adj, cutoff)
                };
                let segments = if split == n {
                    vec![(0..n, 1.0)]
                } else {
                    vec![(0..split, proportion), (split..n, 1.0 - proportion)]
                };
                Prepared::Wheel {
                    cum: wheel(&adj, &segments),
                    order,
                }
            }
        };
        Selector { method }
    }

    /// Pick one individual's index.
    pub fn pick(&self, rng: &mut GpRng) -> usize {
        match &self.method {
            Prepared::Wheel { order, cum } => {
                let total = *cum.last().expect("non-empty");
                let u = rng.random::<f64>() * total;
                let k = cum.partition_point(|&c| c <= u).min(cum.len() - 1);
                order[k] as usize
            }
            Prepared::Tournament { size, rank } => {
                let n = rank.len();
                let mut best = rng.random_range(0..n);
                for _ in 1..*size {
                    let c = rng.random_range(0..n);
                    if rank[c] < rank[best] {
                        best = c;
                    }
                }
                best
            }
            Prepared::Lexicase {
                cases,
                epsilon,
                members,
                first,
            } => {
                let mut order: Vec<usize> = (0..cases.len()).collect();
                for i in (1..order.len()).rev() {
                    order.swap(i, rng.random_range(0..=i));
                }
                // The first case filters the whole population: its survivors are prepared.
                // Each later pass filters by one case and takes the survivors' best on the
                // next. One class left stays alone (its members are equal on every case).
                let mut pool = first[order[0]].clone();
                let mut best = f64::NEG_INFINITY;
                if let Some(&c) = order.get(1) {
                    best = pool
                        .iter()
                        .map(|&k| cases[c][k as usize])
                        .fold(f64::NEG_INFINITY, f64::max);
                }
                for (j, &c) in order.iter().enumerate().skip(1) {
                    if pool.len() == 1 {
                        break;
                    }
                    let (col, threshold) = (&cases[c], best - epsilon[c]);
                    best = f64::NEG_INFINITY;
                    match order.get(j + 1) {
                        Some(&next) => {
                            let next = &cases[next];
                            pool.retain(|&k| {
                                let keep = col[k as usize] >= threshold;
                                if keep {
                                    best = best.max(next[k as usize]);
                                }
                                keep
                            });
                        }
                        None => pool.retain(|&k| col[k as usize] >= threshold),
                    }
                }
                // A uniform pick among the individuals left, in population order.
                let mut pick = |all: &[u32]| all[rng.random_range(0..all.len())] as usize;
                if let [k] = pool[..] {
                    pick(&members[k as usize])
                } else {
                    let mut all: Vec<u32> = pool
                        .iter()
                        .flat_map(|&k| members[k as usize].iter().copied())
                        .collect();
                    all.sort_unstable();
                    pick(&all)
                }
            }
        }
    }
}

/// Size of lil-gp's group I: the shortest best-first prefix whose adjusted fitness reaches
/// `cutoff` of the total (at least one individual). With zero total mass, fall back to the
/// count form so the split is still meaningful.
fn mass_split(adj_sorted: &[f64], cutoff: f64) -> usize {
    let n = adj_sorted.len();
    let total: f64 = adj_sorted.iter().sum();
    if total <= 0.0 {
        return ((cutoff * n as f64).round() as usize).clamp(1, n);
    }
    let target = cutoff * total;
    let mut acc = 0.0;
    for (k, &a) in adj_sorted.iter().enumerate() {
        acc += a;
        if acc >= target {
            return k + 1;
        }
    }
    n
}

/// Cumulative interval ends of a wheel over `weights`, where each segment's intervals are
/// scaled to sum to its share (uniform within a segment whose weights are all zero).
fn wheel(weights: &[f64], segments: &[(std::ops::Range<usize>, f64)]) -> Vec<f64> {
    let mut cum = Vec::with_capacity(weights.len());
    let mut acc = 0.0;
    for (range, share) in segments {
        let sum: f64 = weights[range.clone()].iter().sum();
        let len = range.len() as f64;
        for &w in &weights[range.clone()] {
            acc += if sum > 0.0 {
                share * w / sum
            } else {
                share / len
            };
            cum.push(acc);
        }
    }
    cum
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::{stream, Purpose};

    /// Pearson chi-square of observed counts against expected probabilities (cells with
    /// tiny expectation merged into one so the statistic is well behaved).
    fn chi_square(counts: &[usize], probs: &[f64], draws: usize) -> (f64, usize) {
        let mut stat = 0.0;
        let mut cells = 0;
        let (mut oc, mut ec) = (0.0, 0.0);
        for (&c, &p) in counts.iter().zip(probs) {
            let e = p * draws as f64;
            if e < 5.0 {
                oc += c as f64;
                ec += e;
                continue;
            }
            stat += (c as f64 - e).powi(2) / e;
            cells += 1;
        }
        if ec > 0.0 {
            stat += (oc - ec).powi(2) / ec.max(1e-9);
            cells += 1;
        }
        (stat, cells - 1)
    }

    /// Upper bound on chi-square with `df` degrees of freedom that a correct sampler exceeds
    /// with probability well under 1e-4 (Wilson-Hilferty with z = 4).
    fn chi_bound(df: usize) -> f64 {
        let k = df as f64;
        let z = 4.0;
        k * (1.0 - 2.0 / (9.0 * k) + z * (2.0 / (9.0 * k)).sqrt()).powi(3)
    }

    fn frequencies(sel: &Selector, n: usize, draws: usize, seed: u64) -> Vec<usize> {
        let mut rng = stream(seed, 0, 0, Purpose::BREED);
        let mut counts = vec![0; n];
        for _ in 0..draws {
            counts[sel.pick(&mut rng)] += 1;
        }
        counts
    }

    /// Fitness of a shuffled population so index order is not rank order.
    fn shuffled_fitness(n: usize) -> Vec<f64> {
        (0..n).map(|i| ((i * 37) % n) as f64 * 0.5 - 3.0).collect()
    }

    /// A case specialist: individual 4 is worst on case 0 (its fitness) but alone best on
    /// case 1. Greedy tournament selection (size = population) never picks it; lexicase picks
    /// it whenever case 1 comes first, about half the time, and picks only individuals that
    /// are best on some case (0 or 4; 1-3 are dominated).
    #[test]
    fn lexicase_keeps_a_case_specialist_that_greedy_selection_drops() {
        let cases: Vec<Vec<f64>> = vec![
            vec![10.0, 0.0],
            vec![9.0, 0.0],
            vec![8.0, 1.0],
            vec![7.0, 0.5],
            vec![0.0, 10.0],
        ];
        let fitness: Vec<f64> = cases.iter().map(|c| c[0]).collect();
        let refs: Vec<&[f64]> = cases.iter().map(|c| c.as_slice()).collect();
        let greedy = Selector::new(
            &Selection::Tournament { size: 64 },
            Adjust::ShiftMin,
            &fitness,
        );
        assert_eq!(frequencies(&greedy, 5, 2000, 3)[4], 0);
        let lex = Selector::with_cases(
            &Selection::Lexicase {
                epsilon: Some(0.0),
                over: Vec::new(),
            },
            Adjust::ShiftMin,
            &fitness,
            &refs,
        );
        let counts = frequencies(&lex, 5, 2000, 3);
        assert!((800..1200).contains(&counts[4]), "{counts:?}");
        assert_eq!(counts[0] + counts[4], 2000, "{counts:?}");
        // With epsilon 1.5 on every case, 1 ties 0 on case 0 and then wins nothing on case 1
        // (0 and 1 tie there too), so 0 and 1 share the case-0-first picks.
        let wide = Selector::with_cases(
            &Selection::Lexicase {
                epsilon: Some(1.5),
                over: Vec::new(),
            },
            Adjust::ShiftMin,
            &fitness,
            &refs,
        );
        let counts = frequencies(&wide, 5, 2000, 3);
        assert!(counts[1] > 300 && counts[4] > 800, "{counts:?}");
        // The automatic epsilon (median absolute deviation: 1 on case 0, 0.5 on case 1) and the
        // same draws give the same picks (pure function of the random stream).
        let auto = Selection::Lexicase {
            epsilon: None,
            over: Vec::new(),
        };
        let a = Selector::with_cases(&auto, Adjust::ShiftMin, &fitness, &refs);
        assert_eq!(frequencies(&a, 5, 500, 9), frequencies(&a, 5, 500, 9));
        // Without cases, lexicase over the fitness alone is the best (a uniform pick among
        // ties).
        let alone = Selector::new(
            &Selection::Lexicase {
                epsilon: Some(0.0),
                over: Vec::new(),
            },
            Adjust::ShiftMin,
            &fitness,
        );
        assert_eq!(frequencies(&alone, 5, 100, 1)[0], 100);
    }

    /// Lexicase over objectives: a NaN fitness ranks last on every objective and a missing
    /// score on its own; over two objectives only the two corners of the front are picked
    /// (the compromise with the best weighted sum, and the dominated one, never), where the
    /// fitness alone picks the compromise only.
    #[test]
    fn lexicase_over_objectives_picks_the_corners_of_the_front() {
        use crate::Evaluation;
        let ev = |f: f64, a: f64, b: f64| Evaluation::new(f).with_score("a", a).with_score("b", b);
        let evals = vec![
            ev(10.0, 10.0, 0.0),
            ev(10.0, 0.0, 10.0),
            ev(12.0, 6.0, 6.0),
            ev(2.0, 1.0, 1.0),
            ev(f64::NAN, 99.0, 99.0),
            Evaluation::new(1.0).with_score("a", 0.5),
        ];
        let over = vec![
            "a".to_string(),
            "b".to_string(),
            FITNESS_OBJECTIVE.to_string(),
        ];
        let rows = objective_cases(&over, &evals);
        assert_eq!(rows[0], vec![10.0, 0.0, 10.0]);
        let lower = objective_cases(&["-a".to_string()], &evals);
        assert_eq!(lower[0], vec![-10.0], "`-a`: lower is better");
        assert!(rows[4].iter().all(|x| x.is_nan()), "{:?}", rows[4]);
        assert!(rows[5][1].is_nan() && rows[5][0] == 0.5);
        let fitness: Vec<f64> = evals.iter().map(|e| e.fitness).collect();
        let two = objective_cases(&over[..2], &evals);
        let refs: Vec<&[f64]> = two.iter().map(Vec::as_slice).collect();
        let selection = Selection::Lexicase {
            epsilon: Some(0.0),
            over: over[..2].to_vec(),
        };
        let lex = Selector::with_cases(&selection, Adjust::ShiftMin, &fitness, &refs);
        let counts = frequencies(&lex, 6, 2000, 5);
        assert_eq!(counts[0] + counts[1], 2000, "{counts:?}");
        assert!(counts[0] > 800 && counts[1] > 800, "{counts:?}");
        let alone = Selector::new(&selection, Adjust::ShiftMin, &fitness);
        assert_eq!(frequencies(&alone, 6, 100, 5)[2], 100);
    }

    /// Lexicase as first written (every pick filters the whole population from the first
    /// case on), the reference the prepared first-case survivors must reproduce draw for draw.
    fn lexicase_reference(cases: &[Vec<f64>], epsilon: &[f64], rng: &mut GpRng) -> usize {
        let n = cases[0].len();
        let mut order: Vec<usize> = (0..cases.len()).collect();
        for i in (1..order.len()).rev() {
            order.swap(i, rng.random_range(0..=i));
        }
        let mut pool: Vec<usize> = (0..n).collect();
        for &c in &order {
            let col = &cases[c];
            let best = pool
                .iter()
                .map(|&i| col[i])
                .fold(f64::NEG_INFINITY, f64::max);
            let threshold = best - epsilon[c];
            pool.retain(|&i| col[i] >= threshold);
            if pool.len() == 1 {
                break;
            }
        }
        pool[rng.random_range(0..pool.len())]
    }

    /// The prepared lexicase picks exactly what the reference picks, from the same stream, with
    /// ties, duplicates, NaN and infinite values, fixed and automatic epsilons, one case or many.
    #[test]
    fn lexicase_picks_match_the_reference_draw_for_draw() {
        let mut data = stream(5, 0, 0, Purpose::BREED);
        for (n, c) in [(1, 1), (7, 1), (60, 3), (200, 21)] {
            let rows: Vec<Vec<f64>> = (0..n)
                .map(|_| {
                    (0..c)
                        .map(|_| match data.random_range(0..10) {
                            0 => f64::NAN,
                            1 => f64::NEG_INFINITY,
                            2 => 0.0,
                            // Few distinct values, so ties and equal rows are common.
                            _ => -f64::from(data.random_range(0..6u8)) * 0.25,
                        })
                        .collect()
                })
                .collect();
            // Every third row a copy of an earlier one (classes of several members).
            let rows: Vec<Vec<f64>> = (0..n)
                .map(|i| rows[if i % 3 == 2 { i / 2 } else { i }].clone())
                .collect();
            let refs: Vec<&[f64]> = rows.iter().map(|r| r.as_slice()).collect();
            let fitness: Vec<f64> = rows.iter().map(|r| r[0]).collect();
            for eps in [None, Some(0.0), Some(0.3)] {
                let sel = Selector::with_cases(
                    &Selection::Lexicase {
                        epsilon: eps,
                        over: Vec::new(),
                    },
                    Adjust::ShiftMin,
                    &fitness,
                    &refs,
                );
                let Prepared::Lexicase { epsilon, .. } = &sel.method else {
                    panic!("not lexicase");
                };
                let cases: Vec<Vec<f64>> = (0..c)
                    .map(|k| rows.iter().map(|r| rank_key(r[k])).collect())
                    .collect();
                let (mut a, mut b) = (
                    stream(9, 1, 2, Purpose::BREED),
                    stream(9, 1, 2, Purpose::BREED),
                );
                for _ in 0..300 {
                    assert_eq!(
                        sel.pick(&mut a),
                        lexicase_reference(&cases, epsilon, &mut b)
                    );
                }
            }
        }
    }

    #[test]
    fn koza_overselection_gives_top_group_eighty_percent() {
        let n = 1000;
        let fit = shuffled_fitness(n);
        let sel = Selector::new(&Selection::default(), Adjust::ShiftMin, &fit);
        let draws = 200_000;
        let counts = frequencies(&sel, n, draws, 11);
        let order = rank_order(&fit);
        let top: usize = order[..320].iter().map(|&i| counts[i as usize]).sum();
        // Binomial(draws, 0.8): sd = sqrt(draws * 0.16) ~ 179; allow 4 sd.
        let p = top as f64 / draws as f64;
        assert!((top as f64 - 0.8 * draws as f64).abs() < 4.0 * 179.0, "{p}");
        // Within group I the picks are proportionate to adjusted fitness.
        let adj = adjusted_fitness(Adjust::ShiftMin, &fit);
        let s1: f64 = order[..320].iter().map(|&i| adj[i as usize]).sum();
        let s2: f64 = order[320..].iter().map(|&i| adj[i as usize]).sum();
        let probs: Vec<f64> = (0..n)
            .map(|i| {
                let r = order.iter().position(|&j| j as usize == i).unwrap();
                if r < 320 {
                    0.8 * adj[i] / s1
                } else {
                    0.2 * adj[i] / s2
                }
            })
            .collect();
        let (stat, df) = chi_square(&counts, &probs, draws);
        assert!(stat < chi_bound(df), "chi2 {stat} df {df}");
    }

    #[test]
    fn lilgp_overselection_splits_by_fitness_mass() {
        // Ten individuals with adjusted fitness 9..0 (ShiftMin of 9..0): total 45; the top
        // 32 % of the mass is 14.4, reached by 9 + 8 = 17 -> group I = the best two.
        let fit: Vec<f64> = (0..10).map(|i| 9.0 - i as f64).collect();
        let sel = Selector::new(
            &Selection::OverselectLilgp {
                cutoff: Some(0.32),
                proportion: 0.8,
            },
            Adjust::ShiftMin,
            &fit,
        );
        let draws = 100_000;
        let counts = frequencies(&sel, 10, draws, 12);
        let mut probs = vec![0.0; 10];
        probs[0] = 0.8 * 9.0 / 17.0;
        probs[1] = 0.8 * 8.0 / 17.0;
        for (i, p) in probs.iter_mut().enumerate().skip(2) {
            *p = 0.2 * (9 - i) as f64 / 28.0;
        }
        let (stat, df) = chi_square(&counts, &probs, draws);
        assert!(
            stat < chi_bound(df),
            "chi2 {stat} df {df} counts {counts:?}"
        );
        assert_eq!(counts[9], 0, "zero adjusted fitness is never picked");
        // The Koza form with the same cutoff takes 3 by count instead.
        let koza = Selector::new(
            &Selection::OverselectKoza {
                cutoff: Some(0.32),
                proportion: 0.8,
            },
            Adjust::ShiftMin,
            &fit,
        );
        let counts = frequencies(&koza, 10, draws, 13);
        let top3: usize = counts[..3].iter().sum();
        assert!((top3 as f64 / draws as f64 - 0.8).abs() < 0.01);
    }

    #[test]
    fn tournament_matches_rank_probabilities() {
        let n = 50;
        let fit = shuffled_fitness(n);
        let k = 3;
        let sel = Selector::new(&Selection::Tournament { size: k }, Adjust::ShiftMin, &fit);
        let draws = 100_000;
        let counts = frequencies(&sel, n, draws, 14);
        let order = rank_order(&fit);
        let mut probs = vec![0.0; n];
        for (r, &i) in order.iter().enumerate() {
            // P(best of k draws has rank r) = ((N - r)^k - (N - r - 1)^k) / N^k.
            let a = (n - r) as f64;
            probs[i as usize] =
                (a.powi(k as i32) - (a - 1.0).powi(k as i32)) / (n as f64).powi(k as i32);
        }
        let (stat, df) = chi_square(&counts, &probs, draws);
        assert!(stat < chi_bound(df), "chi2 {stat} df {df}");
    }

    #[test]
    fn proportionate_matches_adjusted_fitness() {
        let fit = vec![-5.0, 1.0, 3.0, f64::NAN, -2.0, 10.0];
        let sel = Selector::new(&Selection::Proportionate, Adjust::InverseError, &fit);
        let adj = adjusted_fitness(Adjust::InverseError, &fit);
        assert_eq!(adj[3], 0.0);
        assert_eq!(adj[0], 1.0 / 6.0);
        assert_eq!(adj[1], 1.0);
        let total: f64 = adj.iter().sum();
        let probs: Vec<f64> = adj.iter().map(|a| a / total).collect();
        let draws = 60_000;
        let counts = frequencies(&sel, fit.len(), draws, 15);
        let (stat, df) = chi_square(&counts, &probs, draws);
        assert!(stat < chi_bound(df), "chi2 {stat} df {df}");
    }

    #[test]
    fn all_equal_fitness_selects_uniformly() {
        let fit = vec![4.0; 8];
        let sel = Selector::new(&Selection::Proportionate, Adjust::ShiftMin, &fit);
        let counts = frequencies(&sel, 8, 40_000, 16);
        let (stat, df) = chi_square(&counts, &[0.125; 8], 40_000);
        assert!(stat < chi_bound(df));
    }

    #[test]
    fn nan_ranks_last() {
        let order = rank_order(&[1.0, f64::NAN, 3.0, 1.0]);
        assert_eq!(order, vec![2, 0, 3, 1]);
    }
}
