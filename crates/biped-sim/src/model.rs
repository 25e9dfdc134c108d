//! The immutable body description ([`BodyModel`]): segments, joint DOFs, passive joint
//! parameters and contact points, loaded from a TOML file and validated.
//!
//! A model never changes during a simulation; everything that does lives in
//! [`crate::SimState`]. The default body (the paper's, see `models/body3d.toml`) is embedded in
//! the binary, so [`BodyModel::default_3d`] needs no file at run time.
//!
//! ## Degrees of freedom (default body, in this order: qpos/qvel after the root)
//!
//! Every joint DOF is a hinge about a fixed axis of the child segment's frame, several hinges of
//! one joint applied in sequence (`R = R_parent * R(a1, q1) * R(a2, q2) * ...`), exactly like
//! several MuJoCo `<joint>` elements in one `<body>`. Frames: x forward, y left, z up in the
//! upright reference posture (all angles zero).
//!
//! | joint | DOFs in order | axes (segment frame) | positive sense |
//! |---|---|---|---|
//! | root (pelvis) | free: x y z, quaternion | world / pelvis | qpos `[x y z qw qx qy qz]` |
//! | hip_r | flex, add, rot | -y, +x, +z | flexion, adduction, internal rotation |
//! | knee_r | flex | +y | flexion |
//! | ankle_r | dorsi, inv | -y, +x | dorsiflexion (pitch), then inversion |
//! | hip_l | flex, add, rot | -y, -x, -z | as right (mirrored) |
//! | knee_l | flex | +y | flexion |
//! | ankle_l | dorsi, inv | -y, -x | as right (mirrored) |
//! | waist | flex, bend, twist | +y, +x, +z | forward bend, bend right, twist left |
//! | shoulder_r | flex, add, rot | -y, +x, +z | flexion, adduction, internal rotation |
//! | elbow_r | flex | -y | flexion |
//! | shoulder_l | flex, add, rot | -y, -x, -z | as right (mirrored) |
//! | elbow_l | flex | -y | flexion |
//!
//! 6 + 23 = 29 DOF (nq = 30 with the quaternion). Segments are listed depth-first (each
//! segment's subtree follows it contiguously), which makes the DOF order equal to MuJoCo's for
//! the same nested MJCF; the loader enforces it. The planar variant ([`BodyModel::planar`])
//! keeps only the DOFs about ±y and replaces the free root by slide x, slide z, hinge y
//! (3 + 11 = 14 DOF).

//!
//! ## Where the numbers come from (details and units in `models/body3d.toml`)
//! - Masses and principal moments of inertia: the paper's Table 1 (total 64.78 kg). Table 1's
//!   upper-torso moments (1.6193, 1.0876, 0.3785) violate the triangle inequality, which no rigid
//!   body can have (the loader and MuJoCo reject them); the largest is lowered to 1.46.
//! - Lengths and centres of mass: the extracted Table 1 lost those columns, so they follow
//!   de Leva 1996 (J Biomech 29:1223, male) scaled to a 1.70 m person: thigh 0.4123 m (COM 0.1688
//!   from the hip), shank 0.4238 m (COM 0.1890 from the knee), foot 0.2520 m (COM 0.111 from the
//!   heel), upper arm 0.2751 m (COM 0.1588), forearm with hand 0.2626 m (COM 0.1773), lower torso
//!   = LPT 0.1423 m (COM 0.0553 above the hips), upper torso = MPT + UPT + head 0.5756 m (COM
//!   0.248 above the waist). Assumed: ankle height 0.08 m, heel 0.05 m behind and first
//!   metatarsal head 0.14 m ahead of the ankle, hip centres ±0.085 m, shoulders 0.33 m above the
//!   waist and ±0.175 m.
//! - Passive moments: Anderson & Pandy double exponentials for hip flexion, knee and ankle
//!   dorsiflexion (sign-converted), a generic soft limit (1 N m at the range limit, e-fold per
//!   0.05 rad) elsewhere, plus linear damping 0.5-1 N m s/rad.
//! - Contact: see [`ContactParams`] and `contact.rs` (Gerritsen normal force, Taga anchor
//!   friction; Taga's tangential damping 1e3 N s/m is lowered to 100 because it is unstable with
//!   explicit integration at 0.5 ms on the light feet).
//!
//! ## Known limitation
//! Three hinges in sequence are singular (gimbal lock) when the middle angle is ±pi/2 (e.g. the
//! shoulder abducted to the horizontal: flexion and rotation axes align); the mass matrix loses
//! rank there and accelerations grow without bound, in MuJoCo as here.

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};
use std::path::Path;

/// The default body file, embedded at compile time.
pub const DEFAULT_BODY_TOML: &str = include_str!("../models/body3d.toml");

/// How the root segment (the first one in the file) is attached to the world.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RootKind {
    /// Free-floating, 6 DOF: qpos `[x y z qw qx qy qz]` (world position of the root frame origin
    /// in m, unit quaternion world-from-root), qvel `[vx vy vz]` (m/s, world) then `[wx wy wz]`
    /// (rad/s, root frame), as MuJoCo's free joint.
    Free,
    /// Sagittal plane: the root segment carries its own DOFs (slide x, slide z, hinge y) like any
    /// other segment, attached to the world.
    Planar,
    /// Welded to the world at the origin (for tests: pendulums).
    Fixed,
}

/// Kind of a joint DOF.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DofKind {
    /// Rotation about `axis` through the segment frame origin; coordinate in rad.
    Hinge,
    /// Translation along `axis`; coordinate in m.
    Slide,
}

/// Which foot a segment is (for per-side contact outputs).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Side {
    /// Right foot, index 0 in per-side outputs.
    Right,
    /// Left foot, index 1 in per-side outputs.
    Left,
}

/// Passive visco-elastic joint moment of one DOF (ligaments and range limits):
/// `T = k1 exp(k2 (q - theta2)) + k3 exp(k4 (q - theta1)) - damping * qdot`.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PassiveParams {
    /// N m (hinge) or N (slide). Default 0.
    #[serde(default)]
    pub k1: f64,
    /// 1/rad (hinge) or 1/m. Default 0.
    #[serde(default)]
    pub k2: f64,
    /// rad or m. Default 0.
    #[serde(default)]
    pub theta2: f64,
    /// N m or N. Default 0.
    #[serde(default)]
    pub k3: f64,
    /// 1/rad or 1/m. Default 0.
    #[serde(default)]
    pub k4: f64,
    /// rad or m. Default 0.
    #[serde(default)]
    pub theta1: f64,
    /// N m s/rad or N s/m, linear viscous damping (>= 0). Default 0.
    #[serde(default)]
    pub damping: f64,
}

impl PassiveParams {
    /// No passive moment at all.
    pub const NONE: PassiveParams = PassiveParams {
        k1: 0.0,
        k2: 0.0,
        theta2: 0.0,
        k3: 0.0,
        k4: 0.0,
        theta1: 0.0,
        damping: 0.0,
    };
}

/// Where the gimbal guard of a three-hinge joint's middle DOF begins, |q| in rad (69 deg, 0.37
/// rad short of the singular pi/2). Three successive orthogonal hinges (Euler angles, as
/// MuJoCo's chain of hinge joints) cannot represent a rotation whose middle angle is +-pi/2
/// with three independent axes: there the first and the third axis coincide, the joint's
/// mass matrix is singular, and a walk that swings a limb through that posture diverges
/// (the shoulders' abduction range reaches -2.8 rad; random controllers fling the arms
/// there). The guard is a stop beyond this angle that is exactly zero inside it, so every
/// posture a walker reaches before it is simulated unchanged. In the paper's body it guards
/// shoulder abduction (beyond 69 deg, which a walking arm never reaches: the shoulder
/// elevates further only with the scapula, which this model lacks), hip abduction and waist
/// lateral bend (both far inside their own soft range limits).
pub const GIMBAL_GUARD_ANGLE: f64 = 1.2;

/// The index (0..3) of the middle hinge of `dofs` when they are a joint of exactly three
/// mutually orthogonal hinges (singular at a middle angle of +-pi/2).
fn gimbal_middle(dofs: &[Dof]) -> Option<usize> {
    let orthogonal = |a: &Vector3<f64>, b: &Vector3<f64>| a.dot(b).abs() < 1e-9;
    match dofs {
        [a, b, c] if dofs.iter().all(|d| d.kind == DofKind::Hinge) => {
            (orthogonal(&a.axis, &b.axis)
                && orthogonal(&b.axis, &c.axis)
                && orthogonal(&a.axis, &c.axis))
            .then_some(1)
        }
        _ => None,
    }
}

/// One joint degree of freedom.
#[derive(Debug, Clone, PartialEq)]
pub struct Dof {
    /// Unique name, e.g. `hip_r_flex`.
    pub name: String,
    /// Name of the joint this DOF belongs to, e.g. `hip_r`.
    pub joint: String,
    /// Hinge or slide.
    pub kind: DofKind,
    /// Unit axis in the segment's frame (the parent's frame rotated by the DOFs before this one).
    pub axis: Vector3<f64>,
    /// Range of motion `[lo, hi]` in rad (m for slides); enforced softly by `passive`.
    pub range: [f64; 2],
    /// Passive moment parameters.
    pub passive: PassiveParams,
    /// Gimbal guard angle, rad (derived, see [`GIMBAL_GUARD_ANGLE`]): set on the middle hinge
    /// of a joint of three mutually orthogonal hinges, whose chain loses a DOF at a middle angle
    /// of +-pi/2 (gimbal lock); `passive` adds a stop beyond it ([`crate::passive::guard_moment`]).
    pub guard: Option<f64>,
    /// Index of the segment this DOF moves.
    pub segment: usize,
    /// Index of the DOF this one is attached to (the previous DOF of the same segment, or the
    /// last DOF of the nearest ancestor with DOFs); `None`: attached to the root or the world.
    pub parent: Option<usize>,
}

impl Dof {
    /// Whether the axis lies along +-y, the sagittal plane's normal: the DOFs the planar body
    /// keeps ([`BodyModel::to_planar`]; the joint aid holds the other hinges).
    pub fn is_sagittal(&self) -> bool {
        self.axis.y.abs() > 1.0 - 1e-9
    }
}

/// One rigid segment.
#[derive(Debug, Clone, PartialEq)]
pub struct Segment {
    /// Unique name, e.g. `thigh_r`.
    pub name: String,
    /// Index of the parent segment (`None` for the root, index 0).
    pub parent: Option<usize>,
    /// Mass in kg (> 0).
    pub mass: f64,
    /// Principal moments of inertia about the COM along the segment axes x, y, z, kg m^2.
    pub inertia: Vector3<f64>,
    /// Centre of mass in the segment frame, m.
    pub com: Vector3<f64>,
    /// Segment frame origin (the joint centre) in the parent frame at zero joint angles, m.
    pub pos: Vector3<f64>,
    /// Nominal length in m (documentation and drawing only).
    pub length: f64,
    /// Range of indices into [`BodyModel::dofs`] of this segment's joint DOFs.
    pub dofs: std::ops::Range<usize>,
    /// `Some(side)` if this segment is a foot.
    pub foot: Option<Side>,
}

/// One ground contact point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactPoint {
    /// Segment the point is fixed to.
    pub segment: usize,
    /// Position in the segment frame, m.
    pub pos: Vector3<f64>,
    /// Foot side of the segment (`None` for a contact point on a non-foot segment).
    pub side: Option<Side>,
}

/// Ground contact law constants (ground is the plane z = 0).
///
/// Normal: `F_n = max(0, k d^e (1 - c zdot))` with penetration `d = -z > 0`.
/// Tangential: a spring-damper to the point's ground anchor, remembered while the point sticks,
/// `F_t = -k_t (p - anchor) - b_t v_t`, capped at `mu F_n`; when capped, the anchor slides so the
/// spring force stays on the friction cone (Taga 1991 style).
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ContactParams {
    /// k, N/m^e. Default file: 5e7 (gait2d).
    pub stiffness: f64,
    /// e, dimensionless (>= 1). Default file: 3.
    pub exponent: f64,
    /// c, s/m (>= 0). Default file: 0.85.
    pub damping: f64,
    /// mu, dimensionless (>= 0). Default file: 1.0.
    pub friction: f64,
    /// k_t, N/m (> 0). Default file: 1e4 (Taga).
    pub tangential_stiffness: f64,
    /// b_t, N s/m (>= 0). Default file: 100.
    pub tangential_damping: f64,
}

/// The immutable body: segments, DOFs, contact. Build with [`BodyModel::default_3d`],
/// [`BodyModel::planar`], [`BodyModel::from_toml_str`] or [`BodyModel::from_toml_file`].
#[derive(Debug, Clone, PartialEq)]
pub struct BodyModel {
    /// Model name.
    pub name: String,
    /// One line of description (sources).
    pub description: String,
    /// Gravitational acceleration, m/s^2, acting along -z.
    pub gravity: f64,
    /// Root attachment.
    pub root: RootKind,
    /// Segments in topological order (parents first); index 0 is the root.
    pub segments: Vec<Segment>,
    /// Joint DOFs in qvel order (after the free root's 6 if any).
    pub dofs: Vec<Dof>,
    /// Ground contact points.
    pub contact_points: Vec<ContactPoint>,
    /// Contact law constants.
    pub contact: ContactParams,
}

/// A model that could not be loaded: names the file (origin), the field and the reason.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ModelError {
    /// The file could not be read.
    #[error("{origin}: cannot read file: {reason}")]
    Io {
        /// File name.
        origin: String,
        /// OS error text.
        reason: String,
    },
    /// TOML syntax error, missing field, unknown field or wrong type.
    #[error("{origin}: {reason}")]
    Parse {
        /// File name.
        origin: String,
        /// Parser message (includes the field and the line).
        reason: String,
    },
    /// A physically impossible or inconsistent value.
    #[error("{origin}: {field}: {reason}")]
    Invalid {
        /// File name.
        origin: String,
        /// Dotted field path, e.g. `segments.thigh_r.mass`.
        field: String,
        /// What is wrong, with the offending value.
        reason: String,
    },
}

// ---------------------------------------------------------------------------------------------
// File format (raw, before validation)

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawFile {
    model: RawHeader,
    contact: ContactParams,
    segments: Vec<RawSegment>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawHeader {
    name: String,
    #[serde(default)]
    description: String,
    gravity: f64,
    root: String,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawSegment {
    name: String,
    #[serde(default)]
    parent: Option<String>,
    #[serde(default)]
    joint: Option<String>,
    #[serde(default)]
    foot: Option<String>,
    #[serde(default, deserialize_with = "crate::exact::option_array")]
    pos: Option<[f64; 3]>,
    mass: f64,
    #[serde(deserialize_with = "crate::exact::array")]
    inertia: [f64; 3],
    #[serde(deserialize_with = "crate::exact::array")]
    com: [f64; 3],
    length: f64,
    #[serde(default, deserialize_with = "crate::exact::vec_array")]
    contacts: Vec<[f64; 3]>,
    #[serde(default)]
    dofs: Vec<RawDof>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawDof {
    name: String,
    #[serde(default)]
    kind: Option<String>,
    #[serde(deserialize_with = "crate::exact::array")]
    axis: [f64; 3],
    #[serde(deserialize_with = "crate::exact::array")]
    range: [f64; 2],
    #[serde(default)]
    passive: Option<PassiveParams>,
}

fn v3(a: [f64; 3]) -> Vector3<f64> {
    Vector3::new(a[0], a[1], a[2])
}

/// A built-in body: the one choice every front end (run configuration, command line) offers.
/// Serialised (and, with the `clap` feature, parsed on the command line) as `3d` or `planar`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
#[serde(rename_all = "snake_case")]
pub enum BodyKind {
    /// The paper's 3D 12-segment body (29 DOF).
    #[default]
    #[serde(rename = "3d")]
    #[cfg_attr(feature = "clap", value(name = "3d"))]
    ThreeD,
    /// The same body in the sagittal plane (lateral DOFs locked; cheaper, for quick
    /// experiments).
    Planar,
}

impl BodyKind {
    /// The name in files and reports: `3d` or `planar`.
    pub fn name(self) -> &'static str {
        match self {
            BodyKind::ThreeD => "3d",
            BodyKind::Planar => "planar",
        }
    }

    /// The body: [`BodyModel::default_3d`] or [`BodyModel::planar`].
    pub fn model(self) -> BodyModel {
        match self {
            BodyKind::ThreeD => BodyModel::default_3d(),
            BodyKind::Planar => BodyModel::planar(),
        }
    }
}

impl std::fmt::Display for BodyKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

impl BodyModel {
    /// The paper's body (embedded `models/body3d.toml`), free-floating, 29 DOF.
    pub fn default_3d() -> BodyModel {
        // The embedded file is validated by a unit test; failing here is a build defect.
        Self::from_toml_str(DEFAULT_BODY_TOML, "models/body3d.toml")
            .expect("embedded models/body3d.toml is valid")
    }

    /// The sagittal-plane variant of the default body (14 DOF), see [`BodyModel::to_planar`].
    pub fn planar() -> BodyModel {
        Self::default_3d().to_planar()
    }

    /// Reads and validates a model file; errors name the file, the field and the reason.
    pub fn from_toml_file(path: impl AsRef<Path>) -> Result<BodyModel, ModelError> {
        let path = path.as_ref();
        let origin = path.display().to_string();
        let src = std::fs::read_to_string(path).map_err(|e| ModelError::Io {
            origin: origin.clone(),
            reason: e.to_string(),
        })?;
        Self::from_toml_str(&src, &origin)
    }

    /// Parses and validates a model from TOML text; `origin_name` (a file name) prefixes errors.
    pub fn from_toml_str(src: &str, origin_name: &str) -> Result<BodyModel, ModelError> {
        let origin = origin_name.to_string();
        let raw: RawFile = toml::from_str(src).map_err(|e| ModelError::Parse {
            origin: origin.clone(),
            // toml echoes the offending line (and may name a long key): cut long lines.
            reason: e
                .to_string()
                .trim_end()
                .lines()
                .map(|l| cut(l, 200))
                .collect::<Vec<_>>()
                .join(" | "),
        })?;
        build(raw, &origin)
    }

    /// Sagittal-plane copy: the free root becomes slide x, slide z, hinge y on the root segment;
    /// every DOF whose axis is not along ±y is removed (locked at zero). Fixed or planar models
    /// are returned unchanged apart from the lateral DOFs.
    pub fn to_planar(&self) -> BodyModel {
        let mut segs: Vec<(Segment, Vec<Dof>)> = self
            .segments
            .iter()
            .map(|s| {
                let dofs = self.dofs[s.dofs.clone()]
                    .iter()
                    .filter(|d| d.is_sagittal())
                    // One hinge left of a three-hinge joint: no gimbal to guard.
                    .map(|d| Dof {
                        guard: None,
                        ..d.clone()
                    })
                    .collect();
                (s.clone(), dofs)
            })
            .collect();
        let mut root = self.root;
        if self.root == RootKind::Free {
            root = RootKind::Planar;
            let inf = [f64::NEG_INFINITY, f64::INFINITY];
            let mk = |name: &str, kind, axis| Dof {
                name: name.to_string(),
                joint: "root".to_string(),
                kind,
                axis,
                range: inf,
                passive: PassiveParams::NONE,
                guard: None,
                segment: 0,
                parent: None,
            };
            segs[0].1 = vec![
                mk("root_x", DofKind::Slide, Vector3::x()),
                mk("root_z", DofKind::Slide, Vector3::z()),
                mk("root_pitch", DofKind::Hinge, Vector3::y()),
            ];
        }
        let mut m = self.clone();
        m.name = format!("{}_planar", self.name);
        m.root = root;
        m.dofs.clear();
        m.segments.clear();
        for (mut s, dofs) in segs {
            let start = m.dofs.len();
            m.dofs.extend(dofs);
            s.dofs = start..m.dofs.len();
            m.segments.push(s);
        }
        link_dofs(&mut m);
        m
    }

    /// Number of joint DOFs excluding a free root (the hinge/slide coordinates).
    pub fn n_joint_dofs(&self) -> usize {
        self.dofs.len()
    }

    /// Length of qpos: 7 + joint DOFs for a free root, joint DOFs otherwise.
    pub fn nq(&self) -> usize {
        self.qpos_offset() + self.dofs.len()
    }

    /// Length of qvel, qacc and generalized forces: 6 + joint DOFs for a free root.
    pub fn nv(&self) -> usize {
        self.qvel_offset() + self.dofs.len()
    }

    /// Index in qpos of joint DOF 0 (7 for a free root, else 0).
    pub fn qpos_offset(&self) -> usize {
        if self.root == RootKind::Free {
            7
        } else {
            0
        }
    }

    /// Index in qvel of joint DOF 0 (6 for a free root, else 0).
    pub fn qvel_offset(&self) -> usize {
        if self.root == RootKind::Free {
            6
        } else {
            0
        }
    }

    /// Total mass, kg.
    pub fn total_mass(&self) -> f64 {
        self.segments.iter().map(|s| s.mass).sum()
    }

    /// Index of the segment called `name`.
    pub fn segment_index(&self, name: &str) -> Option<usize> {
        self.segments.iter().position(|s| s.name == name)
    }

    /// Index in [`BodyModel::dofs`] of the DOF called `name`.
    pub fn dof_index(&self, name: &str) -> Option<usize> {
        self.dofs.iter().position(|d| d.name == name)
    }

    /// The root's slide along world axis `axis` (0 = x, 1 = y, 2 = z) of a planar root: the
    /// index of the first root slide DOF whose axis points mostly along it (component above
    /// 0.5; for the planar root also its qpos and qvel index) and the sign of that component.
    /// `None` if the root has no such slide (a free or fixed root).
    pub fn root_slide(&self, axis: usize) -> Option<(usize, f64)> {
        let range = self.segments.first()?.dofs.clone();
        let start = range.start;
        self.dofs[range]
            .iter()
            .position(|d| d.kind == DofKind::Slide && d.axis[axis].abs() > 0.5)
            .map(|k| (start + k, self.dofs[start + k].axis[axis].signum()))
    }

    /// Height (m) of the root frame origin above the lowest contact point in the reference
    /// posture (all joint angles zero): the root height at which the feet just touch the ground.
    pub fn standing_root_height(&self) -> f64 {
        let mut origin = vec![Vector3::zeros(); self.segments.len()];
        for (i, s) in self.segments.iter().enumerate() {
            if let Some(p) = s.parent {
                origin[i] = origin[p] + s.pos;
            }
        }
        let low = self
            .contact_points
            .iter()
            .map(|c| (origin[c.segment] + c.pos).z)
            .fold(f64::INFINITY, f64::min);
        if low.is_finite() {
            -low
        } else {
            0.0
        }
    }
}

/// Fills `Dof::segment` and `Dof::parent` from the segment tree.
fn link_dofs(m: &mut BodyModel) {
    // Last DOF of each segment or, if it has none, of its nearest ancestor with DOFs.
    let mut last: Vec<Option<usize>> = vec![None; m.segments.len()];
    for (i, s) in m.segments.iter().enumerate() {
        let mut prev = s.parent.and_then(|p| last[p]);
        for j in s.dofs.clone() {
            m.dofs[j].segment = i;
            m.dofs[j].parent = prev;
            prev = Some(j);
        }
        last[i] = prev;
    }
}

fn build(raw: RawFile, origin: &str) -> Result<BodyModel, ModelError> {
    let e = Invalid { origin };
    let h = &raw.model;
    let root = match h.root.as_str() {
        "free" => RootKind::Free,
        "planar" => RootKind::Planar,
        "fixed" => RootKind::Fixed,
        other => {
            return Err(e.at(
                "model.root".into(),
                format!("must be one of free, planar, fixed, got {other:?}"),
            ))
        }
    };
    if !(h.gravity.is_finite() && h.gravity >= 0.0) {
        return Err(e.at(
            "model.gravity".into(),
            format!("must be finite and >= 0, got {}", h.gravity),
        ));
    }
    check_contact(&raw.contact, &e)?;
    if raw.segments.is_empty() {
        return Err(e.at("segments".into(), "at least one segment is required".into()));
    }

    let mut segments: Vec<Segment> = Vec::new();
    let mut dofs: Vec<Dof> = Vec::new();
    let mut contact_points = Vec::new();
    let mut path: Vec<usize> = Vec::new();
    for (i, rs) in raw.segments.iter().enumerate() {
        let parent = segment_parent(&raw.segments, &segments, i, &e)?;
        if let Some(p) = parent {
            // Depth-first order: the parent must be on the path from the root to the previous
            // segment.
            while path.last().is_some_and(|&top| top != p) {
                path.pop();
            }
            if path.is_empty() {
                return Err(e.at(
                    e.segment(rs, "parent"),
                    format!(
                        "segments must be listed depth-first: {:?}'s subtree must follow it contiguously",
                        segments[p].name
                    ),
                ));
            }
        }
        path.push(i);
        check_segment_body(rs, i, &e)?;
        let foot = match rs.foot.as_deref() {
            None => None,
            Some("right") => Some(Side::Right),
            Some("left") => Some(Side::Left),
            Some(other) => {
                return Err(e.at(
                    e.segment(rs, "foot"),
                    format!("must be \"right\" or \"left\", got {other:?}"),
                ))
            }
        };
        if i == 0 {
            if root != RootKind::Planar && !rs.dofs.is_empty() {
                return Err(e.at(
                    e.segment(rs, "dofs"),
                    format!("the root of a {} model has no joint DOFs", h.root),
                ));
            }
        } else if rs.dofs.is_empty() {
            return Err(e.at(
                e.segment(rs, "dofs"),
                "a non-root segment needs at least one DOF (no welds)".into(),
            ));
        }
        let joint = rs.joint.clone().unwrap_or_else(|| rs.name.clone());
        let start = dofs.len();
        for (k, rd) in rs.dofs.iter().enumerate() {
            if dofs.iter().any(|d| d.name == rd.name) {
                return Err(e.at(
                    e.dof(rs, k, "name"),
                    format!("duplicate DOF name {:?}", rd.name),
                ));
            }
            dofs.push(build_dof(rs, k, rd, i, &joint, &e)?);
        }
        if let Some(mid) = gimbal_middle(&dofs[start..]) {
            dofs[start + mid].guard = Some(GIMBAL_GUARD_ANGLE);
        }
        for (k, cp) in rs.contacts.iter().enumerate() {
            if !cp.iter().all(|x| x.is_finite()) {
                return Err(e.at(
                    format!("segments.{}.contacts[{k}]", rs.name),
                    format!("must be finite, got {cp:?}"),
                ));
            }
            contact_points.push(ContactPoint {
                segment: i,
                pos: v3(*cp),
                side: foot,
            });
        }
        segments.push(Segment {
            name: rs.name.clone(),
            parent,
            mass: rs.mass,
            inertia: v3(rs.inertia),
            com: v3(rs.com),
            pos: v3(rs.pos.unwrap_or([0.0; 3])),
            length: rs.length,
            dofs: start..dofs.len(),
            foot,
        });
    }
    check_one_foot_per_side(&segments, &e)?;
    let mut m = BodyModel {
        name: h.name.clone(),
        description: h.description.clone(),
        gravity: h.gravity,
        root,
        segments,
        dofs,
        contact_points,
        contact: raw.contact,
    };
    link_dofs(&mut m);
    Ok(m)
}

/// Builds the [`ModelError::Invalid`] errors of one model file: field paths and reasons name
/// segments and values as written, cut when long.
struct Invalid<'a> {
    origin: &'a str,
}

impl Invalid<'_> {
    fn at(&self, field: String, reason: String) -> ModelError {
        ModelError::Invalid {
            origin: self.origin.to_string(),
            field: cut(&field, 200),
            reason: cut(&reason, 300),
        }
    }

    /// `segments.NAME.FIELD`.
    fn segment(&self, rs: &RawSegment, field: &str) -> String {
        format!("segments.{}.{}", rs.name, field)
    }

    /// `segments.NAME.dofs[K].FIELD`.
    fn dof(&self, rs: &RawSegment, k: usize, field: &str) -> String {
        format!("segments.{}.dofs[{}].{}", rs.name, k, field)
    }
}

/// The contact constants are finite and in range.
fn check_contact(c: &ContactParams, e: &Invalid<'_>) -> Result<(), ModelError> {
    let checks: [(&str, f64, bool); 6] = [
        ("stiffness", c.stiffness, c.stiffness > 0.0),
        ("exponent", c.exponent, c.exponent >= 1.0),
        ("damping", c.damping, c.damping >= 0.0),
        ("friction", c.friction, c.friction >= 0.0),
        (
            "tangential_stiffness",
            c.tangential_stiffness,
            c.tangential_stiffness > 0.0,
        ),
        (
            "tangential_damping",
            c.tangential_damping,
            c.tangential_damping >= 0.0,
        ),
    ];
    for (name, value, ok) in checks {
        if !(ok && value.is_finite()) {
            let rule = match name {
                "stiffness" | "tangential_stiffness" => "must be positive",
                "exponent" => "must be >= 1",
                _ => "must be >= 0",
            };
            return Err(e.at(format!("contact.{name}"), format!("{rule}, got {value}")));
        }
    }
    Ok(())
}

/// Segment `i`'s parent index among the segments built so far (`None` for the root), with its
/// name checked: non-empty, not a duplicate, the parent listed before it.
fn segment_parent(
    raw: &[RawSegment],
    built: &[Segment],
    i: usize,
    e: &Invalid<'_>,
) -> Result<Option<usize>, ModelError> {
    let rs = &raw[i];
    if rs.name.is_empty() {
        return Err(e.at(format!("segments[{i}].name"), "must not be empty".into()));
    }
    if built.iter().any(|s| s.name == rs.name) {
        return Err(e.at(
            e.segment(rs, "name"),
            format!("duplicate segment name {:?}", rs.name),
        ));
    }
    match (&rs.parent, i) {
        (None, 0) => Ok(None),
        (Some(_), 0) => Err(e.at(
            e.segment(rs, "parent"),
            "the first segment is the root and has no parent".into(),
        )),
        (None, _) => Err(e.at(
            e.segment(rs, "parent"),
            "missing: only the first segment (the root) has no parent".into(),
        )),
        (Some(p), _) => match built.iter().position(|s| &s.name == p) {
            Some(k) => Ok(Some(k)),
            None => {
                let later = raw.iter().any(|s| &s.name == p);
                let why = if later {
                    format!("parent {p:?} must be listed before its child")
                } else {
                    format!("unknown parent segment {p:?}")
                };
                Err(e.at(e.segment(rs, "parent"), why))
            }
        },
    }
}

/// A segment's mass, inertia (positive definite, triangle inequality), centre of mass, frame
/// position and length.
fn check_segment_body(rs: &RawSegment, i: usize, e: &Invalid<'_>) -> Result<(), ModelError> {
    let f = |name: &str| e.segment(rs, name);
    if !(rs.mass.is_finite() && rs.mass > 0.0) {
        return Err(e.at(f("mass"), format!("must be positive, got {}", rs.mass)));
    }
    let [a, b, cc] = rs.inertia;
    if !rs.inertia.iter().all(|x| x.is_finite() && *x > 0.0) {
        return Err(e.at(
            f("inertia"),
            format!(
                "principal moments must be positive (positive definite), got {:?}",
                rs.inertia
            ),
        ));
    }
    let tol = 1e-12 * (a + b + cc);
    if a + b < cc - tol || b + cc < a - tol || a + cc < b - tol {
        return Err(e.at(
            f("inertia"),
            format!(
                "principal moments {:?} violate the triangle inequality (each must be <= the sum of the other two)",
                rs.inertia
            ),
        ));
    }
    for (name, v) in [("com", rs.com), ("pos", rs.pos.unwrap_or([0.0; 3]))] {
        if !v.iter().all(|x| x.is_finite()) {
            return Err(e.at(f(name), format!("must be finite, got {v:?}")));
        }
    }
    if i == 0 && rs.pos.is_some_and(|p| p != [0.0; 3]) {
        return Err(e.at(
            f("pos"),
            "the root segment's frame is the root joint frame; omit pos".into(),
        ));
    }
    if !(rs.length.is_finite() && rs.length >= 0.0) {
        return Err(e.at(f("length"), format!("must be >= 0, got {}", rs.length)));
    }
    Ok(())
}

/// DOF `k` of segment `i` (`rs`), checked: kind, unit axis, range, passive constants.
fn build_dof(
    rs: &RawSegment,
    k: usize,
    rd: &RawDof,
    i: usize,
    joint: &str,
    e: &Invalid<'_>,
) -> Result<Dof, ModelError> {
    let kind = match rd.kind.as_deref() {
        None | Some("hinge") => DofKind::Hinge,
        Some("slide") => DofKind::Slide,
        Some(other) => {
            return Err(e.at(
                e.dof(rs, k, "kind"),
                format!("must be hinge or slide, got {other:?}"),
            ))
        }
    };
    let axis = v3(rd.axis);
    let n = axis.norm();
    if !(n.is_finite() && (n - 1.0).abs() < 1e-6) {
        return Err(e.at(
            e.dof(rs, k, "axis"),
            format!("must be a unit vector, got {:?} (norm {n})", rd.axis),
        ));
    }
    if rd.range[0].is_nan() || rd.range[1].is_nan() || rd.range[0] >= rd.range[1] {
        return Err(e.at(
            e.dof(rs, k, "range"),
            format!("must be [lo, hi] with lo < hi, got {:?}", rd.range),
        ));
    }
    let p = rd.passive.unwrap_or(PassiveParams::NONE);
    if ![p.k1, p.k2, p.k3, p.k4, p.theta1, p.theta2, p.damping]
        .iter()
        .all(|x| x.is_finite())
    {
        return Err(e.at(
            e.dof(rs, k, "passive"),
            "all constants must be finite".into(),
        ));
    }
    if p.damping < 0.0 {
        return Err(e.at(
            e.dof(rs, k, "passive.damping"),
            format!("must be >= 0, got {}", p.damping),
        ));
    }
    Ok(Dof {
        name: rd.name.clone(),
        joint: joint.to_string(),
        kind,
        axis: axis / n,
        range: rd.range,
        passive: p,
        guard: None,
        segment: i,
        parent: None,
    })
}

/// One segment per foot side: per-side contact outputs (and the walker's sensors) index the
/// feet by side.
fn check_one_foot_per_side(segments: &[Segment], e: &Invalid<'_>) -> Result<(), ModelError> {
    for side in [Side::Right, Side::Left] {
        let feet: Vec<&str> = segments
            .iter()
            .filter(|s| s.foot == Some(side))
            .map(|s| s.name.as_str())
            .collect();
        if feet.len() > 1 {
            return Err(e.at(
                format!("segments.{}.foot", feet[1]),
                format!(
                    "a second {} foot (`{}` is one already); a body has at most one foot per side",
                    if side == Side::Right { "right" } else { "left" },
                    feet[0]
                ),
            ));
        }
    }
    Ok(())
}

/// `text` cut to at most `max` characters for an error message (`...` marks the cut), so that
/// a long input line or name does not make an equally long message.
pub fn cut(text: &str, max: usize) -> String {
    match text.char_indices().nth(max) {
        Some((i, _)) => format!("{}...", &text[..i]),
        None => text.to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn embedded_default_body_is_valid_and_depth_first() {
        let m = BodyModel::from_toml_str(DEFAULT_BODY_TOML, "models/body3d.toml").unwrap();
        // Every DOF's parent precedes it and belongs to the same or an ancestor segment.
        for (j, d) in m.dofs.iter().enumerate() {
            if let Some(p) = d.parent {
                assert!(p < j);
                let mut s = Some(d.segment);
                while s.is_some_and(|s| s != m.dofs[p].segment) {
                    s = m.segments[s.unwrap()].parent;
                }
                assert!(s.is_some(), "{}", d.name);
            }
        }
    }

    #[test]
    fn planar_root_dofs_have_no_parent_and_children_attach_to_pitch() {
        let p = BodyModel::planar();
        let pitch = p.dof_index("root_pitch").unwrap();
        assert_eq!(p.dofs[0].parent, None);
        assert_eq!(
            p.dofs[p.dof_index("hip_r_flex").unwrap()].parent,
            Some(pitch)
        );
        assert_eq!(
            p.dofs[p.dof_index("waist_flex").unwrap()].parent,
            Some(pitch)
        );
    }
}
