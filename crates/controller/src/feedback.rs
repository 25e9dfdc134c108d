//! [`TapeFeedback`]: a group of 12 feedback networks compiled into one
//! [`gp_core::tape::GroupTape`], as the simulator's [`Feedback`].
//!
//! The simulator calls [`Feedback::feedback`] once per 0.5 ms step with the sensor vector (in
//! the order of `Walker::sensor_names`) and takes one output per oscillator, the paper's
//! `f_{2k}` (the oscillator applies `-f_{2k}` to its extensor neuron itself). The tape and its
//! scratch are built once in [`TapeFeedback::new`], so a step allocates nothing; the outputs are
//! bit-identical to evaluating each tree with [`Tree::eval`] (tape invariant, tested here too).
//!
//! Non-finite outputs are passed on unchanged: what a NaN or an infinite feedback means is the
//! simulator's decision, not this crate's. Today biped-sim's `neural::Sigmoid::apply` maps
//! `sig(NaN) = 0`, so a NaN network output acts as no feedback for that step, and
//! `sig(+-inf) = +-range`; the walk goes on either way. `tests/it/problem.rs`
//! (`nan_feedback_acts_as_no_feedback`) pins this, so a change there is noticed here.

use biped_sim::walk::FeedbackError;
use biped_sim::Feedback;
use gp_core::tape::{GroupTape, TapeScratch};
use gp_core::Tree;
use std::borrow::Borrow;

/// A compiled group of feedback networks with its own scratch memory.
#[derive(Clone, Debug)]
pub struct TapeFeedback {
    tape: GroupTape,
    scratch: TapeScratch,
}

impl TapeFeedback {
    /// Compile `networks` (network `k` drives oscillator `k`). Costs about 30 ns per node once.
    pub fn new<T: Borrow<Tree>>(networks: &[T]) -> TapeFeedback {
        let tape = GroupTape::compile(networks);
        // Sized up front so that even the first step does not allocate.
        let scratch = TapeScratch::for_tape(&tape);
        TapeFeedback { tape, scratch }
    }

    /// The compiled tape (for its size: [`GroupTape::len`] function nodes per step).
    pub fn tape(&self) -> &GroupTape {
        &self.tape
    }
}

impl Feedback for TapeFeedback {
    fn feedback(&mut self, sensors: &[f64], out: &mut [f64]) -> Result<(), FeedbackError> {
        // A short sensor vector (a tree reading a sensor this walker does not have) or a group
        // of the wrong size is reported, not a panic: the simulator ends the walk with it.
        self.tape
            .eval(sensors, out, &mut self.scratch)
            .map_err(|e| FeedbackError(format!("feedback networks: {e}")))
    }

    fn sensors_read(&self) -> usize {
        self.tape.num_inputs()
    }
}
