//! MPI runs under `mpirun` (feature `mpi`): `-np 2` and `-np 3` give the same statistics and
//! best controller as local mode, an MPMD launch of master and workers does too, and a bad
//! configuration ends every rank with the key named instead of hanging, and a job whose worker
//! rank is killed mid-run resumes from its checkpoint to the uninterrupted result.
#![cfg(feature = "mpi")]

mod common;

use common::{
    check_walk_records, evobiped, evolve_local, ok, read, scratch, smoke, smoke_scratch,
    smoke_search, EVOBIPED,
};
use std::path::Path;
use std::process::{Command, Output};

const MASTER: &str = env!("CARGO_BIN_EXE_evobiped-master");
const WORKER: &str = env!("CARGO_BIN_EXE_evobiped-worker");

/// `mpirun` on loopback only, as root, oversubscribed (the 2-core CI machine), with `args`
/// appended; the caller adds what it needs (working directory, pipes) and runs it.
fn mpirun_command(args: &[&str]) -> Command {
    let mut cmd = Command::new("mpirun");
    cmd.args([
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
    .env("EVOBIPED_LOG", "warn");
    cmd
}

/// [`mpirun_command`], run to completion.
fn mpirun(args: &[&str]) -> Output {
    mpirun_command(args)
        .output()
        .expect("mpirun (OpenMPI) must be installed for the mpi feature's tests")
}

#[test]
fn mpi_runs_equal_local_mode_for_any_rank_count() {
    // A few more groups than smoke.toml, so every worker gets several jobs per generation.
    check_mpi_equals_local("mpi-equal", &smoke(), &["--set", "gp.population_size=12"]);
}

/// With every search mechanism on: the memetic tuning's walks run on the workers as ordinary
/// jobs, each job carries the horizon, and the run equals local mode bit for bit.
#[test]
fn search_mechanisms_under_mpi_equal_local_mode() {
    check_mpi_equals_local("mpi-equal-search", &smoke_search(), &[]);
}

/// The from-scratch mechanisms: every case walk of lexicase selection is a job a worker
/// evaluates (`Job::case`), symmetric groups travel as 7 trees, and the result is local mode's.
#[test]
fn scratch_mechanisms_under_mpi_equal_local_mode() {
    check_mpi_equals_local("mpi-equal-scratch", &smoke_scratch(), &[]);
}

/// The island model, restarts and an evolved walker parameter on the from-scratch mechanisms:
/// breeding and restarts stay on the master, so islands, their migrations and a restart's new
/// population give local mode's run under every rank count (and the local resume of the
/// finished run changes nothing); the gene travels as one more tree of each job's group, and
/// the workers walk the walker it sets.
#[test]
fn islands_and_restarts_under_mpi_equal_local_mode() {
    check_mpi_equals_local(
        "mpi-equal-islands",
        &smoke_scratch(),
        &[
            "--set",
            "gp.population_size=12",
            "--set",
            "gp.islands={count=3,every=1,migrants=1}",
            "--set",
            "gp.restart={walks=150,horizon=1.0}",
            "--set",
            "problem.evolved_params=[{path=\"neural.oscillators.1.u0+neural.oscillators.4.u0\",min=3.0,max=8.0}]",
        ],
    );
}

/// `cfg` with `sets` under `mpirun -np 2`, `-np 3` and MPMD gives local mode's files.
fn check_mpi_equals_local(name: &str, cfg: &str, sets: &[&str]) {
    let dir = scratch(name);
    let cfg = cfg.to_string();
    let local = dir.join("local");
    evolve_local(&cfg, &local, sets);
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
        check_walk_records(&run, 1..np.parse().unwrap());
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
    let out = evobiped(&["evolve", "--resume", run.to_str().unwrap()]);
    ok(&out);
    check(&run);
}

#[test]
fn a_bad_configuration_stops_every_rank_with_the_key_named() {
    let dir = scratch("mpi-bad");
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

#[test]
fn a_killed_mpi_job_resumes_from_its_checkpoint_to_the_uninterrupted_result() {
    let dir = scratch("mpi-killed");
    let cfg = smoke();
    let sets = [
        "--set",
        "gp.population_size=16",
        "--set",
        "gp.generations=12",
        "--set",
        "walk.seconds=1.0",
    ];
    let whole = dir.join("whole");
    evolve_local(&cfg, &whole, &sets);
    let total = read(&whole.join("stats.jsonl")).lines().count();

    let cut = dir.join("cut");
    let mut child = mpirun_command(&[])
        .args([
            "-np",
            "3",
            MASTER,
            "--config",
            &cfg,
            "--out",
            cut.to_str().unwrap(),
        ])
        .args(sets)
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .spawn()
        .unwrap();
    let start = std::time::Instant::now();
    while std::fs::read_to_string(cut.join("stats.jsonl"))
        .map(|s| s.lines().count())
        .unwrap_or(0)
        < 2
    {
        assert!(start.elapsed().as_secs() < 60, "MPI run made no progress");
        std::thread::sleep(std::time::Duration::from_millis(2));
    }
    // A worker rank dies (SIGKILL); mpirun then ends the whole job.
    let worker = rank_pid(child.id(), 1).expect("rank 1 of the job");
    let status = Command::new("kill")
        .args(["-KILL", &worker.to_string()])
        .status()
        .unwrap();
    assert!(status.success());
    let status = child.wait().unwrap();
    assert!(!status.success(), "mpirun should report the dead rank");
    let partial = read(&cut.join("stats.jsonl")).lines().count();
    assert!(partial < total, "the job finished before it was killed");
    let out = evobiped(&["evolve", "--resume", cut.to_str().unwrap()]);
    ok(&out);
    assert_eq!(
        read(&cut.join("stats.jsonl")),
        read(&whole.join("stats.jsonl"))
    );
    assert_eq!(read(&cut.join("best.ctl")), read(&whole.join("best.ctl")));
}

/// The process id of rank `rank` among the children of `mpirun` (from their environment).
fn rank_pid(mpirun: u32, rank: u32) -> Option<u32> {
    let children =
        std::fs::read_to_string(format!("/proc/{mpirun}/task/{mpirun}/children")).ok()?;
    children.split_whitespace().find_map(|c| {
        let env = std::fs::read(format!("/proc/{c}/environ")).ok()?;
        let want = format!("OMPI_COMM_WORLD_RANK={rank}");
        env.split(|&b| b == 0)
            .any(|kv| kv == want.as_bytes())
            .then(|| c.parse().ok())
            .flatten()
    })
}

#[test]
fn fixed_networks_from_a_relative_config_path_work_under_mpi() {
    let dir = scratch("mpi-fixed");
    let walker = biped_sim::walk::Walker::planar();
    let names = walker.sensor_names();
    let mut text = String::new();
    for k in 0..12 {
        text.push_str(&format!(
            "f{} = (* 0.5 {})\n",
            2 * k,
            names[(5 * k) % names.len()]
        ));
    }
    // Workers get the walker parameters of the tail from the master, not from the file.
    text.push_str("\n[initial]\nforward_speed = 0.3\n");
    std::fs::create_dir_all(dir.join("cfg")).unwrap();
    std::fs::write(dir.join("cfg/ref.ctl"), &text).unwrap();
    std::fs::write(
        dir.join("cfg/waist.toml"),
        "[problem]\nbody = \"planar\"\nfixed_from = \"ref.ctl\"\nevolve = [\"f0\", \"f2\"]\n\
         [gp]\npopulation_size = 8\ngenerations = 2\nmax_depth = 5\ninit_depth_max = 3\n\
         [walk]\nseconds = 0.3\n",
    )
    .unwrap();
    // Both runs from the scratch folder with a relative --config, as a user would type it.
    let local = Command::new(EVOBIPED)
        .current_dir(&dir)
        .args(["evolve", "--config", "cfg/waist.toml", "--out", "local"])
        .env("EVOBIPED_LOG", "warn")
        .output()
        .unwrap();
    ok(&local);
    let out = mpirun_command(&[])
        .current_dir(&dir)
        .args([
            "-np",
            "3",
            MASTER,
            "--config",
            "cfg/waist.toml",
            "--out",
            "mpi",
        ])
        .output()
        .unwrap();
    ok(&out);
    assert_eq!(
        read(&dir.join("mpi/stats.jsonl")),
        read(&dir.join("local/stats.jsonl"))
    );
    assert_eq!(
        read(&dir.join("mpi/best.ctl")),
        read(&dir.join("local/best.ctl"))
    );
}
