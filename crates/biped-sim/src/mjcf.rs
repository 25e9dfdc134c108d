//! Independent-engine cross-check: export the body as MuJoCo MJCF ([`to_mjcf`]) and evaluate our
//! forward dynamics in MuJoCo's coordinate conventions ([`forward_mujoco_convention`]).
//!
//! Conventions (MuJoCo's free joint): qpos `[x y z qw qx qy qz]` then hinge angles; qvel
//! `[linear velocity of the pelvis frame origin, world; angular velocity, pelvis frame]` then
//! hinge rates; generalized forces in the qvel order (force in world, torque in the pelvis
//! frame). These are exactly this crate's own qpos/qvel conventions, so no conversion happens.

use crate::model::{BodyModel, DofKind, RootKind};
use crate::state::{SimConfig, SimState};
use serde::{Deserialize, Serialize};
use std::fmt::Write as _;
use std::io::{BufRead, Write};

/// Which force elements [`forward_mujoco_convention`] includes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ForwardOptions {
    /// Ground contact forces (our contact model; MuJoCo's MJCF export has none). With contact on,
    /// friction anchors start at the points' current positions (no spring displacement).
    pub contact: bool,
    /// Passive joint moments (not in the MJCF export).
    pub passive: bool,
}

/// A state that cannot be evaluated.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ForwardError {
    /// A vector has the wrong length.
    #[error("{what} has length {got}, expected {expected}")]
    Length {
        /// `qpos`, `qvel` or `qfrc`.
        what: &'static str,
        /// Required length.
        expected: usize,
        /// Given length.
        got: usize,
    },
    /// A vector has a NaN or infinite entry.
    #[error("{what}[{index}] is not finite")]
    NonFinite {
        /// `qpos`, `qvel` or `qfrc`.
        what: &'static str,
        /// Index of the first bad entry.
        index: usize,
    },
    /// The root quaternion has zero norm.
    #[error("qpos[3..7] (root quaternion) has zero norm")]
    ZeroQuaternion,
    /// The dynamics produced a non-finite acceleration.
    #[error("the dynamics produced a non-finite acceleration")]
    Diverged,
}

fn fmt3(v: &nalgebra::Vector3<f64>) -> String {
    format!("{:?} {:?} {:?}", v.x, v.y, v.z)
}

/// What [`to_mjcf_with`] adds to the plain export.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct MjcfOptions {
    /// Each contact point becomes a collision sphere ([`CONTACT_SPHERE_RADIUS`], centred on the
    /// point) and a floor plane at z = 0 collides with them (spheres do not collide with each
    /// other, the other geoms with nothing); contact on. MuJoCo's own soft contact, not ours:
    /// for timing MuJoCo's step with the same contacts, not for comparing forces. Default off:
    /// no collisions, the points as sites.
    pub contacts: bool,
}

/// Radius of the contact spheres of [`MjcfOptions::contacts`], m.
pub const CONTACT_SPHERE_RADIUS: f64 = 0.01;

/// MJCF text of `model`: same body tree, joint order, axes, masses, inertias and frames; no
/// contacts (geoms do not collide), gravity along -z. Passive moments are not exported.
pub fn to_mjcf(model: &BodyModel) -> String {
    to_mjcf_with(model, MjcfOptions::default())
}

/// [`to_mjcf`] with options ([`MjcfOptions`]).
pub fn to_mjcf_with(model: &BodyModel, opts: MjcfOptions) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "<mujoco model=\"{}\">", xml_attr(&model.name));
    let _ = writeln!(
        s,
        "  <!-- exported by biped-sim::to_mjcf; {} -->",
        xml_comment(&model.description)
    );
    let _ = writeln!(
        s,
        "  <compiler angle=\"radian\" inertiafromgeom=\"false\"/>"
    );
    let flag = if opts.contacts {
        ""
    } else {
        "<flag contact=\"disable\"/>"
    };
    let _ = writeln!(
        s,
        "  <option gravity=\"0 0 {:?}\" timestep=\"0.0005\">{flag}</option>",
        -model.gravity
    );
    let _ = writeln!(s, "  <worldbody>");
    if opts.contacts {
        let _ = writeln!(
            s,
            "    <geom name=\"floor\" type=\"plane\" size=\"0 0 1\" contype=\"0\" conaffinity=\"1\"/>"
        );
    }
    write_body(model, 0, 2, opts, &mut s);
    let _ = writeln!(s, "  </worldbody>");
    let _ = writeln!(s, "</mujoco>");
    s
}

/// Names of the qpos entries of the [`to_mjcf`] export, in MuJoCo's qpos order: for a free
/// root `root_x root_y root_z` (m, world) and `root_qw root_qx root_qy root_qz` (the unit
/// quaternion world-from-pelvis, scalar first, as MuJoCo's free joint), then every joint DOF
/// by its MJCF joint name (= the DOF's name; rad for hinges, m for slides). This crate's qpos
/// is in exactly this order.
pub fn qpos_names(model: &BodyModel) -> Vec<String> {
    let mut names = Vec::with_capacity(model.nq());
    if model.root == RootKind::Free {
        names.extend(
            ["x", "y", "z", "qw", "qx", "qy", "qz"]
                .iter()
                .map(|c| format!("root_{c}")),
        );
    }
    names.extend(model.dofs.iter().map(|d| d.name.clone()));
    names
}

/// Text as an XML attribute value (between double quotes): markup characters as entities,
/// characters XML cannot hold (control characters) as U+FFFD.
pub fn xml_attr(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            '\t' => out.push_str("&#9;"),
            '\n' => out.push_str("&#10;"),
            '\r' => out.push_str("&#13;"),
            c if c.is_control() => out.push('\u{fffd}'),
            c => out.push(c),
        }
    }
    out
}

/// Text that can stand inside an XML comment: no `--`, no trailing `-`, no control characters.
fn xml_comment(text: &str) -> String {
    let mut out: String = text
        .chars()
        .map(|c| {
            if c.is_control() && c != '\n' && c != '\t' {
                '\u{fffd}'
            } else {
                c
            }
        })
        .collect();
    while out.contains("--") {
        out = out.replace("--", "-");
    }
    if out.ends_with('-') {
        out.push(' ');
    }
    out
}

fn write_body(model: &BodyModel, b: usize, depth: usize, opts: MjcfOptions, s: &mut String) {
    let seg = &model.segments[b];
    let ind = "  ".repeat(depth);
    let _ = writeln!(
        s,
        "{ind}<body name=\"{}\" pos=\"{}\">",
        xml_attr(&seg.name),
        fmt3(&seg.pos)
    );
    let _ = writeln!(
        s,
        "{ind}  <inertial pos=\"{}\" mass=\"{:?}\" diaginertia=\"{}\"/>",
        fmt3(&seg.com),
        seg.mass,
        fmt3(&seg.inertia)
    );
    if b == 0 && model.root == RootKind::Free {
        let _ = writeln!(s, "{ind}  <freejoint name=\"root\"/>");
    }
    for d in &model.dofs[seg.dofs.clone()] {
        let kind = match d.kind {
            DofKind::Hinge => "hinge",
            DofKind::Slide => "slide",
        };
        let range = if d.range[0].is_finite() && d.range[1].is_finite() {
            format!(" range=\"{:?} {:?}\"", d.range[0], d.range[1])
        } else {
            String::new()
        };
        let _ = writeln!(
            s,
            "{ind}  <joint name=\"{}\" type=\"{kind}\" pos=\"0 0 0\" axis=\"{}\" limited=\"false\"{range}/>",
            xml_attr(&d.name),
            fmt3(&d.axis)
        );
    }
    let _ = writeln!(
        s,
        "{ind}  <geom type=\"sphere\" size=\"0.03\" pos=\"{}\" contype=\"0\" conaffinity=\"0\"/>",
        fmt3(&seg.com)
    );
    for cp in model.contact_points.iter().filter(|c| c.segment == b) {
        if opts.contacts {
            let _ = writeln!(
                s,
                "{ind}  <geom type=\"sphere\" size=\"{CONTACT_SPHERE_RADIUS:?}\" pos=\"{}\" contype=\"1\" conaffinity=\"0\"/>",
                fmt3(&cp.pos)
            );
        } else {
            let _ = writeln!(s, "{ind}  <site size=\"0.01\" pos=\"{}\"/>", fmt3(&cp.pos));
        }
    }
    for c in (0..model.segments.len()).filter(|&c| model.segments[c].parent == Some(b)) {
        write_body(model, c, depth + 1, opts, s);
    }
    let _ = writeln!(s, "{ind}</body>");
}

fn check_vec(what: &'static str, v: &[f64], expected: usize) -> Result<(), ForwardError> {
    if v.len() != expected {
        return Err(ForwardError::Length {
            what,
            expected,
            got: v.len(),
        });
    }
    if let Some(index) = v.iter().position(|x| !x.is_finite()) {
        return Err(ForwardError::NonFinite { what, index });
    }
    Ok(())
}

/// Generalized accelerations (MuJoCo's `qacc` for the [`to_mjcf`] export when both options are
/// off) at the given state and generalized forces.
pub fn forward_mujoco_convention(
    model: &BodyModel,
    qpos: &[f64],
    qvel: &[f64],
    qfrc: &[f64],
    opts: ForwardOptions,
) -> Result<Vec<f64>, ForwardError> {
    let mut st = SimState::with_config(
        model,
        SimConfig {
            contact: opts.contact,
            passive: opts.passive,
            ..SimConfig::default()
        },
    );
    forward_into(model, &mut st, qpos, qvel, qfrc)
}

fn forward_into(
    model: &BodyModel,
    st: &mut SimState,
    qpos: &[f64],
    qvel: &[f64],
    qfrc: &[f64],
) -> Result<Vec<f64>, ForwardError> {
    check_vec("qpos", qpos, model.nq())?;
    check_vec("qvel", qvel, model.nv())?;
    check_vec("qfrc", qfrc, model.nv())?;
    if model.root == RootKind::Free && qpos[3..7].iter().all(|x| *x == 0.0) {
        return Err(ForwardError::ZeroQuaternion);
    }
    st.qpos.copy_from_slice(qpos);
    st.qvel.copy_from_slice(qvel);
    st.qfrc_applied.copy_from_slice(qfrc);
    for c in &mut st.contacts {
        c.anchored = false;
    }
    crate::sim::forward(model, st, false);
    if st.qacc.iter().any(|x| !x.is_finite()) {
        return Err(ForwardError::Diverged);
    }
    Ok(st.qacc.clone())
}

/// One line of [`forward_batch_json`] input.
#[derive(Debug, Clone, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct StateJson {
    /// Generalized positions (MuJoCo convention).
    pub qpos: Vec<f64>,
    /// Generalized velocities (MuJoCo convention).
    pub qvel: Vec<f64>,
    /// Generalized forces; all zero if absent.
    #[serde(default)]
    pub qfrc: Option<Vec<f64>>,
}

impl StateJson {
    /// Read a state from JSON text; the error is serde's message with long lines cut (a
    /// misspelt key of 30 000 characters is not echoed whole).
    pub fn from_json(text: &str) -> Result<StateJson, String> {
        serde_json::from_str(text).map_err(|e| crate::model::cut(&e.to_string(), 300))
    }
}

/// Batch mode: reads one JSON state `{"qpos": [...], "qvel": [...], "qfrc": [...]}` per line and
/// writes one line `{"qacc": [...]}` (or `{"error": "..."}`) per input line. Returns the number
/// of lines answered, or the first I/O error.
pub fn forward_batch_json(
    model: &BodyModel,
    input: impl BufRead,
    mut output: impl Write,
    opts: ForwardOptions,
) -> std::io::Result<usize> {
    let mut st = SimState::with_config(
        model,
        SimConfig {
            contact: opts.contact,
            passive: opts.passive,
            ..SimConfig::default()
        },
    );
    let mut n = 0;
    for line in input.lines() {
        let line = line?;
        if line.trim().is_empty() {
            continue;
        }
        let answer = match StateJson::from_json(&line) {
            Err(e) => serde_json::json!({ "error": format!("bad state JSON: {e}") }),
            Ok(s) => {
                let qfrc = s.qfrc.unwrap_or_else(|| vec![0.0; model.nv()]);
                match forward_into(model, &mut st, &s.qpos, &s.qvel, &qfrc) {
                    Ok(qacc) => serde_json::json!({ "qacc": qacc }),
                    Err(e) => serde_json::json!({ "error": e.to_string() }),
                }
            }
        };
        writeln!(output, "{answer}")?;
        n += 1;
    }
    output.flush()?;
    Ok(n)
}
