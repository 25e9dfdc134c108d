//! `evobiped simulate`: walk one controller file and report the gait measures, optionally with
//! a CSV trajectory, an SVG filmstrip and the motion for other tools at `--fps` frames per
//! second (`--bvh` for Blender, `--qpos` for MuJoCo with `evobiped model --mjcf`,
//! `--positions`, the segment positions both are checked against; [`controller::MotionRecorder`]).
//!
//! Order of precedence for the walk settings: `WalkConfig`'s defaults, then the controller
//! file's `[walk]` table, then `--seconds` / `--stop-after-steps`. Output files are built in
//! memory and written atomically after the walk, so a failure leaves no partial file.

use crate::cli::emit;
use crate::fsutil::write_atomic;
use crate::viewer::{page, Viewer, ViewerRecorder};
use anyhow::{Context, Result};
use biped_sim::{Recorder, WalkConfig, WalkResult, Walker};
use clap::Args;
use controller::{Controller, CsvRecorder, MotionRecorder, SvgRecorder, TapeFeedback};
use std::path::{Path, PathBuf};
use std::time::Instant;

/// Default of `--fps`: 100 frames per second, a whole number of 0.5 ms steps per frame.
pub const DEFAULT_FPS: f64 = 100.0;

/// Which built-in walker to simulate (biped-sim's one body enum).
pub use biped_sim::BodyKind as WalkerBody;

/// What a command walks: the walker it starts from (the body model file `model`, TOML, with
/// the walker's defaults, if given; else the built-in `body`), that walker's name for reports,
/// and the controller file read against its sensors. A bad model or controller file is an
/// error naming the file.
pub fn load_walker_and_controller(
    controller: &Path,
    model: Option<&Path>,
    body: WalkerBody,
) -> Result<(Walker, String, Controller)> {
    let (base, name) = match model {
        Some(path) => {
            let body = biped_sim::BodyModel::from_toml_file(path)?;
            let w = Walker::with_body(body)
                .map_err(anyhow::Error::msg)
                .with_context(|| format!("{}: building the walker", path.display()))?;
            (w, path.display().to_string())
        }
        None => (Walker::builtin(body), body.name().to_string()),
    };
    let ctl = controller::read_ctl(controller, base.sensor_names(), base.num_oscillators())?;
    Ok((base, name, ctl))
}

/// Arguments of `evobiped simulate` (kept here, next to their only user, so the shared
/// `cli.rs` only names them).
#[derive(Args, Debug)]
pub struct SimulateArgs {
    /// Controller file (`.ctl`): networks f0 ... f22 as s-expressions, optional [neural] /
    /// [muscles] / [initial] / [walk] TOML tail.
    #[arg(long, value_name = "FILE")]
    controller: PathBuf,
    /// Built-in walker.
    #[arg(long, value_enum, default_value = "3d")]
    body: WalkerBody,
    /// A body model file (TOML) instead of the built-in body (default muscles and network), as
    /// `evobiped tune --model`; for trying model changes before they become the defaults.
    #[arg(long, value_name = "FILE")]
    model: Option<PathBuf>,
    /// Time limit, s (overrides the file's [walk] seconds; default 20).
    #[arg(long, value_name = "S")]
    seconds: Option<f64>,
    /// Stop after this many steps, 0 = never (overrides the file's [walk]; default 8, the
    /// paper's termination criterion).
    #[arg(long, value_name = "N")]
    stop_after_steps: Option<u32>,
    /// Time step, s (overrides the file's [walk] dt; default 0.0005): a gait must not depend
    /// on the integrator's error, so try 0.00025.
    #[arg(long, value_name = "S")]
    dt: Option<f64>,
    /// The body's integrator (overrides the file's [walk] integrator; default euler).
    #[arg(long, value_enum)]
    integrator: Option<biped_sim::Integrator>,
    /// Print the measures as one JSON object.
    #[arg(long)]
    json: bool,
    /// Write the trajectory as CSV to FILE.
    #[arg(long, value_name = "FILE")]
    csv: Option<PathBuf>,
    /// Seconds between CSV rows (0 = every 0.5 ms step).
    #[arg(long, value_name = "S", default_value_t = 0.01)]
    csv_interval: f64,
    /// Write a filmstrip of stick figures (side and front view) as SVG to FILE.
    #[arg(long, value_name = "FILE")]
    svg: Option<PathBuf>,
    /// Seconds between figures of the filmstrip (at most 40 figures are drawn; longer walks
    /// use every second, third, ... pose).
    #[arg(long, value_name = "S", default_value_t = 0.25)]
    svg_interval: f64,
    /// Write the motion as BVH to FILE (for Blender's importer: Y-up, centimetres, one joint
    /// per segment, the root's position and yaw-pitch-roll, every other joint's hinges in its
    /// own order then its unused axes at 0, degrees; sampled at --fps).
    #[arg(long, value_name = "FILE")]
    bvh: Option<PathBuf>,
    /// Write the trajectory in MuJoCo's qpos order for `evobiped model --mjcf` (same --body or
    /// --model) as CSV to FILE: `time` then one column per qpos entry (a free root's
    /// `root_x root_y root_z root_qw root_qx root_qy root_qz`, then the joints by name);
    /// replay it with scripts/replay_mujoco.py. Sampled at --fps.
    #[arg(long, value_name = "FILE")]
    qpos: Option<PathBuf>,
    /// Write every segment's world position (m; the joint centre, MuJoCo's body xpos) as CSV
    /// to FILE: `time` then `<segment>_x,_y,_z`; sampled at --fps, the frames of --bvh and
    /// --qpos.
    #[arg(long, value_name = "FILE")]
    positions: Option<PathBuf>,
    /// Frames per second of --bvh, --qpos and --positions (default 100; at most 1 / dt). Frame
    /// k is the state at k / fps s (the first step at or after it when 1 / fps is not a
    /// multiple of the time step); the walk's final state ends the motion.
    #[arg(long, value_name = "N", allow_hyphen_values = true)]
    fps: Option<f64>,
    /// Write the walk as one self-contained HTML page to FILE (opens from disk, no network):
    /// the body in 3D with the ground, the feet's ground reaction forces, a following camera,
    /// play / pause / scrub / speed; beside it hip, knee and ankle angles, the ground reaction
    /// force, the neuron outputs and the muscle activations over the gait cycle. Sampled at
    /// --fps (default 60 for the page alone; with --bvh, --qpos or --positions theirs).
    #[arg(long, value_name = "FILE")]
    html: Option<PathBuf>,
    /// A push, added to the file's [walk] pushes (repeatable): the keys of a `[[walk.pushes]]`
    /// entry as a TOML inline table, e.g. `segment = "pelvis", direction = [1, 0, 0],
    /// magnitude_n = 50, duration_s = 0.1, start_s = 2.0` (or `start = { heel_strike = 3,
    /// phase = 0.25 }` instead of `start_s`).
    #[arg(long, value_name = "SPEC")]
    push: Vec<String>,
    /// Walk on a slope of this many percent (positive uphill; overrides the file's [walk.ground]
    /// slope_percent; default 0).
    #[arg(long, value_name = "PERCENT", allow_hyphen_values = true)]
    slope: Option<f64>,
    /// A step up (positive) or down (negative) in the ground of this many cm, at
    /// --step-distance-m (overrides the file's [walk.ground] step_height_cm).
    #[arg(long, value_name = "CM", allow_hyphen_values = true)]
    step_height_cm: Option<f64>,
    /// Where the step is, m ahead of the start (overrides the file's [walk.ground]
    /// step_distance_m; at least 0.5 with a step).
    #[arg(long, value_name = "M")]
    step_distance_m: Option<f64>,
    /// Walk without the file's balance aid (`[walk.assist]`, as a run with a fading aid writes
    /// into `best.ctl` before its horizon reaches the full walk): the unaided walk.
    #[arg(long)]
    unaided: bool,
}

/// A `--push` value: the keys of one `[[walk.pushes]]` entry, with or without the braces.
pub fn parse_push(spec: &str) -> Result<biped_sim::walk::Push> {
    let inner = spec.trim();
    let inner = inner
        .strip_prefix('{')
        .and_then(|s| s.strip_suffix('}'))
        .unwrap_or(inner);
    #[derive(serde::Deserialize)]
    struct One {
        push: biped_sim::walk::Push,
    }
    toml::from_str::<One>(&format!("push = {{ {inner} }}"))
        .map(|one| one.push)
        .map_err(|e| {
            anyhow::anyhow!(
                "--push {:?}: {}",
                biped_sim::model::cut(spec, 80),
                biped_sim::model::cut(e.message().trim(), 300)
            )
        })
}

/// All recorders behind the simulator's single recorder slot.
struct Both {
    csv: Option<CsvRecorder>,
    svg: Option<SvgRecorder>,
    /// Sees every step (its own grid picks the frames).
    motion: Option<MotionRecorder>,
    /// Sees every step, as `motion`.
    viewer: Option<ViewerRecorder>,
    /// The smaller interval; each recorder is only fed at its own pace.
    interval: f64,
    next_csv: f64,
    next_svg: f64,
}

impl Recorder for Both {
    fn interval(&self) -> f64 {
        self.interval
    }

    fn record(&mut self, frame: &biped_sim::Frame<'_>) {
        // Tolerance for the accumulated frame times of the simulator.
        const EPS: f64 = 1e-9;
        if let Some(c) = self.csv.as_mut() {
            if frame.time >= self.next_csv - EPS {
                c.record(frame);
                self.next_csv += c.interval().max(0.0);
            }
        }
        if let Some(s) = self.svg.as_mut() {
            if frame.time >= self.next_svg - EPS {
                s.record(frame);
                self.next_svg += s.interval().max(0.0);
            }
        }
        if let Some(m) = self.motion.as_mut() {
            m.offer(frame);
        }
        if let Some(v) = self.viewer.as_mut() {
            v.offer(frame);
        }
    }
}

/// Run `evobiped simulate`.
pub fn simulate(args: SimulateArgs) -> Result<()> {
    // Outputs are checked before the walk, not after it.
    let rates = check_outputs(&args)?;
    let (base, body_name, ctl) =
        load_walker_and_controller(&args.controller, args.model.as_deref(), args.body)?;
    let over = controller::Overrides {
        seconds: args.seconds,
        stop_after_steps: args.stop_after_steps,
        dt: args.dt,
        integrator: args.integrator,
        ..controller::Overrides::default()
    };
    let (walker, params) = controller::resolve(&base, ctl.tail.as_ref(), &over)?;
    let cfg = walk_settings(&args, params.walk, &walker, &rates)?;
    if args.bvh.is_some() {
        // Checked before the walk: a body BVH cannot describe is an error, not a lost walk.
        biped_sim::BvhSkeleton::new(walker.body())
            .map_err(|e| anyhow::anyhow!("--bvh: the body {body_name}: {e}"))?;
    }

    let mut rec = Both::for_args(&args, &rates);
    let recording =
        rec.csv.is_some() || rec.svg.is_some() || rec.motion.is_some() || rec.viewer.is_some();
    let mut fb = TapeFeedback::new(&ctl.networks);
    let t0 = Instant::now();
    let result = biped_sim::simulate(
        &walker,
        &cfg,
        &mut fb,
        if recording {
            Some(&mut rec as &mut dyn Recorder)
        } else {
            None
        },
    );
    let wall = t0.elapsed().as_secs_f64();
    write_outputs(&args, &mut rec, &walker, &body_name, &result)?;
    if args.json {
        emit(&json_line(&ctl.origin, &body_name, &cfg, &result, wall)?)
    } else {
        emit(&report(&ctl.origin, &body_name, &cfg, &result, wall))
    }
}

/// The frame rates the recorders sample at, as the options ask.
struct Rates {
    /// `--bvh`, `--qpos` or `--positions` is given.
    motion_wanted: bool,
    /// Frames per second of the motion files.
    fps: f64,
    /// Frames per second of the `--html` page.
    html_fps: f64,
}

/// The output options checked before the walk: intervals and rates in range, every output
/// path writable.
fn check_outputs(args: &SimulateArgs) -> Result<Rates> {
    for (name, v) in [
        ("--csv-interval", args.csv_interval),
        ("--svg-interval", args.svg_interval),
    ] {
        if !(v.is_finite() && v >= 0.0) {
            anyhow::bail!("{name}: must be a number >= 0 s, got {v}");
        }
    }
    if args.svg_interval == 0.0 && args.svg.is_some() {
        anyhow::bail!("--svg-interval: must be positive (a figure per 0.5 ms step is unreadable)");
    }
    let motion_wanted = args.bvh.is_some() || args.qpos.is_some() || args.positions.is_some();
    if let Some(fps) = args.fps {
        if !(fps.is_finite() && fps > 0.0) {
            anyhow::bail!("--fps: must be a positive number of frames per second, got {fps}");
        }
        if !motion_wanted && args.html.is_none() {
            anyhow::bail!("--fps: only with --bvh, --qpos, --positions or --html");
        }
    }
    for (flag, p) in [
        ("--csv", &args.csv),
        ("--svg", &args.svg),
        ("--bvh", &args.bvh),
        ("--qpos", &args.qpos),
        ("--positions", &args.positions),
        ("--html", &args.html),
    ] {
        if let Some(p) = p {
            crate::fsutil::check_writable(p, flag)?;
        }
    }
    Ok(Rates {
        motion_wanted,
        fps: args.fps.unwrap_or(DEFAULT_FPS),
        html_fps: args.fps.unwrap_or(crate::viewer::DEFAULT_FPS),
    })
}

/// The walk settings of the file's tail with the command line's pushes and ground, checked
/// against the body and against the frame rates asked for.
fn walk_settings(
    args: &SimulateArgs,
    mut cfg: WalkConfig,
    walker: &Walker,
    rates: &Rates,
) -> Result<WalkConfig> {
    for spec in &args.push {
        cfg.pushes.push(parse_push(spec)?);
    }
    if let Some(h) = args.step_height_cm {
        cfg.ground.step_height_cm = h;
    }
    if let Some(d) = args.step_distance_m {
        cfg.ground.step_distance_m = d;
    }
    if let Some(s) = args.slope {
        cfg.ground.slope_percent = s;
    }
    if args.unaided {
        cfg.assist = biped_sim::walk::Assist::default();
    }
    cfg.validate_for(walker.body()).map_err(|e| {
        anyhow::anyhow!(
            "walk settings (--seconds, --dt, --push, --slope, --step-height-cm, \
             --step-distance-m or the file's [walk]): {e}"
        )
    })?;
    // The highest frame rate any output samples at.
    let top_fps = [
        rates.motion_wanted.then_some(rates.fps),
        args.html.is_some().then_some(rates.html_fps),
    ]
    .into_iter()
    .flatten()
    .fold(0.0, f64::max);
    if top_fps * cfg.dt > 1.0 + 1e-9 {
        anyhow::bail!(
            "--fps: at most one frame per time step, 1 / dt = {} frames per second, got {top_fps}",
            1.0 / cfg.dt
        );
    }
    Ok(cfg)
}

impl Both {
    /// The recorders the output options ask for.
    fn for_args(args: &SimulateArgs, rates: &Rates) -> Both {
        Both {
            csv: args
                .csv
                .as_ref()
                .map(|_| CsvRecorder::new(args.csv_interval)),
            svg: args
                .svg
                .as_ref()
                .map(|_| SvgRecorder::new(args.svg_interval)),
            motion: rates.motion_wanted.then(|| MotionRecorder::new(rates.fps)),
            viewer: args
                .html
                .as_ref()
                .map(|_| ViewerRecorder::new(rates.html_fps)),
            interval: match (&args.csv, &args.svg) {
                _ if rates.motion_wanted || args.html.is_some() => 0.0,
                (Some(_), Some(_)) => args.csv_interval.min(args.svg_interval),
                (Some(_), None) => args.csv_interval,
                _ => args.svg_interval,
            },
            next_csv: 0.0,
            next_svg: 0.0,
        }
    }
}

/// Write the files the recorders filled (each atomically).
fn write_outputs(
    args: &SimulateArgs,
    rec: &mut Both,
    walker: &Walker,
    body_name: &str,
    result: &WalkResult,
) -> Result<()> {
    if let (Some(path), Some(c)) = (&args.csv, rec.csv.take()) {
        write_atomic(path, c.into_string().as_bytes())?;
    }
    if let Some(m) = &rec.motion {
        let body = walker.body();
        if let Some(path) = &args.bvh {
            let text = m
                .bvh(body)
                .map_err(|e| anyhow::anyhow!("--bvh: the body {body_name}: {e}"))?;
            write_atomic(path, text.as_bytes())?;
        }
        if let Some(path) = &args.qpos {
            write_atomic(path, m.qpos_csv(body).as_bytes())?;
        }
        if let Some(path) = &args.positions {
            write_atomic(path, m.positions_csv(body).as_bytes())?;
        }
    }
    if let (Some(path), Some(v)) = (&args.html, &rec.viewer) {
        let title = format!("{} ({body_name})", file_name(&args.controller));
        let viewer = Viewer::new(walker, v, result, &title);
        write_atomic(
            path,
            page(&viewer, &title, &walk_summary(result)).as_bytes(),
        )?;
    }
    if let (Some(path), Some(s)) = (&args.svg, rec.svg.as_mut()) {
        s.style.max_figures = 40;
        let title = format!(
            "{} ({body_name}): {:.2} m, {} steps in {:.2} s, {}",
            file_name(&args.controller),
            result.distance,
            result.steps,
            result.time,
            result.end
        );
        write_atomic(path, s.render(&title).as_bytes())?;
    }
    Ok(())
}

/// `--json`: the walk's result with the controller, body, limits and wall time, one line.
fn json_line(
    origin: &str,
    body_name: &str,
    cfg: &WalkConfig,
    result: &WalkResult,
    wall: f64,
) -> Result<String> {
    let mut v = serde_json::to_value(result).context("encoding the result")?;
    if let Some(obj) = v.as_object_mut() {
        obj.insert("controller".into(), origin.into());
        obj.insert("body".into(), body_name.into());
        obj.insert("seconds_limit".into(), cfg.seconds.into());
        obj.insert("wall_time_s".into(), wall.into());
        if !cfg.ground.is_flat() {
            obj.insert(
                "ground".into(),
                serde_json::to_value(cfg.ground).expect("the ground serialises"),
            );
        }
        if cfg.assist.is_on() {
            obj.insert(
                "assist".into(),
                serde_json::to_value(cfg.assist).expect("the assist serialises"),
            );
        }
    }
    Ok(format!("{v}\n"))
}

/// One line for a viewer's caption: how the walk went.
pub fn walk_summary(r: &WalkResult) -> String {
    format!(
        "{:.2} m, {} steps in {:.2} s ({:.2} m/s, cadence {:.0} steps/min, stride {:.2} m); {}",
        r.distance, r.steps, r.time, r.speed, r.cadence, r.stride_length, r.end
    )
}

pub fn file_name(p: &std::path::Path) -> String {
    p.file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| p.display().to_string())
}

/// The human-readable report: one measure per line, units spelt out.
fn report(origin: &str, body: &str, cfg: &WalkConfig, r: &WalkResult, wall: f64) -> String {
    let mut s = format!(
        "controller      {origin} ({body} walker, limit {} s, stop after {} steps)\n",
        cfg.seconds,
        if cfg.stop_after_steps == 0 {
            "no".to_string()
        } else {
            cfg.stop_after_steps.to_string()
        }
    );
    let fall = r
        .time_to_fall
        .map(|t| format!("{t:.3} s"))
        .unwrap_or_else(|| "did not fall".into());
    let lines = [
        ("end", r.end.to_string()),
        ("distance", format!("{:.3} m", r.distance)),
        ("steps", r.steps.to_string()),
        ("fitness", format!("{:.3}", r.fitness)),
        ("time", format!("{:.3} s", r.time)),
        ("fell", format!("{} ({fall})", r.fell)),
        ("speed", format!("{:.3} m/s", r.speed)),
        ("cadence", format!("{:.1} steps/min", r.cadence)),
        ("stride length", format!("{:.3} m", r.stride_length)),
        ("stride period", format!("{:.3} s", r.stride_period)),
        ("step width", format!("{:.3} m", r.step_width)),
        (
            "trunk lean",
            format!(
                "{:.3} rad mean, {:.3} rad largest (from the vertical)",
                r.trunk_lean_mean, r.trunk_lean_max
            ),
        ),
        (
            "energy",
            format!(
                "{:.1} J (cost of transport {:.3})",
                r.energy, r.cost_of_transport
            ),
        ),
        (
            "wall time",
            format!(
                "{wall:.3} s ({:.1} x real time)",
                if wall > 0.0 { r.time / wall } else { 0.0 }
            ),
        ),
    ];
    for (k, v) in lines {
        s.push_str(&format!("{k:<15} {v}\n"));
    }
    if !cfg.ground.is_level() {
        s.push_str(&format!(
            "{:<15} slope {} % (the distance is along it)\n",
            "ground", cfg.ground.slope_percent
        ));
    }
    if cfg.ground.step_height_cm != 0.0 {
        s.push_str(&format!(
            "{:<15} step {} {} cm at {} m\n",
            "ground",
            if cfg.ground.step_height_cm > 0.0 {
                "up"
            } else {
                "down"
            },
            cfg.ground.step_height_cm.abs(),
            cfg.ground.step_distance_m
        ));
    }
    for p in &r.pushes {
        let start = p
            .start_s
            .map_or("never (the walk ended first)".to_string(), |t| {
                format!("at {t:.4} s")
            });
        let [x, y, z] = p.direction;
        s.push_str(&format!(
            "{:<15} {} N on the {} along ({x:.3}, {y:.3}, {z:.3}) for {:.4} s ({:.3} N s), {start}\n",
            "push", p.magnitude_n, p.segment, p.duration_s, p.impulse_ns
        ));
    }
    if cfg.assist.is_on() {
        let a = cfg.assist;
        s.push_str(&format!(
            "{:<15} AIDED walk: the file's [walk] assist holds the pelvis (roll {} N m/rad, {} N m \
             s/rad; yaw {} N m/rad, {} N m s/rad)",
            "assist", a.roll, a.roll_damping, a.yaw, a.yaw_damping
        ));
        if a.joints != 0.0 || a.joints_damping != 0.0 {
            s.push_str(&format!(
                ", the lateral hinges ({} N m/rad, {} N m s/rad)",
                a.joints, a.joints_damping
            ));
        }
        if a.pitch != 0.0 || a.pitch_damping != 0.0 {
            s.push_str(&format!(
                ", the trunk's pitch ({} N m/rad, {} N m s/rad)",
                a.pitch, a.pitch_damping
            ));
        }
        s.push('\n');
    }
    s
}
