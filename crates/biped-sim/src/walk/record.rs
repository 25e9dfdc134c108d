//! Observing a walk: the [`Recorder`] trait and the [`Frame`] it is shown.

use super::Walker;
use crate::state::SimState;

/// A simulation observer, called at the start, then every `interval()` seconds, and once more
/// with the final state (unless that was just recorded).
pub trait Recorder {
    /// Seconds between frames; 0 = every step.
    fn interval(&self) -> f64;
    /// Receives one frame.
    fn record(&mut self, frame: &Frame<'_>);
}

/// What a [`Recorder`] sees.
pub struct Frame<'a> {
    /// Simulated time, s.
    pub time: f64,
    /// The walker.
    pub walker: &'a Walker,
    /// The body state.
    pub state: &'a SimState,
    /// The sensor vector (as [`Walker::sensor_names`]).
    pub sensors: &'a [f64],
    /// Muscle activations (as `walker.muscles().muscles`), 0-1.
    pub activations: &'a [f64],
    /// Neuron outputs `y` ([`crate::oscillators::NUM_NEURONS`]).
    pub neurons: &'a [f64],
}

impl<'a> Frame<'a> {
    /// The frame of the state as it is now (its time is the state's).
    pub(crate) fn now(
        walker: &'a Walker,
        state: &'a SimState,
        sensors: &'a [f64],
        activations: &'a [f64],
        neurons: &'a [f64],
    ) -> Frame<'a> {
        Frame {
            time: state.time,
            walker,
            state,
            sensors,
            activations,
            neurons,
        }
    }
}
