//! `evobiped report RUN_DIR [--out FILE.html]`: a run's story as one self-contained page.
//!
//! From the run folder (`rundir.rs`): `stats.jsonl` (one object per generation) gives best /
//! median / mean fitness, the best walk's steps and distance, tree sizes and diversity per
//! network, and, where the run has them, the walks per generation (memetic tuning included),
//! the evaluation horizon, the diverged walks and the adaptive terminal weights; `best.ctl`
//! gives the best controller's simplified formulas and is walked (as the run scored it, or for
//! `--seconds`) into the embedded viewer ([`crate::viewer`]); `config.toml` names the body.
//!
//! The plots are also written as SVG files for papers, `<stem>-plots/<name>.svg` beside the
//! page (the same drawing the page inlines, [`crate::plot`]). The page's self-check
//! (`<body data-selfcheck>`): `{ready, errors, generations, plots, viewer, messages}`, `plots`
//! counting the run plots the browser laid out.
//!
//! Every input is read and every plot and the walk are made before anything is written; the
//! outputs are checked first, and each file is written atomically.

use crate::fsutil::{check_writable, write_atomic};
use crate::plot::{esc, Line, LinePlot, PALETTE};
use crate::simulate::{file_name, load_walker_and_controller, walk_summary};
use crate::viewer::{self, Viewer, ViewerRecorder};
use anyhow::{bail, Context, Result};
use biped_sim::model::cut;
use biped_sim::{BodyKind, Recorder};
use clap::Args;
use serde_json::Value;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// Arguments of `evobiped report`.
#[derive(Args, Debug)]
pub struct ReportArgs {
    /// The run folder (`evobiped evolve --out DIR`): stats.jsonl, best.ctl, config.toml.
    #[arg(value_name = "RUN_DIR")]
    run_dir: PathBuf,
    /// The report page (default RUN_DIR/report.html); the plots as SVG files go to the folder
    /// `<stem>-plots` beside it.
    #[arg(long, value_name = "FILE.html")]
    out: Option<PathBuf>,
    /// Walk best.ctl for this many seconds in the viewer (default: the file's [walk] seconds,
    /// the horizon the run scored it over).
    #[arg(long, value_name = "S")]
    seconds: Option<f64>,
    /// Frames per second of the viewer (default 60).
    #[arg(long, value_name = "N")]
    fps: Option<f64>,
}

/// One generation's row of `stats.jsonl`.
struct Rows(Vec<Value>);

impl Rows {
    /// `stats.jsonl` of `path`; an unreadable file, a bad line or no line is an error naming
    /// the file (and the line).
    fn read(path: &Path) -> Result<Rows> {
        let text = std::fs::read_to_string(path).with_context(|| format!("{}", path.display()))?;
        let mut rows = Vec::new();
        for (i, line) in text.lines().enumerate() {
            if line.trim().is_empty() {
                continue;
            }
            let v: Value = serde_json::from_str(line)
                .map_err(|e| anyhow::anyhow!("{}:{}: {e}", path.display(), i + 1))?;
            if !v.is_object() {
                bail!("{}:{}: not a JSON object", path.display(), i + 1);
            }
            rows.push(v);
        }
        if rows.is_empty() {
            bail!("{}: no generations yet (the file is empty)", path.display());
        }
        Ok(Rows(rows))
    }

    fn generation(&self, i: usize) -> f64 {
        self.0[i]
            .get("generation")
            .and_then(Value::as_f64)
            .unwrap_or(i as f64)
    }

    /// Whether some row has `key`.
    fn has(&self, key: &str) -> bool {
        self.0.iter().any(|r| r.get(key).is_some())
    }

    /// `(generation, row[key])` per row, NaN where absent or not a number.
    fn series(&self, f: impl Fn(&Value) -> Option<f64>) -> Vec<(f64, f64)> {
        (0..self.0.len())
            .map(|i| (self.generation(i), f(&self.0[i]).unwrap_or(f64::NAN)))
            .collect()
    }

    fn key(&self, key: &str) -> Vec<(f64, f64)> {
        self.series(|r| r.get(key).and_then(Value::as_f64))
    }

    /// Number of GP positions (trees per group).
    fn positions(&self) -> usize {
        self.0
            .iter()
            .filter_map(|r| r.get("positions").and_then(Value::as_array).map(Vec::len))
            .max()
            .unwrap_or(0)
    }
}

fn plot(name: &str, title: &str, y_label: &str, lines: Vec<Line>) -> LinePlot {
    LinePlot {
        name: name.into(),
        title: title.into(),
        x_label: "generation".into(),
        y_label: y_label.into(),
        lines,
        x_range: None,
        x_integer: true,
    }
}

/// Position k's name of `n`: the evolved walker parameters `genes` come first (`param
/// forward_speed`, [`short_param`]), then the networks ([`network_name`]).
fn position_name(k: usize, n: usize, genes: &[String]) -> String {
    if genes.len() < n {
        if let Some(g) = genes.get(k) {
            return format!("param {}", short_param(g));
        }
        return network_name(k - genes.len(), n - genes.len());
    }
    network_name(k, n)
}

/// A gene's name short enough for a plot legend: `initial.forward_speed` -> `forward_speed`,
/// `neural.oscillators.9.u0+neural.oscillators.10.u0` -> `osc9.u0+osc10.u0`.
fn short_param(name: &str) -> String {
    name.split('+')
        .map(|p| {
            p.replace("neural.oscillators.", "osc")
                .replace("neural.connections.", "conn")
                .replace("neural.sigmoid.", "sigmoid.")
                .replace("initial.", "")
        })
        .collect::<Vec<_>>()
        .join("+")
}

/// Network position k's name: the network's (`f0`, `f2`, ...) for 12 positions; for a
/// symmetric run (`problem.symmetric`: one position per central oscillator and per mirror
/// pair, in `LAYOUT` order, as `controller::mirror::Symmetry`) the network and its mirror's,
/// `f2|f8`; else `tree k`.
fn network_name(k: usize, n: usize) -> String {
    let layout = &biped_sim::oscillators::LAYOUT;
    let symmetric: Vec<usize> = (0..layout.len())
        .filter(|&i| layout[i].mirror >= i)
        .collect();
    if n == layout.len() {
        layout[k].network.to_string()
    } else if n == symmetric.len() {
        let o = &layout[symmetric[k]];
        if o.mirror == symmetric[k] {
            o.network.to_string()
        } else {
            format!("{}|{}", o.network, layout[o.mirror].network)
        }
    } else {
        format!("tree {k}")
    }
}

/// The run's plots, those whose fields the rows have; `genes` names the evolved walker
/// parameters, the groups' first positions (`problem.evolved_params`).
fn run_plots(rows: &Rows, genes: &[String]) -> Vec<LinePlot> {
    let mut out = Vec::new();
    let line = |label: &str, key: &str, c: usize| Line::new(label, rows.key(key), PALETTE[c % 10]);
    out.push(plot(
        "fitness",
        "Fitness per generation",
        "fitness [-]",
        vec![
            line("best", "best_fitness", 2),
            line("median", "median_fitness", 0),
            line("mean", "mean_fitness", 1),
        ],
    ));
    out.push(plot(
        "steps",
        "Best walk: steps",
        "steps [-]",
        vec![line("best group's steps", "best_steps", 4)],
    ));
    out.push(plot(
        "distance",
        "Best walk: distance",
        "distance [m]",
        vec![line("best group's distance", "best_distance", 6)],
    ));
    let n = rows.positions();
    let pos = |k: usize, field: &'static str| {
        rows.series(move |r| r.get("positions")?.as_array()?.get(k)?.get(field)?.as_f64())
    };
    if n > 0 {
        let mut sizes: Vec<Line> = (0..n)
            .map(|k| {
                Line::new(
                    &position_name(k, n, genes),
                    pos(k, "mean_size"),
                    PALETTE[k % 10],
                )
            })
            .collect();
        let mut all = line("all trees", "mean_size", 0);
        all.color = "black".into();
        all.dashed = true;
        sizes.push(all);
        out.push(plot(
            "tree_size",
            "Mean tree size per network",
            "nodes [-]",
            sizes,
        ));
        let mut div: Vec<Line> = (0..n)
            .map(|k| {
                Line::new(
                    &position_name(k, n, genes),
                    pos(k, "distinct"),
                    PALETTE[k % 10],
                )
            })
            .collect();
        let mut groups = line("whole groups", "distinct_groups", 0);
        groups.color = "black".into();
        groups.width = 2.5;
        div.push(groups);
        out.push(plot(
            "diversity",
            "Diversity: distinct trees per network",
            "distinct fraction [0-1]",
            div,
        ));
    }
    if !genes.is_empty() {
        let values: Vec<Line> = genes
            .iter()
            .enumerate()
            .map(|(i, g)| {
                let key = format!("param:{g}");
                let v = rows.series(|r| r.get("best_scores")?.get(&key)?.as_f64());
                Line::new(&short_param(g), v, PALETTE[i % 10])
            })
            .collect();
        out.push(plot(
            "evolved_params",
            "Evolved walker parameters: the best group's values",
            "value [units of each parameter]",
            values,
        ));
    }
    if rows.has("walks_total") || rows.has("evaluated") {
        let mut walks = Vec::new();
        if rows.has("walks_total") {
            let total = rows.key("walks_total");
            let per: Vec<(f64, f64)> = total
                .iter()
                .enumerate()
                .map(|(i, &(g, w))| (g, if i == 0 { w } else { w - total[i - 1].1 }))
                .collect();
            walks.push(Line::new("all walks", per, PALETTE[0]));
        }
        if rows.has("evaluated") {
            walks.push(line("population", "evaluated", 1));
        }
        if rows.has("tuning_evaluated") {
            walks.push(line("memetic tuning", "tuning_evaluated", 4));
        }
        out.push(plot("walks", "Walks per generation", "walks [-]", walks));
    }
    if rows.has("horizon_s") || rows.has("horizon") {
        let key = if rows.has("horizon_s") {
            "horizon_s"
        } else {
            "horizon"
        };
        out.push(plot(
            "horizon",
            "Evaluation horizon",
            "horizon [s]",
            vec![line("walk length scored", key, 3)],
        ));
    }
    if rows.has("diverged") || rows.has("nonfinite") {
        let mut l = Vec::new();
        if rows.has("diverged") {
            l.push(line("diverged walks", "diverged", 2));
        }
        if rows.has("nonfinite") {
            l.push(line("non-finite evaluations", "nonfinite", 6));
        }
        out.push(plot(
            "diverged",
            "Diverged walks per generation",
            "walks [-]",
            l,
        ));
    }
    if rows.has("terminal_weights_top") {
        // The terminals on the last generation's top list, followed back through the run
        // (a gap where a terminal was not on that generation's list).
        let top = |r: &Value| -> Vec<(String, f64)> {
            r.get("terminal_weights_top")
                .and_then(Value::as_array)
                .map(|a| {
                    a.iter()
                        .filter_map(|p| {
                            Some((p.get(0)?.as_str()?.to_string(), p.get(1)?.as_f64()?))
                        })
                        .collect()
                })
                .unwrap_or_default()
        };
        let last = rows
            .0
            .iter()
            .rev()
            .map(top)
            .find(|t| !t.is_empty())
            .unwrap_or_default();
        let lines: Vec<Line> = last
            .iter()
            .take(10)
            .enumerate()
            .map(|(c, (name, _))| {
                let name = name.clone();
                Line::new(
                    &name.clone(),
                    rows.series(move |r| top(r).iter().find(|(n, _)| *n == name).map(|p| p.1)),
                    PALETTE[c % 10],
                )
            })
            .collect();
        if !lines.is_empty() {
            out.push(plot(
                "terminal_weights",
                "Adaptive terminal weights (the last generation's top 10)",
                "weight [-]",
                lines,
            ));
        }
    }
    out
}

/// The built-in body the run used, `[problem] body` of its `config.toml` (the default 3D body
/// when the file has no such key), and the paths of its evolved walker parameters
/// (`problem.evolved_params`, in position order).
fn run_setup(config: &Path) -> Result<(BodyKind, Vec<String>)> {
    let text = std::fs::read_to_string(config).with_context(|| format!("{}", config.display()))?;
    let v: toml::Value = toml::from_str(&text)
        .map_err(|e| anyhow::anyhow!("{}: {}", config.display(), cut(e.message().trim(), 300)))?;
    // Each gene as the run names it (`EvolvedParam::name`, the name of its `param:` score).
    let genes = match v.get("problem").and_then(|p| p.get("evolved_params")) {
        None => Vec::new(),
        Some(g) => g
            .clone()
            .try_into::<Vec<evobiped::runconfig::EvolvedParamSection>>()
            .map_err(|e| {
                anyhow::anyhow!(
                    "{}: problem.evolved_params: {}",
                    config.display(),
                    cut(e.message().trim(), 300)
                )
            })?
            .iter()
            .map(|e| e.gene().name())
            .collect(),
    };
    let body = match v.get("problem").and_then(|p| p.get("body")) {
        None => Ok(BodyKind::default()),
        Some(b) => b.clone().try_into::<BodyKind>().map_err(|e| {
            anyhow::anyhow!(
                "{}: problem.body: {}",
                config.display(),
                cut(e.message().trim(), 300)
            )
        }),
    }?;
    Ok((body, genes))
}

/// A recorder slot for the viewer alone.
struct Only(ViewerRecorder);

impl Recorder for Only {
    fn interval(&self) -> f64 {
        0.0
    }
    fn record(&mut self, frame: &biped_sim::Frame<'_>) {
        self.0.offer(frame);
    }
}

/// Run `evobiped report`.
pub fn run(args: ReportArgs) -> Result<()> {
    let dir = &args.run_dir;
    match std::fs::metadata(dir) {
        Ok(m) if m.is_dir() => {}
        Ok(_) => bail!("RUN_DIR {}: not a folder", dir.display()),
        Err(e) => bail!("RUN_DIR {}: {e}", dir.display()),
    }
    let stats = dir.join("stats.jsonl");
    if !stats.is_file() {
        bail!(
            "{}: missing; is {} a run folder (evobiped evolve --out DIR)?",
            stats.display(),
            dir.display()
        );
    }
    let best = dir.join("best.ctl");
    if !best.is_file() {
        bail!(
            "{}: missing (the run has no best controller yet)",
            best.display()
        );
    }
    if let Some(s) = args.seconds {
        if !(s.is_finite() && s > 0.0) {
            bail!("--seconds: must be a positive number of seconds, got {s}");
        }
    }
    let fps = args.fps.unwrap_or(viewer::DEFAULT_FPS);
    if !(fps.is_finite() && fps > 0.0) {
        bail!("--fps: must be a positive number of frames per second, got {fps}");
    }
    let out = args.out.clone().unwrap_or_else(|| dir.join("report.html"));
    check_writable(&out, "--out")?;
    let stem = out
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "report".into());
    let plots_dir = out
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."))
        .join(format!("{stem}-plots"));
    if plots_dir.exists() && !plots_dir.is_dir() {
        bail!(
            "--out {}: the plots folder {} is a file",
            out.display(),
            plots_dir.display()
        );
    }

    let rows = Rows::read(&stats)?;
    let config = dir.join("config.toml");
    let (body, genes) = if config.is_file() {
        run_setup(&config)?
    } else {
        (BodyKind::default(), Vec::new())
    };
    let plots = run_plots(&rows, &genes);

    // The best controller: its formulas, and its walk for the viewer.
    let (base, body_name, ctl) = load_walker_and_controller(&best, None, body)?;
    let over = controller::Overrides {
        seconds: args.seconds,
        ..controller::Overrides::default()
    };
    let (walker, params) = controller::resolve(&base, ctl.tail.as_ref(), &over)?;
    let cfg = params.walk;
    cfg.validate_for(walker.body())
        .map_err(|e| anyhow::anyhow!("{}: walk settings: {e}", best.display()))?;
    if fps * cfg.dt > 1.0 + 1e-9 {
        bail!(
            "--fps: at most one frame per time step, 1 / dt = {} frames per second, got {fps}",
            1.0 / cfg.dt
        );
    }
    let mut rec = Only(ViewerRecorder::new(fps));
    let mut fb = controller::TapeFeedback::new(&ctl.networks);
    let result = biped_sim::simulate(&walker, &cfg, &mut fb, Some(&mut rec));
    let title = format!("{} ({body_name})", best.display());
    let viewer = Viewer::new(&walker, &rec.0, &result, &title);

    let page = page(dir, &rows, &plots, &ctl, &viewer, &result, &stem)?;
    std::fs::create_dir_all(&plots_dir)
        .with_context(|| format!("--out {}: creating {}", out.display(), plots_dir.display()))?;
    for p in &plots {
        write_atomic(
            &plots_dir.join(format!("{}.svg", p.name)),
            p.svg().as_bytes(),
        )?;
    }
    write_atomic(&out, page.as_bytes())?;
    println!(
        "{}: {} generations, {} plots (SVG in {}), best.ctl walked {:.2} s",
        out.display(),
        rows.0.len(),
        plots.len(),
        plots_dir.display(),
        result.time
    );
    Ok(())
}

fn fmt(v: Option<&Value>) -> String {
    match v {
        Some(Value::Number(n)) => match n.as_f64() {
            Some(x) if x.fract() == 0.0 && x.abs() < 1e15 => format!("{x:.0}"),
            Some(x) => format!("{x:.4}"),
            None => n.to_string(),
        },
        Some(Value::Null) | None => "-".into(),
        Some(other) => other.to_string(),
    }
}

/// The report page.
fn page(
    dir: &Path,
    rows: &Rows,
    plots: &[LinePlot],
    ctl: &controller::Controller,
    viewer: &Viewer,
    result: &biped_sim::WalkResult,
    stem: &str,
) -> Result<String> {
    let name = dir.display().to_string();
    let title = format!("evobiped run {name}");
    let mut s = viewer::head(&title);
    let _ = write!(s, "<body>\n<h1>{}</h1>\n", esc(&title));
    // The summary: the last row's headline fields and the run's best.
    let last = rows.0.last().expect("rows are not empty");
    let best_row = rows
        .0
        .iter()
        .max_by(|a, b| {
            let f = |r: &Value| {
                r.get("best_fitness")
                    .and_then(Value::as_f64)
                    .unwrap_or(f64::NEG_INFINITY)
            };
            f(a).total_cmp(&f(b))
        })
        .expect("rows are not empty");
    s.push_str("<table>\n");
    let mut row = |k: &str, v: String| {
        let _ = writeln!(s, "<tr><th>{}</th><td>{}</td></tr>", esc(k), esc(&v));
    };
    row("generations recorded", rows.0.len().to_string());
    row("last generation", fmt(last.get("generation")));
    row("evaluations", fmt(last.get("evaluations_total")));
    row(
        "best fitness",
        format!(
            "{} (generation {}; steps {}, distance {} m)",
            fmt(best_row.get("best_fitness")),
            fmt(best_row.get("generation")),
            fmt(best_row.get("best_steps")),
            fmt(best_row.get("best_distance"))
        ),
    );
    row(
        "last median / mean fitness",
        format!(
            "{} / {}",
            fmt(last.get("median_fitness")),
            fmt(last.get("mean_fitness"))
        ),
    );
    if let Some(run) = std::fs::read_to_string(dir.join("run.json"))
        .ok()
        .and_then(|t| serde_json::from_str::<Value>(&t).ok())
    {
        if let Some(r) = run.get("result") {
            row("walks to 8 steps and 4 m", fmt(r.get("walks_to_8_steps")));
            row("walks to 20 s", fmt(r.get("walks_to_20_s")));
        }
    }
    s.push_str("</table>\n");
    let _ = writeln!(
        s,
        "<h2>The run</h2>\n<p>Each plot is also an SVG file in <code>{}-plots/</code>.</p>\n<div class=\"plots\" id=\"report-plots\">",
        esc(stem)
    );
    for p in plots {
        s.push_str(&p.svg());
    }
    s.push_str("</div>\n");
    let generations = rows.0.len();
    let _ = writeln!(
        s,
        "<script>(function(){{var drawn=0;document.querySelectorAll('#report-plots svg.plot')\
         .forEach(function(p){{var b=p.getBoundingClientRect();if(b.width>0&&b.height>0)drawn++;}});\
         window.__report={{generations:{generations},plots:drawn}};\
         __sc.state=Object.assign({{ready:false}},window.__report);__sc.write();}})();</script>"
    );
    // The best controller's formulas.
    let _ = writeln!(
        s,
        "<h2>The best controller: {}</h2>\n<p>Simplified infix formulas (for reading; the file's \
         s-expressions are exact). Walked here: {}.</p>",
        esc(&file_name(&dir.join("best.ctl"))),
        esc(&walk_summary(result))
    );
    for (k, tree) in ctl.networks.iter().enumerate() {
        let net = biped_sim::oscillators::LAYOUT
            .get(k)
            .map(|o| format!("{} ({})", o.network, o.name))
            .unwrap_or_else(|| format!("network {k}"));
        let f = gp_core::infix::to_infix_simplified(tree, &ctl.prims);
        let _ = writeln!(s, "<pre class=\"f\">{} = {}</pre>", esc(&net), esc(&f));
    }
    s.push_str("<h2>The best controller's walk</h2>\n");
    s.push_str(&viewer::scripts());
    s.push_str(&viewer.block(
        "walk",
        "function(st){__sc.state=Object.assign({},window.__report,{ready:true,viewer:st});__sc.write();}",
    ));
    s.push_str("</body></html>\n");
    Ok(s)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn symmetric_positions_are_named_by_their_networks() {
        let names: Vec<String> = (0..7).map(|k| position_name(k, 7, &[])).collect();
        assert_eq!(
            names,
            ["f0", "f2|f8", "f4|f10", "f6|f12", "f14|f22", "f16", "f18|f20"]
        );
        assert_eq!(position_name(3, 12, &[]), "f6");
        assert_eq!(position_name(1, 3, &[]), "tree 1");
        // Evolved walker parameters come first, then the networks.
        let genes = ["initial.lateral_speed".to_string()];
        assert_eq!(position_name(0, 8, &genes), "param lateral_speed");
        assert_eq!(position_name(2, 8, &genes), "f2|f8");
        assert_eq!(
            short_param("neural.oscillators.9.u0+neural.oscillators.10.u0"),
            "osc9.u0+osc10.u0"
        );
        assert_eq!(short_param("initial.lateral_speed"), "lateral_speed");
    }

    #[test]
    fn plots_follow_the_fields_present() {
        let old = Rows(vec![
            serde_json::json!({"generation":0,"best_fitness":1.0,"median_fitness":0.5,"mean_fitness":0.4,
                "best_steps":1.0,"best_distance":0.5,"mean_size":9.0}),
        ]);
        let names: Vec<String> = run_plots(&old, &[]).into_iter().map(|p| p.name).collect();
        assert_eq!(names, ["fitness", "steps", "distance"]);
        let new = Rows(vec![serde_json::json!({"generation":0,"best_fitness":1.0,
            "positions":[{"mean_size":3.0,"distinct":1.0}],"walks_total":10,"evaluated":10,
            "horizon_s":4.0,"diverged":0,"terminal_weights_top":[["n7",2.0]]})]);
        let names: Vec<String> = run_plots(&new, &[]).into_iter().map(|p| p.name).collect();
        assert_eq!(
            names,
            [
                "fitness",
                "steps",
                "distance",
                "tree_size",
                "diversity",
                "walks",
                "horizon",
                "diverged",
                "terminal_weights"
            ]
        );
        // A run with evolved walker parameters plots the best group's values.
        let genes = vec!["initial.lateral_speed".to_string()];
        let row = serde_json::json!({"generation":0,"best_fitness":1.0,
            "best_scores":{"param:initial.lateral_speed":-0.2}});
        let plots = run_plots(&Rows(vec![row]), &genes);
        let p = plots.iter().find(|p| p.name == "evolved_params").unwrap();
        assert_eq!(p.lines[0].label, "lateral_speed");
        assert_eq!(p.lines[0].points, [(0.0, -0.2)]);
    }
}
