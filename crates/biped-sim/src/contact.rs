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
//! Writes `contacts`, `xfrc`.

use crate::kinematics::point_velocity;
use crate::model::BodyModel;
use crate::spatial::join;
use crate::state::SimState;
use nalgebra::{Vector2, Vector3, Vector6};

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
        let depth = -p.z;
        if depth <= 0.0 {
            cs.force = Vector3::zeros();
            cs.active = false;
            if commit {
                cs.anchored = false;
            }
            continue;
        }
        let dpow = if cp.exponent == 3.0 {
            depth * depth * depth
        } else {
            depth.powf(cp.exponent)
        };
        let f_n = (cp.stiffness * dpow * (1.0 - cp.damping * vel.z)).max(0.0);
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
        let force = Vector3::new(f_t.x, f_t.y, f_n);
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
}
