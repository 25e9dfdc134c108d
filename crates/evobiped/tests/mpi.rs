//! MPI runs under `mpirun` (feature `mpi`): `-np 2` and `-np 3` give the same statistics and
//! best controller as local mode, an MPMD launch of master and workers does too, and a bad
//! configuration ends every rank with the key named instead of hanging.
#![cfg(feature = "mpi")]

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

const MASTER: &str = env!("CARGO_BIN_EXE_evobiped-master");
const WORKER: &str = env!("CARGO_BIN_EXE_evobiped-worker");
const LOCAL: &str = env!("CARGO_BIN_EXE_evobiped");

fn smoke() -> String {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../configs/smoke.toml")
        .display()
        .to_string()
}

fn scratch(name: &str) -> PathBuf {
    let p = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("mpi-{name}"));
    let _ = std::fs::remove_dir_all(&p);
    std::fs::create_dir_all(&p).unwrap();
    p
}

/// `mpirun` on loopback only, as root, oversubscribed (the 2-core CI machine).
fn mpirun(args: &[&str]) -> Output {
    Command::new("mpirun")
        .args([
            "--mca",
            "btl",
            "self,vader",
            "--mca",
            "oob_tcp_if_include",
            "lo",
        ])
        .args(args)
        .env("OMPI_ALLOW_RUN_AS_ROOT", "1")
        .env("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
        .env("OMPI_MCA_rmaps_base_oversubscribe", "1")
        .env("OMPI_MCA_btl_tcp_if_include", "lo")
        .env("EVOBIPED_LOG", "warn")
        .output()
        .expect("mpirun (OpenMPI) must be installed for the mpi feature's tests")
}

fn ok(out: &Output) {
    assert!(
        out.status.success(),
        "run failed: {}\n{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
}

fn read(p: &Path) -> String {
    std::fs::read_to_string(p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

#[test]
fn mpi_runs_equal_local_mode_for_any_rank_count() {
    let dir = scratch("equal");
    let cfg = smoke();
    // A few more groups than smoke.toml, so every worker gets several jobs per generation.
    let sets = ["--set", "gp.population_size=12"];
    let local = dir.join("local");
    let out = Command::new(LOCAL)
        .args(["evolve", "--config", &cfg, "--out", local.to_str().unwrap()])
        .args(sets)
        .env("EVOBIPED_LOG", "warn")
        .output()
        .unwrap();
    ok(&out);
    let check = |run: &Path| {
        assert_eq!(
            read(&run.join("stats.jsonl")),
            read(&local.join("stats.jsonl"))
        );
        assert_eq!(read(&run.join("best.ctl")), read(&local.join("best.ctl")));
        assert_eq!(
            read(&run.join("config.toml")),
            read(&local.join("config.toml"))
        );
        let t = read(&run.join("timings.jsonl"));
        assert!(t.contains("\"mode\":\"mpi\"") && t.contains("master_us_per_eval"));
    };
    for np in ["2", "3"] {
        let run = dir.join(format!("np{np}"));
        let mut args = vec![
            "-np",
            np,
            MASTER,
            "--config",
            &cfg,
            "--out",
            run.to_str().unwrap(),
        ];
        args.extend(sets);
        ok(&mpirun(&args));
        check(&run);
    }
    let run = dir.join("mpmd");
    let mut args = vec![
        "-np",
        "1",
        MASTER,
        "--config",
        &cfg,
        "--out",
        run.to_str().unwrap(),
    ];
    args.extend(sets);
    args.extend([":", "-np", "2", WORKER]);
    ok(&mpirun(&args));
    check(&run);
    // Resuming a finished MPI run in local mode changes nothing.
    let out = Command::new(LOCAL)
        .args(["evolve", "--resume", run.to_str().unwrap()])
        .output()
        .unwrap();
    ok(&out);
    check(&run);
}

#[test]
fn a_bad_configuration_stops_every_rank_with_the_key_named() {
    let dir = scratch("bad");
    let cfg = smoke();
    let out = dir.join("run");
    let r = mpirun(&[
        "-np",
        "3",
        MASTER,
        "--config",
        &cfg,
        "--out",
        out.to_str().unwrap(),
        "--set",
        "gp.max_depth=0",
    ]);
    assert!(!r.status.success());
    let err = String::from_utf8_lossy(&r.stderr);
    assert!(err.contains("gp.max_depth"), "{err}");
    assert!(!out.exists());
    // A worker alone on rank 0 explains how to launch it.
    let r = mpirun(&["-np", "1", WORKER]);
    assert!(!r.status.success());
    assert!(String::from_utf8_lossy(&r.stderr).contains("evobiped-master"));
    // The master alone cannot evaluate.
    let r = mpirun(&[
        "-np",
        "1",
        MASTER,
        "--config",
        &cfg,
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(!r.status.success());
    assert!(String::from_utf8_lossy(&r.stderr).contains("at least 2"));
}
