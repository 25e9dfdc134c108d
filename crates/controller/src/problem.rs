//! [`WalkProblem`]: the walking GP problem. A group of 12 trees (one feedback network per
//! oscillator) is compiled into a [`TapeFeedback`], the walker is simulated with it, and the
//! walk's measures become a [`gp_core::Evaluation`].
//!
//! The problem is immutable after [`WalkProblem::new`], `Send + Sync` (rayon threads and MPI
//! workers evaluate concurrently through `&self`) and deterministic: the simulation draws no
//! random numbers, so the same group gives the same bits on every call, thread and machine
//! running the same build (tested).

use crate::evolved::{self, EvolvedParam};
use crate::feedback::TapeFeedback;
use crate::mirror::{Symmetry, UnknownSensor};
use biped_sim::{simulate, Recorder, WalkConfig, WalkResult, Walker};
use gp_core::{Evaluation, Group, PrimitiveSet};
use std::borrow::Cow;

/// Why a [`WalkProblem`] could not be built.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum WalkProblemError {
    /// Not one primitive set per oscillator.
    #[error("expected {expected} primitive sets (one per oscillator) but found {found}")]
    WrongNumberOfSets {
        /// Oscillators of the walker.
        expected: usize,
        /// Sets given.
        found: usize,
    },
    /// A primitive set whose variables are not the walker's sensors, in order: trees would read
    /// the wrong sensor.
    #[error("primitive set {position}: variables must be the walker's {expected} sensor names in order (found {found} names{})", first_difference.as_ref().map(|d| format!(", first difference: {d}")).unwrap_or_default())]
    SensorMismatch {
        /// Position of the set.
        position: usize,
        /// Number of walker sensors.
        expected: usize,
        /// Number of variables of the set.
        found: usize,
        /// The first differing name pair, if the lengths allow one.
        first_difference: Option<String>,
    },
    /// The walk configuration failed its validation.
    #[error("walk configuration: {0}")]
    Config(biped_sim::walk::ConfigError),
    /// An evolved parameter that cannot be evolved ([`evolved::check`]).
    #[error("evolved parameter {0}")]
    EvolvedParam(String),
}

/// The walking problem: walker, walk configuration and the primitive set of each position.
#[derive(Clone, Debug)]
pub struct WalkProblem {
    walker: Walker,
    cfg: WalkConfig,
    prims: Vec<PrimitiveSet>,
    diverged_last: bool,
    symmetry: Option<Symmetry>,
    /// Fitness cases after case 0 (the walker and configuration above): each its own walker
    /// (e.g. another start speed) and walk configuration (e.g. other pushes).
    cases: Vec<(Walker, WalkConfig)>,
    /// A balance aid that fades as the horizon grows ([`WalkProblem::with_horizon_assist`]).
    horizon_assist: Option<HorizonAssist>,
    /// Walker parameters evolved as genes, the group's first positions
    /// ([`WalkProblem::with_evolved_params`]).
    genes: Vec<EvolvedParam>,
}

/// A balance aid for the growing horizon (`[problem.horizon] assist`): a walk at horizon `h`
/// gets `assist` scaled by `(T - h) / (T - start)` (clamped to 0-1; `T` the walk's full
/// length), so the aid is full at the first horizon, shrinks as the walkers earn longer walks,
/// and is gone once they walk the full length: the search finds lateral balance a step at a
/// time (the tuner's aided stages, inside a run), and the run's walkers at full length are
/// unaided. A walk without a horizon is a full-length walk (no aid).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HorizonAssist {
    /// The aid at the first horizon.
    pub assist: biped_sim::walk::Assist,
    /// The first horizon, s.
    pub start: f64,
}

impl HorizonAssist {
    /// The fraction of the aid a walk at horizon `h` (s) of a `seconds` s walk gets.
    pub fn fraction(&self, h: Option<f64>, seconds: f64) -> f64 {
        let h = h.unwrap_or(seconds).min(seconds);
        if seconds > self.start {
            ((seconds - h) / (seconds - self.start)).clamp(0.0, 1.0)
        } else {
            0.0
        }
    }
}

/// The walk configuration `base` at horizon `h`: time limit cut to `h` (when shorter) and the
/// fading aid, if any, at its fraction. The one place a walk at a horizon is configured
/// ([`WalkProblem::evaluate_case`], [`WalkProblem::walk_config_at`]).
fn config_at(aid: Option<&HorizonAssist>, base: &WalkConfig, h: Option<f64>) -> WalkConfig {
    let mut c = base.clone();
    if let Some(h) = h.filter(|&h| h < base.seconds) {
        c.seconds = h;
    }
    if let Some(a) = aid {
        c.assist = a.assist.scaled(a.fraction(h, base.seconds));
    }
    c
}

impl WalkProblem {
    /// A problem over `controller` with `cfg`; `prims[k]` is the primitive set of position `k`
    /// (oscillator `k`), whose variables must be `walker.terminal_names()` (or all of
    /// `walker.sensor_names()`) in order.
    pub fn new(
        walker: Walker,
        cfg: WalkConfig,
        prims: Vec<PrimitiveSet>,
    ) -> Result<Self, WalkProblemError> {
        cfg.validate().map_err(WalkProblemError::Config)?;
        let expected = walker.num_oscillators();
        if prims.len() != expected {
            return Err(WalkProblemError::WrongNumberOfSets {
                expected,
                found: prims.len(),
            });
        }
        // The GP terminals, or every readable sensor (`with_trunk_terminals`): either way a
        // variable index means the same slot of the sensor vector.
        let sensors = walker.terminal_names();
        let all = walker.sensor_names();
        for (position, p) in prims.iter().enumerate() {
            if p.var_names.as_slice() != sensors && p.var_names.as_slice() != all {
                let first_difference = sensors
                    .iter()
                    .zip(p.var_names.iter())
                    .find(|(a, b)| a != b)
                    .map(|(a, b)| format!("sensor `{a}`, variable `{b}`"));
                return Err(WalkProblemError::SensorMismatch {
                    position,
                    expected: sensors.len(),
                    found: p.var_names.len(),
                    first_difference,
                });
            }
        }
        Ok(WalkProblem {
            walker,
            cfg,
            prims,
            diverged_last: true,
            symmetry: None,
            cases: Vec::new(),
            horizon_assist: None,
            genes: Vec::new(),
        })
    }

    /// The paper's primitive sets (Table 3) for `controller`: at each of its oscillators the
    /// functions `+ - * H K` and every sensor plus an ephemeral random constant drawn from
    /// `erc_range`, all terminals weighted equally. The sets share one name list.
    ///
    /// The variables are the walker's GP terminals (`Walker::terminal_names`, the paper's
    /// Table 3 set), so the trunk's `r5` is not among them;
    /// [`WalkProblem::with_trunk_terminals`]'s sets have it.
    pub fn paper_primitives(walker: &Walker, erc_range: (f64, f64)) -> Vec<PrimitiveSet> {
        let set = PrimitiveSet::new(
            walker.terminal_names().to_vec(),
            PrimitiveSet::paper_functions(),
            Some(erc_range),
        );
        vec![set; walker.num_oscillators()]
    }

    /// [`WalkProblem::paper_primitives`] over every sensor a controller can read
    /// (`Walker::sensor_names`): the GP terminals and the trunk's world orientation `r5`, the
    /// paper's `r_5`, drawn as often as any sensor.
    pub fn with_trunk_terminals(walker: &Walker, erc_range: (f64, f64)) -> Vec<PrimitiveSet> {
        let set = PrimitiveSet::new(
            walker.sensor_names().to_vec(),
            PrimitiveSet::paper_functions(),
            Some(erc_range),
        );
        vec![set; walker.num_oscillators()]
    }

    /// The primitive set of each oscillator.
    pub fn primitive_sets(&self) -> &[PrimitiveSet] {
        &self.prims
    }

    /// Evolve symmetric groups (`problem.symmetric`): a group holds one tree per mirror pair
    /// and per central oscillator ([`Symmetry`]), and every walk uses its expansion to all
    /// oscillators' networks.
    pub fn with_symmetry(mut self) -> Result<WalkProblem, UnknownSensor> {
        self.symmetry = Some(Symmetry::new(&self.prims[0].var_names)?);
        Ok(self)
    }

    /// The symmetry, when groups are symmetric.
    pub fn symmetry(&self) -> Option<&Symmetry> {
        self.symmetry.as_ref()
    }

    /// Add fitness cases after case 0 (lexicase selection over cases): case `c >= 1` walks
    /// `cases[c - 1]`'s walker with its configuration. Each configuration is validated.
    pub fn with_cases(
        mut self,
        cases: Vec<(Walker, WalkConfig)>,
    ) -> Result<WalkProblem, WalkProblemError> {
        for (_, cfg) in &cases {
            cfg.validate().map_err(WalkProblemError::Config)?;
        }
        self.cases = cases;
        Ok(self)
    }

    /// Number of fitness cases (1 + the extra ones).
    pub fn num_cases(&self) -> usize {
        1 + self.cases.len()
    }

    /// Evolve walker parameters as genes ([`crate::evolved`]): each is one more group
    /// position, before the networks' positions, and every walk (on every fitness case) uses
    /// the walker with the group's values. Checked by [`evolved::check`].
    pub fn with_evolved_params(
        mut self,
        genes: Vec<EvolvedParam>,
    ) -> Result<WalkProblem, WalkProblemError> {
        evolved::check(&self.walker, &genes).map_err(WalkProblemError::EvolvedParam)?;
        self.genes = genes;
        Ok(self)
    }

    /// The evolved parameters, in position order.
    pub fn evolved_params(&self) -> &[EvolvedParam] {
        &self.genes
    }

    /// The primitive set of each group position the GP evolves: one per evolved parameter
    /// ([`evolved::gene_set`]) first, then one per oscillator, or one per evolved position of
    /// a symmetric group.
    pub fn gp_primitive_sets(&self) -> Vec<PrimitiveSet> {
        let names = self.prims[0].var_names.clone();
        let mut out: Vec<PrimitiveSet> = self
            .genes
            .iter()
            .map(|_| evolved::gene_set(names.clone()))
            .collect();
        match &self.symmetry {
            Some(s) => out.extend(s.positions_of(&self.prims)),
            None => out.extend(self.prims.iter().cloned()),
        }
        out
    }

    /// Every oscillator's network of `group`: the group's trees after its genes, or a
    /// symmetric group's expansion ([`Symmetry::expand`]). What the walk runs and what a
    /// controller file of the group holds.
    pub fn networks(&self, group: &Group) -> Vec<gp_core::Tree> {
        let trees = group.trees.get(self.genes.len()..).unwrap_or(&[]);
        match &self.symmetry {
            Some(s) if trees.len() == s.positions() => s.expand(trees),
            _ => trees.to_vec(),
        }
    }

    /// The values of `group`'s evolved parameters ([`EvolvedParam::value`]), in order; empty
    /// without them.
    pub fn evolved_values(&self, group: &Group) -> Vec<f64> {
        let n = self.prims[0].num_vars();
        self.genes
            .iter()
            .zip(&group.trees)
            .map(|(g, t)| g.value(evolved::gene_constant(t, n)))
            .collect()
    }

    /// `walker` with the genes' `values` set ([`WalkProblem::evolved_values`]; the walker
    /// itself without genes).
    fn walker_with<'a>(
        &self,
        walker: &'a Walker,
        values: &[f64],
    ) -> Result<Cow<'a, Walker>, String> {
        if self.genes.is_empty() {
            return Ok(Cow::Borrowed(walker));
        }
        evolved::apply(walker, &self.genes, values).map(Cow::Owned)
    }

    /// The tail parameters of the walker `group` walks (case 0), its genes' values set: what
    /// `best.ctl` writes so that the file walks as the run scored it.
    pub fn params_for(&self, group: &Group) -> crate::params::Params {
        let mut p = crate::params::Params::of(&self.walker);
        // The values were checked against this walker's parameters when the problem was built.
        evolved::set_all(&mut p, &self.genes, &self.evolved_values(group))
            .expect("checked gene paths");
        p
    }

    /// The walker.
    pub fn walker(&self) -> &Walker {
        &self.walker
    }

    /// The walk configuration.
    pub fn config(&self) -> &WalkConfig {
        &self.cfg
    }

    /// Whether a walk that diverged gets NaN fitness, which ranks below every walk that did not
    /// diverge whatever the objective (default true: search exploits any simulator artefact, so
    /// a divergence must never pay).
    pub fn with_diverged_last(mut self, on: bool) -> WalkProblem {
        self.diverged_last = on;
        self
    }

    /// Walks at a horizon get a fading balance aid ([`HorizonAssist`]), on every fitness case.
    /// The configuration's own `assist` must be off (the fading aid replaces it).
    pub fn with_horizon_assist(
        mut self,
        aid: Option<HorizonAssist>,
    ) -> Result<WalkProblem, WalkProblemError> {
        if let Some(a) = &aid {
            let own = std::iter::once(&self.cfg).chain(self.cases.iter().map(|(_, c)| c));
            if own.into_iter().any(|c| c.assist.is_on()) {
                return Err(WalkProblemError::Config(biped_sim::walk::ConfigError {
                    field: "assist".into(),
                    problem: "a fading balance aid (the horizon's) replaces the walk's own; \
                              turn the walk's assist off"
                        .into(),
                }));
            }
            let probe = WalkConfig {
                assist: a.assist,
                ..self.cfg.clone()
            };
            probe.validate().map_err(WalkProblemError::Config)?;
        }
        self.horizon_assist = aid;
        Ok(self)
    }

    /// The walk configuration of case 0 at `horizon`, as [`WalkProblem::evaluate_at`] walks it
    /// (cut to the horizon, the fading aid at its fraction): what `best.ctl` records, so the
    /// file walks as the run scored it.
    pub fn walk_config_at(&self, horizon: Option<f64>) -> WalkConfig {
        config_at(self.horizon_assist.as_ref(), &self.cfg, horizon)
    }

    /// Simulate the walker driven by `group`, optionally recording frames.
    ///
    /// A group that does not fit (not one tree per oscillator, or a tree reading a sensor the
    /// walker lacks) makes the feedback fail on the first step; the simulator ends the walk and
    /// says so in [`WalkResult::end`].
    ///
    /// With evolved parameters, a group whose values do not build a walker (never, for genes
    /// that passed [`evolved::check`]: each range's ends build one) walks the problem's walker.
    pub fn simulate_group(&self, group: &Group, recorder: Option<&mut dyn Recorder>) -> WalkResult {
        let mut fb = TapeFeedback::new(&self.networks(group));
        let walker = self
            .walker_with(&self.walker, &self.evolved_values(group))
            .unwrap_or(Cow::Borrowed(&self.walker));
        simulate(&walker, &self.cfg, &mut fb, recorder)
    }

    /// Evaluate `group`: fitness is the walk's fitness (the paper's `10 x distance + 100 x
    /// steps` with the configured weights); success means at least `stop_after_steps` steps
    /// (never, when that is 0); the scores are the walk's measures, see [`scores`].
    pub fn evaluate(&self, group: &Group) -> Evaluation {
        self.evaluate_at(group, None)
    }

    /// [`WalkProblem::evaluate`] with the walk's time limit cut to `horizon` seconds when that
    /// is shorter than the configured one (the engine's growing horizon, [`gp_core::Batch`]).
    /// A diverged walk gets NaN fitness (see [`WalkProblem::with_diverged_last`]).
    pub fn evaluate_at(&self, group: &Group, horizon: Option<f64>) -> Evaluation {
        self.evaluate_case(group, horizon, 0)
    }

    /// [`WalkProblem::evaluate_at`] on fitness case `case` (0 = the walker and configuration
    /// the problem was built with, `c` = the `c`-th of [`WalkProblem::with_cases`]; a case
    /// beyond them is case 0).
    pub fn evaluate_case(&self, group: &Group, horizon: Option<f64>, case: u32) -> Evaluation {
        let (walker, base) = match (case as usize)
            .checked_sub(1)
            .and_then(|c| self.cases.get(c))
        {
            Some((w, c)) => (w, c),
            None => (&self.walker, &self.cfg),
        };
        // A configuration of its own only when the horizon cuts the walk or sets its aid.
        let cut;
        let cfg = if self.horizon_assist.is_some() || horizon.is_some_and(|h| h < base.seconds) {
            cut = config_at(self.horizon_assist.as_ref(), base, horizon);
            &cut
        } else {
            base
        };
        // A group whose genes do not build a walker ranks last (not reachable through
        // `evolved::check`'s ranges, but a fitness, not a panic, if it were).
        let values = self.evolved_values(group);
        let walker = match self.walker_with(walker, &values) {
            Ok(w) => w,
            Err(_) => return Evaluation::new(f64::NAN),
        };
        let r = simulate(
            &walker,
            cfg,
            &mut TapeFeedback::new(&self.networks(group)),
            None,
        );
        let success = base.stop_after_steps > 0 && r.steps >= base.stop_after_steps;
        let fitness = ranked_fitness(&r, self.diverged_last);
        let mut e = Evaluation::new(fitness).with_success(success);
        for (name, value) in scores(&r) {
            e = e.with_score(name, value);
        }
        if let Some(a) = &self.horizon_assist {
            let f = a.fraction(horizon, base.seconds);
            if f > 0.0 {
                e = e.with_score(biped_sim::walk::score::AIDED, f);
                e = e.with_score(biped_sim::walk::score::AID_IMPULSE, r.aid_impulse);
            }
        }
        for (g, &v) in self.genes.iter().zip(&values) {
            e = e.with_score(&g.score_name(), v);
        }
        e
    }
}

/// Which of `controller`'s sensors read 0 whatever the motion (in `sensor_names` order): a
/// relative-angle axis without a DOF on this body (e.g. `r8x`, the knee's roll, on both bodies;
/// `r7x`, hip adduction, on the planar body) and its rate, and on the planar body (no motion
/// out of the sagittal plane) every lateral measure: the roll and yaw of the pelvis (`r1x`,
/// `r1z`), the trunk (`r5x`, `r5z`) and the thighs (`ax_*`, `az_*`), their rates, and the
/// sideways centre of mass `gy`, `dgy`. Terminals that can never carry information; with
/// `problem.exclude_constant_sensors` the GP does not draw them.
pub fn constant_sensors(walker: &Walker) -> Vec<bool> {
    use biped_sim::terminals::{Axis, Sensor, JOINTS};
    let body = walker.body();
    let planar = body.root == biped_sim::model::RootKind::Planar;
    walker
        .sensor_names()
        .iter()
        .map(|name| match Sensor::parse(name) {
            Some(Sensor::Thigh { axis, .. }) => planar && axis.is_lateral(),
            Some(Sensor::Com { axis, .. }) => planar && axis == Axis::Y,
            Some(Sensor::Joint {
                index: 1 | 5, axis, ..
            }) => planar && axis.is_lateral(),
            Some(Sensor::Joint { index, axis, .. }) => JOINTS
                .iter()
                .find(|(i, _, _)| *i == index)
                .is_some_and(|(_, _, dofs)| {
                    let dof = dofs[axis.index()];
                    dof.is_empty() || body.dof_index(dof).is_none()
                }),
            Some(Sensor::Neuron(_) | Sensor::Contact { .. }) | None => false,
        })
        .collect()
}

/// The fitness the GP ranks a walk by: the walk's own, or NaN (below every number) for a walk
/// that diverged when `diverged_last` is on, whatever the objective would have paid for it.
pub fn ranked_fitness(r: &WalkResult, diverged_last: bool) -> f64 {
    if r.diverged && diverged_last {
        f64::NAN
    } else {
        r.fitness
    }
}

/// The measures of a walk as named numbers, in a fixed order: `distance` (m), `steps`,
/// `forward_steps` (the forward-step credit), `time`
/// (s simulated), `fell` (0 or 1), `speed` (m/s), `cadence` (steps/min), `stride_length` (m),
/// `stride_period` (s), `step_width` (m), `energy` (J), `diverged` (0 or 1), and
/// `time_to_fall` (s) only when it fell.
pub fn scores(r: &WalkResult) -> Vec<(&'static str, f64)> {
    use biped_sim::walk::score;
    let mut v = vec![
        (score::DISTANCE, r.distance),
        (score::STEPS, f64::from(r.steps)),
        (score::FORWARD_STEPS, r.forward_steps),
        (score::TIME, r.time),
        (score::FELL, if r.fell { 1.0 } else { 0.0 }),
        (score::SPEED, r.speed),
        (score::CADENCE, r.cadence),
        (score::STRIDE_LENGTH, r.stride_length),
        (score::STRIDE_PERIOD, r.stride_period),
        (score::STEP_WIDTH, r.step_width),
        (score::ENERGY, r.energy),
        (score::DIVERGED, if r.diverged { 1.0 } else { 0.0 }),
    ];
    if let Some(t) = r.time_to_fall {
        v.push((score::TIME_TO_FALL, t));
    }
    v
}
