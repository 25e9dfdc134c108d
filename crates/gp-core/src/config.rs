//! Run configuration: every GP parameter, with the paper's Table 2 as defaults.
//!
//! `GpConfig` is read from TOML by the CLI (unknown keys are an error, missing keys take the
//! defaults below) and stored in every checkpoint, so a resumed run uses exactly the settings
//! it started with. [`GpConfig::validate`] reports the first problem with the field's name.

use crate::adaptive::AdaptiveTerminals;
use crate::init::RampSpec;
use crate::islands::Islands;
use crate::memetic::MemeticConfig;
use crate::niches::Niches;
use crate::ops::{Limits, MutationSpec};
use crate::select::{Adjust, Selection};
use serde::{Deserialize, Serialize};

/// All parameters of a GP run.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct GpConfig {
    /// Number of groups in the population. Default 1000 (Table 2).
    pub population_size: usize,
    /// Number of generations bred after the initial one (generation 0); the run stops when the
    /// generation counter reaches this. Default 1000 (Table 2).
    pub generations: u64,
    /// Largest tree depth (a single node has depth 0). Default 15 (Table 2).
    pub max_depth: usize,
    /// Largest tree size in nodes, if limited. Default none.
    pub max_nodes: Option<usize>,
    /// Smallest depth of the ramped half-and-half initialisation. Default 2.
    pub init_depth_min: usize,
    /// Largest depth of the ramped half-and-half initialisation. Default 6.
    pub init_depth_max: usize,
    /// Probability that "grow" places a function (rather than a terminal) at a node above its
    /// depth limit. Default 0.5 (see [`crate::init`] for why not lil-gp's uniform choice).
    pub grow_function_prob: f64,
    /// Attempts at a unique initial tree before a duplicate is accepted. Default 100 (lil-gp).
    pub init_unique_attempts: usize,
    /// Probability of crossover for a breeding operation. Default 0.8 (Table 2).
    pub crossover_prob: f64,
    /// Probability of reproduction (copy). Default 0.1 (Table 2).
    pub reproduction_prob: f64,
    /// Probability of subtree mutation. Default 0.1 (Table 2).
    pub mutation_prob: f64,
    /// Probability that a crossover or mutation point is an internal node. Default 0.9 (lil-gp).
    pub internal_point_prob: f64,
    /// Smallest depth of a subtree grown by mutation. Default 0.
    pub mutation_depth_min: usize,
    /// Largest depth of a subtree grown by mutation. Default 4 (lil-gp).
    pub mutation_depth_max: usize,
    /// Parent selection. Default greedy over-selection, Koza's form (Table 2).
    pub selection: Selection,
    /// Mapping of fitness to proportionate weights. Default `shift_min`.
    pub adjust: Adjust,
    /// Number of best groups copied unchanged into the next generation. Default 0.
    pub elitism: usize,
    /// Stop when the best fitness so far reaches this value. Default none.
    pub fitness_target: Option<f64>,
    /// Stop when the evaluations so far (every fitness case and every memetic candidate
    /// counted, the `walks_total` of evobiped) reach this budget. Checked between generations,
    /// so the last generation may take the total past it. Default none.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub max_evaluations: Option<u64>,
    /// Stop when any group of a generation reports success (the paper: 8 walking steps).
    /// Default true.
    pub stop_on_success: bool,
    /// Reuse the evaluation of a group copied unchanged (reproduction, elitism) instead of
    /// evaluating it again. Only valid for deterministic evaluations; never across a change of
    /// the evaluation horizon ([`crate::Engine::set_horizon`]). Default true.
    pub reuse_copied_evaluations: bool,
    /// Memetic constant tuning after each generation's evaluation ([`crate::memetic`]); off
    /// (`None`) by default, as in the paper.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub memetic: Option<MemeticConfig>,
    /// Adaptive terminal selection after each generation ([`crate::adaptive`]); off (`None`)
    /// by default, as in the paper (every terminal weighted as configured, for good).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub adaptive_terminals: Option<AdaptiveTerminals>,
    /// With several fitness cases ([`crate::Engine::set_cases`]): which case's evaluation is
    /// the group's (its fitness for every selection method but lexicase, the best group, the
    /// statistics and the stop rule). Default `first` (case 0's).
    #[serde(skip_serializing_if = "CaseFitness::is_first")]
    pub case_fitness: CaseFitness,
    /// With several fitness cases and `case_fitness = "min"`: only the `case_top` best groups
    /// of each generation (by their evaluation so far) walk the cases after the first, until the
    /// `case_top` best are all checked on every case ([`crate::Engine`]'s check of the best):
    /// robustness is asked of the candidates for best and for elite, at a few walks per
    /// generation, instead of every case of every group. The check runs before memetic tuning
    /// (the tuned best is a checked group) and again after it. A memetic tuning candidate walks the
    /// cases its group was walked on (every case for a checked group, case 0 for another), so
    /// it is compared with its group on equal terms. `None` (default) = every group walks every
    /// case.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub case_top: Option<usize>,
    /// The island model ([`crate::islands`]): sub-populations that select and keep elites
    /// apart (`elitism` is then per island) and pass a few groups along a ring. `None`
    /// (default) = one population.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub islands: Option<Islands>,
    /// Restarts ([`Restart`]): an attempt that has not reached a horizon within a number of
    /// walks starts again from a new random population. `None` (default) = never.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub restart: Option<Restart>,
    /// Niches ([`crate::niches`]): the best group of each cell of a grid over two scores is
    /// kept and bred from, a MAP-Elites grid inside the population. `None` (default) = off.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub niches: Option<Niches>,
}

/// The restart rule (`gp.restart = { walks, horizon, score }`, [`crate::Engine::restarts`]):
/// when an attempt (the run from its start, or from its last restart) has spent `walks` walks
/// and the horizon its next generation would walk at is still below `horizon`, or the best
/// `score.name` of its generations' best groups is still below `score.min`, the next generation
/// is a new random population instead, walked at the first generation's horizon. The run's
/// best so far, the adaptive terminal weights and the walk count carry on; the budget
/// (`max_evaluations`) counts every attempt. At least one of `horizon` and `score` is given.
///
/// Why: in this project's from-scratch planar runs (36 runs, 7 configurations) every run that
/// found a 20 s walker had grown the horizon to 8 s within 42 300 walks, and none of the 14 that
/// had not done so by 45 000 walks found one later; an attempt stuck below the second
/// horizon is better spent on a new start (the restart strategies of CMA-ES, Auger and
/// Hansen, CEC 2005, apply the same reasoning to stagnation). In 3D no best reaches the first
/// horizon, so the bar there is a score (the best group's forward steps).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Restart {
    /// Walks an attempt may spend before it must have reached `horizon` and `score` (at least
    /// 1).
    pub walks: u64,
    /// The horizon (the evaluation horizon, [`crate::Engine::set_horizon`]) an attempt must
    /// have reached, finite and positive; `None`: no horizon bar.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub horizon: Option<f64>,
    /// The score an attempt's best groups must have reached; `None`: no score bar.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub score: Option<RestartScore>,
}

/// A restart's score bar ([`Restart::score`]): the largest `name` score
/// ([`crate::Evaluation::scores`]) of the best groups of an attempt's generations must reach
/// `min`. A generation whose best lacks the score counts as below.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RestartScore {
    /// The score's name, e.g. `forward_steps`.
    pub name: String,
    /// The bar, finite.
    pub min: f64,
}

/// How a group's evaluation is made from its fitness cases' ([`GpConfig::case_fitness`]).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CaseFitness {
    /// Case 0's evaluation (the other cases only feed lexicase selection).
    #[default]
    First,
    /// The evaluation of the case with the lowest fitness (NaN lowest; the first of equals):
    /// a group is as good as its worst case, and its scores (fell, steps...) are that case's,
    /// so a walker must walk on every case to rank.
    Min,
}

impl CaseFitness {
    fn is_first(&self) -> bool {
        *self == CaseFitness::First
    }
}

impl Default for GpConfig {
    fn default() -> Self {
        GpConfig {
            population_size: 1000,
            generations: 1000,
            max_depth: 15,
            max_nodes: None,
            init_depth_min: 2,
            init_depth_max: 6,
            grow_function_prob: 0.5,
            init_unique_attempts: 100,
            crossover_prob: 0.8,
            reproduction_prob: 0.1,
            mutation_prob: 0.1,
            internal_point_prob: 0.9,
            mutation_depth_min: 0,
            mutation_depth_max: 4,
            selection: Selection::default(),
            adjust: Adjust::default(),
            elitism: 0,
            fitness_target: None,
            max_evaluations: None,
            case_fitness: CaseFitness::First,
            case_top: None,
            islands: None,
            restart: None,
            niches: None,
            stop_on_success: true,
            reuse_copied_evaluations: true,
            memetic: None,
            adaptive_terminals: None,
        }
    }
}

/// A configuration value that cannot be used.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("invalid GP configuration: `{field}` {problem}")]
pub struct ConfigError {
    /// The offending field (dotted for nested ones, e.g. `selection.size`).
    pub field: &'static str,
    /// What is wrong with it.
    pub problem: String,
}

fn err(field: &'static str, problem: impl Into<String>) -> Result<(), ConfigError> {
    Err(ConfigError {
        field,
        problem: problem.into(),
    })
}

fn check_prob(field: &'static str, p: f64) -> Result<(), ConfigError> {
    if !(0.0..=1.0).contains(&p) {
        return err(field, format!("must be a probability in [0, 1], got {p}"));
    }
    Ok(())
}

impl GpConfig {
    /// Check every parameter; the error names the first bad field.
    pub fn validate(&self) -> Result<(), ConfigError> {
        if let Some(m) = &self.memetic {
            if let Err((field, problem)) = m.validate() {
                return err(field, problem);
            }
        }
        if let Some(a) = &self.adaptive_terminals {
            if let Err((field, problem)) = a.validate() {
                return err(field, problem);
            }
        }
        if self.population_size < 2 {
            return err(
                "population_size",
                format!("must be >= 2, got {}", self.population_size),
            );
        }
        if self.population_size > u32::MAX as usize {
            return err("population_size", "must fit in 32 bits");
        }
        if self.max_depth < 1 {
            return err("max_depth", "must be >= 1");
        }
        if self.max_nodes.is_some_and(|m| m < 1) {
            return err("max_nodes", "must be >= 1 when set");
        }
        if self.init_depth_min > self.init_depth_max {
            return err(
                "init_depth_min",
                format!(
                    "({}) must not exceed init_depth_max ({})",
                    self.init_depth_min, self.init_depth_max
                ),
            );
        }
        if self.init_depth_max > self.max_depth {
            return err(
                "init_depth_max",
                format!(
                    "({}) must not exceed max_depth ({})",
                    self.init_depth_max, self.max_depth
                ),
            );
        }
        if self.mutation_depth_min > self.mutation_depth_max {
            return err("mutation_depth_min", "must not exceed mutation_depth_max");
        }
        check_prob("grow_function_prob", self.grow_function_prob)?;
        check_prob("crossover_prob", self.crossover_prob)?;
        check_prob("reproduction_prob", self.reproduction_prob)?;
        check_prob("mutation_prob", self.mutation_prob)?;
        check_prob("internal_point_prob", self.internal_point_prob)?;
        let sum = self.crossover_prob + self.reproduction_prob + self.mutation_prob;
        if (sum - 1.0).abs() > 1e-9 {
            return err(
                "crossover_prob",
                format!("+ reproduction_prob + mutation_prob must be 1 (within 1e-9), got {sum}"),
            );
        }
        if self.init_unique_attempts < 1 {
            return err("init_unique_attempts", "must be >= 1");
        }
        if self.elitism >= self.population_size {
            return err("elitism", "must be smaller than population_size");
        }
        if let Some(is) = &self.islands {
            if let Err((field, problem)) = is.validate(self.population_size, self.elitism) {
                return err(field, problem);
            }
        }
        if let Some(nc) = &self.niches {
            if let Err((field, problem)) = nc.validate(self.population_size, self.elitism) {
                return err(field, problem);
            }
            if self.islands.is_some() {
                return err("niches", "cannot be combined with islands");
            }
        }
        if let Some(r) = &self.restart {
            if r.walks < 1 {
                return err("restart.walks", "must be >= 1");
            }
            if let Some(h) = r.horizon {
                if !(h.is_finite() && h > 0.0) {
                    return err(
                        "restart.horizon",
                        format!("must be a positive number, got {h}"),
                    );
                }
            }
            match &r.score {
                Some(sc) if sc.name.is_empty() => {
                    return err("restart.score.name", "must name a score");
                }
                Some(sc) if !sc.min.is_finite() => {
                    return err(
                        "restart.score.min",
                        format!("must be a finite number, got {}", sc.min),
                    );
                }
                None if r.horizon.is_none() => {
                    return err(
                        "restart",
                        "needs `horizon` or `score` (the bar an attempt must reach)",
                    );
                }
                _ => {}
            }
        }
        if self.max_evaluations == Some(0) {
            return err("max_evaluations", "must be >= 1 when set");
        }
        if self.fitness_target.is_some_and(|t| !t.is_finite()) {
            return err("fitness_target", "must be a finite number when set");
        }
        if let Some(k) = self.case_top {
            if k < 1 {
                return err("case_top", "must be >= 1 when set");
            }
            if self.case_fitness != CaseFitness::Min {
                return err(
                    "case_top",
                    "needs case_fitness = \"min\" (with `first` the other cases only feed lexicase)",
                );
            }
            let elites = self.elitism * self.islands.as_ref().map_or(1, |is| is.count);
            if k < elites {
                return err(
                    "case_top",
                    format!(
                        "must be >= the number of elites ({elites}: elitism, times the islands \
                         with islands), so that every elite is checked on every case"
                    ),
                );
            }
            if matches!(&self.selection, Selection::Lexicase { over, .. } if over.is_empty()) {
                return err(
                    "case_top",
                    "lexicase over the fitness cases needs every group on every case",
                );
            }
        }
        match self.selection {
            Selection::Tournament { size } => {
                if size < 1 {
                    return err("selection.size", "tournament size must be >= 1");
                }
            }
            Selection::OverselectKoza { cutoff, proportion }
            | Selection::OverselectLilgp { cutoff, proportion } => {
                if let Some(c) = cutoff {
                    if !(c > 0.0 && c <= 1.0) {
                        return err("selection.cutoff", format!("must be in (0, 1], got {c}"));
                    }
                }
                check_prob("selection.proportion", proportion)?;
            }
            Selection::Proportionate => {}
            Selection::Lexicase { epsilon, ref over } => {
                if epsilon.is_some_and(|e| !(e.is_finite() && e >= 0.0)) {
                    return err("selection.epsilon", "must be a finite number >= 0 when set");
                }
                for (i, name) in over.iter().enumerate() {
                    if name.is_empty() {
                        return err("selection.over", "an objective name is empty");
                    }
                    if over[..i].contains(name) {
                        return err(
                            "selection.over",
                            format!("objective `{name}` is named twice"),
                        );
                    }
                }
            }
        }
        Ok(())
    }

    /// The tree size limits.
    pub fn limits(&self) -> Limits {
        Limits {
            max_depth: self.max_depth,
            max_nodes: self.max_nodes,
        }
    }

    /// The initialisation ramp.
    pub fn ramp(&self) -> RampSpec {
        RampSpec {
            min_depth: self.init_depth_min,
            max_depth: self.init_depth_max,
            unique_attempts: self.init_unique_attempts,
        }
    }

    /// The mutation settings.
    pub fn mutation(&self) -> MutationSpec {
        MutationSpec {
            min_depth: self.mutation_depth_min,
            max_depth: self.mutation_depth_max,
            internal_prob: self.internal_point_prob,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_table_2_and_valid() {
        let c = GpConfig::default();
        c.validate().unwrap();
        assert_eq!(c.population_size, 1000);
        assert_eq!(c.generations, 1000);
        assert_eq!(c.max_depth, 15);
        assert_eq!(
            (c.crossover_prob, c.reproduction_prob, c.mutation_prob),
            (0.8, 0.1, 0.1)
        );
        assert_eq!(c.elitism, 0);
        assert!(matches!(
            c.selection,
            Selection::OverselectKoza { cutoff: None, .. }
        ));
    }

    fn check(edit: impl FnOnce(&mut GpConfig), field: &str) {
        let mut c = GpConfig::default();
        edit(&mut c);
        let e = c.validate().expect_err("should be rejected");
        assert_eq!(e.field, field, "{e}");
    }

    #[test]
    fn bad_values_are_named() {
        check(|c| c.mutation_prob = -0.1, "mutation_prob");
        check(|c| c.crossover_prob = 0.7, "crossover_prob");
        check(|c| c.max_depth = 0, "max_depth");
        check(|c| c.init_depth_min = 7, "init_depth_min");
        check(|c| c.init_depth_max = 16, "init_depth_max");
        check(|c| c.population_size = 1, "population_size");
        check(|c| c.elitism = 1000, "elitism");
        check(
            |c| c.selection = Selection::Tournament { size: 0 },
            "selection.size",
        );
        check(
            |c| {
                c.selection = Selection::OverselectLilgp {
                    cutoff: Some(1.5),
                    proportion: 0.8,
                }
            },
            "selection.cutoff",
        );
        let ok = GpConfig {
            crossover_prob: 0.8 + 1e-12,
            ..GpConfig::default()
        };
        ok.validate().unwrap();
    }

    #[test]
    fn json_round_trip_and_unknown_keys_rejected() {
        let c = GpConfig {
            selection: Selection::Tournament { size: 7 },
            adjust: Adjust::InverseError,
            ..GpConfig::default()
        };
        let s = serde_json::to_string(&c).unwrap();
        let back: GpConfig = serde_json::from_str(&s).unwrap();
        assert_eq!(back, c);
        let partial: GpConfig = serde_json::from_str(r#"{"population_size": 50}"#).unwrap();
        assert_eq!(partial.population_size, 50);
        assert_eq!(partial.max_depth, 15);
        assert!(serde_json::from_str::<GpConfig>(r#"{"populaton_size": 50}"#).is_err());
        let sel: GpConfig =
            serde_json::from_str(r#"{"selection": {"method": "overselect_lilgp"}}"#).unwrap();
        assert_eq!(
            sel.selection,
            Selection::OverselectLilgp {
                cutoff: None,
                proportion: 0.8
            }
        );
    }
}
