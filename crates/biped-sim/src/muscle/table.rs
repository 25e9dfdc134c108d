//! The muscle table as data: `models/muscles.toml` (a source for each muscle's numbers),
//! embedded, parsed into the [`Musculature`] of [`Musculature::default_walker`]. Each muscle
//! names the oscillator and the neuron (flexor or extensor) that drives it, so the drive
//! follows [`crate::oscillators::LAYOUT`].

use super::{ArmShape, Muscle, MuscleError, Span};
use crate::oscillators::by_name;
use serde::Deserialize;

/// The embedded muscle file.
pub(super) const MUSCLES_TOML: &str = include_str!("../../models/muscles.toml");

/// Which neuron of its oscillator drives a muscle.
#[derive(Clone, Copy, Debug, Deserialize)]
#[serde(rename_all = "snake_case")]
enum Neuron {
    /// Neuron `2k`.
    Flexor,
    /// Neuron `2k + 1`.
    Extensor,
}

/// One `[[leg]]` or `[[central]]` entry (units in the file's header).
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Row {
    name: String,
    oscillator: String,
    neuron: Neuron,
    f_max: f64,
    l_opt: f64,
    v_max: f64,
    rho: f64,
    spans: Vec<SpanRow>,
    #[allow(dead_code)]
    source: String,
}

/// One span of a row: DOF, moment arm (m), angles in degrees.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct SpanRow {
    dof: String,
    r_max: f64,
    q_max_deg: Option<f64>,
    q_ref_deg: f64,
}

/// The file: leg muscles written with `{s}` for the side, then the central ones.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct MuscleFile {
    leg: Vec<Row>,
    central: Vec<Row>,
}

/// The muscles of `src` (the muscle file's format) in index order: the leg rows for the right
/// side, then for the left, then the central rows. Errors name the muscle.
pub(super) fn parse(src: &str) -> Result<Vec<Muscle>, MuscleError> {
    let file: MuscleFile = toml::from_str(src).map_err(|e| {
        MuscleError::new("muscles file", crate::model::cut(e.message().trim(), 300))
    })?;
    let mut muscles = Vec::with_capacity(2 * file.leg.len() + file.central.len());
    for s in ["r", "l"] {
        for row in &file.leg {
            muscles.push(row.muscle(&|t: &str| t.replace("{s}", s))?);
        }
    }
    for row in &file.central {
        muscles.push(row.muscle(&|t: &str| t.to_string())?);
    }
    Ok(muscles)
}

impl Row {
    /// The muscle this row describes, names passed through `side`.
    fn muscle(&self, side: &dyn Fn(&str) -> String) -> Result<Muscle, MuscleError> {
        let name = side(&self.name);
        let osc_name = side(&self.oscillator);
        let osc = by_name(&osc_name).ok_or_else(|| {
            let problem = format!("no oscillator `{osc_name}` in the layout");
            MuscleError::new(format!("{name}.oscillator"), problem)
        })?;
        let neuron = match self.neuron {
            Neuron::Flexor => osc.flexor,
            Neuron::Extensor => osc.extensor,
        };
        // Degrees to radians exactly as the table was written in code (`d * (pi / 180)`), so
        // the numbers are the same to the bit.
        let deg = std::f64::consts::PI / 180.0;
        let spans = self
            .spans
            .iter()
            .map(|s| {
                let shape = match s.q_max_deg {
                    None => ArmShape::Constant,
                    Some(d) => ArmShape::Cosine { q_max: d * deg },
                };
                Span::new(&side(&s.dof), s.r_max, shape, s.q_ref_deg * deg)
            })
            .collect();
        Ok(Muscle {
            name,
            neuron,
            f_max: self.f_max,
            l_opt: self.l_opt,
            v_max: self.v_max,
            rho: self.rho,
            spans,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::oscillators::by_name;

    /// Each leg row appears once per side, right first, and the drive is the named
    /// oscillator's neuron.
    #[test]
    fn leg_rows_expand_per_side_and_drive_follows_the_layout() {
        let m = parse(MUSCLES_TOML).unwrap();
        assert_eq!(m.len(), 32);
        let at = |name: &str| m.iter().position(|x| x.name == name).unwrap();
        assert_eq!(at("iliopsoas_r"), 0);
        assert_eq!(at("iliopsoas_l"), 12);
        assert_eq!(at("rectus_abdominis"), 24);
        assert_eq!(
            m[at("gluteus_med_l")].neuron,
            by_name("hip_l_roll").unwrap().extensor
        );
        assert_eq!(m[at("soleus_r")].spans[0].dof, "ankle_r_dorsi");
    }

    /// A row naming an oscillator the layout lacks is an error naming the muscle.
    #[test]
    fn unknown_oscillator_is_an_error() {
        let bad = MUSCLES_TOML.replacen("oscillator = \"waist_pitch\"", "oscillator = \"tail\"", 1);
        let e = parse(&bad).unwrap_err().to_string();
        assert!(e.contains("rectus_abdominis") && e.contains("tail"), "{e}");
    }
}
