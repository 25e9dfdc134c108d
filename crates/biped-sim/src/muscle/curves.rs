//! The Hill muscle's curves (Geyer & Herr 2010; constants in the [`super`] module doc):
//! force-length, force-velocity (one definition, with its slope), the parallel elastic element,
//! and the neuron-output-to-excitation mapping.

use serde::{Deserialize, Serialize};

/// Shared curve constants.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct MuscleCurves {
    /// Force-length width `w` (fraction of `l_opt`). Default 0.56.
    pub width: f64,
    /// Force-length value at `l_opt (1 +- width)`. Default 0.05.
    pub c: f64,
    /// Eccentric force enhancement: force at fast lengthening, in `F_max`. Default 1.5.
    pub eccentric_factor: f64,
    /// Force-velocity curvature `K`. Default 5.
    pub shape_factor: f64,
    /// Activation time constant, s. Default 0.01.
    pub tau_activation: f64,
}

impl Default for MuscleCurves {
    fn default() -> Self {
        MuscleCurves {
            width: 0.56,
            c: 0.05,
            eccentric_factor: 1.5,
            shape_factor: 5.0,
            tau_activation: 0.01,
        }
    }
}

impl MuscleCurves {
    /// Active force-length factor at normalised fibre length `l = l_ce / l_opt` (1 at `l = 1`).
    #[inline]
    pub fn force_length(&self, l: f64) -> f64 {
        self.force_length_ln_c(l, self.c.ln(), 1.0 / self.width)
    }

    /// [`MuscleCurves::force_length`] with `ln(c)` and `1 / width` computed by the caller
    /// (once per stage).
    #[inline]
    pub fn force_length_ln_c(&self, l: f64, ln_c: f64, inv_width: f64) -> f64 {
        let x = ((l - 1.0) * inv_width).abs();
        (ln_c * x * x * x).exp()
    }

    /// Force-velocity factor at normalised fibre velocity `v = v_ce / (v_max l_opt)` (negative =
    /// shortening). 1 at `v = 0`, 0 at `v = -1`, tending to `eccentric_factor + (N - 1) / (7.56
    /// K)` for fast lengthening. The value part of [`MuscleCurves::force_velocity_and_slope`].
    #[inline]
    pub fn force_velocity(&self, v: f64) -> f64 {
        self.force_velocity_and_slope(v).0
    }

    /// The force-velocity curve, the one definition: its value ([`MuscleCurves::force_velocity`])
    /// and its derivative with respect to `v` ([`MuscleCurves::force_velocity_slope`]) together
    /// (one division shared).
    ///
    /// Concentric (`v < 0`): `(1 + v) / (1 - K v)`, 0 beyond `v_max` (`v <= -1`). Eccentric
    /// (Geyer & Herr 2010): `N + (N - 1) (v - 1) / (7.56 K v + 1)`, continuous at 0 (it gives
    /// `N - (N - 1) = 1`).
    #[inline]
    pub fn force_velocity_and_slope(&self, v: f64) -> (f64, f64) {
        let k = self.shape_factor;
        let n = self.eccentric_factor;
        if v < 0.0 {
            if v <= -1.0 {
                (0.0, 0.0)
            } else {
                let inv = 1.0 / (1.0 - k * v);
                ((1.0 + v) * inv, (1.0 + k) * inv * inv)
            }
        } else {
            let inv = 1.0 / (7.56 * k * v + 1.0);
            (
                n + (n - 1.0) * (v - 1.0) * inv,
                (n - 1.0) * (1.0 + 7.56 * k) * inv * inv,
            )
        }
    }

    /// Derivative of [`MuscleCurves::force_velocity`] with respect to `v`. The slope part of
    /// [`MuscleCurves::force_velocity_and_slope`].
    #[inline]
    pub fn force_velocity_slope(&self, v: f64) -> f64 {
        self.force_velocity_and_slope(v).1
    }

    /// Passive parallel elastic force factor at normalised fibre length `l`.
    #[inline]
    pub fn passive(&self, l: f64) -> f64 {
        if l > 1.0 {
            let x = (l - 1.0) / self.width;
            x * x
        } else {
            0.0
        }
    }
}

/// How a neuron's output becomes a muscle excitation: `e = clamp(y / y_ref, min, 1)`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ActivationMapping {
    /// Neuron output giving full excitation, dimensionless. Default 6.2 (twice the free
    /// oscillator's peak output 3.1 at `u0 = 5.5`).
    pub y_ref: f64,
    /// Minimum excitation (and initial activation), dimensionless. Default 0.01.
    pub min: f64,
}

impl Default for ActivationMapping {
    fn default() -> Self {
        ActivationMapping {
            y_ref: 6.2,
            min: 0.01,
        }
    }
}

impl ActivationMapping {
    /// Excitation in `[min, 1]` for neuron output `y` (NaN gives `min`).
    #[inline]
    pub fn excitation(&self, y: f64) -> f64 {
        let e = y / self.y_ref;
        if e.is_nan() {
            self.min
        } else {
            e.clamp(self.min, 1.0)
        }
    }
}
