//! Helpers shared by the end-to-end tests of the evobiped binaries (each test file uses a
//! subset, hence the `dead_code` allowance).
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// The `evobiped` binary under test.
pub const EVOBIPED: &str = env!("CARGO_BIN_EXE_evobiped");

/// Run `evobiped` with `args`, logging at warn level.
pub fn evobiped(args: &[&str]) -> Output {
    Command::new(EVOBIPED)
        .args(args)
        .env("EVOBIPED_LOG", "warn")
        .output()
        .expect("run evobiped")
}

/// A local `evobiped evolve --config cfg --out out` run with extra arguments `more` (such as
/// `--set` pairs), which must succeed.
pub fn evolve_local(cfg: &str, out: &Path, more: &[&str]) {
    let args = [
        &["evolve", "--config", cfg, "--out", out.to_str().unwrap()],
        more,
    ]
    .concat();
    ok(&evobiped(&args));
}

/// The JSON measures of `evobiped simulate --json --body planar --controller ctl`, which must
/// succeed.
pub fn simulate_planar_json(ctl: &Path) -> serde_json::Value {
    let o = evobiped(&[
        "simulate",
        "--body",
        "planar",
        "--json",
        "--controller",
        ctl.to_str().unwrap(),
    ]);
    ok(&o);
    serde_json::from_slice(&o.stdout).unwrap_or_else(|e| panic!("{e}: {}", stdout(&o)))
}

/// Standard output as text.
pub fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

/// Standard error as text.
pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// Assert the process succeeded, showing its output if not.
pub fn ok(out: &Output) {
    assert!(
        out.status.success(),
        "run failed: {}\n{}",
        stdout(out),
        stderr(out)
    );
}

/// Assert the process failed; its standard error.
pub fn fails(out: &Output) -> String {
    assert!(
        !out.status.success(),
        "expected failure, got success: {}",
        stdout(out)
    );
    stderr(out)
}

/// A fresh, empty scratch folder for one test (names must be unique across test files).
pub fn scratch(name: &str) -> PathBuf {
    let p = Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&p);
    std::fs::create_dir_all(&p).unwrap();
    p
}

/// Write `text` to `dir/name`; the path as a string, ready for a command line.
pub fn write(dir: &Path, name: &str, text: &str) -> String {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p.to_str().unwrap().to_string()
}

/// Read a file that must exist.
pub fn read(p: &Path) -> String {
    std::fs::read_to_string(p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

/// The repository's configs/ folder.
pub fn configs() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../configs")
}

/// Path of configs/smoke.toml, the CI-sized experiment.
pub fn smoke() -> String {
    configs().join("smoke.toml").display().to_string()
}

/// Path of configs/smoke-search.toml: CI-sized, every search mechanism on (forward objective,
/// growing horizon, memetic tuning with the gain sweep, trunk terminals).
pub fn smoke_search() -> String {
    configs().join("smoke-search.toml").display().to_string()
}

/// Path of configs/smoke-scratch.toml: CI-sized, the from-scratch mechanisms on (symmetric
/// oscillators, adaptive terminal selection, lexicase over start-speed cases, and those of
/// smoke-search.toml).
pub fn smoke_scratch() -> String {
    configs().join("smoke-scratch.toml").display().to_string()
}

/// `walks.jsonl` of the run in `dir` holds one record per walk: its batches' `us` arrays
/// together are as long as the run's walks (`walks_total` of the last statistics line), each
/// walk took some time, each worker is one of `workers`, the dispatch order is a permutation of
/// the batch, and each batch ends after it starts.
#[allow(dead_code)]
pub fn check_walk_records(dir: &Path, workers: std::ops::Range<u64>) {
    let stats = read(&dir.join("stats.jsonl"));
    let last: serde_json::Value = serde_json::from_str(stats.lines().last().unwrap()).unwrap();
    let walks = last["walks_total"].as_u64().unwrap();
    let mut recorded = 0;
    let mut generations = std::collections::BTreeSet::new();
    for line in read(&dir.join("walks.jsonl")).lines() {
        let v: serde_json::Value = serde_json::from_str(line).unwrap();
        let us = v["us"].as_array().unwrap();
        let n = us.len();
        assert!(n > 0, "an empty batch: {line}");
        assert_eq!(v["nodes"].as_array().unwrap().len(), n);
        assert_eq!(v["worker"].as_array().unwrap().len(), n);
        // The dispatch order is a permutation of the batch's jobs.
        let mut order: Vec<u64> = v["order"]
            .as_array()
            .unwrap()
            .iter()
            .map(|o| o.as_u64().unwrap())
            .collect();
        order.sort_unstable();
        assert_eq!(order, (0..n as u64).collect::<Vec<_>>(), "{line}");
        assert!(us.iter().all(|u| u.as_u64().unwrap() > 0), "{line}");
        assert!(v["worker"]
            .as_array()
            .unwrap()
            .iter()
            .all(|w| workers.contains(&w.as_u64().unwrap())));
        let (s, d, e) = (
            v["start"].as_f64().unwrap(),
            v["dispatch"].as_f64().unwrap(),
            v["end"].as_f64().unwrap(),
        );
        assert!(s <= d && d <= e, "{line}");
        generations.insert(v["generation"].as_u64().unwrap());
        recorded += n as u64;
    }
    assert_eq!(recorded, walks, "one record per walk");
    assert_eq!(generations.len(), stats.lines().count());
}
