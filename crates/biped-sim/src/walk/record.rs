//! Observing a walk: the [`Recorder`] trait and the [`Frame`] it is shown.

use super::ground::Ground;
use super::push::PushRun;
use super::{WalkData, Walker};
use crate::state::SimState;
use nalgebra::Vector3;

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
    /// The ground the walk is on (on a slope the state's coordinates are the slope's frame,
    /// [`super::ground`]).
    pub ground: Ground,
    /// The walk's pushes, their phase starts resolved as far as the heel strikes allow.
    pushes: &'a [PushRun],
    /// The control step (0-based) that starts at this frame.
    step: u64,
}

impl<'a> Frame<'a> {
    /// The frame of the walk as it is now (its time is the state's), before control step `step`
    /// (0-based).
    pub(crate) fn now(walker: &'a Walker, data: &'a WalkData, step: u64) -> Frame<'a> {
        Frame {
            time: data.state.time,
            walker,
            state: &data.state,
            sensors: &data.sensors,
            activations: &data.muscles.activation,
            neurons: &data.neurons.y,
            ground: data.ground,
            pushes: &data.pushes,
            step,
        }
    }

    /// The walk's pushes in configuration order (`[[walk.pushes]]`), each as the pushed
    /// segment's index and the force acting on its centre of mass over the control step that
    /// starts at this frame, N, world (the slope's frame on a slope): zero before the push
    /// starts and after it ends. Empty for a walk without pushes.
    pub fn push_forces(&self) -> impl ExactSizeIterator<Item = (usize, Vector3<f64>)> + 'a {
        let step = self.step;
        self.pushes
            .iter()
            .map(move |p| (p.segment(), p.force_in(step)))
    }
}
