//! The run folder: what an evolution run writes, and the rules that keep it safe.
//!
//! ```text
//! DIR/run.json         marker: format, build version, config hash (written once)
//! DIR/config.toml      the resolved configuration (written once; `--resume` reads it)
//! DIR/fixed.ctl        copy of `problem.fixed_from`, if the run has fixed networks (written once)
//! DIR/checkpoint.bin   gp-core checkpoint of the last finished generation
//! DIR/stats.jsonl      one JSON object per generation (from the checkpoint's history)
//! DIR/best.ctl         the best group so far, a controller file for `evobiped simulate`
//! DIR/timings.jsonl    wall-clock figures per generation (the only thing that varies
//!                      between identical runs)
//! ```
//!
//! Every file except `timings.jsonl` is written atomically (temporary file, fsync, rename), in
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

/// Value of `format` in `run.json`.
pub const RUN_FORMAT: &str = "evobiped-run";
/// Version of the run folder layout.
pub const RUN_FORMAT_VERSION: u32 = 1;

/// Files whose presence marks a folder as holding a run.
const RUN_FILES: [&str; 4] = ["run.json", "config.toml", "checkpoint.bin", "stats.jsonl"];

/// An open run folder.
#[derive(Clone, Debug)]
pub struct RunDir {
    /// The folder.
    pub path: PathBuf,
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
        std::fs::create_dir_all(path)
            .with_context(|| format!("--out {}: cannot create the folder", path.display()))?;
        Ok(RunDir {
            path: path.to_path_buf(),
        })
    }

    /// Open the folder of an existing run for `--resume`; returns it and its config text.
    pub fn open(path: &Path) -> Result<(RunDir, String)> {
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
                "{}: run folder layout version {}, this build reads version {RUN_FORMAT_VERSION}",
                marker.display(),
                v["version"]
            );
        }
        let cfg = path.join("config.toml");
        let config = std::fs::read_to_string(&cfg)
            .with_context(|| format!("{}: cannot read the run's configuration", cfg.display()))?;
        Ok((
            RunDir {
                path: path.to_path_buf(),
            },
            config,
        ))
    }

    /// Write the marker and the resolved configuration of a new run.
    pub fn write_start(&self, config_toml: &str, config_hash: u64) -> Result<()> {
        write_atomic(&self.path.join("config.toml"), config_toml.as_bytes())?;
        let marker = serde_json::json!({
            "format": RUN_FORMAT,
            "version": RUN_FORMAT_VERSION,
            "build": env!("CARGO_PKG_VERSION"),
            "config_hash": format!("{config_hash:016x}"),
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
        let p = self.path.join("run.json");
        let text =
            std::fs::read_to_string(&p).with_context(|| format!("{}: cannot read", p.display()))?;
        let mut v: serde_json::Value = serde_json::from_str(&text)
            .with_context(|| format!("{}: invalid run marker", p.display()))?;
        v["result"] = result;
        write_atomic(&p, format!("{v:#}\n").as_bytes())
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
    pub fn save_generation(&self, ck: &Checkpoint, best_ctl: &str) -> Result<()> {
        ck.save(&self.checkpoint_path())?;
        let mut stats = String::new();
        for s in &ck.state.history {
            stats.push_str(&stats_line(s));
            stats.push('\n');
        }
        write_atomic(&self.path.join("stats.jsonl"), stats.as_bytes())?;
        write_atomic(&self.path.join("best.ctl"), best_ctl.as_bytes())?;
        Ok(())
    }

    /// Append one line to `timings.jsonl` (one write; not atomic, and not needed for resume).
    pub fn append_timing(&self, line: &serde_json::Value) -> Result<()> {
        let p = self.path.join("timings.jsonl");
        let mut f = std::fs::OpenOptions::new()
            .create(true)
            .append(true)
            .open(&p)
            .with_context(|| format!("{}: cannot open", p.display()))?;
        f.write_all(format!("{line}\n").as_bytes())
            .with_context(|| format!("{}: cannot write", p.display()))
    }
}

/// One `stats.jsonl` line: gp-core's statistics with the walker's headline scores lifted to
/// the top level (`best_steps`, `best_distance`) and the mean tree size over all positions.
pub fn stats_line(s: &GenerationStats) -> String {
    let mut v = serde_json::to_value(s).expect("statistics serialize");
    let obj = v.as_object_mut().expect("statistics are an object");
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
