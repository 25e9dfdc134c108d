//! Symbolic regression with gp-core's public API: Koza's benchmark set-up, compared with DEAP
//! (issue 18; `scripts/deap_compare.sh`, walk-through in the crate README).
//!
//! ```text
//! cargo run --release -p gp-core --example symreg -- --target quintic --seed 1
//! ```
//!
//! Fitness cases: by default DEAP's `np.linspace(-1, 1, 20)` (bit for bit), or with
//! `--cases tenths` the older example's x = -1.0, -0.9, ..., 0.9. The error of a tree is the sum
//! of absolute errors (Koza's standardized fitness); the engine maximises `-error`. A hit is a
//! point with |error| < 0.01; the run is solved (and stops, unless `--no-early-stop`) when all
//! 20 points are hits. Trees are evaluated over all 20 cases at once with
//! `gp_core::cases::eval_cases` (`--eval tape` and `--eval tree` give the same runs, slower).
//! Function set: `+ - * %` (protected division); the only terminal is `x` unless `--erc` adds
//! constants in [-1, 1).
//!
//! Defaults (the example's own; `GpConfig::default()` stays the paper's Table 2): population
//! 500 x 50 generations, epsilon-lexicase selection over the 20 points (each point's absolute
//! error a case, plus the total error as one more; epsilon per case the population's median
//! absolute deviation), elitism 5, no ERCs (`(% x x)` = 1 supplies constants; ERCs, or a
//! constant-1 terminal, lowered the success rates), max depth 17 (DEAP's), init depth 2..6,
//! crossover 0.8, reproduction 0.1, mutation 0.1. Lexicase was chosen over seeds 31..120 of the
//! quintic and sextic (tournament sizes 5-20, elitism 0-20, other operator settings and
//! epsilons were tried; issue 18). `--selection tournament` (with `--tournament-size`, 10),
//! `koza` (the engine's default over-selection), `lilgp` and `proportionate` are there to
//! compare; any `GpConfig` field can be overridden with `--set key=value`. Prints one JSON line
//! at the end: `solved` is whether some group hit all 20 points (as DEAP counts it; the run
//! stops then), `solution` that group (the one of least error, if several), `best` and
//! `best_fitness` the best group so far by standardized fitness (sum of absolute errors, lower
//! is better), which need not be the solving one.

use clap::{Parser, ValueEnum};
use gp_core::cases::{eval_cases, CasesScratch};
use gp_core::sexpr::{parse_with, to_sexpr, ParseOptions};
use gp_core::tape::{Tape, TapeScratch};
use gp_core::{
    Adjust, Batch, Engine, EvalError, Evaluation, Evaluator, Func, GpConfig, Group, PrimitiveSet,
    Selection,
};
use std::process::ExitCode;
use std::time::Instant;

const QUARTIC: &str = "(+ (* (* x x) (* x x)) (+ (* (* x x) x) (+ (* x x) x)))";
/// Koza's quintic `x^5 - 2x^3 + x` and sextic `x^6 - 2x^4 + x^2`, by name for `--target`.
const NAMED: [(&str, &str); 3] = [
    ("quartic", QUARTIC),
    (
        "quintic",
        "(+ (- (* (* (* x x) (* x x)) x) (* 2.0 (* (* x x) x))) x)",
    ),
    (
        "sextic",
        "(+ (- (* (* (* x x) (* x x)) (* x x)) (* 2.0 (* (* x x) (* x x)))) (* x x))",
    ),
];
const HIT: f64 = 0.01;

#[derive(Clone, Copy, Debug, ValueEnum)]
enum CasesArg {
    /// DEAP's `np.linspace(-1, 1, 20)`: 20 points from -1 to 1, both ends included.
    Linspace,
    /// DEAP's older example points x / 10 for x in -10..10: -1.0, -0.9, ..., 0.9.
    Tenths,
}

/// The 20 fitness cases.
fn fitness_cases(cases: CasesArg) -> Vec<f64> {
    match cases {
        // numpy's linspace: start + i * step, the last point exactly the end.
        CasesArg::Linspace => {
            let step = 2.0 / 19.0;
            let mut xs: Vec<f64> = (0..20).map(|i| -1.0 + f64::from(i) * step).collect();
            xs[19] = 1.0;
            xs
        }
        CasesArg::Tenths => (-10..10).map(|i| f64::from(i) / 10.0).collect(),
    }
}

/// How trees are evaluated (all three give bit-identical values, hence identical runs).
#[derive(Clone, Copy, Debug, ValueEnum)]
enum EvalArg {
    /// `gp_core::cases::eval_cases`: each tree once over all cases, node by node.
    Cases,
    /// `gp_core::tape::Tape`: compiled per tree, then evaluated case by case.
    Tape,
    /// `Tree::eval`, the recursive reference interpreter, case by case.
    Tree,
}

#[derive(Clone, Copy, Debug, ValueEnum)]
enum SelectionArg {
    Tournament,
    Koza,
    Lilgp,
    Proportionate,
    /// Epsilon-lexicase over the points (and the total error as one more case).
    Lexicase,
}

/// Koza-style symbolic regression on 20 points in [-1, 1).
#[derive(Parser, Debug)]
struct Args {
    /// Target function as an s-expression in `x` (any gp-core function may appear), or one of
    /// the names `quartic`, `quintic`, `sextic`.
    #[arg(long, default_value = QUARTIC)]
    target: String,
    /// Fitness cases.
    #[arg(long, value_enum, default_value_t = CasesArg::Linspace)]
    cases: CasesArg,
    /// Run seed.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Population size.
    #[arg(long, default_value_t = 500)]
    population: usize,
    /// Generations bred after the initial one.
    #[arg(long, default_value_t = 50)]
    generations: u64,
    /// Parent selection.
    #[arg(long, value_enum, default_value_t = SelectionArg::Lexicase)]
    selection: SelectionArg,
    /// Tournament size (with `--selection tournament`).
    #[arg(long, default_value_t = 10)]
    tournament_size: usize,
    /// Lexicase tolerance on every case; absent = per case the population's median absolute
    /// deviation (with `--selection lexicase`).
    #[arg(long)]
    epsilon: Option<f64>,
    /// Best groups copied unchanged into the next generation.
    #[arg(long, default_value_t = 5)]
    elitism: usize,
    /// Add ephemeral random constants in [-1, 1) to the terminal set.
    #[arg(long)]
    erc: bool,
    /// Maximum tree depth (a single node has depth 0).
    #[arg(long, default_value_t = 17)]
    max_depth: usize,
    /// Run all generations even once solved (for timing against tools that do not stop).
    #[arg(long)]
    no_early_stop: bool,
    /// Tree evaluation (to compare speeds; results are identical).
    #[arg(long, value_enum, default_value_t = EvalArg::Cases)]
    eval: EvalArg,
    /// Override any `GpConfig` field, as a TOML `key = value` line (repeatable), e.g.
    /// `--set crossover_prob=0.9 --set elitism=1`.
    #[arg(long)]
    set: Vec<String>,
    /// Print every generation's statistics as JSON lines on stderr.
    #[arg(long)]
    verbose: bool,
}

fn main() -> ExitCode {
    let args = Args::parse();
    match run(&args) {
        Ok(line) => {
            println!("{line}");
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("symreg: {e}");
            ExitCode::FAILURE
        }
    }
}

/// Sum of absolute errors and number of hits of `group`'s tree over the fitness cases, the tree
/// being evaluated over all cases at once ([`eval_cases`]); leaves each point's absolute error
/// in `scratch.out` (all infinite if any is not finite).
fn score(group: &Group, xs: &[f64], ys: &[f64], scratch: &mut Scratch) -> (f64, usize) {
    let tree = &group.trees[0];
    let out = &mut scratch.out[..xs.len()];
    match scratch.eval {
        EvalArg::Cases => {
            if eval_cases(tree, &[xs], out, &mut scratch.cases).is_err() {
                return (f64::INFINITY, 0);
            }
        }
        EvalArg::Tape => {
            let tape = Tape::compile(tree);
            for (o, &x) in out.iter_mut().zip(xs) {
                *o = tape.eval(&[x], &mut scratch.tape).unwrap_or(f64::NAN);
            }
        }
        EvalArg::Tree => {
            for (o, &x) in out.iter_mut().zip(xs) {
                *o = tree.eval(&[x]);
            }
        }
    }
    let mut err = 0.0;
    let mut hits = 0;
    for (o, &y) in out.iter_mut().zip(ys) {
        let e = (*o - y).abs();
        // NaN or infinite output: the worst possible error (and no hit).
        if !e.is_finite() {
            out.fill(f64::INFINITY);
            return (f64::INFINITY, 0);
        }
        *o = e;
        err += e;
        hits += usize::from(e < HIT);
    }
    (err, hits)
}

/// The evaluator's reusable memory: the stack of [`eval_cases`] and the outputs.
struct Scratch {
    eval: EvalArg,
    cases: CasesScratch,
    tape: TapeScratch,
    out: Vec<f64>,
}

impl Scratch {
    fn new(eval: EvalArg, cases: usize) -> Self {
        Scratch {
            eval,
            cases: CasesScratch::new(),
            tape: TapeScratch::new(),
            out: vec![0.0; cases],
        }
    }
}

/// The run's evaluator. With one engine case (tournament and the other fitness-ranked methods)
/// a group's fitness is minus its total error. With lexicase the engine asks for
/// `1 + points` cases of every group, group-major ([`Batch::cases`]): case 0 is the total (so
/// the engine's fitness, the elitism and the best group stay those of the total error) and case
/// `k` minus the error at point `k - 1`; the tree is evaluated once, at its case 0.
struct SymregEvaluator<'a> {
    xs: &'a [f64],
    ys: &'a [f64],
    scratch: Scratch,
    /// The group whose errors `scratch.out` holds, with its total error and hits.
    last: Option<(*const Group, f64, usize)>,
}

impl Evaluator for SymregEvaluator<'_> {
    fn evaluate(&mut self, batch: &Batch<'_>) -> Result<Vec<Evaluation>, EvalError> {
        let mut out = Vec::with_capacity(batch.groups.len());
        for (i, &g) in batch.groups.iter().enumerate() {
            let case = batch.case(i) as usize;
            let (err, hits) = match self.last {
                Some((p, err, hits)) if case > 0 && std::ptr::eq(p, g) => (err, hits),
                _ => {
                    let (err, hits) = score(g, self.xs, self.ys, &mut self.scratch);
                    self.last = Some((g, err, hits));
                    (err, hits)
                }
            };
            out.push(if case == 0 {
                Evaluation::new(-err)
                    .with_success(hits == self.xs.len())
                    .with_score("hits", hits as f64)
            } else {
                Evaluation::new(-self.scratch.out[case - 1])
            });
        }
        Ok(out)
    }
}

/// `config` with `--set key=value` overrides applied (TOML values, the keys of `GpConfig`).
fn with_overrides(config: GpConfig, sets: &[String]) -> Result<GpConfig, String> {
    if sets.is_empty() {
        return Ok(config);
    }
    let mut table = toml::Table::try_from(&config).map_err(|e| e.to_string())?;
    let overrides: toml::Table = sets.join("\n").parse().map_err(|e| format!("--set: {e}"))?;
    table.extend(overrides);
    table.try_into().map_err(|e| format!("--set: {e}"))
}

fn run(args: &Args) -> Result<String, String> {
    let start = Instant::now();
    let prims = PrimitiveSet::new(
        vec!["x".to_string()],
        vec![Func::Add, Func::Sub, Func::Mul, Func::Div],
        args.erc.then_some((-1.0, 1.0)),
    );
    let target_opts = ParseOptions {
        allow_unlisted_functions: true,
        ..ParseOptions::default()
    };
    let source = NAMED
        .iter()
        .find(|(name, _)| *name == args.target)
        .map_or(args.target.as_str(), |(_, src)| src);
    let target = parse_with(source, &prims, &target_opts).map_err(|e| format!("--target: {e}"))?;
    let xs = fitness_cases(args.cases);
    let ys: Vec<f64> = xs.iter().map(|&x| target.eval(&[x])).collect();
    if ys.iter().any(|y| !y.is_finite()) {
        return Err("--target is not finite at every fitness case".into());
    }
    let selection = match args.selection {
        SelectionArg::Tournament => Selection::Tournament {
            size: args.tournament_size,
        },
        SelectionArg::Koza => Selection::OverselectKoza {
            cutoff: None,
            proportion: 0.8,
        },
        SelectionArg::Lilgp => Selection::OverselectLilgp {
            cutoff: None,
            proportion: 0.8,
        },
        SelectionArg::Proportionate => Selection::Proportionate,
        SelectionArg::Lexicase => Selection::Lexicase {
            epsilon: args.epsilon,
            over: Vec::new(),
        },
    };
    let config = with_overrides(
        GpConfig {
            population_size: args.population,
            generations: args.generations,
            max_depth: args.max_depth,
            selection,
            adjust: Adjust::InverseError,
            elitism: args.elitism,
            stop_on_success: !args.no_early_stop,
            ..GpConfig::default()
        },
        &args.set,
    )?;
    let mut engine =
        Engine::new(config, vec![prims.clone()], args.seed).map_err(|e| e.to_string())?;
    if matches!(args.selection, SelectionArg::Lexicase) {
        engine.set_cases(1 + xs.len()).map_err(|e| e.to_string())?;
    }
    let mut evaluator = SymregEvaluator {
        xs: &xs,
        ys: &ys,
        scratch: Scratch::new(args.eval, xs.len()),
        last: None,
    };
    engine.init(&mut evaluator).map_err(|e| e.to_string())?;
    loop {
        if args.verbose {
            eprintln!(
                "{}",
                engine.last_stats().expect("initialised").to_json_line()
            );
        }
        if engine.termination().is_some() {
            break;
        }
        engine.step(&mut evaluator).map_err(|e| e.to_string())?;
    }
    let state = engine.state();
    let best = state
        .best
        .as_ref()
        .expect("an initialised engine has a best group");
    let mut scratch = Scratch::new(args.eval, xs.len());
    let (err, hits) = score(&best.group, &xs, &ys, &mut scratch);
    // Solved as DEAP and issue 18 count it: some group hit every point (the run stops then),
    // which need not be the group of least total error.
    let solved_generation = state
        .history
        .iter()
        .find(|s| s.successes > 0)
        .map(|s| s.generation);
    // The solving group of least total error, if the final generation has one.
    let solution = state
        .population
        .iter()
        .zip(&state.evaluations)
        .filter(|(_, e)| e.success)
        .max_by(|(_, a), (_, b)| a.fitness.total_cmp(&b.fitness))
        .map(|(g, _)| to_sexpr(&g.trees[0], &prims));
    let line = serde_json::json!({
        "target": args.target,
        "seed": args.seed,
        "population": args.population,
        "selection": format!("{:?}", args.selection).to_lowercase(),
        "cases": format!("{:?}", args.cases).to_lowercase(),
        "erc": args.erc,
        "best_fitness": err,
        "hits": hits,
        "solved": solved_generation.is_some(),
        "solved_generation": solved_generation,
        "solution": solution,
        "generations": state.generation,
        "best_generation": best.generation,
        "evaluations": state.evaluations_done,
        "best_size": best.group.trees[0].len(),
        "best": to_sexpr(&best.group.trees[0], &prims),
        "seconds": start.elapsed().as_secs_f64(),
    });
    Ok(line.to_string())
}
