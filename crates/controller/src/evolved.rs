//! Walker parameters evolved within a run (`problem.evolved_params`): the start speeds, the
//! oscillators' constants or the connection weights as genes of each group, next to its
//! feedback networks.
//!
//! A gene is one more group position whose primitive set has no functions and one terminal,
//! the ephemeral constant in [-1, 1] ([`gene_set`]), so its tree is a single constant leaf: the
//! GP's own operators evolve it (team crossover exchanges it between parents, mutation draws a
//! new one), memetic tuning tunes it with the networks' constants (never wrapped: its set has
//! no `+` or `*`), and checkpoints, resumes and MPI workers carry it like any tree. Its value
//! `x` maps linearly onto the gene's range:
//!
//! ```text
//! t = (clamp(x, -1, 1) + 1) / 2,   value = min (1 - t) + max t      (x NaN: t = 1/2)
//! ```
//!
//! so a random gene is uniform over the range and a tuned constant that leaves [-1, 1] stays
//! at the bound. A gene may set several numbers at once (`paths` joined by `+` in the
//! configuration), e.g. the two hip-roll oscillators of a symmetric run.
//!
//! What the team operators do to a one-leaf tree: crossover swaps the whole leaf, so each
//! child of a crossover takes all its genes from the other parent (its networks' roots from
//! its own); mutation, which changes every position of a group, draws every gene anew. Fine
//! changes come from memetic tuning, which moves the genes with the networks' constants.
//!
//! The paper fixes the oscillators' constants a priori and evolves only the networks; its
//! refs. [1] and [2] tuned such constants with a genetic algorithm. Issue 16 allows the
//! walker's parameters to be the model's defaults or "evolved within the run".

use crate::params::Params;
use biped_sim::Walker;
use gp_core::{PrimitiveSet, Terminal, Tree};
use std::sync::Arc;

/// One evolved parameter: the numbers it sets and its range.
#[derive(Clone, Debug, PartialEq)]
pub struct EvolvedParam {
    /// Dotted paths of [`Params::number_mut`] (`initial.lateral_speed`,
    /// `neural.oscillators.9.u0`, ...), all set to the gene's value.
    pub paths: Vec<String>,
    /// Smallest value.
    pub min: f64,
    /// Largest value.
    pub max: f64,
}

impl EvolvedParam {
    /// The gene's name: its paths joined by `+`, as the configuration writes it.
    pub fn name(&self) -> String {
        self.paths.join("+")
    }

    /// The value a gene constant `x` codes (module doc).
    pub fn value(&self, x: f64) -> f64 {
        let u = if x.is_nan() { 0.0 } else { x.clamp(-1.0, 1.0) };
        // The ends of the range exactly at u = -1 and u = 1.
        let t = (u + 1.0) / 2.0;
        self.min * (1.0 - t) + self.max * t
    }

    /// The name of the score that reports the gene's value in every evaluation
    /// (`param:initial.lateral_speed`), so `stats.jsonl` shows the best group's genes.
    pub fn score_name(&self) -> String {
        format!("param:{}", self.name())
    }
}

/// The primitive set of a gene position: no functions, the constant in [-1, 1] as its only
/// terminal, over the networks' variable names (so every position of a group shares them).
pub fn gene_set(var_names: Arc<Vec<String>>) -> PrimitiveSet {
    PrimitiveSet {
        var_names,
        functions: Vec::new(),
        terminals: vec![Terminal::Erc],
        terminal_weights: vec![1.0],
        erc_range: (-1.0, 1.0),
    }
}

/// The constant a gene tree codes: its value with every input at 0 (a gene tree holds
/// constants only, so the inputs are never read).
pub fn gene_constant(tree: &Tree, num_vars: usize) -> f64 {
    tree.eval(&vec![0.0; num_vars])
}

/// `walker` with each parameter of `genes` set to its value in `values` (same order).
pub fn apply(walker: &Walker, genes: &[EvolvedParam], values: &[f64]) -> Result<Walker, String> {
    let mut p = Params::of(walker);
    set_all(&mut p, genes, values)?;
    p.walker(walker).map_err(|e| e.to_string())
}

/// Set each gene's numbers in `params`.
pub fn set_all(params: &mut Params, genes: &[EvolvedParam], values: &[f64]) -> Result<(), String> {
    for (g, &v) in genes.iter().zip(values) {
        for path in &g.paths {
            *params
                .number_mut(path)
                .ok_or_else(|| format!("`{path}` is not a walker parameter"))? = v;
        }
    }
    Ok(())
}

/// Check that `genes` can be evolved on `walker`: every path names a number of the walker's
/// start or network (not `walk.*`: the walk settings are the run's, and a time step chosen by
/// the search would be an integrator artefact), no number is set by two genes, every range
/// is finite with `min < max`, and the walker builds at both ends of each range (a time
/// constant's range must stay positive). The error names the gene and the problem.
pub fn check(walker: &Walker, genes: &[EvolvedParam]) -> Result<(), String> {
    let mut seen: Vec<&str> = Vec::new();
    let probe = Params::of(walker);
    for g in genes {
        let name = g.name();
        if g.paths.is_empty() {
            return Err("a gene needs at least one path".into());
        }
        for path in &g.paths {
            if path.starts_with("walk.") {
                return Err(format!(
                    "`{path}`: the walk settings are the run's ([walk]); evolve the walker's start (`initial.*`) or network (`neural.*`)"
                ));
            }
            if probe.number(path).is_none() {
                return Err(format!(
                    "`{path}` is not a walker parameter ({})",
                    crate::params::WALKER_NUMBERS
                ));
            }
            if seen.contains(&path.as_str()) {
                return Err(format!("`{path}` is set by two genes"));
            }
            seen.push(path);
        }
        if !(g.min.is_finite() && g.max.is_finite() && g.min < g.max) {
            return Err(format!(
                "`{name}`: the range must be finite with min < max, got [{}, {}]",
                g.min, g.max
            ));
        }
        for end in [g.min, g.max] {
            apply(walker, std::slice::from_ref(g), &[end])
                .map_err(|e| format!("`{name}` = {end} (an end of its range): {e}"))?;
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use biped_sim::BodyKind;

    fn gene(path: &str, min: f64, max: f64) -> EvolvedParam {
        EvolvedParam {
            paths: path.split('+').map(String::from).collect(),
            min,
            max,
        }
    }

    #[test]
    fn a_constant_maps_linearly_onto_the_range_and_saturates() {
        let g = gene("initial.lateral_speed", -0.3, 0.1);
        assert_eq!(g.value(-1.0), -0.3);
        assert_eq!(g.value(1.0), 0.1);
        assert!((g.value(0.0) - -0.1).abs() < 1e-15);
        assert_eq!(g.value(-7.0), -0.3);
        assert_eq!(g.value(f64::INFINITY), 0.1);
        assert!((g.value(f64::NAN) - -0.1).abs() < 1e-15);
        assert_eq!(g.name(), "initial.lateral_speed");
        assert_eq!(g.score_name(), "param:initial.lateral_speed");
    }

    #[test]
    fn genes_set_the_walker_and_bad_genes_are_named() {
        let w = Walker::builtin(BodyKind::ThreeD);
        let genes = vec![
            gene("initial.lateral_speed", -0.3, 0.3),
            gene("neural.oscillators.9.u0+neural.oscillators.10.u0", 0.0, 8.0),
        ];
        check(&w, &genes).unwrap();
        let out = apply(&w, &genes, &[-0.2, 1.5]).unwrap();
        assert_eq!(out.initial().lateral_speed, -0.2);
        assert_eq!(out.neural().oscillators[9].u0, 1.5);
        assert_eq!(out.neural().oscillators[10].u0, 1.5);
        assert_eq!(out.neural().oscillators[8], w.neural().oscillators[8]);
        let bad = |g: EvolvedParam| check(&w, &[g]).unwrap_err();
        assert!(bad(gene("walk.dt", 1e-4, 5e-4)).contains("walk settings"));
        assert!(bad(gene("initial.height", 0.0, 1.0)).contains("not a walker parameter"));
        assert!(bad(gene("neural.oscillators.12.u0", 0.0, 1.0)).contains("not a walker"));
        assert!(bad(gene("initial.forward_speed", 1.0, 1.0)).contains("min < max"));
        assert!(bad(gene("neural.oscillators.0.tau", 0.0, 0.1)).contains("an end of its range"));
        let twice = [
            gene("initial.forward_speed", 0.0, 1.0),
            gene("initial.forward_speed", 0.0, 1.0),
        ];
        assert!(check(&w, &twice).unwrap_err().contains("two genes"));
    }
}
