//! The ground a walk is on ([`Ground`], `[walk.ground]`): a constant slope and a step up or
//! down.
//!
//! A step (`step_height_cm` at `step_distance_m`) is a change of level across the walking
//! direction: the ground is z = 0 before x = `step_distance_m` and z = `step_height_cm / 100`
//! beyond it, the riser between them. The contact stage handles it
//! ([`crate::contact::GroundStep`]: the top surface beyond the edge, the riser pushing a point
//! back horizontally); the fall rules (pelvis height, segments on the ground) and the body's
//! below-ground check are relative to the ground's height under the point. Step lengths and the
//! distance are horizontal (x), unchanged. On a slope the step is in the slope's frame (its
//! height along the normal, its distance along the surface). The sensors know nothing of the
//! step (no sensor reads an absolute height).
//!
//! A slope is simulated in the slope's own frame: x along the ground's surface (uphill for a
//! positive slope), z along its normal, the ground the plane z = 0 of [`crate::contact`] as
//! always. In that frame gravity is tilted, `g (-sin a, 0, -cos a)` with `tan a = slope_percent
//! / 100`; the body step applies `(0, 0, -g)`, so the ground stage adds the difference, `m_b g
//! (-sin a, 0, 1 - cos a)` at every segment's centre of mass, as exact generalized forces
//! ([`crate::external::add_point_force`]). Contact forces then act along the ground's normal
//! and within its tangent plane, and the fall rules, heel strikes, step lengths and distance are
//! all measured relative to the ground (distance along the slope), with no change to the
//! contact, fall or gait code. What differs from a tilted world: the sensors' segment angles
//! and the trunk tilt of the fall rule are relative to the ground's normal, not to gravity (a
//! vestibular sense on a slope would read the true vertical).

use super::config::{err, ConfigError};
use crate::external::add_point_force;
use crate::model::BodyModel;
use crate::state::SimState;
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

/// Steepest slope [`Ground::validate`] accepts, percent (45 degrees).
pub const MAX_SLOPE_PERCENT: f64 = 100.0;

/// Highest step up or down [`Ground::validate`] accepts, cm.
pub const MAX_STEP_CM: f64 = 20.0;

/// Nearest step [`Ground::validate`] accepts, m: the feet start within 0.2 m of x = 0.
pub const MIN_STEP_DISTANCE_M: f64 = 0.5;

/// The ground (`[walk.ground]`); flat by default.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Ground {
    /// Slope, percent (rise per 100 of run; positive = uphill in the walking direction +x).
    /// Default 0. Within +-[`MAX_SLOPE_PERCENT`].
    pub slope_percent: f64,
    /// Height of a step, cm (positive up, negative down). Default 0 (no step). Within
    /// +-[`MAX_STEP_CM`].
    #[serde(skip_serializing_if = "super::is_zero")]
    pub step_height_cm: f64,
    /// Where the step is, m ahead of the start (x of its riser). Default 0; at least
    /// [`MIN_STEP_DISTANCE_M`] with a step, 0 without one.
    #[serde(skip_serializing_if = "super::is_zero")]
    pub step_distance_m: f64,
}

impl Ground {
    /// Whether the ground is the flat default (then nothing is written to files and the ground
    /// stage does nothing).
    pub fn is_flat(&self) -> bool {
        self.slope_percent == 0.0 && self.step_height_cm == 0.0
    }

    /// Whether there is no slope (a step may still be there): then the ground stage adds
    /// nothing.
    pub fn is_level(&self) -> bool {
        self.slope_percent == 0.0
    }

    /// The step for the contact stage (`SimConfig::step`), m; `None` without one.
    pub fn step(&self) -> Option<crate::contact::GroundStep> {
        (self.step_height_cm != 0.0).then(|| crate::contact::GroundStep {
            distance: self.step_distance_m,
            height: self.step_height_cm / 100.0,
        })
    }

    /// Checks the ground; errors name `ground.key`.
    pub(crate) fn validate(&self) -> Result<(), ConfigError> {
        let s = self.slope_percent;
        if !(s.is_finite() && s.abs() <= MAX_SLOPE_PERCENT) {
            return err(
                "ground.slope_percent",
                format!("must be within +-{MAX_SLOPE_PERCENT} %, got {s}"),
            );
        }
        let (h, d) = (self.step_height_cm, self.step_distance_m);
        if !(h.is_finite() && h.abs() <= MAX_STEP_CM) {
            return err(
                "ground.step_height_cm",
                format!("must be within +-{MAX_STEP_CM} cm, got {h}"),
            );
        }
        if h != 0.0 && !(d.is_finite() && d >= MIN_STEP_DISTANCE_M) {
            return err(
                "ground.step_distance_m",
                format!(
                    "a step must be at least {MIN_STEP_DISTANCE_M} m ahead (the feet start near \
                     x = 0), got {d}"
                ),
            );
        }
        if h == 0.0 && d != 0.0 {
            return err(
                "ground.step_distance_m",
                format!("{d} m given without a step (step_height_cm = 0)"),
            );
        }
        Ok(())
    }

    /// The slope's angle, rad (positive uphill).
    pub fn angle(&self) -> f64 {
        (self.slope_percent / 100.0).atan()
    }

    /// Gravity's correction per unit mass in the slope frame, m/s^2: `g (-sin a, 0, 1 - cos a)`
    /// (added to the body step's `(0, 0, -g)`).
    pub(crate) fn correction(&self, gravity: f64) -> Vector3<f64> {
        let a = self.angle();
        // 1 - cos a without cancellation.
        let one_minus_cos = 2.0 * (0.5 * a).sin().powi(2);
        Vector3::new(-gravity * a.sin(), 0.0, gravity * one_minus_cos)
    }

    /// The ground stage: adds the tilt of gravity to `tau` (nothing on flat ground). Public so
    /// that a body driven outside a walk (a test's posture controller) can stand on the slope.
    pub fn apply(&self, body: &BodyModel, st: &SimState, tau: &mut [f64]) {
        if self.is_level() {
            return;
        }
        let g = self.correction(body.gravity);
        for (b, seg) in body.segments.iter().enumerate() {
            add_point_force(body, st, b, &st.xcom[b], &(g * seg.mass), tau);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::state::SimConfig;

    /// A 1 kg block with four contact corners (friction 0.8, the body's contact model).
    fn block() -> BodyModel {
        let src = "[model]\nname = \"block\"\ngravity = 9.81\nroot = \"free\"\n\
                   [contact]\nstiffness = 5e7\nexponent = 3.0\ndamping = 0.85\nfriction = 0.8\n\
                   tangential_stiffness = 1e4\ntangential_damping = 100.0\n\
                   [[segments]]\nname = \"b\"\nmass = 1.0\ninertia = [0.01, 0.01, 0.01]\n\
                   com = [0.0, 0.0, 0.0]\nlength = 0.0\ncontacts = [[0.05, 0.05, 0.0], \
                   [0.05, -0.05, 0.0], [-0.05, 0.05, 0.0], [-0.05, -0.05, 0.0]]\n";
        BodyModel::from_toml_str(src, "block.toml").unwrap()
    }

    /// The block on the slope, starting at rest at height `z` (m), after each of `steps`
    /// steps shown to `each(step, state)`; the final state.
    fn on_slope(
        ground: Ground,
        z: f64,
        steps: usize,
        mut each: impl FnMut(usize, &SimState),
    ) -> SimState {
        let m = block();
        let mut st = SimState::with_config(&m, SimConfig::default());
        st.qpos[2] = z;
        st.refresh(&m);
        let mut tau = vec![0.0; m.nv()];
        for i in 0..steps {
            tau.iter_mut().for_each(|t| *t = 0.0);
            ground.apply(&m, &st, &mut tau);
            assert!(crate::sim::step(&m, &mut st, &tau).is_ok());
            each(i, &st);
        }
        st
    }

    /// The block on the slope for `seconds`: its x velocity half-way and at the end, m/s
    /// (slope frame).
    fn slide(slope_percent: f64, seconds: f64) -> (f64, f64) {
        let ground = Ground {
            slope_percent,
            ..Ground::default()
        };
        // At rest at the static penetration, so the stiff normal contact does not ring:
        // 4 k d^3 = m g cos a.
        let z = -(9.81 * ground.angle().cos() / (4.0 * 5e7)).cbrt();
        let steps = (seconds / SimConfig::default().dt).round() as usize;
        let mut v_half = 0.0;
        let st = on_slope(ground, z, steps, |i, st| {
            if i + 1 == steps / 2 {
                v_half = st.qvel[0];
            }
        });
        (v_half, st.qvel[0])
    }

    /// Below the friction angle (tan a < mu = 0.8) the block rests; above it, it slides down
    /// at g (sin a - mu cos a).
    #[test]
    fn block_rests_below_the_friction_angle_and_slides_above_it() {
        for s in [-70.0, -30.0, 10.0, 50.0, 75.0] {
            let (_, v) = slide(s, 1.0);
            assert!(v.abs() < 1e-4, "slope {s} %: creeps at {v} m/s");
        }
        for s in [90.0, -100.0] {
            let (v1, v2) = slide(s, 1.0);
            let a = Ground {
                slope_percent: s,
                ..Ground::default()
            }
            .angle();
            let want = -a.signum() * 9.81 * (a.abs().sin() - 0.8 * a.cos());
            let got = (v2 - v1) / 0.5;
            assert!(
                (got - want).abs() < 1e-6 * want.abs(),
                "slope {s} %: {got} vs {want}"
            );
        }
    }

    /// A body standing on a slope (the block, at rest below the friction angle) feels a
    /// ground reaction equal to its weight, `m g (sin a, 0, cos a)` in the slope frame.
    #[test]
    fn body_standing_on_a_slope_feels_its_weight() {
        for slope_percent in [10.0, -40.0] {
            let ground = Ground {
                slope_percent,
                ..Ground::default()
            };
            let st = on_slope(ground, -0.0005, 6000, |_, _| {});
            let a = ground.angle();
            let want = Vector3::new(a.sin(), 0.0, a.cos()) * 9.81;
            let grf = st.sensors.grf;
            assert!(
                (grf - want).norm() < 1e-3 * 9.81,
                "{slope_percent} %: {grf:?} vs {want:?}"
            );
        }
    }

    #[test]
    fn bad_and_flat_grounds() {
        for s in [f64::NAN, 101.0, -150.0] {
            let e = Ground {
                slope_percent: s,
                ..Ground::default()
            }
            .validate()
            .unwrap_err();
            assert_eq!(e.field, "ground.slope_percent");
        }
        let step = |h: f64, d: f64| Ground {
            step_height_cm: h,
            step_distance_m: d,
            ..Ground::default()
        };
        for (g, key) in [
            (step(25.0, 2.0), "ground.step_height_cm"),
            (step(f64::NAN, 2.0), "ground.step_height_cm"),
            (step(3.0, 0.0), "ground.step_distance_m"),
            (step(-3.0, 0.2), "ground.step_distance_m"),
            (step(3.0, f64::INFINITY), "ground.step_distance_m"),
            (step(0.0, 2.0), "ground.step_distance_m"),
        ] {
            assert_eq!(g.validate().unwrap_err().field, key, "{g:?}");
        }
        assert!(step(-5.0, 2.0).validate().is_ok() && !step(-5.0, 2.0).is_flat());
        assert!(step(-5.0, 2.0).is_level());
        assert!(Ground::default().is_flat());
        assert_eq!(Ground::default().correction(9.81), Vector3::zeros());
    }
}
