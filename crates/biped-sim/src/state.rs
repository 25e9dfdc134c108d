//! The mutable simulation state ([`SimState`]) and its configuration ([`SimConfig`]).
//!
//! All buffers are allocated once in [`SimState::new`]; stepping never allocates. Each field
//! says its unit, its shape and which stage writes it.

use crate::model::{BodyModel, RootKind};
use crate::schedule::Schedule;
use crate::timers::StageTimers;
use nalgebra::{Matrix3, Matrix6, Vector3, Vector6};

/// Time integration scheme (in files: `"euler"`, `"rk4"`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
pub enum Integrator {
    /// Semi-implicit (symplectic) Euler: `v += dt a(q, v); q += dt v`. First order, one force
    /// evaluation per step. The default.
    #[default]
    #[serde(rename = "euler")]
    #[cfg_attr(feature = "clap", value(name = "euler"))]
    SemiImplicitEuler,
    /// Classical fourth-order Runge-Kutta, four force evaluations per step.
    #[serde(rename = "rk4")]
    #[cfg_attr(feature = "clap", value(name = "rk4"))]
    Rk4,
}

impl Integrator {
    /// Whether this is the default (semi-implicit Euler).
    pub fn is_default(&self) -> bool {
        *self == Integrator::default()
    }
}

/// Run-time options of a simulation (not part of the body description).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SimConfig {
    /// Time step, s. Default 0.0005.
    pub dt: f64,
    /// Integrator. Default [`Integrator::SemiImplicitEuler`].
    pub integrator: Integrator,
    /// Ground contact forces on. Default true.
    pub contact: bool,
    /// Passive joint moments on. Default true.
    pub passive: bool,
    /// Per-stage timers on (reads the clock around each stage). Default false.
    pub timers: bool,
    /// Kinetic energy above which a step counts as diverged, J. Default 1e5.
    pub max_kinetic_energy: f64,
    /// Largest magnitude of any generalized velocity (rad/s or m/s) after a step before the
    /// step counts as diverged. Default 1e3: no body segment turns at a thousand radians per
    /// second, while a single step under a huge (but finite) torque can reach any speed before
    /// the one-step-behind energy check sees it.
    pub max_speed: f64,
    /// Contact-point depth below the ground at which a step counts as diverged (body fell
    /// through the ground), m; checked only with contact on. Default 0.1.
    pub max_penetration: f64,
    /// A step in the ground ([`crate::contact::GroundStep`]); `None`, the default, is the flat
    /// plane z = 0.
    pub step: Option<crate::contact::GroundStep>,
}

impl Default for SimConfig {
    fn default() -> Self {
        SimConfig {
            dt: 0.0005,
            integrator: Integrator::SemiImplicitEuler,
            contact: true,
            passive: true,
            timers: false,
            max_kinetic_energy: 1e5,
            max_speed: 1e3,
            max_penetration: 0.1,
            step: None,
        }
    }
}

/// State of one contact point (written by the contact stage).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ContactState {
    /// World position, m.
    pub pos: Vector3<f64>,
    /// World velocity, m/s.
    pub vel: Vector3<f64>,
    /// Ground reaction force on the body at this point, N, world.
    pub force: Vector3<f64>,
    /// True if the point is below the ground (in contact).
    pub active: bool,
    /// Remembered ground anchor (x, y in m; z unused = 0) while in contact.
    pub anchor: Vector3<f64>,
    /// True while `anchor` is valid (the point has stayed in contact since it landed).
    pub anchored: bool,
    /// With a ground step: the point is inside the upper level's block pressing on its riser
    /// (it entered through the riser face; [`crate::contact`]), as of the last committed step.
    pub on_riser: bool,
    /// With a ground step: the point is inside the upper level's block (committed).
    pub in_block: bool,
}

/// Outputs computed at the end of each step for the state after the step (the future GP's
/// sensors). Contact forces and flags are those applied during the step just taken.
#[derive(Debug, Clone, PartialEq)]
pub struct Sensors {
    /// Joint DOF angles (relative, per axis), rad (m for slides), length `model.dofs.len()`.
    pub joint_angle: Vec<f64>,
    /// Joint DOF rates, rad/s (m/s), length `model.dofs.len()`.
    pub joint_velocity: Vec<f64>,
    /// Absolute segment angular velocity, rad/s, world axes, one per segment.
    pub segment_angular_velocity: Vec<Vector3<f64>>,
    /// Per side (0 right, 1 left): any contact point of that foot on the ground.
    pub foot_contact: [bool; 2],
    /// Per side: total ground reaction force on that foot, N, world.
    pub foot_force: [Vector3<f64>; 2],
    /// Total ground reaction force, N, world.
    pub grf: Vector3<f64>,
    /// Centre of mass of the whole body, m, world.
    pub com: Vector3<f64>,
    /// Velocity of the centre of mass, m/s, world.
    pub com_velocity: Vector3<f64>,
}

/// Everything that changes during a simulation. Create with [`SimState::new`].
#[derive(Debug, Clone)]
pub struct SimState {
    /// Run-time options.
    pub config: SimConfig,
    /// Simulated time, s (written by integrate).
    pub time: f64,
    /// Generalized positions, length `model.nq()`; free root `[x y z qw qx qy qz]` (m, unit
    /// quaternion) then joint angles (rad) (written by integrate).
    pub qpos: Vec<f64>,
    /// Generalized velocities, length `model.nv()`; free root linear velocity of the root frame
    /// origin (m/s, world) and angular velocity (rad/s, root frame), then joint rates (rad/s)
    /// (written by integrate).
    pub qvel: Vec<f64>,
    /// Generalized accelerations of the last force evaluation, length `nv` (written by dynamics).
    pub qacc: Vec<f64>,
    /// Applied generalized forces of the last step (the torques given to `step`), N m / N,
    /// length `nv` (written by step).
    pub qfrc_applied: Vec<f64>,
    /// Passive generalized forces (ligaments, damping), length `nv` (written by passive).
    pub qfrc_passive: Vec<f64>,
    /// Damping of the applied forces per joint DOF, N m s/rad (or N s/m), length = joint DOFs:
    /// `-d tau_j / d qdot_j` of the torques the caller passes to [`crate::step`] (the muscles'
    /// force-velocity damping). Set by the caller with the torques (zero unless set); the step
    /// treats it, with the passive damping, linearly implicitly (see [`crate::dynamics::aba`]).
    pub dof_damping: Vec<f64>,
    /// Passive damping per joint DOF, `-d qfrc_passive / d qdot`, N m s/rad (written by
    /// passive).
    pub passive_damping: Vec<f64>,

    /// Segment frame origins, m, world (written by kinematics).
    pub xpos: Vec<Vector3<f64>>,
    /// Segment orientations world-from-segment (written by kinematics).
    pub xrot: Vec<Matrix3<f64>>,
    /// Segment spatial velocities `[w; v_O]` at the world origin (rad/s, m/s) (kinematics).
    pub xvel: Vec<Vector6<f64>>,
    /// Segment centres of mass, m, world (written by kinematics).
    pub xcom: Vec<Vector3<f64>>,
    /// Segment spatial inertias about the world origin, kg m^2 / kg m / kg (kinematics).
    pub xinertia: Vec<Matrix6<f64>>,
    /// External spatial forces `[n; f]` on each segment about the world origin, N m / N
    /// (written by contact).
    pub xfrc: Vec<Vector6<f64>>,
    /// Contact point states, one per `model.contact_points` (written by contact).
    pub contacts: Vec<ContactState>,
    /// Kinetic energy at the last force evaluation (the start of the last step for Euler), J
    /// (written by dynamics; used for the blow-up check).
    pub kinetic_energy: f64,
    /// Outputs (written by sensors).
    pub sensors: Sensors,
    /// Per-stage timing (written by step when `config.timers`).
    pub timers: StageTimers,

    // ---- scratch, written by kinematics and dynamics ----
    /// The order in which kinematics and the ABA visit segments and DOFs (from the model, set
    /// once by [`SimState::with_config`]; see [`crate::schedule`]).
    pub(crate) schedule: Schedule,
    /// Motion subspace of each joint DOF (world, about the origin).
    pub(crate) dof_s: Vec<Vector6<f64>>,
    /// Velocity-product acceleration of each joint DOF.
    pub(crate) dof_c: Vec<Vector6<f64>>,
    /// Free root velocity-product acceleration.
    pub(crate) root_c: Vector6<f64>,
    pub(crate) ia: Vec<Matrix6<f64>>,
    pub(crate) pa: Vec<Vector6<f64>>,
    pub(crate) uvec: Vec<Vector6<f64>>,
    pub(crate) dinv: Vec<f64>,
    pub(crate) ubias: Vec<f64>,
    pub(crate) acc: Vec<Vector6<f64>>,
    pub(crate) qfrc_total: Vec<f64>,
    /// qpos/qvel at which the kinematics buffers were last computed (skip recomputation).
    pub(crate) kin_qpos: Vec<f64>,
    pub(crate) kin_qvel: Vec<f64>,
    /// RK4 scratch: start state and stage derivatives.
    pub(crate) rk_q0: Vec<f64>,
    pub(crate) rk_v0: Vec<f64>,
    pub(crate) rk_dq: Vec<f64>,
    pub(crate) rk_dv: Vec<f64>,
    pub(crate) rk_sq: Vec<f64>,
    pub(crate) rk_sv: Vec<f64>,
}

impl SimState {
    /// A state for `model` in the upright reference posture (all joint angles zero), the feet
    /// just touching the ground, at rest; default [`SimConfig`].
    pub fn new(model: &BodyModel) -> SimState {
        Self::with_config(model, SimConfig::default())
    }

    /// As [`SimState::new`] with the given configuration.
    pub fn with_config(model: &BodyModel, config: SimConfig) -> SimState {
        let nb = model.segments.len();
        let nd = model.dofs.len();
        let nq = model.nq();
        let nv = model.nv();
        let z3 = Vector3::zeros();
        let mut st = SimState {
            config,
            time: 0.0,
            qpos: vec![0.0; nq],
            qvel: vec![0.0; nv],
            qacc: vec![0.0; nv],
            qfrc_applied: vec![0.0; nv],
            qfrc_passive: vec![0.0; nv],
            dof_damping: vec![0.0; nd],
            passive_damping: vec![0.0; nd],
            xpos: vec![z3; nb],
            xrot: vec![Matrix3::identity(); nb],
            xvel: vec![Vector6::zeros(); nb],
            xcom: vec![z3; nb],
            xinertia: vec![Matrix6::zeros(); nb],
            xfrc: vec![Vector6::zeros(); nb],
            contacts: vec![ContactState::default(); model.contact_points.len()],
            kinetic_energy: 0.0,
            sensors: Sensors {
                joint_angle: vec![0.0; nd],
                joint_velocity: vec![0.0; nd],
                segment_angular_velocity: vec![z3; nb],
                foot_contact: [false; 2],
                foot_force: [z3; 2],
                grf: z3,
                com: z3,
                com_velocity: z3,
            },
            timers: StageTimers::default(),
            dof_s: vec![Vector6::zeros(); nd],
            dof_c: vec![Vector6::zeros(); nd],
            root_c: Vector6::zeros(),
            ia: vec![Matrix6::zeros(); nd],
            pa: vec![Vector6::zeros(); nd],
            uvec: vec![Vector6::zeros(); nd],
            dinv: vec![0.0; nd],
            ubias: vec![0.0; nd],
            acc: vec![Vector6::zeros(); nd],
            qfrc_total: vec![0.0; nv],
            kin_qpos: vec![f64::NAN; nq],
            kin_qvel: vec![f64::NAN; nv],
            rk_q0: vec![0.0; nq],
            rk_v0: vec![0.0; nv],
            rk_dq: vec![0.0; nq],
            rk_dv: vec![0.0; nv],
            rk_sq: vec![0.0; nq],
            rk_sv: vec![0.0; nv],
            schedule: Schedule::new(model),
        };
        st.reset(model);
        st
    }

    /// Back to the reference posture at rest (feet touching the ground), time 0, without
    /// allocating.
    pub fn reset(&mut self, model: &BodyModel) {
        self.time = 0.0;
        self.qpos.iter_mut().for_each(|x| *x = 0.0);
        self.qvel.iter_mut().for_each(|x| *x = 0.0);
        self.qacc.iter_mut().for_each(|x| *x = 0.0);
        let h = model.standing_root_height();
        match model.root {
            RootKind::Free => {
                self.qpos[2] = h;
                self.qpos[3] = 1.0;
            }
            RootKind::Planar => {
                // Root DOFs are slide x, slide z, hinge y (see BodyModel::to_planar); put the
                // root height on the slide along z.
                if let Some((j, sign)) = model.root_slide(2) {
                    self.qpos[j] = h * sign;
                }
            }
            RootKind::Fixed => {}
        }
        for c in &mut self.contacts {
            *c = ContactState::default();
        }
        self.timers = StageTimers::default();
        self.refresh(model);
    }

    /// Absolute angles of segment `b`, `(roll about x, pitch about y, yaw about z)` with
    /// world-from-segment `R = Rz(yaw) Ry(pitch) Rx(roll)`, rad, for the kinematics currently in
    /// the state (after a step or a refresh). Computed when asked (three inverse trigonometric
    /// calls), not every step: a walk reads only the few its sensors need.
    pub fn segment_angle(&self, b: usize) -> Vector3<f64> {
        crate::spatial::euler_zyx(&self.xrot[b])
    }

    /// Recomputes kinematics and outputs for the current `qpos`/`qvel` (call after editing them
    /// by hand; `step` does this itself).
    pub fn refresh(&mut self, model: &BodyModel) {
        crate::kinematics::kinematics(model, self);
        for (c, pt) in self.contacts.iter_mut().zip(model.contact_points.iter()) {
            c.pos = self.xpos[pt.segment] + self.xrot[pt.segment] * pt.pos;
            c.vel = crate::kinematics::point_velocity(&self.xvel[pt.segment], &c.pos);
        }
        crate::sensors::sensors(model, self);
    }
}
