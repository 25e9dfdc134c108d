//! [`WalkData`], the walk's mutable state (MuJoCo's `mjData` beside the [`Walker`] model):
//! everything that changes during one walk, allocated once in [`WalkData::new`]. Each field says
//! its unit and which stage of [`super::walk_step`] writes it.

use super::gait::{HeelStrike, StepCounter};
use super::ground::Ground;
use super::push::PushRun;
use super::{EndReason, WalkConfig, WalkDivergence, Walker};
use crate::muscle::MuscleState;
use crate::neural::NeuralState;
use crate::state::{SimConfig, SimState};
use crate::terminals::NUM_READABLE_SENSORS;
use crate::timers::StageTimers;

/// Everything that changes during a walk. Create with [`WalkData::new`], advance with
/// [`super::walk_step`], read the outcome with [`WalkData::result`].
#[derive(Clone, Debug)]
pub struct WalkData {
    /// The body state (written by the body stage); starts in the walker's initial posture.
    pub state: SimState,
    /// The oscillators' neuron states and outputs `y` (written by the neural stage).
    pub neurons: NeuralState,
    /// Muscle activations, forces and positive work, J (written by the muscle stage).
    pub muscles: MuscleState,
    /// The sensor vector, ordered as [`Walker::sensor_names`] (written by the sensor stage).
    pub sensors: Vec<f64>,
    /// The flexor feedback `f_{2k}` of each oscillator (written by the feedback stage).
    pub feedback: Vec<f64>,
    /// Generalized forces given to the body, N / N m, length `nv` (written by the muscle and
    /// aid stages).
    pub tau: Vec<f64>,
    /// Per-stage wall-clock time (written by every stage when `Some`; `None`, the default,
    /// reads no clock).
    pub timers: Option<StageTimers>,
    /// Control steps taken (0.5 ms each by default).
    pub(crate) steps_taken: u64,
    /// The time limit in control steps (`seconds / dt`, rounded).
    pub(crate) step_limit: u64,
    /// Heel strikes and counted steps (written by the gait stage).
    pub(crate) counter: StepCounter,
    /// Every heel strike so far (written by the gait stage).
    pub(crate) strikes: Vec<HeelStrike>,
    /// Centre-of-mass x at the start, m.
    pub(crate) x0: f64,
    /// Centre-of-mass x after the last step that did not diverge, m (written by the body stage).
    pub(crate) last_good_x: f64,
    /// Time of the fall, s (written by the gait stage).
    pub(crate) fall_time: Option<f64>,
    /// The upper torso's lean from the vertical over the steps taken (written by the gait
    /// stage).
    pub(crate) lean: Lean,
    /// The balance aid's size integrated over the walk, N m s (written by the aid stage).
    pub(crate) aid_impulse: f64,
    /// Why the walk ended; `None` while it runs.
    pub(crate) end: Option<EndReason>,
    /// False if the walk never started (an invalid configuration): nothing is recorded.
    pub(crate) started: bool,
    /// The pushes, resolved against the body (their phase starts written by the push stage).
    pub(crate) pushes: Vec<PushRun>,
    /// The ground (the configuration's; shown to recorders).
    pub(crate) ground: Ground,
    /// Recorder bookkeeping: time of the next frame due and of the last frame recorded, s.
    pub(crate) next_frame: f64,
    pub(crate) last_frame: f64,
}

impl WalkData {
    /// A walk of `controller` under `cfg`, at its start: the body in the initial posture, neurons
    /// and muscles at rest. An invalid `cfg` gives a walk that has already ended as diverged
    /// (its first [`super::walk_step`] reports that).
    pub fn new(walker: &Walker, cfg: &WalkConfig) -> WalkData {
        let body = walker.body();
        let mut state = SimState::with_config(
            body,
            SimConfig {
                dt: cfg.dt,
                integrator: cfg.integrator,
                step: cfg.ground.step(),
                ..SimConfig::default()
            },
        );
        let mut neurons = NeuralState::new(walker.neural());
        let alternate = walker.initial().alternate;
        if alternate != 0.0 {
            neurons.shift(&crate::oscillators::alternate_indices(), alternate);
        }
        let muscles = MuscleState::new(walker.muscles(), body);
        let invalid = cfg
            .validate_for(body)
            .err()
            .map(|e| EndReason::Diverged(WalkDivergence::InvalidConfig(e)));
        let started = invalid.is_none();
        if started {
            walker.initial_state(&mut state);
        }
        let x0 = state.sensors.com.x;
        let counter = StepCounter::new(cfg.steps.clone(), state.sensors.foot_contact, 0.0);
        WalkData {
            neurons,
            muscles,
            sensors: vec![0.0; NUM_READABLE_SENSORS],
            feedback: vec![0.0; walker.num_oscillators()],
            tau: vec![0.0; body.nv()],
            timers: None,
            steps_taken: 0,
            step_limit: if started {
                (cfg.seconds / cfg.dt).round() as u64
            } else {
                0
            },
            counter,
            strikes: Vec::with_capacity(64),
            x0,
            last_good_x: x0,
            fall_time: None,
            lean: Lean::default(),
            aid_impulse: 0.0,
            end: invalid,
            started,
            pushes: if started {
                PushRun::resolve(&cfg.pushes, body, cfg.dt)
            } else {
                Vec::new()
            },
            ground: cfg.ground,
            next_frame: 0.0,
            last_frame: f64::NEG_INFINITY,
            state,
        }
    }

    /// Simulated time, s.
    pub fn time(&self) -> f64 {
        self.state.time
    }

    /// Why the walk ended, or `None` while it runs.
    pub fn end(&self) -> Option<&EndReason> {
        self.end.as_ref()
    }

    /// Counted steps so far (before the confirmation a fall can take back).
    pub fn steps(&self) -> u32 {
        self.counter.steps
    }

    /// Every heel strike so far, counted or not.
    pub fn heel_strikes(&self) -> &[HeelStrike] {
        &self.strikes
    }

    /// Forward (x) displacement of the centre of mass from the start to the last step that did
    /// not diverge, m.
    pub fn distance(&self) -> f64 {
        self.last_good_x - self.x0
    }

    /// Control steps taken so far.
    pub fn steps_taken(&self) -> u64 {
        self.steps_taken
    }

    /// Time the last push ends, s: 0 without pushes, `None` while a push's start is not known
    /// yet (a phase start before its heel strike).
    pub fn pushes_end(&self, cfg: &WalkConfig) -> Option<f64> {
        let mut end = 0u64;
        for p in &self.pushes {
            end = end.max(p.end_step()?);
        }
        Some(end as f64 * cfg.dt)
    }
}

/// The upper torso's lean from the vertical, rad, after each body step of a walk: its mean
/// and its largest value. Posture, not balance: a walker that stoops at 0.9 rad stays within
/// the default 1 rad tilt rule, but it does not walk like a person.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct Lean {
    sum: f64,
    max: f64,
    n: u64,
}

impl Lean {
    /// Adds one step's lean.
    #[inline]
    pub(crate) fn add(&mut self, tilt: f64) {
        self.sum += tilt;
        self.max = self.max.max(tilt);
        self.n += 1;
    }

    /// Mean lean, rad (0 before the first step).
    pub(crate) fn mean(&self) -> f64 {
        if self.n == 0 {
            0.0
        } else {
            self.sum / self.n as f64
        }
    }

    /// Largest lean, rad (0 before the first step).
    pub(crate) fn max(&self) -> f64 {
        self.max
    }
}
