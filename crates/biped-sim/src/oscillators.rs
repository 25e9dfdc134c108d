//! The oscillator layout, said once: for each of the walker's neural oscillators its name, the
//! DOF it drives, its flexor and extensor neuron numbers, the name of its feedback network in
//! controller files (`f{2k}`), its left/right mirror partner and how its output maps under the
//! mirror ([`LAYOUT`]). Oscillator and neuron counts, the oscillator names, the muscles' driving
//! neurons ([`crate::muscle`]) and the neuron terminals `n0`.. ([`crate::terminals`]) derive
//! from it.
//!
//! Under the left/right mirror (y -> -y) a right-side oscillator trades places with its left
//! partner; the sagittal (pitch) ones keep their sign. A central oscillator is its own partner;
//! the waist roll's flexor bends right and its extensor bends left, so mirrored, its output
//! changes sign ([`Mirror::Negated`]). In a feedback network the terms that change sign under
//! the mirror are the lateral sensors: roll (`x`) and yaw (`z`) angles and rates and the
//! sideways centre of mass (`gy`, `dgy`), with the `_r`/`_l` and right/left joint indices
//! swapped.

/// How an oscillator's network maps onto its mirror partner's.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mirror {
    /// The partner's network is this one mirrored.
    Same,
    /// The partner's network is this one mirrored and negated (flexor and extensor swap sides).
    Negated,
}

/// One oscillator: two neurons (flexor `2k`, extensor `2k + 1`) driving one DOF.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Oscillator {
    /// Name, e.g. `hip_r_pitch`.
    pub name: &'static str,
    /// The DOF its muscles mainly drive (the DOF table in [`crate::model`]).
    pub dof: &'static str,
    /// Its flexor neuron `2k` (the one fed `f_{2k}`).
    pub flexor: usize,
    /// Its extensor neuron `2k + 1` (fed `-f_{2k}`).
    pub extensor: usize,
    /// Its feedback network's name in controller files, `f{2k}`.
    pub network: &'static str,
    /// Index of its left/right mirror partner (itself for a central oscillator).
    pub mirror: usize,
    /// How its network maps onto the partner's.
    pub mirror_sign: Mirror,
}

const fn osc(
    k: usize,
    name: &'static str,
    dof: &'static str,
    network: &'static str,
    mirror: usize,
    mirror_sign: Mirror,
) -> Oscillator {
    Oscillator {
        name,
        dof,
        flexor: 2 * k,
        extensor: 2 * k + 1,
        network,
        mirror,
        mirror_sign,
    }
}

use Mirror::{Negated, Same};

/// The walker's oscillators in index order (the table in [`crate::walk`]'s module doc).
pub const LAYOUT: [Oscillator; 12] = [
    osc(0, "waist_pitch", "waist_flex", "f0", 0, Same),
    osc(1, "hip_r_pitch", "hip_r_flex", "f2", 4, Same),
    osc(2, "knee_r", "knee_r_flex", "f4", 5, Same),
    osc(3, "ankle_r_pitch", "ankle_r_dorsi", "f6", 6, Same),
    osc(4, "hip_l_pitch", "hip_l_flex", "f8", 1, Same),
    osc(5, "knee_l", "knee_l_flex", "f10", 2, Same),
    osc(6, "ankle_l_pitch", "ankle_l_dorsi", "f12", 3, Same),
    osc(7, "shoulder_r_pitch", "shoulder_r_flex", "f14", 11, Same),
    osc(8, "waist_roll", "waist_bend", "f16", 8, Negated),
    osc(9, "hip_r_roll", "hip_r_add", "f18", 10, Same),
    osc(10, "hip_l_roll", "hip_l_add", "f20", 9, Same),
    osc(11, "shoulder_l_pitch", "shoulder_l_flex", "f22", 7, Same),
];

/// Number of oscillators.
pub const NUM_OSCILLATORS: usize = LAYOUT.len();

/// The oscillators that [`crate::walk::InitialPosture::alternate`] starts half a cycle from
/// their partners: the left leg's sagittal joints, and the right shoulder, whose arm swings
/// forward with the left leg. The lateral units and the waist keep the standard start.
pub const ALTERNATE: [&str; 4] = ["hip_l_pitch", "knee_l", "ankle_l_pitch", "shoulder_r_pitch"];

/// The indices in [`LAYOUT`] of [`ALTERNATE`].
pub fn alternate_indices() -> [usize; 4] {
    ALTERNATE.map(|name| {
        LAYOUT
            .iter()
            .position(|o| o.name == name)
            .expect("ALTERNATE names oscillators of LAYOUT")
    })
}

/// Number of neurons (two per oscillator).
pub const NUM_NEURONS: usize = 2 * NUM_OSCILLATORS;

/// The oscillator called `name` (a name of [`LAYOUT`]).
pub fn by_name(name: &str) -> Option<&'static Oscillator> {
    LAYOUT.iter().find(|o| o.name == name)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The numbers the table spells out agree with its order: neurons `2k`, `2k + 1`, network
    /// `f{2k}`, mirror partners pairwise, names unique.
    #[test]
    fn layout_is_consistent() {
        for (k, o) in LAYOUT.iter().enumerate() {
            assert_eq!((o.flexor, o.extensor), (2 * k, 2 * k + 1), "{}", o.name);
            assert_eq!(o.network, format!("f{}", 2 * k), "{}", o.name);
            assert_eq!(LAYOUT[o.mirror].mirror, k, "{}", o.name);
            assert_eq!(LAYOUT[o.mirror].mirror_sign, o.mirror_sign, "{}", o.name);
            assert_eq!(by_name(o.name), Some(o));
            // A right-side oscillator's partner is the left one of the same name.
            if o.name.contains("_r_") || o.name.ends_with("_r") {
                let left = o.name.replace("_r_", "_l_").replace("knee_r", "knee_l");
                assert_eq!(LAYOUT[o.mirror].name, left);
            }
        }
    }

    /// The oscillator table in the walk module's doc says what [`LAYOUT`] says.
    #[test]
    fn walk_doc_table_follows_the_layout() {
        let doc = include_str!("walk/mod.rs");
        for (k, o) in LAYOUT.iter().enumerate() {
            let row = doc
                .lines()
                .find(|l| l.starts_with(&format!("//! | {k} | {} |", o.name)))
                .unwrap_or_else(|| panic!("no doc row for oscillator {k} {}", o.name));
            assert!(
                row.ends_with(&format!("| {} | {} |", o.dof, o.network)),
                "{row}"
            );
        }
    }
}
