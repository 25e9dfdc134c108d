//! Bad input and foreign state (issue 12): every case is refused with a message naming the
//! file and the problem, or handled; nothing is lost, replaced or left half-written.

use crate::common;
use crate::common::{evobiped, fails, ok, read, scratch, smoke, write};
use std::path::Path;

/// A finished smoke run in `dir/name` with extra `--set` pairs.
fn smoke_run(dir: &Path, name: &str, sets: &[&str]) -> std::path::PathBuf {
    let out = dir.join(name);
    let (cfg, o) = (smoke(), out.to_str().unwrap().to_string());
    let mut args = vec!["evolve", "--config", &cfg, "--out", &o];
    for s in sets {
        args.extend(["--set", s]);
    }
    ok(&evobiped(&args));
    out
}

/// `--resume dir` fails with every `expect` in its message, and leaves the checkpoint and the
/// statistics as they were.
fn resume_refused(dir: &Path, expect: &[&str]) -> String {
    let ck = std::fs::read(dir.join("checkpoint.bin")).ok();
    let stats = std::fs::read(dir.join("stats.jsonl")).ok();
    let err = fails(&evobiped(&["evolve", "--resume", dir.to_str().unwrap()]));
    for e in expect {
        assert!(err.contains(e), "expected `{e}` in: {err}");
    }
    assert!(!err.contains("panicked"), "{err}");
    assert_eq!(
        std::fs::read(dir.join("checkpoint.bin")).ok(),
        ck,
        "checkpoint changed"
    );
    assert_eq!(
        std::fs::read(dir.join("stats.jsonl")).ok(),
        stats,
        "stats changed"
    );
    err
}

#[test]
fn run_json_records_what_the_run_depends_on() {
    let dir = scratch("bad-depends");
    let run = smoke_run(&dir, "a", &[]);
    let v: serde_json::Value = serde_json::from_str(&read(&run.join("run.json"))).unwrap();
    assert_eq!(v["version"], 2);
    let d = &v["depends"];
    for k in [
        "build",
        "config_toml",
        "body_model",
        "muscle_model",
        "neural_model",
    ] {
        assert!(d[k].is_string(), "{k} in {d}");
    }
    assert!(d["fixed_ctl"].is_null());
    assert!(v["result"].is_object(), "the result key stays");
    // An unchanged run resumes (it is finished: nothing to do).
    ok(&evobiped(&["evolve", "--resume", run.to_str().unwrap()]));
}

#[test]
fn a_foreign_checkpoint_is_refused() {
    let dir = scratch("bad-foreign");
    let a = smoke_run(&dir, "a", &[]);
    for (name, set) in [("b", "walk.seconds=0.7"), ("c", "problem.body=3d")] {
        let b = smoke_run(&dir, name, &[set]);
        std::fs::copy(b.join("checkpoint.bin"), a.join("checkpoint.bin")).unwrap();
        resume_refused(&a, &["checkpoint.bin", "another run"]);
    }
}

#[test]
fn an_edited_config_or_marker_is_refused() {
    let dir = scratch("bad-edited");
    let a = smoke_run(&dir, "a", &[]);
    let cfg = a.join("config.toml");
    let text = read(&cfg);
    std::fs::write(&cfg, text.replace("seconds = 0.5", "seconds = 0.7")).unwrap();
    resume_refused(&a, &["config.toml", "edited"]);
    std::fs::write(&cfg, &text).unwrap();

    let marker = a.join("run.json");
    let m = read(&marker);
    let v: serde_json::Value = serde_json::from_str(&m).unwrap();
    let hash = v["config_hash"].as_str().unwrap();
    std::fs::write(&marker, m.replace(hash, "0000000000000000")).unwrap();
    resume_refused(&a, &["run.json", "config_hash"]);

    let old = m.replace("\"version\": 2", "\"version\": 1");
    std::fs::write(&marker, old).unwrap();
    resume_refused(&a, &["run.json", "version 1", "version 2"]);
    let mut bad: serde_json::Value = serde_json::from_str(&m).unwrap();
    bad["limits"] = serde_json::json!({ "generations": "many" });
    std::fs::write(&marker, bad.to_string()).unwrap();
    resume_refused(&a, &["run.json", "`limits`"]);
    std::fs::write(&marker, &m).unwrap();
    ok(&evobiped(&["evolve", "--resume", a.to_str().unwrap()]));
}

#[test]
fn an_edited_fixed_controller_is_refused() {
    let dir = scratch("bad-fixed");
    let a = dir.join("a");
    let cfg = write(
        &dir,
        "waist.toml",
        &format!(
            "[problem]\nbody = \"planar\"\nfixed_from = \"{}\"\nevolve = [\"f0\"]\n\
             [gp]\npopulation_size = 4\ngenerations = 1\nmax_depth = 5\ninit_depth_max = 3\n\
             [walk]\nseconds = 0.2\n",
            common::configs().join("reference.ctl").display()
        ),
    );
    ok(&evobiped(&[
        "evolve",
        "--config",
        &cfg,
        "--out",
        a.to_str().unwrap(),
    ]));
    let fixed = a.join("fixed.ctl");
    let text = read(&fixed);
    std::fs::write(&fixed, text.replacen("0.", "0.1", 1)).unwrap();
    resume_refused(&a, &["fixed.ctl", "fixed controller differs"]);
}

#[test]
fn a_missing_checkpoint_is_refused_saying_how_to_start_afresh() {
    let dir = scratch("bad-missing-ck");
    let a = smoke_run(&dir, "a", &[]);
    std::fs::remove_file(a.join("checkpoint.bin")).unwrap();
    resume_refused(&a, &["checkpoint.bin", "missing", "--out NEW_DIR"]);
}

#[test]
fn resume_removes_temporaries_a_killed_writer_left() {
    let dir = scratch("bad-tmp");
    let a = smoke_run(&dir, "a", &[]);
    // A pid above Linux's largest (2^22), so no running process has it.
    let stale = [".checkpoint.bin.tmp4999999", ".stats.jsonl.4999999.tmp"];
    for f in stale {
        std::fs::write(a.join(f), "half written").unwrap();
    }
    std::fs::write(a.join("notes.tmp"), "mine").unwrap();
    ok(&evobiped(&["evolve", "--resume", a.to_str().unwrap()]));
    for f in stale {
        assert!(!a.join(f).exists(), "{f} left behind");
    }
    assert!(
        a.join("notes.tmp").exists(),
        "a file of the user's was removed"
    );
}

#[cfg(unix)]
#[test]
fn outputs_write_through_links_and_into_fifos_never_replacing_them() {
    let dir = scratch("bad-outputs");
    // A symbolic link: its target is written, the link stays a link.
    let target = dir.join("target.xml");
    let link = dir.join("link.xml");
    std::os::unix::fs::symlink("target.xml", &link).unwrap();
    ok(&evobiped(&["model", "--mjcf", link.to_str().unwrap()]));
    assert!(std::fs::symlink_metadata(&link)
        .unwrap()
        .file_type()
        .is_symlink());
    assert!(
        read(&target).contains("<mujoco"),
        "the link's target was not written"
    );
    // A FIFO: written into, not replaced by a regular file.
    let fifo = dir.join("fifo.xml");
    let made = std::process::Command::new("mkfifo")
        .arg(&fifo)
        .status()
        .unwrap();
    assert!(made.success());
    let reader = {
        let fifo = fifo.clone();
        std::thread::spawn(move || std::fs::read_to_string(fifo).unwrap())
    };
    ok(&evobiped(&["model", "--mjcf", fifo.to_str().unwrap()]));
    // Checked before joining the reader, which would wait for ever on a replaced FIFO.
    use std::os::unix::fs::FileTypeExt;
    assert!(std::fs::symlink_metadata(&fifo)
        .unwrap()
        .file_type()
        .is_fifo());
    assert!(reader.join().unwrap().contains("<mujoco"));
    // A folder is an error naming it.
    let err = fails(&evobiped(&["model", "--mjcf", dir.to_str().unwrap()]));
    assert!(err.contains("is a folder"), "{err}");
}

#[cfg(unix)]
#[test]
fn a_read_only_output_is_refused_not_replaced() {
    use std::os::unix::fs::PermissionsExt;
    let dir = scratch("bad-readonly");
    let file = dir.join("ro.xml");
    std::fs::write(&file, "keep me").unwrap();
    std::fs::set_permissions(&file, std::fs::Permissions::from_mode(0o444)).unwrap();
    let err = fails(&evobiped(&["model", "--mjcf", file.to_str().unwrap()]));
    assert!(err.contains("ro.xml") && err.contains("read-only"), "{err}");
    assert_eq!(read(&file), "keep me");
    // The same for a run's stats.jsonl on --resume.
    let a = smoke_run(&dir, "a", &[]);
    let stats = a.join("stats.jsonl");
    std::fs::set_permissions(&stats, std::fs::Permissions::from_mode(0o444)).unwrap();
    resume_refused(&a, &["stats.jsonl", "read-only"]);
}

/// Run `evobiped args`, killing it after `secs` seconds (a hang is a failure, not a stuck test).
/// `evobiped simulate --body planar --controller ctl`, which must fail; its standard error.
fn simulate_planar_fails(ctl: &str) -> String {
    fails(&evobiped(&[
        "simulate",
        "--body",
        "planar",
        "--controller",
        ctl,
    ]))
}

fn within(secs: u64, args: &[&str]) -> std::process::Output {
    use std::process::{Command, Stdio};
    let mut child = Command::new(common::EVOBIPED)
        .args(args)
        .env("EVOBIPED_LOG", "warn")
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let start = std::time::Instant::now();
    while child.try_wait().unwrap().is_none() {
        if start.elapsed().as_secs() >= secs {
            child.kill().unwrap();
            let _ = child.wait();
            panic!("evobiped {args:?} did not finish within {secs} s");
        }
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    child.wait_with_output().unwrap()
}

/// The reference controller with `text` appended to its `[walk]` tail (its last table).
fn reference_with_walk(dir: &Path, name: &str, text: &str) -> String {
    let reference = read(&common::configs().join("reference.ctl"));
    write(dir, name, &format!("{reference}{text}\n"))
}

#[test]
fn sizes_and_times_are_bounded_with_errors_naming_the_bound() {
    let dir = scratch("bad-bounds");
    let out = dir.join("out");
    let o = out.to_str().unwrap();
    let cfg = smoke();
    let ctl = common::configs().join("reference.ctl");
    let ctl = ctl.to_str().unwrap();
    let tiny_dt = reference_with_walk(&dir, "tiny-dt.ctl", "dt = 1e-300");
    let tune_out = dir.join("t.ctl");
    let t = tune_out.to_str().unwrap();
    // `evolve --config smoke.toml --out O` with more arguments.
    let evolve =
        |more: &[&'static str]| [&["evolve", "--config", &cfg, "--out", o][..], more].concat();
    let cases: Vec<(Vec<&str>, &[&str])> = vec![
        (
            evolve(&["--set", "walk.dt=1e-300"]),
            &["walk.dt", "0.000001"],
        ),
        (evolve(&["--set", "walk.dt=0.5"]), &["walk.dt", "0.01"]),
        (
            evolve(&["--set", "walk.seconds=1e308"]),
            &["walk.seconds", "3600"],
        ),
        (
            evolve(&["--set", "walk.seconds=3000", "--set", "walk.dt=1e-5"]),
            &["seconds / dt", "1e8"],
        ),
        (evolve(&["--threads", "100000"]), &["--threads", "1024"]),
        (
            vec!["simulate", "--body", "planar", "--controller", &tiny_dt],
            &["dt", "0.000001"],
        ),
        (
            vec![
                "simulate",
                "--body",
                "planar",
                "--controller",
                ctl,
                "--seconds",
                "1e308",
            ],
            &["seconds", "3600"],
        ),
        (
            vec![
                "tune",
                "--controller",
                ctl,
                "--out",
                t,
                "--seconds",
                "1e308",
            ],
            &["--seconds", "3600"],
        ),
        (
            vec![
                "tune",
                "--controller",
                ctl,
                "--out",
                t,
                "--population",
                "100000000",
            ],
            &["--population", "10000"],
        ),
        (
            vec![
                "tune",
                "--controller",
                ctl,
                "--out",
                t,
                "--threads",
                "100000",
            ],
            &["--threads", "1024"],
        ),
        (
            vec![
                "bench",
                "--body",
                "planar",
                "--steps",
                "18446744073709551615",
            ],
            &["--steps", "10000000"],
        ),
    ];
    for (args, expect) in cases {
        let err = fails(&within(60, &args));
        for e in expect {
            assert!(err.contains(e), "{args:?}: expected `{e}` in: {err}");
        }
        assert!(!out.exists() && !tune_out.exists(), "{args:?} wrote output");
    }
}

#[test]
fn a_population_too_large_for_memory_is_refused_up_front_leaving_no_folder() {
    let dir = scratch("bad-population");
    let out = dir.join("out");
    let args = [
        "evolve",
        "--config",
        &smoke(),
        "--out",
        out.to_str().unwrap(),
        "--set",
        "gp.population_size=2147483648",
    ];
    let err = fails(&within(60, &args));
    assert!(
        err.contains("gp.population_size") && err.contains("GB"),
        "{err}"
    );
    assert!(!out.exists(), "a failed start left {}", out.display());
}

#[test]
fn an_empty_or_keyless_config_is_an_error() {
    let dir = scratch("bad-empty-config");
    let out = dir.join("out");
    for (name, text) in [
        ("empty.toml", ""),
        ("comments.toml", "# nothing here\n\n"),
        ("tables.toml", "[gp]\n[walk]\n"),
    ] {
        let cfg = write(&dir, name, text);
        let err = fails(&within(
            60,
            &["evolve", "--config", &cfg, "--out", out.to_str().unwrap()],
        ));
        assert!(err.contains(name) && err.contains("sets no key"), "{err}");
        assert!(!out.exists());
    }
}

/// The built-in 3D body model file.
const BODY3D: &str = include_str!("../../../biped-sim/models/body3d.toml");

#[test]
fn extra_array_elements_in_model_and_config_files_are_rejected() {
    let dir = scratch("bad-arrays");
    for (name, from, to) in [
        (
            "inertia.toml",
            "inertia = [0.0425, 0.0410, 0.0500]",
            "inertia = [0.0425, 0.0410, 0.0500, 1.0]",
        ),
        (
            "pos.toml",
            "pos = [0.0, -0.085, 0.0]",
            "pos = [0.0, -0.085, 0.0, 7.0]",
        ),
        (
            "axis.toml",
            "axis = [0.0, -1.0, 0.0]",
            "axis = [0.0, -1.0, 0.0, 0.0]",
        ),
    ] {
        assert!(BODY3D.contains(from), "{from}");
        let file = write(&dir, name, &BODY3D.replacen(from, to, 1));
        let err = fails(&evobiped(&["model", "--model", &file]));
        assert!(
            err.contains(name) && err.contains("3 numbers, found 4"),
            "{err}"
        );
    }
    let cfg = write(
        &dir,
        "erc.toml",
        "[problem]\nbody = \"planar\"\nerc_range = [-1.0, 1.0, 5.0]\n",
    );
    let out = dir.join("out");
    let err = fails(&evobiped(&[
        "evolve",
        "--config",
        &cfg,
        "--out",
        out.to_str().unwrap(),
    ]));
    assert!(
        err.contains("erc_range") && err.contains("2 numbers, found 3"),
        "{err}"
    );
}

#[test]
fn mjcf_export_escapes_names_and_comments() {
    let dir = scratch("bad-mjcf");
    let name = r#"arm"<x>&amp;'l"#;
    let text = BODY3D
        .replacen(
            "name = \"forearm_r\"",
            &format!("name = {}", toml::Value::String(name.into())),
            1,
        )
        .replacen("name = \"body3d\"", "name = \"a<b>\"", 1)
        .replacen("description = \"", "description = \"x --> y ---", 1);
    let file = write(&dir, "odd.toml", &text);
    let o = evobiped(&["model", "--model", &file, "--mjcf", "-"]);
    ok(&o);
    let xml = common::stdout(&o);
    assert!(
        xml.contains(r#"<body name="arm&quot;&lt;x&gt;&amp;amp;&apos;l""#),
        "{xml}"
    );
    assert!(xml.contains(r#"<mujoco model="a&lt;b&gt;">"#), "{xml}");
    assert!(!xml.contains(name), "{xml}");
    // One comment, closed once, without `--` inside.
    let start = xml.find("<!--").unwrap() + 4;
    let end = xml.find("-->").unwrap();
    assert!(!xml[start..end].contains("--"), "{xml}");
    assert_eq!(xml.matches("-->").count(), 1, "{xml}");
}

#[test]
fn tune_rejects_nan_and_inverted_ranges_and_checks_outputs_first() {
    let dir = scratch("bad-tune");
    let ctl = common::configs().join("reference.ctl");
    let ctl = ctl.to_str().unwrap();
    let out = dir.join("t.ctl");
    let o = out.to_str().unwrap();
    let d = dir.to_str().unwrap();
    let cases: Vec<(Vec<&str>, &[&str])> = vec![
        (
            vec!["--out", o, "--survival", "nan"],
            &["--survival", "NaN"],
        ),
        (vec!["--out", o, "--period", "nan"], &["--period"]),
        (vec!["--out", o, "--speed-min", "nan"], &["--speed-min"]),
        (
            vec!["--out", o, "--speed-min", "2", "--speed-max", "1"],
            &["--speed-min 2", "--speed-max 1"],
        ),
        (vec!["--out", o, "--keep", "nan"], &["--keep"]),
        (vec!["--out", d], &["--out", "is a folder"]),
        (
            vec!["--out", "/nonexistent-evobiped-dir/x.ctl"],
            &["--out", "/nonexistent-evobiped-dir"],
        ),
    ];
    for (more, expect) in cases {
        let mut args = vec![
            "tune",
            "--controller",
            ctl,
            "--generations",
            "2",
            "--seconds",
            "2",
        ];
        args.extend(&more);
        let err = fails(&within(30, &args));
        for e in expect {
            assert!(err.contains(e), "{more:?}: expected `{e}` in: {err}");
        }
        assert!(!out.exists(), "{more:?} wrote a controller");
    }
    // simulate checks its outputs before the walk, too.
    let err = fails(&within(30, &["simulate", "--controller", ctl, "--csv", d]));
    assert!(
        err.contains("--csv") && err.contains("is a folder"),
        "{err}"
    );
}

#[test]
fn duplicate_networks_leading_zeros_and_multi_line_sets_are_rejected() {
    let dir = scratch("bad-names");
    let out = dir.join("out");
    let o = out.to_str().unwrap();
    let reference = common::configs().join("reference.ctl");
    let cfg = write(
        &dir,
        "dup.toml",
        &format!(
            "[problem]\nbody = \"planar\"\nfixed_from = \"{}\"\nevolve = [\"f0\", \"f0\"]\n",
            reference.display()
        ),
    );
    let err = fails(&evobiped(&["evolve", "--config", &cfg, "--out", o]));
    assert!(
        err.contains("problem.evolve") && err.contains("`f0` is given twice"),
        "{err}"
    );
    let err = fails(&evobiped(&[
        "evolve",
        "--config",
        &smoke(),
        "--out",
        o,
        "--set",
        "walk.seconds=0.5\nseed = 3",
    ]));
    assert!(err.contains("one line"), "{err}");
    assert!(!out.exists());
    // `f00 =` is no name for f0.
    let text = read(&reference).replacen("\nf0 =", "\nf00 =", 1);
    let ctl = write(&dir, "f00.ctl", &text);
    let err = simulate_planar_fails(&ctl);
    assert!(
        err.contains("f00") && err.contains("leading zeros"),
        "{err}"
    );
    // The help says what a missing qfrc means.
    let help = common::stdout(&evobiped(&["forward", "--help"]));
    assert!(help.contains("missing `qfrc`"), "{help}");
}

#[test]
fn controller_files_networks_after_the_tail_bom_and_cr_line_ends() {
    let dir = scratch("bad-ctl");
    let reference = read(&common::configs().join("reference.ctl"));
    let tail = reference.find("\n[").unwrap() + 1;
    // A network moved after the tail.
    let f4 = reference.lines().find(|l| l.starts_with("f4 =")).unwrap();
    let moved = format!(
        "{}{}\n",
        reference[..tail].replace(&format!("{f4}\n"), ""),
        &reference[tail..]
    ) + f4
        + "\n";
    let ctl = write(&dir, "moved.ctl", &moved);
    let err = simulate_planar_fails(&ctl);
    assert!(
        err.contains("moved.ctl:") && err.contains("networks must come before"),
        "{err}"
    );
    // A byte-order mark and CR-only line ends read as the plain file.
    let plain = common::configs().join("reference.ctl");
    let want = common::simulate_planar_json(&plain)["distance"]
        .as_f64()
        .unwrap();
    for (name, text) in [
        ("bom.ctl", format!("\u{feff}{reference}")),
        ("cr.ctl", reference.replace('\n', "\r")),
    ] {
        let p = dir.join(name);
        std::fs::write(&p, text).unwrap();
        let got = common::simulate_planar_json(&p)["distance"]
            .as_f64()
            .unwrap();
        assert_eq!(got, want, "{name}");
    }
}

#[test]
fn type_errors_say_what_is_expected_and_point_at_the_line() {
    let dir = scratch("bad-types");
    let out = dir.join("out");
    let o = out.to_str().unwrap();
    let cfg = smoke();
    for (set, expect) in [
        (
            "run.seed=18446744073709551616",
            &["run.seed", "out of range", "64-bit"][..],
        ),
        (
            "gp.selection=5",
            &[
                "gp.selection",
                "expected a table",
                "tournament",
                "proportionate",
            ][..],
        ),
        (
            "gp.max_depth=x",
            &["gp.max_depth", "expected an integer"][..],
        ),
        ("problem.body=2d", &["problem.body", "`3d` or `planar`"][..]),
    ] {
        let err = fails(&evobiped(&[
            "evolve", "--config", &cfg, "--out", o, "--set", set,
        ]));
        for e in expect {
            assert!(err.contains(e), "{set}: expected `{e}` in: {err}");
        }
    }
    // A semantic error in a .ctl tail names the offending key's line, not the tail's first.
    let reference = read(&common::configs().join("reference.ctl"));
    let ctl = reference_with_walk(&dir, "dt.ctl", "seconds = 5.0\ndt = 0.5");
    let line = reference.lines().count() + 2;
    let err = simulate_planar_fails(&ctl);
    assert!(
        err.contains(&format!("dt.ctl:{line}:")) && err.contains("dt"),
        "{err}"
    );
    // A TOML error does not echo a 200 KB line.
    let long = write(
        &dir,
        "long.toml",
        &format!("[gp]\npopulation_size = {}\n", "x".repeat(200_000)),
    );
    let err = fails(&evobiped(&["evolve", "--config", &long, "--out", o]));
    assert!(
        err.contains("long.toml") && err.len() < 2_000,
        "{} bytes",
        err.len()
    );
    assert!(!out.exists());
}

#[test]
fn model_structure_is_checked_at_load_and_bench_refuses_a_diverged_run() {
    let dir = scratch("bad-structure");
    let two = write(
        &dir,
        "two-right.toml",
        &BODY3D.replacen("foot = \"left\"", "foot = \"right\"", 1),
    );
    let err = fails(&evobiped(&["model", "--model", &two]));
    assert!(
        err.contains("two-right.toml") && err.contains("second right foot"),
        "{err}"
    );
    // Feet without contact points: `model` warns, `simulate` refuses the body.
    let contacts = "contacts = [[-0.05, -0.025, -0.08], [-0.05, 0.025, -0.08], [0.14, -0.04, -0.08], [0.14, 0.04, -0.08]]\n";
    assert!(BODY3D.contains(contacts));
    let none = write(&dir, "no-contacts.toml", &BODY3D.replace(contacts, ""));
    let o = evobiped(&["model", "--model", &none]);
    ok(&o);
    assert!(
        common::stderr(&o).contains("no contact points"),
        "{}",
        common::stderr(&o)
    );
    let ctl = common::configs().join("reference.ctl");
    let err = fails(&evobiped(&[
        "simulate",
        "--model",
        &none,
        "--controller",
        ctl.to_str().unwrap(),
    ]));
    assert!(
        err.contains("no-contacts.toml") && err.contains("no contact points"),
        "{err}"
    );
    // A body that diverges at once: bench says so instead of printing timings.
    let heavy = write(
        &dir,
        "heavy.toml",
        &BODY3D.replacen("mass = 29.482", "mass = 1e308", 1),
    );
    let err = fails(&within(60, &["bench", "--model", &heavy, "--steps", "100"]));
    assert!(
        err.contains("simulation failed") && err.contains("step"),
        "{err}"
    );
}
