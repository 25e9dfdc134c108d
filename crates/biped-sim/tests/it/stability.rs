//! A body that never blows up: the gimbal guard of the three-hinge joints (issue 14).
//!
//! Random controllers diverged in 1 % of 3D walks, always at a shoulder (`SpeedBlowUp` on the
//! flexion or rotation DOF at 1e3-1e5 rad/s): the arm was flung to an abduction of -pi/2, where
//! the shoulder's flexion and rotation axes coincide (gimbal lock) and the mass matrix is
//! singular. These tests drive a shoulder there on purpose.

use biped_sim::model::GIMBAL_GUARD_ANGLE;
use biped_sim::passive::guard_moment;
use biped_sim::*;
use std::f64::consts::FRAC_PI_2;

/// The 3D body floating without gravity (so that it does not fall over: this is about the arm)
/// with a constant abduction torque on the left shoulder (and a flexion
/// torque that swings the arm, as a random network does); the largest |abduction| reached in
/// `seconds` and how the simulation ended.
fn fling_left_arm(model: &BodyModel, abduction: f64, seconds: f64) -> (f64, StepOutcome) {
    let mut model = model.clone();
    model.gravity = 0.0;
    let model = &model;
    let add = model.dof_index("shoulder_l_add").unwrap();
    let flex = model.dof_index("shoulder_l_flex").unwrap();
    let mut st = SimState::new(model);
    let mut tau = vec![0.0; model.nv()];
    let vo = model.qvel_offset();
    let qo = model.qpos_offset();
    let mut reached: f64 = 0.0;
    let steps = (seconds / st.config.dt).round() as usize;
    for k in 0..steps {
        // The shoulder's "adduction" DOF is negative in abduction.
        tau[vo + add] = -abduction;
        tau[vo + flex] = 20.0 * (k as f64 * st.config.dt * 9.0).sin();
        let out = step(model, &mut st, &tau);
        reached = reached.max(st.qpos[qo + add].abs());
        if !out.is_ok() {
            return (reached, out);
        }
    }
    (reached, StepOutcome::Ok)
}

#[test]
fn the_guard_sits_on_the_middle_hinge_of_each_three_hinge_joint() {
    let model = BodyModel::default_3d();
    let guarded: Vec<&str> = model
        .dofs
        .iter()
        .filter(|d| d.guard.is_some())
        .map(|d| d.name.as_str())
        .collect();
    assert_eq!(
        guarded,
        [
            "hip_r_add",
            "hip_l_add",
            "waist_bend",
            "shoulder_r_add",
            "shoulder_l_add"
        ]
    );
    // The planar body keeps one hinge of each: nothing to guard.
    assert!(BodyModel::planar().dofs.iter().all(|d| d.guard.is_none()));
}

#[test]
fn the_guard_is_zero_inside_smooth_at_its_onset_and_costs_more_than_a_fall() {
    let g = GIMBAL_GUARD_ANGLE;
    for q in [-g, -0.5, 0.0, 0.7, g] {
        assert_eq!(guard_moment(g, q, 3.0), 0.0, "q = {q}");
    }
    // Continuous with its slope at the onset, restoring beyond it on either side.
    let e = 1e-6;
    assert!(guard_moment(g, g + e, 0.0).abs() < 1e-6);
    assert!(guard_moment(g, g + 0.1, 0.0) < 0.0);
    assert!(guard_moment(g, -g - 0.1, 0.0) > 0.0);
    // Damping opposes the motion only inside the guard.
    assert!(guard_moment(g, g + 0.1, 1.0) < guard_moment(g, g + 0.1, 0.0));
    // Work to push from the onset to the singular pi/2 (trapezoid rule, fine steps): more than
    // the standing body's whole potential energy (about 64 kg x 9.81 x 0.9 m < 600 J).
    let n = 10_000;
    let h = (FRAC_PI_2 - g) / n as f64;
    let work: f64 = (0..n)
        .map(|i| {
            let (a, b) = (g + i as f64 * h, g + (i + 1) as f64 * h);
            -0.5 * h * (guard_moment(g, a, 0.0) + guard_moment(g, b, 0.0))
        })
        .sum();
    assert!(work > 600.0, "work to the singularity {work} J");
}

#[test]
fn an_arm_flung_sideways_stops_short_of_gimbal_lock() {
    let model = BodyModel::default_3d();
    // Far more than any muscle gives (the shoulder's abduction has no muscle at all).
    let (reached, out) = fling_left_arm(&model, 150.0, 2.0);
    assert!(out.is_ok(), "{out:?}");
    assert!(reached < FRAC_PI_2 - 0.1, "abduction reached {reached} rad");
    assert!(
        reached > GIMBAL_GUARD_ANGLE,
        "the test must reach the guard"
    );
}

#[test]
fn without_the_guard_the_same_arm_passes_gimbal_lock() {
    // What the guard prevents: the same input on a body without it swings the arm through the
    // singular posture (and the simulation typically diverges there).
    let mut model = BodyModel::default_3d();
    model.dofs.iter_mut().for_each(|d| d.guard = None);
    let (reached, _) = fling_left_arm(&model, 150.0, 2.0);
    assert!(
        reached > FRAC_PI_2 - 0.05,
        "abduction reached {reached} rad"
    );
}
