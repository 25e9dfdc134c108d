//! The experiment configuration of an evolution run: one TOML file with four tables.
//!
//! ```toml
//! [run]       # seed, jobs in flight per MPI worker
//! [problem]   # body, ERC range, which networks evolve and where the fixed ones come from
//! [gp]        # gp_core::GpConfig (Table 2 defaults)
//! [walk]      # biped_sim::walk::WalkConfig (simulated seconds, stop after 8 steps, fitness)
//! ```
//!
//! Every table and key is optional (missing ones take their defaults) and every unknown one is
//! an error naming it. `--set key=value` overrides any key before parsing, with dotted keys
//! into the TOML (`--set gp.population_size=50`, `--set walk.seconds=5`,
//! `--set problem.body=planar`), as lil-gp's `-p name=value`; the value is read as a TOML
//! value, and as a string if it is not one.
//!
//! The *resolved* configuration ([`RunConfig::to_toml`]) is canonical TOML: the run folder
//! keeps it, the MPI master broadcasts it, and [`RunConfig::hash`] of it lets a worker prove
//! it parsed the same settings.

use anyhow::{anyhow, bail, Context, Result};
use biped_sim::walk::{WalkConfig, Walker};
use gp_core::GpConfig;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// The main-job default (`evobiped evolve` without `--config`): configs/quick.toml.
pub const QUICK_TOML: &str = include_str!("../../../configs/quick.toml");

/// The folder the built-in configuration's relative paths resolve against: no real folder, so
/// its `fixed_from = "reference.ctl"` reads [`REFERENCE_CTL`], the copy built into the binary
/// (`evobiped evolve` with no `--config` works from any directory).
pub const BUILTIN_DIR: &str = "/built-in/configs";

/// `configs/reference.ctl`, the fixed controller of the built-in configuration.
pub const REFERENCE_CTL: &str = include_str!("../../../configs/reference.ctl");

/// Oscillators (networks) of both built-in walkers: `f0` ... `f22`.
pub const OSCILLATORS: usize = 12;

/// Names of the four tables.
const SECTIONS: [&str; 4] = ["run", "problem", "gp", "walk"];

/// `[run]`: settings of the run itself (not of the GP or the walk).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct RunSection {
    /// Run seed; every random choice derives from it. Default 1. `--seed` overrides.
    pub seed: u64,
    /// Jobs kept in flight per MPI worker, so none idles on a round trip. Default 2. Does not
    /// change results.
    pub jobs_per_worker: usize,
}

impl Default for RunSection {
    fn default() -> Self {
        RunSection {
            seed: 1,
            jobs_per_worker: 2,
        }
    }
}

/// Which built-in body the walker uses (`"3d"` or `"planar"`; the one enum of biped-sim).
pub use biped_sim::BodyKind as Body;

/// `[problem]`: what is evolved.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ProblemSection {
    /// Built-in body, `"3d"` (default) or `"planar"`.
    pub body: Body,
    /// Range of the ephemeral random constants, `[low, high]`. Default `[-1.0, 1.0]`.
    #[serde(deserialize_with = "biped_sim::exact::array")]
    pub erc_range: [f64; 2],
    /// Controller file the fixed (not evolved) networks come from; relative paths are relative
    /// to the config file's folder. Required when `evolve` is given.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub fixed_from: Option<PathBuf>,
    /// Networks that evolve, by controller name (`"f0"` = the waist oscillator's, ... `"f22"`);
    /// the others are taken from `fixed_from` and frozen. Default: all twelve evolve.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub evolve: Option<Vec<String>>,
    /// Weight of the ephemeral-random-constant terminal when a terminal is drawn, relative to
    /// each sensor's 1. Default 1 (the paper: all terminals equally likely, so about one leaf
    /// in 117 is a constant).
    pub erc_weight: f64,
    /// Let the GP draw the trunk's world orientation `r5x r5y r5z dr5x dr5y dr5z` (the paper's
    /// `r_5`, which its own GP had) as terminals. Default false: the paper's Table 3 set (116
    /// sensors and the constant); controller files may read `r5` either way.
    pub trunk_terminals: bool,
    /// A walk that diverged gets NaN fitness and ranks below every walk that did not, whatever
    /// the objective. Default true.
    pub diverged_last: bool,
    /// Symmetric oscillators: each left/right pair of oscillators shares one evolved tree,
    /// the partner's network being it mirrored (`controller::mirror`: left and right sensors
    /// swapped, lateral terms sign-flipped, the output negated where the oscillator table says
    /// so), so a group holds 7 trees instead of 12. `best.ctl` writes all twelve networks out.
    /// Not with `evolve` (fixed networks). Default false.
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub symmetric: bool,
    /// Give weight 0 to the sensors that read 0 on this body whatever the motion
    /// (`controller::problem::constant_sensors`: axes without a DOF, and on the planar body every
    /// lateral measure), so the GP never draws them; adaptive terminal selection would
    /// otherwise reward trees that multiply by them (an output of 0 is a safe one). Default
    /// false (the paper's terminal set, every sensor drawn).
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub exclude_constant_sensors: bool,
    /// Extra fitness cases (`[[problem.cases]]`), each a variant of the configured walk (case
    /// 0): every group is walked on case 0 and on each of these, every walk an evaluation job
    /// counted in `walks_total`; `gp.selection = { method = "lexicase" }` selects parents over
    /// the per-case fitness, the other methods (and the best group, `best.ctl`, the statistics
    /// and the stop rule) use case 0's. Default none.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub cases: Vec<CaseSection>,
    /// A growing horizon: the walk's time limit starts at `start` and grows by `step` (up to
    /// `walk.seconds`) after every generation whose best walk did not fall. Off by default.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub horizon: Option<HorizonSection>,
    /// Walker parameters evolved within the run (`controller::evolved`), each a gene of every
    /// group next to its networks: `evolved_params = [{ path = "initial.lateral_speed", min =
    /// -0.3, max = 0.3 }, { path = "neural.oscillators.9.w+neural.oscillators.10.w", min =
    /// 0.5, max = 2.5 }]` (`+` ties numbers to one gene). The paths are the tuner's
    /// (`initial.*`, `neural.*`); `best.ctl`'s tail writes the values. Default none: the
    /// walker's parameters are the model's defaults (or `fixed_from`'s tail).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub evolved_params: Vec<EvolvedParamSection>,
    /// Inter-oscillator connections of the walker (`[[problem.connections]]`, each `{ from, to,
    /// weight }`: `weight * y_from` added to neuron `to`'s input; neuron `2k` is oscillator k's
    /// flexor, `2k + 1` its extensor), replacing the built-in walker's (none) or `fixed_from`'s
    /// tail's. With an `evolved_params` gene on `neural.connections.K.weight` a connection's
    /// structure is given and its weight evolved. Default none: the model's defaults.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub connections: Vec<biped_sim::neural::Connection>,
}

impl ProblemSection {
    /// `walker` with `connections` in place of its own (unchanged when there are none); a
    /// neuron out of range or a weight that is not finite is refused, naming the entry.
    pub fn with_connections(&self, walker: Walker) -> Result<Walker> {
        if self.connections.is_empty() {
            return Ok(walker);
        }
        let (body, muscles, mut neural, initial) = walker.into_parts();
        neural.connections = self.connections.clone();
        Walker::new(body, muscles, neural, initial)
            .map_err(|e| anyhow!("invalid configuration: `problem.connections`: {e}"))
    }
}

/// One `problem.evolved_params` entry: the numbers a gene sets and its range.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EvolvedParamSection {
    /// Dotted path of a walker parameter, or several joined by `+` (one value for all).
    pub path: String,
    /// Smallest value.
    pub min: f64,
    /// Largest value.
    pub max: f64,
}

impl EvolvedParamSection {
    /// The gene this entry describes.
    pub fn gene(&self) -> controller::EvolvedParam {
        controller::EvolvedParam {
            paths: self.path.split('+').map(|p| p.trim().to_string()).collect(),
            min: self.min,
            max: self.max,
        }
    }
}

/// One `[[problem.cases]]` entry: how this fitness case differs from the configured walk.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct CaseSection {
    /// Initial forward speed of the body, m/s (the walker's `[initial] forward_speed`); default
    /// the configured one.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub forward_speed: Option<f64>,
    /// The pushes of this case's walk, in place of `walk.pushes` (the same keys as
    /// `[[walk.pushes]]`); default the configured ones.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub pushes: Option<Vec<biped_sim::walk::Push>>,
    /// The body's time step of this case's walk, s (`walk.dt`); default the configured one.
    /// With `gp.case_fitness = "min"` a gait must walk at both steps: it cannot be a transient
    /// fitted to one discretisation (issue 14).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub dt: Option<f64>,
    /// The body's integrator of this case's walk (`walk.integrator`, `"euler"` or `"rk4"`);
    /// default the configured one.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub integrator: Option<biped_sim::state::Integrator>,
}

impl CaseSection {
    /// The configured walk `walk` as this case changes it.
    pub fn walk(&self, walk: &WalkConfig) -> WalkConfig {
        let mut w = walk.clone();
        if let Some(p) = &self.pushes {
            w.pushes = p.clone();
        }
        if let Some(dt) = self.dt {
            w.dt = dt;
        }
        if let Some(i) = self.integrator {
            w.integrator = i;
        }
        w
    }
}

/// `[problem.horizon]`: the growing walk horizon (a curriculum, as the tuner's 5-8-12-16-20 s
/// stages). The current horizon is part of the engine state, so `--resume` restores it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct HorizonSection {
    /// First horizon, s. Default 4.
    pub start: f64,
    /// Growth after a generation whose best walk reached the horizon (did not fall), s.
    /// Default 4.
    pub step: f64,
    /// The horizon grows only when that best walk also moved at this mean speed or faster,
    /// m/s: a walker that stands still to the horizon does not lengthen it. Default 0 (any).
    #[serde(skip_serializing_if = "is_zero")]
    pub min_speed: f64,
    /// A balance aid that fades as the horizon grows (`controller::HorizonAssist`): full at
    /// `start`, none at the walk's full `seconds`; the walks at full length are unaided. Off
    /// (all zero) by default; `[walk] assist` must then be off.
    #[serde(skip_serializing_if = "assist_is_off")]
    pub assist: biped_sim::walk::Assist,
}

fn assist_is_off(a: &biped_sim::walk::Assist) -> bool {
    !a.is_on()
}

impl HorizonSection {
    /// The fading aid, when the section has one.
    pub fn aid(&self) -> Option<controller::HorizonAssist> {
        self.assist.is_on().then_some(controller::HorizonAssist {
            assist: self.assist,
            start: self.start,
        })
    }

    fn validate(&self, walk: &WalkConfig) -> Result<()> {
        if !(self.start.is_finite() && self.start > 0.0) {
            bail!(
                "invalid configuration: `problem.horizon.start` must be positive, got {}",
                self.start
            );
        }
        if !(self.step.is_finite() && self.step >= 0.0) {
            bail!(
                "invalid configuration: `problem.horizon.step` must be >= 0, got {}",
                self.step
            );
        }
        if !(self.min_speed.is_finite() && self.min_speed >= 0.0) {
            bail!(
                "invalid configuration: `problem.horizon.min_speed` must be a speed >= 0 (m/s), got {}",
                self.min_speed
            );
        }
        if self.assist.is_on() {
            // The walk's own check of the aid's gains, reported under this section's key.
            let probe = WalkConfig {
                assist: self.assist,
                ..walk.clone()
            };
            if let Err(e) = probe.validate() {
                bail!("invalid configuration: `problem.horizon.{e}`");
            }
            if walk.assist.is_on() {
                bail!("invalid configuration: `problem.horizon.assist` replaces `walk.assist` (a fading aid and a fixed one); turn `walk.assist` off");
            }
        }
        Ok(())
    }
}

fn is_zero(v: &f64) -> bool {
    *v == 0.0
}

impl Default for HorizonSection {
    fn default() -> Self {
        HorizonSection {
            start: 4.0,
            step: 4.0,
            min_speed: 0.0,
            assist: biped_sim::walk::Assist::default(),
        }
    }
}

impl Default for ProblemSection {
    fn default() -> Self {
        ProblemSection {
            body: Body::ThreeD,
            erc_range: [-1.0, 1.0],
            fixed_from: None,
            evolve: None,
            erc_weight: 1.0,
            trunk_terminals: false,
            diverged_last: true,
            symmetric: false,
            exclude_constant_sensors: false,
            cases: Vec::new(),
            horizon: None,
            evolved_params: Vec::new(),
            connections: Vec::new(),
        }
    }
}

/// A whole experiment.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields, default)]
pub struct RunConfig {
    /// `[run]`.
    pub run: RunSection,
    /// `[problem]`.
    pub problem: ProblemSection,
    /// `[gp]`.
    pub gp: GpConfig,
    /// `[walk]`.
    pub walk: WalkConfig,
}

/// Parse a network name `fN` (N even, below 2 x positions) into its position `N / 2`.
pub fn network_position(name: &str, positions: usize) -> Option<usize> {
    let n: usize = name.strip_prefix('f')?.parse().ok()?;
    (n % 2 == 0 && n / 2 < positions && name == format!("f{n}")).then_some(n / 2)
}

/// `text` cut to at most `max` characters for an error message (`...` marks the cut).
pub use biped_sim::model::cut;

/// Most dot-separated parts a `--set` key may have.
const MAX_SET_LEVELS: usize = 8;

/// Apply one `key=value` override to a TOML table.
fn apply_set(table: &mut toml::Table, assignment: &str) -> Result<()> {
    let (key, value) = assignment
        .split_once('=')
        .ok_or_else(|| anyhow!("--set {}: expected key=value", cut(assignment, 80)))?;
    let value = value.trim();
    // Messages name the key: a long one is cut (the checks below only use the parts).
    let full_key = key.trim();
    let key = cut(full_key, 80);
    if assignment.contains(['\n', '\r']) {
        bail!(
            "--set {}: a value must be one line (it contains a line break; give each key its own --set)",
            cut(assignment.lines().next().unwrap_or(""), 80)
        );
    }
    let parts: Vec<&str> = full_key.split('.').collect();
    if parts.len() < 2 || parts.iter().any(|p| p.is_empty()) {
        bail!(
            "--set {key}: expected a dotted key `section.name` with section one of {}",
            SECTIONS.join(", ")
        );
    }
    // The deepest real key is three levels (`gp.memetic.sweep`); thousands of levels would
    // nest tables thousands deep, and reading or dropping them overflows the stack.
    if parts.len() > MAX_SET_LEVELS {
        bail!(
            "--set {key}: {} levels; a key has at most {MAX_SET_LEVELS} (`section.name`, `section.table.name`)",
            parts.len()
        );
    }
    if !SECTIONS.contains(&parts[0]) {
        bail!(
            "--set {key}: unknown section `{}` (known: {})",
            cut(parts[0], 40),
            SECTIONS.join(", ")
        );
    }
    let parsed = toml::from_str::<toml::Table>(&format!("v = {value}"))
        .ok()
        .and_then(|mut t| t.remove("v"));
    let digits = value.strip_prefix(['-', '+']).unwrap_or(value);
    if parsed.is_none() && !digits.is_empty() && digits.chars().all(|c| c.is_ascii_digit()) {
        bail!(
            "--set {key}={}: out of range (integers are 64-bit: -9223372036854775808 to 9223372036854775807)",
            cut(value, 40)
        );
    }
    let parsed = parsed.unwrap_or_else(|| toml::Value::String(value.to_string()));
    let mut here = table;
    for p in &parts[..parts.len() - 1] {
        let entry = here
            .entry(p.to_string())
            .or_insert_with(|| toml::Value::Table(toml::Table::new()));
        here = entry
            .as_table_mut()
            .ok_or_else(|| anyhow!("--set {key}: `{}` is not a table", cut(p, 40)))?;
    }
    here.insert(parts[parts.len() - 1].to_string(), parsed);
    Ok(())
}

/// What key `k` of `T` takes, for an error message: the type and default value and, for a
/// choice (an enum, or a table tagged by one), the choices serde lists.
/// Choices already in `message` are not repeated.
fn expected<T: for<'de> Deserialize<'de> + Default + Serialize>(k: &str, message: &str) -> String {
    let Some(default) = toml::Value::try_from(T::default())
        .ok()
        .and_then(|v| v.get(k).cloned())
    else {
        return String::new();
    };
    let ty = match &default {
        toml::Value::Integer(_) => "an integer",
        toml::Value::Float(_) => "a number",
        toml::Value::Boolean(_) => "true or false",
        toml::Value::String(_) => "a string",
        toml::Value::Array(_) => "an array",
        toml::Value::Table(_) => "a table",
        toml::Value::Datetime(_) => "a date",
    };
    // Deserialize an impossible choice to make serde list the possible ones.
    let probe = |v: toml::Value| -> Option<String> {
        let mut one = toml::Table::new();
        one.insert(k.to_string(), v);
        let msg = T::deserialize(toml::Value::Table(one))
            .err()?
            .message()
            .to_string();
        let i = msg.find("expected")?;
        Some(msg[i..].trim().to_string())
    };
    let choices = match &default {
        toml::Value::String(_) => probe(toml::Value::String("?".into())),
        toml::Value::Table(t) => t.iter().find_map(|(f, v)| {
            v.is_str()
                .then(|| {
                    let mut tag = toml::Table::new();
                    tag.insert(f.clone(), toml::Value::String("?".into()));
                    probe(toml::Value::Table(tag)).map(|c| format!("`{f}` {c}"))
                })
                .flatten()
        }),
        _ => None,
    };
    let shown = cut(&default.to_string(), 120);
    match choices {
        Some(c) if !message.contains(c.trim_start_matches(|ch| ch != 'e')) => {
            format!(" (expected {ty}; {c}; default `{k} = {shown}`)")
        }
        _ => format!(" (expected {ty}, e.g. the default `{k} = {shown}`)"),
    }
}

fn section<T: for<'de> Deserialize<'de> + Default + Serialize>(
    table: &mut toml::Table,
    name: &str,
) -> Result<T> {
    match table.remove(name) {
        None => Ok(T::default()),
        Some(toml::Value::Table(t)) => T::deserialize(toml::Value::Table(t.clone())).map_err(|e| {
            // Name the key: the first one that fails on its own (every key has a default).
            let key = t.iter().find_map(|(k, v)| {
                let mut one = toml::Table::new();
                one.insert(k.clone(), v.clone());
                T::deserialize(toml::Value::Table(one))
                    .is_err()
                    .then_some(k)
            });
            match key {
                Some(k) => anyhow!(
                    "`{name}.{}`: {}{}",
                    cut(k, 80),
                    cut(e.message().trim(), 300),
                    expected::<T>(k, e.message())
                ),
                None => anyhow!("[{name}]: {}", cut(e.message().trim(), 300)),
            }
        }),
        Some(_) => bail!("`{name}` must be a table [{name}]"),
    }
}

impl RunConfig {
    /// Parse TOML `text` (named `origin` in errors) with `--set` overrides; relative paths
    /// resolve against `base_dir`. The result is validated.
    pub fn parse(text: &str, origin: &str, sets: &[String], base_dir: &Path) -> Result<RunConfig> {
        let mut table: toml::Table = toml::from_str(text).map_err(|e| {
            // toml echoes the offending line: cut long ones.
            let msg: Vec<String> = e.to_string().lines().map(|l| cut(l, 200)).collect();
            anyhow!("{origin}: invalid TOML: {}", msg.join("\n"))
        })?;
        for s in sets {
            apply_set(&mut table, s)?;
        }
        let from = if sets.is_empty() {
            origin.to_string()
        } else {
            let shown: Vec<String> = sets.iter().map(|s| cut(s, 80)).collect();
            format!("{origin} with --set {}", cut(&shown.join(" "), 300))
        };
        let mut cfg = RunConfig {
            run: section(&mut table, "run").with_context(|| from.clone())?,
            problem: section(&mut table, "problem").with_context(|| from.clone())?,
            gp: section(&mut table, "gp").with_context(|| from.clone())?,
            walk: section(&mut table, "walk").with_context(|| from.clone())?,
        };
        if let Some(name) = table.keys().next() {
            bail!(
                "{from}: unknown key or table `{}` (known tables: {})",
                cut(name, 80),
                SECTIONS.join(", ")
            );
        }
        if let Some(p) = &cfg.problem.fixed_from {
            // Made absolute, so the resolved configuration means the same file wherever it is
            // read again (the run folder on --resume, an MPI worker's working directory).
            let joined = base_dir.join(p);
            let abs = std::path::absolute(&joined).with_context(|| {
                format!(
                    "{from}: `problem.fixed_from` {}: bad path",
                    joined.display()
                )
            })?;
            cfg.problem.fixed_from = Some(abs);
        }
        cfg.validate().with_context(|| from.clone())?;
        // A restart horizon beyond the walk means the whole walk: the growing horizon stops at
        // `walk.seconds`, so a longer one would never be reached and every attempt would
        // restart (a config's 12 s rule walked with `--set walk.seconds=0.1`, for one).
        if let Some(h) = cfg.gp.restart.as_mut().and_then(|r| r.horizon.as_mut()) {
            *h = h.min(cfg.walk.seconds);
        }
        Ok(cfg)
    }

    /// Read a config file (see [`RunConfig::parse`]). A file without a single key (empty, only
    /// comments or empty tables) is an error: it would silently mean the cluster-sized defaults.
    pub fn load(path: &Path, sets: &[String]) -> Result<RunConfig> {
        let text = std::fs::read_to_string(path)
            .with_context(|| format!("{}: cannot read config file", path.display()))?;
        if let Ok(table) = toml::from_str::<toml::Table>(&text) {
            fn keys(t: &toml::Table) -> usize {
                t.values()
                    .map(|v| match v {
                        toml::Value::Table(t) => keys(t),
                        _ => 1,
                    })
                    .sum()
            }
            if keys(&table) == 0 {
                bail!(
                    "{}: the configuration file sets no key (it is empty, or only comments and empty tables); every default would be the paper's 3D run of 1000 groups x 1000 generations. Give the settings you mean, or leave out --config for the built-in configs/quick.toml",
                    path.display()
                );
            }
        }
        let base = path.parent().unwrap_or(Path::new("."));
        RunConfig::parse(&text, &path.display().to_string(), sets, base)
    }

    /// Check every value; errors name the key.
    pub fn validate(&self) -> Result<()> {
        self.gp.validate().map_err(|e| {
            anyhow!(
                "invalid configuration: `gp.{}` {}",
                e.field,
                e.problem.trim()
            )
        })?;
        self.walk
            .validate()
            .map_err(|e| anyhow!("invalid configuration: `walk.{e}`"))?;
        let [lo, hi] = self.problem.erc_range;
        if !(lo.is_finite() && hi.is_finite() && lo < hi) {
            bail!("invalid configuration: `problem.erc_range` must be [low, high] with finite low < high, got [{lo}, {hi}]");
        }
        let w = self.problem.erc_weight;
        if !(w.is_finite() && w >= 0.0) {
            bail!("invalid configuration: `problem.erc_weight` must be a number >= 0, got {w}");
        }
        if let Some(h) = &self.problem.horizon {
            h.validate(&self.walk)?;
        }
        if self.problem.symmetric && self.problem.evolve.is_some() {
            bail!("invalid configuration: `problem.symmetric` evolves every network (one tree per mirror pair); it cannot be combined with `problem.evolve` / `problem.fixed_from`");
        }
        for (i, c) in self.problem.cases.iter().enumerate() {
            if let Some(v) = c.forward_speed {
                if !v.is_finite() {
                    bail!("invalid configuration: `problem.cases[{i}].forward_speed` must be a finite number, got {v}");
                }
            }
            c.walk(&self.walk)
                .validate()
                .map_err(|e| anyhow!("invalid configuration: `problem.cases[{i}]`: `walk.{e}`"))?;
        }
        // The built-in walker with the configured connections, built once: it checks them, and
        // the genes below are checked on it.
        let connected =
            if self.problem.connections.is_empty() && self.problem.evolved_params.is_empty() {
                None
            } else {
                Some(
                    self.problem
                        .with_connections(Walker::builtin(self.problem.body))?,
                )
            };
        if !self.problem.evolved_params.is_empty() {
            let genes: Vec<_> = self
                .problem
                .evolved_params
                .iter()
                .map(|e| e.gene())
                .collect();
            // Against the built-in walker here; with `fixed_from` its tail may add numbers
            // (connections), so the run checks the genes again on the walker it resolves.
            if let (None, Some(walker)) = (&self.problem.fixed_from, &connected) {
                controller::evolved::check(walker, &genes)
                    .map_err(|e| anyhow!("invalid configuration: `problem.evolved_params`: {e}"))?;
            }
            let speed = genes
                .iter()
                .any(|g| g.paths.iter().any(|p| p == "initial.forward_speed"));
            if speed && self.problem.cases.iter().any(|c| c.forward_speed.is_some()) {
                bail!("invalid configuration: `problem.evolved_params` evolves `initial.forward_speed`, which `problem.cases` also sets: a case's start speed would be the gene's; drop one");
            }
        }
        let restart_horizon = self
            .gp
            .restart
            .as_ref()
            .is_some_and(|r| r.horizon.is_some());
        if restart_horizon && self.problem.horizon.is_none() {
            bail!("invalid configuration: `gp.restart` restarts an attempt whose horizon stays below `horizon`: give `[problem.horizon]` (e.g. `horizon = {{ start = 4.0, step = 4.0 }}`), or every attempt would restart");
        }
        if self.gp.case_top.is_some() && self.problem.cases.is_empty() {
            bail!("invalid configuration: `gp.case_top` checks the best groups on the other fitness cases: give `[[problem.cases]]` (e.g. `cases = [{{ dt = 0.00025 }}]`)");
        }
        if let gp_core::Selection::Lexicase { over, .. } = &self.gp.selection {
            if over.is_empty() && self.problem.cases.is_empty() {
                bail!("invalid configuration: `gp.selection` lexicase needs fitness cases (give `[[problem.cases]]`, e.g. other start speeds) or objectives (`over = [\"time\", \"forward_steps\", ...]`)");
            }
            use biped_sim::walk::score::{EVERY_WALK, LOWER_IS_BETTER};
            use gp_core::select::{objective_name, FITNESS_OBJECTIVE};
            for name in over {
                let (base, lower) = objective_name(name);
                if base != FITNESS_OBJECTIVE && !EVERY_WALK.contains(&base) {
                    bail!(
                        "invalid configuration: `gp.selection.over`: unknown objective `{name}` (known: {FITNESS_OBJECTIVE}, {}; `-name` where lower is better)",
                        EVERY_WALK.join(", ")
                    );
                }
                if !lower && LOWER_IS_BETTER.contains(&base) {
                    bail!("invalid configuration: `gp.selection.over`: objectives are maximised and lower `{base}` is better: write `-{base}`");
                }
            }
        }
        if let Some(nc) = &self.gp.niches {
            use biped_sim::walk::score::EVERY_WALK;
            for (field, axis) in [("x", &nc.x), ("y", &nc.y)] {
                if !EVERY_WALK.contains(&axis.score.as_str()) {
                    bail!(
                        "invalid configuration: `gp.niches.{field}.score`: unknown score `{}` (known: {})",
                        axis.score,
                        EVERY_WALK.join(", ")
                    );
                }
                if axis.per_horizon && self.problem.horizon.is_none() {
                    bail!("invalid configuration: `gp.niches.{field}.per_horizon` divides by the horizon: give `[problem.horizon]` (e.g. `horizon = {{ start = 4.0, step = 4.0 }}`), or set it false");
                }
            }
        }
        if self.run.jobs_per_worker < 1 {
            bail!("invalid configuration: `run.jobs_per_worker` must be >= 1");
        }
        match (&self.problem.evolve, &self.problem.fixed_from) {
            (Some(_), None) => bail!(
                "invalid configuration: `problem.evolve` needs `problem.fixed_from` (the controller file the other networks come from)"
            ),
            (None, Some(_)) => bail!(
                "invalid configuration: `problem.fixed_from` is given but `problem.evolve` is not (say which networks evolve, e.g. evolve = [\"f0\"])"
            ),
            (Some(names), Some(_)) => {
                if names.is_empty() {
                    bail!("invalid configuration: `problem.evolve` must name at least one network");
                }
                for (i, n) in names.iter().enumerate() {
                    if names[..i].contains(n) {
                        bail!("invalid configuration: `problem.evolve`: `{n}` is given twice");
                    }
                    if network_position(n, OSCILLATORS).is_none() {
                        bail!(
                            "invalid configuration: `problem.evolve`: `{n}` is not a network name (f0, f2, ... f{})",
                            2 * (OSCILLATORS - 1)
                        );
                    }
                }
            }
            (None, None) => {}
        }
        Ok(())
    }

    /// The canonical TOML text of the resolved configuration.
    pub fn to_toml(&self) -> String {
        toml::to_string(self).expect("a run configuration always serializes")
    }

    /// FNV-1a 64 of the canonical text (with this build's version), for master/worker checks.
    pub fn hash(&self) -> u64 {
        let text = format!("{}\n{}", env!("CARGO_PKG_VERSION"), self.to_toml());
        gp_core::checkpoint::fnv1a64(text.as_bytes())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(text: &str, sets: &[&str]) -> Result<RunConfig> {
        let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
        RunConfig::parse(text, "t.toml", &sets, Path::new("/cfg"))
    }

    fn err(text: &str, sets: &[&str]) -> String {
        format!("{:#}", parse(text, sets).expect_err("should be rejected"))
    }

    /// Found by fuzzing (fuzz/, target runconfig): the `--set` values were echoed whole in
    /// every message, as were long unknown keys and table names.
    #[test]
    fn long_keys_and_sets_are_cut_in_messages() {
        let long = "k".repeat(50_000);
        let set = format!("gp.{long}=1");
        let many: Vec<String> = (0..10_000).map(|i| format!("run.seed={i}")).collect();
        let e = err(
            "[gp]\npopulation_size = 0\n",
            &many.iter().map(|s| s.as_str()).collect::<Vec<_>>(),
        );
        assert!(e.len() < 2_000, "{} characters for 10 000 sets", e.len());
        let bad_section = format!("{long}.x=1");
        for (text, sets) in [
            (
                "[gp]\npopulation_size = 0\n".to_string(),
                vec![set.as_str()],
            ),
            (String::new(), vec![bad_section.as_str()]),
            (String::new(), vec![long.as_str()]),
            (format!("[gp]\n{long} = 1\n"), vec![]),
            (format!("{long} = 1\n"), vec![]),
        ] {
            let e = err(&text, &sets);
            assert!(e.len() < 2_000, "{} characters: {}", e.len(), &e[..300]);
            assert!(e.contains("kkk..."), "{e}");
        }
    }

    /// Found by fuzzing (fuzz/, target runconfig): a `--set` key of 26 000 dotted parts nested
    /// tables 26 000 deep, and reading them overflowed the stack (an abort, not an error).
    #[test]
    fn a_set_key_of_thousands_of_levels_is_an_error() {
        let deep = format!("gp.{}=1", vec!["x"; 100_000].join("."));
        let e = err("", &[&deep]);
        assert!(e.contains("at most 8"), "{}", &e[..300.min(e.len())]);
        // Real keys of three levels still work.
        parse("", &["gp.memetic.groups=2"]).unwrap();
    }

    #[test]
    fn embedded_quick_config_parses_and_round_trips() {
        let c = parse(QUICK_TOML, &[]).unwrap();
        let back = parse(&c.to_toml(), &[]).unwrap();
        assert_eq!(back, c);
        assert_eq!(back.hash(), c.hash());
    }

    #[test]
    fn set_overrides_and_errors_name_the_key() {
        let c = parse(
            "[gp]\npopulation_size = 10\n",
            &["gp.population_size=50", "problem.body=planar", "run.seed=9"],
        )
        .unwrap();
        assert_eq!(c.gp.population_size, 50);
        assert_eq!(c.problem.body, Body::Planar);
        assert_eq!(c.run.seed, 9);
        assert_ne!(c.hash(), parse("", &[]).unwrap().hash());
        assert!(err("", &["gp.populaton=5"]).contains("populaton"));
        assert!(err("", &["gpx.a=5"]).contains("gpx"));
        assert!(err("", &["gp.max_depth"]).contains("key=value"));
        assert!(err("[gp]\nmutation_prob = -0.1\n", &[]).contains("gp.mutation_prob"));
        assert!(err("[gp]\ncrossover_prob = 0.5\n", &[]).contains("gp.crossover_prob"));
        assert!(err("", &["gp.max_depth=0"]).contains("gp.max_depth"));
        assert!(err("[walk]\nsecondz = 3\n", &[]).contains("secondz"));
        assert!(err("[extra]\n", &[]).contains("extra"));
        assert!(err("[gp]\npopulation_size = \"x\"\n", &[]).contains("`gp.population_size`"));
        assert!(err("[problem]\nevolve = [\"f0\"]\n", &[]).contains("fixed_from"));
        assert!(err("[problem]\nerc_range = [1.0, -1.0]\n", &[]).contains("erc_range"));
    }

    #[test]
    fn fixed_from_is_relative_to_the_config_folder() {
        let c = parse(
            "[problem]\nfixed_from = \"ref.ctl\"\nevolve = [\"f0\"]\n",
            &[],
        )
        .unwrap();
        assert_eq!(c.problem.fixed_from.unwrap(), Path::new("/cfg/ref.ctl"));
        // A relative config folder gives an absolute path, so the resolved text means the
        // same file from any folder and re-parses to the same hash (MPI workers check it).
        let text = "[problem]\nfixed_from = \"ref.ctl\"\nevolve = [\"f0\"]\n";
        let c = RunConfig::parse(text, "t.toml", &[], Path::new("configs")).unwrap();
        let p = c.problem.fixed_from.clone().unwrap();
        assert!(
            p.is_absolute() && p.ends_with("configs/ref.ctl"),
            "{}",
            p.display()
        );
        let again = RunConfig::parse(&c.to_toml(), "again", &[], Path::new("elsewhere")).unwrap();
        assert_eq!(again.hash(), c.hash());
    }

    /// The issue-16 configs parse and round trip with their mechanisms on; with the options
    /// off (paper.toml), none of the new keys appears in the resolved configuration, so the
    /// run hashes of existing configurations are unchanged.
    #[test]
    fn scratch_configs_parse_and_new_keys_are_written_only_when_on() {
        for (text, lexicase) in [
            (include_str!("../../../configs/scratch-planar.toml"), false),
            (include_str!("../../../configs/scratch-3d.toml"), false),
            (include_str!("../../../configs/smoke-scratch.toml"), true),
        ] {
            let c = parse(text, &[]).unwrap();
            assert_eq!(parse(&c.to_toml(), &[]).unwrap(), c);
            assert!(c.problem.symmetric && c.problem.fixed_from.is_none());
            assert!(c.problem.exclude_constant_sensors && c.problem.trunk_terminals);
            assert!(c.gp.adaptive_terminals.is_some() && c.gp.memetic.is_some());
            assert_eq!(c.problem.cases.len(), if lexicase { 2 } else { 0 });
            assert_eq!(
                matches!(c.gp.selection, gp_core::Selection::Lexicase { .. }),
                lexicase
            );
        }
        // The options the scratch configs' comments describe work as written there.
        let planar_text = include_str!("../../../configs/scratch-planar.toml");
        for line in [
            "cases = [{ forward_speed = 0.8 }, { forward_speed = 1.2 }]",
            "selection = { method = \"lexicase\" }",
            "cases = [{ dt = 0.00025 }]",
            "case_fitness = \"min\"",
        ] {
            assert!(planar_text.contains(line), "the comment names `{line}`");
        }
        let c = parse(
            planar_text,
            &[
                "problem.cases=[{ forward_speed = 0.8 }, { forward_speed = 1.2 }]",
                "gp.selection={ method = \"lexicase\" }",
            ],
        )
        .unwrap();
        assert_eq!(c.problem.cases.len(), 2);
        assert!(matches!(
            c.gp.selection,
            gp_core::Selection::Lexicase { .. }
        ));
        let c = parse(
            planar_text,
            &[
                "problem.cases=[{ dt = 0.00025 }]",
                "gp.case_fitness=\"min\"",
            ],
        )
        .unwrap();
        assert_eq!(c.problem.cases[0].dt, Some(0.00025));
        assert_eq!(c.gp.case_fitness, gp_core::CaseFitness::Min);
        assert!(c.to_toml().contains("case_fitness"));
        let planar = parse(include_str!("../../../configs/scratch-planar.toml"), &[]).unwrap();
        assert_eq!(planar.gp.max_evaluations, Some(100_000));
        // The planar config restarts an attempt still below 12 s after 40 000 walks; the 3D
        // one has no such rule (restarts did not help there: experiments/scratch-3d-restart).
        assert_eq!(
            planar.gp.restart,
            Some(gp_core::Restart {
                walks: 40_000,
                horizon: Some(12.0),
                score: None,
            })
        );
        let three_d = parse(include_str!("../../../configs/scratch-3d.toml"), &[]).unwrap();
        assert_eq!(three_d.gp.restart, None);
        let paper = parse(include_str!("../../../configs/paper.toml"), &[])
            .unwrap()
            .to_toml();
        for key in [
            "symmetric",
            "cases",
            "adaptive_terminals",
            "max_evaluations",
            "lexicase",
            "restart",
        ] {
            assert!(!paper.contains(key), "{key} in {paper}");
        }
    }

    #[test]
    fn scratch_options_that_cannot_work_are_named() {
        let e = err("[gp]\nselection = { method = \"lexicase\" }\n", &[]);
        assert!(e.contains("lexicase needs fitness cases"), "{e}");
        let e = err("[gp]\nrestart = { walks = 1000, horizon = 8.0 }\n", &[]);
        assert!(
            e.contains("`gp.restart`") && e.contains("[problem.horizon]"),
            "{e}"
        );
        // A restart horizon longer than the walk is the whole walk, as the growing horizon is.
        let text = "[problem]\nhorizon = { start = 4.0, step = 4.0 }\n[gp]\nrestart = { walks = 1000, horizon = 30.0 }\n[walk]\nseconds = 20.0\n";
        let c = parse(text, &[]).unwrap();
        assert_eq!(c.gp.restart.as_ref().and_then(|r| r.horizon), Some(20.0));
        let c = parse(text, &["walk.seconds=0.1"]).unwrap();
        assert_eq!(c.gp.restart.as_ref().and_then(|r| r.horizon), Some(0.1));
        // A score bar alone needs no growing horizon; a rule with neither bar is named.
        let c = parse(
            "[gp]\nrestart = { walks = 1000, score = { name = \"forward_steps\", min = 4.0 } }\n",
            &[],
        )
        .unwrap();
        let bar = c.gp.restart.clone().unwrap().score.unwrap();
        assert_eq!((bar.name.as_str(), bar.min), ("forward_steps", 4.0));
        let e = err("[gp]\nrestart = { walks = 1000 }\n", &[]);
        assert!(
            e.contains("restart") && e.contains("`horizon` or `score`"),
            "{e}"
        );
        assert_eq!(parse(&c.to_toml(), &[]).unwrap(), c);
        let e = err(
            "[gp]\nselection = { method = \"lexicase\", over = [\"time\", \"stepz\"] }\n",
            &[],
        );
        assert!(
            e.contains("gp.selection.over") && e.contains("`stepz`"),
            "{e}"
        );
        let e = err(
            "[gp]\nselection = { method = \"lexicase\", over = [\"time\", \"time\"] }\n",
            &[],
        );
        assert!(e.contains("selection.over") && e.contains("twice"), "{e}");
        let e = err(
            "[gp]\nselection = { method = \"lexicase\", over = [\"time\", \"energy\"] }\n",
            &[],
        );
        assert!(
            e.contains("gp.selection.over") && e.contains("`-energy`"),
            "{e}"
        );
        parse(
            "[gp]\nselection = { method = \"lexicase\", over = [\"time\", \"-energy\"] }\n",
            &[],
        )
        .unwrap();
        // Niches: a grid over two walk scores, names checked, round trip through the file.
        let grid = "niches = { x = { score = \"time\", edges = [0.5, 0.999], per_horizon = true }, y = { score = \"speed\", edges = [0.25, 0.5, 0.8] }, parents = 0.2 }";
        let text = format!("[problem]\nhorizon = {{ start = 4.0, step = 4.0 }}\n[gp]\n{grid}\n");
        let ok = parse(&text, &[]).unwrap();
        let nc = ok.gp.niches.as_ref().unwrap();
        assert_eq!(nc.cells(), 12);
        assert!(nc.x.per_horizon && !nc.y.per_horizon);
        assert_eq!(parse(&ok.to_toml(), &[]).unwrap(), ok);
        let e = err(&text.replace("\"speed\"", "\"sped\""), &[]);
        assert!(
            e.contains("gp.niches.y.score") && e.contains("`sped`"),
            "{e}"
        );
        let e = err(&format!("[gp]\n{grid}\n"), &[]);
        assert!(e.contains("gp.niches.x.per_horizon"), "{e}");
        let e = err(&text.replace("[0.5, 0.999]", "[0.999, 0.5]"), &[]);
        assert!(e.contains("niches.x.edges"), "{e}");
        // Evolved walker parameters: checked paths and ranges, round trip through the file.
        let genes = "[problem]\nevolved_params = [{ path = \"initial.lateral_speed\", min = -0.3, max = 0.3 }, { path = \"neural.oscillators.9.w + neural.oscillators.10.w\", min = 0.5, max = 2.5 }]\n";
        let ok = parse(genes, &[]).unwrap();
        assert_eq!(
            ok.problem.evolved_params[1].gene().paths,
            ["neural.oscillators.9.w", "neural.oscillators.10.w"]
        );
        assert_eq!(parse(&ok.to_toml(), &[]).unwrap(), ok);
        for (bad, says) in [
            ("initial.lateral_sped", "not a walker parameter"),
            ("walk.dt", "walk settings"),
        ] {
            let e = err(&genes.replace("initial.lateral_speed", bad), &[]);
            assert!(
                e.contains("problem.evolved_params") && e.contains(bad) && e.contains(says),
                "{e}"
            );
        }
        let e = err(&genes.replace("max = 0.3", "max = -0.3"), &[]);
        assert!(e.contains("min < max"), "{e}");
        // The alternating start is a gene in 0-1; beyond, the walker does not build.
        let alt = "[problem]\nevolved_params = [{ path = \"initial.alternate\", min = 0.0, max = 1.0 }]\n";
        parse(alt, &[]).unwrap();
        let e = err(&alt.replace("max = 1.0", "max = 2.0"), &[]);
        assert!(
            e.contains("problem.evolved_params") && e.contains("initial.alternate"),
            "{e}"
        );
        let e = err(&genes.replace("min = 0.5", "mn = 0.5"), &[]);
        assert!(e.contains("mn"), "{e}");
        let e = err(
            "[problem]\ncases = [{ forward_speed = 0.8 }]\nevolved_params = [{ path = \"initial.forward_speed\", min = 0.3, max = 1.5 }]\n",
            &[],
        );
        assert!(e.contains("problem.cases"), "{e}");
        let e = err("[gp]\ncase_fitness = \"min\"\ncase_top = 5\n", &[]);
        assert!(
            e.contains("gp.case_top") && e.contains("problem.cases"),
            "{e}"
        );
        let ok = parse(
            "[problem]\ncases = [{ dt = 0.00025 }]\n[gp]\ncase_fitness = \"min\"\ncase_top = 5\n",
            &[],
        )
        .unwrap();
        assert_eq!(ok.gp.case_top, Some(5));
        assert_eq!(parse(&ok.to_toml(), &[]).unwrap(), ok);
        let ok = parse(
            "[gp]\nselection = { method = \"lexicase\", over = [\"fitness\", \"time\", \"forward_steps\"] }\n",
            &[],
        )
        .unwrap();
        assert_eq!(parse(&ok.to_toml(), &[]).unwrap(), ok);
        assert!(ok.to_toml().contains("forward_steps"));
        let e = err(
            "[problem]\nsymmetric = true\nfixed_from = \"r.ctl\"\nevolve = [\"f0\"]\n",
            &[],
        );
        assert!(e.contains("`problem.symmetric`"), "{e}");
        let e = err("[problem]\ncases = [{ forward_speed = inf }]\n", &[]);
        assert!(e.contains("problem.cases[0].forward_speed"), "{e}");
        let e = err("[problem]\ncases = [{ dt = -0.001 }]\n", &[]);
        assert!(e.contains("problem.cases[0]") && e.contains("dt"), "{e}");
        let e = err("[problem]\ncases = [{ integrator = \"rk5\" }]\n", &[]);
        assert!(e.contains("problem.cases") && e.contains("rk5"), "{e}");
        let e = err("[problem]\nhorizon = { min_speed = -1.0 }\n", &[]);
        assert!(e.contains("problem.horizon.min_speed"), "{e}");
        let e = err(
            "[problem]\nhorizon = { assist = { roll = -1.0 } }\n[walk]\nseconds = 2.0\n",
            &[],
        );
        assert!(e.contains("problem.horizon.assist"), "{e}");
        let e = err(
            "[problem]\nhorizon = { assist = { roll = 1.0 } }\n[walk]\nassist = { yaw = 1.0 }\n",
            &[],
        );
        assert!(
            e.contains("problem.horizon.assist") && e.contains("walk.assist"),
            "{e}"
        );
        let e = err("[problem]\ncases = [{ speed = 1.0 }]\n", &[]);
        assert!(e.contains("speed"), "{e}");
        let e = err("[gp]\nadaptive_terminals = { rate = 0.0 }\n", &[]);
        assert!(e.contains("adaptive_terminals.rate"), "{e}");
    }

    /// `[problem.horizon] assist`: parsed into the fading aid, kept by the config's TOML (so
    /// the run's hash and a resume see it), and absent from a config without it (whose hash
    /// is unchanged by the option's existence).
    #[test]
    fn a_horizon_aid_parses_and_round_trips() {
        let c = parse(
            "[problem]\nhorizon = { start = 2.0, assist = { roll = 300.0, yaw_damping = 5.0 } }\n",
            &[],
        )
        .unwrap();
        let aid = c.problem.horizon.as_ref().unwrap().aid().unwrap();
        assert_eq!(aid.start, 2.0);
        assert_eq!(aid.assist.roll, 300.0);
        assert_eq!(aid.assist.yaw_damping, 5.0);
        let again = parse(&c.to_toml(), &[]).unwrap();
        assert_eq!(again.problem.horizon, c.problem.horizon);
        let plain = parse("[problem]\nhorizon = { start = 2.0 }\n", &[]).unwrap();
        assert!(plain.problem.horizon.as_ref().unwrap().aid().is_none());
        let h = toml::to_string(plain.problem.horizon.as_ref().unwrap()).unwrap();
        assert!(!h.contains("assist"), "{h}");
        let h = toml::to_string(c.problem.horizon.as_ref().unwrap()).unwrap();
        assert!(h.contains("assist"), "{h}");
    }

    #[test]
    fn network_names() {
        assert_eq!(network_position("f0", 12), Some(0));
        assert_eq!(network_position("f22", 12), Some(11));
        assert_eq!(network_position("f1", 12), None);
        assert_eq!(network_position("f24", 12), None);
        assert_eq!(network_position("f02", 12), None);
        assert_eq!(network_position("x", 12), None);
    }
}
