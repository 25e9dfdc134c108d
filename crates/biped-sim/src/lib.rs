//! # biped-sim: the 3D 12-segment human body
//!
//! Reduced-coordinate rigid-body dynamics, ground contact and passive joint structures of the
//! paper's walker. This crate knows nothing of genetic programming or MPI.
//!
//! ## Public API
//! - Model (immutable): [`BodyModel::default_3d`] (the paper's body, 29 DOF, embedded
//!   `models/body3d.toml`), [`BodyModel::planar`] (sagittal variant, 14 DOF),
//!   [`BodyModel::from_toml_str`]`(src, origin_name)`, [`BodyModel::from_toml_file`]`(path)`;
//!   errors are [`ModelError`] naming file, field and reason. The DOF table is in [`model`].
//! - State (mutable): [`SimState::new`]`(&model)` (upright, feet on the ground, at rest),
//!   [`SimState::with_config`], [`SimConfig`] (dt 0.5 ms, [`Integrator`], contact/passive
//!   switches, timers, divergence limits).
//! - Step: [`step`]`(&model, &mut state, &tau) -> StepOutcome` with `tau` the generalized forces
//!   (length `model.nv()`); [`StepOutcome::Diverged`] reports NaN, energy blow-up or sinking.
//! - Outputs after each step: `state.xpos`/`state.xrot` (segment poses), `state.sensors`
//!   ([`Sensors`]: joint angles and rates, absolute segment angles and angular velocities, foot
//!   contact flags and forces, ground reaction force, COM position and velocity),
//!   `state.contacts`; [`energy`] and [`momentum`] for tests.
//! - MuJoCo cross-check: [`to_mjcf`]`(&model) -> String`,
//!   [`forward_mujoco_convention`]`(&model, qpos, qvel, qfrc, ForwardOptions) -> Result<Vec<f64>,
//!   ForwardError>`, and [`forward_batch_json`] (JSON lines in, qacc JSON lines out);
//!   [`qpos_names`], the export's qpos columns.
//! - Motion export for animation tools: [`BvhSkeleton`] (BVH hierarchy from the body, one
//!   MOTION line per qpos; Y-up, cm, conventions in [`bvh`]).
//! - Speed: [`bench_standing`]`(&model, steps) -> BenchReport`.
//! - Test/baseline controller: [`PostureController`] (joint PD to the reference posture, optional
//!   ankle COM feedback).
//!
//! - Walking evaluation ([`walk`]): [`Walker::default_3d`] / [`Walker::planar`] (the model:
//!   body + the 32-muscle [`Musculature`] + the 12-oscillator [`NeuralModel`] +
//!   [`InitialPosture`], immutable), [`WalkData`] (the data: everything a walk changes),
//!   [`walk_step`]`(&walker, &cfg, &mut data, &mut dyn Feedback) -> StepStatus` (one control
//!   step, the public way to step a walk yourself) and [`WalkData::result`];
//!   [`simulate`]`(&walker, &WalkConfig, &mut dyn Feedback, Option<&mut dyn Recorder>) ->
//!   WalkResult` is the loop over them (fitness, distance, steps, gait measures, typed
//!   [`EndReason`]); [`bench_walk`]. Oscillator table in [`walk`], muscle table in [`muscle`],
//!   sensor (GP terminal) table in [`terminals`] ([`sensor_table`]).
//!
//! ## Pipeline (one file per stage, see [`step`])
//! kinematics -> contact -> passive -> dynamics (ABA) -> integrate -> kinematics + sensors.
//! A walking step wraps it: sensors (the sensor vector) -> feedback -> neural -> muscles -> aid
//! and pushes ([`external`]: a force on a segment as `J^T F`) -> body step -> gait checks (see [`walk`]); both are timed with one [`Stage`] enum.

pub mod bench;
pub mod bvh;
pub mod contact;
pub mod dynamics;
pub mod exact;
pub mod external;
pub mod integrate;
pub mod kinematics;
pub mod mjcf;
pub mod model;
pub mod muscle;
pub mod neural;
pub mod objective;
pub mod oscillators;
pub mod passive;
pub mod posture;
pub mod schedule;
pub mod sensors;
pub mod sim;
pub mod spatial;
pub mod state;
pub mod terminals;
pub mod timers;
pub mod walk;

pub use bench::{bench_standing, bench_walk, BenchReport, WalkBenchReport};
pub use bvh::{BvhError, BvhSkeleton};
pub use mjcf::{
    forward_batch_json, forward_mujoco_convention, qpos_names, to_mjcf, ForwardError,
    ForwardOptions,
};
pub use model::{
    BodyKind, BodyModel, ContactParams, Dof, DofKind, ModelError, PassiveParams, RootKind, Segment,
    Side,
};
pub use muscle::{MuscleState, Musculature, ResolvedMusculature};
pub use neural::{NeuralModel, NeuralState};
pub use objective::{ForwardWeights, Objective};
pub use posture::PostureController;
pub use sensors::{energy, momentum, Energy};
pub use sim::{forward, step, Divergence, StepOutcome};
pub use state::{ContactState, Integrator, Sensors, SimConfig, SimState};
pub use terminals::{sensor_table, Sensor, SensorInfo};
pub use timers::{Stage, StageTimers};
pub use walk::{
    simulate, walk_step, EndReason, FallRules, Feedback, FeedbackError, FitnessWeights, Frame,
    InitialPosture, Recorder, StepRules, StepStatus, WalkConfig, WalkData, WalkResult, Walker,
    WalkerError, ZeroFeedback,
};
