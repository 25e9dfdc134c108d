//! `simulate --html` and `report` without a browser (`tests/it/browser.rs` opens the pages): the
//! viewer's size bound and self-containment, the report's files and plots, the command
//! `evolve` prints, and bad arguments (a clear error naming the path, no file left).

use crate::common::{configs, evobiped, fails, ok, read, scratch, smoke_scratch, stdout};
use std::path::Path;

fn reference_3d() -> String {
    configs().join("reference-3d.ctl").display().to_string()
}

/// A page that needs nothing from the network or other files: no external script, style,
/// image or frame.
fn assert_self_contained(html: &str) {
    for bad in [
        "<script src",
        "<link",
        "<img",
        "<iframe",
        "@import",
        "src=\"http",
    ] {
        assert!(
            !html.contains(bad),
            "the page references another file: {bad}"
        );
    }
}

#[test]
fn a_20_s_viewer_stays_under_5_mb_and_is_self_contained() {
    let dir = scratch("report-viewer-size");
    let page = dir.join("walk.html");
    ok(&evobiped(&[
        "simulate",
        "--controller",
        &reference_3d(),
        "--seconds",
        "20",
        "--stop-after-steps",
        "0",
        "--html",
        page.to_str().unwrap(),
    ]));
    let html = read(&page);
    let mb = html.len() as f64 / 1e6;
    assert!(mb < 5.0, "{mb} MB");
    assert_self_contained(&html);
    // 60 fps over 20 s: 1 201 frames of 12 segments.
    let data = html
        .split("id=\"walk-data\">")
        .nth(1)
        .and_then(|s| s.split("</script>").next())
        .unwrap();
    let v: serde_json::Value = serde_json::from_str(data).unwrap();
    assert_eq!(v["n"], 1201);
    assert_eq!(v["pose"].as_array().unwrap().len(), 1201 * 12 * 7);
    assert_eq!(v["nseg"], 12);
    for plot in [
        "gait_hip",
        "gait_knee",
        "gait_ankle",
        "gait_grf",
        "gait_neurons",
        "gait_muscles",
    ] {
        assert!(
            html.contains(&format!("data-plot=\"{plot}\"")),
            "{plot} missing"
        );
    }
    // Labelled with units, over the gait cycle of a walk with many cycles.
    assert!(html.contains("angle [deg]") && html.contains("force [N]"));
    assert!(html.contains("gait cycle [% from right heel strike;"));
}

#[test]
fn the_viewer_leaves_the_walk_unchanged() {
    let dir = scratch("report-viewer-same-walk");
    let page = dir.join("walk.html");
    let plain = evobiped(&["simulate", "--controller", &reference_3d(), "--json"]);
    let viewed = evobiped(&[
        "simulate",
        "--controller",
        &reference_3d(),
        "--json",
        "--html",
        page.to_str().unwrap(),
    ]);
    ok(&plain);
    ok(&viewed);
    let a: serde_json::Value = serde_json::from_slice(&plain.stdout).unwrap();
    let b: serde_json::Value = serde_json::from_slice(&viewed.stdout).unwrap();
    assert_eq!(
        a["distance"].as_f64().unwrap().to_bits(),
        b["distance"].as_f64().unwrap().to_bits()
    );
    assert_eq!(a["steps"], b["steps"]);
}

#[test]
fn a_tiny_run_reports_every_plot_as_svg_and_evolve_names_the_command() {
    let dir = scratch("report-run");
    let run = dir.join("run");
    let o = evobiped(&[
        "evolve",
        "--config",
        &smoke_scratch(),
        "--out",
        run.to_str().unwrap(),
    ]);
    ok(&o);
    let line = format!("report: evobiped report {}", run.display());
    assert!(stdout(&o).lines().any(|l| l == line), "{}", stdout(&o));
    ok(&evobiped(&["report", run.to_str().unwrap()]));
    let html = read(&run.join("report.html"));
    assert_self_contained(&html);
    let plots = run.join("report-plots");
    let mut names: Vec<String> = std::fs::read_dir(&plots)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    assert_eq!(
        names,
        [
            "distance.svg",
            "diverged.svg",
            "diversity.svg",
            "fitness.svg",
            "horizon.svg",
            "steps.svg",
            "terminal_weights.svg",
            "tree_size.svg",
            "walks.svg"
        ]
    );
    for n in &names {
        let svg = read(&plots.join(n));
        assert!(
            svg.starts_with("<svg xmlns=\"http://www.w3.org/2000/svg\""),
            "{n}"
        );
        assert!(svg.contains(">generation</text>"), "{n}: no x label");
        // The page inlines the very same drawing.
        assert!(html.contains(&svg), "{n} is not the page's plot");
    }
    // The best controller's formulas, one per network, and the viewer of its walk.
    assert_eq!(html.matches("<pre class=\"f\">").count(), 12);
    assert!(html.contains("f0 (waist_pitch) = "));
    assert!(html.contains("id=\"walk-data\""));
    // Rows of stats.jsonl are the report's generations.
    let rows = read(&run.join("stats.jsonl")).lines().count();
    assert!(html.contains(&format!("generations:{rows}")));
}

fn assert_nothing_written(paths: &[&Path]) {
    for p in paths {
        assert!(!p.exists(), "{} was left behind", p.display());
    }
}

#[test]
fn bad_report_arguments_name_the_path_and_leave_no_file() {
    let dir = scratch("report-bad");
    let missing = dir.join("no-such-run");
    let err = fails(&evobiped(&["report", missing.to_str().unwrap()]));
    assert!(
        err.contains(&format!("RUN_DIR {}", missing.display())),
        "{err}"
    );

    let empty = dir.join("empty");
    std::fs::create_dir_all(&empty).unwrap();
    let err = fails(&evobiped(&["report", empty.to_str().unwrap()]));
    assert!(
        err.contains(&format!("{}: missing", empty.join("stats.jsonl").display())),
        "{err}"
    );
    assert_nothing_written(&[&empty.join("report.html"), &empty.join("report-plots")]);

    // A run folder with a damaged stats line and one without best.ctl.
    let run = dir.join("run");
    std::fs::create_dir_all(&run).unwrap();
    std::fs::write(run.join("stats.jsonl"), "{\"generation\":0}\n{oops\n").unwrap();
    std::fs::write(run.join("best.ctl"), read(&configs().join("reference.ctl"))).unwrap();
    std::fs::write(run.join("config.toml"), "[problem]\nbody = \"planar\"\n").unwrap();
    let err = fails(&evobiped(&["report", run.to_str().unwrap()]));
    assert!(
        err.contains(&format!("{}:2:", run.join("stats.jsonl").display())),
        "{err}"
    );
    std::fs::write(
        run.join("stats.jsonl"),
        "{\"generation\":0,\"best_fitness\":1}\n",
    )
    .unwrap();
    ok(&evobiped(&[
        "report",
        run.to_str().unwrap(),
        "--out",
        dir.join("ok.html").to_str().unwrap(),
    ]));
    std::fs::remove_file(run.join("best.ctl")).unwrap();
    let err = fails(&evobiped(&["report", run.to_str().unwrap()]));
    assert!(
        err.contains(&format!("{}: missing", run.join("best.ctl").display())),
        "{err}"
    );
    std::fs::write(run.join("best.ctl"), read(&configs().join("reference.ctl"))).unwrap();

    // Unwritable --out: a missing folder, a folder.
    let nowhere = dir.join("nowhere").join("r.html");
    let err = fails(&evobiped(&[
        "report",
        run.to_str().unwrap(),
        "--out",
        nowhere.to_str().unwrap(),
    ]));
    assert!(
        err.contains(&format!("--out {}", nowhere.display())),
        "{err}"
    );
    assert_nothing_written(&[&dir.join("nowhere")]);
    let err = fails(&evobiped(&[
        "report",
        run.to_str().unwrap(),
        "--out",
        run.to_str().unwrap(),
    ]));
    assert!(err.contains("is a folder"), "{err}");
    let err = fails(&evobiped(&["report", run.to_str().unwrap(), "--fps", "0"]));
    assert!(err.contains("--fps"), "{err}");
    assert_nothing_written(&[&run.join("report.html"), &run.join("report-plots")]);
}

#[test]
fn bad_html_arguments_name_the_path_and_leave_no_file() {
    let dir = scratch("report-bad-html");
    let nowhere = dir.join("nowhere").join("w.html");
    let err = fails(&evobiped(&[
        "simulate",
        "--controller",
        &reference_3d(),
        "--seconds",
        "0.1",
        "--html",
        nowhere.to_str().unwrap(),
    ]));
    assert!(
        err.contains(&format!("--html {}", nowhere.display())),
        "{err}"
    );
    assert_nothing_written(&[&dir.join("nowhere")]);
    let err = fails(&evobiped(&[
        "simulate",
        "--controller",
        &reference_3d(),
        "--html",
        dir.to_str().unwrap(),
    ]));
    assert!(err.contains("is a folder"), "{err}");
    let page = dir.join("w.html");
    for fps in ["0", "-5", "5000"] {
        let err = fails(&evobiped(&[
            "simulate",
            "--controller",
            &reference_3d(),
            "--seconds",
            "0.1",
            "--fps",
            fps,
            "--html",
            page.to_str().unwrap(),
        ]));
        assert!(err.contains("--fps"), "{fps}: {err}");
    }
    assert_nothing_written(&[&page]);
}
