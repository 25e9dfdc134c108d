//! The generational engine: initialise, then breed and evaluate one generation per step.
//!
//! ```text
//! init:  ramped half-and-half per position -> evaluate all -> statistics
//! step:  select + operators on groups (breed) -> evaluate new groups -> statistics
//! ```
//!
//! The engine is a step-able object: [`Engine::init`], [`Engine::step`], [`Engine::state`],
//! [`Engine::termination`], so the caller can checkpoint between generations
//! ([`Engine::checkpoint`], [`Engine::from_checkpoint`]) and show progress. Problems plug in
//! through [`Evaluator`], which scores a batch of groups: [`RayonEvaluator`] runs a `Sync`
//! per-group function on a local thread pool; a distributed evaluator implements the same trait
//! elsewhere.
//!
//! **Groups and operators.** The chosen operator is applied to every position of the selected
//! group(s): crossover of two groups is K position-wise crossovers (tree k with tree k of the
//! same partner, each with its own random points), mutation mutates every tree, reproduction
//! copies the group. Frozen positions (fixed trees, see [`Engine::freeze`]) are copied through
//! every operator untouched.
//!
//! **Randomness.** Initial tree `k` of group `i` uses `stream(seed, 0, i, INIT.at(k))`;
//! breeding operation `j` of generation `g` uses `stream(seed, g, j, BREED)` for its operator
//! choice, parent selection and all its points. Breeding runs in operation order, evaluation
//! results are placed by index, so a run is a pure function of (config, primitive sets, frozen
//! trees, seed) whatever the thread count.

use crate::checkpoint::Checkpoint;
use crate::config::{CaseFitness, ConfigError, GpConfig};
use crate::group::Group;
use crate::init::{check_primitive_set, PrimitiveSetError, TreeBuilder, UniqueTrees};
use crate::memetic::{self, TuningReport};
use crate::ops::{crossover, mutate};
use crate::primitives::{Func, PrimitiveSet};
use crate::rng::{stream, GpRng, Purpose};
use crate::select::{objective_cases, rank_key, rank_order, Selection, Selector};
use crate::stats::GenerationStats;
use crate::tree::Tree;
use rand::Rng;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::sync::Arc;

/// The result of evaluating one group.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Evaluation {
    /// Fitness, higher is better; any value (NaN ranks last).
    pub fitness: f64,
    /// Problem-defined success (e.g. the walker completed 8 steps); may stop the run.
    pub success: bool,
    /// Named extra scores (e.g. `steps`, `distance`) reported in the statistics.
    pub scores: BTreeMap<String, f64>,
    /// With several fitness cases ([`Engine::set_cases`]): the fitness on each case, case 0
    /// first (`fitness`, `success` and `scores` are case 0's); lexicase selection picks parents
    /// over them. Empty with one case.
    pub cases: Vec<f64>,
}

impl Evaluation {
    /// An evaluation with this fitness, no success and no extra scores.
    pub fn new(fitness: f64) -> Evaluation {
        Evaluation {
            fitness,
            success: false,
            scores: BTreeMap::new(),
            cases: Vec::new(),
        }
    }

    /// Set the success flag.
    pub fn with_success(mut self, success: bool) -> Evaluation {
        self.success = success;
        self
    }

    /// Add a named score.
    pub fn with_score(mut self, name: &str, value: f64) -> Evaluation {
        self.scores.insert(name.to_string(), value);
        self
    }
}

/// A batch of groups to evaluate, with what a stateless worker needs to reproduce the request.
#[derive(Clone, Copy, Debug)]
pub struct Batch<'a> {
    /// The run seed (for problems that draw from [`crate::rng::stream`] with `Purpose::EVAL`).
    pub seed: u64,
    /// The generation being evaluated.
    pub generation: u64,
    /// Population index of each group.
    pub indices: &'a [usize],
    /// The groups.
    pub groups: &'a [&'a Group],
    /// The evaluation horizon the problem should use for this batch (for the walker: the walk's
    /// time limit, s), set by the driver between generations ([`Engine::set_horizon`]); `None`
    /// = the problem's own.
    pub horizon: Option<f64>,
    /// The fitness case of each job (`groups[i]` is walked on case `cases[i]`), when the run
    /// has several ([`Engine::set_cases`]); empty = case 0 for every job.
    pub cases: &'a [u32],
}

impl Batch<'_> {
    /// The fitness case of job `i` (0 when the batch has no cases).
    pub fn case(&self, i: usize) -> u32 {
        self.cases.get(i).copied().unwrap_or(0)
    }
}

/// The evaluator of a run with `cases` fitness cases: each group of a batch becomes `cases`
/// jobs of one batch (group-major, [`Batch::cases`] saying which case), so every case walk is
/// an ordinary job of the inner evaluator (a thread pool's, an MPI worker's); the group's
/// evaluation is the one `fitness` picks ([`CaseFitness`]) with [`Evaluation::cases`] filled.
/// With [`GpConfig::case_top`] some groups walk case 0 only ([`CaseWalks`]); `walks` counts
/// every job the inner evaluator ran.
struct CaseEvaluator<'e> {
    inner: &'e mut dyn Evaluator,
    cases: usize,
    fitness: CaseFitness,
    which: CaseWalks<'e>,
    walks: usize,
}

/// Which groups of a batch a [`CaseEvaluator`] walks on every case; the others walk case 0
/// only and their evaluations have no [`Evaluation::cases`].
#[derive(Clone, Copy)]
enum CaseWalks<'a> {
    /// Every group.
    All,
    /// None ([`GpConfig::case_top`]: the best are checked afterwards, [`Engine::check_top`]).
    FirstOnly,
    /// The groups whose population index is flagged: memetic candidates of a group checked on
    /// every case walk every case, so a candidate is compared with its group on equal terms.
    Checked(&'a [bool]),
}

/// The case of `chunk` whose evaluation is the group's ([`CaseFitness`]).
fn pick_case(chunk: &[Evaluation], how: CaseFitness) -> usize {
    match how {
        CaseFitness::First => 0,
        CaseFitness::Min => {
            let mut worst = 0;
            for (i, e) in chunk.iter().enumerate().skip(1) {
                let w = chunk[worst].fitness;
                // NaN ranks below every number; the first of equals stays.
                if !w.is_nan() && (e.fitness.is_nan() || e.fitness < w) {
                    worst = i;
                }
            }
            worst
        }
    }
}

/// The group's evaluation from its case evaluations `chunk` (case 0 first): the case `how`
/// picks, with every case's fitness in [`Evaluation::cases`].
fn from_cases(chunk: &[Evaluation], how: CaseFitness) -> Evaluation {
    let mut e = chunk[pick_case(chunk, how)].clone();
    e.cases = chunk.iter().map(|x| x.fitness).collect();
    e
}

impl Evaluator for CaseEvaluator<'_> {
    fn evaluate(&mut self, batch: &Batch<'_>) -> Result<Vec<Evaluation>, EvalError> {
        let c = self.cases;
        let n = batch.groups.len();
        let which = self.which;
        let counts: Vec<usize> = (0..n)
            .map(|j| match which {
                CaseWalks::All => c,
                CaseWalks::FirstOnly => 1,
                CaseWalks::Checked(flags) => {
                    if flags.get(batch.indices[j]).copied().unwrap_or(false) {
                        c
                    } else {
                        1
                    }
                }
            })
            .collect();
        let jobs: usize = counts.iter().sum();
        if jobs == n {
            // Case 0 only: the inner evaluator as it is (no `Evaluation::cases`).
            self.walks += n;
            return self.inner.evaluate(batch);
        }
        let jobs_of = CaseJobs::new(
            batch
                .groups
                .iter()
                .zip(batch.indices)
                .zip(&counts)
                .map(|((g, &i), &k)| (*g, i, 0..k)),
        );
        let expanded = Batch {
            groups: &jobs_of.groups,
            indices: &jobs_of.indices,
            cases: &jobs_of.cases,
            ..*batch
        };
        let out = self.inner.evaluate(&expanded)?;
        if out.len() != jobs {
            return Err(EvalError(format!(
                "evaluator returned {} evaluations for {jobs} case jobs",
                out.len()
            )));
        }
        self.walks += jobs;
        let mut rest = out.as_slice();
        Ok(counts
            .iter()
            .map(|&k| {
                let (chunk, tail) = rest.split_at(k);
                rest = tail;
                if k == 1 {
                    chunk[0].clone()
                } else {
                    from_cases(chunk, self.fitness)
                }
            })
            .collect())
    }
}

/// One job per (group, case): the parallel vectors of a [`Batch`] over fitness cases, group-major,
/// from each group, its population index and the cases it walks.
struct CaseJobs<'a> {
    groups: Vec<&'a Group>,
    indices: Vec<usize>,
    cases: Vec<u32>,
}

impl<'a> CaseJobs<'a> {
    fn new(items: impl IntoIterator<Item = (&'a Group, usize, std::ops::Range<usize>)>) -> Self {
        let mut jobs = CaseJobs {
            groups: Vec::new(),
            indices: Vec::new(),
            cases: Vec::new(),
        };
        for (g, i, range) in items {
            for case in range {
                jobs.groups.push(g);
                jobs.indices.push(i);
                jobs.cases.push(case as u32);
            }
        }
        jobs
    }
}

/// The walks of [`Engine::check_top`].
#[derive(Clone, Copy, Debug, Default)]
struct Checked {
    /// Case walks made.
    walks: usize,
    /// Of them, with a non-finite fitness.
    nonfinite: usize,
}

/// Why a batch could not be evaluated at all (a single group's failure should instead be
/// reported as a poor [`Evaluation`]).
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("evaluation failed: {0}")]
pub struct EvalError(pub String);

/// Scores batches of groups; returns one evaluation per group, in order.
pub trait Evaluator {
    /// Evaluate every group of `batch`.
    fn evaluate(&mut self, batch: &Batch<'_>) -> Result<Vec<Evaluation>, EvalError>;
}

/// Evaluates groups one after another on the calling thread with an `FnMut`.
pub struct SerialEvaluator<F>(pub F);

impl<F: FnMut(&Group) -> Evaluation> Evaluator for SerialEvaluator<F> {
    fn evaluate(&mut self, batch: &Batch<'_>) -> Result<Vec<Evaluation>, EvalError> {
        Ok(batch.groups.iter().map(|g| (self.0)(g)).collect())
    }
}

/// Evaluates groups in parallel on a rayon thread pool (the one parallel evaluation loop:
/// `evobiped`'s local evaluator is this with a panic guard). The function scores job `i` of a
/// batch (`batch.groups[i]`, with the batch's horizon and indices at hand).
pub struct RayonEvaluator<F> {
    f: F,
    pool: Option<Arc<rayon::ThreadPool>>,
}

impl RayonEvaluator<()> {
    /// Score each group with `f` on rayon's global pool.
    pub fn new(
        f: impl Fn(&Group) -> Evaluation + Sync + Send,
    ) -> RayonEvaluator<impl Fn(&Batch<'_>, usize) -> Evaluation + Sync + Send> {
        RayonEvaluator::per_job(move |b: &Batch<'_>, i| f(b.groups[i]), None)
    }

    /// Score each group with `f` on `pool` (e.g. one with a fixed number of threads).
    pub fn with_pool(
        f: impl Fn(&Group) -> Evaluation + Sync + Send,
        pool: Arc<rayon::ThreadPool>,
    ) -> RayonEvaluator<impl Fn(&Batch<'_>, usize) -> Evaluation + Sync + Send> {
        RayonEvaluator::per_job(move |b: &Batch<'_>, i| f(b.groups[i]), Some(pool))
    }
}

impl<F: Fn(&Batch<'_>, usize) -> Evaluation + Sync + Send> RayonEvaluator<F> {
    /// Score job `i` of each batch with `f(batch, i)` on `pool` (rayon's global pool if none).
    pub fn per_job(f: F, pool: Option<Arc<rayon::ThreadPool>>) -> Self {
        RayonEvaluator { f, pool }
    }
}

impl<F: Fn(&Batch<'_>, usize) -> Evaluation + Sync + Send> Evaluator for RayonEvaluator<F> {
    fn evaluate(&mut self, batch: &Batch<'_>) -> Result<Vec<Evaluation>, EvalError> {
        let f = &self.f;
        // Collecting an indexed parallel iterator keeps input order, so results never depend
        // on scheduling.
        let run = || {
            (0..batch.groups.len())
                .into_par_iter()
                .map(|i| f(batch, i))
                .collect()
        };
        Ok(match &self.pool {
            Some(pool) => pool.install(run),
            None => run(),
        })
    }
}

/// Most fitness cases per group ([`Engine::set_cases`]).
pub const MAX_CASES: usize = 1 << 16;

/// The best group seen in any generation so far.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct BestSoFar {
    /// The group.
    pub group: Group,
    /// Its evaluation.
    pub evaluation: Evaluation,
    /// Generation it was found in.
    pub generation: u64,
}

/// Everything that changes during a run; with the config and primitive sets it is all a
/// checkpoint needs (no generator state: every stream is derived afresh).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct EngineState {
    /// Run seed.
    pub seed: u64,
    /// Generation of `population` (0 = initial); meaningless before `init`.
    pub generation: u64,
    /// The current population (empty before `init`).
    pub population: Vec<Group>,
    /// Evaluation of each group of `population`.
    pub evaluations: Vec<Evaluation>,
    /// Statistics of every generation so far.
    pub history: Vec<GenerationStats>,
    /// Best group so far (strictly better fitness replaces it).
    pub best: Option<BestSoFar>,
    /// Fixed tree of each frozen position (`None` = evolved).
    pub frozen: Vec<Option<Tree>>,
    /// Total number of group evaluations performed.
    pub evaluations_done: u64,
    /// Initial trees accepted as duplicates because unique attempts ran out.
    pub init_duplicates: usize,
    /// The evaluation horizon of the next batches ([`Batch::horizon`]), if the driver set one.
    pub horizon: Option<f64>,
    /// Fitness cases each group is evaluated on ([`Engine::set_cases`]); 1 by default.
    pub cases: usize,
}

/// Why a run stopped.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Termination {
    /// A group of the current generation reported success.
    Success,
    /// The best fitness so far reached `fitness_target`.
    FitnessTarget,
    /// The generation counter reached `generations`.
    GenerationLimit,
    /// The evaluations so far reached `max_evaluations` (the walk budget).
    EvaluationLimit,
}

/// Errors of engine construction and stepping.
#[derive(Debug, thiserror::Error)]
pub enum EngineError {
    /// The configuration is invalid.
    #[error(transparent)]
    Config(#[from] ConfigError),
    /// A primitive set is unusable.
    #[error(transparent)]
    Primitives(#[from] PrimitiveSetError),
    /// No primitive sets were given.
    #[error("at least one primitive set (sub-population) is required")]
    NoPositions,
    /// The evaluator failed.
    #[error(transparent)]
    Eval(#[from] EvalError),
    /// The evaluator returned the wrong number of evaluations.
    #[error("evaluator returned {got} evaluations for {expected} groups")]
    WrongCount {
        /// Groups in the batch.
        expected: usize,
        /// Evaluations returned.
        got: usize,
    },
    /// `step` before `init`.
    #[error("the engine has not been initialised")]
    NotInitialised,
    /// `init` or `freeze` after `init`.
    #[error("the engine is already initialised")]
    AlreadyInitialised,
    /// A frozen tree is invalid for its position.
    #[error("frozen tree for position {position}: {problem}")]
    BadFrozen {
        /// The position.
        position: usize,
        /// What is wrong.
        problem: String,
    },
    /// A checkpoint's contents are inconsistent.
    #[error("inconsistent engine state: {0}")]
    Inconsistent(String),
}

/// One member of a new population before evaluation.
#[derive(Clone, Debug)]
pub struct Offspring {
    /// The group.
    pub group: Group,
    /// Index of the parent this group is an exact copy of, if it is one (reproduction,
    /// elitism, or crossover whose every position fell back to the parent).
    pub copy_of: Option<usize>,
}

/// Breed generation `generation` from `parents` with fitness `fitness`: elitism, then
/// operations chosen by `crossover_prob` / `reproduction_prob` / `mutation_prob` until the
/// population is full (the second child of the last crossover is dropped if there is no room).
/// `frozen[k]` positions are copied unchanged. With `islands` ([`crate::islands`]) each island
/// does this in its own slots from its own members, after its elites and any migrants.
///
/// Preconditions (kept by [`Engine`], which is the normal caller): `parents` is non-empty,
/// `fitness` has one entry per parent, and `prims` and `frozen` one entry per position.
///
/// # Panics
/// If those preconditions are broken.
pub fn breed(
    config: &GpConfig,
    prims: &[PrimitiveSet],
    frozen: &[bool],
    parents: &[Group],
    fitness: &[f64],
    seed: u64,
    generation: u64,
) -> Vec<Offspring> {
    breed_with_cases(
        config,
        prims,
        frozen,
        parents,
        fitness,
        &[],
        &[],
        seed,
        generation,
    )
}

/// [`breed`] with each parent's per-case fitness (`cases[i]`, [`Evaluation::cases`]) for
/// lexicase selection (empty `cases` = one case, the fitness), and with niches
/// ([`GpConfig::niches`]) the parents that are niche elites ([`crate::niches::elites`]):
/// copied after the elites and drawn as parents with probability `niches.parents`. Empty
/// `niche_elites` (as always without niches) breeds as without them.
#[allow(clippy::too_many_arguments)]
pub fn breed_with_cases(
    config: &GpConfig,
    prims: &[PrimitiveSet],
    frozen: &[bool],
    parents: &[Group],
    fitness: &[f64],
    cases: &[&[f64]],
    niche_elites: &[usize],
    seed: u64,
    generation: u64,
) -> Vec<Offspring> {
    let n = config.population_size;
    let limits = config.limits();
    let mspec = config.mutation();
    let builders: Vec<TreeBuilder<'_>> = prims
        .iter()
        .map(|p| TreeBuilder::new(p, config.grow_function_prob))
        .collect();
    // One island (the whole population) unless the island model is on ([`crate::islands`]).
    let islands = config
        .islands
        .as_ref()
        .map_or_else(|| std::iter::once(0..n).collect(), |is| is.ranges(n));
    let migrate = config
        .islands
        .as_ref()
        .filter(|is| is.migrates_at(generation))
        .map(|is| is.migrants);
    let mut out = Vec::with_capacity(n);
    let mut op = 0u64;
    for (island, range) in islands.iter().enumerate() {
        let (start, size) = (range.start, range.len());
        let end = out.len() + size;
        let island_cases = if cases.is_empty() {
            cases
        } else {
            &cases[range.clone()]
        };
        let island_fitness = &fitness[range.clone()];
        let selector = Selector::with_cases(
            &config.selection,
            config.adjust,
            island_fitness,
            island_cases,
        );
        let copy = |i: usize| Offspring {
            group: parents[i].clone(),
            copy_of: Some(i),
        };
        let elites: Vec<usize> = rank_order(island_fitness)
            .iter()
            .take(config.elitism.min(size))
            .map(|&i| start + i as usize)
            .collect();
        for &i in &elites {
            out.push(copy(i));
        }
        // Niches (never with islands: one island, the whole population): each cell's best
        // after the elites, unless it is one.
        for &i in niche_elites {
            if !elites.contains(&i) && out.len() < end {
                out.push(copy(i));
            }
        }
        let niche_parents = config
            .niches
            .as_ref()
            .filter(|_| !niche_elites.is_empty())
            .map_or(0.0, |nc| nc.parents);
        if let Some(migrants) = migrate {
            // The ring: island i receives the best of island i - 1.
            let from = &islands[(island + islands.len() - 1) % islands.len()];
            for &i in rank_order(&fitness[from.clone()]).iter().take(migrants) {
                if out.len() < end {
                    out.push(copy(from.start + i as usize));
                }
            }
        }
        let pick = |rng: &mut GpRng| {
            // Without niches no extra draw, so such runs breed as before niches existed.
            if niche_parents > 0.0 && rng.random::<f64>() < niche_parents {
                niche_elites[rng.random_range(0..niche_elites.len())]
            } else {
                start + selector.pick(rng)
            }
        };
        while out.len() < end {
            let rng = &mut stream(seed, generation, op, Purpose::BREED);
            op += 1;
            let u: f64 = rng.random();
            if u < config.crossover_prob {
                let ia = pick(rng);
                let ib = pick(rng);
                let (a, b) = (&parents[ia], &parents[ib]);
                let mut t1 = Vec::with_capacity(a.len());
                let mut t2 = Vec::with_capacity(a.len());
                let (mut all_a, mut all_b) = (true, true);
                for ((ta, tb), &fixed) in a.trees.iter().zip(&b.trees).zip(frozen) {
                    if fixed {
                        t1.push(ta.clone());
                        t2.push(tb.clone());
                        continue;
                    }
                    let (c1, c2, pts) = crossover(rng, ta, tb, config.internal_point_prob, &limits);
                    all_a &= pts.a_copied;
                    all_b &= pts.b_copied;
                    t1.push(c1);
                    t2.push(c2);
                }
                out.push(Offspring {
                    group: Group::new(t1),
                    copy_of: all_a.then_some(ia),
                });
                if out.len() < end {
                    out.push(Offspring {
                        group: Group::new(t2),
                        copy_of: all_b.then_some(ib),
                    });
                }
            } else if u < config.crossover_prob + config.reproduction_prob {
                out.push(copy(pick(rng)));
            } else {
                let ia = pick(rng);
                let a = &parents[ia];
                let trees = a
                    .trees
                    .iter()
                    .enumerate()
                    .map(|(k, t)| {
                        if frozen[k] {
                            t.clone()
                        } else {
                            mutate(rng, t, &builders[k], &mspec, &limits).0
                        }
                    })
                    .collect();
                out.push(Offspring {
                    group: Group::new(trees),
                    copy_of: None,
                });
            }
        }
    }
    out
}

/// A generational GP run over groups of K trees.
#[derive(Clone, Debug)]
pub struct Engine {
    config: GpConfig,
    prims: Vec<PrimitiveSet>,
    state: EngineState,
}

impl Engine {
    /// A new, uninitialised engine with one primitive set per position (K = `prims.len()`).
    pub fn new(
        config: GpConfig,
        prims: Vec<PrimitiveSet>,
        seed: u64,
    ) -> Result<Engine, EngineError> {
        config.validate()?;
        if prims.is_empty() {
            return Err(EngineError::NoPositions);
        }
        for (k, p) in prims.iter().enumerate() {
            check_primitive_set(p, k)?;
        }
        let k = prims.len();
        Ok(Engine {
            config,
            prims,
            state: EngineState {
                seed,
                generation: 0,
                population: Vec::new(),
                evaluations: Vec::new(),
                history: Vec::new(),
                best: None,
                frozen: vec![None; k],
                evaluations_done: 0,
                init_duplicates: 0,
                horizon: None,
                cases: 1,
            },
        })
    }

    /// Fix position `position` to `tree` in every group (not evolved). Only before `init`.
    pub fn freeze(&mut self, position: usize, tree: Tree) -> Result<(), EngineError> {
        if self.is_initialised() {
            return Err(EngineError::AlreadyInitialised);
        }
        let bad = |problem: String| EngineError::BadFrozen { position, problem };
        let prims = self
            .prims
            .get(position)
            .ok_or_else(|| bad(format!("only {} positions exist", self.prims.len())))?;
        tree.validate(prims.num_vars())
            .map_err(|e| bad(e.to_string()))?;
        self.state.frozen[position] = Some(tree);
        Ok(())
    }

    /// Evaluate every group on `cases` fitness cases (for lexicase selection,
    /// [`crate::Selection::Lexicase`]): each case is a job of its own ([`Batch::cases`]), every
    /// case's walk counts in `evaluations_done`, and [`Evaluation::cases`] holds the per-case
    /// fitness. Only before `init`; part of the state.
    pub fn set_cases(&mut self, cases: usize) -> Result<(), EngineError> {
        if self.is_initialised() {
            return Err(EngineError::AlreadyInitialised);
        }
        if !(1..=MAX_CASES).contains(&cases) {
            return Err(EngineError::Inconsistent(format!(
                "{cases} fitness cases: 1 to {MAX_CASES} are allowed"
            )));
        }
        self.state.cases = cases;
        Ok(())
    }

    /// Replace the terminal weights of position `position` (for adaptive terminal selection
    /// between generations). Later initialisation and mutation draw terminals by the new
    /// weights; the weights are part of the checkpoint. On error nothing changes.
    pub fn set_terminal_weights(
        &mut self,
        position: usize,
        weights: Vec<f64>,
    ) -> Result<(), EngineError> {
        let Some(prims) = self.prims.get(position) else {
            return Err(EngineError::Inconsistent(format!(
                "terminal weights for position {position}, but only {} positions exist",
                self.prims.len()
            )));
        };
        let mut updated = prims.clone();
        updated.terminal_weights = weights;
        check_primitive_set(&updated, position)?;
        self.prims[position] = updated;
        Ok(())
    }

    /// The configuration.
    pub fn config(&self) -> &GpConfig {
        &self.config
    }

    /// The primitive set of each position.
    pub fn primitive_sets(&self) -> &[PrimitiveSet] {
        &self.prims
    }

    /// The run state (population, evaluations, statistics, best so far, ...).
    pub fn state(&self) -> &EngineState {
        &self.state
    }

    /// True once `init` has run.
    pub fn is_initialised(&self) -> bool {
        !self.state.population.is_empty()
    }

    /// Statistics of the current generation.
    pub fn last_stats(&self) -> Option<&GenerationStats> {
        self.state.history.last()
    }

    /// Build and evaluate generation 0.
    pub fn init(&mut self, evaluator: &mut dyn Evaluator) -> Result<&GenerationStats, EngineError> {
        if self.is_initialised() {
            return Err(EngineError::AlreadyInitialised);
        }
        let (population, duplicates) = self.draw(0);
        self.walk_fresh(evaluator, 0, population)?;
        self.state.init_duplicates = duplicates;
        Ok(self.state.history.last().expect("just recorded"))
    }

    /// Evaluate, tune (with the memetic exploration of a fresh population) and commit a newly
    /// drawn `population` as generation `generation`. The state is unchanged on error.
    fn walk_fresh(
        &mut self,
        evaluator: &mut dyn Evaluator,
        generation: u64,
        population: Vec<Group>,
    ) -> Result<(), EngineError> {
        let n = population.len();
        let indices: Vec<usize> = (0..n).collect();
        let evaluations = self.evaluate(evaluator, generation, &population, &indices)?;
        let nonfinite = count_nonfinite(&evaluations);
        self.tune_and_commit(
            evaluator,
            (generation, true),
            population,
            evaluations,
            (n, nonfinite),
        )
    }

    /// The end of every generation: the check of the best and memetic tuning (`fresh`: with
    /// the exploration of a newly drawn population), then the commit. `walked`: the groups
    /// evaluated this generation and how many of those evaluations were not finite.
    fn tune_and_commit(
        &mut self,
        evaluator: &mut dyn Evaluator,
        (generation, fresh): (u64, bool),
        mut population: Vec<Group>,
        mut evaluations: Vec<Evaluation>,
        (groups, nonfinite): (usize, usize),
    ) -> Result<(), EngineError> {
        let (tuning, checked) = self.tune_and_check(
            evaluator,
            generation,
            fresh,
            &mut population,
            &mut evaluations,
        )?;
        let walks = self.walks_of(groups) + checked.walks;
        self.commit(
            generation,
            population,
            evaluations,
            walks,
            nonfinite + checked.nonfinite,
            tuning,
        );
        Ok(())
    }

    /// A random population, ramped half-and-half, unique trees per position where possible,
    /// frozen positions copied, drawn from the streams of `generation` (0 for the first; a
    /// restart draws from its own generation's): the groups and the duplicates accepted.
    fn draw(&self, generation: u64) -> (Vec<Group>, usize) {
        let n = self.config.population_size;
        let (limits, ramp) = (self.config.limits(), self.config.ramp());
        let seed = self.state.seed;
        let mut columns: Vec<Vec<Tree>> = Vec::with_capacity(self.prims.len());
        let mut duplicates = 0;
        for (k, prims) in self.prims.iter().enumerate() {
            if let Some(t) = &self.state.frozen[k] {
                columns.push(vec![t.clone(); n]);
                continue;
            }
            let builder = TreeBuilder::new(prims, self.config.grow_function_prob);
            let mut unique = UniqueTrees::default();
            let column = (0..n)
                .map(|i| {
                    let rng = &mut stream(seed, generation, i as u64, Purpose::INIT.at(k));
                    unique.ramped_tree(rng, &builder, &ramp, &limits, i)
                })
                .collect();
            duplicates += unique.duplicates_accepted;
            columns.push(column);
        }
        // Transpose the per-position columns into groups.
        let mut columns: Vec<_> = columns.into_iter().map(Vec::into_iter).collect();
        let population: Vec<Group> = (0..n)
            .map(|_| Group::new(columns.iter_mut().filter_map(Iterator::next).collect()))
            .collect();
        (population, duplicates)
    }

    /// Restarts so far, and whether the next generation is one ([`GpConfig::restart`]): an
    /// attempt that has spent `walks` walks and whose next generation would still walk at a
    /// horizon below `horizon` (or at none), or whose generations' best groups all scored below
    /// `score.min`, is abandoned. Replayed from the history (a generation's "next horizon" is
    /// the one the following generation ran at, or the current one after the last), so a
    /// resumed run restarts exactly where an uninterrupted one does.
    pub fn restarts(&self) -> (u32, bool) {
        let Some(rule) = &self.config.restart else {
            return (0, false);
        };
        let history = &self.state.history;
        let (mut restarts, mut due, mut start, mut before) = (0, false, 0u64, 0u64);
        let mut top = f64::NEG_INFINITY;
        for (g, s) in history.iter().enumerate() {
            if due {
                restarts += 1;
                start = before;
                top = f64::NEG_INFINITY;
            }
            if let Some(bar) = &rule.score {
                if let Some(&v) = s.best_scores.get(&bar.name) {
                    top = top.max(v);
                }
            }
            let next = history.get(g + 1).map_or(self.state.horizon, |n| n.horizon);
            let short = rule.horizon.is_some_and(|bar| next.is_none_or(|h| h < bar));
            let low = rule.score.as_ref().is_some_and(|bar| top < bar.min); // `max` skips NaN
            due = s.evaluations_total - start >= rule.walks && (short || low);
            before = s.evaluations_total;
        }
        (restarts, due)
    }

    /// A restart's generation ([`GpConfig::restart`]): a new random population walked at the
    /// first generation's horizon, with generation 0's memetic exploration; the run's best so
    /// far, the terminal weights learned so far and the counters carry on. The state is
    /// unchanged if evaluation fails.
    fn restart(&mut self, evaluator: &mut dyn Evaluator) -> Result<&GenerationStats, EngineError> {
        let generation = self.state.generation + 1;
        let (population, _) = self.draw(generation);
        let kept = self.state.horizon;
        self.state.horizon = self.state.history.first().and_then(|s| s.horizon);
        if let Err(e) = self.walk_fresh(evaluator, generation, population) {
            self.state.horizon = kept;
            return Err(e);
        }
        Ok(self.state.history.last().expect("just recorded"))
    }

    /// Breed and evaluate the next generation. The state is unchanged if evaluation fails.
    pub fn step(&mut self, evaluator: &mut dyn Evaluator) -> Result<&GenerationStats, EngineError> {
        if !self.is_initialised() {
            return Err(EngineError::NotInitialised);
        }
        if self.restarts().1 {
            return self.restart(evaluator);
        }
        let generation = self.state.generation + 1;
        let frozen: Vec<bool> = self.state.frozen.iter().map(Option::is_some).collect();
        let fitness: Vec<f64> = self.state.evaluations.iter().map(|e| e.fitness).collect();
        // Lexicase selects over the fitness cases, or over the named objectives (`over`).
        let objectives = match &self.config.selection {
            Selection::Lexicase { over, .. } if !over.is_empty() => {
                objective_cases(over, &self.state.evaluations)
            }
            _ => Vec::new(),
        };
        let cases: Vec<&[f64]> = if objectives.is_empty() {
            self.state
                .evaluations
                .iter()
                .map(|e| e.cases.as_slice())
                .collect()
        } else {
            objectives.iter().map(Vec::as_slice).collect()
        };
        // Niches: the cells of the parents, walked at the last generation's horizon.
        let niche_elites = self.config.niches.as_ref().map_or_else(Vec::new, |nc| {
            let horizon = self.state.history.last().and_then(|s| s.horizon);
            crate::niches::elites(&fitness, &nc.cell_of(&self.state.evaluations, horizon))
        });
        let offspring = breed_with_cases(
            &self.config,
            &self.prims,
            &frozen,
            &self.state.population,
            &fitness,
            &cases,
            &niche_elites,
            self.state.seed,
            generation,
        );
        // A copy's evaluation is reused only if it was made at the horizon this generation
        // walks: after the horizon grows, elites and copies walk again (a walk that reached a 4 s
        // horizon says nothing of 8 s).
        let same_horizon = self
            .state
            .history
            .last()
            .is_none_or(|s| s.horizon == self.state.horizon);
        let reuse = self.config.reuse_copied_evaluations && same_horizon;
        let todo: Vec<usize> = (0..offspring.len())
            .filter(|&i| !reuse || offspring[i].copy_of.is_none())
            .collect();
        let mut evaluations: Vec<Option<Evaluation>> = vec![None; offspring.len()];
        if reuse {
            for (i, o) in offspring.iter().enumerate() {
                if let Some(p) = o.copy_of {
                    evaluations[i] = Some(self.state.evaluations[p].clone());
                }
            }
        }
        let population: Vec<Group> = offspring.into_iter().map(|o| o.group).collect();
        let fresh = self.evaluate(evaluator, generation, &population, &todo)?;
        let nonfinite = count_nonfinite(&fresh);
        for (&i, e) in todo.iter().zip(fresh) {
            evaluations[i] = Some(e);
        }
        let evaluations: Vec<Evaluation> = evaluations
            .into_iter()
            .map(|e| e.expect("every group is evaluated or reused"))
            .collect();
        self.tune_and_commit(
            evaluator,
            (generation, false),
            population,
            evaluations,
            (todo.len(), nonfinite),
        )?;
        Ok(self.state.history.last().expect("just recorded"))
    }

    /// Change the stop limits (`GpConfig::generations`, `GpConfig::max_evaluations`). They
    /// decide only when a run stops, never what a generation does, so a run continued with
    /// other limits is the run that had them from the start. Refused (state unchanged) if the
    /// limits are invalid.
    pub fn set_stop_limits(
        &mut self,
        generations: u64,
        max_evaluations: Option<u64>,
    ) -> Result<(), EngineError> {
        let config = GpConfig {
            generations,
            max_evaluations,
            ..self.config.clone()
        };
        config.validate()?;
        self.config = config;
        Ok(())
    }

    /// Why the run should stop now, if it should.
    pub fn termination(&self) -> Option<Termination> {
        if !self.is_initialised() {
            return None;
        }
        // With `case_top`, only a group checked on every case can end the run by success.
        let counts = |e: &Evaluation| {
            e.success && (self.checks_top().is_none() || e.cases.len() == self.state.cases)
        };
        if self.config.stop_on_success && self.state.evaluations.iter().any(counts) {
            return Some(Termination::Success);
        }
        if let (Some(target), Some(best)) = (self.config.fitness_target, &self.state.best) {
            if rank_key(best.evaluation.fitness) >= target {
                return Some(Termination::FitnessTarget);
            }
        }
        if self.state.generation >= self.config.generations {
            return Some(Termination::GenerationLimit);
        }
        if self
            .config
            .max_evaluations
            .is_some_and(|m| self.state.evaluations_done >= m)
        {
            return Some(Termination::EvaluationLimit);
        }
        None
    }

    /// Initialise if needed, then step until a termination criterion holds.
    pub fn run(&mut self, evaluator: &mut dyn Evaluator) -> Result<Termination, EngineError> {
        if !self.is_initialised() {
            self.init(evaluator)?;
        }
        loop {
            if let Some(t) = self.termination() {
                return Ok(t);
            }
            self.step(evaluator)?;
        }
    }

    /// A snapshot of everything needed to resume this run exactly.
    pub fn checkpoint(&self) -> Checkpoint {
        Checkpoint {
            config: self.config.clone(),
            prims: self.prims.clone(),
            state: self.state.clone(),
            run_tag: 0,
        }
    }

    /// Resume from a snapshot; the continued run equals one that never stopped.
    pub fn from_checkpoint(ck: Checkpoint) -> Result<Engine, EngineError> {
        let mut engine = Engine::new(ck.config, ck.prims, ck.state.seed)?;
        let s = &ck.state;
        let k = engine.prims.len();
        let n = engine.config.population_size;
        let bad = |m: String| Err(EngineError::Inconsistent(m));
        if s.frozen.len() != k {
            return bad(format!(
                "{} frozen entries for {k} positions",
                s.frozen.len()
            ));
        }
        // A damaged count would multiply every batch (0 would count no walks).
        if !(1..=MAX_CASES).contains(&s.cases) {
            return bad(format!(
                "{} fitness cases (1 to {MAX_CASES} allowed)",
                s.cases
            ));
        }
        // Every tree the state holds (population, frozen trees, best so far) must fit its
        // position: breeding, evaluation and reports index into them without checks.
        let check_group = |g: &Group, what: &str| -> Result<(), EngineError> {
            let bad = |m: String| Err(EngineError::Inconsistent(m));
            if g.len() != k {
                return bad(format!("{what} has {} trees, expected {k}", g.len()));
            }
            for (pos, t) in g.trees.iter().enumerate() {
                if let Err(e) = t.validate(engine.prims[pos].num_vars()) {
                    return bad(format!("{what} position {pos}: {e}"));
                }
            }
            Ok(())
        };
        for (pos, t) in s.frozen.iter().enumerate() {
            if let Some(Err(e)) = t.as_ref().map(|t| t.validate(engine.prims[pos].num_vars())) {
                return bad(format!("frozen tree of position {pos}: {e}"));
            }
        }
        if let Some(best) = &s.best {
            check_group(&best.group, "the best group")?;
        }
        if !s.population.is_empty() {
            if s.population.len() != n || s.evaluations.len() != n {
                return bad(format!(
                    "{} groups and {} evaluations for population size {n}",
                    s.population.len(),
                    s.evaluations.len()
                ));
            }
            for (i, g) in s.population.iter().enumerate() {
                check_group(g, &format!("group {i}"))?;
            }
        }
        engine.state = ck.state;
        Ok(engine)
    }

    fn evaluate(
        &self,
        evaluator: &mut dyn Evaluator,
        generation: u64,
        population: &[Group],
        indices: &[usize],
    ) -> Result<Vec<Evaluation>, EngineError> {
        let groups: Vec<&Group> = indices.iter().map(|&i| &population[i]).collect();
        let batch = Batch {
            seed: self.state.seed,
            generation,
            indices,
            groups: &groups,
            horizon: self.state.horizon,
            cases: &[],
        };
        let which = if self.checks_top().is_some() {
            CaseWalks::FirstOnly
        } else {
            CaseWalks::All
        };
        let out = self.with_cases(evaluator, which).evaluate(&batch)?;
        if out.len() != indices.len() {
            return Err(EngineError::WrongCount {
                expected: indices.len(),
                got: out.len(),
            });
        }
        Ok(out)
    }

    /// The best checked on every case ([`GpConfig::case_top`]), so that tuning works on the
    /// checked best and its candidates walk every case; memetic tuning; and the best checked
    /// again (a tuned group may have moved up).
    fn tune_and_check(
        &self,
        evaluator: &mut dyn Evaluator,
        generation: u64,
        fresh: bool,
        population: &mut [Group],
        evaluations: &mut [Evaluation],
    ) -> Result<(TuningReport, Checked), EngineError> {
        let mut checked = self.check_top(evaluator, generation, population, evaluations)?;
        let tuning = self.tune(evaluator, generation, fresh, population, evaluations)?;
        let again = self.check_top(evaluator, generation, population, evaluations)?;
        checked.walks += again.walks;
        checked.nonfinite += again.nonfinite;
        Ok((tuning, checked))
    }

    /// Memetic tuning of this generation, if configured (`GpConfig::memetic`); `fresh`: the
    /// population was just drawn (generation 0 or a restart).
    fn tune(
        &self,
        evaluator: &mut dyn Evaluator,
        generation: u64,
        fresh: bool,
        population: &mut [Group],
        evaluations: &mut [Evaluation],
    ) -> Result<TuningReport, EngineError> {
        let Some(cfg) = &self.config.memetic else {
            return Ok(TuningReport::default());
        };
        let frozen: Vec<bool> = self.state.frozen.iter().map(Option::is_some).collect();
        let wrap: Vec<bool> = self
            .prims
            .iter()
            .map(|p| p.functions.contains(&Func::Add) && p.functions.contains(&Func::Mul))
            .collect();
        let ctx = memetic::Context {
            limits: self.config.limits(),
            frozen: &frozen,
            wrap: &wrap,
            seed: self.state.seed,
            generation,
            horizon: self.state.horizon,
            fresh,
        };
        // With `case_top`, a candidate walks the cases its group was walked on.
        let checked: Vec<bool> = evaluations
            .iter()
            .map(|e| e.cases.len() == self.state.cases)
            .collect();
        let which = if self.checks_top().is_some() {
            CaseWalks::Checked(&checked)
        } else {
            CaseWalks::All
        };
        let mut cases = self.with_cases(evaluator, which);
        let mut report = memetic::tune(cfg, &ctx, population, evaluations, &mut cases)?;
        // Every case of a candidate is a walk.
        report.evaluated = cases.walks;
        Ok(report)
    }

    /// `evaluator` over the run's fitness cases ([`CaseEvaluator`]; with one case, `evaluator`
    /// itself).
    fn with_cases<'e>(
        &self,
        evaluator: &'e mut dyn Evaluator,
        which: CaseWalks<'e>,
    ) -> CaseEvaluator<'e> {
        CaseEvaluator {
            inner: evaluator,
            cases: self.state.cases,
            fitness: self.config.case_fitness,
            which,
            walks: 0,
        }
    }

    /// Whether a generation's groups walk case 0 only, the best being checked on the other
    /// cases afterwards ([`GpConfig::case_top`], [`Engine::check_top`]).
    fn checks_top(&self) -> Option<usize> {
        self.config.case_top.filter(|_| self.state.cases > 1)
    }

    /// Walks of `groups` evaluated groups of a generation: every case of each, or with
    /// [`GpConfig::case_top`] case 0 only.
    fn walks_of(&self, groups: usize) -> usize {
        if self.checks_top().is_some() {
            groups
        } else {
            groups * self.state.cases
        }
    }

    /// [`GpConfig::case_top`]: walk the other cases of every one of the `k` best groups (by
    /// their evaluation so far) not yet walked on them, make each such group's evaluation the
    /// one [`GpConfig::case_fitness`] picks, and repeat until the `k` best are all checked (a
    /// checked group can only lose, so others move up). A group walked on every case has every
    /// case's fitness in [`Evaluation::cases`]; one walked on case 0 only has none.
    fn check_top(
        &self,
        evaluator: &mut dyn Evaluator,
        generation: u64,
        population: &[Group],
        evaluations: &mut [Evaluation],
    ) -> Result<Checked, EngineError> {
        let mut checked = Checked::default();
        let Some(k) = self.checks_top() else {
            return Ok(checked);
        };
        let c = self.state.cases;
        loop {
            let fitness: Vec<f64> = evaluations.iter().map(|e| e.fitness).collect();
            let todo: Vec<usize> = rank_order(&fitness)
                .into_iter()
                .take(k)
                .map(|i| i as usize)
                .filter(|&i| evaluations[i].cases.len() != c)
                .collect();
            if todo.is_empty() {
                return Ok(checked);
            }
            let jobs = CaseJobs::new(todo.iter().map(|&i| (&population[i], i, 1..c)));
            let batch = Batch {
                seed: self.state.seed,
                generation,
                indices: &jobs.indices,
                groups: &jobs.groups,
                horizon: self.state.horizon,
                cases: &jobs.cases,
            };
            let out = evaluator.evaluate(&batch)?;
            if out.len() != jobs.groups.len() {
                return Err(EngineError::WrongCount {
                    expected: jobs.groups.len(),
                    got: out.len(),
                });
            }
            checked.walks += out.len();
            checked.nonfinite += count_nonfinite(&out);
            for (&i, rest) in todo.iter().zip(out.chunks(c - 1)) {
                let mut chunk = Vec::with_capacity(c);
                chunk.push(evaluations[i].clone());
                chunk.extend_from_slice(rest);
                evaluations[i] = from_cases(&chunk, self.config.case_fitness);
            }
        }
    }

    /// Set the evaluation horizon of the following generations ([`Batch::horizon`]); it is part
    /// of the state, so a checkpoint restores it.
    pub fn set_horizon(&mut self, horizon: Option<f64>) {
        self.state.horizon = horizon;
    }

    /// Record generation `generation`; `evaluated` counts its walks outside tuning (every
    /// case walked is one, [`Engine::walks_of`]).
    fn commit(
        &mut self,
        generation: u64,
        population: Vec<Group>,
        evaluations: Vec<Evaluation>,
        evaluated: usize,
        nonfinite: usize,
        tuning: TuningReport,
    ) {
        let mut stats = GenerationStats::compute(generation, &population, &evaluations, evaluated);
        stats.tuning_evaluated = tuning.evaluated;
        stats.tuning_improved = tuning.improved;
        stats.nonfinite = nonfinite + tuning.nonfinite;
        stats.evaluations_total =
            self.state.evaluations_done + (evaluated + tuning.evaluated) as u64;
        stats.horizon = self.state.horizon;
        let bi = stats.best_index;
        let better = self
            .state
            .best
            .as_ref()
            .is_none_or(|b| rank_key(evaluations[bi].fitness) > rank_key(b.evaluation.fitness));
        if better {
            self.state.best = Some(BestSoFar {
                group: population[bi].clone(),
                evaluation: evaluations[bi].clone(),
                generation,
            });
        }
        self.state.generation = generation;
        self.state.population = population;
        self.state.evaluations = evaluations;
        self.state.evaluations_done += (evaluated + tuning.evaluated) as u64;
        if let Some(cfg) = &self.config.adaptive_terminals {
            // The weights the next generation breeds with, from this one's best groups.
            let frozen: Vec<bool> = self.state.frozen.iter().map(Option::is_some).collect();
            crate::adaptive::update(
                cfg,
                &mut self.prims,
                &frozen,
                &self.state.population,
                &self.state.evaluations,
            );
            stats.terminal_weights_top = Some(crate::adaptive::top_weights(&self.prims, &frozen));
        }
        self.state.history.push(stats);
    }
}

/// Evaluations whose fitness is not finite (NaN: a failed or diverged evaluation).
fn count_nonfinite(evaluations: &[Evaluation]) -> usize {
    evaluations
        .iter()
        .filter(|e| !e.fitness.is_finite())
        .count()
}
