//! The walk viewer: `evobiped simulate --html FILE` and the viewer `evobiped report` embeds.
//!
//! One self-contained HTML page (it opens from disk with no network): three.js (vendored, see
//! `assets/three/README.md`) and `assets/viewer.js` inlined, the walk's frames as JSON, and the
//! gait-cycle plots as SVG ([`crate::plot`]). The 3D scene shows the 12 segments as solids
//! ([`parts`]: capsules sized from each segment's mass and length, box feet over the contact
//! points, a head), the ground with a grid, the feet's ground reaction forces as arrows at their
//! centres of pressure, a camera that follows; play / pause / scrub / speed and a time readout.
//!
//! [`ViewerRecorder`] keeps the frames on the `k / fps` grid (as [`controller::MotionRecorder`])
//! and quantises them when the page is written (positions to 1 mm, quaternions to 1e-4, forces
//! to 1 N), so a 20 s walk at 60 fps is about 1.5 MB with three.js.
//!
//! The page checks itself: once loaded and drawn, `<body data-selfcheck>` holds a JSON object
//! `{ready, errors, frames, duration_s, segments, messages}`; `errors` counts the JavaScript
//! errors (window errors, unhandled rejections, `console.error`) and `messages` the first few
//! of them. The browser test (`tests/it/browser.rs`) reads it.

use crate::plot::{esc, Heatmap, Line, LinePlot, PALETTE};
use biped_sim::model::Side;
use biped_sim::{Frame, WalkResult, Walker};
use controller::FrameGrid;
use nalgebra::{Matrix3, UnitQuaternion, Vector3};
use std::fmt::Write as _;

/// three.js r170 (`build/three.module.min.js` of the npm package three@0.170.0; MIT).
const THREE_MODULE: &str = include_str!("../assets/three/three.module.min.js");
/// The viewer's script.
const VIEWER_JS: &str = include_str!("../assets/viewer.js");

/// Default frame rate of `--html`, frames per second.
pub const DEFAULT_FPS: f64 = 60.0;

/// Points of a gait cycle in the plots (every 2 %).
const CYCLE_POINTS: usize = 51;

/// three.js as a classic script that sets `window.THREE`: the module's one `export{a as B,...}`
/// statement becomes an object of those names, the code wrapped in a function (a module's
/// top-level names stay private; module code is strict, so is the function). Inline module
/// scripts cannot import each other without a server or an import map of data URLs; this keeps
/// the file a plain page.
pub fn three_script() -> String {
    let at = THREE_MODULE
        .rfind("export{")
        .expect("three.module.min.js ends with its export statement");
    let list_end = at
        + THREE_MODULE[at..]
            .find('}')
            .expect("the export list closes");
    let mut names = String::new();
    for item in THREE_MODULE[at + "export{".len()..list_end].split(',') {
        let (local, exported) = match item.split_once(" as ") {
            Some((l, e)) => (l.trim(), e.trim()),
            None => (item.trim(), item.trim()),
        };
        let _ = write!(names, "{exported}:{local},");
    }
    format!(
        "(function(){{\"use strict\";\n{}\nwindow.THREE=Object.freeze({{{names}}});\n}})();",
        &THREE_MODULE[..at]
    )
}

/// The frames of a walk for the viewer, on the `k / fps` grid.
#[derive(Clone, Debug)]
pub struct ViewerRecorder {
    grid: FrameGrid,
    /// Frame times, s.
    times: Vec<f64>,
    /// Per frame and segment: position (m) and orientation quaternion (w, x, y, z).
    pose: Vec<[f64; 7]>,
    /// Per frame and foot (right, left): centre of pressure (m) and force (N), world.
    grf: Vec<[f64; 6]>,
    /// Per frame: hip flexion, knee flexion, ankle dorsiflexion, right then
    /// left, deg.
    joints: Vec<[f64; 6]>,
    /// Per frame: the 24 neuron outputs.
    neurons: Vec<Vec<f64>>,
    /// Per frame: the muscle activations, 0-1.
    activations: Vec<Vec<f64>>,
}

/// The DOFs of the joint-angle plots, right then left, and the sign that makes flexion (or
/// dorsiflexion) positive: 1 for all, as every DOF of `models/body3d.toml` is positive in
/// anatomical flexion and dorsiflexion (kept so another body's convention is one edit).
const JOINTS: [(&str, f64); 6] = [
    ("hip_r_flex", 1.0),
    ("knee_r_flex", 1.0),
    ("ankle_r_dorsi", 1.0),
    ("hip_l_flex", 1.0),
    ("knee_l_flex", 1.0),
    ("ankle_l_dorsi", 1.0),
];

impl ViewerRecorder {
    /// A recorder of `fps` frames per second (positive, at most one per time step).
    pub fn new(fps: f64) -> ViewerRecorder {
        ViewerRecorder {
            grid: FrameGrid::new(fps),
            times: Vec::new(),
            pose: Vec::new(),
            grf: Vec::new(),
            joints: Vec::new(),
            neurons: Vec::new(),
            activations: Vec::new(),
        }
    }

    /// Frames recorded.
    pub fn frames(&self) -> usize {
        self.times.len()
    }

    /// Offer a frame (every step is offered); kept when the next grid time is due. A frame with
    /// a non-finite position ends the recording (a diverged walk).
    pub fn offer(&mut self, frame: &Frame<'_>) {
        if !self.grid.keep(frame) {
            return;
        }
        let st = frame.state;
        let body = frame.walker.body();
        self.times.push(frame.time);
        for (p, r) in st.xpos.iter().zip(&st.xrot) {
            let q = quaternion(r);
            self.pose.push([p.x, p.y, p.z, q.w, q.i, q.j, q.k]);
        }
        let mut feet = [[0.0; 6]; 2];
        for (f, side) in [Side::Right, Side::Left].into_iter().enumerate() {
            let (mut force, mut cop, mut weight) = (Vector3::zeros(), Vector3::zeros(), 0.0);
            for (c, cs) in body.contact_points.iter().zip(&st.contacts) {
                if body.segments[c.segment].foot != Some(side) {
                    continue;
                }
                force += cs.force;
                let w = cs.force.z.max(0.0);
                cop += cs.pos * w;
                weight += w;
            }
            let cop = if weight > 0.0 {
                cop / weight
            } else {
                body.segments
                    .iter()
                    .position(|s| s.foot == Some(side))
                    .map(|b| st.xpos[b])
                    .unwrap_or_default()
            };
            feet[f] = [cop.x, cop.y, cop.z, force.x, force.y, force.z];
        }
        self.grf.extend_from_slice(&feet);
        let mut joints = [f64::NAN; 6];
        for (j, (name, sign)) in JOINTS.iter().enumerate() {
            if let Some(d) = body.dof_index(name) {
                if let Some(q) = st.sensors.joint_angle.get(d) {
                    joints[j] = sign * q.to_degrees();
                }
            }
        }
        self.joints.push(joints);
        self.neurons.push(frame.neurons.to_vec());
        self.activations.push(frame.activations.to_vec());
    }
}

/// The rotation as a unit quaternion (nalgebra's iterative fit, exact for a rotation matrix).
fn quaternion(r: &Matrix3<f64>) -> UnitQuaternion<f64> {
    UnitQuaternion::from_matrix(r)
}

/// One solid of a segment, in the segment's frame (m).
#[derive(Clone, Debug, serde::Serialize)]
#[serde(tag = "kind", rename_all = "lowercase")]
pub enum Part {
    /// A capsule whose cylinder runs from `a` to `b`, radius `r`.
    Capsule {
        /// Segment index.
        seg: usize,
        /// Start.
        a: [f64; 3],
        /// End.
        b: [f64; 3],
        /// Radius.
        r: f64,
        /// CSS colour.
        color: &'static str,
    },
    /// A box centred at `c` with edge lengths `size`.
    Box {
        /// Segment index.
        seg: usize,
        /// Centre.
        c: [f64; 3],
        /// Edge lengths x, y, z.
        size: [f64; 3],
        /// CSS colour.
        color: &'static str,
    },
    /// A sphere.
    Sphere {
        /// Segment index.
        seg: usize,
        /// Centre.
        c: [f64; 3],
        /// Radius.
        r: f64,
        /// CSS colour.
        color: &'static str,
    },
}

/// Head radius, m (drawn only; the upper torso segment includes head and neck, as in
/// `controller::svg`).
const HEAD_RADIUS: f64 = 0.1;

/// The solids of `body`'s segments. A segment runs from its origin (its proximal joint) along
/// its centre-of-mass direction for its length, as the SVG filmstrip draws it; its radius is
/// that of a cylinder of water density with the segment's mass and length (clamped to
/// 3-13 cm), so a thigh is thicker than a forearm. A foot is a box over its contact points
/// (heel to toe, their width, sole to ankle height); the pelvis a bar between the hip joints;
/// the upper torso ends in a head.
pub fn parts(body: &biped_sim::BodyModel) -> Vec<Part> {
    let arr = |v: Vector3<f64>| [v.x, v.y, v.z];
    let mut out = Vec::new();
    for (i, seg) in body.segments.iter().enumerate() {
        let color = if seg.name.ends_with("_r") {
            "#c8604f"
        } else if seg.name.ends_with("_l") {
            "#4f7fc8"
        } else {
            "#a9a39a"
        };
        let dir = if seg.com.norm() > 1e-9 {
            seg.com.normalize()
        } else {
            Vector3::z()
        };
        let radius = (seg.mass / (1000.0 * std::f64::consts::PI * seg.length.max(0.05)))
            .sqrt()
            .clamp(0.03, 0.13);
        if seg.foot.is_some() {
            let pts: Vec<Vector3<f64>> = body
                .contact_points
                .iter()
                .filter(|c| c.segment == i)
                .map(|c| c.pos)
                .collect();
            if !pts.is_empty() {
                let lo = pts
                    .iter()
                    .fold(Vector3::repeat(f64::INFINITY), |m, p| m.inf(p));
                let hi = pts
                    .iter()
                    .fold(Vector3::repeat(f64::NEG_INFINITY), |m, p| m.sup(p));
                // From the sole 6 cm up (the ankle is 8 cm above the sole).
                let top = (lo.z + 0.06).min(0.0);
                let size = [hi.x - lo.x, (hi.y - lo.y).max(0.06), (top - lo.z).max(0.02)];
                let c = [(hi.x + lo.x) / 2.0, (hi.y + lo.y) / 2.0, (top + lo.z) / 2.0];
                out.push(Part::Box {
                    seg: i,
                    c,
                    size,
                    color,
                });
                continue;
            }
        }
        let children: Vec<Vector3<f64>> = body
            .segments
            .iter()
            .filter(|s| s.parent == Some(i) && s.pos.y.abs() > 0.02 && s.pos.z.abs() < 0.02)
            .map(|s| s.pos)
            .collect();
        if seg.parent.is_none() && children.len() >= 2 {
            // The pelvis: a bar through the hip joints.
            let (a, b) = (children[0], children[1]);
            out.push(Part::Capsule {
                seg: i,
                a: arr(a + Vector3::z() * 0.04),
                b: arr(b + Vector3::z() * 0.04),
                r: 0.09,
                color,
            });
            continue;
        }
        let mut tip = dir * seg.length;
        if seg.name == "upper_torso" || seg.name == "head" {
            let head = tip - dir * HEAD_RADIUS;
            out.push(Part::Sphere {
                seg: i,
                c: arr(head),
                r: HEAD_RADIUS,
                color: "#d9b99b",
            });
            tip -= dir * (2.0 * HEAD_RADIUS + 0.05);
            // The shoulders: a bar at the arms' joints.
            let arms: Vec<Vector3<f64>> = body
                .segments
                .iter()
                .filter(|s| s.parent == Some(i) && s.pos.y.abs() > 0.02)
                .map(|s| s.pos)
                .collect();
            if arms.len() >= 2 {
                out.push(Part::Capsule {
                    seg: i,
                    a: arr(arms[0]),
                    b: arr(arms[1]),
                    r: 0.055,
                    color,
                });
            }
            out.push(Part::Capsule {
                seg: i,
                a: arr(dir * 0.05),
                b: arr(tip),
                r: 0.11,
                color,
            });
            continue;
        }
        let start = dir * radius.min(seg.length / 3.0);
        out.push(Part::Capsule {
            seg: i,
            a: arr(start),
            b: arr(tip - dir * radius.min(seg.length / 3.0)),
            r: radius,
            color,
        });
    }
    out
}

/// The complete gait cycles, right heel strike to the next one: `(start, end)` times, s.
pub fn right_cycles(result: &WalkResult) -> Vec<(f64, f64)> {
    let strikes: Vec<f64> = result
        .heel_strikes
        .iter()
        .filter(|h| h.side == 0)
        .map(|h| h.time)
        .collect();
    strikes
        .windows(2)
        .filter(|w| w[1] > w[0])
        .map(|w| (w[0], w[1]))
        .collect()
}

/// `values` (one per frame at `times`) at time `t`, linearly interpolated.
fn interp(times: &[f64], values: &[f64], t: f64) -> f64 {
    match times.iter().position(|&x| x >= t) {
        None => *values.last().unwrap_or(&f64::NAN),
        Some(0) => values[0],
        Some(k) => {
            let (t0, t1) = (times[k - 1], times[k]);
            let u = if t1 > t0 { (t - t0) / (t1 - t0) } else { 1.0 };
            values[k - 1] + u * (values[k] - values[k - 1])
        }
    }
}

/// How the plots' x axis runs: over the gait cycle (at least one complete right cycle) or, for
/// a walk without one, over time.
enum Axis {
    Cycles(Vec<(f64, f64)>),
    Time(f64),
}

impl Axis {
    fn label(&self) -> String {
        match self {
            Axis::Cycles(c) => format!(
                "gait cycle [% from right heel strike; {} cycle{}]",
                c.len(),
                if c.len() == 1 { "" } else { "s" }
            ),
            Axis::Time(_) => "time [s] (no complete gait cycle)".to_string(),
        }
    }

    fn range(&self) -> (f64, f64) {
        match self {
            Axis::Cycles(_) => (0.0, 100.0),
            Axis::Time(d) => (0.0, d.max(1e-3)),
        }
    }

    /// The series as lines: each cycle (thin) then the mean (bold) for cycles; the walk for
    /// time.
    fn lines(&self, times: &[f64], v: &[f64], label: &str, color: &str, each: bool) -> Vec<Line> {
        match self {
            Axis::Time(_) => vec![Line::new(
                label,
                times.iter().copied().zip(v.iter().copied()).collect(),
                color,
            )],
            Axis::Cycles(cycles) => {
                let per: Vec<Vec<f64>> = cycles
                    .iter()
                    .map(|&(a, b)| {
                        (0..CYCLE_POINTS)
                            .map(|k| {
                                interp(times, v, a + (b - a) * k as f64 / (CYCLE_POINTS - 1) as f64)
                            })
                            .collect()
                    })
                    .collect();
                let x = |k: usize| 100.0 * k as f64 / (CYCLE_POINTS - 1) as f64;
                let mut out = Vec::new();
                if each && per.len() > 1 {
                    for c in &per {
                        let mut l = Line::new(
                            "",
                            c.iter().enumerate().map(|(k, y)| (x(k), *y)).collect(),
                            color,
                        );
                        l.width = 0.8;
                        l.opacity = 0.3;
                        out.push(l);
                    }
                }
                let mean: Vec<(f64, f64)> = (0..CYCLE_POINTS)
                    .map(|k| {
                        (
                            x(k),
                            per.iter().map(|c| c[k]).sum::<f64>() / per.len() as f64,
                        )
                    })
                    .collect();
                out.push(Line::new(label, mean, color));
                out
            }
        }
    }

    /// The series averaged into `columns` for a heat map.
    fn columns(&self, times: &[f64], v: &[f64]) -> Vec<f64> {
        match self {
            Axis::Time(d) => (0..100)
                .map(|k| interp(times, v, d * k as f64 / 99.0))
                .collect(),
            Axis::Cycles(cycles) => (0..CYCLE_POINTS)
                .map(|k| {
                    cycles
                        .iter()
                        .map(|&(a, b)| {
                            interp(times, v, a + (b - a) * k as f64 / (CYCLE_POINTS - 1) as f64)
                        })
                        .sum::<f64>()
                        / cycles.len() as f64
                })
                .collect(),
        }
    }

    /// The gait phase of time `t` in tenths of a percent, -1 outside the cycles (or the time
    /// axis).
    fn phase(&self, t: f64) -> i64 {
        match self {
            Axis::Time(_) => -1,
            Axis::Cycles(c) => c
                .iter()
                .find(|(a, b)| t >= *a && t < *b)
                .map(|(a, b)| (1000.0 * (t - a) / (b - a)).round() as i64)
                .unwrap_or(-1),
        }
    }
}

/// The viewer of one walk: its data (JSON) and its plots (SVG), ready to be placed in a page.
pub struct Viewer {
    data_json: String,
    plots: Vec<String>,
}

impl Viewer {
    /// The viewer of `rec`'s frames of a walk of `walker` that ended as `result`.
    pub fn new(walker: &Walker, rec: &ViewerRecorder, result: &WalkResult, title: &str) -> Viewer {
        let body = walker.body();
        let n = rec.frames();
        let nseg = body.segments.len();
        let duration = rec.times.last().copied().unwrap_or(0.0);
        let cycles = right_cycles(result);
        let axis = if cycles.is_empty() {
            Axis::Time(duration)
        } else {
            Axis::Cycles(cycles)
        };
        let q = |v: f64, scale: f64| -> i64 {
            if v.is_finite() {
                (v * scale).round() as i64
            } else {
                0
            }
        };
        let mut pose = Vec::with_capacity(n * nseg * 7);
        for p in &rec.pose {
            pose.extend([
                q(p[0], 1000.0),
                q(p[1], 1000.0),
                q(p[2], 1000.0),
                q(p[3], 1e4),
                q(p[4], 1e4),
                q(p[5], 1e4),
                q(p[6], 1e4),
            ]);
        }
        let mut grf = Vec::with_capacity(n * 12);
        for g in &rec.grf {
            grf.extend([
                q(g[0], 1000.0),
                q(g[1], 1000.0),
                q(g[2], 1000.0),
                q(g[3], 1.0),
                q(g[4], 1.0),
                q(g[5], 1.0),
            ]);
        }
        let xs = rec.pose.iter().step_by(nseg.max(1)).map(|p| p[0]);
        let (x_min, x_max) = xs.fold((0.0f64, 0.0f64), |(lo, hi), x| (lo.min(x), hi.max(x)));
        let data = serde_json::json!({
            "title": title,
            "fps": rec.grid.fps(),
            "n": n,
            "nseg": nseg,
            "names": body.segments.iter().map(|s| s.name.as_str()).collect::<Vec<_>>(),
            "duration_s": duration,
            "x_min": x_min,
            "x_max": x_max,
            "x_kind": match axis { Axis::Cycles(_) => "phase", Axis::Time(_) => "time" },
            "parts": parts(body),
            "t": rec.times.iter().map(|t| q(*t, 1000.0)).collect::<Vec<_>>(),
            "pose": pose,
            "grf": grf,
            "phase": rec.times.iter().map(|t| axis.phase(*t)).collect::<Vec<_>>(),
        });
        Viewer {
            data_json: script_safe(&data.to_string()),
            plots: gait_plots(walker, rec, &axis),
        }
    }

    /// The viewer's HTML block (3D view, controls, plots) with id `id`, and the script that
    /// starts it, calling the JavaScript function `on_status` with its status.
    pub fn block(&self, id: &str, on_status: &str) -> String {
        let mut s = format!(
            "<section class=\"vw\" id=\"{id}\">\n<div class=\"vw-main\"><div class=\"vw-canvas\"></div>\
             <div class=\"vw-bar\"></div><p class=\"vw-note\">Segments right red, left blue; \
             arrows: each foot's ground reaction force at its centre of pressure (1 m per \
             1000 N). Plots: mean over the gait cycles (thin: each cycle); the red line is \
             the frame shown.</p></div>\n<div class=\"vw-plots\">\n"
        );
        for p in &self.plots {
            s.push_str(p);
        }
        let _ = write!(
            s,
            "</div>\n</section>\n<script type=\"application/json\" id=\"{id}-data\">{}</script>\n\
             <script>evobipedViewer(document.getElementById('{id}'), \
             JSON.parse(document.getElementById('{id}-data').textContent), {on_status});</script>\n",
            self.data_json
        );
        s
    }
}

/// JSON text safe inside a `<script>` element (no `</` that could close it).
pub fn script_safe(json: &str) -> String {
    json.replace("</", "<\\/")
}

/// The gait plots: hip, knee and ankle angles, the ground reaction force, the neuron outputs
/// and the muscle activations.
fn gait_plots(walker: &Walker, rec: &ViewerRecorder, axis: &Axis) -> Vec<String> {
    let t = &rec.times;
    let col = |j: usize| -> Vec<f64> { rec.joints.iter().map(|r| r[j]).collect() };
    let mut out = Vec::new();
    for (j, (name, title)) in [
        ("hip", "Hip flexion"),
        ("knee", "Knee flexion"),
        ("ankle", "Ankle dorsiflexion"),
    ]
    .into_iter()
    .enumerate()
    {
        let mut lines = axis.lines(t, &col(j), "right", PALETTE[2], true);
        let left = col(j + 3);
        if left.iter().any(|v| v.is_finite()) {
            lines.extend(axis.lines(t, &left, "left", PALETTE[0], false));
        }
        out.push(
            LinePlot {
                name: format!("gait_{name}"),
                title: title.to_string(),
                x_label: axis.label(),
                y_label: "angle [deg]".to_string(),
                lines,
                x_range: Some(axis.range()),
                x_integer: false,
            }
            .svg(),
        );
    }
    let g = |f: usize, k: usize| -> Vec<f64> { rec.grf.chunks(2).map(|c| c[f][3 + k]).collect() };
    let mut lines = axis.lines(t, &g(0, 2), "right vertical", PALETTE[2], true);
    lines.extend(axis.lines(t, &g(0, 0), "right fore-aft", PALETTE[1], false));
    let mut left = axis.lines(t, &g(1, 2), "left vertical", PALETTE[0], false);
    for l in &mut left {
        l.dashed = true;
    }
    lines.extend(left);
    out.push(
        LinePlot {
            name: "gait_grf".into(),
            title: "Ground reaction force".into(),
            x_label: axis.label(),
            y_label: "force [N]".into(),
            lines,
            x_range: Some(axis.range()),
            x_integer: false,
        }
        .svg(),
    );
    let heat = |name: &str, title: &str, unit: &str, rows: Vec<String>, series: &[Vec<f64>]| {
        let k = rows.len();
        let values: Vec<Vec<f64>> = (0..k)
            .map(|i| {
                let v: Vec<f64> = series
                    .iter()
                    .map(|f| f.get(i).copied().unwrap_or(0.0))
                    .collect();
                axis.columns(t, &v)
            })
            .collect();
        let hi = values
            .iter()
            .flatten()
            .copied()
            .filter(|v| v.is_finite())
            .fold(0.0f64, f64::max);
        Heatmap {
            name: name.into(),
            title: title.into(),
            x_label: axis.label(),
            value_label: unit.into(),
            rows,
            values,
            x: axis.range(),
            scale: (0.0, if hi > 0.0 { hi } else { 1.0 }),
        }
        .svg()
    };
    let neuron_rows: Vec<String> = (0..rec.neurons.first().map_or(0, |v| v.len()))
        .map(|i| {
            biped_sim::oscillators::LAYOUT
                .get(i / 2)
                .map(|o| {
                    format!(
                        "{} {} n{i}",
                        o.name,
                        if i % 2 == 0 { "flex" } else { "ext" }
                    )
                })
                .unwrap_or_else(|| format!("n{i}"))
        })
        .collect();
    out.push(heat(
        "gait_neurons",
        "Neuron outputs",
        "output y [-]",
        neuron_rows,
        &rec.neurons,
    ));
    let muscle_rows: Vec<String> = walker
        .muscles()
        .muscles
        .iter()
        .map(|m| m.name.clone())
        .collect();
    out.push(heat(
        "gait_muscles",
        "Muscle activations",
        "activation [0-1]",
        muscle_rows,
        &rec.activations,
    ));
    out
}

/// The style and the self-check script every page shares (before any other script, so an
/// error anywhere is counted).
pub fn head(title: &str) -> String {
    format!(
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>{}</title>\n\
         <style>{CSS}</style>\n<script>{SELFCHECK_JS}</script>\n</head>\n",
        esc(title)
    )
}

const CSS: &str = "body{font-family:Helvetica,Arial,sans-serif;margin:16px;color:#222;background:#fafafa}\
h1{font-size:20px;margin:4px 0}h2{font-size:16px;margin:18px 0 6px}\
.vw{display:flex;flex-wrap:wrap;gap:12px;align-items:flex-start}\
.vw-main{flex:1 1 560px;min-width:420px}\
.vw-canvas{height:460px;border:1px solid #ccc;background:#eef1f5}\
.vw-bar{display:flex;gap:8px;align-items:center;margin:6px 0;flex-wrap:wrap}\
.vw-bar input[type=range]{flex:1;min-width:160px}.vw-time{font-family:monospace}\
.vw-note{font-size:12px;color:#555;margin:2px 0}\
.vw-plots{flex:1 1 560px;display:flex;flex-wrap:wrap;gap:6px}\
.plots{display:flex;flex-wrap:wrap;gap:8px}\
svg.plot{border:1px solid #ddd;max-width:100%;height:auto}\
table{border-collapse:collapse;font-size:13px}td,th{padding:2px 8px;border-bottom:1px solid #ddd;text-align:left}\
pre.f{white-space:pre-wrap;font-size:12px;background:#fff;border:1px solid #ddd;padding:6px;margin:2px 0}";

const SELFCHECK_JS: &str = "window.__sc={errors:0,messages:[],state:{ready:false},\
write:function(){if(document.body)document.body.setAttribute('data-selfcheck',JSON.stringify(\
Object.assign({},this.state,{errors:this.errors,messages:this.messages.slice(0,5)})));},\
fail:function(m){this.errors++;this.messages.push(String(m));this.write();}};\
window.addEventListener('error',function(e){__sc.fail('error: '+(e.message||e.type));},true);\
window.addEventListener('unhandledrejection',function(e){__sc.fail('unhandled rejection: '+\
(e.reason&&e.reason.message||e.reason));});\
(function(){var ce=console.error;console.error=function(){__sc.fail('console.error: '+\
Array.prototype.join.call(arguments,' '));return ce.apply(console,arguments);};})();\
document.addEventListener('DOMContentLoaded',function(){__sc.write();});";

/// The scripts every page with a viewer needs (three.js, then the viewer), inline.
pub fn scripts() -> String {
    format!(
        "<script>{}</script>\n<script>{VIEWER_JS}</script>\n",
        three_script()
    )
}

/// The `simulate --html` page: a title line, the viewer, its self-check.
pub fn page(viewer: &Viewer, title: &str, summary: &str) -> String {
    let mut s = head(title);
    let _ = write!(
        s,
        "<body>\n<h1>{}</h1>\n<p>{}</p>\n{}",
        esc(title),
        esc(summary),
        scripts()
    );
    s.push_str(&viewer.block(
        "walk",
        "function(st){__sc.state=Object.assign({ready:true},st);__sc.write();}",
    ));
    s.push_str("</body></html>\n");
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn three_becomes_a_classic_script_exporting_every_name() {
        let s = three_script();
        assert!(!s.contains("export{"));
        assert!(!s.contains("</script"));
        let names = s.rsplit("window.THREE=Object.freeze({").next().unwrap();
        for n in [
            "WebGLRenderer:",
            "CapsuleGeometry:",
            "ArrowHelper:",
            "GridHelper:",
            "Scene:",
        ] {
            assert!(names.contains(n), "{n} not exported");
        }
    }

    #[test]
    fn the_body_has_a_solid_per_segment_and_a_head() {
        let body = biped_sim::BodyModel::default_3d();
        let p = parts(&body);
        for seg in 0..body.segments.len() {
            assert!(
                p.iter().any(|x| matches!(x, Part::Capsule { seg: s, .. } | Part::Box { seg: s, .. } if *s == seg)),
                "segment {seg} has no solid"
            );
        }
        assert_eq!(
            p.iter().filter(|x| matches!(x, Part::Box { .. })).count(),
            2
        );
        assert_eq!(
            p.iter()
                .filter(|x| matches!(x, Part::Sphere { .. }))
                .count(),
            1
        );
    }

    #[test]
    fn script_safe_json_cannot_close_the_script() {
        assert_eq!(
            script_safe("{\"a\":\"</script>\"}"),
            "{\"a\":\"<\\/script>\"}"
        );
    }

    #[test]
    fn interpolation_and_phase() {
        let t = [0.0, 1.0, 2.0];
        let v = [0.0, 10.0, 30.0];
        assert_eq!(interp(&t, &v, 0.5), 5.0);
        assert_eq!(interp(&t, &v, 1.5), 20.0);
        assert_eq!(interp(&t, &v, 3.0), 30.0);
        let a = Axis::Cycles(vec![(1.0, 2.0)]);
        assert_eq!(a.phase(1.25), 250);
        assert_eq!(a.phase(0.5), -1);
    }
}
