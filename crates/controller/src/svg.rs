//! A filmstrip of a walk as SVG, like the paper's Figs. 8 and 9: stick figures at regular
//! intervals side by side, a side view row and (for the 3D body) a front view row, each figure
//! standing on its own stretch of ground line with the time and forward position under it.
//!
//! Plain text generation, no crate: the picture is a few hundred lines and circles.
//!
//! Views (world frame: x forward, y left, z up): the side view looks from the walker's right
//! (screen right = +x, the walking direction), so left limbs are the far ones and are drawn
//! first and paler; the front view looks at the walker from ahead (screen right = +y, the
//! walker's left). Right limbs are red, left limbs blue, the trunk dark grey. Each figure is
//! centred on its pelvis horizontally; heights are true (ground at z = 0).
//!
//! A push acting at a frame is an orange arrow ending at the pushed segment's centre of mass,
//! 0.4 m long per 100 N, labelled with its magnitude (a ring where the view looks along it). On
//! a slope ([`render_filmstrip_on`]) the walk's coordinates (the slope's frame) are turned into
//! the world's, so the body leans into a ground line drawn tilted under each figure; heights
//! are then measured from the ground point under the pelvis. A step is drawn in the side view
//! as the ground's two levels and the riser between them (heights true, the lower level of a
//! step up or the upper level of a step down at z = 0); the front view's ground line is then
//! the level under the pelvis. (A step on a slope is drawn in the slope's frame, untilted, over
//! the tilted line: readable, not to scale.)

use biped_sim::walk::Ground;
use biped_sim::{BodyModel, SimState};
use nalgebra::Vector3;
use std::fmt::Write as _;

/// Which side of the body a line belongs to (colour and drawing order).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Part {
    Left,
    Trunk,
    Right,
}

/// One line of a stick figure, world coordinates, m.
#[derive(Clone, Copy, Debug)]
struct Stick {
    a: Vector3<f64>,
    b: Vector3<f64>,
    part: Part,
}

/// The figure at one instant.
#[derive(Clone, Debug)]
pub struct Pose {
    /// Simulated time, s.
    pub time: f64,
    /// Pelvis (root segment origin) position, m, world.
    pub pelvis: Vector3<f64>,
    sticks: Vec<Stick>,
    /// Head centre (m, world) and radius (m).
    head: Option<(Vector3<f64>, f64)>,
    /// Pushes acting: point (m) and force (N), world.
    pushes: Vec<(Vector3<f64>, Vector3<f64>)>,
}

fn part_of(name: &str) -> Part {
    if name.ends_with("_r") {
        Part::Right
    } else if name.ends_with("_l") {
        Part::Left
    } else {
        Part::Trunk
    }
}

/// Direction of a segment's long axis in its own frame: towards its centre of mass.
fn spine_dir(seg: &biped_sim::Segment) -> Vector3<f64> {
    if seg.com.norm() > 1e-9 {
        seg.com.normalize()
    } else {
        Vector3::z()
    }
}

/// Head radius, m (drawn only; the body model has no separate head segment).
const HEAD_RADIUS: f64 = 0.1;

impl Pose {
    /// The stick figure of `model` in `state` (poses as written by the last kinematics pass).
    ///
    /// Every segment is a line from its origin (joint) along its centre-of-mass direction for
    /// its length, plus a line from its parent's origin to its own (pelvis width, shoulders);
    /// a foot is drawn as the triangle ankle - rearmost - foremost contact point; the upper
    /// torso ends in a head circle.
    pub fn capture(model: &BodyModel, state: &SimState, time: f64) -> Pose {
        let mut sticks = Vec::with_capacity(2 * model.segments.len() + 3);
        let mut head = None;
        for (i, seg) in model.segments.iter().enumerate() {
            let (Some(origin), Some(rot)) = (state.xpos.get(i), state.xrot.get(i)) else {
                continue;
            };
            let part = part_of(&seg.name);
            let parent = seg
                .parent
                .and_then(|p| Some((p, state.xpos.get(p)?, state.xrot.get(p)?)));
            if let Some((p, pp, pr)) = parent {
                // From the parent's spine at the height of this joint, so hips and shoulders
                // are horizontal bars rather than a V from the parent's origin.
                let pdir = spine_dir(&model.segments[p]);
                let on_spine = pp + pr * (pdir * seg.pos.dot(&pdir));
                if (on_spine - origin).norm() > 1e-9 {
                    sticks.push(Stick {
                        a: on_spine,
                        b: *origin,
                        part,
                    });
                }
            }
            if seg.foot.is_some() {
                // Rearmost and foremost contact points in the foot's own frame.
                let pts: Vec<Vector3<f64>> = model
                    .contact_points
                    .iter()
                    .filter(|c| c.segment == i)
                    .map(|c| c.pos)
                    .collect();
                let heel = pts.iter().min_by(|a, b| a.x.total_cmp(&b.x));
                let toe = pts.iter().max_by(|a, b| a.x.total_cmp(&b.x));
                if let (Some(h), Some(t)) = (heel, toe) {
                    let h = origin + rot * h;
                    let t = origin + rot * t;
                    for (a, b) in [(*origin, h), (h, t), (t, *origin)] {
                        sticks.push(Stick { a, b, part });
                    }
                    continue;
                }
            }
            let dir = spine_dir(seg);
            let mut tip = origin + rot * (dir * seg.length);
            if seg.name == "upper_torso" || seg.name == "head" {
                // The segment ends at the top of the head: the line stops at the chin.
                head = Some((tip - rot * (dir * HEAD_RADIUS), HEAD_RADIUS));
                tip -= rot * (dir * 2.0 * HEAD_RADIUS);
            }
            sticks.push(Stick {
                a: *origin,
                b: tip,
                part,
            });
        }
        Pose {
            time,
            pelvis: state.xpos.first().copied().unwrap_or_else(Vector3::zeros),
            sticks,
            head,
            pushes: Vec::new(),
        }
    }

    /// Adds a push acting at this instant: `force` (N) applied at `at` (m), both in the walk's
    /// coordinates; drawn as an arrow ending at `at`.
    pub fn add_push(&mut self, at: Vector3<f64>, force: Vector3<f64>) {
        self.pushes.push((at, force));
    }
}

/// How the filmstrip is laid out.
#[derive(Clone, Debug)]
pub struct FilmstripStyle {
    /// Pixels per metre. Default 110.
    pub scale: f64,
    /// Width of one figure's panel, m. Default 0.9.
    pub panel_width: f64,
    /// Draw the front view row too (for the 3D body). Default true.
    pub front_view: bool,
    /// Most figures per row; with more poses, [`crate::SvgRecorder::render`] draws every
    /// second, third, ... one (always including the first). Default 40.
    pub max_figures: usize,
}

impl Default for FilmstripStyle {
    fn default() -> Self {
        FilmstripStyle {
            scale: 110.0,
            panel_width: 0.9,
            front_view: true,
            max_figures: 40,
        }
    }
}

/// Lowest and highest height drawn, m: a little below the ground, a little above the head.
const Z_MIN: f64 = -0.1;
const Z_MAX: f64 = 1.9;

fn colour(part: Part) -> (&'static str, f64) {
    match part {
        Part::Right => ("#c0392b", 1.0),
        Part::Left => ("#2e6fb5", 0.55),
        Part::Trunk => ("#333333", 1.0),
    }
}

/// Escape text for SVG character data.
fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// Which world coordinate a view puts on the screen's horizontal axis.
type Horizontal = fn(&Vector3<f64>) -> f64;

/// Push arrow length per newton, m/N.
const ARROW_M_PER_N: f64 = 0.004;

/// Render `poses` as one SVG document with a caption line `title` at the top, on flat ground.
pub fn render_filmstrip(poses: &[Pose], title: &str, style: &FilmstripStyle) -> String {
    render_filmstrip_on(poses, title, style, &Ground::default())
}

/// [`render_filmstrip`] of a walk on `ground`: on a slope, each figure turned from the slope's
/// frame into the world's and a tilted stretch of ground line under it (the module doc).
pub fn render_filmstrip_on(
    poses: &[Pose],
    title: &str,
    style: &FilmstripStyle,
    ground: &Ground,
) -> String {
    let s = style.scale;
    let (sin_a, cos_a) = ground.angle().sin_cos();
    let n = poses.len().max(1);
    let margin = 20.0;
    let caption_h = 34.0;
    let title_h = 28.0;
    let row_h = (Z_MAX - Z_MIN) * s + caption_h;
    let rows = if style.front_view { 2 } else { 1 };
    let width = 2.0 * margin + n as f64 * style.panel_width * s;
    let height = title_h + margin + rows as f64 * (row_h + 18.0);
    let mut out = String::new();
    let _ = writeln!(
        out,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{width:.0}" height="{height:.0}" viewBox="0 0 {width:.0} {height:.0}" font-family="sans-serif">"#
    );
    let _ = writeln!(
        out,
        r##"<rect width="100%" height="100%" fill="#ffffff"/>"##
    );
    let _ = writeln!(
        out,
        r##"<text x="{margin}" y="{:.0}" font-size="15" fill="#000">{}</text>"##,
        title_h - 8.0,
        escape(title)
    );
    let views: &[(&str, Horizontal)] = if style.front_view {
        &[("side view", |p| p.x), ("front view", |p| p.y)]
    } else {
        &[("side view", |p| p.x)]
    };
    for (row, (label, horiz)) in views.iter().enumerate() {
        let top = title_h + margin + row as f64 * (row_h + 18.0);
        let ground_y = top + 14.0 + Z_MAX * s;
        let _ = writeln!(
            out,
            r##"<text x="{margin}" y="{:.0}" font-size="12" fill="#555">{label}</text>"##,
            top + 10.0
        );
        // A slope or a step is drawn under each figure (below); flat ground is one line.
        let step = ground.step();
        if (ground.is_level() || row > 0) && step.is_none() {
            let _ = writeln!(
                out,
                r##"<line x1="{margin}" y1="{ground_y:.1}" x2="{:.1}" y2="{ground_y:.1}" stroke="#8a6d3b" stroke-width="2"/>"##,
                width - margin
            );
        }
        for (i, pose) in poses.iter().enumerate() {
            let cx = margin + (i as f64 + 0.5) * style.panel_width * s;
            // The world's view of a point relative to the ground point under the pelvis: the
            // identity on flat ground (x relative to the pelvis).
            let world = |p: &Vector3<f64>| {
                let d = p - Vector3::new(pose.pelvis.x, 0.0, 0.0);
                Vector3::new(d.x * cos_a - d.z * sin_a, d.y, d.x * sin_a + d.z * cos_a)
            };
            let centre = horiz(&world(&pose.pelvis));
            let map = |p: &Vector3<f64>| {
                let w = world(p);
                (cx + (horiz(&w) - centre) * s, ground_y - w.z * s)
            };
            if let Some(step) = step {
                // Screen y of a ground height; the panel's world x range about the pelvis.
                let gy = |h: f64| ground_y - h * s;
                let (x1, x2) = (
                    cx - 0.5 * style.panel_width * s,
                    cx + 0.5 * style.panel_width * s,
                );
                let points = if row > 0 {
                    let y = gy(step.height_at(pose.pelvis.x));
                    format!("{x1:.1},{y:.1} {x2:.1},{y:.1}")
                } else {
                    let edge = cx + (step.distance - pose.pelvis.x) * s;
                    let (lo, hi) = (gy(0.0), gy(step.height));
                    if edge <= x1 {
                        format!("{x1:.1},{hi:.1} {x2:.1},{hi:.1}")
                    } else if edge >= x2 {
                        format!("{x1:.1},{lo:.1} {x2:.1},{lo:.1}")
                    } else {
                        format!(
                            "{x1:.1},{lo:.1} {edge:.1},{lo:.1} {edge:.1},{hi:.1} {x2:.1},{hi:.1}"
                        )
                    }
                };
                let _ = writeln!(
                    out,
                    r##"<polyline points="{points}" fill="none" stroke="#8a6d3b" stroke-width="2"/>"##
                );
            }
            if !ground.is_level() && row == 0 {
                // The slope's surface across the panel, through the point under the pelvis.
                let (x1, x2) = (
                    cx - 0.5 * style.panel_width * s,
                    cx + 0.5 * style.panel_width * s,
                );
                let under = cx - centre * s;
                // Screen y grows downwards: uphill (a > 0) is up to the right.
                let y = |x: f64| ground_y - (x - under) * sin_a / cos_a;
                let _ = writeln!(
                    out,
                    r##"<line x1="{x1:.1}" y1="{:.1}" x2="{x2:.1}" y2="{:.1}" stroke="#8a6d3b" stroke-width="2"/>"##,
                    y(x1),
                    y(x2),
                );
            }
            // Far side first (left limbs in the side view), so the near side is drawn over it.
            let mut order: Vec<&Stick> = pose.sticks.iter().collect();
            order.sort_by_key(|st| match st.part {
                Part::Left => 0,
                Part::Trunk => 1,
                Part::Right => 2,
            });
            let _ = writeln!(out, r#"<g stroke-linecap="round" stroke-width="3">"#);
            for st in order {
                let (x1, y1) = map(&st.a);
                let (x2, y2) = map(&st.b);
                let (c, op) = colour(st.part);
                let _ = writeln!(
                    out,
                    r#"<line x1="{x1:.1}" y1="{y1:.1}" x2="{x2:.1}" y2="{y2:.1}" stroke="{c}" stroke-opacity="{op}"/>"#
                );
            }
            if let Some((h, r)) = pose.head {
                let (x, y) = map(&h);
                let _ = writeln!(
                    out,
                    r##"<circle cx="{x:.1}" cy="{y:.1}" r="{:.1}" fill="none" stroke="#333333"/>"##,
                    r * s
                );
            }
            let _ = writeln!(out, "</g>");
            for (at, f) in &pose.pushes {
                push_arrow(&mut out, map(at), map(&(at - f * ARROW_M_PER_N)), f.norm());
            }
            let _ = writeln!(
                out,
                r##"<text x="{cx:.1}" y="{:.1}" font-size="12" text-anchor="middle" fill="#000">t = {:.2} s</text>"##,
                ground_y + 16.0,
                pose.time
            );
            if row == 0 {
                let _ = writeln!(
                    out,
                    r##"<text x="{cx:.1}" y="{:.1}" font-size="11" text-anchor="middle" fill="#555">x = {:.2} m</text>"##,
                    ground_y + 30.0,
                    pose.pelvis.x
                );
            }
        }
    }
    out.push_str("</svg>\n");
    out
}

/// A push arrow from screen point `tail` to `head`, labelled `newtons` at its tail; a ring at
/// the head when the view looks along the force.
fn push_arrow(out: &mut String, head: (f64, f64), tail: (f64, f64), newtons: f64) {
    const COLOUR: &str = "#e67e22";
    let (dx, dy) = (head.0 - tail.0, head.1 - tail.1);
    let len = dx.hypot(dy);
    if len < 2.0 {
        let _ = writeln!(
            out,
            r#"<circle cx="{:.1}" cy="{:.1}" r="5" fill="none" stroke="{COLOUR}" stroke-width="2"/>"#,
            head.0, head.1
        );
    } else {
        let (ux, uy) = (dx / len, dy / len);
        // The barbs: 8 px back along the shaft, 4 px to either side.
        let (bx, by) = (head.0 - 8.0 * ux, head.1 - 8.0 * uy);
        let _ = writeln!(
            out,
            r#"<g stroke="{COLOUR}" stroke-width="2.5" stroke-linecap="round"><line x1="{:.1}" y1="{:.1}" x2="{:.1}" y2="{:.1}"/><polyline fill="none" points="{:.1},{:.1} {:.1},{:.1} {:.1},{:.1}"/></g>"#,
            tail.0,
            tail.1,
            head.0,
            head.1,
            bx - 4.0 * uy,
            by + 4.0 * ux,
            head.0,
            head.1,
            bx + 4.0 * uy,
            by - 4.0 * ux,
        );
    }
    let _ = writeln!(
        out,
        r#"<text x="{:.1}" y="{:.1}" font-size="11" text-anchor="middle" fill="{COLOUR}">{newtons:.0} N</text>"#,
        tail.0,
        tail.1 - 6.0
    );
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The standing body: a figure per pose, feet on the ground line, head on top.
    #[test]
    fn standing_body_is_drawn_upright_on_the_ground() {
        let model = BodyModel::default_3d();
        let state = SimState::new(&model);
        let poses: Vec<Pose> = (0..3)
            .map(|i| Pose::capture(&model, &state, i as f64 * 0.5))
            .collect();
        let svg = render_filmstrip(&poses, "standing <test>", &FilmstripStyle::default());
        assert!(svg.starts_with("<svg xmlns=\"http://www.w3.org/2000/svg\""));
        assert!(svg.trim_end().ends_with("</svg>"));
        assert!(svg.contains("standing &lt;test&gt;"));
        assert_eq!(
            svg.matches("<circle").count(),
            6,
            "a head per figure and view"
        );
        assert_eq!(svg.matches("t = 1.00 s").count(), 2);
        // The lowest point of the figure is the sole (about z = 0), the highest the head top.
        let zs: Vec<f64> = poses[0]
            .sticks
            .iter()
            .flat_map(|s| [s.a.z, s.b.z])
            .collect();
        let lo = zs.iter().cloned().fold(f64::INFINITY, f64::min);
        let (head, r) = poses[0].head.expect("a head");
        let hi = zs.iter().cloned().fold(head.z + r, f64::max);
        assert!(lo.abs() < 0.02, "sole at {lo}");
        assert!((1.5..1.8).contains(&hi), "head top at {hi}");
        if let Ok(dir) = std::env::var("WALKER_SVG_OUT") {
            std::fs::write(format!("{dir}/standing.svg"), &svg).unwrap();
        }
    }

    /// On a 20 % slope the figure standing on the ground's normal is drawn turned into the
    /// world (its head behind its feet), the ground line rising to the right at 20 %; a push
    /// is an arrow ending at its point, pointing along the force.
    #[test]
    fn slope_and_push_are_drawn_in_the_world() {
        let model = BodyModel::planar();
        let state = SimState::new(&model);
        let mut pose = Pose::capture(&model, &state, 0.0);
        let at = state.xcom[0];
        pose.add_push(at, Vector3::new(100.0, 0.0, 0.0));
        let ground = Ground {
            slope_percent: 20.0,
            ..Ground::default()
        };
        let style = FilmstripStyle {
            front_view: false,
            ..FilmstripStyle::default()
        };
        let svg = render_filmstrip_on(&[pose.clone()], "slope", &style, &ground);
        let line = svg.lines().find(|l| l.contains("#8a6d3b")).unwrap();
        let nums: Vec<f64> = line
            .split('"')
            .filter_map(|x| x.parse().ok())
            .take(4)
            .collect();
        let (x1, y1, x2, y2) = (nums[0], nums[1], nums[2], nums[3]);
        assert!(((y1 - y2) / (x2 - x1) - 0.2).abs() < 0.01, "{line}");
        // The head circle is left of (behind) the pelvis: the body is normal to the slope.
        let head = svg.lines().find(|l| l.contains("<circle")).unwrap();
        let cx: f64 = head
            .split("cx=\"")
            .nth(1)
            .unwrap()
            .split('"')
            .next()
            .unwrap()
            .parse()
            .unwrap();
        let centre = 20.0 + 0.5 * style.panel_width * style.scale;
        assert!(cx < centre - 5.0, "head at {cx}, pelvis at {centre}");
        // The arrow: 0.4 m (44 px) long, its head at the point; on the slope it points
        // uphill along the surface, so it rises to the right.
        let arrow = svg
            .lines()
            .find(|l| l.contains("#e67e22") && l.contains("<line"))
            .unwrap();
        assert!(svg.contains(">100 N</text>"));
        let v: Vec<f64> = arrow
            .split("<line ")
            .nth(1)
            .unwrap()
            .split('"')
            .filter_map(|x| x.parse().ok())
            .take(4)
            .collect();
        let (dx, dy) = (v[2] - v[0], v[3] - v[1]);
        assert!((dx.hypot(dy) - 44.0).abs() < 0.2, "{arrow}");
        assert!(((-dy / dx) - 0.2).abs() < 0.01, "{arrow}");
        // Flat ground: the same figure as render_filmstrip draws it.
        assert_eq!(
            render_filmstrip_on(&[pose.clone()], "t", &style, &Ground::default()),
            render_filmstrip(&[pose], "t", &style)
        );
    }

    /// A step up 10 cm ahead of the standing figure: its panel's ground is the lower level, the
    /// riser 10 cm (11 px) ahead of the pelvis and the upper level 5 cm (5.5 px) higher.
    #[test]
    fn a_step_is_drawn_as_two_levels_and_the_riser() {
        let model = BodyModel::planar();
        let state = SimState::new(&model);
        let pose = Pose::capture(&model, &state, 0.0);
        let ground = Ground {
            step_height_cm: 5.0,
            step_distance_m: pose.pelvis.x + 0.1,
            ..Ground::default()
        };
        let style = FilmstripStyle {
            front_view: false,
            ..FilmstripStyle::default()
        };
        let svg = render_filmstrip_on(&[pose], "step", &style, &ground);
        let line = svg.lines().find(|l| l.contains("#8a6d3b")).unwrap();
        assert!(line.starts_with("<polyline"), "{line}");
        let pts: Vec<f64> = line
            .split('"')
            .nth(1)
            .unwrap()
            .split([' ', ','])
            .map(|x| x.parse().unwrap())
            .collect();
        let cx = 20.0 + 0.5 * style.panel_width * style.scale;
        assert_eq!(pts.len(), 8, "{line}");
        assert!(
            (pts[2] - (cx + 11.0)).abs() < 0.11 && pts[2] == pts[4],
            "{line}"
        );
        assert!(
            (pts[3] - pts[5] - 5.5).abs() < 0.11 && pts[1] == pts[3],
            "{line}"
        );
    }
}
