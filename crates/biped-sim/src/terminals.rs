//! The sensor vector: the GP terminals of the paper's Table 3, their names, units and order
//! ([`sensor_table`]), and the stage that fills it from the body and neuron states
//! ([`SensorLayout::fill`]).
//!
//! ## Order and names (input-vector order)
//!
//! | names | count | unit | meaning |
//! |---|---|---|---|
//! | `n0`..`n23` | 24 | 1 | neuron outputs `y_i` (flexor `2k`, extensor `2k + 1` of oscillator `k`) |
//! | `ax_r ay_r az_r ax_l ay_l az_l` | 6 | rad | absolute angles of the thigh of each side: roll (about x), pitch (about y), yaw (about z) with world-from-thigh `R = Rz(az) Ry(ay) Rx(ax)` |
//! | `dax_r`..`daz_l` | 6 | rad/s | their time derivatives (Euler-angle rates) |
//! | `r{i}x r{i}y r{i}z` for i in 1 2 7 8 9 11 12 13 14 15 16 17 | 36 | rad | relative angle of joint i about each axis |
//! | `dr{i}x dr{i}y dr{i}z` | 36 | rad/s | their time derivatives |
//! | `s_r s_l` | 2 | 1 | foot contact, 1 if any contact point of that foot is on the ground, else 0 |
//! | `gx gy gz` | 3 | m | centre-of-mass position, world (x forward, y left, z up; origin: the reference posture's pelvis projected on the ground) |
//! | `dgx dgy dgz` | 3 | m/s | centre-of-mass velocity, world |
//!
//! 116 sensors. The paper's Table 3 lists the same categories with the same counts (24, 6, 6,
//! 36, 36, 2, 3, 3: 116 in all) plus the ephemeral random constant, yet its text says "sums up to
//! 121"; the 5 missing terminals are not identifiable from the paper ([`PAPER_TERMINAL_COUNT`]).
//!
//! ## Joints (the paper's numbering, inferred from its hand-tuned formulas)
//! The paper's f2/f8 mirror each other with r7, r8 <-> r11, r12 (hip, knee), f6/f12 use r9/r13 as
//! the ankles, f14 pairs r14 with r16 (shoulders), f0 and f2 use r2 (the waist), f16 uses r1 with
//! the centre of gravity (the pelvis orientation). Unused numbers (3-6, 10) belonged to segments
//! of the paper's body that this one does not have, with one exception, `r5` (below).
//!
//! ## r5: the trunk (an extra sensor, not a GP terminal)
//! The paper's formulas read `r5`: the hand-tuned waist network `f0 = 134.5 (r5y - r2y) + 10.8
//! (dr5y - dr2y) - (n2 + n9 - n3 - n8)` and the evolved networks printed with Figs. 8 and 9
//! (`dr5y` in the evolved f0; `r5x` in the full run's f0 and f2), yet Table 3's 36 relative
//! angles (12 joints x 3 axes) leave no room for it. Read from the formulas: f0 is a
//! proportional-derivative law with equal gains on the angle and its rate, so `r5` is an angle
//! that changes during the walk (the rate term would be void for a constant such as a standing
//! posture angle), compared with the waist angle r2; in Taga's and Hase's controllers the waist
//! holds the trunk upright, and the numbers 3-6 between the waist (2) and the right hip (7) are
//! those of the upper body above the waist, which the paper's Table 1 lumps into one "upper
//! torso" with head and neck. `r5` is therefore taken as the upper torso's (the trunk's)
//! orientation in the world, measured as r1 is for the pelvis (ZYX Euler angles, `r5x` roll,
//! `r5y` pitch, `r5z` yaw, and their rates `dr5x`..). This is an inference, not a statement of
//! the paper; the sign convention of the paper's angles is unknown (their r5 may be ours
//! negated). The six values follow the terminal set in the vector ([`offset::TRUNK_ANGLE`],
//! [`extra_sensor_table`]): controller files can read them, the GP's terminal set
//! ([`sensor_table`], [`NUM_SENSORS`]) is unchanged, and the sensor stage computes them only for
//! a controller that reads them ([`crate::walk::Feedback::sensors_read`]).
//!
//! | i | joint | x | y | z |
//! |---|---|---|---|---|
//! | 1 | root: pelvis orientation in the world | roll | pitch | yaw |
//! | 2 | waist | waist_bend | waist_flex | waist_twist |
//! | 7 | hip_r | hip_r_add | hip_r_flex | hip_r_rot |
//! | 8 | knee_r | - | knee_r_flex | - |
//! | 9 | ankle_r | ankle_r_inv | ankle_r_dorsi | - |
//! | 11 | hip_l | hip_l_add | hip_l_flex | hip_l_rot |
//! | 12 | knee_l | - | knee_l_flex | - |
//! | 13 | ankle_l | ankle_l_inv | ankle_l_dorsi | - |
//! | 14 | shoulder_r | shoulder_r_add | shoulder_r_flex | shoulder_r_rot |
//! | 15 | elbow_r | - | elbow_r_flex | - |
//! | 16 | shoulder_l | shoulder_l_add | shoulder_l_flex | shoulder_l_rot |
//! | 17 | elbow_l | - | elbow_l_flex | - |
//!
//! Relative angles are the joint's hinge angles where it has them, each in its own positive
//! sense (the DOF table in [`crate::model`]: flexion, adduction, internal rotation,
//! dorsiflexion, inversion, forward bend, bend right, twist left), so the left and right sides
//! read the same in mirrored motion and a formula written for one leg works for the other with
//! the indices swapped (as the paper's f2 and f8). The three hinges of a ball joint are applied
//! in the order flexion, adduction, rotation, so they are the joint's Cardan decomposition.
//! An axis without a DOF (`-` above) is kept and reads 0, so the count matches the paper's 36
//! and every index means the same thing on every body. The root (r1) has no hinges on the 3D
//! body: its angles are the ZYX Euler angles of the pelvis in the world (as `ax`.. for the
//! thighs) and its rates their time derivatives. On the planar body the same definitions apply:
//! the lateral values stay 0 and r1y equals the root pitch hinge.
//!
//! The absolute angles `a` are those of the thigh: the thigh's pitch says which leg is ahead and
//! by how much (the paper's f4/f10 compare `a` of the two sides to decide which leg swings, and
//! Taga's hip feedback uses the thigh angle).

use crate::model::BodyModel;
use crate::oscillators::NUM_NEURONS;
use crate::state::SimState;
use nalgebra::{Matrix3, Vector3};

/// The count the paper's text gives for its terminal set.
pub const PAPER_TERMINAL_COUNT: usize = 121;

/// Number of sensors in the GP's terminal set (the paper's Table 3), the first ones of the vector.
pub const NUM_SENSORS: usize = 116;

/// Sensors after the terminal set, readable by controller files but not GP terminals (adding a
/// terminal would change every run): `r5x r5y r5z dr5x dr5y dr5z` (module doc, "r5").
pub const NUM_EXTRA_SENSORS: usize = 6;

/// Length of the sensor vector: the terminals, then the extra sensors.
pub const NUM_READABLE_SENSORS: usize = NUM_SENSORS + NUM_EXTRA_SENSORS;

/// The joints of the relative-angle sensors: paper index, joint name, DOF names about x, y, z
/// (empty: no DOF). Index 1 (the root) is computed from the pelvis orientation.
pub const JOINTS: [(usize, &str, [&str; 3]); 12] = [
    (1, "root", ["", "", ""]),
    (2, "waist", ["waist_bend", "waist_flex", "waist_twist"]),
    (7, "hip_r", ["hip_r_add", "hip_r_flex", "hip_r_rot"]),
    (8, "knee_r", ["", "knee_r_flex", ""]),
    (9, "ankle_r", ["ankle_r_inv", "ankle_r_dorsi", ""]),
    (11, "hip_l", ["hip_l_add", "hip_l_flex", "hip_l_rot"]),
    (12, "knee_l", ["", "knee_l_flex", ""]),
    (13, "ankle_l", ["ankle_l_inv", "ankle_l_dorsi", ""]),
    (
        14,
        "shoulder_r",
        ["shoulder_r_add", "shoulder_r_flex", "shoulder_r_rot"],
    ),
    (15, "elbow_r", ["", "elbow_r_flex", ""]),
    (
        16,
        "shoulder_l",
        ["shoulder_l_add", "shoulder_l_flex", "shoulder_l_rot"],
    ),
    (17, "elbow_l", ["", "elbow_l_flex", ""]),
];

/// Index of the first sensor of each group in the vector.
pub mod offset {
    /// `n0`.
    pub const NEURONS: usize = 0;
    /// `ax_r`.
    pub const ABS_ANGLE: usize = NEURONS + crate::oscillators::NUM_NEURONS;
    /// `dax_r`.
    pub const ABS_RATE: usize = 30;
    /// `r1x`.
    pub const REL_ANGLE: usize = 36;
    /// `dr1x`.
    pub const REL_RATE: usize = 72;
    /// `s_r`.
    pub const CONTACT: usize = 108;
    /// `gx`.
    pub const COM: usize = 110;
    /// `dgx`.
    pub const COM_VEL: usize = 113;
    /// `r5x` (an extra sensor, after the terminal set).
    pub const TRUNK_ANGLE: usize = 116;
    /// `dr5x`.
    pub const TRUNK_RATE: usize = 119;
}

/// A world or joint axis of a sensor name: `x` (roll, forward), `y` (pitch, left), `z` (yaw,
/// up).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Axis {
    /// `x`.
    X,
    /// `y`.
    Y,
    /// `z`.
    Z,
}

impl Axis {
    /// 0, 1, 2 for x, y, z.
    pub fn index(self) -> usize {
        self as usize
    }

    /// True for x and z: an angle about them (roll, yaw) changes sign under the left/right
    /// mirror (`walker::mirror`) and reads 0 on the planar body. (For a position or velocity
    /// the lateral axis is y instead.)
    pub fn is_lateral(self) -> bool {
        self != Axis::Y
    }

    fn parse(c: &str) -> Option<Axis> {
        match c {
            "x" => Some(Axis::X),
            "y" => Some(Axis::Y),
            "z" => Some(Axis::Z),
            _ => None,
        }
    }

    fn letter(self) -> char {
        ['x', 'y', 'z'][self.index()]
    }
}

/// What a sensor name denotes, parsed in one place ([`Sensor::parse`]; [`Sensor::name`] gives
/// it back) for the code that reasons about sensors by meaning: the left/right mirror and the
/// sensors that read 0 on a body. `side` is 0 for the right, 1 for the left.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Sensor {
    /// `n{i}`: neuron output `i`.
    Neuron(usize),
    /// `a{axis}_{r|l}`, with `rate` `da{axis}_{r|l}`: the thigh's absolute angle.
    Thigh {
        /// Its time derivative.
        rate: bool,
        /// The axis.
        axis: Axis,
        /// 0 right, 1 left.
        side: usize,
    },
    /// `s_r`, `s_l`: foot contact.
    Contact {
        /// 0 right, 1 left.
        side: usize,
    },
    /// `g{axis}`, with `rate` `dg{axis}`: the centre of mass.
    Com {
        /// Its velocity.
        rate: bool,
        /// The axis.
        axis: Axis,
    },
    /// `r{index}{axis}`, with `rate` `dr{index}{axis}`: relative angle of joint `index` (the
    /// paper's numbering, [`JOINTS`]; 5 is the trunk's world orientation).
    Joint {
        /// Its time derivative.
        rate: bool,
        /// The paper's joint number.
        index: usize,
        /// The axis.
        axis: Axis,
    },
}

impl Sensor {
    /// The sensor a name denotes, `None` if it follows none of the patterns of the module doc.
    pub fn parse(name: &str) -> Option<Sensor> {
        let sided = |stem: &str| match name.strip_prefix(stem)? {
            "_r" => Some(0),
            "_l" => Some(1),
            _ => None,
        };
        if let Some(side) = sided("s") {
            return Some(Sensor::Contact { side });
        }
        if let Some(i) = name.strip_prefix('n') {
            return digits(i).map(Sensor::Neuron);
        }
        let (rate, rest) = match name.strip_prefix('d') {
            Some(r) => (true, r),
            None => (false, name),
        };
        if let Some(t) = rest.strip_prefix('a') {
            let (axis, side) = t.split_at_checked(1)?;
            let side = match side {
                "_r" => 0,
                "_l" => 1,
                _ => return None,
            };
            return Some(Sensor::Thigh {
                rate,
                axis: Axis::parse(axis)?,
                side,
            });
        }
        if let Some(a) = rest.strip_prefix('g') {
            return Some(Sensor::Com {
                rate,
                axis: Axis::parse(a)?,
            });
        }
        let r = rest.strip_prefix('r')?;
        let (index, axis) = r.split_at_checked(r.len().checked_sub(1)?)?;
        Some(Sensor::Joint {
            rate,
            index: digits(index)?,
            axis: Axis::parse(axis)?,
        })
    }

    /// The sensor's name (the inverse of [`Sensor::parse`] on the names of [`sensor_table`]
    /// and [`extra_sensor_table`]).
    pub fn name(&self) -> String {
        let d = |rate: bool| if rate { "d" } else { "" };
        let side = |s: usize| if s == 0 { "r" } else { "l" };
        match *self {
            Sensor::Neuron(i) => format!("n{i}"),
            Sensor::Thigh {
                rate,
                axis,
                side: s,
            } => {
                format!("{}a{}_{}", d(rate), axis.letter(), side(s))
            }
            Sensor::Contact { side: s } => format!("s_{}", side(s)),
            Sensor::Com { rate, axis } => format!("{}g{}", d(rate), axis.letter()),
            Sensor::Joint { rate, index, axis } => {
                format!("{}r{index}{}", d(rate), axis.letter())
            }
        }
    }
}

/// A decimal number of digits only (no sign, not empty).
fn digits(s: &str) -> Option<usize> {
    if s.is_empty() || !s.bytes().all(|b| b.is_ascii_digit()) {
        return None;
    }
    s.parse().ok()
}

/// One sensor: name, unit and what it measures.
#[derive(Clone, Debug, PartialEq, Eq, serde::Serialize)]
pub struct SensorInfo {
    /// Terminal name, e.g. `r7y`.
    pub name: String,
    /// Unit (`1` for dimensionless).
    pub unit: &'static str,
    /// What it measures.
    pub description: String,
}

/// All sensors in input-vector order (the same for every body).
pub fn sensor_table() -> Vec<SensorInfo> {
    let mut t = Vec::with_capacity(NUM_SENSORS);
    let mut push = |name: String, unit: &'static str, description: String| {
        t.push(SensorInfo {
            name,
            unit,
            description,
        })
    };
    for i in 0..NUM_NEURONS {
        let kind = if i % 2 == 0 { "flexor" } else { "extensor" };
        push(
            format!("n{i}"),
            "1",
            format!("output of the {kind} neuron of oscillator {}", i / 2),
        );
    }
    let axes = [("x", "roll"), ("y", "pitch"), ("z", "yaw")];
    for (side, long) in [("r", "right"), ("l", "left")] {
        for (a, what) in axes {
            push(
                format!("a{a}_{side}"),
                "rad",
                format!("{long} thigh absolute {what}"),
            );
        }
    }
    for (side, long) in [("r", "right"), ("l", "left")] {
        for (a, what) in axes {
            push(
                format!("da{a}_{side}"),
                "rad/s",
                format!("rate of the {long} thigh absolute {what}"),
            );
        }
    }
    for rate in [false, true] {
        for (i, joint, dofs) in JOINTS {
            for (k, (a, what)) in axes.iter().enumerate() {
                let dof = if i == 1 {
                    format!("pelvis {what} in the world")
                } else if dofs[k].is_empty() {
                    "no DOF, always 0".to_string()
                } else {
                    dofs[k].to_string()
                };
                if rate {
                    push(
                        format!("dr{i}{a}"),
                        "rad/s",
                        format!("{joint} relative angle rate about {a}: {dof}"),
                    );
                } else {
                    push(
                        format!("r{i}{a}"),
                        "rad",
                        format!("{joint} relative angle about {a}: {dof}"),
                    );
                }
            }
        }
    }
    push("s_r".into(), "1", "right foot contact (0 or 1)".into());
    push("s_l".into(), "1", "left foot contact (0 or 1)".into());
    for a in ["x", "y", "z"] {
        push(format!("g{a}"), "m", format!("centre of mass {a}, world"));
    }
    for a in ["x", "y", "z"] {
        push(
            format!("dg{a}"),
            "m/s",
            format!("centre-of-mass velocity {a}, world"),
        );
    }
    t
}

/// The extra sensors (after the terminal set, [`NUM_EXTRA_SENSORS`]): `r5`, the upper torso's
/// orientation in the world, and its rates (module doc).
pub fn extra_sensor_table() -> Vec<SensorInfo> {
    let axes = [("x", "roll"), ("y", "pitch"), ("z", "yaw")];
    let angle = axes.iter().map(|(a, what)| SensorInfo {
        name: format!("r5{a}"),
        unit: "rad",
        description: format!("upper torso (trunk) {what} in the world (not a GP terminal)"),
    });
    let rate = axes.iter().map(|(a, what)| SensorInfo {
        name: format!("dr5{a}"),
        unit: "rad/s",
        description: format!("rate of the upper torso {what} in the world (not a GP terminal)"),
    });
    angle.chain(rate).collect()
}

/// The sensor stage's lookup tables for one body (built once by [`SensorLayout::new`]).
#[derive(Clone, Debug, PartialEq)]
pub struct SensorLayout {
    /// DOF index of each relative-angle slot (36, slots 0-2 the root, computed geometrically).
    rel: [Option<usize>; 36],
    /// Thigh segment of each side (0 right, 1 left).
    thigh: [usize; 2],
    /// The upper torso segment (`r5`).
    trunk: usize,
}

/// ZYX Euler angles `(roll, pitch, yaw)` of `r` (world-from-segment) and their time derivatives
/// for the world angular velocity `w`.
pub fn euler_and_rates(r: &Matrix3<f64>, w: &Vector3<f64>) -> (Vector3<f64>, Vector3<f64>) {
    let angles = crate::spatial::euler_zyx(r);
    let (roll, pitch) = (angles.x, angles.y);
    // Body-frame angular velocity, then the ZYX kinematic equations.
    let wb = r.transpose() * w;
    let (sr, cr) = roll.sin_cos();
    let cp = pitch.cos().max(1e-9);
    let tp = pitch.sin() / cp;
    let roll_dot = wb.x + (sr * wb.y + cr * wb.z) * tp;
    let pitch_dot = cr * wb.y - sr * wb.z;
    let yaw_dot = (sr * wb.y + cr * wb.z) / cp;
    (angles, Vector3::new(roll_dot, pitch_dot, yaw_dot))
}

/// A body lacks a segment the walk needs (named).
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("the body has no segment `{0}`")]
pub struct MissingSegment(pub String);

impl SensorLayout {
    /// Looks up the DOFs and thighs of `body`. Fails if the body has no `thigh_r`/`thigh_l`.
    pub fn new(body: &BodyModel) -> Result<SensorLayout, MissingSegment> {
        let mut rel = [None; 36];
        for (k, (_, _, dofs)) in JOINTS.iter().enumerate() {
            for a in 0..3 {
                if !dofs[a].is_empty() {
                    rel[3 * k + a] = body.dof_index(dofs[a]);
                }
            }
        }
        let seg = |n: &str| {
            body.segment_index(n)
                .ok_or_else(|| MissingSegment(n.to_string()))
        };
        Ok(SensorLayout {
            rel,
            thigh: [seg("thigh_r")?, seg("thigh_l")?],
            trunk: seg("upper_torso")?,
        })
    }

    /// Writes the sensor vector (length [`NUM_READABLE_SENSORS`], or [`NUM_SENSORS`] for the
    /// GP terminals alone) for the body state `st` (after a step
    /// or a refresh) and the neuron outputs `y` ([`NUM_NEURONS`]).
    pub fn fill(&self, body: &BodyModel, st: &SimState, y: &[f64], out: &mut [f64]) {
        let (qo, vo) = (body.qpos_offset(), body.qvel_offset());
        out[offset::NEURONS..offset::NEURONS + NUM_NEURONS].copy_from_slice(&y[..NUM_NEURONS]);
        for (side, &b) in self.thigh.iter().enumerate() {
            let w = Vector3::new(st.xvel[b][0], st.xvel[b][1], st.xvel[b][2]);
            let (a, da) = euler_and_rates(&st.xrot[b], &w);
            for k in 0..3 {
                out[offset::ABS_ANGLE + 3 * side + k] = a[k];
                out[offset::ABS_RATE + 3 * side + k] = da[k];
            }
        }
        let w0 = Vector3::new(st.xvel[0][0], st.xvel[0][1], st.xvel[0][2]);
        let (a, da) = euler_and_rates(&st.xrot[0], &w0);
        for k in 0..3 {
            out[offset::REL_ANGLE + k] = a[k];
            out[offset::REL_RATE + k] = da[k];
        }
        for s in 3..36 {
            let (q, qd) = match self.rel[s] {
                Some(j) => (st.qpos[qo + j], st.qvel[vo + j]),
                None => (0.0, 0.0),
            };
            out[offset::REL_ANGLE + s] = q;
            out[offset::REL_RATE + s] = qd;
        }
        let c = &st.sensors;
        out[offset::CONTACT] = if c.foot_contact[0] { 1.0 } else { 0.0 };
        out[offset::CONTACT + 1] = if c.foot_contact[1] { 1.0 } else { 0.0 };
        for k in 0..3 {
            out[offset::COM + k] = c.com[k];
            out[offset::COM_VEL + k] = c.com_velocity[k];
        }
        // The extra sensors (r5), when asked for.
        if out.len() < NUM_READABLE_SENSORS {
            return;
        }
        let t = self.trunk;
        let wt = Vector3::new(st.xvel[t][0], st.xvel[t][1], st.xvel[t][2]);
        let (a, da) = euler_and_rates(&st.xrot[t], &wt);
        for k in 0..3 {
            out[offset::TRUNK_ANGLE + k] = a[k];
            out[offset::TRUNK_RATE + k] = da[k];
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every sensor name parses, and its parse names it back; other names do not parse.
    #[test]
    fn sensor_names_parse_and_round_trip() {
        for info in sensor_table().iter().chain(&extra_sensor_table()) {
            let s = Sensor::parse(&info.name).unwrap_or_else(|| panic!("{}", info.name));
            assert_eq!(s.name(), info.name);
        }
        assert_eq!(
            Sensor::parse("dr11z"),
            Some(Sensor::Joint {
                rate: true,
                index: 11,
                axis: Axis::Z
            })
        );
        assert_eq!(
            Sensor::parse("day_l"),
            Some(Sensor::Thigh {
                rate: true,
                axis: Axis::Y,
                side: 1
            })
        );
        for bad in [
            "", "n", "n+1", "r", "rx", "r7", "r7w", "a_r", "ax_m", "s_x", "gw", "dd", "q1",
        ] {
            assert_eq!(Sensor::parse(bad), None, "{bad}");
        }
    }
}
