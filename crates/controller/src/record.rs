//! Trajectory outputs as [`Recorder`]s: [`CsvRecorder`] (a table of the walk),
//! [`SvgRecorder`] (a filmstrip of stick figures, [`crate::svg`]) and [`MotionRecorder`] (the
//! motion at a frame rate: BVH, MuJoCo qpos, segment positions).
//!
//! Both build their output in memory, so the caller writes the file in one go (atomically)
//! after the walk, and a failure leaves no partial file.

use crate::svg::{render_filmstrip_on, FilmstripStyle, Pose};
use biped_sim::model::{BodyModel, DofKind, RootKind};
use biped_sim::walk::Ground;
use biped_sim::{qpos_names, BvhError, BvhSkeleton, Frame, Recorder};
use std::fmt::Write as _;

/// A CSV table of the walk, one row per frame.
///
/// Columns (the header row gives each name with its unit in brackets): `time [s]`; every joint
/// DOF angle in body order, `hip_r_flex [rad]`, ... (`[m]` for slides; the planar body's root
/// slides and hinge are included); `contact_r [0/1]`, `contact_l [0/1]` (foot on the ground);
/// `com_x [m]`, `com_y [m]`, `com_z [m]` (centre of mass, world); `pelvis_x [m]`,
/// `pelvis_y [m]`, `pelvis_z [m]` (root segment origin); for every segment its orientation in the
/// world as ZYX Euler angles (`R = Rz(yaw) Ry(pitch) Rx(roll)`, as the sensors' `r1x r1y r1z` for
/// the pelvis), `pelvis_roll [rad]`, `pelvis_pitch [rad]`, `pelvis_yaw [rad]`, `thigh_r_roll
/// [rad]`, ...; and one activation per muscle,
/// `act_soleus_r [0-1]`, ... Numbers are printed exactly (shortest round-trip form).
///
/// A walk with pushes (`[[walk.pushes]]`) adds, for push i in the configuration's order, its
/// force acting over the step that starts at the row, world components, 0 when it does not act:
/// `push0_pelvis_x [N]`, `push0_pelvis_y [N]`, `push0_pelvis_z [N]`, ... (the segment's name
/// after the index). A walk on a slope adds `ground_slope [%]` (the slope, every row) and then
/// every position, angle and force of the table is in the slope's frame (x along the surface,
/// uphill for a positive slope; z along its normal; [`biped_sim::walk::ground`]). A walk with
/// a step adds `ground_z [m]`, the ground's height under the centre of mass (0 before the
/// step, its height beyond). Walks without pushes on flat ground have none of these, so their
/// tables are as before.
#[derive(Clone, Debug)]
pub struct CsvRecorder {
    interval: f64,
    text: String,
    rows: usize,
}

impl CsvRecorder {
    /// A recorder taking a row every `interval` seconds (0: every 0.5 ms step).
    pub fn new(interval: f64) -> CsvRecorder {
        CsvRecorder {
            interval,
            text: String::new(),
            rows: 0,
        }
    }

    /// Rows recorded so far (without the header).
    pub fn rows(&self) -> usize {
        self.rows
    }

    /// The CSV text so far (empty before the first frame: the header needs the walker).
    pub fn as_str(&self) -> &str {
        &self.text
    }

    /// The CSV text.
    pub fn into_string(self) -> String {
        self.text
    }

    fn header(&mut self, frame: &Frame<'_>) {
        let w = frame.walker;
        let mut cols = vec!["time [s]".to_string()];
        for d in &w.body().dofs {
            let unit = match d.kind {
                DofKind::Hinge => "rad",
                DofKind::Slide => "m",
            };
            cols.push(format!("{} [{unit}]", d.name));
        }
        cols.extend(["contact_r [0/1]", "contact_l [0/1]"].map(String::from));
        for p in ["com", "pelvis"] {
            for a in ["x", "y", "z"] {
                cols.push(format!("{p}_{a} [m]"));
            }
        }
        for seg in &w.body().segments {
            for a in ["roll", "pitch", "yaw"] {
                cols.push(format!("{}_{a} [rad]", seg.name));
            }
        }
        for m in &w.muscles().muscles {
            cols.push(format!("act_{} [0-1]", m.name));
        }
        for (i, (b, _)) in frame.push_forces().enumerate() {
            for a in ["x", "y", "z"] {
                cols.push(format!("push{i}_{}_{a} [N]", w.body().segments[b].name));
            }
        }
        if !frame.ground.is_level() {
            cols.push("ground_slope [%]".to_string());
        }
        if frame.ground.step().is_some() {
            cols.push("ground_z [m]".to_string());
        }
        self.text.push_str(&cols.join(","));
        self.text.push('\n');
    }
}

impl Recorder for CsvRecorder {
    fn interval(&self) -> f64 {
        self.interval
    }

    fn record(&mut self, frame: &Frame<'_>) {
        if self.rows == 0 {
            self.header(frame);
        }
        let st = frame.state;
        let s = &mut self.text;
        let _ = write!(s, "{}", frame.time);
        for q in &st.sensors.joint_angle {
            let _ = write!(s, ",{q}");
        }
        for c in st.sensors.foot_contact {
            let _ = write!(s, ",{}", u8::from(c));
        }
        let pelvis = st.xpos.first().copied().unwrap_or_default();
        for v in [st.sensors.com, pelvis] {
            let _ = write!(s, ",{},{},{}", v.x, v.y, v.z);
        }
        for ang in (0..st.xrot.len()).map(|b| st.segment_angle(b)) {
            let _ = write!(s, ",{},{},{}", ang.x, ang.y, ang.z);
        }
        for a in frame.activations {
            let _ = write!(s, ",{a}");
        }
        for (_, f) in frame.push_forces() {
            let _ = write!(s, ",{},{},{}", f.x, f.y, f.z);
        }
        if !frame.ground.is_level() {
            let _ = write!(s, ",{}", frame.ground.slope_percent);
        }
        if let Some(step) = frame.ground.step() {
            let _ = write!(s, ",{}", step.height_at(st.sensors.com.x));
        }
        s.push('\n');
        self.rows += 1;
    }
}

/// Collects stick-figure poses every `interval` seconds and renders them as an SVG filmstrip
/// ([`crate::svg`]); the front view row is left out for a planar body.
#[derive(Clone, Debug)]
pub struct SvgRecorder {
    interval: f64,
    poses: Vec<Pose>,
    planar: bool,
    /// The walk's ground (from its frames).
    ground: Ground,
    /// Layout of the picture.
    pub style: FilmstripStyle,
}

impl SvgRecorder {
    /// A recorder taking a pose every `interval` seconds (about 0.2-0.5 s reads well; each pose
    /// is a figure about 100 pixels wide).
    pub fn new(interval: f64) -> SvgRecorder {
        SvgRecorder {
            interval,
            poses: Vec::new(),
            planar: false,
            ground: Ground::default(),
            style: FilmstripStyle::default(),
        }
    }

    /// The poses recorded.
    pub fn poses(&self) -> &[Pose] {
        &self.poses
    }

    /// The SVG document, with `title` as its caption line; at most `style.max_figures`
    /// figures (every n-th pose when there are more).
    pub fn render(&self, title: &str) -> String {
        let style = FilmstripStyle {
            front_view: self.style.front_view && !self.planar,
            ..self.style.clone()
        };
        let every = self.poses.len().div_ceil(style.max_figures.max(1)).max(1);
        let shown: Vec<Pose> = self.poses.iter().step_by(every).cloned().collect();
        render_filmstrip_on(&shown, title, &style, &self.ground)
    }
}

impl Recorder for SvgRecorder {
    fn interval(&self) -> f64 {
        self.interval
    }

    fn record(&mut self, frame: &Frame<'_>) {
        self.planar = frame.walker.body().root == RootKind::Planar;
        self.ground = frame.ground;
        let st = frame.state;
        let mut pose = Pose::capture(frame.walker.body(), st, frame.time);
        for (b, f) in frame.push_forces() {
            if f != nalgebra::Vector3::zeros() {
                pose.add_push(st.xcom[b], f);
            }
        }
        self.poses.push(pose);
    }
}

/// Which of a walk's frames a fixed-rate recorder keeps: frame k is the first state the walk
/// shows at or after `k / fps` s (within 1e-9 s), and a frame with a non-finite qpos (a
/// diverged walk) ends the recording. Shared by [`MotionRecorder`] and the viewer's recorder.
#[derive(Clone, Debug)]
pub struct FrameGrid {
    fps: f64,
    kept: usize,
    /// No frames after a non-finite one.
    stopped: bool,
}

impl FrameGrid {
    /// The grid of `fps` frames per second (positive and finite).
    pub fn new(fps: f64) -> FrameGrid {
        FrameGrid {
            fps,
            kept: 0,
            stopped: false,
        }
    }

    /// Frames per second.
    pub fn fps(&self) -> f64 {
        self.fps
    }

    /// Whether to keep `frame` (counted as kept when true): the next grid time is due and the
    /// state is finite.
    pub fn keep(&mut self, frame: &Frame<'_>) -> bool {
        const EPS: f64 = 1e-9;
        let due = self.kept as f64 / self.fps;
        if self.stopped || frame.time < due - EPS {
            return false;
        }
        if frame.state.qpos.iter().any(|q| !q.is_finite()) {
            self.stopped = true;
            return false;
        }
        self.kept += 1;
        true
    }
}

/// The motion sampled at a fixed frame rate, for other tools: a BVH file for animation
/// programs ([`MotionRecorder::bvh`], [`biped_sim::bvh`]), the qpos trajectory in MuJoCo's
/// order for the exported MJCF ([`MotionRecorder::qpos_csv`]) and every segment's world
/// position ([`MotionRecorder::positions_csv`]).
///
/// Frame k is the first state the walk shows at or after `k / fps` s (within 1e-9 s), from
/// k = 0 at the start to the walk's end (the final state counts when it falls on the grid), so
/// a walk of T s has `floor(T fps) + 1` frames. A frame is exactly `k / fps` when `1 / fps` is
/// a multiple of the time step (100 fps at 0.5 ms); otherwise it is up to one step late, and
/// the CSV files give each frame's true time. The frame rate must not exceed `1 / dt` (one frame
/// per step at most; the caller checks it). A frame with a non-finite qpos (a diverged walk)
/// ends the recording.
#[derive(Clone, Debug)]
pub struct MotionRecorder {
    grid: FrameGrid,
    times: Vec<f64>,
    /// `nq` values per frame, MuJoCo's order.
    qpos: Vec<f64>,
    /// 3 values per segment per frame, m, world.
    xpos: Vec<f64>,
}

impl MotionRecorder {
    /// A recorder of `fps` frames per second (positive and finite).
    pub fn new(fps: f64) -> MotionRecorder {
        MotionRecorder {
            grid: FrameGrid::new(fps),
            times: Vec::new(),
            qpos: Vec::new(),
            xpos: Vec::new(),
        }
    }

    /// Frames recorded.
    pub fn frames(&self) -> usize {
        self.times.len()
    }

    /// Offer a frame; it is kept when the next grid time `k / fps` is due.
    pub fn offer(&mut self, frame: &Frame<'_>) {
        if !self.grid.keep(frame) {
            return;
        }
        let st = frame.state;
        self.times.push(frame.time);
        self.qpos.extend_from_slice(&st.qpos);
        for p in &st.xpos {
            self.xpos.extend_from_slice(&[p.x, p.y, p.z]);
        }
    }

    /// The BVH file (hierarchy of `body`, `Frame Time` = 1 / fps, one line per frame), or why
    /// the body has no BVH skeleton.
    pub fn bvh(&self, body: &BodyModel) -> Result<String, BvhError> {
        let sk = BvhSkeleton::new(body)?;
        let mut s = sk.hierarchy(body);
        let _ = writeln!(s, "MOTION");
        let _ = writeln!(s, "Frames: {}", self.frames());
        let _ = writeln!(s, "Frame Time: {}", 1.0 / self.grid.fps());
        for q in self.qpos.chunks_exact(body.nq()) {
            sk.write_frame(body, q, &mut s);
        }
        Ok(s)
    }

    /// CSV: `time` (s) then the qpos in MuJoCo's order for `evobiped model --mjcf` of `body`,
    /// each column named by [`biped_sim::qpos_names`]; one row per frame, numbers exact.
    pub fn qpos_csv(&self, body: &BodyModel) -> String {
        let mut s = String::from("time");
        for n in qpos_names(body) {
            let _ = write!(s, ",{n}");
        }
        s.push('\n');
        for (t, q) in self.times.iter().zip(self.qpos.chunks_exact(body.nq())) {
            row(&mut s, *t, q);
        }
        s
    }

    /// CSV: `time` (s) then `<segment>_x,<segment>_y,<segment>_z` (m, world) of every
    /// segment frame's origin (its joint centre; MuJoCo's `xpos` of that body), in body order;
    /// one row per frame, numbers exact.
    pub fn positions_csv(&self, body: &BodyModel) -> String {
        let mut s = String::from("time");
        for seg in &body.segments {
            for a in ["x", "y", "z"] {
                let _ = write!(s, ",{}_{a}", seg.name);
            }
        }
        s.push('\n');
        let n = 3 * body.segments.len();
        for (t, p) in self.times.iter().zip(self.xpos.chunks_exact(n)) {
            row(&mut s, *t, p);
        }
        s
    }
}

fn row(s: &mut String, t: f64, values: &[f64]) {
    let _ = write!(s, "{t}");
    for v in values {
        let _ = write!(s, ",{v}");
    }
    s.push('\n');
}

impl Recorder for MotionRecorder {
    fn interval(&self) -> f64 {
        // Every step is offered; `offer` keeps the ones on the frame grid.
        0.0
    }

    fn record(&mut self, frame: &Frame<'_>) {
        self.offer(frame);
    }
}
