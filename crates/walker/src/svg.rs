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
        }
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

/// Render `poses` as one SVG document with a caption line `title` at the top.
pub fn render_filmstrip(poses: &[Pose], title: &str, style: &FilmstripStyle) -> String {
    let s = style.scale;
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
        let _ = writeln!(
            out,
            r##"<line x1="{margin}" y1="{ground_y:.1}" x2="{:.1}" y2="{ground_y:.1}" stroke="#8a6d3b" stroke-width="2"/>"##,
            width - margin
        );
        for (i, pose) in poses.iter().enumerate() {
            let cx = margin + (i as f64 + 0.5) * style.panel_width * s;
            let centre = horiz(&pose.pelvis);
            let map = |p: &Vector3<f64>| (cx + (horiz(p) - centre) * s, ground_y - p.z * s);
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
}
