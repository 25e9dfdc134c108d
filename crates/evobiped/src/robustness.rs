//! `evobiped robustness`: how a controller copes with pushes. Every push is a pulse at the
//! pelvis's centre of mass, forward (+x), backward (-x) and, for the 3D body, sideways (+y, to
//! the left), of 0, 25, ..., 150 N for 0.1 s, starting at phases 0, 0.125, ..., 0.875 of the
//! right foot's stride after its `--heel-strike`-th heel strike (`biped_sim::walk::push`). A
//! walk survives if it does not fall (nor diverge) within 10 s after its push ends; a walk that
//! falls before its push starts has not survived it either (`start_s` is then null).
//!
//! Then the file's walk (no step stop rule) on slopes of -10 % to +10 % (`biped_sim::walk::
//! ground`), its distance along the slope and whether it fell; and on flat ground with a step up
//! or down of 1-5 cm (`--steps`) at 2 m, its distance and whether it fell.
//!
//! The walks are the controller file's own (its tail's `[walk]`, with no step stop rule and a
//! time limit long enough for the push and the 10 s after it); they run in parallel on a rayon
//! pool, each deterministic, so the table does not depend on the thread count.

use crate::cli::emit;
use crate::simulate::{load_walker_and_controller, WalkerBody};
use anyhow::{Context, Result};
use biped_sim::walk::{walk_step, Ground, PhaseStart, Push, WalkConfig, WalkData, Walker};
use clap::Args;
use controller::{Controller, TapeFeedback};
use rayon::prelude::*;
use serde::Serialize;
use std::path::PathBuf;

/// Arguments of `evobiped robustness`.
#[derive(Args, Debug)]
pub struct RobustnessArgs {
    /// Controller file (`.ctl`).
    #[arg(long, value_name = "FILE")]
    controller: PathBuf,
    /// Built-in walker.
    #[arg(long, value_enum, default_value = "3d")]
    body: WalkerBody,
    /// The right foot's heel strike the push phases count from (1 = the first; at least 2).
    #[arg(long, value_name = "N", default_value_t = 3)]
    heel_strike: u32,
    /// Push magnitudes, N (default 0, 25, ..., 150).
    #[arg(long, value_name = "N,...", value_delimiter = ',', default_values_t = MAGNITUDES)]
    magnitudes: Vec<f64>,
    /// Phases of the right stride, in [0, 1) (default 0, 0.125, ..., 0.875).
    #[arg(long, value_name = "X,...", value_delimiter = ',', default_values_t = PHASES)]
    phases: Vec<f64>,
    /// Slopes, percent (default -10, -7.5, ..., 10).
    #[arg(long, value_name = "S,...", value_delimiter = ',', allow_hyphen_values = true, default_values_t = SLOPES)]
    slopes: Vec<f64>,
    /// Step heights, cm, positive up (default -5, ..., -1, 1, ..., 5), each 2 m ahead.
    #[arg(long, value_name = "CM,...", value_delimiter = ',', allow_hyphen_values = true, default_values_t = STEPS)]
    steps: Vec<f64>,
    /// Worker threads (default: all cores).
    #[arg(long, value_name = "N")]
    threads: Option<usize>,
    /// Print the table as one JSON object.
    #[arg(long)]
    json: bool,
}

/// Push directions: name and world direction.
const DIRECTIONS: [(&str, [f64; 3]); 3] = [
    ("forward", [1.0, 0.0, 0.0]),
    ("backward", [-1.0, 0.0, 0.0]),
    ("sideways", [0.0, 1.0, 0.0]),
];
/// Push magnitudes, N.
const MAGNITUDES: [f64; 7] = [0.0, 25.0, 50.0, 75.0, 100.0, 125.0, 150.0];
/// Push duration, s.
const DURATION_S: f64 = 0.1;
/// Push phases (fractions of the right stride).
const PHASES: [f64; 8] = [0.0, 0.125, 0.25, 0.375, 0.5, 0.625, 0.75, 0.875];
/// Slopes walked, percent.
const SLOPES: [f64; 9] = [-10.0, -7.5, -5.0, -2.5, 0.0, 2.5, 5.0, 7.5, 10.0];
/// Step heights walked, cm.
const STEPS: [f64; 10] = [-5.0, -4.0, -3.0, -2.0, -1.0, 1.0, 2.0, 3.0, 4.0, 5.0];

/// Where the step is, m ahead of the start (the reference walkers reach it in their second
/// second, at full speed).
pub const STEP_DISTANCE_M: f64 = 2.0;

/// Time after a push's end the walker must not fall in, s.
const SURVIVE_S: f64 = 10.0;
/// A push not started by this time is given up (the walker never reached its heel strike), s.
const GIVE_UP_S: f64 = 30.0;

/// One push of the table and its outcome.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct PushCase {
    /// `forward`, `backward` or `sideways`.
    pub direction: &'static str,
    /// Force, N.
    pub magnitude_n: f64,
    /// Duration, s.
    pub duration_s: f64,
    /// Phase of the right stride.
    pub phase: f64,
    /// No fall within 10 s after the push.
    pub survived: bool,
    /// When the push started, s (null if the walk ended first).
    pub start_s: Option<f64>,
    /// Why the walk ended (`time_limit` for a survivor).
    pub end: String,
}

/// One slope and the walk on it.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SlopeCase {
    /// Slope, percent (positive uphill).
    pub slope_percent: f64,
    /// Distance walked along the slope, m.
    pub distance_m: f64,
    /// Whether the walk ended in a fall (or diverged).
    pub fell: bool,
}

/// One step and the walk over it.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct StepCase {
    /// Step height, cm (positive up).
    pub height_cm: f64,
    /// Distance walked, m (horizontal).
    pub distance_m: f64,
    /// Whether the walk ended in a fall (or diverged).
    pub fell: bool,
}

/// The report (`--json`).
#[derive(Clone, Debug, Serialize)]
pub struct Report {
    /// Every push, directions, then magnitudes, then phases.
    pub pushes: Vec<PushCase>,
    /// Every slope, in order.
    pub slopes: Vec<SlopeCase>,
    /// Every step, in order.
    pub steps: Vec<StepCase>,
}

/// The ground with a slope of `slope_percent` or a step of `step_cm` at [`STEP_DISTANCE_M`].
fn ground(slope_percent: f64, step_cm: f64) -> Ground {
    Ground {
        slope_percent,
        step_height_cm: step_cm,
        step_distance_m: if step_cm != 0.0 { STEP_DISTANCE_M } else { 0.0 },
    }
}

/// Walks the file's walk (no step stop rule) on `ground`: the distance and whether it fell.
fn walk_ground(
    walker: &Walker,
    base: &WalkConfig,
    ctl: &Controller,
    ground: Ground,
) -> (f64, bool) {
    let cfg = WalkConfig {
        stop_after_steps: 0,
        ground,
        ..base.clone()
    };
    let mut fb = TapeFeedback::new(&ctl.networks);
    let r = biped_sim::simulate(walker, &cfg, &mut fb, None);
    (r.distance, r.fell || r.diverged)
}

/// Walks one push: the file's walk with `push` added, until 10 s after the push ends.
fn walk_push(
    walker: &Walker,
    base: &WalkConfig,
    ctl: &Controller,
    push: Push,
) -> (bool, Option<f64>, String) {
    let cfg = WalkConfig {
        seconds: GIVE_UP_S + push.duration_s + SURVIVE_S,
        stop_after_steps: 0,
        pushes: vec![push],
        ..base.clone()
    };
    let mut fb = TapeFeedback::new(&ctl.networks);
    let mut data = WalkData::new(walker, &cfg);
    let mut survived = false;
    while walk_step(walker, &cfg, &mut data, &mut fb).is_running() {
        match data.pushes_end(&cfg) {
            Some(end) if data.time() >= end + SURVIVE_S => {
                survived = true;
                break;
            }
            None if data.time() >= GIVE_UP_S => break,
            _ => {}
        }
    }
    let r = data.result(walker, &cfg);
    let start = r.pushes[0].start_s;
    (survived, start, r.end.reason().to_string())
}

/// The pushes of the table for `body`, in report order.
fn cases(args: &RobustnessArgs) -> Vec<(&'static str, Push, f64)> {
    let dirs = match args.body {
        WalkerBody::Planar => &DIRECTIONS[..2],
        _ => &DIRECTIONS[..],
    };
    let mut out = Vec::new();
    for (name, direction) in dirs {
        for &magnitude_n in &args.magnitudes {
            for &phase in &args.phases {
                let push = Push {
                    segment: "pelvis".into(),
                    direction: *direction,
                    magnitude_n,
                    duration_s: DURATION_S,
                    start_s: None,
                    start: Some(PhaseStart {
                        heel_strike: args.heel_strike,
                        phase,
                    }),
                };
                out.push((*name, push, phase));
            }
        }
    }
    out
}

/// Run `evobiped robustness`.
pub fn run(args: RobustnessArgs) -> Result<()> {
    if args.heel_strike < 2 {
        anyhow::bail!(
            "--heel-strike: must be >= 2 (a phase needs the previous stride), got {}",
            args.heel_strike
        );
    }
    if args.magnitudes.is_empty() || args.phases.is_empty() {
        anyhow::bail!("--magnitudes and --phases: give at least one value each");
    }
    let (base, _, ctl) = load_walker_and_controller(&args.controller, None, args.body)?;
    let (walker, params) =
        controller::resolve(&base, ctl.tail.as_ref(), &controller::Overrides::default())?;
    let cases = cases(&args);
    for (_, push, _) in &cases {
        let probe = WalkConfig {
            pushes: vec![push.clone()],
            ..params.walk.clone()
        };
        probe
            .validate_for(walker.body())
            .map_err(|e| anyhow::anyhow!("--magnitudes, --phases or the file's [walk]: {e}"))?;
    }
    let grounds = args.slopes.iter().map(|&s| ("--slopes", ground(s, 0.0)));
    for (flag, g) in grounds.chain(args.steps.iter().map(|&h| ("--steps", ground(0.0, h)))) {
        let probe = WalkConfig {
            ground: g,
            ..params.walk.clone()
        };
        probe
            .validate()
            .map_err(|e| anyhow::anyhow!("{flag}: {e}"))?;
    }
    let mut pool = rayon::ThreadPoolBuilder::new();
    if let Some(n) = args.threads {
        pool = pool.num_threads(n);
    }
    let pool = pool.build().context("cannot start the thread pool")?;
    let pushes: Vec<PushCase> = pool.install(|| {
        cases
            .into_par_iter()
            .map(|(direction, push, phase)| {
                let (magnitude_n, duration_s) = (push.magnitude_n, push.duration_s);
                let (survived, start_s, end) = walk_push(&walker, &params.walk, &ctl, push);
                PushCase {
                    direction,
                    magnitude_n,
                    duration_s,
                    phase,
                    survived,
                    start_s,
                    end,
                }
            })
            .collect()
    });
    let slopes: Vec<SlopeCase> = pool.install(|| {
        args.slopes
            .par_iter()
            .map(|&slope_percent| {
                let g = ground(slope_percent, 0.0);
                let (distance_m, fell) = walk_ground(&walker, &params.walk, &ctl, g);
                SlopeCase {
                    slope_percent,
                    distance_m,
                    fell,
                }
            })
            .collect()
    });
    let steps: Vec<StepCase> = pool.install(|| {
        args.steps
            .par_iter()
            .map(|&height_cm| {
                let g = ground(0.0, height_cm);
                let (distance_m, fell) = walk_ground(&walker, &params.walk, &ctl, g);
                StepCase {
                    height_cm,
                    distance_m,
                    fell,
                }
            })
            .collect()
    });
    let report = Report {
        pushes,
        slopes,
        steps,
    };
    if args.json {
        emit(&format!("{}\n", serde_json::to_string(&report)?))
    } else {
        emit(&table(&ctl.origin, args.body.name(), &args.phases, &report))
    }
}

/// The text table: a row per direction and magnitude, a column per phase (`ok` survived,
/// `FELL` did not), then per direction the last magnitude (in the order given) up to which
/// every push was survived at every phase.
fn table(origin: &str, body: &str, phases: &[f64], r: &Report) -> String {
    let mut s = format!(
        "pushes at the pelvis for {DURATION_S} s, {origin} ({body} walker); survived = no fall \
         within {SURVIVE_S} s after the push\n{:<9} {:>5}  phase:",
        "direction", "N"
    );
    for p in phases {
        s.push_str(&format!(" {p:>5}"));
    }
    s.push('\n');
    for row in r.pushes.chunks(phases.len()) {
        s.push_str(&format!(
            "{:<9} {:>5}        ",
            row[0].direction, row[0].magnitude_n
        ));
        for c in row {
            s.push_str(&format!(" {:>5}", if c.survived { "ok" } else { "FELL" }));
        }
        s.push('\n');
    }
    for (name, _) in DIRECTIONS {
        let rows: Vec<&[PushCase]> = r
            .pushes
            .chunks(phases.len())
            .filter(|row| row[0].direction == name)
            .collect();
        if rows.is_empty() {
            continue;
        }
        let best = rows
            .iter()
            .take_while(|row| row.iter().all(|c| c.survived))
            .last()
            .map_or("none (not even 0 N)".to_string(), |row| {
                format!("{} N", row[0].magnitude_n)
            });
        s.push_str(&format!("{name:<9} survives at every phase up to {best}\n"));
    }
    s.push_str("\nslope %   distance m  fell\n");
    for c in &r.slopes {
        s.push_str(&format!(
            "{:>7} {:>12.3}  {}\n",
            c.slope_percent, c.distance_m, c.fell
        ));
    }
    s.push_str(&format!(
        "\nstep cm (at {STEP_DISTANCE_M} m)   distance m  fell\n"
    ));
    for c in &r.steps {
        s.push_str(&format!(
            "{:>7}            {:>12.3}  {}\n",
            c.height_cm, c.distance_m, c.fell
        ));
    }
    s
}
