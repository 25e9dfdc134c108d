//! `evobiped evolve` end to end on the walking evaluation: the run folder, bit-exact
//! reproducibility across thread counts, resume after SIGKILL, damaged checkpoints, bad input,
//! and evolving one network with the others fixed from a controller file.

use crate::common;
use crate::common::{
    check_walk_records, configs, evolve_local, fails, ok, read, scratch, simulate_planar_json,
    smoke, smoke_scratch, smoke_search, write,
};
use std::path::Path;
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

const BIN: &str = env!("CARGO_BIN_EXE_evobiped");

fn evolve(args: &[&str]) -> Output {
    Command::new(BIN)
        .arg("evolve")
        .args(args)
        .env("EVOBIPED_LOG", "warn")
        .output()
        .expect("run evobiped")
}

#[test]
fn smoke_run_writes_the_run_folder_and_is_independent_of_threads() {
    check_run_folder_and_thread_independence("evolve-smoke", &smoke(), 12);
}

/// The same with every search mechanism on: the memetic tuning's batches, the horizon and the
/// forward objective give the same bits on 1 and 2 threads, and the new statistics are there.
#[test]
fn search_mechanisms_are_independent_of_threads() {
    let dir = check_run_folder_and_thread_independence("evolve-smoke-search", &smoke_search(), 12);
    let lines: Vec<serde_json::Value> = read(&dir.join("t1/stats.jsonl"))
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    let horizons: Vec<f64> = lines
        .iter()
        .map(|l| l["horizon_s"].as_f64().unwrap())
        .collect();
    assert_eq!(horizons[0], 0.3, "{horizons:?}");
    assert!(
        horizons.windows(2).all(|w| w[1] >= w[0]) && horizons.last() > horizons.first(),
        "the horizon grows: {horizons:?}"
    );
    let mut walks = 0;
    for l in &lines {
        assert!(l["tuning_evaluated"].as_u64().unwrap() > 0, "{l}");
        walks += l["evaluated"].as_u64().unwrap() + l["tuning_evaluated"].as_u64().unwrap();
        assert_eq!(
            l["walks_total"].as_u64().unwrap(),
            walks,
            "walks_total counts tuning"
        );
        assert!(l["best_forward_steps"].is_number() && l["diverged"].is_number());
    }
    // Runs without adaptive terminal selection write no weights.
    assert!(!read(&dir.join("t1/stats.jsonl")).contains("terminal_weights_top"));
    let run: serde_json::Value = serde_json::from_str(&read(&dir.join("t1/run.json"))).unwrap();
    assert_eq!(run["result"]["walks_total"].as_u64().unwrap(), walks);
    assert!(run["result"].get("walks_to_8_steps").is_some());
}

/// Two runs of `cfg` on 1 and 2 threads into `name/t1`, `name/t2`: the run folder (groups of
/// `positions` trees) and the same bits; returns the folder.
fn check_run_folder_and_thread_independence(
    name: &str,
    cfg: &str,
    positions: usize,
) -> std::path::PathBuf {
    let dir = scratch(name);
    let (a, b) = (dir.join("t1"), dir.join("t2"));
    let cfg = cfg.to_string();
    ok(&evolve(&[
        "--config",
        &cfg,
        "--out",
        a.to_str().unwrap(),
        "--threads",
        "1",
    ]));
    ok(&evolve(&[
        "--config",
        &cfg,
        "--out",
        b.to_str().unwrap(),
        "--threads",
        "2",
    ]));
    for f in [
        "run.json",
        "config.toml",
        "checkpoint.bin",
        "stats.jsonl",
        "best.ctl",
        "timings.jsonl",
        "walks.jsonl",
    ] {
        assert!(a.join(f).is_file(), "{f} missing");
    }
    // One duration record per walk, each from one of the run's threads.
    check_walk_records(&a, 0..1);
    check_walk_records(&b, 0..2);
    let stats = read(&a.join("stats.jsonl"));
    let lines: Vec<serde_json::Value> = stats
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    // smoke.toml: generations = 3, so generations 0..=3 unless a group walked 8 steps.
    assert!(!lines.is_empty() && lines.len() <= 4);
    for (g, l) in lines.iter().enumerate() {
        assert_eq!(l["generation"], g as u64);
        for key in [
            "best_fitness",
            "best_steps",
            "best_distance",
            "mean_fitness",
            "mean_size",
        ] {
            assert!(l[key].is_number(), "{key} in {l}");
        }
        assert_eq!(l["positions"].as_array().unwrap().len(), positions);
    }
    // Same bits whatever the thread count; only the timings differ.
    assert_eq!(stats, read(&b.join("stats.jsonl")));
    assert_eq!(read(&a.join("best.ctl")), read(&b.join("best.ctl")));
    assert_eq!(read(&a.join("config.toml")), read(&b.join("config.toml")));
    // best.ctl is a controller file for the walker's sensors, and its best fitness is the
    // maximum over the statistics.
    let walker = biped_sim::walk::Walker::planar();
    let ctl = controller::ctl::parse_ctl(
        &read(&a.join("best.ctl")),
        "best.ctl",
        walker.sensor_names(),
        walker.num_oscillators(),
    )
    .unwrap();
    assert_eq!(ctl.networks.len(), 12);
    let best = lines
        .iter()
        .map(|l| l["best_fitness"].as_f64().unwrap())
        .fold(f64::NEG_INFINITY, f64::max);
    assert!(read(&a.join("best.ctl")).contains(&format!("fitness {best}")));
    // `evobiped simulate` walks best.ctl (its [walk] tail carries the run's walk settings) to
    // the same fitness.
    let walked = simulate_planar_json(&a.join("best.ctl"));
    assert_eq!(walked["fitness"].as_f64().unwrap(), best);
    dir
}

/// The from-scratch mechanisms (symmetric groups of 7 trees, adaptive terminal weights, lexicase
/// over start-speed cases) give the same bits on 1 and 2 threads; `best.ctl` holds all twelve
/// networks, the partners mirrored, and walks as the run scored it (checked by the helper);
/// every generation logs the ten largest terminal weights.
#[test]
fn scratch_mechanisms_are_independent_of_threads() {
    let dir = check_run_folder_and_thread_independence("evolve-smoke-scratch", &smoke_scratch(), 7);
    let best = read(&dir.join("t1/best.ctl"));
    assert!(best.contains("symmetric run"), "{best}");
    // `exclude_constant_sensors`: no network reads a sensor that is always 0 on the planar
    // body (the partners' mirrored networks included).
    let planar = biped_sim::walk::Walker::planar();
    let constant = controller::problem::constant_sensors(&planar);
    let ctl = controller::ctl::parse_ctl(&best, "best.ctl", planar.sensor_names(), 12).unwrap();
    for (k, t) in ctl.networks.iter().enumerate() {
        for n in t.nodes() {
            if let gp_core::NodeKind::Var(v) = n.kind {
                assert!(
                    !constant[v as usize],
                    "f{} reads {}",
                    2 * k,
                    planar.sensor_names()[v as usize]
                );
            }
        }
    }
    let mut walks = 0;
    for l in read(&dir.join("t1/stats.jsonl")).lines() {
        let l: serde_json::Value = serde_json::from_str(l).unwrap();
        // Three fitness cases (the configured start and two more): every case is a walk.
        let (e, t) = (
            l["evaluated"].as_u64().unwrap(),
            l["tuning_evaluated"].as_u64().unwrap(),
        );
        assert!(e % 3 == 0 && t % 3 == 0 && e > 0, "{l}");
        walks += e + t;
        assert_eq!(l["walks_total"].as_u64().unwrap(), walks);
        let top = l["terminal_weights_top"].as_array().expect("logged");
        assert_eq!(top.len(), 10, "{l}");
        let w: Vec<f64> = top.iter().map(|p| p[1].as_f64().unwrap()).collect();
        assert!(top.iter().all(|p| p[0].is_string()));
        assert!(w.windows(2).all(|x| x[0] >= x[1]) && w[0] > 1.0, "{w:?}");
    }
}

/// Evolved walker parameters (`problem.evolved_params`) on the from-scratch mechanisms: two
/// genes (the hips' tonic drive, tied, and the waist's inhibition) are group positions before
/// the 7 symmetric trees; the run is the same on 1 and 2 threads and `simulate` walks best.ctl
/// to its fitness (the helper); every statistics line reports the best group's values inside
/// their ranges; best.ctl's tail writes them; and a run killed and resumed equals the
/// uninterrupted one.
#[test]
fn evolved_walker_parameters_are_genes_that_best_ctl_carries() {
    let cfgdir = scratch("evolve-params-config");
    let text = read(Path::new(&smoke_scratch())).replace(
        "[problem]\n",
        "[problem]\nevolved_params = [{ path = \"neural.oscillators.1.u0+neural.oscillators.4.u0\", min = 3.0, max = 8.0 }, { path = \"neural.oscillators.0.w\", min = 1.5, max = 2.5 }]\n",
    );
    assert!(text.contains("evolved_params"));
    let cfg = write(&cfgdir, "params.toml", &text);
    let dir = check_run_folder_and_thread_independence("evolve-params", &cfg, 9);
    for l in read(&dir.join("t1/stats.jsonl")).lines() {
        let l: serde_json::Value = serde_json::from_str(l).unwrap();
        let s = &l["best_scores"];
        let u0 = s["param:neural.oscillators.1.u0+neural.oscillators.4.u0"]
            .as_f64()
            .unwrap();
        let w = s["param:neural.oscillators.0.w"].as_f64().unwrap();
        assert!((3.0..=8.0).contains(&u0) && (1.5..=2.5).contains(&w), "{l}");
    }
    let best = read(&dir.join("t1/best.ctl"));
    let tail = &best[best.find("[neural]").expect("a [neural] table")..];
    let tail: toml::Table = toml::from_str(tail).unwrap();
    let osc = tail["neural"]["oscillators"].as_array().unwrap();
    let u0 = |k: usize| osc[k]["u0"].as_float().unwrap();
    // One value for both tied numbers, the other oscillators at the defaults, and the values
    // those of the generation whose best is the run's best (best.ctl's group).
    assert_eq!(u0(1), u0(4));
    assert!((3.0..=8.0).contains(&u0(1)), "{}", u0(1));
    assert_eq!(
        osc[2]["u0"].as_float().unwrap(),
        5.5,
        "an oscillator no gene sets"
    );
    let (_, holder) = stats_and_best(&dir.join("t1"));
    let s = &holder["best_scores"];
    assert_eq!(
        u0(1),
        s["param:neural.oscillators.1.u0+neural.oscillators.4.u0"]
            .as_f64()
            .unwrap()
    );
    assert_eq!(
        osc[0]["w"].as_float().unwrap(),
        s["param:neural.oscillators.0.w"].as_f64().unwrap()
    );
    let sets = [
        "--set",
        "gp.population_size=12",
        "--set",
        "gp.generations=6",
    ];
    check_resume_after_sigkill("evolve-resume-params", &cfg, &sets);
}

/// A run folder's `stats.jsonl` lines, and the first line with the run's best fitness (the
/// generation whose best group `best.ctl` holds).
fn stats_and_best(dir: &Path) -> (Vec<serde_json::Value>, serde_json::Value) {
    let lines: Vec<serde_json::Value> = read(&dir.join("stats.jsonl"))
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    let fitness = |l: &serde_json::Value| l["best_fitness"].as_f64().unwrap();
    let top = lines.iter().map(fitness).fold(f64::NEG_INFINITY, f64::max);
    let best = lines.iter().find(|l| fitness(l) == top).unwrap().clone();
    (lines, best)
}

/// Inter-oscillator connections from the run configuration (`problem.connections`) on the
/// from-scratch mechanisms, one of them evolved: best.ctl's tail carries both connections, the
/// evolved one at the gene's value of the generation whose best is the run's and the other as
/// configured, and `simulate` walks best.ctl to the run's fitness; the configured weight
/// changes the run; a connection to a neuron the walker lacks is refused, naming the key, with no folder.
#[test]
fn configured_connections_reach_the_walker_and_best_ctl() {
    let dir = scratch("evolve-connections");
    let links = "connections = [{ from = 8, to = 2, weight = -1.0 }, { from = 2, to = 8, weight = -1.5 }]\n";
    let gene =
        "evolved_params = [{ path = \"neural.connections.0.weight\", min = -2.0, max = 0.0 }]\n";
    let base = read(Path::new(&smoke_scratch()));
    let with = |extra: &str| {
        let text = base.replace("[problem]\n", &format!("[problem]\n{extra}"));
        assert!(text.contains(extra));
        text
    };
    let run = |name: &str, text: &str| {
        let cfg = write(&dir, &format!("{name}.toml"), text);
        let out = dir.join(name);
        ok(&evolve(&["--config", &cfg, "--out", out.to_str().unwrap()]));
        out
    };
    let linked = run("linked", &with(&format!("{links}{gene}")));
    let unlinked = run(
        "unlinked",
        &with(&format!("{}{gene}", links.replace("-1.5", "0.0"))),
    );
    assert_ne!(
        read(&linked.join("stats.jsonl")),
        read(&unlinked.join("stats.jsonl")),
        "the configured weight changes the walks"
    );
    let (_, top) = stats_and_best(&linked);
    let walked = simulate_planar_json(&linked.join("best.ctl"));
    assert_eq!(walked["fitness"], top["best_fitness"]);
    let best = read(&linked.join("best.ctl"));
    let tail: toml::Table = toml::from_str(&best[best.find("[[neural.").unwrap()..]).unwrap();
    let conns = tail["neural"]["connections"].as_array().unwrap();
    assert_eq!(conns.len(), 2);
    let gene_value = top["best_scores"]["param:neural.connections.0.weight"]
        .as_f64()
        .unwrap();
    assert!((-2.0..=0.0).contains(&gene_value), "{gene_value}");
    assert_eq!(conns[0]["weight"].as_float(), Some(gene_value));
    assert_eq!(conns[0]["from"].as_integer(), Some(8));
    assert_eq!(conns[1]["weight"].as_float(), Some(-1.5));
    assert_eq!(conns[1]["to"].as_integer(), Some(8));
    // Out of range: named, and no run folder.
    let cfg = write(
        &dir,
        "bad.toml",
        &with("connections = [{ from = 24, to = 2, weight = -1.0 }]\n"),
    );
    let bad_out = dir.join("bad-run");
    let e = fails(&evolve(&[
        "--config",
        &cfg,
        "--out",
        bad_out.to_str().unwrap(),
    ]));
    assert!(
        e.contains("bad.toml") && e.contains("problem.connections") && e.contains("below 24"),
        "{e}"
    );
    assert!(!bad_out.exists());
}

/// `gp.case_fitness = "min"` over a second time step (`problem.cases = [{ dt }]`): the best
/// group's fitness is the lower of its walks at 0.25 ms (case 0) and 0.5 ms (case 1), as
/// `simulate` replays them from `best.ctl`, both when every group walks both and with
/// `gp.case_top` (only the best walk case 1, for fewer walks); and a horizon with `min_speed`
/// out of reach never grows.
#[test]
fn min_over_time_steps_scores_the_worse_walk_and_min_speed_holds_the_horizon() {
    let dir = scratch("evolve-min-dt");
    let mut total = Vec::new();
    for top in [None, Some("gp.case_top=3")] {
        let out = dir.join(if top.is_some() { "top" } else { "every" });
        let mut args = vec![
            "--set",
            "walk.dt=0.00025",
            "--set",
            "problem.cases=[{ dt = 0.0005 }]",
            "--set",
            "problem.horizon={ start = 0.3, step = 0.3, min_speed = 100.0 }",
            "--set",
            "gp.case_fitness=\"min\"",
            "--set",
            "gp.selection={ method = \"tournament\", size = 3 }",
            "--threads",
            "1",
        ];
        if let Some(t) = top {
            args.extend(["--set", t]);
        }
        evolve_local(&smoke_scratch(), &out, &args);
        let mut best = f64::NEG_INFINITY;
        let mut walks = 0;
        for l in read(&out.join("stats.jsonl")).lines() {
            let l: serde_json::Value = serde_json::from_str(l).unwrap();
            assert_eq!(l["horizon_s"].as_f64().unwrap(), 0.3, "{l}");
            let e = l["evaluated"].as_u64().unwrap();
            if top.is_none() {
                assert!(e % 2 == 0 && e > 0, "two cases, two walks per group: {l}");
            }
            walks += e + l["tuning_evaluated"].as_u64().unwrap();
            best = best.max(l["best_fitness"].as_f64().unwrap());
        }
        total.push(walks);
        let ctl = out.join("best.ctl");
        let fitness = |dt: &str| {
            let o = common::evobiped(&[
                "simulate",
                "--body",
                "planar",
                "--json",
                "--seconds",
                "0.3",
                "--dt",
                dt,
                "--controller",
                ctl.to_str().unwrap(),
            ]);
            ok(&o);
            let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
            v["fitness"].as_f64().unwrap()
        };
        let (coarse, fine) = (fitness("0.0005"), fitness("0.00025"));
        // Here the worse walk is case 1's, so the best is not what case 0 alone would give.
        assert!(coarse < fine, "{top:?}: coarse {coarse}, fine {fine}");
        assert_eq!(
            best, coarse,
            "{top:?}: the best group's fitness is its worse case's"
        );
    }
    assert!(total[1] < total[0], "walks: {total:?}");
}

/// `[problem.horizon] assist` (all four parts: pelvis, yaw, the lateral hinges and the trunk's
/// pitch): every generation's best walked with the aid at the fraction its horizon gives (none
/// at full length, and then no `aided` score), no aided walk counts as a milestone, and
/// `best.ctl` carries the aid its walk had, so `simulate` walks it as the run scored it; once a
/// generation walks at full length, `unaided.ctl` is its best group, which `simulate` walks to
/// that generation's best fitness without any aid.
#[test]
fn a_horizon_aid_fades_as_the_horizon_grows_and_best_ctl_carries_it() {
    let dir = scratch("evolve-horizon-aid");
    let out = dir.join("run");
    evolve_local(
        &smoke_scratch(),
        &out,
        &[
            "--set",
            "problem.body=\"3d\"",
            "--set",
            "walk.seconds=0.6",
            "--set",
            "problem.horizon={ start = 0.3, step = 0.3, assist = { roll = 400.0, roll_damping = 40.0, yaw = 100.0, yaw_damping = 10.0, joints = 300.0, joints_damping = 20.0, pitch = 500.0, pitch_damping = 50.0 } }",
            "--threads",
            "1",
        ],
    );
    let fraction = |h: f64| ((0.6 - h) / (0.6 - 0.3)).clamp(0.0, 1.0);
    let mut last = None;
    for l in read(&out.join("stats.jsonl")).lines() {
        let l: serde_json::Value = serde_json::from_str(l).unwrap();
        let h = l["horizon_s"].as_f64().unwrap();
        let aided = l["best_scores"]["aided"].as_f64();
        if h < 0.6 {
            assert_eq!(aided, Some(fraction(h)), "{l}");
        } else {
            assert_eq!(aided, None, "{l}");
        }
        last = Some((h, l["best_fitness"].as_f64().unwrap()));
    }
    let (h, last_best) = last.expect("statistics were written");
    let simulate = |file: &str, extra: &[&str]| {
        let path = out.join(file);
        let mut args = vec!["simulate", "--json", "--controller", path.to_str().unwrap()];
        args.extend_from_slice(extra);
        let o = common::evobiped(&args);
        ok(&o);
        serde_json::from_slice::<serde_json::Value>(&o.stdout).unwrap()
    };
    // The run reaches the full walk (the horizon grows each generation whose best did not
    // fall), so the file is there; its walk is the last generation's best, unaided.
    assert!(h >= 0.6, "the run reached the full walk: {h}");
    let v = simulate("unaided.ctl", &[]);
    assert!(v.get("assist").is_none(), "{v}");
    assert_eq!(v["fitness"].as_f64(), Some(last_best), "{v}");
    let run: serde_json::Value = serde_json::from_str(&read(&out.join("run.json"))).unwrap();
    assert!(run["result"].is_object(), "{run}");
    assert!(run["result"]["walks_to_8_steps"].is_null(), "{run}");
    // best.ctl carries the aid of the generation whose best it is.
    let (_, best) = stats_and_best(&out);
    let hb = best["horizon_s"].as_f64().unwrap();
    let v = simulate("best.ctl", &[]);
    if hb < 0.6 {
        assert_eq!(
            v["assist"]["roll"].as_f64(),
            Some(400.0 * fraction(hb)),
            "{v}"
        );
        assert_eq!(
            v["assist"]["pitch"].as_f64(),
            Some(500.0 * fraction(hb)),
            "{v}"
        );
    } else {
        assert!(v.get("assist").is_none(), "{v}");
    }
    // `--unaided` walks the file without its aid.
    let v = simulate("best.ctl", &["--unaided"]);
    assert!(v.get("assist").is_none(), "{v}");
}

/// A resumed from-scratch run restores the adaptive terminal weights exactly (they are in the
/// checkpoint's primitive sets).
#[test]
fn resume_with_scratch_mechanisms_equals_an_uninterrupted_run() {
    let sets = [
        "--set",
        "gp.population_size=12",
        "--set",
        "gp.generations=6",
    ];
    check_resume_after_sigkill("evolve-resume-scratch", &smoke_scratch(), &sets);
}

#[test]
fn resume_after_sigkill_equals_an_uninterrupted_run() {
    let sets = [
        "--set",
        "gp.population_size=24",
        "--set",
        "gp.generations=8",
        "--set",
        "walk.seconds=1.0",
    ];
    check_resume_after_sigkill("evolve-resume", &smoke(), &sets);
}

/// With every search mechanism on, a resumed run restores the horizon and continues the
/// memetic tuning exactly.
#[test]
fn resume_with_search_mechanisms_equals_an_uninterrupted_run() {
    let sets = [
        "--set",
        "gp.population_size=12",
        "--set",
        "gp.generations=6",
    ];
    check_resume_after_sigkill("evolve-resume-search", &smoke_search(), &sets);
}

/// Restarts (`gp.restart`) replayed from the history, by the horizon bar and by a score bar
/// (the best group's forward steps, out of reach): a run killed and resumed restarts where
/// the uninterrupted one does, and run.json counts the restarts.
#[test]
fn resume_across_restarts_equals_an_uninterrupted_run() {
    for (name, rule) in [
        (
            "evolve-resume-restart",
            "gp.restart={walks=150,horizon=1.0}",
        ),
        (
            "evolve-resume-restart-score",
            "gp.restart={walks=150,score={name=\"forward_steps\",min=1000.0}}",
        ),
    ] {
        let sets = [
            "--set",
            "gp.population_size=12",
            "--set",
            "gp.generations=6",
            "--set",
            rule,
        ];
        check_resume_after_sigkill(name, &smoke_scratch(), &sets);
        let folder = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
        let run: serde_json::Value =
            serde_json::from_str(&read(&folder.join("whole/run.json"))).unwrap();
        let restarts = run["result"]["restarts"].as_u64().unwrap();
        assert!(restarts >= 2, "{rule}: {run}");
    }
}

/// Run `evobiped args` and kill it (SIGKILL) as soon as `dir`'s stats.jsonl has `lines` lines;
/// the lines it has then.
fn run_and_kill(args: &[&str], dir: &std::path::Path, lines: usize) -> usize {
    let count = || {
        std::fs::read_to_string(dir.join("stats.jsonl"))
            .map(|s| s.lines().count())
            .unwrap_or(0)
    };
    let mut child = Command::new(BIN)
        .args(args)
        .env("EVOBIPED_LOG", "warn")
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let start = Instant::now();
    while count() < lines {
        assert!(
            start.elapsed() < Duration::from_secs(60),
            "run made no progress"
        );
        std::thread::sleep(Duration::from_millis(2));
    }
    child.kill().unwrap();
    child.wait().unwrap();
    count()
}

/// A run of `cfg` with `sets`, and the same run killed (SIGKILL) after two generations and
/// resumed, end with the same bits.
fn check_resume_after_sigkill(name: &str, cfg: &str, sets: &[&str]) {
    let dir = scratch(name);
    let cfg = cfg.to_string();
    let whole = dir.join("whole");
    let mut args = vec!["--config", cfg.as_str(), "--out", whole.to_str().unwrap()];
    args.extend(sets);
    ok(&evolve(&args));
    let total = read(&whole.join("stats.jsonl")).lines().count();
    assert!(total >= 4, "the run should last several generations");

    let cut = dir.join("cut");
    let mut args = vec![
        "evolve",
        "--config",
        cfg.as_str(),
        "--out",
        cut.to_str().unwrap(),
    ];
    args.extend(sets);
    // Killed as soon as two generations are saved: it is then inside the next one.
    let partial = run_and_kill(&args, &cut, 2);
    assert!(partial < total, "the run finished before it was killed");
    // A new run into the same folder is refused; --resume continues it.
    let again = evolve(&["--config", &cfg, "--out", cut.to_str().unwrap()]);
    assert!(fails(&again).contains("already holds a run"));
    ok(&evolve(&["--resume", cut.to_str().unwrap()]));
    assert_eq!(
        read(&cut.join("stats.jsonl")),
        read(&whole.join("stats.jsonl"))
    );
    assert_eq!(read(&cut.join("best.ctl")), read(&whole.join("best.ctl")));
    assert_eq!(
        std::fs::read(cut.join("checkpoint.bin")).unwrap(),
        std::fs::read(whole.join("checkpoint.bin")).unwrap()
    );
}

/// `--resume DIR --generations N` / `--max-evaluations N` continue a finished run as if it had
/// had those limits from the start (the same stats.jsonl and best.ctl as such a run), in steps,
/// recorded in run.json for later resumes (a continuation killed part-way and resumed plainly
/// goes on to the recorded limit); limits under which the run would stop at once are refused,
/// naming where the binding limit comes from, and change nothing; the flags need `--resume`.
#[test]
fn resume_with_larger_limits_equals_a_run_started_with_them() {
    let dir = scratch("evolve-extend");
    let cfg = smoke();
    let base = [
        "--set",
        "gp.population_size=12",
        "--set",
        "walk.seconds=1.0",
    ];
    let args_for = |out: &std::path::Path, more: &[&'static str]| -> Vec<String> {
        let mut args: Vec<String> = vec!["--config".into(), cfg.clone(), "--out".into()];
        args.push(out.to_str().unwrap().into());
        args.extend(base.iter().chain(more).map(|s| s.to_string()));
        args
    };
    let run = |out: &std::path::Path, more: &[&'static str]| {
        let args = args_for(out, more);
        ok(&evolve(
            &args.iter().map(String::as_str).collect::<Vec<_>>(),
        ));
    };
    let final_limits = [
        "--set",
        "gp.generations=30",
        "--set",
        "gp.max_evaluations=1000000",
    ];
    let whole = dir.join("whole");
    run(&whole, &final_limits);
    let part = dir.join("part");
    run(&part, &["--set", "gp.generations=2"]);
    let p = part.to_str().unwrap();
    let marker =
        || -> serde_json::Value { serde_json::from_str(&read(&part.join("run.json"))).unwrap() };
    assert!(marker().get("result").is_some());
    let files = |d: &std::path::Path| -> Vec<String> {
        ["stats.jsonl", "best.ctl", "run.json", "config.toml"]
            .iter()
            .map(|f| read(&d.join(f)))
            .collect()
    };
    // Limits under which the run would stop at once are refused and leave the folder as it is.
    let before = files(&part);
    let e = fails(&evolve(&["--resume", p, "--generations", "2"]));
    assert!(
        e.contains("stop at once") && e.contains("generation 2") && e.contains("--generations"),
        "{e}"
    );
    let e = fails(&evolve(&["--resume", p, "--max-evaluations", "5"]));
    assert!(
        e.contains("generation limit is 2") && e.contains("config.toml"),
        "{e}"
    );
    let e = fails(&evolve(&[
        "--resume",
        p,
        "--generations",
        "10",
        "--max-evaluations",
        "5",
    ]));
    assert!(
        e.contains("walk budget is 5") && e.contains("from --max-evaluations"),
        "{e}"
    );
    assert_eq!(files(&part), before);
    let e = fails(&evolve(&["--config", &cfg, "--generations", "9"]));
    assert!(e.contains("--resume"), "{e}");
    // A run that stopped on config.toml's walk budget, given only more generations.
    let budget = dir.join("budget");
    run(&budget, &["--set", "gp.max_evaluations=30"]);
    let e = fails(&evolve(&[
        "--resume",
        budget.to_str().unwrap(),
        "--generations",
        "50",
    ]));
    assert!(
        e.contains("walk budget is 30") && e.contains("config.toml"),
        "{e}"
    );
    // Step 1: 2 -> 4 generations.
    ok(&evolve(&["--resume", p, "--generations", "4"]));
    assert_eq!(marker()["limits"]["generations"], 4);
    let stats = read(&part.join("stats.jsonl"));
    assert_eq!(stats.lines().count(), 5);
    assert!(read(&whole.join("stats.jsonl")).starts_with(&stats));
    // Step 2: to `whole`'s limits, killed part-way (SIGKILL) and resumed with no flags: the
    // recorded limits carry it to the end (best.ctl's run hash is that of the configuration
    // with its limits, so it equals whole's).
    let args = [
        "evolve",
        "--resume",
        p,
        "--generations",
        "30",
        "--max-evaluations",
        "1000000",
    ];
    let partial = run_and_kill(&args, &part, 8);
    assert!(
        partial < 31,
        "the continuation finished before it was killed"
    );
    let m = marker();
    assert_eq!(m["limits"]["generations"], 30);
    assert!(m.get("result").is_none(), "a run going on has no result");
    ok(&evolve(&["--resume", p]));
    assert!(
        marker().get("result").is_some(),
        "the end writes a new result"
    );
    assert_eq!(
        read(&part.join("stats.jsonl")),
        read(&whole.join("stats.jsonl"))
    );
    assert_eq!(read(&part.join("best.ctl")), read(&whole.join("best.ctl")));
    assert!(read(&part.join("config.toml")).contains("generations = 2"));
}

#[test]
fn damaged_or_foreign_checkpoints_are_refused_and_left_alone() {
    let dir = scratch("evolve-damaged");
    let run = dir.join("run");
    ok(&evolve(&[
        "--config",
        &smoke(),
        "--out",
        run.to_str().unwrap(),
    ]));
    let ck = run.join("checkpoint.bin");
    let good = std::fs::read(&ck).unwrap();
    let stats = read(&run.join("stats.jsonl"));
    let check = |bytes: Vec<u8>, expect: &str| {
        std::fs::write(&ck, &bytes).unwrap();
        let err = fails(&evolve(&["--resume", run.to_str().unwrap()]));
        assert!(err.contains(expect), "expected `{expect}` in: {err}");
        assert!(err.contains("checkpoint.bin"), "file not named: {err}");
        assert_eq!(
            std::fs::read(&ck).unwrap(),
            bytes,
            "checkpoint was overwritten"
        );
        assert_eq!(read(&run.join("stats.jsonl")), stats);
    };
    let mut flipped = good.clone();
    let mid = good.len() / 2;
    flipped[mid] ^= 0x40;
    check(flipped, "checksum");
    check(good[..good.len() - 100].to_vec(), "truncated");
    let mut other_version = good.clone();
    other_version[16..20].copy_from_slice(&99u32.to_le_bytes());
    check(other_version, "version 99");
    check(b"not a checkpoint at all, just text".to_vec(), "magic");
}

#[test]
fn bad_input_is_named_and_writes_nothing() {
    let dir = scratch("evolve-bad");
    let out = dir.join("out");
    let o = out.to_str().unwrap();
    let cfg = smoke();
    let write = |name: &str, text: &str| {
        let p = dir.join(name);
        std::fs::write(&p, text).unwrap();
        p.display().to_string()
    };
    let cases: Vec<(Vec<String>, &str)> = vec![
        (
            vec![
                "--config".into(),
                write("a.toml", "[gp]\npopulaton_size = 5\n"),
            ],
            "populaton_size",
        ),
        (
            vec![
                "--config".into(),
                write("b.toml", "[gp]\nmutation_prob = -0.1\n"),
            ],
            "gp.mutation_prob",
        ),
        (
            vec![
                "--config".into(),
                write("c.toml", "[gp]\ncrossover_prob = 0.5\n"),
            ],
            "gp.crossover_prob",
        ),
        (
            vec![
                "--config".into(),
                cfg.clone(),
                "--set".into(),
                "gp.max_depth=0".into(),
            ],
            "gp.max_depth",
        ),
        (
            vec![
                "--config".into(),
                cfg.clone(),
                "--set".into(),
                "gp.populaton=3".into(),
            ],
            "populaton",
        ),
        (
            vec![
                "--config".into(),
                cfg.clone(),
                "--set".into(),
                "walk.seconds=-1".into(),
            ],
            "walk.seconds",
        ),
        (
            vec![
                "--config".into(),
                cfg.clone(),
                "--set".into(),
                "wlak.seconds=1".into(),
            ],
            "wlak",
        ),
        (
            vec!["--config".into(), write("d.toml", "[walk]\nsecs = 2\n")],
            "secs",
        ),
        (vec!["--config".into(), write("e.toml", "[gp\n")], "e.toml"),
        (
            vec![
                "--config".into(),
                dir.join("missing.toml").display().to_string(),
            ],
            "missing.toml",
        ),
        (
            vec![
                "--config".into(),
                write(
                    "f.toml",
                    "[problem]\nfixed_from = \"nope.ctl\"\nevolve = [\"f0\"]\n",
                ),
            ],
            "nope.ctl",
        ),
        (
            vec![
                "--config".into(),
                write(
                    "g.toml",
                    "[problem]\nfixed_from = \"x.ctl\"\nevolve = [\"f1\"]\n",
                ),
            ],
            "f1",
        ),
    ];
    for (args, expect) in cases {
        let mut a: Vec<&str> = args.iter().map(String::as_str).collect();
        a.extend(["--out", o]);
        let err = fails(&evolve(&a));
        assert!(
            err.contains(expect),
            "{args:?}: expected `{expect}` in: {err}"
        );
        assert!(!err.contains("panicked"), "{err}");
        assert!(!out.exists(), "{args:?} created the run folder");
    }
    let err = fails(&evolve(&[
        "--resume",
        dir.join("nothing").to_str().unwrap(),
    ]));
    assert!(
        err.contains("nothing") && err.contains("run folder"),
        "{err}"
    );
    // --resume takes the run's own configuration.
    let err = fails(&evolve(&["--resume", o, "--config", &cfg]));
    assert!(err.contains("--config"), "{err}");
}

#[test]
fn builtin_default_is_quick_toml() {
    let dir = scratch("evolve-default");
    let out = dir.join("run");
    ok(&evolve(&[
        "--out",
        out.to_str().unwrap(),
        "--set",
        "gp.population_size=4",
        "--set",
        "gp.generations=0",
        "--set",
        "walk.seconds=0.2",
    ]));
    let resolved: toml::Table = toml::from_str(&read(&out.join("config.toml"))).unwrap();
    let quick: toml::Table = toml::from_str(&read(&configs().join("quick.toml"))).unwrap();
    assert_eq!(resolved["gp"]["selection"], quick["gp"]["selection"]);
    assert_eq!(resolved["problem"]["body"], quick["problem"]["body"]);
    assert_eq!(resolved["problem"]["evolve"], quick["problem"]["evolve"]);
    // The built-in config's fixed networks are the built-in copy of configs/reference.ctl (the
    // run starts in any directory), kept in the run folder for --resume.
    assert_eq!(
        read(&out.join("fixed.ctl")),
        read(&configs().join("reference.ctl"))
    );
    assert_eq!(resolved["gp"]["population_size"].as_integer(), Some(4));
    assert_eq!(read(&out.join("stats.jsonl")).lines().count(), 1);
}

#[test]
fn one_network_evolves_the_others_come_from_the_controller_file() {
    let dir = scratch("evolve-fixed");
    let walker = biped_sim::walk::Walker::planar();
    let names = walker.sensor_names();
    // Eleven fixed networks of our own; f0 is a placeholder the GP replaces.
    let mut text = String::from("# test reference\n");
    for k in 0..12 {
        let expr = match k {
            0 => "0.0".to_string(),
            _ => format!("(* {}.25 {})", k, names[(7 * k) % names.len()]),
        };
        text.push_str(&format!("f{} = {expr}\n", 2 * k));
    }
    // The fixed controller's tail configures the walker the networks were made for.
    text.push_str("\n[initial]\nforward_speed = 0.3\n");
    std::fs::create_dir_all(dir.join("sub")).unwrap();
    std::fs::write(dir.join("sub/ref.ctl"), &text).unwrap();
    let cfg = dir.join("sub/waist.toml");
    std::fs::write(
        &cfg,
        "[problem]\nbody = \"planar\"\nfixed_from = \"ref.ctl\"\nevolve = [\"f0\"]\n\
         [gp]\npopulation_size = 8\ngenerations = 2\nmax_depth = 5\ninit_depth_max = 3\n\
         [walk]\nseconds = 0.3\n",
    )
    .unwrap();
    let out = dir.join("run");
    ok(&evolve(&[
        "--config",
        cfg.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]));
    let parse = |src: &str, origin: &str| {
        controller::ctl::parse_ctl(src, origin, names, walker.num_oscillators()).unwrap()
    };
    let reference = parse(&text, "ref.ctl");
    let best = parse(&read(&out.join("best.ctl")), "best.ctl");
    for k in 1..12 {
        assert!(
            best.networks[k].bit_eq(&reference.networks[k]),
            "f{} was not kept fixed",
            2 * k
        );
    }
    // The run keeps its own copy of the fixed controller (for --resume), and best.ctl carries
    // its [initial] table plus the run's [walk], so `evobiped simulate` reproduces the walk.
    assert_eq!(read(&out.join("fixed.ctl")), text);
    let best_text = read(&out.join("best.ctl"));
    assert!(
        best_text.contains("[initial]") && best_text.contains("[walk]"),
        "{best_text}"
    );
    let walked = simulate_planar_json(&out.join("best.ctl"));
    let (lines, top) = stats_and_best(&out);
    assert_eq!(walked["fitness"], top["best_fitness"]);
    // Only position 0 varies in the population.
    let last = lines.last().unwrap();
    let positions = last["positions"].as_array().unwrap();
    for p in &positions[1..] {
        assert_eq!(p["distinct"].as_f64().unwrap(), 1.0 / 8.0);
    }
    assert!(positions[0]["distinct"].as_f64().unwrap() > 1.0 / 8.0);

    // With an evolved walker parameter on a number the fixed controller's tail adds (a
    // connection the built-in walker lacks): the gene is position 0, f0 position 1, and the
    // fixed networks stay fixed; best.ctl's tail keeps the fixed tail's tables with the
    // gene's value, and `simulate` walks it to the run's fitness.
    let with_link = format!("{text}\n[[neural.connections]]\nfrom = 2\nto = 8\nweight = -1.0\n");
    std::fs::write(dir.join("sub/link.ctl"), &with_link).unwrap();
    let gene_cfg = |path: &str| {
        format!(
            "[problem]\nbody = \"planar\"\nfixed_from = \"link.ctl\"\nevolve = [\"f0\"]\n\
             evolved_params = [{{ path = \"{path}\", min = -2.0, max = 0.0 }}]\n\
             [gp]\npopulation_size = 8\ngenerations = 2\nmax_depth = 5\ninit_depth_max = 3\n\
             [walk]\nseconds = 0.3\n"
        )
    };
    std::fs::write(
        dir.join("sub/gene.toml"),
        gene_cfg("neural.connections.0.weight"),
    )
    .unwrap();
    let out = dir.join("gene-run");
    ok(&evolve(&[
        "--config",
        dir.join("sub/gene.toml").to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]));
    let best = parse(&read(&out.join("best.ctl")), "best.ctl");
    let reference = parse(&with_link, "link.ctl");
    for k in 1..12 {
        assert!(
            best.networks[k].bit_eq(&reference.networks[k]),
            "f{}",
            2 * k
        );
    }
    let (lines, top) = stats_and_best(&out);
    assert_eq!(lines[0]["positions"].as_array().unwrap().len(), 13);
    let walked = simulate_planar_json(&out.join("best.ctl"));
    assert_eq!(walked["fitness"], top["best_fitness"]);
    let best_text = read(&out.join("best.ctl"));
    let tail: toml::Table =
        toml::from_str(&best_text[best_text.find("[initial]").unwrap()..]).unwrap();
    assert_eq!(
        tail["neural"]["connections"][0]["weight"].as_float(),
        top["best_scores"]["param:neural.connections.0.weight"].as_f64()
    );
    assert_eq!(tail["initial"]["forward_speed"].as_float(), Some(0.3));
    // A number neither the walker nor the tail has: named, and no run folder.
    std::fs::write(
        dir.join("sub/bad.toml"),
        gene_cfg("neural.connections.1.weight"),
    )
    .unwrap();
    let bad_out = dir.join("bad-run");
    let e = fails(&evolve(&[
        "--config",
        dir.join("sub/bad.toml").to_str().unwrap(),
        "--out",
        bad_out.to_str().unwrap(),
    ]));
    assert!(
        e.contains("problem.evolved_params") && e.contains("neural.connections.1.weight"),
        "{e}"
    );
    assert!(!bad_out.exists());
}

/// The smoke run's `stats.jsonl` and `best.ctl` are pinned byte for byte in
/// `tests/pinned/smoke/`: a refactoring must not change a run. A change that alters results on
/// purpose regenerates them with
/// `EVOBIPED_REPIN=1 cargo test -p evobiped --test it evolve::smoke_run_is_pinned` and says so in
/// CHANGELOG.md.
#[test]
fn smoke_run_is_pinned() {
    let dir = scratch("evolve-pinned");
    let out = dir.join("run");
    ok(&evolve(&[
        "--config",
        &smoke(),
        "--out",
        out.to_str().unwrap(),
    ]));
    let pinned = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/pinned/smoke");
    for f in ["stats.jsonl", "best.ctl"] {
        let got = read(&out.join(f));
        if std::env::var_os("EVOBIPED_REPIN").is_some() {
            std::fs::create_dir_all(&pinned).unwrap();
            std::fs::write(pinned.join(f), &got).unwrap();
            continue;
        }
        let want = read(&pinned.join(f));
        assert!(
            got == want,
            "{f} differs from tests/pinned/smoke/{f} (regenerate with EVOBIPED_REPIN=1 only if the change is meant to alter results)"
        );
    }
}
