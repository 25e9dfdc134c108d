//! Plots as standalone SVG documents: line plots ([`LinePlot`]) and heat maps ([`Heatmap`]),
//! drawn by hand (axes, ticks with round numbers, labels with units, a legend), with no
//! dependency and no fonts (the text is SVG `<text>`, rendered by whatever shows the file).
//!
//! One drawing serves both uses: the report and the viewer inline the very SVG that
//! `evobiped report` writes as a file for papers. Every plot is an `<svg class="plot">` whose
//! `data-x0`/`data-x1` attributes (the x range) and `data-left`/`data-right` (its pixels) let
//! the viewer's script draw a cursor on it.

use std::fmt::Write as _;

/// Colours of successive lines (Tableau 10, readable in print and by most colour-blind readers).
pub const PALETTE: [&str; 10] = [
    "#4e79a7", "#f28e2b", "#e15759", "#76b7b2", "#59a14f", "#edc948", "#b07aa1", "#ff9da7",
    "#9c755f", "#bab0ac",
];

/// One line of a [`LinePlot`]: points `(x, y)` (non-finite y breaks the line).
#[derive(Clone, Debug)]
pub struct Line {
    /// Legend text (empty: not in the legend).
    pub label: String,
    /// The points.
    pub points: Vec<(f64, f64)>,
    /// CSS colour.
    pub color: String,
    /// Stroke width, px.
    pub width: f64,
    /// Stroke opacity, 0-1.
    pub opacity: f64,
    /// Dashed.
    pub dashed: bool,
}

impl Line {
    /// A solid line of width 1.8 px.
    pub fn new(label: &str, points: Vec<(f64, f64)>, color: &str) -> Line {
        Line {
            label: label.to_string(),
            points,
            color: color.to_string(),
            width: 1.8,
            opacity: 1.0,
            dashed: false,
        }
    }
}

/// A line plot: title, axis labels (with their units), lines.
#[derive(Clone, Debug, Default)]
pub struct LinePlot {
    /// Short name, used as the file stem (`fitness` -> `fitness.svg`) and `data-plot`.
    pub name: String,
    /// Caption above the plot.
    pub title: String,
    /// x axis label, with unit, e.g. `generation` or `gait cycle [%]`.
    pub x_label: String,
    /// y axis label, with unit.
    pub y_label: String,
    /// The lines, drawn in order.
    pub lines: Vec<Line>,
    /// Fixed x range (default: the data's).
    pub x_range: Option<(f64, f64)>,
    /// x takes whole numbers only (generations): no fractional ticks.
    pub x_integer: bool,
}

/// Plot size, px.
pub const WIDTH: f64 = 560.0;
/// See [`WIDTH`].
pub const HEIGHT: f64 = 300.0;
const LEFT: f64 = 62.0;
const RIGHT: f64 = 14.0;
const TOP: f64 = 28.0;
const BOTTOM: f64 = 44.0;

/// Round tick positions covering `[lo, hi]`, about `n` of them (1, 2, 5 times a power of 10).
pub fn ticks(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    if !(lo.is_finite() && hi.is_finite()) || hi <= lo {
        return vec![lo];
    }
    let raw = (hi - lo) / n.max(1) as f64;
    let mag = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 5.0, 10.0]
        .into_iter()
        .map(|m| m * mag)
        .find(|s| *s >= raw)
        .unwrap_or(10.0 * mag);
    let first = (lo / step).ceil() as i64;
    let last = (hi / step).floor() as i64;
    (first..=last).map(|k| k as f64 * step).collect()
}

/// A tick label: few digits, no `-0`.
fn tick_label(v: f64, step: f64) -> String {
    let digits = if step >= 1.0 || step == 0.0 {
        0
    } else {
        (-step.log10().floor()) as usize
    };
    let s = format!("{v:.digits$}");
    if s.trim_start_matches('-')
        .chars()
        .all(|c| c == '0' || c == '.')
    {
        "0".to_string()
    } else {
        s
    }
}

/// Escape text for XML.
pub fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// The data range of `values` (finite ones), widened when flat; `(0, 1)` when empty.
fn range(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in values.filter(|v| v.is_finite()) {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if lo > hi {
        return (0.0, 1.0);
    }
    if hi - lo < 1e-12 {
        let pad = if lo.abs() > 1e-12 {
            lo.abs() * 0.1
        } else {
            1.0
        };
        return (lo - pad, hi + pad);
    }
    (lo, hi)
}

fn header(s: &mut String, name: &str, title: &str, x: (f64, f64), right: f64) {
    let _ = write!(
        s,
        "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"plot\" data-plot=\"{}\" \
         width=\"{WIDTH}\" height=\"{HEIGHT}\" viewBox=\"0 0 {WIDTH} {HEIGHT}\" \
         data-x0=\"{}\" data-x1=\"{}\" data-left=\"{LEFT}\" data-right=\"{}\" \
         data-top=\"{TOP}\" data-bottom=\"{}\" font-family=\"Helvetica, Arial, sans-serif\" \
         font-size=\"11\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n\
         <text x=\"{}\" y=\"17\" font-size=\"13\" font-weight=\"bold\" text-anchor=\"middle\">{}</text>\n",
        esc(name),
        x.0,
        x.1,
        WIDTH - right,
        HEIGHT - BOTTOM,
        (LEFT + WIDTH - right) / 2.0,
        esc(title)
    );
}

/// The x axis (ticks, labels, the axis label) under a plot area spanning `x`.
fn x_axis(s: &mut String, x: (f64, f64), label: &str, right: f64, integer: bool) {
    let px = |v: f64| LEFT + (v - x.0) / (x.1 - x.0) * (WIDTH - LEFT - right);
    let mut xt = ticks(x.0, x.1, 6);
    if integer {
        xt.retain(|v| v.fract() == 0.0);
    }
    let step = if xt.len() > 1 { xt[1] - xt[0] } else { 1.0 };
    let step = if integer { step.max(1.0) } else { step };
    let y0 = HEIGHT - BOTTOM;
    x_ticks(s, &xt, px, y0, step, "");
    let _ = writeln!(
        s,
        "<line x1=\"{LEFT}\" y1=\"{y0}\" x2=\"{}\" y2=\"{y0}\" stroke=\"black\"/>\
         <text x=\"{}\" y=\"{}\" text-anchor=\"middle\">{}</text>",
        WIDTH - right,
        (LEFT + WIDTH - right) / 2.0,
        HEIGHT - 8.0,
        esc(label)
    );
}

impl LinePlot {
    /// The plot as an SVG document.
    pub fn svg(&self) -> String {
        let x = self.x_range.unwrap_or_else(|| {
            range(
                self.lines
                    .iter()
                    .flat_map(|l| l.points.iter().filter(|p| p.1.is_finite()).map(|p| p.0)),
            )
        });
        let (ylo, yhi) = range(self.lines.iter().flat_map(|l| l.points.iter().map(|p| p.1)));
        let pad = 0.05 * (yhi - ylo);
        let y = (ylo - pad, yhi + pad);
        // More than three legend rows go beside the plot, not over the data.
        let labelled: Vec<&Line> = self.lines.iter().filter(|l| !l.label.is_empty()).collect();
        let outside = labelled.len() > 3;
        // Wide enough for the longest label (about 6.2 px a character, as `header` writes it).
        let longest = labelled.iter().map(|l| l.label.chars().count()).max();
        let right = if outside {
            (32.0 + 6.2 * longest.unwrap_or(0) as f64).clamp(118.0, 220.0)
        } else {
            RIGHT
        };
        let (w, h) = (WIDTH - LEFT - right, HEIGHT - TOP - BOTTOM);
        let px = |v: f64| LEFT + (v - x.0) / (x.1 - x.0) * w;
        let py = |v: f64| TOP + (1.0 - (v - y.0) / (y.1 - y.0)) * h;
        let mut s = String::new();
        header(&mut s, &self.name, &self.title, x, right);
        // y grid, ticks and labels.
        let yt = ticks(y.0, y.1, 5);
        let step = if yt.len() > 1 { yt[1] - yt[0] } else { 1.0 };
        for v in &yt {
            let _ = writeln!(
                s,
                "<line x1=\"{LEFT}\" y1=\"{0:.1}\" x2=\"{1}\" y2=\"{0:.1}\" stroke=\"#e4e4e4\"/>\
                 <text x=\"{2}\" y=\"{3:.1}\" text-anchor=\"end\">{4}</text>",
                py(*v),
                WIDTH - right,
                LEFT - 5.0,
                py(*v) + 4.0,
                tick_label(*v, step)
            );
        }
        let _ = writeln!(
            s,
            "<line x1=\"{LEFT}\" y1=\"{TOP}\" x2=\"{LEFT}\" y2=\"{}\" stroke=\"black\"/>\
             <text transform=\"translate(14 {}) rotate(-90)\" text-anchor=\"middle\">{}</text>",
            HEIGHT - BOTTOM,
            TOP + h / 2.0,
            esc(&self.y_label)
        );
        x_axis(&mut s, x, &self.x_label, right, self.x_integer);
        let _ = writeln!(
            s,
            "<clipPath id=\"clip-{0}\"><rect x=\"{LEFT}\" y=\"{TOP}\" width=\"{w}\" height=\"{h}\"/></clipPath>\
             <g clip-path=\"url(#clip-{0})\" fill=\"none\" stroke-linejoin=\"round\">",
            esc(&self.name)
        );
        for l in &self.lines {
            let mut d = String::new();
            let mut pen_down = false;
            for &(xv, yv) in &l.points {
                if !(xv.is_finite() && yv.is_finite()) {
                    pen_down = false;
                    continue;
                }
                let _ = write!(
                    d,
                    "{}{:.1} {:.1}",
                    if pen_down { " L" } else { " M" },
                    px(xv),
                    py(yv)
                );
                pen_down = true;
            }
            if l.points.len() == 1 || (pen_down && !d.contains('L')) {
                // A single point: a dot, so it is visible.
                if let Some(&(xv, yv)) = l.points.iter().find(|p| p.1.is_finite()) {
                    let _ = writeln!(
                        s,
                        "<circle cx=\"{:.1}\" cy=\"{:.1}\" r=\"2.5\" fill=\"{}\"/>",
                        px(xv),
                        py(yv),
                        l.color
                    );
                }
            }
            let _ = writeln!(
                s,
                "<path d=\"{}\" stroke=\"{}\" stroke-width=\"{}\" stroke-opacity=\"{}\"{}/>",
                d.trim(),
                l.color,
                l.width,
                l.opacity,
                if l.dashed {
                    " stroke-dasharray=\"5 3\""
                } else {
                    ""
                }
            );
        }
        s.push_str("</g>\n");
        // Legend, top right (inside the plot for up to three rows), one row per labelled line.
        let lx = if outside {
            WIDTH - right + 8.0
        } else {
            WIDTH - RIGHT - 130.0
        };
        for (i, l) in labelled.iter().enumerate() {
            let ly = TOP + 10.0 + 13.0 * i as f64;
            let _ = writeln!(
                s,
                "<line x1=\"{lx}\" y1=\"{ly}\" x2=\"{}\" y2=\"{ly}\" stroke=\"{}\" stroke-width=\"2.5\"{}/>\
                 <text x=\"{}\" y=\"{}\">{}</text>",
                lx + 18.0,
                l.color,
                if l.dashed {
                    " stroke-dasharray=\"5 3\""
                } else {
                    ""
                },
                lx + 22.0,
                ly + 4.0,
                esc(&l.label)
            );
        }
        s.push_str("</svg>\n");
        s
    }
}

/// A heat map: one row per channel (neuron, muscle), columns over x, colour = value.
#[derive(Clone, Debug, Default)]
pub struct Heatmap {
    /// See [`LinePlot::name`].
    pub name: String,
    /// Caption.
    pub title: String,
    /// x axis label, with unit.
    pub x_label: String,
    /// Colour bar label, with unit.
    pub value_label: String,
    /// Row labels, top to bottom.
    pub rows: Vec<String>,
    /// `values[row][column]`, columns evenly spaced over `x`.
    pub values: Vec<Vec<f64>>,
    /// The x range the columns span.
    pub x: (f64, f64),
    /// Colour scale range.
    pub scale: (f64, f64),
}

/// A perceptually even colour for t in 0-1 (viridis, 5 stops interpolated).
fn viridis(t: f64) -> String {
    const STOPS: [[f64; 3]; 5] = [
        [68.0, 1.0, 84.0],
        [59.0, 82.0, 139.0],
        [33.0, 145.0, 140.0],
        [94.0, 201.0, 98.0],
        [253.0, 231.0, 37.0],
    ];
    let t = if t.is_finite() {
        t.clamp(0.0, 1.0)
    } else {
        0.0
    };
    let f = t * 4.0;
    let i = (f.floor() as usize).min(3);
    let u = f - i as f64;
    let c: Vec<u8> = (0..3)
        .map(|k| (STOPS[i][k] + u * (STOPS[i + 1][k] - STOPS[i][k])).round() as u8)
        .collect();
    format!("#{:02x}{:02x}{:02x}", c[0], c[1], c[2])
}

impl Heatmap {
    /// The heat map as an SVG document, its height growing with the rows.
    pub fn svg(&self) -> String {
        let left = 118.0;
        let right = 60.0;
        let row_h = 9.0;
        let h = row_h * self.rows.len() as f64;
        let height = TOP + h + BOTTOM;
        let w = WIDTH - left - right;
        let mut s = String::new();
        let _ = write!(
            s,
            "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"plot\" data-plot=\"{}\" \
             width=\"{WIDTH}\" height=\"{height}\" viewBox=\"0 0 {WIDTH} {height}\" \
             data-x0=\"{}\" data-x1=\"{}\" data-left=\"{left}\" data-right=\"{}\" \
             data-top=\"{TOP}\" data-bottom=\"{}\" font-family=\"Helvetica, Arial, sans-serif\" \
             font-size=\"8\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n\
             <text x=\"{}\" y=\"17\" font-size=\"13\" font-weight=\"bold\" text-anchor=\"middle\">{}</text>\n",
            esc(&self.name),
            self.x.0,
            self.x.1,
            left + w,
            TOP + h,
            WIDTH / 2.0,
            esc(&self.title)
        );
        let span = (self.scale.1 - self.scale.0).max(1e-12);
        for (r, (label, row)) in self.rows.iter().zip(&self.values).enumerate() {
            let y = TOP + r as f64 * row_h;
            let cw = w / row.len().max(1) as f64;
            for (c, v) in row.iter().enumerate() {
                let _ = write!(
                    s,
                    "<rect x=\"{:.1}\" y=\"{y:.1}\" width=\"{:.2}\" height=\"{row_h}\" fill=\"{}\"/>",
                    left + c as f64 * cw,
                    cw + 0.3,
                    viridis((v - self.scale.0) / span)
                );
            }
            let _ = writeln!(
                s,
                "<text x=\"{}\" y=\"{:.1}\" text-anchor=\"end\">{}</text>",
                left - 4.0,
                y + row_h - 1.5,
                esc(label)
            );
        }
        // The x axis, drawn as for a line plot but in this plot's geometry.
        let px = |v: f64| left + (v - self.x.0) / (self.x.1 - self.x.0) * w;
        let xt = ticks(self.x.0, self.x.1, 6);
        let step = if xt.len() > 1 { xt[1] - xt[0] } else { 1.0 };
        let y0 = TOP + h;
        x_ticks(&mut s, &xt, px, y0, step, " font-size=\"11\"");
        let _ = writeln!(
            s,
            "<text x=\"{}\" y=\"{}\" font-size=\"11\" text-anchor=\"middle\">{}</text>",
            left + w / 2.0,
            height - 8.0,
            esc(&self.x_label)
        );
        // Colour bar.
        let bx = left + w + 14.0;
        for k in 0..20 {
            let t = 1.0 - (k as f64 + 0.5) / 20.0;
            let _ = write!(
                s,
                "<rect x=\"{bx}\" y=\"{:.1}\" width=\"10\" height=\"{:.2}\" fill=\"{}\"/>",
                TOP + k as f64 * h / 20.0,
                h / 20.0 + 0.3,
                viridis(t)
            );
        }
        let _ = writeln!(
            s,
            "<text x=\"{}\" y=\"{}\" font-size=\"10\">{}</text>\
             <text x=\"{}\" y=\"{}\" font-size=\"10\">{}</text>\
             <text transform=\"translate({} {}) rotate(-90)\" font-size=\"10\" text-anchor=\"middle\">{}</text>",
            bx + 12.0,
            TOP + 8.0,
            tick_label(self.scale.1, span / 10.0),
            bx + 12.0,
            TOP + h,
            tick_label(self.scale.0, span / 10.0),
            bx + 40.0,
            TOP + h / 2.0,
            esc(&self.value_label)
        );
        s.push_str("</svg>\n");
        s
    }
}

/// The x axis' tick marks and labels at `xt` (drawn at `px(v)`, below `y0`); `attrs` are extra
/// attributes of the labels.
fn x_ticks(s: &mut String, xt: &[f64], px: impl Fn(f64) -> f64, y0: f64, step: f64, attrs: &str) {
    for v in xt {
        let _ = writeln!(
            s,
            "<line x1=\"{0:.1}\" y1=\"{y0}\" x2=\"{0:.1}\" y2=\"{1}\" stroke=\"black\"/>\
             <text x=\"{0:.1}\" y=\"{2}\"{attrs} text-anchor=\"middle\">{3}</text>",
            px(*v),
            y0 + 4.0,
            y0 + 16.0,
            tick_label(*v, step)
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ticks_are_round_and_cover_the_range() {
        assert_eq!(
            ticks(0.0, 100.0, 5),
            vec![0.0, 20.0, 40.0, 60.0, 80.0, 100.0]
        );
        assert_eq!(ticks(-0.3, 0.3, 3), vec![-0.2, 0.0, 0.2]);
        assert_eq!(tick_label(-0.0, 0.2), "0");
        assert_eq!(tick_label(0.4, 0.2), "0.4");
    }

    #[test]
    fn a_line_plot_has_its_labels_lines_and_legend() {
        let p = LinePlot {
            name: "fitness".into(),
            title: "Fitness".into(),
            x_label: "generation".into(),
            y_label: "fitness [-]".into(),
            lines: vec![
                Line::new(
                    "best",
                    vec![(0.0, 1.0), (1.0, f64::NAN), (2.0, 3.0), (3.0, 4.0)],
                    PALETTE[0],
                ),
                Line::new("mean <x>", vec![(0.0, 0.5)], PALETTE[1]),
            ],
            x_range: None,
            x_integer: true,
        };
        let s = p.svg();
        assert!(s.starts_with("<svg") && s.ends_with("</svg>\n"));
        for t in [
            "Fitness",
            "generation",
            "fitness [-]",
            "best",
            "mean &lt;x&gt;",
        ] {
            assert!(s.contains(t), "{t} missing");
        }
        // The NaN breaks the line: two moves, one line segment.
        let best = s
            .lines()
            .find(|l| l.contains("stroke=\"#4e79a7\" stroke-width=\"1.8\""))
            .unwrap();
        assert_eq!(best.matches('M').count(), 2);
        // A single point is drawn as a dot.
        assert!(s.contains("<circle"));
        // Whole-number ticks only: 0, 1, 2, 3 (not 0.5).
        assert!(s.contains(">3</text>") && !s.contains(">0.5</text>"));
    }

    #[test]
    fn a_heatmap_has_a_cell_per_value_and_row_labels() {
        let h = Heatmap {
            name: "m".into(),
            title: "Muscles".into(),
            x_label: "gait cycle [%]".into(),
            value_label: "activation [0-1]".into(),
            rows: vec!["a".into(), "b".into()],
            values: vec![vec![0.0, 1.0, 0.5], vec![0.2, 0.3, 0.4]],
            x: (0.0, 100.0),
            scale: (0.0, 1.0),
        };
        let s = h.svg();
        assert_eq!(s.matches("height=\"9\"").count(), 6);
        assert!(s.contains("#440154") && s.contains("#fde725"));
        assert!(s.contains(">activation [0-1]<"));
    }
}
