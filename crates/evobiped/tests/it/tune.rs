//! End-to-end tests of `evobiped tune`: a short run on the reference structure gives the same
//! controller and log whatever the thread count, keeps every network's shape, and bad
//! arguments are errors that write nothing.

use crate::common::{configs, evobiped, scratch, stderr};

fn structure() -> String {
    configs()
        .join("reference-structure.ctl")
        .to_str()
        .unwrap()
        .to_string()
}

/// `tune --controller <the structure> --out OUT`, to be extended.
fn tune_args(out: &std::path::Path) -> Vec<String> {
    [
        "tune",
        "--controller",
        &structure(),
        "--out",
        out.to_str().unwrap(),
    ]
    .map(String::from)
    .to_vec()
}

fn run_tune(args: &[String]) -> std::process::Output {
    evobiped(&args.iter().map(String::as_str).collect::<Vec<_>>())
}

/// Runs a 3-generation tune with `threads` threads; returns (controller text, log without the
/// wall-clock field).
fn short_run(dir: &std::path::Path, threads: &str) -> (String, Vec<String>) {
    let out = dir.join(format!("t{threads}.ctl"));
    let log = dir.join(format!("t{threads}.jsonl"));
    let o = evobiped(&[
        "tune",
        "--controller",
        &structure(),
        "--out",
        out.to_str().unwrap(),
        "--body",
        "planar",
        "--seconds",
        "0.5",
        "--generations",
        "3",
        "--population",
        "6",
        "--seed",
        "11",
        "--tie",
        "1:4,2:5,3:6,7:11",
        "--networks",
        "0,1,2,3,7",
        "--params",
        "initial.forward_speed",
        "--threads",
        threads,
        "--log",
        log.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = std::fs::read_to_string(&out).unwrap();
    // The header records the wall time; everything else must match.
    let text: String = text
        .lines()
        .filter(|l| !l.contains(" s wall"))
        .collect::<Vec<_>>()
        .join("\n");
    let lines = std::fs::read_to_string(&log)
        .unwrap()
        .lines()
        .map(|l| {
            let mut v: serde_json::Value = serde_json::from_str(l).unwrap();
            v.as_object_mut().unwrap().remove("wall_s");
            v.to_string()
        })
        .collect();
    (text, lines)
}

#[test]
fn tune_is_deterministic_whatever_the_thread_count_and_keeps_the_structure() {
    let dir = scratch("tune-det");
    let (a, log_a) = short_run(&dir, "1");
    let (b, log_b) = short_run(&dir, "2");
    assert_eq!(log_a.len(), 3);
    assert_eq!(log_a, log_b);
    assert_eq!(a, b);
    // Same networks shape as the structure: every line `fN = ...` has the same symbols once
    // the numbers are blanked out.
    let shape = |text: &str| -> Vec<String> {
        text.lines()
            .filter(|l| l.starts_with('f') && l.contains(" = "))
            .map(|l| {
                l.split_whitespace()
                    .map(|t| {
                        let core = t.trim_matches(|c| c == '(' || c == ')');
                        if core.parse::<f64>().is_ok() {
                            t.replace(core, "#")
                        } else {
                            t.to_string()
                        }
                    })
                    .collect::<Vec<_>>()
                    .join(" ")
            })
            .collect()
    };
    let original = std::fs::read_to_string(structure()).unwrap();
    assert_eq!(shape(&a), shape(&original));
    assert!(a.contains("tuned by `evobiped tune`"), "{a}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn bad_tune_arguments_are_errors_and_write_nothing() {
    let dir = scratch("tune-bad");
    let out = dir.join("never.ctl");
    for extra in [
        vec!["--params", "neural.nothing_here"],
        vec!["--tie", "1:2"],
        vec!["--networks", "12"],
        vec!["--seconds", "0"],
        vec!["--vary", "initial.sideways=0.1"],
        vec!["--vary", "initial.lateral_speed"],
        vec!["--vary", "initial.lateral_speed=x"],
        vec!["--also-step", "rk4"],
        vec!["--also-step", "verlet:0.0005"],
        vec!["--also-step", "euler:0"],
        vec!["--also-step", "euler:x"],
    ] {
        let mut args = tune_args(&out);
        args.extend(
            ["--generations", "1"]
                .iter()
                .chain(&extra)
                .map(|a| a.to_string()),
        );
        let o = run_tune(&args);
        assert!(!o.status.success(), "{extra:?} should fail");
        assert!(stderr(&o).contains("error"), "{extra:?}: {}", stderr(&o));
        assert!(!out.exists(), "{extra:?} wrote {}", out.display());
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// The start fitness a tune reports (`tuning fitness: start X, ...` in the header).
fn start_fitness(t: &str) -> f64 {
    t.lines()
        .find(|l| l.contains("tuning fitness: start"))
        .unwrap()
        .split_whitespace()
        .nth(4)
        .unwrap()
        .trim_end_matches(',')
        .parse()
        .unwrap()
}

/// `--vary` walks each candidate from the varied starts too: the header says so, and the run
/// scores differently from the same run without it (the mean over three starts). `--also-step`
/// walks it with another integrator and time step too and scores the worst walk: with a
/// 5 ms step, at which the walker falls sooner, the start scores lower.
#[test]
fn tune_vary_scores_the_mean_over_varied_starts() {
    let dir = scratch("tune-vary");
    // A one-generation planar tune of network 0 with `extra` options; the controller written.
    let run = |name: &str, extra: &[&str]| {
        let out = dir.join(format!("{name}.ctl"));
        let mut args = tune_args(&out);
        args.extend(
            [
                "--body",
                "planar",
                "--seconds",
                "1",
                "--generations",
                "1",
                "--population",
                "4",
                "--networks",
                "0",
                "--threads",
                "2",
            ]
            .iter()
            .chain(extra)
            .map(|a| a.to_string()),
        );
        let o = run_tune(&args);
        assert!(o.status.success(), "{}", stderr(&o));
        std::fs::read_to_string(&out).unwrap()
    };
    let plain = run("plain", &[]);
    let varied = run("varied", &["--vary", "initial.forward_speed=-0.5:0.5"]);
    assert!(
        varied.contains("robust: each candidate also walked from 2 varied starts"),
        "{varied}"
    );
    assert!(!plain.contains("robust:"));
    assert_ne!(start_fitness(&plain), start_fitness(&varied));

    let stepped = run("stepped", &["--also-step", "euler:0.005"]);
    assert!(
        stepped.contains("each candidate also walked with euler:0.005; fitness = the worst walk"),
        "{stepped}"
    );
    assert!(
        start_fitness(&stepped) < start_fitness(&plain),
        "{} vs {}",
        start_fitness(&stepped),
        start_fitness(&plain)
    );
    let _ = std::fs::remove_dir_all(&dir);
}
