//! The controller file's parameter tail as typed values: parsed and checked once ([`Tail`]),
//! resolved against a walker by the one precedence rule ([`resolve`]: defaults, then the tail,
//! then the caller's [`Overrides`]), into [`Params`], the typed parameters of a walk.
//!
//! Four tables are recognised: `[neural]` (fields of [`NeuralModel`]: `oscillators`,
//! `sigmoid`, `connections`), `[muscles]` ([`Musculature`]), `[initial]` ([`InitialPosture`])
//! and `[walk]` ([`WalkConfig`]: `seconds`, `stop_after_steps`, `dt`, `[walk.fitness]`,
//! `[walk.fall]`, `[walk.steps]`). The keys given override the current values and all others
//! keep them: tables merge key by key (so `[walk.fitness]` may set one weight), arrays (e.g.
//! `neural.oscillators`, `[[neural.connections]]`) are replaced whole. Unknown tables, unknown
//! keys and wrong types are errors naming the file line; so is a result that fails validation
//! (the walker is rebuilt with [`Walker::new`], which checks the network and resolves the
//! muscles against the body): the line is the offending key's (`oscillators[3].tau` points at
//! that element), else its table's.
//!
//! Who uses what: `simulate` resolves with the CLI's `--seconds`/`--stop-after-steps`, `tune`
//! resolves once and then edits the typed numbers of each candidate ([`Params::number_mut`]),
//! `evolve` resolves the fixed controller once with the run's `[walk]` in place of the file's.

use crate::ctl::{CtlError, CtlErrorKind};
use biped_sim::model::cut;
use biped_sim::walk::Assist;
use biped_sim::{InitialPosture, Musculature, NeuralModel, WalkConfig, Walker};
use serde::de::DeserializeOwned;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// The tail as typed values, for the first pass: it reports unknown keys and wrong types with
/// the line they are on (which merging into untyped tables would lose).
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
#[allow(dead_code)] // Only deserialized, to check; the values are taken from the merge.
struct TypedTail {
    neural: Option<NeuralModel>,
    muscles: Option<Musculature>,
    initial: Option<InitialPosture>,
    walk: Option<WalkConfig>,
}

/// The tail [`tail_toml`] writes; absent parts are left out.
#[derive(Serialize)]
struct TailOut<'a> {
    #[serde(skip_serializing_if = "Option::is_none")]
    neural: Option<&'a NeuralModel>,
    #[serde(skip_serializing_if = "Option::is_none")]
    walk: Option<&'a WalkConfig>,
}

/// A controller file's TOML tail, parsed and checked (syntax, known tables and keys, types)
/// once. It keeps what the file sets, the file line of every key, and the source text, so an
/// unedited tail is written back verbatim (comments included).
#[derive(Clone, Debug, PartialEq)]
pub struct Tail {
    origin: String,
    text: String,
    first_line: usize,
    set: toml::Table,
    /// File line of each dotted path the file writes: tables (`walk`, `walk.fitness`), keys
    /// (`walk.dt`) and array elements (`neural.oscillators.3`, `neural.oscillators.3.tau`).
    lines: BTreeMap<String, usize>,
    /// Numbers changed by [`Tail::with_numbers`]: the text is then re-serialised.
    edited: bool,
}

/// Longest parameter message, characters: toml's messages echo the key as written (and list
/// the expected ones), so a key of any length must not make a message of that length.
const MESSAGE_CHARS: usize = 600;

impl Tail {
    /// Parse `text`, the tail of the file `origin` starting at file line `first_line`.
    pub fn parse(text: &str, origin: &str, first_line: usize) -> Result<Tail, CtlError> {
        let line_of = |offset: usize| {
            let offset = offset.min(text.len());
            first_line + text[..offset].matches('\n').count()
        };
        let toml_fail = |e: toml::de::Error| CtlError {
            origin: origin.to_string(),
            line: e.span().map_or(first_line, |s| line_of(s.start)),
            column: None,
            kind: CtlErrorKind::BadParameter(cut(e.message().trim(), MESSAGE_CHARS)),
        };
        let set: toml::Table = toml::from_str(text).map_err(toml_fail)?;
        toml::from_str::<TypedTail>(text).map_err(toml_fail)?;
        let mut lines = BTreeMap::new();
        if let Ok(doc) = toml_edit::ImDocument::parse(text) {
            index_table("", doc.as_table(), &mut lines, &line_of);
        }
        Ok(Tail {
            origin: origin.to_string(),
            text: text.to_string(),
            first_line,
            set,
            lines,
            edited: false,
        })
    }

    /// The file the tail is from.
    pub fn origin(&self) -> &str {
        &self.origin
    }

    /// 1-based file line of the tail's first line.
    pub fn first_line(&self) -> usize {
        self.first_line
    }

    /// The tail as the file wrote it (re-serialised after [`Tail::with_numbers`]).
    pub fn text(&self) -> String {
        if self.edited {
            toml::to_string(&self.set).expect("a TOML table serialises")
        } else {
            self.text.clone()
        }
    }

    /// Whether the file sets the top-level table `name` (`neural`, `walk`, ...).
    pub fn sets(&self, name: &str) -> bool {
        self.set.contains_key(name)
    }

    /// The number the file writes at a dotted path (`neural.oscillators.1.tau`: array elements
    /// by index), if it writes one there.
    pub fn number(&self, path: &str) -> Option<f64> {
        let mut cur = self.set.get(path.split('.').next()?)?;
        for part in path.split('.').skip(1) {
            cur = match cur {
                toml::Value::Table(t) => t.get(part)?,
                toml::Value::Array(a) => a.get(part.parse::<usize>().ok()?)?,
                _ => return None,
            };
        }
        match cur {
            toml::Value::Float(f) => Some(*f),
            toml::Value::Integer(i) => Some(*i as f64),
            _ => None,
        }
    }

    /// This tail with the numbers at `paths` (each one the file writes) set to their values in
    /// `params`; the text is then the tail re-serialised (keys sorted, comments dropped).
    pub fn with_numbers(&self, paths: &[String], params: &Params) -> Tail {
        let mut out = self.clone();
        for path in paths {
            let (Some(v), Some(slot)) = (params.number(path), value_mut(&mut out.set, path)) else {
                continue;
            };
            *slot = toml::Value::Float(v);
            out.edited = true;
        }
        out
    }

    /// The tail with the run's walk settings in place of its own `[walk]` (what `evolve`
    /// writes into `best.ctl`), re-serialised.
    pub fn with_walk(&self, walk: &WalkConfig) -> String {
        with_walk_table(self.set.clone(), walk)
    }

    /// The file line for an error at a dotted path (`neural.oscillators.3.tau`): the line of
    /// its longest prefix the file writes, if any.
    pub fn line_of(&self, path: &str) -> Option<usize> {
        let parts: Vec<&str> = path.split('.').collect();
        (1..=parts.len())
            .rev()
            .find_map(|n| self.lines.get(&parts[..n].join(".")).copied())
    }

    /// An error at `path` (else at the table `table`, else at the tail's first line).
    fn fail(&self, path: &str, table: &str, msg: String) -> CtlError {
        CtlError {
            origin: self.origin.clone(),
            line: self
                .line_of(path)
                .or_else(|| self.line_of(table))
                .unwrap_or(self.first_line),
            column: None,
            kind: CtlErrorKind::BadParameter(cut(&msg, MESSAGE_CHARS)),
        }
    }
}

/// Record the line of every table, key and array element under `prefix`.
fn index_table(
    prefix: &str,
    table: &dyn toml_edit::TableLike,
    lines: &mut BTreeMap<String, usize>,
    line_of: &dyn Fn(usize) -> usize,
) {
    for (key, item) in table.iter() {
        let path = if prefix.is_empty() {
            key.to_string()
        } else {
            format!("{prefix}.{key}")
        };
        let span = table
            .key(key)
            .and_then(|k| k.span())
            .or_else(|| item.span());
        if let Some(s) = span {
            lines.entry(path.clone()).or_insert(line_of(s.start));
        }
        index_item(&path, item, lines, line_of);
    }
}

fn index_item(
    path: &str,
    item: &toml_edit::Item,
    lines: &mut BTreeMap<String, usize>,
    line_of: &dyn Fn(usize) -> usize,
) {
    match item {
        toml_edit::Item::Table(t) => {
            if let Some(s) = t.span() {
                lines.insert(path.to_string(), line_of(s.start));
            }
            index_table(path, t, lines, line_of);
        }
        toml_edit::Item::ArrayOfTables(a) => {
            for (i, t) in a.iter().enumerate() {
                let p = format!("{path}.{i}");
                if let Some(s) = t.span() {
                    lines.insert(p.clone(), line_of(s.start));
                }
                index_table(&p, t, lines, line_of);
            }
        }
        toml_edit::Item::Value(v) => index_value(path, v, lines, line_of),
        toml_edit::Item::None => {}
    }
}

fn index_value(
    path: &str,
    value: &toml_edit::Value,
    lines: &mut BTreeMap<String, usize>,
    line_of: &dyn Fn(usize) -> usize,
) {
    match value {
        toml_edit::Value::Array(a) => {
            for (i, v) in a.iter().enumerate() {
                let p = format!("{path}.{i}");
                if let Some(s) = v.span() {
                    lines.insert(p.clone(), line_of(s.start));
                }
                index_value(&p, v, lines, line_of);
            }
        }
        toml_edit::Value::InlineTable(t) => index_table(path, t, lines, line_of),
        _ => {}
    }
}

/// The value at a dotted path of a table, if there is one.
fn value_mut<'a>(table: &'a mut toml::Table, path: &str) -> Option<&'a mut toml::Value> {
    let mut parts = path.split('.');
    let mut cur = table.get_mut(parts.next()?)?;
    for part in parts {
        cur = match cur {
            toml::Value::Table(t) => t.get_mut(part)?,
            toml::Value::Array(a) => a.get_mut(part.parse::<usize>().ok()?)?,
            _ => return None,
        };
    }
    Some(cur)
}

/// Everything a controller's tail can set, typed: the walker's network, muscles and start, and
/// the walk settings.
#[derive(Clone, Debug, PartialEq)]
pub struct Params {
    /// The oscillators, the feedback sigmoid, the connections.
    pub neural: NeuralModel,
    /// The muscles.
    pub muscles: Musculature,
    /// The start of a walk.
    pub initial: InitialPosture,
    /// The walk settings.
    pub walk: WalkConfig,
}

/// Settings that come after the tail (the CLI's, or the run configuration's).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Overrides {
    /// The whole walk configuration: `evolve`, where the run's `[walk]` defines the experiment
    /// and a fixed controller's `[walk]` is ignored.
    pub walk: Option<WalkConfig>,
    /// The walk length, s.
    pub seconds: Option<f64>,
    /// Stop after this many steps (0 = never).
    pub stop_after_steps: Option<u32>,
    /// The balance aid (tuning only).
    pub assist: Option<Assist>,
    /// The time step, s.
    pub dt: Option<f64>,
    /// The body's integrator.
    pub integrator: Option<biped_sim::Integrator>,
}

/// The one precedence rule for a walk's parameters: `base`'s parts and
/// `WalkConfig::default()`, then the tail's keys (checked: the merged walk settings validate,
/// the walker builds), then `over`. Returns the walker built from the result and the typed
/// parameters. The overrides are not validated here: the caller names its own flags.
pub fn resolve(
    base: &Walker,
    tail: Option<&Tail>,
    over: &Overrides,
) -> Result<(Walker, Params), CtlError> {
    let mut params = Params::of(base);
    let mut walker = base.clone();
    if let Some(tail) = tail {
        params = params.with_tail(tail)?;
        let parts = ["neural", "muscles", "initial"];
        if let Some(first) = parts.iter().find(|k| tail.sets(k)) {
            // Rebuilt, so the new parts are checked together (network size, muscle neurons).
            walker = params.walker(base).map_err(|e| {
                let msg = e.to_string();
                tail.fail(&error_path(&msg), first, msg)
            })?;
        }
    }
    if let Some(walk) = &over.walk {
        params.walk = walk.clone();
    }
    if let Some(s) = over.seconds {
        params.walk.seconds = s;
    }
    if let Some(n) = over.stop_after_steps {
        params.walk.stop_after_steps = n;
    }
    if let Some(a) = over.assist {
        params.walk.assist = a;
    }
    if let Some(dt) = over.dt {
        params.walk.dt = dt;
    }
    if let Some(i) = over.integrator {
        params.walk.integrator = i;
    }
    Ok((walker, params))
}

/// The dotted path an error message starts with (`neural.oscillators[3].tau: ...` ->
/// `neural.oscillators.3.tau`), for its line.
fn error_path(msg: &str) -> String {
    let head = msg.split([':', ' ']).next().unwrap_or("");
    head.replace('[', ".").replace(']', "")
}

/// The walker parameters a dotted path may name ([`Params::number_mut`]), for error messages;
/// `walk.dt` is the one walk setting besides them.
pub const WALKER_NUMBERS: &str = "initial.forward_speed, initial.lateral_speed, initial.alternate, neural.oscillators.K.{tau,tau_prime,beta,u0,w}, neural.sigmoid.{gain,range}, neural.connections.K.weight";

impl Params {
    /// `walker`'s parameters (network, muscles, start), the walk settings at their defaults.
    pub fn of(walker: &Walker) -> Params {
        Params {
            neural: walker.neural().clone(),
            muscles: walker.muscles().clone(),
            initial: walker.initial().clone(),
            walk: WalkConfig::default(),
        }
    }

    /// These parameters with the tail's keys merged in; the walk settings validated.
    pub(crate) fn with_tail(self, tail: &Tail) -> Result<Params, CtlError> {
        fn section<T: Serialize + DeserializeOwned>(
            tail: &Tail,
            name: &str,
            current: T,
        ) -> Result<T, CtlError> {
            match tail.set.get(name) {
                Some(v) => {
                    merged(&current, v).map_err(|m| tail.fail(name, name, format!("[{name}]: {m}")))
                }
                None => Ok(current),
            }
        }
        let out = Params {
            neural: section(tail, "neural", self.neural)?,
            muscles: section(tail, "muscles", self.muscles)?,
            initial: section(tail, "initial", self.initial)?,
            walk: section(tail, "walk", self.walk)?,
        };
        out.walk.validate().map_err(|e| {
            // The line of the offending key (`dt: ...`, `fitness.distance: ...`) when the file
            // sets it, else the table's.
            tail.fail(&format!("walk.{}", e.field), "walk", format!("[walk]: {e}"))
        })?;
        Ok(out)
    }

    /// The walker on `base`'s body with these parts (checked by [`Walker::new`]).
    pub fn walker(&self, base: &Walker) -> Result<Walker, biped_sim::walk::WalkerError> {
        Walker::new(
            base.body().clone(),
            self.muscles.clone(),
            self.neural.clone(),
            self.initial.clone(),
        )
    }

    /// The number at a dotted path (see [`Params::number_mut`]).
    pub fn number(&self, path: &str) -> Option<f64> {
        self.clone().number_mut(path).map(|v| *v)
    }

    /// The typed number a dotted path names, for tuning and start variants:
    /// `initial.forward_speed`, `initial.lateral_speed`, `initial.alternate`,
    /// `neural.oscillators.K.{tau,tau_prime,beta,u0,w}`, `neural.sigmoid.{gain,range}`,
    /// `neural.connections.K.weight`,
    /// and the time step `walk.dt` (for `tune --vary walk.dt=-0.00025`: a gait that must not
    /// depend on the integrator's step).
    pub fn number_mut(&mut self, path: &str) -> Option<&mut f64> {
        let parts: Vec<&str> = path.split('.').collect();
        let index = |s: &str| s.parse::<usize>().ok();
        match parts.as_slice() {
            ["initial", "forward_speed"] => Some(&mut self.initial.forward_speed),
            ["initial", "lateral_speed"] => Some(&mut self.initial.lateral_speed),
            ["initial", "alternate"] => Some(&mut self.initial.alternate),
            ["walk", "dt"] => Some(&mut self.walk.dt),
            ["neural", "oscillators", k, field] => {
                let o = self.neural.oscillators.get_mut(index(k)?)?;
                match *field {
                    "tau" => Some(&mut o.tau),
                    "tau_prime" => Some(&mut o.tau_prime),
                    "beta" => Some(&mut o.beta),
                    "u0" => Some(&mut o.u0),
                    "w" => Some(&mut o.w),
                    _ => None,
                }
            }
            ["neural", "sigmoid", "gain"] => Some(&mut self.neural.sigmoid.gain),
            ["neural", "sigmoid", "range"] => Some(&mut self.neural.sigmoid.range),
            ["neural", "connections", k, "weight"] => {
                Some(&mut self.neural.connections.get_mut(index(k)?)?.weight)
            }
            _ => None,
        }
    }
}

/// `base` with the keys of `overrides` (a TOML table) merged in.
fn merged<T: Serialize + DeserializeOwned>(base: &T, overrides: &toml::Value) -> Result<T, String> {
    let mut value = toml::Value::try_from(base).map_err(|e| e.to_string())?;
    merge(&mut value, overrides);
    value
        .try_into()
        .map_err(|e: toml::de::Error| e.message().trim().to_string())
}

fn merge(base: &mut toml::Value, over: &toml::Value) {
    match (base, over) {
        (toml::Value::Table(b), toml::Value::Table(o)) => {
            for (k, v) in o {
                match b.get_mut(k) {
                    Some(slot) => merge(slot, v),
                    None => {
                        b.insert(k.clone(), v.clone());
                    }
                }
            }
        }
        (slot, v) => *slot = v.clone(),
    }
}

/// The tail of a controller whose walker parameters were evolved (`problem.evolved_params`):
/// `base`'s tables (a fixed controller's tail, or none), each top-level table a path of
/// `paths` lies in (`initial`, `neural`) written whole from `params`, and `walk` as the
/// `[walk]` table. A whole table rather than the changed keys, so the file needs no default
/// to reproduce the walk.
pub fn tail_with_params(
    base: Option<&Tail>,
    params: &Params,
    paths: &[String],
    walk: &WalkConfig,
) -> String {
    let mut table = base.map(|t| t.set.clone()).unwrap_or_default();
    for path in paths {
        let section = path.split('.').next().unwrap_or("");
        let value = match section {
            "initial" => toml::Value::try_from(&params.initial),
            "neural" => toml::Value::try_from(&params.neural),
            _ => continue,
        };
        table.insert(
            section.to_string(),
            value.expect("walker parameters serialise"),
        );
    }
    with_walk_table(table, walk)
}

/// `table` (a tail's top-level tables) with `walk` as its `[walk]` table, serialised.
fn with_walk_table(mut table: toml::Table, walk: &WalkConfig) -> String {
    let written = tail_toml(None, Some(walk)).expect("walk settings serialise");
    let walk: toml::Table = toml::from_str(&written).expect("a written tail parses");
    table.remove("walk");
    table.extend(walk);
    toml::to_string(&table).expect("a TOML table serialises")
}

/// Parameters as a controller-file tail: a `[neural]` table (with its `[[neural.oscillators]]`
/// and sub-tables) and/or a `[walk]` table (with `[walk.fitness]`, `[walk.fall]`,
/// `[walk.steps]`), so a file written by the GP reproduces its walk without the run's
/// configuration. Use this rather than `toml::to_string(&cfg)` under a `[walk]` line: that
/// would write the sub-tables as top-level `[fitness]`, `[fall]`, which the parser rejects.
/// Muscles and initial posture are not offered: they are long and rarely changed.
pub fn tail_toml(
    neural: Option<&NeuralModel>,
    walk: Option<&WalkConfig>,
) -> Result<String, String> {
    toml::to_string(&TailOut { neural, walk }).map_err(|e| e.to_string())
}
