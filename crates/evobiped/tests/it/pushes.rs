//! Pushes end to end: `simulate --push` (a phase-given push starts at the right heel strike,
//! the walk is the unpushed one until then, bad specifications are errors naming the key) and
//! `robustness` (the JSON shape, thread independence); pushes and the slope in `--csv` and
//! `--svg`.

use crate::common::{evobiped, ok, read, scratch, stderr};

const CTL: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../configs/reference.ctl");

fn json(args: &[&str]) -> serde_json::Value {
    let o = evobiped(args);
    ok(&o);
    serde_json::from_slice(&o.stdout).unwrap()
}

/// `simulate --json` of the planar reference walker with `more` arguments.
fn simulate(more: &[&str]) -> serde_json::Value {
    let args = [
        "simulate",
        "--body",
        "planar",
        "--json",
        "--controller",
        CTL,
    ];
    json(&[&args[..], more].concat())
}

/// The reference walk for 6 s without the step stop rule, with `push` if given.
fn walk(push: Option<&str>) -> serde_json::Value {
    let mut args = vec!["--seconds", "6", "--stop-after-steps", "0"];
    if let Some(p) = push {
        args.extend(["--push", p]);
    }
    simulate(&args)
}

#[test]
fn a_phase_push_starts_at_the_right_heel_strike() {
    let plain = walk(None);
    assert!(plain.get("pushes").is_none(), "no pushes, no key");
    let pushed = walk(Some(
        "segment = \"pelvis\", direction = [-1, 0, 0], magnitude_n = 150, duration_s = 0.1, \
         start = { heel_strike = 2, phase = 0 }",
    ));
    let start = pushed["pushes"][0]["start_s"]
        .as_f64()
        .expect("the push started");
    let strikes = |v: &serde_json::Value| v["heel_strikes"].as_array().unwrap().clone();
    let right: Vec<f64> = strikes(&pushed)
        .iter()
        .filter(|h| h["side"] == 0)
        .map(|h| h["time"].as_f64().unwrap())
        .collect();
    assert!((start - right[1]).abs() < 1e-9, "{start} vs {right:?}");
    // Until the push, the walk is the unpushed one, bit for bit; after it, it is not.
    let before = |v: &serde_json::Value| -> Vec<serde_json::Value> {
        strikes(v)
            .into_iter()
            .filter(|h| h["time"].as_f64().unwrap() <= start)
            .collect()
    };
    assert_eq!(before(&plain), before(&pushed));
    assert_ne!(strikes(&plain), strikes(&pushed));
    let impulse = pushed["pushes"][0]["impulse_ns"].as_f64().unwrap();
    assert!((impulse - 15.0).abs() < 1e-9, "{impulse}");
    // A later phase starts later by that fraction of the previous right stride.
    let later = walk(Some(
        "{ segment = \"pelvis\", direction = [1, 0, 0], magnitude_n = 10, duration_s = 0.05, \
         start = { heel_strike = 2, phase = 0.5 } }",
    ));
    let t = later["pushes"][0]["start_s"].as_f64().unwrap();
    let want = right[1] + 0.5 * (right[1] - right[0]);
    assert!((t - want).abs() <= 0.00025 + 1e-9, "{t} vs {want}");
}

#[test]
fn a_slope_is_in_the_report_and_bad_ones_name_the_key() {
    let v = simulate(&["--seconds", "3", "--slope", "-5"]);
    assert_eq!(v["ground"]["slope_percent"], -5.0);
    let flat = walk(None);
    assert!(flat.get("ground").is_none());
    fails_naming(&["--slope", "300"], "ground.slope_percent");
}

#[test]
fn a_step_is_in_the_report_and_bad_ones_name_the_key() {
    let v = simulate(&[
        "--seconds",
        "3",
        "--step-height-cm",
        "-2",
        "--step-distance-m",
        "1.5",
    ]);
    assert_eq!(v["ground"]["step_height_cm"], -2.0);
    assert_eq!(v["ground"]["step_distance_m"], 1.5);
    // The walk before the step is the flat one: the same first heel strikes.
    let flat = simulate(&["--seconds", "3"]);
    let first = |v: &serde_json::Value| v["heel_strikes"][0].clone();
    assert_eq!(first(&v), first(&flat));
    fails_naming(
        &["--step-height-cm", "30", "--step-distance-m", "2"],
        "ground.step_height_cm",
    );
    fails_naming(&["--step-height-cm", "3"], "ground.step_distance_m");
    fails_naming(
        &["--step-height-cm", "3", "--step-distance-m", "0.1"],
        "ground.step_distance_m",
    );
    fails_naming(&["--step-distance-m", "2"], "ground.step_distance_m");
    let o = evobiped(&[
        "robustness",
        "--controller",
        CTL,
        "--body",
        "planar",
        "--steps",
        "50",
    ]);
    assert!(!o.status.success());
    let e = stderr(&o);
    assert!(
        e.contains("--steps") && e.contains("ground.step_height_cm"),
        "{e}"
    );
}

/// `simulate` of the planar reference walker with `more` arguments fails with an error
/// naming `key`.
fn fails_naming(more: &[&str], key: &str) {
    let args = ["simulate", "--body", "planar", "--controller", CTL];
    let o = evobiped(&[&args[..], more].concat());
    assert!(!o.status.success(), "{more:?}");
    let e = stderr(&o);
    assert!(e.contains(key), "{more:?}: {e}");
}

#[test]
fn bad_push_specifications_are_errors_naming_the_key() {
    let base = "segment = \"pelvis\", direction = [1, 0, 0], duration_s = 0.1, start_s = 1";
    for (spec, key) in [
        (format!("{base}, magnitude_n = -5"), "pushes[0].magnitude_n"),
        (
            format!("{base}, magnitude_n = 5, start = {{ heel_strike = 2, phase = 0 }}"),
            "pushes[0].start_s",
        ),
        (format!("{base}, magnitude = 5"), "magnitude"),
        (
            base.replace("pelvis", "pelvic") + ", magnitude_n = 5",
            "pushes[0].segment",
        ),
        (
            base.replace("[1, 0, 0]", "[0, 0, 0]") + ", magnitude_n = 5",
            "pushes[0].direction",
        ),
        ("segment = ".to_string(), "--push"),
    ] {
        fails_naming(&["--push", &spec], key);
    }
}

#[test]
fn robustness_json_has_the_issue_shape_and_ignores_threads() {
    let run = |threads: &str| {
        json(&[
            "robustness",
            "--controller",
            CTL,
            "--body",
            "planar",
            "--json",
            "--magnitudes",
            "0,150",
            "--phases",
            "0,0.5",
            "--slopes",
            "-5,0,5",
            "--steps",
            "-2,1",
            "--threads",
            threads,
        ])
    };
    let one = run("1");
    assert_eq!(one, run("2"));
    let pushes = one["pushes"].as_array().unwrap();
    assert_eq!(
        pushes.len(),
        2 * 2 * 2,
        "forward and backward (planar), 2 magnitudes, 2 phases"
    );
    for p in pushes {
        for key in [
            "direction",
            "magnitude_n",
            "duration_s",
            "phase",
            "survived",
        ] {
            assert!(p.get(key).is_some(), "{key} in {p}");
        }
    }
    let slopes = one["slopes"].as_array().unwrap();
    assert_eq!(slopes.len(), 3);
    for s in slopes {
        for key in ["slope_percent", "distance_m", "fell"] {
            assert!(s.get(key).is_some(), "{key} in {s}");
        }
    }
    let steps = one["steps"].as_array().unwrap();
    assert_eq!(steps.len(), 2);
    for (s, h) in steps.iter().zip([-2.0, 1.0]) {
        assert_eq!(s["height_cm"], h);
        for key in ["distance_m", "fell"] {
            assert!(s.get(key).is_some(), "{key} in {s}");
        }
    }
    // The flat walk is the reference walk (stop_after_steps is 0 in the file).
    let flat = &slopes[1];
    assert_eq!(flat["distance_m"].as_f64().unwrap(), 24.50301398857879);
    // The unpushed walk survives (the reference walker walks 20 s).
    assert!(pushes
        .iter()
        .filter(|p| p["magnitude_n"] == 0.0)
        .all(|p| p["survived"] == true));
}

/// The planar reference walk of 2 s with `more` arguments, written as `--csv` (every 0.01 s)
/// and `--svg` (every 0.1 s): the two files' text.
fn csv_and_svg(name: &str, more: &[&str]) -> (String, String) {
    let dir = scratch(name);
    let (csv, svg) = (dir.join("walk.csv"), dir.join("walk.svg"));
    let args = [
        "simulate",
        "--body",
        "planar",
        "--controller",
        CTL,
        "--seconds",
        "2",
        "--stop-after-steps",
        "0",
        "--csv",
        csv.to_str().unwrap(),
        "--svg",
        svg.to_str().unwrap(),
        "--svg-interval",
        "0.1",
    ];
    ok(&evobiped(&[&args[..], more].concat()));
    (read(&csv), read(&svg))
}

#[test]
fn pushes_and_the_slope_are_in_the_csv_and_the_filmstrip() {
    let (plain_csv, plain_svg) = csv_and_svg("csv-plain", &[]);
    let header = plain_csv.lines().next().unwrap();
    assert!(
        !header.contains("push") && !header.contains("ground"),
        "{header}"
    );
    assert!(!plain_svg.contains("#e67e22"), "no arrow without a push");
    let (csv, svg) = csv_and_svg(
        "csv-pushed",
        &[
            "--slope",
            "4",
            "--push",
            "segment = \"pelvis\", direction = [3, 0, 4], magnitude_n = 50, duration_s = 0.2, \
             start_s = 1",
            "--push",
            "segment = \"upper_torso\", direction = [0, 0, -1], magnitude_n = 20, \
             duration_s = 0.1, start_s = 1.5",
        ],
    );
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    // The plain table's columns first, then the two pushes' and the slope.
    let plain: Vec<&str> = plain_csv.lines().next().unwrap().split(',').collect();
    assert_eq!(header[..plain.len()], plain[..]);
    assert_eq!(
        header[plain.len()..],
        [
            "push0_pelvis_x [N]",
            "push0_pelvis_y [N]",
            "push0_pelvis_z [N]",
            "push1_upper_torso_x [N]",
            "push1_upper_torso_y [N]",
            "push1_upper_torso_z [N]",
            "ground_slope [%]",
        ]
    );
    let n = plain.len();
    let mut acting = [0, 0];
    for row in lines {
        let v: Vec<f64> = row.split(',').map(|x| x.parse().unwrap()).collect();
        let t = v[0];
        // Each push acts over the steps from its start (in whole 0.5 ms steps) to its end.
        let first = if (1.0 - 1e-9..1.2 - 1e-9).contains(&t) {
            acting[0] += 1;
            [30.0, 0.0, 40.0]
        } else {
            [0.0; 3]
        };
        let second = if (1.5 - 1e-9..1.6 - 1e-9).contains(&t) {
            acting[1] += 1;
            [0.0, 0.0, -20.0]
        } else {
            [0.0; 3]
        };
        assert_eq!(v[n..n + 3], first, "t = {t}");
        assert_eq!(v[n + 3..n + 6], second, "t = {t}");
        assert_eq!(v[n + 6], 4.0);
    }
    assert_eq!(acting, [20, 10], "rows with each push acting");
    // The arrows: the filmstrip's figures at 1.0 and 1.1 s (the first push) and 1.5 s (the
    // second), each labelled with its force; the ground line tilted under every figure.
    assert_eq!(svg.matches(">50 N</text>").count(), 2, "{svg}");
    assert_eq!(svg.matches(">20 N</text>").count(), 1);
    let ground: Vec<&str> = svg.lines().filter(|l| l.contains("#8a6d3b")).collect();
    assert_eq!(ground.len(), 21, "a stretch of slope per figure");
    let num = |l: &str, key: &str| -> f64 {
        let at = l.find(&format!(" {key}=\"")).unwrap() + key.len() + 3;
        l[at..].split('"').next().unwrap().parse().unwrap()
    };
    for l in ground {
        let rise = num(l, "y1") - num(l, "y2");
        let run = num(l, "x2") - num(l, "x1");
        assert!((rise / run - 0.04).abs() < 0.002, "{l}");
    }
}

/// A push given by phase is in the table from the step it starts in: with a row every step, the
/// first row with a force is at the push's reported start (the phase start is resolved before
/// the frame is shown, as the push stage resolves it).
#[test]
fn a_phase_push_is_in_the_csv_from_its_first_step() {
    let dir = scratch("csv-phase");
    let csv = dir.join("walk.csv");
    let v = simulate(&[
        "--seconds",
        "3",
        "--stop-after-steps",
        "0",
        "--csv",
        csv.to_str().unwrap(),
        "--csv-interval",
        "0",
        "--push",
        "segment = \"pelvis\", direction = [1, 0, 0], magnitude_n = 30, duration_s = 0.05, \
         start = { heel_strike = 1, phase = 0 }",
    ]);
    let start = v["pushes"][0]["start_s"]
        .as_f64()
        .expect("the push started");
    let text = read(&csv);
    let rows: Vec<Vec<f64>> = text
        .lines()
        .skip(1)
        .map(|r| r.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    let pushed: Vec<f64> = rows
        .iter()
        .filter(|r| r[r.len() - 3] != 0.0)
        .map(|r| r[0])
        .collect();
    assert_eq!(pushed.len(), 100, "0.05 s of 0.5 ms steps");
    assert!((pushed[0] - start).abs() < 1e-9, "{} vs {start}", pushed[0]);
}
