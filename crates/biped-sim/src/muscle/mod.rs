//! Hill-type muscle-tendon units (Geyer & Herr 2010 curves, rigid tendon) and the walker's
//! 32-muscle table ([`Musculature::default_walker`]).
//!
//! Each muscle turns the output of one neuron into joint torques:
//!
//! 1. excitation from the driving neuron's output `y`: `e = clamp(y / y_ref, a_min, 1)`
//!    ([`ActivationMapping`]; default `y_ref = 6.2`, twice the free oscillator's peak output of
//!    about 3.1 at `u0 = 5.5`, so a free-running burst peaks at 50 % activation, the order of
//!    peak EMG in walking; `a_min = 0.01`, Geyer & Herr's minimum activation);
//! 2. activation dynamics: `a' = (e - a) / tau_act` (first order, `tau_act` = 10 ms, explicit
//!    Euler at the simulation step: `dt / tau_act = 0.05`, stable);
//! 3. the muscle-tendon length change from the joint angles it spans, through its moment arms:
//!    `dl = -sum_j int_{q_ref,j}^{q_j} r_j(q) dq` and `l' = -sum_j r_j(q_j) q_j'`; the moment arm
//!    is constant or `r_max cos(q - q_max)` ([`ArmShape`]);
//! 4. the fibre, with the tendon taken rigid: `l_ce = l_opt + rho dl` and `v_ce = rho l'`
//!    (`rho` the pennation factor of Geyer & Herr, which scales fibre excursion; the muscle is at
//!    its optimal length when every spanned joint is at its `q_ref`), force
//!    `F = F_max (a f_L(l_ce) f_V(v_ce) + f_PE(l_ce))`. The rigid tendon is a documented
//!    simplification: it removes the stiff fibre-length state, which at 0.5 ms would need
//!    implicit integration;
//! 5. joint torques `tau_j = r_j(q_j) F`: a positive moment arm means the muscle's pull turns
//!    the joint in its positive direction (and the muscle shortens as the joint moves that way),
//!    so `tau_j = -dl/dq_j F` (the torques do exactly the work `F` does on the muscle length).
//!
//! ## Numerical stabilisation of the force-velocity damping
//! The slope of `f_V` at zero velocity (6 concentric, 19 eccentric with the default constants)
//! makes an activated muscle a stiff damper: the soleus alone gives the light foot a damping of
//! several hundred N m s/rad, far beyond what explicit integration at 0.5 ms can carry (the
//! foot's articulated inertia is about 0.007 kg m^2, so the explicit limit is about 29 N m
//! s/rad; explicitly integrated, fully co-activated ankle muscles make the airborne foot chatter
//! at about 1.8 rad/s instead of resting, the force-velocity saturation bounding the
//! instability; test `muscle_damping_on_the_light_foot_needs_the_implicit_step`). The stage
//! therefore also reports each DOF's muscle damping `D_j = sum r_j^2 dF/dl'`
//! ([`MuscleState::damping`]), and the body step treats it linearly implicitly: it solves
//! `(M + dt D) qacc = f` ([`crate::dynamics::aba`]), the implicit Euler step of the dampers
//! on the whole articulated body, which is stable at any step and converges with the step
//! (issue 14: the earlier per-DOF factor `1 / (1 + dt D_j / I_j)` on the velocity torque
//! was stable but its result depended on `dt` itself, so gaits tuned at 0.5 ms fell at 0.25
//! ms). A two-joint muscle's damping is the rank-one matrix `dF/dl' r r^T`, which the
//! diagonal cannot hold exactly: each of its DOFs gets the Gershgorin bound `|r_j| sum_k |r_k|
//! dF/dl'` instead, so that the implicit diagonal dominates the explicit full matrix and the
//! step is stable. Tested against the converged explicit step (1/32 of the step) on the
//! co-activated ankle, `muscle_damping_on_the_light_foot_needs_the_implicit_step`.
//!
//! Curve constants (Geyer & Herr 2010; notes): force-length width `w = 0.56` with `f_L = 0.05` at
//! `l_opt (1 +- w)`, eccentric force factor `N = 1.5`, shape factor `K = 5`; the parallel elastic
//! element starts at `l_opt` and reaches `F_max` at `l_opt (1 + w)`.
//!
//! ## The 32 muscles (default walker)
//!
//! The data, with the source of each muscle's numbers, is `models/muscles.toml` (embedded; see
//! [`Musculature::default_walker`]); this table summarises it.
//!
//! Neuron `2k` is the flexor and `2k + 1` the extensor of oscillator `k` (the oscillator table is
//! in [`crate::walk`]). Moment arms in m, positive = turns the DOF in its positive sense (see
//! the DOF table in [`crate::model`]: flexion, adduction, dorsiflexion, forward bend, bend right
//! are positive). `cos(q_max)` means `r = r_max cos(q - q_max)`; `q_ref` (rad) is where the
//! fibre is at `l_opt`. F_max in N, l_opt in m, v_max in l_opt/s, rho dimensionless.
//!
//! | # | muscle | driving neuron | DOF: r_max in m (shape, q_ref) | F_max | l_opt | v_max | rho |
//! |---|---|---|---|---|---|---|---|
//! | 0 | iliopsoas_r | n2 hip_r_pitch flexor | hip_r_flex +0.08 (const, 0) | 2000 | 0.11 | 12 | 0.5 |
//! | 1 | gluteus_max_r | n3 hip_r_pitch extensor | hip_r_flex -0.08 (const, 0.52) | 1500 | 0.11 | 12 | 0.5 |
//! | 2 | hamstrings_r | n3 hip_r_pitch extensor | hip_r_flex -0.08 (const, 0.52); knee_r_flex +0.05 (cos 0, 0) | 3000 | 0.10 | 12 | 0.7 |
//! | 3 | rectus_femoris_r | n5 knee_r extensor | hip_r_flex +0.08 (const, 0); knee_r_flex -0.06 (cos 0.26, 0.52) | 1200 | 0.08 | 12 | 0.7 |
//! | 4 | vasti_r | n5 knee_r extensor | knee_r_flex -0.06 (cos 0.26, 0.96) | 6000 | 0.08 | 12 | 0.7 |
//! | 5 | biceps_short_r | n4 knee_r flexor | knee_r_flex +0.04 (cos 1.05, 0.70) | 350 | 0.12 | 12 | 0.7 |
//! | 6 | gastrocnemius_r | n7 ankle_r_pitch extensor | knee_r_flex +0.05 (cos 0.70, 0.26); ankle_r_dorsi -0.05 (cos -0.35, 0.17) | 1500 | 0.05 | 12 | 0.7 |
//! | 7 | soleus_r | n7 ankle_r_pitch extensor | ankle_r_dorsi -0.05 (cos -0.35, 0.17) | 4000 | 0.04 | 6 | 0.5 |
//! | 8 | tibialis_ant_r | n6 ankle_r_pitch flexor | ankle_r_dorsi +0.04 (cos 0.17, -0.35); ankle_r_inv +0.01 (const, 0) | 800 | 0.06 | 12 | 0.7 |
//! | 9 | peroneus_r | n7 ankle_r_pitch extensor | ankle_r_dorsi -0.02 (const, 0); ankle_r_inv -0.02 (const, 0) | 1200 | 0.05 | 12 | 0.5 |
//! | 10 | gluteus_med_r | n19 hip_r_roll extensor | hip_r_add -0.05 (const, 0) | 2000 | 0.07 | 12 | 0.7 |
//! | 11 | adductors_r | n18 hip_r_roll flexor | hip_r_add +0.05 (const, 0) | 2000 | 0.10 | 12 | 0.7 |
//! | 12-23 | the same for the left leg (`_l`) | hip_l_pitch n8/n9, knee_l n10/n11, ankle_l_pitch n12/n13, hip_l_roll n20/n21 | the `_l` DOFs, same numbers (the left DOF axes are mirrored, so the same signs act the same way) | | | | |
//! | 24 | rectus_abdominis | n0 waist_pitch flexor | waist_flex +0.08 (const, 0) | 1000 | 0.30 | 12 | 1.0 |
//! | 25 | erector_spinae | n1 waist_pitch extensor | waist_flex -0.05 (const, 0) | 2500 | 0.12 | 12 | 1.0 |
//! | 26 | obliques_r | n16 waist_roll flexor | waist_bend +0.10 (const, 0) | 900 | 0.15 | 12 | 1.0 |
//! | 27 | obliques_l | n17 waist_roll extensor | waist_bend -0.10 (const, 0) | 900 | 0.15 | 12 | 1.0 |
//! | 28 | deltoid_ant_r | n14 shoulder_r_pitch flexor | shoulder_r_flex +0.03 (const, 0) | 1100 | 0.10 | 12 | 1.0 |
//! | 29 | deltoid_post_r | n15 shoulder_r_pitch extensor | shoulder_r_flex -0.03 (const, 0) | 1000 | 0.10 | 12 | 1.0 |
//! | 30 | deltoid_ant_l | n22 shoulder_l_pitch flexor | shoulder_l_flex +0.03 (const, 0) | 1100 | 0.10 | 12 | 1.0 |
//! | 31 | deltoid_post_l | n23 shoulder_l_pitch extensor | shoulder_l_flex -0.03 (const, 0) | 1000 | 0.10 | 12 | 1.0 |
//!
//! Sources: the nine leg muscles' F_max, l_opt, v_max, rho and the moment arms (0.05-0.06 m at
//! knee and ankle, 0.08 m at the hip) and reference angles follow Geyer & Herr 2010 (the notes'
//! table), converted to this body's angles (their ankle angle 90 deg - dorsiflexion, knee and
//! hip 180 deg - flexion): soleus q_max -20 deg, q_ref +10 deg; tibialis q_max +10 deg, q_ref
//! -20 deg; vasti q_max 15 deg, q_ref 55 deg; gastrocnemius knee q_max 40 deg, q_ref 15 deg;
//! hamstrings and gluteus q_ref 30 deg hip flexion; hip flexors 0. Assumed (not in Geyer & Herr;
//! rounded from the OpenSim gait2392 model of Delp 1990 and the upper-limb model of Holzbaur
//! 2005): peroneus (longus + brevis 754 + 435 N), gluteus medius (three parts, about 2045 N),
//! adductors (about 2000 N), rectus abdominis, erector spinae and obliques (lumped trunk
//! muscles), anterior deltoid (1143 N) and posterior deltoid with latissimus (lumped 1000 N);
//! their moment arms are round anatomical magnitudes. Rectus femoris knee reference 30 deg and
//! the short head of biceps femoris (q_max 60 deg, q_ref 40 deg) are assumed.
//!
//! Passive DOFs (no muscle): hip rotation, ankle inversion apart from tibialis/peroneus, waist
//! twist, shoulder adduction and rotation, elbows; they keep the body's ligaments and damping.
//! On the planar body the spans about non-sagittal DOFs are dropped (the DOF does not exist),
//! so the hip-roll and waist-roll muscles act on nothing there.

use crate::model::BodyModel;
use serde::{Deserialize, Serialize};

mod curves;
mod stage;
mod table;

pub use curves::{ActivationMapping, MuscleCurves};
pub use stage::{muscles, MuscleState};

/// How a moment arm depends on the joint angle.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "snake_case")]
pub enum ArmShape {
    /// `r(q) = r_max`.
    Constant,
    /// `r(q) = r_max cos(q - q_max)`, `q_max` in rad.
    Cosine {
        /// Angle of the largest moment arm, rad.
        q_max: f64,
    },
}

/// One joint DOF a muscle spans.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Span {
    /// DOF name in the body model (e.g. `knee_r_flex`).
    pub dof: String,
    /// Moment arm (its largest value for a cosine arm), m; the sign says which way the muscle
    /// turns the DOF (positive = the DOF's positive sense).
    pub r_max: f64,
    /// Constant or cosine moment arm.
    pub shape: ArmShape,
    /// DOF angle at which this span contributes no length change (the fibre is at `l_opt` when
    /// every span is at its `q_ref`), rad.
    pub q_ref: f64,
    /// Index of the DOF in the body ([`Musculature::resolve`]); `None` if the body lacks it
    /// (the planar body's lateral DOFs).
    #[serde(skip)]
    pub index: Option<usize>,
    /// `sin(q_ref - q_max)` for a cosine arm, cached by [`Musculature::resolve`].
    #[serde(skip)]
    sin_ref: f64,
}

impl Span {
    /// Moment arm at angle `q` (rad), m.
    #[inline]
    pub fn arm(&self, q: f64) -> f64 {
        match self.shape {
            ArmShape::Constant => self.r_max,
            ArmShape::Cosine { q_max } => self.r_max * (q - q_max).cos(),
        }
    }

    /// Length change and moment arm at `q` in one evaluation (one `sin_cos`): `(dl, r)`, m.
    /// Needs the span resolved ([`Musculature::resolve`]).
    #[inline]
    pub fn eval(&self, q: f64) -> (f64, f64) {
        self.joint_span(0).eval(q)
    }

    /// The numbers [`Span::eval`] needs, with the DOF index `dof`.
    fn joint_span(&self, dof: usize) -> JointSpan {
        JointSpan {
            dof,
            shape: self.shape,
            r_max: self.r_max,
            q_ref: self.q_ref,
            sin_ref: self.sin_ref,
        }
    }

    /// Muscle-tendon length change (m) contributed by this span at angle `q`:
    /// `-int_{q_ref}^{q} r(s) ds`.
    #[inline]
    pub fn length_change(&self, q: f64) -> f64 {
        match self.shape {
            ArmShape::Constant => -self.r_max * (q - self.q_ref),
            ArmShape::Cosine { q_max } => {
                -self.r_max * ((q - q_max).sin() - (self.q_ref - q_max).sin())
            }
        }
    }
}

/// One muscle-tendon unit.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Muscle {
    /// Unique name, e.g. `soleus_r`.
    pub name: String,
    /// Driving neuron (flexor of oscillator k is 2k, extensor 2k + 1).
    pub neuron: usize,
    /// Maximum isometric force, N.
    pub f_max: f64,
    /// Optimal fibre length, m.
    pub l_opt: f64,
    /// Maximum shortening velocity, l_opt/s.
    pub v_max: f64,
    /// Pennation factor `rho` (fibre excursion per muscle-tendon excursion), dimensionless.
    pub rho: f64,
    /// The DOFs spanned.
    pub spans: Vec<Span>,
}

/// All muscles of a body with the shared constants. Immutable during a simulation.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Musculature {
    /// Shared curve constants.
    pub curves: MuscleCurves,
    /// Neuron output to excitation.
    pub activation: ActivationMapping,
    /// The muscles.
    pub muscles: Vec<Muscle>,
    /// Report the muscles' damping for the body step's implicit treatment (module doc).
    /// Default true; false gives the plain explicit Hill torque (unstable on the light feet).
    pub stabilize_damping: bool,
}

impl Default for Musculature {
    fn default() -> Self {
        Musculature::default_walker()
    }
}

impl Span {
    /// A span about the DOF `dof` (resolved later by [`Musculature::resolve`]).
    pub fn new(dof: &str, r_max: f64, shape: ArmShape, q_ref: f64) -> Span {
        let mut s = Span {
            dof: dof.to_string(),
            r_max,
            shape,
            q_ref,
            index: None,
            sin_ref: 0.0,
        };
        s.cache();
        s
    }

    fn cache(&mut self) {
        self.sin_ref = match self.shape {
            ArmShape::Constant => 0.0,
            ArmShape::Cosine { q_max } => (self.q_ref - q_max).sin(),
        };
    }
}

impl Musculature {
    /// The walker's 32 muscles (table in the module documentation), not yet resolved against a
    /// body.
    pub fn default_walker() -> Musculature {
        let muscles = table::parse(table::MUSCLES_TOML).expect("models/muscles.toml is valid");
        Musculature {
            curves: MuscleCurves::default(),
            activation: ActivationMapping::default(),
            muscles,
            stabilize_damping: true,
        }
    }

    /// Number of muscles.
    pub fn len(&self) -> usize {
        self.muscles.len()
    }

    /// True if there are no muscles.
    pub fn is_empty(&self) -> bool {
        self.muscles.is_empty()
    }

    /// Index of the muscle called `name`.
    pub fn index(&self, name: &str) -> Option<usize> {
        self.muscles.iter().position(|m| m.name == name)
    }

    /// These muscles resolved against `body`, what the muscle stage runs: every span's DOF looked
    /// up (spans about DOFs the body lacks, such as the planar body's lateral ones, get `None`
    /// and act on nothing) and the numbers checked. `neurons` is the number of neurons
    /// available to drive the muscles.
    pub fn resolve(
        mut self,
        body: &BodyModel,
        neurons: usize,
    ) -> Result<ResolvedMusculature, MuscleError> {
        self.check_shared()?;
        for (i, m) in self.muscles.iter_mut().enumerate() {
            m.resolve(i, body, neurons)?;
        }
        Ok(ResolvedMusculature::new(self))
    }

    /// Checks the curve constants and the activation mapping.
    fn check_shared(&self) -> Result<(), MuscleError> {
        let c = &self.curves;
        for (name, v) in [
            ("width", c.width),
            ("c", c.c),
            ("tau_activation", c.tau_activation),
            ("shape_factor", c.shape_factor),
            ("eccentric_factor", c.eccentric_factor),
        ] {
            if !(v.is_finite() && v > 0.0) {
                let field = format!("muscles.curves.{name}");
                return Err(MuscleError::new(
                    field,
                    format!("must be positive, got {v}"),
                ));
            }
        }
        let a = &self.activation;
        if !(a.y_ref.is_finite() && a.y_ref > 0.0) {
            let problem = format!("must be positive, got {}", a.y_ref);
            return Err(MuscleError::new("muscles.activation.y_ref", problem));
        }
        if !(0.0..1.0).contains(&a.min) {
            let problem = format!("must be in [0, 1), got {}", a.min);
            return Err(MuscleError::new("muscles.activation.min", problem));
        }
        Ok(())
    }
}

/// A span reduced to what the muscle stage reads each step: the body's DOF index (a span whose
/// DOF the body lacks is left out) and the arm's numbers, flat and without strings.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct JointSpan {
    pub(crate) dof: usize,
    shape: ArmShape,
    r_max: f64,
    q_ref: f64,
    sin_ref: f64,
}

impl JointSpan {
    /// Length change and moment arm at `q`, `(dl, r)`, m: the one definition [`Span::eval`]
    /// uses too.
    #[inline(always)]
    pub(crate) fn eval(&self, q: f64) -> (f64, f64) {
        match self.shape {
            ArmShape::Constant => (-self.r_max * (q - self.q_ref), self.r_max),
            ArmShape::Cosine { q_max } => {
                let (sn, cs) = (q - q_max).sin_cos();
                (-self.r_max * (sn - self.sin_ref), self.r_max * cs)
            }
        }
    }
}

/// A [`Musculature`] resolved against one body ([`Musculature::resolve`], the only way to make
/// one): every span's DOF looked up and every number checked, so the muscle stage
/// ([`muscles`]) cannot run unresolved muscles. Read-only (it dereferences to the
/// [`Musculature`]). Also holds the spans the body has, flat in muscle order (`joint_spans`,
/// muscle `i`'s are `span_end[i - 1]..span_end[i]`), so the stage reads one array.
#[derive(Clone, Debug, PartialEq)]
pub struct ResolvedMusculature {
    spec: Musculature,
    pub(crate) joint_spans: Vec<JointSpan>,
    pub(crate) span_end: Vec<usize>,
}

impl std::ops::Deref for ResolvedMusculature {
    type Target = Musculature;

    fn deref(&self) -> &Musculature {
        &self.spec
    }
}

impl ResolvedMusculature {
    fn new(spec: Musculature) -> ResolvedMusculature {
        let mut joint_spans = Vec::new();
        let mut span_end = Vec::with_capacity(spec.muscles.len());
        for m in &spec.muscles {
            joint_spans.extend(
                m.spans
                    .iter()
                    .filter_map(|s| s.index.map(|j| s.joint_span(j))),
            );
            span_end.push(joint_spans.len());
        }
        ResolvedMusculature {
            spec,
            joint_spans,
            span_end,
        }
    }

    /// The muscles as data (what a controller file's `[muscles]` table edits).
    pub fn spec(&self) -> &Musculature {
        &self.spec
    }

    /// The muscles as data, to change and resolve again.
    pub fn into_spec(self) -> Musculature {
        self.spec
    }
}

/// Why a [`Musculature`] does not fit its body: the field (`muscles[3] (rectus_femoris_r).rho`)
/// and what is wrong with it.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("{field}: {problem}")]
pub struct MuscleError {
    /// The offending field, dotted.
    pub field: String,
    /// What is wrong with it.
    pub problem: String,
}

impl MuscleError {
    fn new(field: impl Into<String>, problem: impl Into<String>) -> MuscleError {
        MuscleError {
            field: field.into(),
            problem: problem.into(),
        }
    }
}

impl Muscle {
    /// Checks muscle `i`'s numbers and looks up its spans' DOFs in `body` ([`Musculature::resolve`]).
    fn resolve(&mut self, i: usize, body: &BodyModel, neurons: usize) -> Result<(), MuscleError> {
        let at = |field: &str| format!("muscles[{i}] ({}).{field}", self.name);
        if self.neuron >= neurons {
            let problem = format!("{} but there are {neurons} neurons", self.neuron);
            return Err(MuscleError::new(at("neuron"), problem));
        }
        for (name, v) in [
            ("f_max", self.f_max),
            ("l_opt", self.l_opt),
            ("v_max", self.v_max),
            ("rho", self.rho),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(MuscleError::new(
                    at(name),
                    format!("must be positive, got {v}"),
                ));
            }
        }
        for k in 0..self.spans.len() {
            let s = &self.spans[k];
            let finite = s.r_max.is_finite()
                && s.q_ref.is_finite()
                && match s.shape {
                    ArmShape::Constant => true,
                    ArmShape::Cosine { q_max } => q_max.is_finite(),
                };
            if !finite {
                let field = at(&format!("spans[{k}]"));
                return Err(MuscleError::new(field, "non-finite number"));
            }
            let index = body.dof_index(&s.dof);
            if index.is_none() && body.root == crate::model::RootKind::Free {
                let field = at(&format!("spans[{k}].dof"));
                let problem = format!("the body has no DOF `{}`", s.dof);
                return Err(MuscleError::new(field, problem));
            }
            let s = &mut self.spans[k];
            s.index = index;
            s.cache();
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn force_length_known_points() {
        let c = MuscleCurves::default();
        assert_eq!(c.force_length(1.0), 1.0);
        assert!((c.force_length(1.56) - 0.05).abs() < 1e-12);
        assert!((c.force_length(0.44) - 0.05).abs() < 1e-12);
        assert!(c.force_length(1.2) < 1.0 && c.force_length(1.2) > c.force_length(1.3));
    }

    #[test]
    fn force_velocity_known_points() {
        let c = MuscleCurves::default();
        assert_eq!(c.force_velocity(0.0), 1.0);
        assert_eq!(c.force_velocity(-1.0), 0.0);
        assert_eq!(c.force_velocity(-2.0), 0.0);
        // Half of v_max shortening: (1 - 0.5) / (1 + 2.5) = 1/7.
        assert!((c.force_velocity(-0.5) - 1.0 / 7.0).abs() < 1e-15);
        // Lengthening: continuous at 0, rising monotonically to N + (N - 1) / (7.56 K).
        assert!((c.force_velocity(1e-9) - 1.0).abs() < 1e-6);
        let limit = 1.5 + 0.5 / (7.56 * 5.0);
        let mut prev = 1.0;
        for v in [0.01, 0.1, 0.5, 1.0, 10.0] {
            let f = c.force_velocity(v);
            assert!(f > prev && f < limit, "f_V({v}) = {f}");
            prev = f;
        }
        assert!((c.force_velocity(1e9) - limit).abs() < 1e-6);
    }

    #[test]
    fn force_velocity_slope_matches_finite_difference() {
        let c = MuscleCurves::default();
        for v in [-0.9, -0.5, -0.1, -1e-3, 1e-3, 0.1, 0.5, 2.0] {
            let h = 1e-7;
            let fd = (c.force_velocity(v + h) - c.force_velocity(v - h)) / (2.0 * h);
            let an = c.force_velocity_slope(v);
            // The value against the curve written out (K = 5, N = 1.5).
            let closed = if v < 0.0 {
                (1.0 + v) / (1.0 - 5.0 * v)
            } else {
                1.5 + 0.5 * (v - 1.0) / (7.56 * 5.0 * v + 1.0)
            };
            assert!((c.force_velocity(v) - closed).abs() < 1e-15, "v {v}");
            assert!(
                (fd - an).abs() < 1e-5 * an.abs().max(1.0),
                "v {v}: {fd} vs {an}"
            );
        }
    }

    #[test]
    fn passive_element() {
        let c = MuscleCurves::default();
        assert_eq!(c.passive(0.9), 0.0);
        assert_eq!(c.passive(1.0), 0.0);
        assert!((c.passive(1.56) - 1.0).abs() < 1e-12);
    }

    #[test]
    fn activation_mapping_clamps() {
        let a = ActivationMapping::default();
        assert_eq!(a.excitation(0.0), 0.01);
        assert_eq!(a.excitation(3.1), 0.5);
        assert_eq!(a.excitation(100.0), 1.0);
        assert_eq!(a.excitation(f64::NAN), 0.01);
    }

    #[test]
    fn length_change_is_minus_the_integral_of_the_moment_arm() {
        // tau = -dl/dq F: check the arm against a finite difference of the length change.
        for shape in [ArmShape::Constant, ArmShape::Cosine { q_max: 0.3 }] {
            let s = Span::new("x", -0.05, shape, 0.2);
            assert_eq!(s.length_change(0.2), 0.0);
            for q in [-1.0, 0.0, 0.7, 1.5] {
                let h = 1e-6;
                let fd = -(s.length_change(q + h) - s.length_change(q - h)) / (2.0 * h);
                assert!(
                    (fd - s.arm(q)).abs() < 1e-9,
                    "{shape:?} q {q}: {fd} vs {}",
                    s.arm(q)
                );
            }
        }
    }

    #[test]
    fn default_table_has_32_muscles_with_unique_names_and_valid_neurons() {
        let m = Musculature::default_walker();
        assert_eq!(m.len(), 32);
        let mut names: Vec<_> = m.muscles.iter().map(|x| x.name.clone()).collect();
        names.sort();
        names.dedup();
        assert_eq!(names.len(), 32);
        let body = BodyModel::default_3d();
        let m = m.resolve(&body, crate::oscillators::NUM_NEURONS).unwrap();
        assert!(m
            .muscles
            .iter()
            .all(|x| x.spans.iter().all(|s| s.index.is_some())));
        // Every neuron drives at least one muscle.
        for n in 0..crate::oscillators::NUM_NEURONS {
            assert!(
                m.muscles.iter().any(|x| x.neuron == n),
                "neuron {n} drives nothing"
            );
        }
        let err = m.into_spec().resolve(&body, 20).unwrap_err();
        assert!(err.to_string().contains("neuron"), "{err}");
    }
}
