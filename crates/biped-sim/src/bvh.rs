//! BVH motion export (Biovision hierarchy, what Blender's importer reads): the skeleton from a
//! [`BodyModel`] ([`BvhSkeleton::hierarchy`]) and one MOTION line per posture
//! ([`BvhSkeleton::write_frame`], from a qpos in MuJoCo's order, [`crate::mjcf`]).
//!
//! ## Conventions of the file
//! - **Y-up, centimetres.** BVH files are conventionally Y-up; this crate's world is Z-up with
//!   x forward and y left. The file uses the proper rotation `C` that maps world x (forward) to
//!   BVH +Z, world y (left) to BVH +X and world z (up) to BVH +Y, so a point `(x, y, z)` m is
//!   written `(100 y, 100 z, 100 x)` cm. Blender's importer with its defaults (up Y, forward
//!   -Z) stands the walker upright on its floor; scale 0.01 gives metres.
//! - **One BVH joint per segment** (joint name = segment name), in the model's depth-first
//!   segment order, so `ROOT` + `JOINT` count = number of segments. The OFFSET of a joint is
//!   its segment's `pos` (the joint centre in the parent frame; every segment frame is parallel
//!   to the world in the reference posture, as BVH's rest pose is). A leaf segment ends in an
//!   `End Site` (the bone's tail for Blender): the middle of its farthest contact points (a
//!   foot's toes), else `length` along the direction of its centre of mass (a forearm's hand).
//! - **The root** has 6 channels, `Xposition Yposition Zposition Yrotation Xrotation
//!   Zrotation`: the root segment's world pose (position; rotation as `Ry(yaw) Rx(pitch)
//!   Rz(roll)` in the BVH frame, i.e. the world's `Rz Ry Rx`, [`crate::spatial::euler_zyx`]'s
//!   order), whatever the root kind: the free joint's quaternion, the planar root's slides and
//!   hinge, or a fixed root.
//! - **Every other joint** has 3 rotation channels: first one per hinge DOF, in the DOF order
//!   of the joint (the local rotation is `R(a1, q1) R(a2, q2) ...`, BVH's `R_ch1 R_ch2 ...`),
//!   each named for the BVH axis its DOF's axis maps to, a DOF about a negative axis
//!   (`hip_r_flex` is about -y) written negated; then the axes the joint does not turn about,
//!   always 0 (the knee is `Xrotation Yrotation Zrotation` = flexion, 0, 0). Blender's importer
//!   needs each joint's rotation as three distinct axes: it fails on a joint with one or two
//!   rotation channels. Angles in degrees.
//! - Numbers are written in the shortest form that reads back to the same `f64`, without
//!   exponents, so the file holds the motion to the last bit of the degree and centimetre
//!   values.
//!
//! Not representable (a [`BvhError`]): a hinge of a non-root segment whose axis is not a
//! coordinate axis, two hinges of one joint about the same axis, a slide outside the root, a
//! segment name BVH cannot hold (empty, with white space or braces).

use crate::model::{BodyModel, DofKind, RootKind};
use crate::spatial::axis_rotation;
use nalgebra::{Matrix3, Quaternion, UnitQuaternion, Vector3};
use std::fmt::Write as _;

/// Centimetres per metre: the BVH file's length unit is the centimetre.
pub const CM_PER_M: f64 = 100.0;

/// A body the BVH format cannot describe.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum BvhError {
    /// A hinge whose axis is not along a coordinate axis of its segment frame.
    #[error(
        "DOF {dof}: axis {axis:?} is not a coordinate axis (BVH rotates about X, Y or Z only)"
    )]
    Axis {
        /// The DOF's name.
        dof: String,
        /// Its axis in the segment frame.
        axis: [f64; 3],
    },
    /// Two hinges of one joint about the same axis (a BVH joint turns once about each axis).
    #[error(
        "DOF {dof}: a second hinge of its joint about the same axis (BVH has one channel per axis)"
    )]
    RepeatedAxis {
        /// The DOF's name.
        dof: String,
    },
    /// A slide DOF outside the root segment.
    #[error("DOF {dof}: a slide outside the root segment (BVH joints only rotate)")]
    Slide {
        /// The DOF's name.
        dof: String,
    },
    /// A segment name that cannot stand as a BVH token.
    #[error("segment {name:?}: a BVH joint name must be non-empty, without white space or braces")]
    Name {
        /// The segment's name.
        name: String,
    },
}

/// One rotation channel of a non-root joint.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Channel {
    /// Index of the DOF in [`BodyModel::dofs`]; `None` for an axis the joint does not turn
    /// about (always 0).
    dof: Option<usize>,
    /// BVH axis: 0 = X, 1 = Y, 2 = Z.
    axis: usize,
    /// +1 or -1: the DOF's angle times this is the channel's angle.
    sign: f64,
}

/// The BVH skeleton of a body: which channel each DOF becomes. Build once per body with
/// [`BvhSkeleton::new`], then write the hierarchy and one line per frame.
#[derive(Debug, Clone, PartialEq)]
pub struct BvhSkeleton {
    /// Segment indices in the file's (depth-first) order.
    order: Vec<usize>,
    /// The 3 rotation channels of every segment (empty for the root, whose 6 channels are its
    /// pose).
    channels: Vec<Vec<Channel>>,
}

/// World vector (x forward, y left, z up) in BVH axes (X left, Y up, Z forward).
#[inline]
fn to_bvh(v: &Vector3<f64>) -> [f64; 3] {
    [v.y, v.z, v.x]
}

/// The BVH axis (0 = X, 1 = Y, 2 = Z) of world axis `k` (0 = x, 1 = y, 2 = z).
const BVH_AXIS_OF_WORLD: [usize; 3] = [2, 0, 1];
const AXIS_NAME: [&str; 3] = ["X", "Y", "Z"];

impl BvhSkeleton {
    /// The skeleton of `model`, or why it has none.
    pub fn new(model: &BodyModel) -> Result<BvhSkeleton, BvhError> {
        for s in &model.segments {
            if s.name.is_empty()
                || s.name
                    .chars()
                    .any(|c| c.is_whitespace() || c == '{' || c == '}')
            {
                return Err(BvhError::Name {
                    name: s.name.clone(),
                });
            }
        }
        let mut channels = vec![Vec::new(); model.segments.len()];
        for (b, seg) in model.segments.iter().enumerate().skip(1) {
            for j in seg.dofs.clone() {
                let d = &model.dofs[j];
                if d.kind == DofKind::Slide {
                    return Err(BvhError::Slide {
                        dof: d.name.clone(),
                    });
                }
                let k = (0..3)
                    .find(|&k| {
                        (d.axis[k].abs() - 1.0).abs() < 1e-12
                            && (0..3).all(|i| i == k || d.axis[i].abs() < 1e-12)
                    })
                    .ok_or_else(|| BvhError::Axis {
                        dof: d.name.clone(),
                        axis: [d.axis.x, d.axis.y, d.axis.z],
                    })?;
                let axis = BVH_AXIS_OF_WORLD[k];
                if channels[b].iter().any(|c: &Channel| c.axis == axis) {
                    return Err(BvhError::RepeatedAxis {
                        dof: d.name.clone(),
                    });
                }
                channels[b].push(Channel {
                    dof: Some(j),
                    axis,
                    sign: d.axis[k].signum(),
                });
            }
            for axis in 0..3 {
                if !channels[b].iter().any(|c| c.axis == axis) {
                    channels[b].push(Channel {
                        dof: None,
                        axis,
                        sign: 1.0,
                    });
                }
            }
        }
        let mut order = Vec::with_capacity(model.segments.len());
        let mut stack = vec![0];
        while let Some(b) = stack.pop() {
            order.push(b);
            let children: Vec<usize> = (0..model.segments.len())
                .filter(|&c| model.segments[c].parent == Some(b))
                .collect();
            stack.extend(children.into_iter().rev());
        }
        Ok(BvhSkeleton { order, channels })
    }

    /// Number of values on a MOTION line: 6 for the root, 3 for every other joint.
    pub fn num_channels(&self) -> usize {
        6 + self.channels.iter().map(Vec::len).sum::<usize>()
    }

    /// The `HIERARCHY` section (ending with a newline, before `MOTION`).
    pub fn hierarchy(&self, model: &BodyModel) -> String {
        let mut s = String::from("HIERARCHY\n");
        self.write_joint(model, 0, 0, &mut s);
        s
    }

    fn write_joint(&self, model: &BodyModel, b: usize, depth: usize, s: &mut String) {
        let seg = &model.segments[b];
        let ind = "  ".repeat(depth);
        let (kind, offset) = if b == 0 {
            ("ROOT", [0.0; 3])
        } else {
            ("JOINT", to_bvh(&(seg.pos * CM_PER_M)))
        };
        let _ = writeln!(s, "{ind}{kind} {}", seg.name);
        let _ = writeln!(s, "{ind}{{");
        let _ = writeln!(s, "{ind}  OFFSET {}", join(&offset));
        if b == 0 {
            let _ = writeln!(
                s,
                "{ind}  CHANNELS 6 Xposition Yposition Zposition Yrotation Xrotation Zrotation"
            );
        } else {
            let names: Vec<String> = self.channels[b]
                .iter()
                .map(|c| format!("{}rotation", AXIS_NAME[c.axis]))
                .collect();
            let _ = writeln!(s, "{ind}  CHANNELS {} {}", names.len(), names.join(" "));
        }
        let children: Vec<usize> = self
            .order
            .iter()
            .copied()
            .filter(|&c| model.segments[c].parent == Some(b))
            .collect();
        if children.is_empty() {
            let _ = writeln!(s, "{ind}  End Site");
            let _ = writeln!(s, "{ind}  {{");
            let _ = writeln!(
                s,
                "{ind}    OFFSET {}",
                join(&to_bvh(&(end_site(model, b) * CM_PER_M)))
            );
            let _ = writeln!(s, "{ind}  }}");
        }
        for c in children {
            self.write_joint(model, c, depth + 1, s);
        }
        let _ = writeln!(s, "{ind}}}");
    }

    /// Appends the MOTION line of the posture `qpos` (MuJoCo's order, length `model.nq()`) to
    /// `out`, with its newline.
    pub fn write_frame(&self, model: &BodyModel, qpos: &[f64], out: &mut String) {
        let (p, r) = root_pose(model, qpos);
        let [x, y, z] = to_bvh(&(p * CM_PER_M));
        let [yaw, pitch, roll] = yxz_angles(&r);
        let mut first = true;
        let mut put = |v: f64, out: &mut String| {
            if !first {
                out.push(' ');
            }
            first = false;
            let _ = write!(out, "{}", v);
        };
        for v in [
            x,
            y,
            z,
            yaw.to_degrees(),
            pitch.to_degrees(),
            roll.to_degrees(),
        ] {
            put(v, out);
        }
        let qo = model.qpos_offset();
        for &b in &self.order[1..] {
            for c in &self.channels[b] {
                let q = c.dof.map_or(0.0, |j| c.sign * qpos[qo + j]);
                put(q.to_degrees(), out);
            }
        }
        out.push('\n');
    }
}

/// Where a leaf segment's bone ends, m in its frame: the mean of its contact points farthest
/// from the joint (a foot's toe line on the ground), else `length` along the direction of its
/// centre of mass (a forearm's hand).
fn end_site(model: &BodyModel, b: usize) -> Vector3<f64> {
    let seg = &model.segments[b];
    let points: Vec<Vector3<f64>> = model
        .contact_points
        .iter()
        .filter(|c| c.segment == b)
        .map(|c| c.pos)
        .collect();
    let far = points.iter().map(|p| p.norm()).fold(0.0, f64::max);
    let front: Vec<&Vector3<f64>> = points.iter().filter(|p| p.norm() > far - 1e-3).collect();
    if !front.is_empty() {
        return front.iter().copied().sum::<Vector3<f64>>() / front.len() as f64;
    }
    let dir = if seg.com.norm() > 0.0 {
        seg.com.normalize()
    } else {
        -Vector3::z()
    };
    dir * seg.length
}

fn join(v: &[f64; 3]) -> String {
    format!("{} {} {}", v[0], v[1], v[2])
}

/// World position (m) and rotation (world from segment) of the root segment's frame at
/// `qpos`: the root kind's attachment followed by the root segment's own DOFs, as
/// [`crate::kinematics::kinematics`] computes them.
pub fn root_pose(model: &BodyModel, qpos: &[f64]) -> (Vector3<f64>, Matrix3<f64>) {
    let (mut p, mut r) = match model.root {
        RootKind::Free => {
            let quat = UnitQuaternion::from_quaternion(Quaternion::new(
                qpos[3], qpos[4], qpos[5], qpos[6],
            ));
            (
                Vector3::new(qpos[0], qpos[1], qpos[2]),
                quat.to_rotation_matrix().into_inner(),
            )
        }
        RootKind::Planar | RootKind::Fixed => (Vector3::zeros(), Matrix3::identity()),
    };
    let qo = model.qpos_offset();
    if let Some(seg) = model.segments.first() {
        for j in seg.dofs.clone() {
            let d = &model.dofs[j];
            match d.kind {
                DofKind::Hinge => r *= axis_rotation(&d.axis, qpos[qo + j]),
                DofKind::Slide => p += r * d.axis * qpos[qo + j],
            }
        }
    }
    (p, r)
}

/// `[a, b, c]` with `C r C^T = Ry(a) Rx(b) Rz(c)` in BVH axes (`C` the world-to-BVH
/// rotation of the module doc): yaw, pitch and roll of the world rotation `r`, rad.
pub fn yxz_angles(r: &Matrix3<f64>) -> [f64; 3] {
    // C r C^T with C mapping world (x, y, z) to BVH (Z, X, Y): element (i, j) of the BVH
    // matrix is r's element at the world axes of BVH axes i and j.
    const WORLD_OF_BVH: [usize; 3] = [1, 2, 0];
    let m = |i: usize, j: usize| r[(WORLD_OF_BVH[i], WORLD_OF_BVH[j])];
    let b = (-m(1, 2)).atan2(m(1, 0).hypot(m(1, 1)));
    let a = m(0, 2).atan2(m(2, 2));
    let c = m(1, 0).atan2(m(1, 1));
    [a, b, c]
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Rotation3;

    fn rot(axis: usize, a: f64) -> Matrix3<f64> {
        let mut e = Vector3::zeros();
        e[axis] = 1.0;
        axis_rotation(&e, a)
    }

    /// The root angles rebuild the rotation: `Ry Rx Rz` in BVH axes is the world's `Rz Ry Rx`.
    #[test]
    fn root_angles_rebuild_the_rotation() {
        for (yaw, pitch, roll) in [(0.3, -0.2, 0.1), (-2.9, 1.2, 3.0), (1.0, -1.5, -0.7)] {
            let r = Rotation3::from_euler_angles(roll, pitch, yaw).into_inner();
            let [a, b, c] = yxz_angles(&r);
            // In world axes: BVH Y is world z, BVH X is world y, BVH Z is world x.
            let back = rot(2, a) * rot(1, b) * rot(0, c);
            assert!((back - r).norm() < 1e-14, "{back} vs {r}");
            assert!((a - yaw).abs() < 1e-12 && (b - pitch).abs() < 1e-12);
            assert!((c - roll).abs() < 1e-12);
        }
    }

    /// Every default-body segment is a joint, every non-root hinge a channel.
    #[test]
    fn default_bodies_have_a_skeleton() {
        for m in [BodyModel::default_3d(), BodyModel::planar()] {
            let sk = BvhSkeleton::new(&m).unwrap();
            let h = sk.hierarchy(&m);
            let joints = h
                .lines()
                .filter(|l| l.trim_start().starts_with("JOINT ") || l.starts_with("ROOT "))
                .count();
            assert_eq!(joints, m.segments.len());
            assert_eq!(sk.num_channels(), 6 + 3 * (m.segments.len() - 1));
            for l in h.lines().filter(|l| l.contains("CHANNELS 3")) {
                let mut axes: Vec<&str> = l.split_whitespace().skip(2).collect();
                axes.sort();
                assert_eq!(axes, ["Xrotation", "Yrotation", "Zrotation"], "{l}");
            }
            let mut qpos = vec![0.0; m.nq()];
            if m.root == RootKind::Free {
                qpos[3] = 1.0;
            }
            let mut line = String::new();
            sk.write_frame(&m, &qpos, &mut line);
            assert_eq!(line.split_whitespace().count(), sk.num_channels());
        }
    }

    #[test]
    fn a_repeated_axis_is_an_error() {
        let mut m = BodyModel::default_3d();
        let hip = m.dof_index("hip_r_flex").unwrap();
        m.dofs[hip + 1].axis = m.dofs[hip].axis;
        let e = BvhSkeleton::new(&m).unwrap_err();
        assert!(e.to_string().contains(&m.dofs[hip + 1].name), "{e}");
    }

    #[test]
    fn an_oblique_axis_is_an_error() {
        let mut m = BodyModel::default_3d();
        m.dofs[0].axis = Vector3::new(0.6, 0.8, 0.0);
        let e = BvhSkeleton::new(&m).unwrap_err();
        assert!(e.to_string().contains(&m.dofs[0].name), "{e}");
    }
}
