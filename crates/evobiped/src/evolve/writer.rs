//! The run folder's writer thread: a finished generation's files are written while the next
//! generation is bred and evaluated, so saving is off the critical path of a run (issue 19).
//!
//! ```text
//! drive (main thread)                     writer thread
//!   generation g evaluated
//!   snapshot: checkpoint clone, best.ctl  ->  checkpoint.bin (atomic), stats.jsonl (atomic),
//!   breed and evaluate g + 1                  best.ctl (atomic), timings.jsonl, walks.jsonl
//!   ...                                       (in that order, one generation after another)
//!   finish: join, the first error if any
//! ```
//!
//! The writer writes exactly what [`RunDir::save_generation`] and the appends write, in the same
//! order, so the files are the same bit for bit as with synchronous saving (tested). The
//! checkpoint is encoded on the writer thread too; the main thread only clones the engine
//! state. At most one generation waits in the channel besides the one being written, so a
//! generation that finishes faster than its files are written waits for them (memory stays
//! bounded). A kill at any moment leaves the last written checkpoint intact (every file but the
//! appended logs is written through a temporary file and a rename); a generation not written
//! yet is simply evaluated again by `--resume`, which gives the same bits. The first write
//! error stops the writer; the main thread sees it at its next [`Writer::submit`] or at
//! [`Writer::finish`], which every exit path of `drive` calls, so the process never exits with
//! files unwritten.

use crate::rundir::RunDir;
use anyhow::{anyhow, Context, Result};
use gp_core::Checkpoint;
use std::sync::mpsc::{sync_channel, SyncSender};
use std::thread::JoinHandle;
use std::time::Instant;

/// One finished generation's output.
pub struct Save {
    /// The snapshot to write as `checkpoint.bin` (its history gives `stats.jsonl`).
    pub checkpoint: Checkpoint,
    /// Text of `best.ctl`.
    pub best_ctl: String,
    /// Text of `unaided.ctl`, when the generation has one ([`super::unaided_ctl`]).
    pub unaided_ctl: Option<String>,
    /// The generation's `timings.jsonl` line; the writer adds `save_seconds`, its own time
    /// for the checkpoint, statistics and best files.
    pub timing: serde_json::Map<String, serde_json::Value>,
    /// Lines for `walks.jsonl` (one per evaluated batch), if any.
    pub walks: Vec<serde_json::Value>,
}

/// Write one generation's files in the fixed order (the synchronous path, also the thread's).
pub fn write_save(dir: &RunDir, mut save: Save) -> Result<()> {
    let t = Instant::now();
    dir.save_generation(
        &save.checkpoint,
        &save.best_ctl,
        save.unaided_ctl.as_deref(),
    )?;
    save.timing
        .insert("save_seconds".into(), t.elapsed().as_secs_f64().into());
    dir.append_timing(&serde_json::Value::Object(save.timing))?;
    dir.append_walks(&save.walks)?;
    Ok(())
}

/// The writer thread and the channel to it.
pub struct Writer {
    tx: Option<SyncSender<Save>>,
    handle: Option<JoinHandle<Result<()>>>,
}

impl Writer {
    /// Start a writer for `dir`.
    pub fn start(dir: RunDir) -> Result<Writer> {
        let (tx, rx) = sync_channel::<Save>(1);
        let handle = std::thread::Builder::new()
            .name("run-writer".into())
            .spawn(move || -> Result<()> {
                for save in rx {
                    write_save(&dir, save)?;
                }
                Ok(())
            })
            .context("cannot start the run folder's writer thread")?;
        Ok(Writer {
            tx: Some(tx),
            handle: Some(handle),
        })
    }

    /// Queue a generation's files (waits while the previous queued one is not taken yet). An
    /// earlier write failed if this returns an error.
    pub fn submit(&mut self, save: Save) -> Result<()> {
        let tx = self.tx.as_ref().ok_or_else(|| anyhow!("writer finished"))?;
        if tx.send(save).is_err() {
            // The thread ended early: only an error ends it.
            return Err(self
                .join()
                .err()
                .unwrap_or_else(|| anyhow!("the run folder's writer thread stopped")));
        }
        Ok(())
    }

    /// Write everything queued, stop the thread and return its first error, if any.
    pub fn finish(mut self) -> Result<()> {
        self.join()
    }

    fn join(&mut self) -> Result<()> {
        self.tx = None;
        match self.handle.take() {
            Some(h) => h
                .join()
                .map_err(|_| anyhow!("the run folder's writer thread panicked"))?,
            None => Ok(()),
        }
    }
}

impl Drop for Writer {
    /// A writer dropped without [`Writer::finish`] (a panic unwinding) still writes what is
    /// queued before the thread goes.
    fn drop(&mut self) {
        let _ = self.join();
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use gp_core::{Engine, Evaluation, Func, GpConfig, Group, PrimitiveSet, SerialEvaluator};
    use std::path::{Path, PathBuf};

    /// A fresh scratch folder under the target directory's temporary space.
    fn scratch(name: &str) -> PathBuf {
        let p = std::env::temp_dir().join(format!("evobiped-writer-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&p);
        p
    }

    /// A toy two-position problem, so the checkpoints are real ones without a walker.
    fn toy(group: &Group) -> Evaluation {
        let err: f64 = (0..5)
            .map(|i| {
                let a = i as f64 * 0.5 - 1.0;
                group
                    .trees
                    .iter()
                    .map(|t| (t.eval(&[a]) - a * a).abs())
                    .sum::<f64>()
            })
            .sum();
        Evaluation::new(-err)
    }

    /// The saves of a few generations of a toy run (each a different checkpoint).
    fn saves() -> Vec<Save> {
        let prims = PrimitiveSet::new(
            vec!["a".into()],
            vec![Func::Add, Func::Mul, Func::Sub],
            Some((-1.0, 1.0)),
        );
        let config = GpConfig {
            population_size: 30,
            generations: 4,
            max_depth: 6,
            init_depth_max: 3,
            stop_on_success: false,
            ..GpConfig::default()
        };
        let mut engine = Engine::new(config, vec![prims.clone(), prims], 5).unwrap();
        let mut eval = SerialEvaluator(toy);
        let mut out = Vec::new();
        engine.init(&mut eval).unwrap();
        for g in 0..5u64 {
            if g > 0 {
                engine.step(&mut eval).unwrap();
            }
            let mut timing = serde_json::Map::new();
            timing.insert("generation".into(), g.into());
            out.push(Save {
                checkpoint: engine.checkpoint(),
                best_ctl: format!("best of generation {g}\n"),
                unaided_ctl: None,
                timing,
                walks: vec![serde_json::json!({ "generation": g, "us": [g, 2 * g] })],
            });
        }
        out
    }

    fn files(dir: &Path) -> Vec<(String, Vec<u8>)> {
        let mut v: Vec<_> = std::fs::read_dir(dir)
            .unwrap()
            .map(|e| {
                let e = e.unwrap();
                let name = e.file_name().to_string_lossy().into_owned();
                let mut bytes = std::fs::read(e.path()).unwrap();
                if name == "timings.jsonl" {
                    // The one wall-clock field the writer adds: keep its presence, drop its value.
                    let text = String::from_utf8(bytes).unwrap();
                    bytes = text
                        .lines()
                        .map(|l| {
                            let mut v: serde_json::Value = serde_json::from_str(l).unwrap();
                            assert!(v["save_seconds"].as_f64().unwrap() >= 0.0);
                            v["save_seconds"] = 0.into();
                            v.to_string() + "\n"
                        })
                        .collect::<String>()
                        .into_bytes();
                }
                (name, bytes)
            })
            .collect();
        v.sort();
        v
    }

    #[test]
    fn the_writer_thread_writes_the_files_of_the_synchronous_path() {
        let sync = scratch("sync");
        let dir = RunDir::create(&sync).unwrap();
        for save in saves() {
            write_save(&dir, save).unwrap();
        }
        let threaded = scratch("thread");
        let mut writer = Writer::start(RunDir::create(&threaded).unwrap()).unwrap();
        for save in saves() {
            writer.submit(save).unwrap();
        }
        writer.finish().unwrap();
        let (a, b) = (files(&sync), files(&threaded));
        let names: Vec<&str> = a.iter().map(|(n, _)| n.as_str()).collect();
        assert_eq!(
            names,
            [
                "best.ctl",
                "checkpoint.bin",
                "stats.jsonl",
                "timings.jsonl",
                "walks.jsonl"
            ]
        );
        assert_eq!(a, b);
        // The last generation's checkpoint, readable and the last one submitted.
        let ck = Checkpoint::load(&threaded.join("checkpoint.bin")).unwrap();
        assert_eq!(ck.state.generation, 4);
        assert_eq!(
            std::fs::read_to_string(threaded.join("walks.jsonl"))
                .unwrap()
                .lines()
                .count(),
            5
        );
        let _ = std::fs::remove_dir_all(&sync);
        let _ = std::fs::remove_dir_all(&threaded);
    }

    #[test]
    fn a_failed_write_reaches_the_main_thread_and_stops_the_writer() {
        let gone = scratch("gone");
        let dir = RunDir::create(&gone).unwrap();
        std::fs::remove_dir(&gone).unwrap();
        let mut writer = Writer::start(dir).unwrap();
        let mut failed = None;
        for save in saves() {
            if let Err(e) = writer.submit(save) {
                failed = Some(e);
                break;
            }
        }
        let err = match failed {
            Some(e) => e,
            None => writer.finish().unwrap_err(),
        };
        assert!(format!("{err:#}").contains("checkpoint.bin"), "{err:#}");
        assert!(!gone.exists(), "nothing may be written after the error");
    }
}
