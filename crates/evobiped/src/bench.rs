//! What `evobiped bench` measures beyond the body step ([`biped_sim::bench_standing`]): the
//! whole walking step of the 3D reference walker, the same walk with a 1 000-node feedback
//! group, the feedback's cost per node ([`bench_walks`]), and walks per second on fixed saved
//! populations ([`bench_population`], [`save_population`]).
//!
//! Every figure is the best of several repetitions in one process, the variants interleaved, so
//! ratios between them are meaningful on a shared machine even when absolute times are not.
//!
//! ## The 1 000-node group
//! Tree `k` of the reference controller becomes `(+ f_k (* 0.0 (H R_k)))` with `R_k` random
//! trees over the paper's functions (seeded, so the group is the same in every build) until the
//! compiled tape has about 1 000 function nodes. `H` is 0 or 1 (and 0 for NaN), so the padding
//! adds exactly `+0.0`: the walk is the reference walk (the report's `walk_distance_1000_nodes`
//! shows it), while every padding node is evaluated every step (the tape does not
//! short-circuit). The walk's extra cost over the reference walk is the feedback's.
//!
//! ## Saved populations
//! A population folder (`crates/evobiped/benches/populations/<name>/`) holds `config.toml` and
//! `fixed.ctl` of the run it came from and `population.jsonl`: a header line (generation,
//! horizon, the frozen trees) and one line per group, the evolved trees as s-expressions (a
//! frozen position is `null`). Text, so the file survives checkpoint format changes;
//! `scripts/bench_populations.sh` makes them with `evobiped evolve` and
//! `evobiped bench --save-population`.

use crate::evolve::build_problem;
use crate::runconfig::RunConfig;
use anyhow::{anyhow, bail, Context, Result};
use biped_sim::walk::{simulate, Feedback, FeedbackError, WalkConfig, Walker};
use controller::{TapeFeedback, WalkProblem};
use gp_core::init::TreeBuilder;
use gp_core::sexpr::{parse_with, to_sexpr, ParseOptions};
#[cfg(feature = "jit")]
use gp_core::tape::Kernel;
use gp_core::tape::{GroupTape, TapeScratch};
use gp_core::{Checkpoint, Group, PrimitiveSet, Tree};
use serde::{Deserialize, Serialize};
use std::path::Path;
use std::time::Instant;

/// The 3D reference walker, built in so that `evobiped bench` runs from any folder.
pub const REFERENCE_3D_CTL: &str = include_str!("../../../configs/reference-3d.ctl");

/// Function nodes the padded group of [`bench_walks`] aims at.
pub const PADDED_NODES: usize = 1000;

/// Repetitions of every timing; the minimum is reported.
const REPS: usize = 5;

/// Result of [`bench_walks`]. Times are wall-clock on the calling thread.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct WalkBench {
    /// Whole walking step of `configs/reference-3d.ctl` (sensors, feedback, neurons, muscles,
    /// body, gait), microseconds.
    pub walk_us_per_step: f64,
    /// The same walk with the 1 000-node group (module doc), microseconds.
    pub walk_us_per_step_1000_nodes: f64,
    /// Function nodes of the padded group's tape.
    pub feedback_nodes_1000: usize,
    /// Feedback evaluation of the padded group per function node, on sensor vectors recorded
    /// along the walk, nanoseconds, with the kernel a long walk ends on (`feedback_kernel`).
    pub feedback_ns_per_node: f64,
    /// The same with the batched kernel, which every walk starts on.
    pub feedback_ns_per_node_batched: f64,
    /// `"native"` when this build compiles long walks' feedback to native code (feature
    /// `jit`), else `"batched"`.
    pub feedback_kernel: &'static str,
    /// Compiling the padded group to native code, microseconds (absent without `jit`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub native_compile_us_1000_nodes: Option<f64>,
    /// Steps of one reference walk (the walks repeat until the `--steps` count is reached).
    pub walk_steps: usize,
    /// Distance of the reference walk, m (a check: `simulate` gives the same).
    pub walk_distance: f64,
    /// Distance of the padded walk, m (equal to `walk_distance` when the padding is exact).
    pub walk_distance_1000_nodes: f64,
}

/// The reference walker, its walk configuration and its networks.
pub fn reference_walker() -> Result<(Walker, WalkConfig, controller::Controller)> {
    let base = Walker::builtin(biped_sim::BodyKind::ThreeD);
    let ctl = controller::parse_ctl(
        REFERENCE_3D_CTL,
        "configs/reference-3d.ctl",
        base.sensor_names(),
        base.num_oscillators(),
    )?;
    let (walker, params) =
        controller::resolve(&base, ctl.tail.as_ref(), &controller::Overrides::default())?;
    Ok((walker, params.walk, ctl))
}

/// `networks` padded with random trees to about `nodes` function nodes in all, value for value
/// the same (module doc). `controller` supplies the sensors the random trees read.
pub fn padded_networks(walker: &Walker, networks: &[Tree], nodes: usize) -> Result<Vec<Tree>> {
    let ctl_prims = PrimitiveSet::new(
        walker.sensor_names().to_vec(),
        gp_core::Func::ALL.to_vec(),
        None,
    );
    let gen_prims = &WalkProblem::paper_primitives(walker, (-1.0, 1.0))[0];
    let builder = TreeBuilder::new(gen_prims, 0.5);
    let k = networks.len();
    let mut pads: Vec<Vec<String>> = vec![Vec::new(); k];
    let mut padded: Vec<Tree> = networks.to_vec();
    let opts = ParseOptions::default();
    for i in 0.. {
        if gp_core::tape::GroupTape::compile(&padded).len() >= nodes {
            break;
        }
        let mut rng = gp_core::rng::stream(2026, 0, i, gp_core::rng::Purpose(0xbe9c));
        let t = builder.full(&mut rng, 4);
        pads[i as usize % k].push(to_sexpr(&t, gen_prims));
        let slot = i as usize % k;
        let sum = pads[slot]
            .iter()
            .skip(1)
            .fold(pads[slot][0].clone(), |acc, s| format!("(+ {acc} {s})"));
        let src = format!(
            "(+ {} (* 0.0 (H {sum})))",
            to_sexpr(&networks[slot], &ctl_prims)
        );
        padded[slot] = parse_with(&src, &ctl_prims, &opts)
            .map_err(|e| anyhow!("padding network {slot}: {e}"))?;
    }
    Ok(padded)
}

/// A feedback that keeps every `every`-th sensor vector it is shown.
struct Recording<'a> {
    inner: &'a mut TapeFeedback,
    every: usize,
    calls: usize,
    kept: Vec<Vec<f64>>,
}

impl Feedback for Recording<'_> {
    fn feedback(&mut self, sensors: &[f64], out: &mut [f64]) -> Result<(), FeedbackError> {
        if self.calls % self.every == 0 {
            self.kept.push(sensors.to_vec());
        }
        self.calls += 1;
        self.inner.feedback(sensors, out)
    }

    fn sensors_read(&self) -> usize {
        self.inner.sensors_read()
    }
}

/// Times walks of the reference walker (module doc) until at least `steps` steps ran, plain
/// and padded to [`PADDED_NODES`] interleaved, best of 5, each walk with a fresh feedback; then
/// the padded group's feedback alone, with the kernel a long walk ends on and with the batched
/// one, on 64 sensor vectors recorded along the walk (few enough to stay in cache, as the
/// walk's one sensor vector does), and its native compile time.
pub fn bench_walks(steps: usize) -> Result<WalkBench> {
    let (walker, cfg, ctl) = reference_walker()?;
    let padded = padded_networks(&walker, &ctl.networks, PADDED_NODES)?;
    let reference = simulate(&walker, &cfg, &mut TapeFeedback::new(&ctl.networks), None);
    let walk_steps = (reference.time / cfg.dt).round() as usize;
    let mut padded_fb = TapeFeedback::new(&padded);
    let mut rec = Recording {
        inner: &mut padded_fb,
        every: (walk_steps / 64).max(1),
        calls: 0,
        kept: Vec::new(),
    };
    let padded_walk = simulate(&walker, &cfg, &mut rec, None);
    let vectors = rec.kept;
    // Each walk with a fresh feedback, as evolution walks them: compiled, and switched to
    // native code part way when the build has `jit`, both costs included.
    let time_walks = |networks: &[Tree]| {
        let mut n = 0usize;
        let t0 = Instant::now();
        while n < steps.max(1) {
            let r = simulate(&walker, &cfg, &mut TapeFeedback::new(networks), None);
            n += (r.time / cfg.dt).round() as usize;
        }
        t0.elapsed().as_secs_f64() * 1e6 / n.max(1) as f64
    };
    let batched = GroupTape::compile(&padded);
    #[cfg(feature = "jit")]
    let (native, kernel) = (GroupTape::compile_with(&padded, Kernel::Native), "native");
    #[cfg(not(feature = "jit"))]
    let (native, kernel) = (batched.clone(), "batched");
    let mut scratch = TapeScratch::for_tape(&batched);
    let mut out = vec![0.0; padded.len()];
    let mut ns_per_call = |tape: &GroupTape| -> Result<f64> {
        let calls = (steps / vectors.len().max(1)).max(1);
        let t0 = Instant::now();
        for _ in 0..calls {
            for v in &vectors {
                tape.eval(std::hint::black_box(v), &mut out, &mut scratch)?;
            }
        }
        Ok(t0.elapsed().as_secs_f64() * 1e9 / (calls * vectors.len()).max(1) as f64)
    };
    let inf = f64::INFINITY;
    let (mut us_plain, mut us_padded, mut ns_native, mut ns_batched) = (inf, inf, inf, inf);
    #[cfg_attr(not(feature = "jit"), allow(unused_mut))]
    let mut us_compile: Option<f64> = None;
    for _ in 0..REPS {
        us_plain = us_plain.min(time_walks(&ctl.networks));
        us_padded = us_padded.min(time_walks(&padded));
        ns_native = ns_native.min(ns_per_call(&native)?);
        ns_batched = ns_batched.min(ns_per_call(&batched)?);
        #[cfg(feature = "jit")]
        {
            let t0 = Instant::now();
            std::hint::black_box(GroupTape::compile_with(&padded, Kernel::Native));
            let us = t0.elapsed().as_secs_f64() * 1e6;
            us_compile = Some(us_compile.map_or(us, |b| b.min(us)));
        }
    }
    let nodes = batched.len().max(1) as f64;
    Ok(WalkBench {
        walk_us_per_step: us_plain,
        walk_us_per_step_1000_nodes: us_padded,
        feedback_nodes_1000: batched.len(),
        feedback_ns_per_node: ns_native / nodes,
        feedback_ns_per_node_batched: ns_batched / nodes,
        feedback_kernel: kernel,
        native_compile_us_1000_nodes: us_compile,
        walk_steps,
        walk_distance: reference.distance,
        walk_distance_1000_nodes: padded_walk.distance,
    })
}

/// Header line of a saved population (`population.jsonl`).
#[derive(Clone, Debug, Serialize, Deserialize)]
struct PopulationHeader {
    format: String,
    version: u32,
    generation: u64,
    horizon: Option<f64>,
    groups: usize,
    /// Fixed tree of each frozen position as an s-expression (`None` = evolved).
    frozen: Vec<Option<String>>,
}

const POPULATION_FORMAT: &str = "evobiped-population";
const POPULATION_VERSION: u32 = 1;

/// Writes the population of the last checkpoint of run folder `run` into folder `to` (module
/// doc), with the run's `config.toml` and `fixed.ctl`.
pub fn save_population(run: &Path, to: &Path) -> Result<()> {
    let ck = Checkpoint::load(&run.join("checkpoint.bin"))?;
    let state = &ck.state;
    let text = |k: usize, t: &Tree| to_sexpr(t, &ck.prims[k]);
    let frozen: Vec<Option<String>> = state
        .frozen
        .iter()
        .enumerate()
        .map(|(k, t)| t.as_ref().map(|t| text(k, t)))
        .collect();
    let header = PopulationHeader {
        format: POPULATION_FORMAT.into(),
        version: POPULATION_VERSION,
        generation: state.generation,
        horizon: state.horizon,
        groups: state.population.len(),
        frozen: frozen.clone(),
    };
    let mut out = serde_json::to_string(&header)? + "\n";
    for g in &state.population {
        let trees: Vec<Option<String>> = g
            .trees
            .iter()
            .enumerate()
            .map(|(k, t)| frozen[k].is_none().then(|| text(k, t)))
            .collect();
        out += &serde_json::to_string(&trees)?;
        out.push('\n');
    }
    std::fs::create_dir_all(to).with_context(|| format!("creating {}", to.display()))?;
    crate::fsutil::write_atomic(&to.join("population.jsonl"), out.as_bytes())?;
    for f in ["config.toml", "fixed.ctl"] {
        let src = run.join(f);
        if src.exists() {
            std::fs::copy(&src, to.join(f))
                .with_context(|| format!("copying {}", src.display()))?;
        }
    }
    Ok(())
}

/// A saved population, ready to evaluate.
pub struct Population {
    /// The walking problem of the run it came from.
    pub problem: WalkProblem,
    /// The groups.
    pub groups: Vec<Group>,
    /// The evaluation horizon of its generation.
    pub horizon: Option<f64>,
    /// Its generation.
    pub generation: u64,
}

/// Reads a population folder written by [`save_population`].
pub fn load_population(dir: &Path) -> Result<Population> {
    let cfg_path = dir.join("config.toml");
    let text = std::fs::read_to_string(&cfg_path)
        .with_context(|| format!("reading {}", cfg_path.display()))?;
    let cfg = RunConfig::parse(&text, &cfg_path.display().to_string(), &[], dir)?;
    let fixed = match &cfg.problem.fixed_from {
        Some(_) => Some(std::fs::read_to_string(dir.join("fixed.ctl"))?),
        None => None,
    };
    let fixed = crate::evolve::parse_fixed(&cfg, fixed.as_deref())?;
    let problem = build_problem(&cfg, fixed.as_ref())?;
    let pop_path = dir.join("population.jsonl");
    let body = std::fs::read_to_string(&pop_path)
        .with_context(|| format!("reading {}", pop_path.display()))?;
    let mut lines = body.lines();
    let header: PopulationHeader = serde_json::from_str(lines.next().unwrap_or_default())
        .with_context(|| format!("{}: header line", pop_path.display()))?;
    if header.format != POPULATION_FORMAT || header.version != POPULATION_VERSION {
        bail!(
            "{}: not a version {POPULATION_VERSION} population file",
            pop_path.display()
        );
    }
    // Every function: the frozen networks (from a controller file) may use functions the
    // evolved positions' sets lack; the variables are the same.
    let prims: Vec<PrimitiveSet> = problem
        .primitive_sets()
        .iter()
        .map(|p| PrimitiveSet::new(p.var_names.to_vec(), gp_core::Func::ALL.to_vec(), None))
        .collect();
    let opts = ParseOptions::default();
    let parse = |k: usize, s: &str, line: usize| -> Result<Tree> {
        let p = prims
            .get(k)
            .ok_or_else(|| anyhow!("{}:{line}: too many trees", pop_path.display()))?;
        parse_with(s, p, &opts).map_err(|e| anyhow!("{}:{line}: tree {k}: {e}", pop_path.display()))
    };
    let mut groups = Vec::with_capacity(header.groups);
    for (i, line) in lines.enumerate() {
        let trees: Vec<Option<String>> = serde_json::from_str(line)
            .with_context(|| format!("{}:{}", pop_path.display(), i + 2))?;
        let trees = trees
            .iter()
            .enumerate()
            .map(
                |(k, t)| match (t, header.frozen.get(k).and_then(Option::as_ref)) {
                    (Some(s), _) | (None, Some(s)) => parse(k, s, i + 2),
                    (None, None) => bail!("{}:{}: tree {k} missing", pop_path.display(), i + 2),
                },
            )
            .collect::<Result<Vec<_>>>()?;
        groups.push(Group::new(trees));
    }
    Ok(Population {
        problem,
        groups,
        horizon: header.horizon,
        generation: header.generation,
    })
}

/// Result of [`bench_population`]: one thread, best of the repetitions.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct PopulationBench {
    /// The folder's name.
    pub name: String,
    /// Generation of the population.
    pub generation: u64,
    /// Groups evaluated per repetition.
    pub groups: usize,
    /// Walks per second on one core.
    pub walks_per_s: f64,
    /// Mean simulated steps per walk.
    pub steps_per_walk: f64,
    /// Wall-clock per simulated step, microseconds.
    pub us_per_step: f64,
    /// Sum of the fitnesses (a check that two builds walked the same walks; NaN counts 0).
    pub fitness_sum: f64,
}

/// Evaluates the first `limit` groups (all when `None`) of the population in `dir` at its
/// horizon on the calling thread, `reps` times; the fastest repetition counts.
pub fn bench_population(dir: &Path, limit: Option<usize>, reps: usize) -> Result<PopulationBench> {
    let pop = load_population(dir)?;
    let n = limit.unwrap_or(usize::MAX).min(pop.groups.len());
    let groups = &pop.groups[..n];
    let dt = pop.problem.config().dt;
    let (mut best, mut steps, mut fitness_sum) = (f64::INFINITY, 0.0, 0.0);
    for _ in 0..reps.max(1) {
        let t0 = Instant::now();
        let mut s = 0.0;
        let mut fit = 0.0;
        for g in groups {
            let e = pop.problem.evaluate_at(g, pop.horizon);
            s += e
                .scores
                .get(biped_sim::walk::score::TIME)
                .copied()
                .unwrap_or(0.0)
                / dt;
            if e.fitness.is_finite() {
                fit += e.fitness;
            }
        }
        best = best.min(t0.elapsed().as_secs_f64());
        steps = s;
        fitness_sum = fit;
    }
    Ok(PopulationBench {
        name: dir
            .file_name()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_default(),
        generation: pop.generation,
        groups: n,
        walks_per_s: n as f64 / best,
        steps_per_walk: steps / n.max(1) as f64,
        us_per_step: best * 1e6 / steps.max(1.0),
        fitness_sum,
    })
}
