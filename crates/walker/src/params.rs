//! Applying a controller file's TOML tail ([`crate::ctl::ParamsText`]) to a walker and a walk
//! configuration, and writing such a tail.
//!
//! Four tables are recognised: `[neural]` (fields of [`NeuralModel`]: `oscillators`,
//! `sigmoid`, `connections`), `[muscles]` ([`Musculature`]), `[initial]` ([`InitialPosture`])
//! and `[walk]` ([`WalkConfig`]: `seconds`, `stop_after_steps`, `dt`, `[walk.fitness]`,
//! `[walk.fall]`, `[walk.steps]`). The keys given override the current values and all others
//! keep them: tables merge key by key (so `[walk.fitness]` may set one weight), arrays (e.g.
//! `neural.oscillators`, `[[neural.connections]]`) are replaced whole. Unknown tables, unknown
//! keys and wrong types are errors naming the file line; so is a result that fails validation
//! (the walker is rebuilt with [`Walker::new`], which checks the network and resolves the
//! muscles against the body).

use crate::ctl::{CtlError, CtlErrorKind, ParamsText};
use biped_sim::{InitialPosture, Musculature, NeuralModel, WalkConfig, Walker};
use serde::de::DeserializeOwned;
use serde::{Deserialize, Serialize};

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

/// Apply `params` (from the file `origin`) to `walker` and `cfg`: the walker with the tail's
/// `[neural]`, `[muscles]` and `[initial]` keys, and `cfg` with its `[walk]` keys. On error
/// `cfg` is unchanged.
pub fn apply_params(
    params: &ParamsText,
    origin: &str,
    walker: &Walker,
    cfg: &mut WalkConfig,
) -> Result<Walker, CtlError> {
    let fail = |line: usize, msg: String| CtlError {
        origin: origin.to_string(),
        line,
        column: None,
        kind: CtlErrorKind::BadParameter(msg),
    };
    let section_line = |name: &str| params.section_line(name).unwrap_or(params.first_line);
    let toml_fail = |e: toml::de::Error| {
        let line = e
            .span()
            .map_or(params.first_line, |s| params.file_line(s.start));
        fail(line, e.message().trim().to_string())
    };
    // Syntax, unknown tables and keys, types: all with the line they concern.
    let user: toml::Table = toml::from_str(&params.text).map_err(toml_fail)?;
    toml::from_str::<TypedTail>(&params.text).map_err(toml_fail)?;

    fn section<T: Serialize + DeserializeOwned + Clone>(
        user: &toml::Table,
        name: &str,
        current: &T,
    ) -> Result<T, String> {
        match user.get(name) {
            Some(v) => merged(current, v).map_err(|m| format!("[{name}]: {m}")),
            None => Ok(current.clone()),
        }
    }
    let neural =
        section(&user, "neural", walker.neural()).map_err(|m| fail(section_line("neural"), m))?;
    let muscles = section(&user, "muscles", walker.muscles())
        .map_err(|m| fail(section_line("muscles"), m))?;
    let initial = section(&user, "initial", walker.initial())
        .map_err(|m| fail(section_line("initial"), m))?;
    let new_cfg = section(&user, "walk", cfg).map_err(|m| fail(section_line("walk"), m))?;
    new_cfg.validate().map_err(|e| {
        // The line of the offending key (`dt: ...`, `fitness.distance: ...`) when the file
        // sets it, else the table's.
        let key = e.field.rsplit('.').next().unwrap_or("");
        fail(
            key_line(params, "walk", key).unwrap_or(section_line("walk")),
            format!("[walk]: {e}"),
        )
    })?;
    let changed_walker = ["neural", "muscles", "initial"]
        .iter()
        .find(|k| user.contains_key(**k));
    let new_walker = match changed_walker {
        // Rebuilt, so the new parts are checked together (network size, muscle neurons).
        Some(first) => Walker::new(walker.body().clone(), muscles, neural, initial)
            .map_err(|e| fail(section_line(first), e.to_string()))?,
        None => walker.clone(),
    };
    *cfg = new_cfg;
    Ok(new_walker)
}

/// The file line where `key = ...` is set in the tail, at or after table `section`'s header.
fn key_line(params: &ParamsText, section: &str, key: &str) -> Option<usize> {
    if key.is_empty() {
        return None;
    }
    let from = params.section_line(section)? - params.first_line;
    params
        .text
        .lines()
        .enumerate()
        .skip(from)
        .find(|(_, l)| {
            l.trim_start()
                .strip_prefix(key)
                .is_some_and(|r| r.trim_start().starts_with('='))
        })
        .map(|(i, _)| params.first_line + i)
}

/// `base` with the keys of `overrides` (a TOML table) merged in.
fn merged<T: Serialize + DeserializeOwned>(base: &T, overrides: &toml::Value) -> Result<T, String> {
    let mut value = toml::Value::try_from(base).map_err(|e| e.to_string())?;
    merge(&mut value, overrides);
    value
        .try_into()
        .map_err(|e: toml::de::Error| e.message().to_string())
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
