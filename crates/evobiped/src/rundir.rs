//! The run folder: what an evolution run writes, and the rules that keep it safe.
//!
//! ```text
//! DIR/run.json         marker: format, build version, config hash, what the run depends on
//!                      (`depends`: build, git commit, hashes of config.toml, fixed.ctl, the
//!                      body, muscle and neural models; written once; `--resume` checks it),
//!                      the milestones when a run ends (`result`) and the stop limits a
//!                      `--resume` changed (`limits`, [`StopLimits`]; config.toml keeps
//!                      the run's start values)
//! DIR/config.toml      the resolved configuration (written once; `--resume` reads it)
//! DIR/fixed.ctl        copy of `problem.fixed_from`, if the run has fixed networks (written once)
//! DIR/checkpoint.bin   gp-core checkpoint of the last finished generation
//! DIR/stats.jsonl      one JSON object per generation (from the checkpoint's history)
//! DIR/best.ctl         the best group so far, a controller file for `evobiped simulate`
//! DIR/timings.jsonl    wall-clock figures per generation (with walks.jsonl, the only
//!                      thing that varies between identical runs)
//! DIR/walks.jsonl      one line per evaluated batch: each walk's wall duration and the
//!                      worker that ran it (`evolve::BatchWalks`; for
//!                      scripts/replay_utilisation.py)
//! ```
//!
//! Every file except `timings.jsonl` and `walks.jsonl` is written atomically (temporary file, fsync, rename), in
//! the order checkpoint, statistics, best: a kill at any moment leaves the last good
//! checkpoint readable, and `--resume` rewrites the other two from it. `stats.jsonl` and
//! `best.ctl` depend only on the configuration and seed, never on the wall clock, the thread
//! count or the number of MPI ranks. A folder that holds another run is never written into
//! unless it is being resumed.

use crate::fsutil::write_atomic;
use anyhow::{bail, Context, Result};
use biped_sim::walk::score;
use gp_core::{Checkpoint, GenerationStats};
use std::io::Write;
use std::path::{Path, PathBuf};

/// The stop limits of a run that `--resume` changed (`evobiped evolve --resume DIR
/// --max-evaluations N --generations G`), recorded in `run.json` and applied over
/// config.toml's on every later resume. They decide only when the run stops, so the run is
/// the one an uninterrupted run with these limits makes.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StopLimits {
    /// `gp.generations`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub generations: Option<u64>,
    /// `gp.max_evaluations`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_evaluations: Option<u64>,
}

impl StopLimits {
    /// `self` with the limits `later` sets replacing these.
    pub fn then(self, later: StopLimits) -> StopLimits {
        StopLimits {
            generations: later.generations.or(self.generations),
            max_evaluations: later.max_evaluations.or(self.max_evaluations),
        }
    }

    /// `gp` with these limits.
    pub fn apply(&self, gp: &mut gp_core::GpConfig) {
        if let Some(g) = self.generations {
            gp.generations = g;
        }
        if let Some(m) = self.max_evaluations {
            gp.max_evaluations = Some(m);
        }
    }
}

/// Value of `format` in `run.json`.
pub const RUN_FORMAT: &str = "evobiped-run";
/// Version of the run folder layout (2: `run.json` records `depends`, the checkpoint carries
/// the run's tag).
pub const RUN_FORMAT_VERSION: u32 = 2;

/// The build that writes run folders: package version and, when built from a git checkout, the
/// commit.
pub fn build_id() -> (String, Option<String>) {
    (
        env!("CARGO_PKG_VERSION").to_string(),
        option_env!("EVOBIPED_GIT_COMMIT").map(str::to_string),
    )
}

/// FNV-1a 64 of `bytes` as 16 hex digits, the form `run.json` records hashes in.
pub fn hash_hex(bytes: &[u8]) -> String {
    format!("{:016x}", gp_core::checkpoint::fnv1a64(bytes))
}

/// What a run depends on, recorded in `run.json` (`depends`) when it starts and checked by
/// `--resume`: a resume with any of the hashes different is refused, naming what differs; a
/// different build only warns (a rebuilt binary with the same models gives the same bits).
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Depends {
    /// Package version of the build that started the run.
    pub build: String,
    /// Git commit the starting build was made from, if known.
    pub git_commit: Option<String>,
    /// Hash of `config.toml` as written (the canonical resolved configuration).
    pub config_toml: String,
    /// Hash of `fixed.ctl` (the fixed controller), if the run has one.
    pub fixed_ctl: Option<String>,
    /// Hash of the walker's body model (segments, DOFs, contact points).
    pub body_model: String,
    /// Hash of the walker's muscle model.
    pub muscle_model: String,
    /// Hash of the walker's oscillator network and initial posture.
    pub neural_model: String,
}

impl Depends {
    /// What a run with this configuration text, fixed controller and walker depends on, for
    /// this build.
    pub fn of(config_toml: &str, fixed_ctl: Option<&str>, walker: &biped_sim::Walker) -> Depends {
        let (build, git_commit) = build_id();
        let json = |v: serde_json::Value| hash_hex(v.to_string().as_bytes());
        Depends {
            build,
            git_commit,
            config_toml: hash_hex(config_toml.as_bytes()),
            fixed_ctl: fixed_ctl.map(|t| hash_hex(t.as_bytes())),
            // `Debug` of the model prints every float in its shortest exact form.
            body_model: hash_hex(format!("{:?}", walker.body()).as_bytes()),
            muscle_model: json(serde_json::to_value(walker.muscles()).expect("muscles serialize")),
            neural_model: json(serde_json::json!([
                serde_json::to_value(walker.neural()).expect("the network serializes"),
                serde_json::to_value(walker.initial()).expect("the posture serializes"),
            ])),
        }
    }

    /// The run's tag, stored in every checkpoint it writes: a hash of the hashes (not of the
    /// build), so a checkpoint of another run is recognised.
    pub fn tag(&self) -> u64 {
        let text = format!(
            "{}\n{}\n{}\n{}\n{}",
            self.config_toml,
            self.fixed_ctl.as_deref().unwrap_or("-"),
            self.body_model,
            self.muscle_model,
            self.neural_model
        );
        gp_core::checkpoint::fnv1a64(text.as_bytes())
    }

    /// Compare with what the run recorded (`self`): the refusal naming every hash that differs,
    /// and warnings for a different build.
    pub fn check_against(&self, now: &Depends, dir: &Path) -> Result<Vec<String>> {
        let mut differ = Vec::new();
        if self.config_toml != now.config_toml {
            differ.push(format!(
                "{}: edited since the run started (hash {}, run.json records {})",
                dir.join("config.toml").display(),
                now.config_toml,
                self.config_toml
            ));
        }
        if self.fixed_ctl != now.fixed_ctl {
            let show = |h: &Option<String>| h.clone().unwrap_or_else(|| "none".to_string());
            differ.push(format!(
                "{}: the fixed controller differs from the one the run started with (hash {}, run.json records {})",
                dir.join("fixed.ctl").display(),
                show(&now.fixed_ctl),
                show(&self.fixed_ctl)
            ));
        }
        for (what, was, is) in [
            ("body model", &self.body_model, &now.body_model),
            ("muscle model", &self.muscle_model, &now.muscle_model),
            (
                "oscillator network or initial posture",
                &self.neural_model,
                &now.neural_model,
            ),
        ] {
            if was != is {
                differ.push(format!(
                    "the walker's {what} differs from the one the run started with (hash {is}, run.json records {was}; a build or fixed-controller tail with other model values)"
                ));
            }
        }
        if !differ.is_empty() {
            bail!(
                "--resume {}: refusing to resume, the run's inputs changed:\n  - {}\n(restore them, or start a new run with --config {} --out NEW_DIR)",
                dir.display(),
                differ.join("\n  - "),
                dir.join("config.toml").display()
            );
        }
        let mut warnings = Vec::new();
        if self.build != now.build || self.git_commit != now.git_commit {
            let show = |b: &str, c: &Option<String>| match c {
                Some(c) => format!("{b} (commit {c})"),
                None => b.to_string(),
            };
            warnings.push(format!(
                "{}: started by evobiped {}, resumed by evobiped {}; the models and configuration are unchanged",
                dir.display(),
                show(&self.build, &self.git_commit),
                show(&now.build, &now.git_commit)
            ));
        }
        Ok(warnings)
    }
}

/// Files whose presence marks a folder as holding a run.
const RUN_FILES: [&str; 4] = ["run.json", "config.toml", "checkpoint.bin", "stats.jsonl"];

/// An open run folder.
#[derive(Clone, Debug)]
pub struct RunDir {
    /// The folder.
    pub path: PathBuf,
    /// True when [`RunDir::create`] made the folder (so a failed start may remove it).
    created: bool,
}

impl RunDir {
    /// Create (or take an empty) folder for a new run; refuses one that holds a run.
    pub fn create(path: &Path) -> Result<RunDir> {
        if path.exists() {
            if !path.is_dir() {
                bail!("--out {}: exists and is not a folder", path.display());
            }
            for f in RUN_FILES {
                if path.join(f).exists() {
                    bail!(
                        "--out {}: the folder already holds a run ({f} exists); continue it with --resume {0} or choose another --out",
                        path.display()
                    );
                }
            }
        }
        let created = !path.exists();
        std::fs::create_dir_all(path)
            .with_context(|| format!("--out {}: cannot create the folder", path.display()))?;
        Ok(RunDir {
            path: path.to_path_buf(),
            created,
        })
    }

    /// Undo a start that failed before the first checkpoint: remove the files a new run
    /// writes, and the folder if this run created it and it is then empty (best effort).
    pub fn remove_unstarted(&self) {
        // The later files (statistics, best, timings) are only written after a checkpoint.
        for f in ["run.json", "config.toml", "fixed.ctl"] {
            let _ = std::fs::remove_file(self.path.join(f));
        }
        if self.created {
            let _ = std::fs::remove_dir(&self.path);
        }
    }

    /// Open the folder of an existing run for `--resume`; returns it, its config text and the
    /// marker's record of what the run depends on and its config hash.
    pub fn open(path: &Path) -> Result<(RunDir, String, Depends, String)> {
        let marker = path.join("run.json");
        let text = std::fs::read_to_string(&marker).with_context(|| {
            format!(
                "--resume {}: not a readable run folder (cannot read {})",
                path.display(),
                marker.display()
            )
        })?;
        let v: serde_json::Value = serde_json::from_str(&text)
            .with_context(|| format!("{}: invalid run marker", marker.display()))?;
        if v["format"] != RUN_FORMAT {
            bail!("{}: not an evobiped run marker", marker.display());
        }
        if v["version"] != RUN_FORMAT_VERSION {
            bail!(
                "{}: run folder layout version {}, this build reads version {RUN_FORMAT_VERSION} (resume it with the build that started it, evobiped {}; or start afresh with --config {} --out NEW_DIR)",
                marker.display(),
                v["version"],
                v["build"].as_str().unwrap_or("?"),
                path.join("config.toml").display()
            );
        }
        let depends: Depends = serde_json::from_value(v["depends"].clone())
            .with_context(|| format!("{}: invalid run marker (`depends`)", marker.display()))?;
        let config_hash = v["config_hash"]
            .as_str()
            .with_context(|| {
                format!(
                    "{}: invalid run marker (no `config_hash`)",
                    marker.display()
                )
            })?
            .to_string();
        let cfg = path.join("config.toml");
        let config = std::fs::read_to_string(&cfg)
            .with_context(|| format!("{}: cannot read the run's configuration", cfg.display()))?;
        Ok((
            RunDir {
                path: path.to_path_buf(),
                created: false,
            },
            config,
            depends,
            config_hash,
        ))
    }

    /// Write the marker and the resolved configuration of a new run.
    pub fn write_start(
        &self,
        config_toml: &str,
        config_hash: u64,
        depends: &Depends,
    ) -> Result<()> {
        write_atomic(&self.path.join("config.toml"), config_toml.as_bytes())?;
        let marker = serde_json::json!({
            "format": RUN_FORMAT,
            "version": RUN_FORMAT_VERSION,
            "build": env!("CARGO_PKG_VERSION"),
            "config_hash": format!("{config_hash:016x}"),
            "depends": depends,
        });
        write_atomic(
            &self.path.join("run.json"),
            format!("{marker:#}\n").as_bytes(),
        )?;
        Ok(())
    }

    /// Record a finished run's milestones in `run.json` (key `result`, replaced on every
    /// finish, so a resumed run that goes further updates it); the marker's other keys stay.
    pub fn write_result(&self, result: serde_json::Value) -> Result<()> {
        self.edit_marker(|v| v["result"] = result)
    }

    /// The stop limits recorded by earlier `--resume`s (`limits` in `run.json`; none if the
    /// run kept those of its config.toml).
    pub fn stop_limits(&self) -> Result<StopLimits> {
        let p = self.path.join("run.json");
        let v = self.read_marker()?;
        match v.get("limits") {
            None => Ok(StopLimits::default()),
            Some(l) => serde_json::from_value(l.clone())
                .with_context(|| format!("{}: invalid run marker (`limits`)", p.display())),
        }
    }

    /// Record the run's new stop limits in `run.json` and drop its `result` (the run is going
    /// on; its end writes a new one).
    pub fn write_stop_limits(&self, limits: &StopLimits) -> Result<()> {
        let limits = serde_json::to_value(limits).expect("plain numbers");
        self.edit_marker(|v| {
            v["limits"] = limits;
            if let Some(m) = v.as_object_mut() {
                m.remove("result");
            }
        })
    }

    fn read_marker(&self) -> Result<serde_json::Value> {
        let p = self.path.join("run.json");
        let text =
            std::fs::read_to_string(&p).with_context(|| format!("{}: cannot read", p.display()))?;
        serde_json::from_str(&text).with_context(|| format!("{}: invalid run marker", p.display()))
    }

    /// Rewrite `run.json` (atomically) with `edit` applied.
    fn edit_marker(&self, edit: impl FnOnce(&mut serde_json::Value)) -> Result<()> {
        let mut v = self.read_marker()?;
        edit(&mut v);
        write_atomic(&self.path.join("run.json"), format!("{v:#}\n").as_bytes())
    }

    /// Remove the temporary files a killed writer left in the folder (`.checkpoint.bin.tmp<pid>`
    /// of a checkpoint save, `.<name>.<pid>.tmp` of the other files), unless the process that
    /// made them is still running. Called by `--resume` before anything is written.
    pub fn clean_temporaries(&self) -> Result<()> {
        let entries = std::fs::read_dir(&self.path)
            .with_context(|| format!("{}: cannot list the run folder", self.path.display()))?;
        for entry in entries.flatten() {
            let name = entry.file_name().to_string_lossy().into_owned();
            let Some(pid) = temporary_pid(&name) else {
                continue;
            };
            if pid != std::process::id() && Path::new(&format!("/proc/{pid}")).exists() {
                tracing::warn!(
                    "{}: left alone, process {pid} that writes it is running (is the run being resumed elsewhere?)",
                    entry.path().display()
                );
                continue;
            }
            std::fs::remove_file(entry.path()).with_context(|| {
                format!(
                    "{}: cannot remove a temporary file a killed run left",
                    entry.path().display()
                )
            })?;
            tracing::info!("removed {}, left by a killed run", entry.path().display());
        }
        Ok(())
    }

    /// Path of the checkpoint file.
    pub fn checkpoint_path(&self) -> PathBuf {
        self.path.join("checkpoint.bin")
    }

    /// The last checkpoint, if one was written; a damaged one is an error (never overwritten).
    pub fn load_checkpoint(&self) -> Result<Option<Checkpoint>> {
        let p = self.checkpoint_path();
        if !p.exists() {
            return Ok(None);
        }
        // The error already names the file and the problem; say what happens to it.
        Checkpoint::load(&p)
            .map(Some)
            .map_err(|e| anyhow::anyhow!("{e}; refusing to resume (the file is left as it is)"))
    }

    /// Save a finished generation: checkpoint, then statistics, then the best controller.
    pub fn save_generation(
        &self,
        ck: &Checkpoint,
        best_ctl: &str,
        unaided_ctl: Option<&str>,
    ) -> Result<()> {
        ck.save(&self.checkpoint_path())?;
        let mut stats = String::new();
        for s in &ck.state.history {
            stats.push_str(&stats_line(s));
            stats.push('\n');
        }
        write_atomic(&self.path.join("stats.jsonl"), stats.as_bytes())?;
        write_atomic(&self.path.join("best.ctl"), best_ctl.as_bytes())?;
        if let Some(text) = unaided_ctl {
            write_atomic(&self.path.join("unaided.ctl"), text.as_bytes())?;
        }
        Ok(())
    }

    /// Append one line to `timings.jsonl` (one write; not atomic, and not needed for resume).
    pub fn append_timing(&self, line: &serde_json::Value) -> Result<()> {
        self.append("timings.jsonl", &format!("{line}\n"))
    }

    /// Append the lines of `walks.jsonl` (one write; not atomic, and not needed for resume).
    pub fn append_walks(&self, lines: &[serde_json::Value]) -> Result<()> {
        if lines.is_empty() {
            return Ok(());
        }
        self.append(
            "walks.jsonl",
            &lines.iter().map(|l| format!("{l}\n")).collect::<String>(),
        )
    }

    /// Append `text` to the run file `name` in one write (created if missing).
    fn append(&self, name: &str, text: &str) -> Result<()> {
        let p = self.path.join(name);
        let mut f = std::fs::OpenOptions::new()
            .create(true)
            .append(true)
            .open(&p)
            .with_context(|| format!("{}: cannot open", p.display()))?;
        f.write_all(text.as_bytes())
            .with_context(|| format!("{}: cannot write", p.display()))
    }
}

/// The writer's process id if `name` is a temporary file of a run-folder write: the
/// checkpoint's `.checkpoint.bin.tmp<pid>` or [`write_atomic`]'s `.<file>.<pid>.tmp` for one of
/// the run's files.
fn temporary_pid(name: &str) -> Option<u32> {
    if let Some(pid) = name.strip_prefix(".checkpoint.bin.tmp") {
        return pid.parse().ok();
    }
    let rest = name.strip_prefix('.')?.strip_suffix(".tmp")?;
    let (file, pid) = rest.rsplit_once('.')?;
    const WRITTEN: [&str; 6] = [
        "run.json",
        "config.toml",
        "fixed.ctl",
        "checkpoint.bin",
        "stats.jsonl",
        "best.ctl",
    ];
    WRITTEN.contains(&file).then(|| pid.parse().ok()).flatten()
}

/// One `stats.jsonl` line: gp-core's statistics with the walker's headline scores lifted to
/// the top level (`best_steps`, `best_distance`) and the mean tree size over all positions.
pub fn stats_line(s: &GenerationStats) -> String {
    let mut v = serde_json::to_value(s).expect("statistics serialize");
    let obj = v.as_object_mut().expect("statistics are an object");
    // Written only when adaptive terminal selection is on, so other runs' lines are unchanged.
    if s.terminal_weights_top.is_none() {
        obj.remove("terminal_weights_top");
    }
    let best = |k: &str| s.best_scores.get(k).copied();
    obj.insert("best_steps".into(), serde_json::json!(best(score::STEPS)));
    obj.insert(
        "best_distance".into(),
        serde_json::json!(best(score::DISTANCE)),
    );
    obj.insert(
        "best_forward_steps".into(),
        serde_json::json!(best(score::FORWARD_STEPS)),
    );
    obj.insert("walks_total".into(), serde_json::json!(s.evaluations_total));
    obj.insert("horizon_s".into(), serde_json::json!(s.horizon));
    obj.insert("diverged".into(), serde_json::json!(s.nonfinite));
    let k = s.positions.len().max(1) as f64;
    obj.insert(
        "mean_size".into(),
        serde_json::json!(s.positions.iter().map(|p| p.mean_size).sum::<f64>() / k),
    );
    v.to_string()
}
