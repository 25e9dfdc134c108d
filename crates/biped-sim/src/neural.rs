//! The central pattern generator: Matsuoka neural oscillators (the paper's equations 1-3).
//!
//! Each oscillator `k` has a flexor neuron `2k` and an extensor neuron `2k + 1`. Neuron `i`:
//!
//! ```text
//! tau  u_i' = -u_i - beta v_i + u0 - w y_j + sum_k c_ik y_k + sig(f_i)
//! tau' v_i' = -v_i + y_i
//! y_i = max(u_i, 0)
//! ```
//!
//! where `j` is the other neuron of the same oscillator (mutual inhibition `w`), `c_ik` are the
//! configurable inter-oscillator connections (negative = inhibitory), and `f_i` is the feedback
//! network's output. The paper's reciprocal rule fixes `f_{2k+1} = -f_{2k}`: one feedback network
//! per oscillator, excitatory on one neuron and inhibitory on the other.
//!
//! Integration is explicit Euler at the simulation step (the paper: Euler, 0.5 ms), so the
//! network is advanced exactly once per body step with the sensor values of that step.

use serde::{Deserialize, Serialize};

/// Parameters of one oscillator's two neurons (shared by flexor and extensor).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct OscillatorParams {
    /// Time constant of the inner state `u`, s. Default 0.0444 (about 1 s per cycle with the
    /// other defaults; the notes' measured figure).
    pub tau: f64,
    /// Time constant of the fatigue state `v`, s. Default 0.533.
    pub tau_prime: f64,
    /// Fatigue (self-inhibition) gain `beta`, dimensionless. Default 2.5.
    pub beta: f64,
    /// Tonic input `u0`, dimensionless. Default 5.5 (Taga).
    pub u0: f64,
    /// Mutual inhibition `w` between flexor and extensor, dimensionless. Default 2.0.
    pub w: f64,
}

impl Default for OscillatorParams {
    fn default() -> Self {
        OscillatorParams {
            tau: 0.0444,
            tau_prime: 0.533,
            beta: 2.5,
            u0: 5.5,
            w: 2.0,
        }
    }
}

impl OscillatorParams {
    /// Matsuoka's condition for sustained oscillation of an isolated pair:
    /// `1 + tau/tau' < w < 1 + beta`.
    pub fn oscillates(&self) -> bool {
        1.0 + self.tau / self.tau_prime < self.w && self.w < 1.0 + self.beta
    }
}

/// The sigmoid that bounds a feedback network's output before it enters a neuron:
/// `sig(f) = range * tanh(gain * f)`, odd, so the reciprocal rule `sig(-f) = -sig(f)` holds.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Sigmoid {
    /// Slope at zero is `range * gain`. Default 1.0.
    pub gain: f64,
    /// Output bound (the sigmoid maps onto `(-range, range)`). Default 5.0.
    pub range: f64,
}

impl Default for Sigmoid {
    fn default() -> Self {
        Sigmoid {
            gain: 1.0,
            range: 5.0,
        }
    }
}

impl Sigmoid {
    /// Apply the sigmoid. NaN maps to 0, so a feedback network that produces NaN feeds nothing
    /// rather than poisoning the neuron state.
    #[inline]
    pub fn apply(&self, f: f64) -> f64 {
        let s = self.range * (self.gain * f).tanh();
        if s.is_nan() {
            0.0
        } else {
            s
        }
    }
}

/// A connection from one neuron's output to another neuron's input:
/// adds `weight * y_from` to neuron `to`'s input (negative weights inhibit).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Connection {
    /// Receiving neuron (0-based; flexor of oscillator k is 2k, extensor 2k + 1).
    pub to: usize,
    /// Sending neuron.
    pub from: usize,
    /// Weight, dimensionless.
    pub weight: f64,
}

/// The whole oscillator network: immutable during a simulation.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct NeuralModel {
    /// One entry per oscillator (the walker has 12).
    pub oscillators: Vec<OscillatorParams>,
    /// The feedback sigmoid `sig()`.
    pub sigmoid: Sigmoid,
    /// Inter-oscillator connections (the within-oscillator inhibition is `w`, not listed here).
    pub connections: Vec<Connection>,
}

/// Why a neural model is unusable.
#[derive(Clone, Debug, PartialEq)]
pub struct NeuralModelError(pub String);

impl std::fmt::Display for NeuralModelError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for NeuralModelError {}

impl Default for NeuralModel {
    /// The walker's network: 12 default oscillators, no inter-oscillator connections (see
    /// [`crate::walk`] for the walker's connections).
    fn default() -> Self {
        NeuralModel::uniform(crate::oscillators::NUM_OSCILLATORS)
    }
}

impl NeuralModel {
    /// `n` identical oscillators with default parameters and no connections.
    pub fn uniform(n: usize) -> Self {
        NeuralModel {
            oscillators: vec![OscillatorParams::default(); n],
            sigmoid: Sigmoid::default(),
            connections: Vec::new(),
        }
    }

    /// Number of oscillators.
    pub fn num_oscillators(&self) -> usize {
        self.oscillators.len()
    }

    /// Number of neurons (two per oscillator).
    pub fn num_neurons(&self) -> usize {
        2 * self.oscillators.len()
    }

    /// Check parameters: positive time constants, finite numbers, connections in range.
    pub fn validate(&self) -> Result<(), NeuralModelError> {
        for (k, p) in self.oscillators.iter().enumerate() {
            let fields = [
                ("tau", p.tau),
                ("tau_prime", p.tau_prime),
                ("beta", p.beta),
                ("u0", p.u0),
                ("w", p.w),
            ];
            for (name, value) in fields {
                if !value.is_finite() {
                    return Err(NeuralModelError(format!(
                        "oscillators[{k}].{name}: must be finite, got {value}"
                    )));
                }
            }
            if p.tau <= 0.0 || p.tau_prime <= 0.0 {
                return Err(NeuralModelError(format!(
                    "oscillators[{k}]: time constants must be positive, got tau = {}, tau_prime = {}",
                    p.tau, p.tau_prime
                )));
            }
        }
        let n = self.num_neurons();
        for (c, conn) in self.connections.iter().enumerate() {
            if conn.to >= n || conn.from >= n || !conn.weight.is_finite() {
                return Err(NeuralModelError(format!(
                    "connections[{c}]: neurons must be below {n} and the weight finite, got \
                     to = {}, from = {}, weight = {}",
                    conn.to, conn.from, conn.weight
                )));
            }
        }
        if !(self.sigmoid.gain.is_finite() && self.sigmoid.range.is_finite()) {
            return Err(NeuralModelError(
                "sigmoid: gain and range must be finite".into(),
            ));
        }
        Ok(())
    }
}

/// The network's mutable state: allocated once, reset without allocating.
#[derive(Clone, Debug, PartialEq)]
pub struct NeuralState {
    /// Inner states `u_i`, one per neuron (dimensionless).
    pub u: Vec<f64>,
    /// Fatigue states `v_i`, one per neuron (dimensionless).
    pub v: Vec<f64>,
    /// Outputs `y_i = max(u_i, 0)`, one per neuron; written by [`step`].
    pub y: Vec<f64>,
    /// Scratch: the input of each neuron this step.
    input: Vec<f64>,
}

impl NeuralState {
    /// A state for `model`, reset to the standard start.
    pub fn new(model: &NeuralModel) -> Self {
        let n = model.num_neurons();
        let mut s = NeuralState {
            u: vec![0.0; n],
            v: vec![0.0; n],
            y: vec![0.0; n],
            input: vec![0.0; n],
        };
        s.reset();
        s
    }

    /// Moves oscillator `k` of `shifted` from the standard start ([`NeuralState::reset`]) to
    /// `u = 0.1 (1 - a)` on its flexor and `0.1 a` on its extensor: at `a = 1` it starts half
    /// a cycle from the others ([`crate::walk::InitialPosture::alternate`]). Call it on a
    /// state at the standard start; at `a = 0` it leaves that start as it is.
    pub fn shift(&mut self, shifted: &[usize], a: f64) {
        for &k in shifted {
            let (f, e) = (2 * k, 2 * k + 1);
            self.u[f] = 0.1 * (1.0 - a);
            self.u[e] = 0.1 * a;
            self.y[f] = self.u[f].max(0.0);
            self.y[e] = self.u[e].max(0.0);
        }
    }

    /// The standard start: every flexor slightly excited (`u = 0.1`), extensors at rest, no
    /// fatigue. The asymmetry is what starts an isolated oscillator; a symmetric start would sit
    /// on the unstable equilibrium.
    pub fn reset(&mut self) {
        for (i, u) in self.u.iter_mut().enumerate() {
            *u = if i % 2 == 0 { 0.1 } else { 0.0 };
        }
        self.v.iter_mut().for_each(|v| *v = 0.0);
        for (y, &u) in self.y.iter_mut().zip(&self.u) {
            *y = u.max(0.0);
        }
    }
}

/// Advance the network one Euler step of `dt` seconds.
///
/// `feedback[k]` is the output of oscillator `k`'s feedback network, `f_{2k}`; the extensor
/// receives `-f_{2k}` (the reciprocal rule). All derivatives are computed from the state at the
/// start of the step (explicit Euler), so the result does not depend on neuron order.
pub fn step(model: &NeuralModel, state: &mut NeuralState, feedback: &[f64], dt: f64) {
    let n_osc = model.num_oscillators();
    assert_eq!(feedback.len(), n_osc, "one feedback value per oscillator");
    // Inputs from the start-of-step outputs.
    for (k, &fk) in feedback.iter().enumerate() {
        let s = model.sigmoid.apply(fk);
        let w = model.oscillators[k].w;
        state.input[2 * k] = -w * state.y[2 * k + 1] + s;
        state.input[2 * k + 1] = -w * state.y[2 * k] - s;
    }
    for c in &model.connections {
        state.input[c.to] += c.weight * state.y[c.from];
    }
    for i in 0..2 * n_osc {
        let p = &model.oscillators[i / 2];
        let du = (-state.u[i] - p.beta * state.v[i] + p.u0 + state.input[i]) / p.tau;
        let dv = (-state.v[i] + state.y[i]) / p.tau_prime;
        state.u[i] += dt * du;
        state.v[i] += dt * dv;
    }
    for (y, &u) in state.y.iter_mut().zip(&state.u) {
        *y = u.max(0.0);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Period of oscillator 0 from upward zero crossings of `y_flexor - y_extensor`, after
    /// `settle` seconds, over `measure` seconds.
    fn period(params: OscillatorParams, dt: f64, settle: f64, measure: f64) -> f64 {
        let model = NeuralModel {
            oscillators: vec![params],
            sigmoid: Sigmoid::default(),
            connections: Vec::new(),
        };
        let mut state = NeuralState::new(&model);
        let steps = ((settle + measure) / dt).round() as usize;
        let mut prev = state.y[0] - state.y[1];
        let mut crossings = Vec::new();
        for s in 1..=steps {
            step(&model, &mut state, &[0.0], dt);
            let d = state.y[0] - state.y[1];
            let t = s as f64 * dt;
            if t > settle && prev < 0.0 && d >= 0.0 {
                // Linear interpolation of the crossing time within the step.
                crossings.push(t - dt * d / (d - prev));
            }
            prev = d;
        }
        assert!(
            crossings.len() >= 3,
            "no sustained oscillation: {crossings:?}"
        );
        (crossings[crossings.len() - 1] - crossings[0]) / (crossings.len() - 1) as f64
    }

    fn check_period(params: OscillatorParams, expected: f64) {
        let p = period(params, 0.0005, 10.0, 20.0);
        let rel = (p - expected).abs() / expected;
        assert!(
            rel < 0.02,
            "period {p:.4} s, expected {expected} s (rel err {rel:.4})"
        );
    }

    #[test]
    fn period_matches_measured_figures_within_two_percent() {
        // The notes' measured periods (two neurons, Euler 0.5 ms).
        let taga = OscillatorParams {
            tau: 0.05,
            tau_prime: 0.6,
            ..Default::default()
        };
        check_period(taga, 1.126);
        check_period(OscillatorParams::default(), 1.000);
        check_period(OscillatorParams { w: 1.5, ..taga }, 0.88);
        check_period(OscillatorParams { w: 2.5, ..taga }, 1.48);
        check_period(OscillatorParams { beta: 1.5, ..taga }, 1.91);
        check_period(OscillatorParams { beta: 3.5, ..taga }, 0.87);
    }

    #[test]
    fn period_does_not_depend_on_u0_and_scales_with_time_constants() {
        let base = OscillatorParams::default();
        let p1 = period(base, 0.0005, 10.0, 20.0);
        let p2 = period(OscillatorParams { u0: 2.0, ..base }, 0.0005, 10.0, 20.0);
        assert!((p1 - p2).abs() / p1 < 0.01, "{p1} vs {p2}");
        let doubled = OscillatorParams {
            tau: 2.0 * base.tau,
            tau_prime: 2.0 * base.tau_prime,
            ..base
        };
        let p3 = period(doubled, 0.0005, 20.0, 40.0);
        assert!((p3 / p1 - 2.0).abs() < 0.02, "{p3} / {p1}");
    }

    #[test]
    fn reciprocal_rule_flexor_and_extensor_get_opposite_feedback() {
        let model = NeuralModel::uniform(1);
        let mut a = NeuralState::new(&model);
        // Start symmetric so the only asymmetry is the feedback.
        a.u = vec![0.0, 0.0];
        a.y = vec![0.0, 0.0];
        let mut b = a.clone();
        step(&model, &mut a, &[0.7], 0.0005);
        step(&model, &mut b, &[-0.7], 0.0005);
        // Mirror symmetry: feedback +f on (flexor, extensor) equals -f with the roles swapped.
        assert_eq!(a.u[0].to_bits(), b.u[1].to_bits());
        assert_eq!(a.u[1].to_bits(), b.u[0].to_bits());
        let s = model.sigmoid.apply(0.7);
        let p = model.oscillators[0];
        assert!((a.u[0] - 0.0005 * (p.u0 + s) / p.tau).abs() < 1e-15);
        assert!((a.u[1] - 0.0005 * (p.u0 - s) / p.tau).abs() < 1e-15);
    }

    #[test]
    fn oscillation_condition_matches_matsuoka() {
        assert!(OscillatorParams::default().oscillates());
        // Well below the threshold 1 + tau/tau' = 1.083 (just below it, at w = 1.05, the decay
        // is too slow to see in a test).
        let weak = OscillatorParams {
            w: 0.8,
            ..Default::default()
        };
        assert!(!weak.oscillates());
        // Outside the condition the pair settles: both outputs stop changing.
        let model = NeuralModel {
            oscillators: vec![weak],
            sigmoid: Sigmoid::default(),
            connections: Vec::new(),
        };
        let mut s = NeuralState::new(&model);
        for _ in 0..40_000 {
            step(&model, &mut s, &[0.0], 0.0005);
        }
        let before = s.y.clone();
        for _ in 0..2_000 {
            step(&model, &mut s, &[0.0], 0.0005);
        }
        assert!((s.y[0] - before[0]).abs() < 1e-6 && (s.y[1] - before[1]).abs() < 1e-6);
    }

    #[test]
    fn nan_feedback_is_ignored_not_propagated() {
        let model = NeuralModel::uniform(2);
        let mut s = NeuralState::new(&model);
        step(&model, &mut s, &[f64::NAN, f64::INFINITY], 0.0005);
        assert!(s.u.iter().all(|u| u.is_finite()));
    }

    #[test]
    fn validate_rejects_bad_parameters() {
        let mut m = NeuralModel::uniform(2);
        assert!(m.validate().is_ok());
        m.oscillators[1].tau = 0.0;
        assert!(m.validate().unwrap_err().0.contains("oscillators[1]"));
        let mut m = NeuralModel::uniform(2);
        m.connections.push(Connection {
            to: 4,
            from: 0,
            weight: -1.0,
        });
        assert!(m.validate().unwrap_err().0.contains("connections[0]"));
    }
}
