//! Stage 2, ground contact: normal and friction forces at the foot contact points on the plane
//! z = 0.
//!
//! Normal force (Gerritsen-style, nonlinear spring with penetration-proportional damping, never
//! pulling): `F_n = max(0, k d^e (1 - c zdot))`, `d = -z` the penetration.
//! Friction (Taga 1991 style, chosen over velocity-regularised Coulomb friction because it holds
//! a standing body without creeping): each point remembers a ground anchor from the moment it
//! lands; `F_t = -k_t (p - anchor) - b_t v_t`, capped at `mu F_n`. While the cap is active (the
//! point slips) the anchor is dragged along so that the force stays on the friction cone. A point
//! that leaves the ground forgets its anchor.
//!
//! A step in the ground ([`GroundStep`], `SimConfig::step`): the ground is z = 0 for x < d and
//! z = h for x >= d (h > 0 a step up, h < 0 down), the riser the face x = d between the two
//! levels. The upper level is a solid block. A point over the lower level is in contact with
//! its plane as above (depth below its height). A point inside the block is pressed out of it
//! through the face it came in by: one that enters through the top surface (its depth below the
//! top smaller than its depth behind the riser when it first penetrates, which is how a foot
//! lands on the step) is in contact with the top plane as above, however close to the edge it
//! slides; one that enters through the riser (a toe kicking the step) is pushed back
//! horizontally, `F = k r^e (1 - c v_n)` along the riser's outward normal with `r` its depth
//! behind the riser face and `v_n` its velocity along that normal, frictionless, until it
//! leaves the block (over the top edge or back out); the lower level's floor goes on under the
//! block, so such a point below the lower level is held up by it as well (without that it
//! would sink while pressed against the riser and be thrown up when it came back out). Deciding by the smaller depth at every
//! instant instead would switch a point deep in the riser to the top once its height there
//! exceeds its depth and launch it upwards. Points on the riser forget their friction anchor.
//! The face is remembered per point (`ContactState::on_riser`, `in_block`), committed with the
//! anchors.
//! Writes `contacts`, `xfrc`.

use crate::kinematics::point_velocity;
use crate::model::BodyModel;
use crate::spatial::join;
use crate::state::SimState;
use nalgebra::{Vector2, Vector3, Vector6};

/// A step in the ground: the level z = `height` (m) for x >= `distance` (m), z = 0 before it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GroundStep {
    /// Where the step is, m (x of the riser face).
    pub distance: f64,
    /// Height of the level beyond it, m (positive up, negative down; not zero).
    pub height: f64,
}

impl GroundStep {
    /// The ground's height at `x`, m.
    #[inline]
    pub fn height_at(&self, x: f64) -> f64 {
        if x >= self.distance {
            self.height
        } else {
            0.0
        }
    }

    /// For a point at `p`: `Some((depth below the top, depth behind the riser))` if it is
    /// inside the upper level's block, m (both positive).
    #[inline]
    fn in_block(&self, p: &Vector3<f64>) -> Option<(f64, f64)> {
        let (top, behind) = if self.height > 0.0 {
            (self.height, p.x - self.distance)
        } else {
            (0.0, self.distance - p.x)
        };
        (behind > 0.0 && p.z < top).then_some((top - p.z, behind))
    }

    /// The riser face's outward normal's x component (towards the lower level).
    #[inline]
    fn riser_normal_x(&self) -> f64 {
        if self.height > 0.0 {
            -1.0
        } else {
            1.0
        }
    }
}

/// `depth^exponent` of the contact spring, the usual cubic multiplied out (bit-identical to
/// the product `d * d * d` the walks were pinned with).
#[inline]
fn spring_power(depth: f64, exponent: f64) -> f64 {
    if exponent == 3.0 {
        depth * depth * depth
    } else {
        depth.powf(exponent)
    }
}

/// Clears the external forces (contact off).
pub fn no_contact(st: &mut SimState) {
    st.xfrc.iter_mut().for_each(|f| *f = Vector6::zeros());
    for c in &mut st.contacts {
        c.force = Vector3::zeros();
        c.active = false;
        c.anchored = false;
    }
}

/// Computes contact forces; with `commit`, updates the remembered anchors (once per step, at
/// the step's first force evaluation).
pub fn contact(model: &BodyModel, st: &mut SimState, commit: bool) {
    st.xfrc.iter_mut().for_each(|f| *f = Vector6::zeros());
    let cp = &model.contact;
    for (k, pt) in model.contact_points.iter().enumerate() {
        let b = pt.segment;
        let p = st.xpos[b] + st.xrot[b] * pt.pos;
        let vel = point_velocity(&st.xvel[b], &p);
        let cs = &mut st.contacts[k];
        cs.pos = p;
        cs.vel = vel;
        let mut depth = -p.z;
        // The riser's push on a point inside the step's block that came in through the riser.
        let mut riser_force = None;
        if let Some(step) = st.config.step {
            match step.in_block(&p) {
                Some((below_top, behind)) => {
                    let riser = if cs.in_block {
                        cs.on_riser
                    } else {
                        behind < below_top
                    };
                    if commit {
                        cs.in_block = true;
                        cs.on_riser = riser;
                    }
                    if riser {
                        // Pushed back horizontally out of the riser face, frictionless; the
                        // lower level's floor goes on under the block and holds the point up
                        // as anywhere else.
                        let nx = step.riser_normal_x();
                        let f = (cp.stiffness
                            * spring_power(behind, cp.exponent)
                            * (1.0 - cp.damping * vel.x * nx))
                            .max(0.0);
                        riser_force = Some(Vector3::new(f * nx, 0.0, 0.0));
                        depth = step.height.min(0.0) - p.z;
                    } else {
                        depth = below_top;
                    }
                }
                None => {
                    if commit {
                        cs.in_block = false;
                        cs.on_riser = false;
                    }
                    depth = step.height_at(p.x) - p.z;
                }
            }
        }
        if depth <= 0.0 {
            cs.force = riser_force.unwrap_or_else(Vector3::zeros);
            cs.active = riser_force.is_some();
            if commit {
                cs.anchored = false;
            }
            if let Some(force) = riser_force {
                st.xfrc[b] += join(&p.cross(&force), &force);
            }
            continue;
        }
        let f_n =
            (cp.stiffness * spring_power(depth, cp.exponent) * (1.0 - cp.damping * vel.z)).max(0.0);
        // (With a step the plane is the lower level's or the block's top: the normal is z
        // either way, and the anchors are x, y positions on it.)
        let pxy = Vector2::new(p.x, p.y);
        let vxy = Vector2::new(vel.x, vel.y);
        let anchor = if cs.anchored {
            Vector2::new(cs.anchor.x, cs.anchor.y)
        } else {
            pxy
        };
        let mut f_t = -(pxy - anchor) * cp.tangential_stiffness - vxy * cp.tangential_damping;
        let cap = cp.friction * f_n;
        let mag = f_t.norm();
        let mut new_anchor = anchor;
        if mag > cap {
            f_t *= if mag > 0.0 { cap / mag } else { 0.0 };
            // Slip: move the anchor so that the spring-damper force equals the capped force.
            new_anchor = pxy + (f_t + vxy * cp.tangential_damping) / cp.tangential_stiffness;
        }
        if commit {
            cs.anchor = Vector3::new(new_anchor.x, new_anchor.y, 0.0);
            cs.anchored = true;
        }
        let mut force = Vector3::new(f_t.x, f_t.y, f_n);
        if let Some(r) = riser_force {
            force += r;
        }
        cs.force = force;
        cs.active = true;
        st.xfrc[b] += join(&p.cross(&force), &force);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::state::{SimConfig, SimState};

    /// A 1 kg point-like body with one contact point at its origin.
    fn one_point() -> BodyModel {
        let src = "[model]\nname = \"pt\"\ngravity = 9.81\nroot = \"free\"\n\
                   [contact]\nstiffness = 5e7\nexponent = 3.0\ndamping = 0.85\nfriction = 0.8\n\
                   tangential_stiffness = 1e4\ntangential_damping = 100.0\n\
                   [[segments]]\nname = \"p\"\nmass = 1.0\ninertia = [0.01, 0.01, 0.01]\n\
                   com = [0.0, 0.0, 0.0]\nlength = 0.0\ncontacts = [[0.0, 0.0, 0.0]]\n";
        BodyModel::from_toml_str(src, "pt.toml").unwrap()
    }

    fn at(model: &BodyModel, z: f64, vel: [f64; 3]) -> SimState {
        let mut st = SimState::with_config(model, SimConfig::default());
        st.qpos[2] = z;
        st.qvel[0..3].copy_from_slice(&vel);
        st.refresh(model);
        st
    }

    #[test]
    fn normal_force_follows_the_nonlinear_spring_damper_law() {
        let m = one_point();
        let mut st = at(&m, -0.01, [0.0, 0.0, -0.2]);
        contact(&m, &mut st, true);
        let expect = 5e7 * 1e-6 * (1.0 + 0.85 * 0.2);
        assert!((st.contacts[0].force.z - expect).abs() < 1e-9);
        assert!(st.contacts[0].active);
        // Leaving fast: the damping term would pull; the force is clamped at zero.
        let mut st = at(&m, -0.01, [0.0, 0.0, 2.0]);
        contact(&m, &mut st, true);
        assert_eq!(st.contacts[0].force, Vector3::zeros());
        // Above the ground: nothing, and the anchor is forgotten.
        let mut st = at(&m, 0.001, [0.0, 0.0, 0.0]);
        contact(&m, &mut st, true);
        assert!(!st.contacts[0].active && !st.contacts[0].anchored);
    }

    #[test]
    fn friction_sticks_to_the_anchor_then_slips_on_the_cone() {
        let m = one_point();
        let mut st = at(&m, -0.01, [0.0, 0.0, 0.0]);
        contact(&m, &mut st, true); // lands: anchor at (0, 0)
        let f_n = 50.0;
        // 2 mm from the anchor, at rest: spring force 20 N < mu F_n = 40 N, sticks.
        st.qpos[0] = 0.002;
        st.refresh(&m);
        contact(&m, &mut st, true);
        assert!((st.contacts[0].force.x + 20.0).abs() < 1e-9);
        assert_eq!(st.contacts[0].anchor.x, 0.0);
        // 10 mm: 100 N > 40 N, slips: force on the cone, anchor dragged to 4 mm behind.
        st.qpos[0] = 0.010;
        st.refresh(&m);
        contact(&m, &mut st, true);
        assert!((st.contacts[0].force.x + 0.8 * f_n).abs() < 1e-9);
        assert!((st.contacts[0].anchor.x - (0.010 - 0.8 * f_n / 1e4)).abs() < 1e-12);
    }

    /// `at` with a 5 cm step up at x = 0 (contact stage on the step).
    fn on_step(model: &BodyModel, x: f64, z: f64, vel: [f64; 3]) -> SimState {
        let mut st = at(model, z, vel);
        st.config.step = Some(GroundStep {
            distance: 0.0,
            height: 0.05,
        });
        st.qpos[0] = x;
        st.refresh(model);
        st
    }

    /// A point that enters the block through the riser is pushed back horizontally, however
    /// deep it gets (no upward force even when its depth behind the riser exceeds its depth
    /// below the top); one that lands on the top is held up by it, even near the edge.
    #[test]
    fn the_riser_pushes_back_horizontally_and_the_top_holds_up() {
        let m = one_point();
        // 2 mm behind the riser, 3 cm below the top, moving into it.
        let mut st = on_step(&m, 0.002, 0.02, [0.5, 0.0, 0.0]);
        contact(&m, &mut st, true);
        let f = st.contacts[0].force;
        let expect = 5e7 * 0.002f64.powi(3) * (1.0 + 0.85 * 0.5);
        assert!(
            (f.x + expect).abs() < 1e-9 && f.y == 0.0 && f.z == 0.0,
            "{f:?}"
        );
        assert!(st.contacts[0].on_riser && !st.contacts[0].anchored);
        // Deeper (4 cm behind, 3 cm below the top): still horizontal.
        st.qpos[0] = 0.04;
        st.refresh(&m);
        contact(&m, &mut st, true);
        let f = st.contacts[0].force;
        assert!(f.x < 0.0 && f.z == 0.0, "{f:?}");
        // Out over the edge it is free again, and landing on the top 1 mm from the edge, 0.5 mm
        // deep, it is held up by the top.
        st.qpos[2] = 0.06;
        st.refresh(&m);
        contact(&m, &mut st, true);
        assert!(!st.contacts[0].active && !st.contacts[0].in_block);
        let mut st = on_step(&m, 0.001, 0.0495, [0.0, 0.0, -0.1]);
        contact(&m, &mut st, true);
        let f = st.contacts[0].force;
        assert!(f.z > 0.0 && f.x.abs() < 1e-12, "{f:?}");
        assert!(st.contacts[0].in_block && !st.contacts[0].on_riser);
        // Over the lower level, the plane z = 0 as without a step.
        let mut st = on_step(&m, -0.1, -0.01, [0.0, 0.0, 0.0]);
        contact(&m, &mut st, true);
        assert!((st.contacts[0].force.z - 5e7 * 1e-6).abs() < 1e-9);
    }

    /// A point mass sliding at 1 m/s on the lower level into a 5 cm riser is stopped by it
    /// (the riser's push and the floor's friction) and stays on the lower level: it is neither
    /// launched up onto the step nor let through.
    #[test]
    fn a_point_sliding_into_the_riser_is_stopped_and_stays_down() {
        let m = one_point();
        let z0 = -(9.81 / 5e7f64).cbrt();
        let mut st = on_step(&m, -0.01, z0, [1.0, 0.0, 0.0]);
        let tau = vec![0.0; m.nv()];
        let (mut top, mut deepest): (f64, f64) = (z0, 0.0);
        for _ in 0..1000 {
            assert!(crate::sim::step(&m, &mut st, &tau).is_ok());
            top = top.max(st.qpos[2]);
            deepest = deepest.max(st.qpos[0]);
        }
        assert!(st.qvel[0].abs() < 1e-6, "still moving: {} m/s", st.qvel[0]);
        assert!(deepest < 0.02, "{deepest} m into the riser");
        assert!(top < z0 + 1e-4, "rose to {top} m");
        assert!((st.qpos[2] - z0).abs() < 1e-4, "ends at z = {}", st.qpos[2]);
    }
}
