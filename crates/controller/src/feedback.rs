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
///
/// With the cargo feature `jit` (on by default in `evobiped`), a walk that has run
/// [`gp_core::jit::NATIVE_AFTER_CALLS`] steps compiles its networks to native code and goes on
/// with that ([`gp_core::tape::Kernel::Native`], about three times faster per step for large
/// groups). A walk that falls before never pays the compile time; one that lasts pays at most
/// what it had spent on the batched kernel so far. The outputs are the same either way (a NaN
/// output may carry another NaN's payload bits, which nothing reads: the oscillators' sigmoid
/// maps every NaN to 0), so the switch cannot change a walk.
#[derive(Clone, Debug)]
pub struct TapeFeedback {
    tape: GroupTape,
    scratch: TapeScratch,
    #[cfg(feature = "jit")]
    upgrade: Option<Upgrade>,
}

/// The networks to compile natively once the walk has lasted long enough, and the steps so far.
#[cfg(feature = "jit")]
#[derive(Clone, Debug)]
struct Upgrade {
    networks: Vec<Tree>,
    calls: usize,
}

impl TapeFeedback {
    /// Compile `networks` (network `k` drives oscillator `k`). Costs about 30 ns per node once.
    pub fn new<T: Borrow<Tree>>(networks: &[T]) -> TapeFeedback {
        let tape = GroupTape::compile(networks);
        // Sized up front so that even the first step does not allocate.
        let scratch = TapeScratch::for_tape(&tape);
        TapeFeedback {
            #[cfg(feature = "jit")]
            upgrade: (!tape.is_empty()).then(|| Upgrade {
                networks: networks.iter().map(|t| t.borrow().clone()).collect(),
                calls: 0,
            }),
            tape,
            scratch,
        }
    }

    /// The compiled tape (for its size: [`GroupTape::len`] function nodes per step; its
    /// [`GroupTape::kernel`] says whether the walk has switched to native code).
    pub fn tape(&self) -> &GroupTape {
        &self.tape
    }

    /// Switch to native code once the walk has lasted long enough (type doc).
    #[cfg(feature = "jit")]
    fn count_call(&mut self) {
        if let Some(up) = &mut self.upgrade {
            up.calls += 1;
            if up.calls >= gp_core::jit::NATIVE_AFTER_CALLS {
                let native = GroupTape::compile_with(&up.networks, gp_core::tape::Kernel::Native);
                // Where the host has no native backend the tape stays batched.
                if native.kernel() == gp_core::tape::Kernel::Native {
                    self.tape = native;
                }
                self.upgrade = None;
            }
        }
    }
}

impl Feedback for TapeFeedback {
    fn feedback(&mut self, sensors: &[f64], out: &mut [f64]) -> Result<(), FeedbackError> {
        #[cfg(feature = "jit")]
        self.count_call();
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
