//! Command-line arguments and the dispatch to each subcommand.

use crate::fsutil::write_atomic;
use anyhow::{bail, Context, Result};
use biped_sim::mjcf::StateJson;
use biped_sim::{BodyKind, BodyModel, ForwardOptions};
use clap::{Args, Parser, Subcommand};
use std::io::Write;
use std::path::{Path, PathBuf};

/// evobiped: evolve the nervous system of a simulated human walker.
#[derive(Parser, Debug)]
#[command(version, about, propagate_version = true)]
pub struct Cli {
    /// More log output on stderr (-v info, -vv debug); `EVOBIPED_LOG` overrides.
    #[arg(short, long, action = clap::ArgAction::Count, global = true)]
    pub verbose: u8,
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Check a body model and export it (MuJoCo MJCF).
    Model(ModelArgs),
    /// Generalized accelerations for a state given in MuJoCo's conventions, as JSON.
    Forward(ForwardArgs),
    /// Microseconds per step: the body standing with contact, the reference walker's whole
    /// walking step, the feedback per node; or walks per second on saved populations.
    Bench(BenchArgs),
    /// Walk one controller file (.ctl) and print its gait measures; CSV and SVG outputs.
    Simulate(crate::simulate::SimulateArgs),
    /// Evolve the 12 feedback networks on all cores of this machine (see also evobiped-master).
    Evolve(evobiped::evolve::EvolveArgs),
    /// Tune the constants of a fixed-structure controller file with CMA-ES (structure kept).
    Tune(Box<crate::tune::TuneArgs>),
    /// Walk N random generation-0 groups and count the walks whose body diverged.
    Stability(crate::stability::StabilityArgs),
    /// Edit a controller file: set a tail key, rotate the velocity terms, switch terms on.
    Ctl(crate::ctl::CtlArgs),
    /// Push a controller's walk at the pelvis at every phase of the stride and tabulate which
    /// pushes it survives.
    Robustness(crate::robustness::RobustnessArgs),
    /// A run folder's story as one HTML page: fitness, steps, tree sizes, diversity per
    /// generation, the best controller's formulas and its walk; the plots also as SVG files.
    Report(crate::report::ReportArgs),
}

/// Where the body model comes from.
#[derive(Args, Debug)]
struct BodyArgs {
    /// Built-in body.
    #[arg(long, value_enum, default_value = "3d")]
    body: BodyKind,
    /// A body model file (TOML); overrides --body.
    #[arg(long, value_name = "FILE")]
    model: Option<PathBuf>,
}

impl BodyArgs {
    fn load(&self) -> Result<BodyModel> {
        match &self.model {
            Some(path) => Ok(BodyModel::from_toml_file(path)?),
            None => Ok(self.body.model()),
        }
    }
}

#[derive(Args, Debug)]
struct ModelArgs {
    #[command(flatten)]
    body: BodyArgs,
    /// Write the model as MuJoCo MJCF to FILE (`-` for standard output).
    #[arg(long, value_name = "FILE")]
    mjcf: Option<PathBuf>,
    /// With --mjcf: the foot contact points as collision spheres on a floor plane, contact on
    /// (for timing MuJoCo's step with contacts; the plain export keeps them as named sites).
    #[arg(long, requires = "mjcf")]
    contacts: bool,
}

#[derive(Args, Debug)]
struct ForwardArgs {
    #[command(flatten)]
    body: BodyArgs,
    /// State file: `{"qpos": [nq], "qvel": [nv], "qfrc": [nv]}` in MuJoCo's conventions; a
    /// missing `qfrc` means no applied forces (zeros).
    #[arg(long, value_name = "FILE", required_unless_present = "batch")]
    state: Option<PathBuf>,
    /// Read one state object per line on standard input and print one result line each.
    #[arg(long, conflicts_with = "state")]
    batch: bool,
    /// Leave out ground contact forces.
    #[arg(long)]
    no_contact: bool,
    /// Leave out passive joint moments (ligaments, damping).
    #[arg(long)]
    no_passive: bool,
}

#[derive(Args, Debug)]
struct BenchArgs {
    #[command(flatten)]
    body: BodyArgs,
    /// Simulation steps to time (100 to 10 000 000).
    #[arg(long, default_value_t = 20_000, value_parser = clap::value_parser!(u64).range(100..=10_000_000))]
    steps: u64,
    /// Print the report as one JSON object.
    #[arg(long)]
    json: bool,
    /// Only the body step (`bench_standing`), not the walks of the reference walker.
    #[arg(long)]
    body_only: bool,
    /// Instead of the step timings: walks per second on one core on the saved population in
    /// DIR (repeatable; see `scripts/bench_populations.sh`).
    #[arg(long, value_name = "DIR", conflicts_with = "save_population")]
    population: Vec<PathBuf>,
    /// With --population: evaluate only the first N groups of each.
    #[arg(long, value_name = "N", requires = "population")]
    limit: Option<usize>,
    /// With --population: repetitions (the fastest counts).
    #[arg(long, value_name = "N", default_value_t = 3, requires = "population")]
    reps: usize,
    /// Save the population of run folder RUN's last checkpoint into folder --to (for
    /// --population), then exit.
    #[arg(long, value_name = "RUN", requires = "to")]
    save_population: Option<PathBuf>,
    /// Destination of --save-population.
    #[arg(long, value_name = "DIR", requires = "save_population")]
    to: Option<PathBuf>,
}

/// Run the parsed command line.
pub fn run(cli: Cli) -> Result<()> {
    match cli.command {
        Command::Model(a) => model(a),
        Command::Forward(a) => forward(a),
        Command::Bench(a) => bench(a),
        Command::Simulate(a) => crate::simulate::simulate(a),
        Command::Evolve(a) => evobiped::evolve::run_local(&a),
        Command::Tune(a) => crate::tune::run(*a),
        Command::Stability(a) => crate::stability::run(a),
        Command::Ctl(a) => crate::ctl::run(a),
        Command::Robustness(a) => crate::robustness::run(a),
        Command::Report(a) => crate::report::run(a),
    }
}

fn model(args: ModelArgs) -> Result<()> {
    let model = args.body.load()?;
    if let Err(e) = biped_sim::walk::Walker::with_body(model.clone()) {
        eprintln!("warning: {}: the body cannot be walked: {e}", model.name);
    }
    let opts = biped_sim::mjcf::MjcfOptions {
        contacts: args.contacts,
    };
    match &args.mjcf {
        Some(path) if path == Path::new("-") => {
            emit(&biped_sim::mjcf::to_mjcf_with(&model, opts))?;
        }
        Some(path) => {
            write_atomic(path, biped_sim::mjcf::to_mjcf_with(&model, opts).as_bytes())?;
            eprintln!("wrote {}", path.display());
        }
        None => {
            emit(&format!(
                "{}\n",
                serde_json::to_string_pretty(&summary(&model))?
            ))?;
        }
    }
    Ok(())
}

/// What `evobiped model` prints without an export option: enough to check a model file.
fn summary(model: &BodyModel) -> serde_json::Value {
    let segments: Vec<_> = model
        .segments
        .iter()
        .map(|s| {
            serde_json::json!({
                "name": s.name,
                "parent": s.parent.map(|p| model.segments[p].name.clone()),
                "mass_kg": s.mass,
                "length_m": s.length,
                "dofs": model.dofs[s.dofs.clone()].iter().map(|d| d.name.clone()).collect::<Vec<_>>(),
            })
        })
        .collect();
    serde_json::json!({
        "name": model.name,
        "description": model.description,
        "root": format!("{:?}", model.root),
        "nq": model.nq(),
        "nv": model.nv(),
        "total_mass_kg": model.total_mass(),
        "contact_points": model.contact_points.len(),
        "segments": segments,
    })
}

fn forward(args: ForwardArgs) -> Result<()> {
    let model = args.body.load()?;
    let opts = ForwardOptions {
        contact: !args.no_contact,
        passive: !args.no_passive,
    };
    if args.batch {
        let stdin = std::io::stdin();
        let stdout = std::io::stdout();
        biped_sim::forward_batch_json(&model, stdin.lock(), stdout.lock(), opts)
            .context("forward --batch: reading standard input or writing standard output")?;
        return Ok(());
    }
    let Some(path) = args.state else {
        bail!("--state FILE or --batch is required");
    };
    let text = std::fs::read_to_string(&path)
        .with_context(|| format!("{}: cannot read state file", path.display()))?;
    let state = StateJson::from_json(&text)
        .map_err(|e| anyhow::anyhow!("{}: invalid state file: {e}", path.display()))?;
    let qfrc = state.qfrc.unwrap_or_else(|| vec![0.0; model.nv()]);
    let qacc = biped_sim::forward_mujoco_convention(&model, &state.qpos, &state.qvel, &qfrc, opts)
        .with_context(|| {
            format!(
                "{}: state does not fit model {}",
                path.display(),
                model.name
            )
        })?;
    emit(&format!("{}\n", serde_json::json!({ "qacc": qacc })))?;
    Ok(())
}

/// `evobiped bench --json`: the body step's report with the walk figures beside it.
#[derive(serde::Serialize)]
struct FullReport {
    #[serde(flatten)]
    body: biped_sim::BenchReport,
    #[serde(flatten)]
    walk: Option<evobiped::bench::WalkBench>,
}

fn bench(args: BenchArgs) -> Result<()> {
    if let (Some(run), Some(to)) = (&args.save_population, &args.to) {
        evobiped::bench::save_population(run, to)?;
        eprintln!("wrote {}", to.join("population.jsonl").display());
        return Ok(());
    }
    if !args.population.is_empty() {
        let mut text = String::new();
        for dir in &args.population {
            let r = evobiped::bench::bench_population(dir, args.limit, args.reps)?;
            text += &if args.json {
                serde_json::to_string(&r)?
            } else {
                format!(
                    "{} (generation {}, {} groups): {:.1} walks/s on one core, {:.0} steps per walk, {:.3} us per step",
                    r.name, r.generation, r.groups, r.walks_per_s, r.steps_per_walk, r.us_per_step
                )
            };
            text.push('\n');
        }
        return emit(&text);
    }
    let model = args.body.load()?;
    let report = biped_sim::bench_standing(&model, args.steps as usize);
    if let Some(step) = &report.failed_step {
        bail!(
            "{}: the simulation failed ({step}); the timings of a diverged run mean nothing, check the model's masses, inertias and geometry",
            model.name
        );
    }
    let walk = if args.body_only {
        None
    } else {
        Some(evobiped::bench::bench_walks(args.steps as usize)?)
    };
    if args.json {
        let full = FullReport { body: report, walk };
        emit(&format!("{}\n", serde_json::to_string(&full)?))?;
    } else {
        let mut text = format!(
            "{} ({} DOF, dt {} ms, {} steps)\n  full step with contact: {:.3} us\n  \
             same step, contact off: {:.3} us\n  plain kinematics + ABA: {:.3} us\n  \
             ratio full / ABA: {:.2}\n  vertical GRF / weight at the end: {:.4}\n",
            report.model,
            report.nv,
            report.dt * 1e3,
            report.steps,
            report.us_per_step,
            report.us_per_step_no_contact,
            report.us_per_aba,
            report.ratio_to_aba,
            report.grf_over_weight
        );
        for (stage, us) in &report.stages_us {
            text.push_str(&format!("    {stage:<12} {us:.3} us\n"));
        }
        if let Some(w) = &walk {
            text.push_str(&format!(
                "reference-3d walk ({} steps, {:.3} m)\n  whole walking step: {:.3} us\n  \
                 with a {}-node group: {:.3} us\n  feedback: {:.3} ns per node ({}; batched \
                 {:.3})\n",
                w.walk_steps,
                w.walk_distance,
                w.walk_us_per_step,
                w.feedback_nodes_1000,
                w.walk_us_per_step_1000_nodes,
                w.feedback_ns_per_node,
                w.feedback_kernel,
                w.feedback_ns_per_node_batched
            ));
            if let Some(us) = w.native_compile_us_1000_nodes {
                text.push_str(&format!("  native compile of that group: {us:.0} us\n"));
            }
        }
        emit(&text)?;
    }
    Ok(())
}

/// Write to standard output; a closed pipe (`evobiped model | head`) ends the output quietly
/// instead of panicking as `print!` does.
pub(crate) fn emit(text: &str) -> Result<()> {
    let mut out = std::io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(()),
        other => other.context("writing standard output"),
    }
}
