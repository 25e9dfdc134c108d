//! Public API behaviour: typed outcomes instead of panics, MJCF export structure, MuJoCo-convention
//! forward function and its batch mode, determinism, timers, passive moments, benchmark.

use biped_sim::*;

fn free_flight() -> (BodyModel, SimState) {
    let model = BodyModel::default_3d();
    let cfg = SimConfig {
        contact: false,
        passive: false,
        ..SimConfig::default()
    };
    let st = SimState::with_config(&model, cfg);
    (model, st)
}

#[test]
fn bad_torques_are_rejected_without_simulating() {
    let (model, mut st) = free_flight();
    let out = step(&model, &mut st, &[0.0; 3]);
    assert!(matches!(out, StepOutcome::BadInput { .. }), "{out:?}");
    let mut tau = vec![0.0; model.nv()];
    tau[7] = f64::NAN;
    assert!(matches!(
        step(&model, &mut st, &tau),
        StepOutcome::BadInput { .. }
    ));
    assert_eq!(st.time, 0.0);
}

/// Found by evolution on the 3D body: a random controller drove a joint far past its range, the
/// passive exponential moment produced a huge but finite torque, and within one step the body
/// flew to x = 3e150 m while the step still reported Ok (the energy check is one step behind),
/// so the walk scored a distance of 3e150 m.
#[test]
fn huge_finite_torque_blows_up_within_one_step_and_is_caught() {
    let (model, mut st) = free_flight();
    let mut tau = vec![0.0; model.nv()];
    tau[10] = 1e12;
    match step(&model, &mut st, &tau) {
        StepOutcome::Diverged(Divergence::SpeedBlowUp { speed, .. }) => {
            assert!(speed.abs() > 1e3)
        }
        other => panic!("expected SpeedBlowUp, got {other:?}"),
    }
}

#[test]
fn divergence_is_a_typed_outcome() {
    let (model, mut st) = free_flight();
    let tau = vec![0.0; model.nv()];
    // With the speed check out of the way, the energy check catches it.
    st.config.max_speed = f64::INFINITY;
    st.qvel[6..].iter_mut().for_each(|v| *v = 1e4);
    assert!(matches!(
        step(&model, &mut st, &tau),
        StepOutcome::Diverged(Divergence::EnergyBlowUp { .. })
    ));

    let (model, mut st) = free_flight();
    st.qvel[8] = f64::NAN;
    assert_eq!(
        step(&model, &mut st, &tau),
        StepOutcome::Diverged(Divergence::NonFinite)
    );

    // Standing feet sink about 12 mm into the ground: a 5 mm limit must catch that.
    let cfg = SimConfig {
        max_penetration: 0.005,
        ..SimConfig::default()
    };
    let mut st = SimState::with_config(&model, cfg);
    let out = (0..2000)
        .map(|_| step(&model, &mut st, &tau))
        .find(|o| !o.is_ok());
    assert!(
        matches!(
            out,
            Some(StepOutcome::Diverged(Divergence::BelowGround { .. }))
        ),
        "{out:?}"
    );
    assert!(st.time > 0.01, "not before the feet had time to sink");
}

#[test]
fn mjcf_has_the_same_tree_joints_and_masses() {
    let model = BodyModel::default_3d();
    let x = to_mjcf(&model);
    assert_eq!(x.matches("<body ").count(), 12);
    assert_eq!(x.matches("<freejoint").count(), 1);
    assert_eq!(x.matches("<joint ").count(), 23);
    assert!(x.contains("mass=\"29.482\"") && x.contains("diaginertia=\"0.1137 0.1157 0.0224\""));
    assert!(x.contains("gravity=\"0 0 -9.81\""));
    // Joint order in the file is the DOF order.
    let mut at = 0;
    for d in &model.dofs {
        let pos = x[at..]
            .find(&format!("name=\"{}\"", d.name))
            .expect("joint in MJCF");
        at += pos;
    }
    let p = to_mjcf(&BodyModel::planar());
    assert_eq!(p.matches("<freejoint").count(), 0);
    assert_eq!(p.matches("<joint ").count(), 14);
    assert_eq!(p.matches("type=\"slide\"").count(), 2);
}

#[test]
fn forward_mujoco_convention_checks_its_input() {
    let model = BodyModel::default_3d();
    let opts = ForwardOptions {
        contact: false,
        passive: false,
    };
    let st = SimState::new(&model);
    let (q, v, f) = (st.qpos.clone(), st.qvel.clone(), vec![0.0; 29]);
    let e = forward_mujoco_convention(&model, &q[..29], &v, &f, opts).unwrap_err();
    assert_eq!(
        e,
        ForwardError::Length {
            what: "qpos",
            expected: 30,
            got: 29
        }
    );
    let mut bad = v.clone();
    bad[3] = f64::INFINITY;
    assert_eq!(
        forward_mujoco_convention(&model, &q, &bad, &f, opts).unwrap_err(),
        ForwardError::NonFinite {
            what: "qvel",
            index: 3
        }
    );
    let mut zq = q.clone();
    zq[3..7].iter_mut().for_each(|x| *x = 0.0);
    assert_eq!(
        forward_mujoco_convention(&model, &zq, &v, &f, opts).unwrap_err(),
        ForwardError::ZeroQuaternion
    );
    // At rest in the air every point falls with g, joints stay still.
    let a = forward_mujoco_convention(&model, &q, &v, &f, opts).unwrap();
    assert!(
        (a[2] + 9.81).abs() < 1e-12 && a.iter().enumerate().all(|(i, x)| i == 2 || x.abs() < 1e-12),
        "{a:?}"
    );
    // Standing on the ground with contact on, the pelvis no longer free-falls.
    let mut q2 = q.clone();
    q2[2] -= 0.02; // 8 points x k d^3 = 3200 N > weight
    let a = forward_mujoco_convention(
        &model,
        &q2,
        &v,
        &f,
        ForwardOptions {
            contact: true,
            passive: true,
        },
    )
    .unwrap();
    assert!(a[2] > 0.0, "contact pushes up: {}", a[2]);
}

#[test]
fn batch_mode_answers_every_line() {
    let model = BodyModel::planar();
    let st = SimState::new(&model);
    let line =
        serde_json::json!({"qpos": st.qpos, "qvel": st.qvel, "qfrc": vec![0.0; 14]}).to_string();
    let input = format!("{line}\n{{\"qpos\": [1.0], \"qvel\": []}}\nnot json\n{line}\n");
    let mut out = Vec::new();
    let opts = ForwardOptions {
        contact: false,
        passive: false,
    };
    let n = forward_batch_json(&model, input.as_bytes(), &mut out, opts).unwrap();
    assert_eq!(n, 4);
    let lines: Vec<serde_json::Value> = String::from_utf8(out)
        .unwrap()
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(lines[0]["qacc"].as_array().unwrap().len(), 14);
    assert!(lines[1]["error"]
        .as_str()
        .unwrap()
        .contains("qpos has length 1"));
    assert!(lines[2]["error"]
        .as_str()
        .unwrap()
        .contains("bad state JSON"));
    assert_eq!(lines[0], lines[3]);
}

#[test]
fn simulation_is_deterministic_and_timers_are_opt_in() {
    let model = BodyModel::default_3d();
    let pd = PostureController::new(&model, 2000.0, 20.0, 5e-4).balance(&model, 2000.0, 1000.0);
    let run = |timers: bool| {
        let mut st = SimState::with_config(
            &model,
            SimConfig {
                timers,
                ..SimConfig::default()
            },
        );
        let mut tau = vec![0.0; model.nv()];
        for _ in 0..400 {
            pd.torques(&model, &st, &mut tau);
            assert!(step(&model, &mut st, &tau).is_ok());
        }
        st
    };
    let (a, b) = (run(false), run(true));
    assert_eq!(a.qpos, b.qpos);
    assert_eq!(a.qvel, b.qvel);
    assert_eq!(a.timers, StageTimers::default());
    assert_eq!(b.timers.steps, 400);
    assert!(
        b.timers.total(Stage::Dynamics) > 0.0
            && b.timers.total(Stage::Contact) > 0.0
            && b.timers.total(Stage::Sensors) > 0.0
    );
}

#[test]
fn passive_moments_follow_the_double_exponential() {
    let model = BodyModel::default_3d();
    let knee = &model.dofs[model.dof_index("knee_r_flex").unwrap()].passive;
    // Hyperextension (negative flexion) is resisted by a positive (flexing) moment, deep flexion
    // by a negative one; the converted Anderson-Pandy knee: 6.09 exp(-33.94 (q + 0.13)).
    assert!(
        (passive::passive_moment(knee, -0.2, 0.0)
            - (6.09 * (33.94f64 * 0.07).exp() - 11.03 * (11.33f64 * -2.6).exp()))
        .abs()
            < 1e-9
    );
    assert!(passive::passive_moment(knee, -0.2, 0.0) > 50.0);
    assert!(passive::passive_moment(knee, 2.6, 0.0) < -50.0);
    assert!(passive::passive_moment(knee, 1.0, 0.0).abs() < 0.1);
    let damping = passive::passive_moment(knee, 1.0, 2.0) - passive::passive_moment(knee, 1.0, 0.0);
    assert!(
        (damping + 1.0).abs() < 1e-12,
        "0.5 N m s/rad x 2 rad/s: {damping}"
    );
    // Every DOF with a finite range is pushed back inside it.
    for d in &model.dofs {
        let [lo, hi] = d.range;
        assert!(
            passive::passive_moment(&d.passive, hi + 0.3, 0.0) < -1.0,
            "{}",
            d.name
        );
        assert!(
            passive::passive_moment(&d.passive, lo - 0.3, 0.0) > 1.0,
            "{}",
            d.name
        );
    }
}

#[test]
fn passive_damping_dissipates_energy_in_flight() {
    let model = BodyModel::default_3d();
    let cfg = SimConfig {
        contact: false,
        passive: true,
        ..SimConfig::default()
    };
    let mut st = SimState::with_config(&model, cfg);
    st.qpos[2] = 5.0;
    st.qvel[6..]
        .iter_mut()
        .enumerate()
        .for_each(|(i, v)| *v = if i % 2 == 0 { 1.0 } else { -1.0 });
    st.refresh(&model);
    let tau = vec![0.0; model.nv()];
    let (_, l0) = momentum(&model, &st);
    let e0 = energy(&model, &st);
    for _ in 0..2000 {
        assert!(step(&model, &mut st, &tau).is_ok());
    }
    let e1 = energy(&model, &st);
    let (_, l1) = momentum(&model, &st);
    // Internal forces: angular momentum about the COM is still conserved (to Euler accuracy).
    assert!((l1 - l0).norm() < 1e-2 * l0.norm().max(1.0), "{l0} -> {l1}");
    // Kinetic energy of the relative motion decays; total energy cannot grow.
    assert!(e1.total() < e0.total(), "{e0:?} -> {e1:?}");
}

#[test]
fn bench_reports_consistent_figures() {
    let model = BodyModel::default_3d();
    let r = bench_standing(&model, 300);
    assert_eq!(r.nv, 29);
    assert!(r.us_per_step > 0.0 && r.us_per_aba > 0.0 && r.us_per_step_no_contact > 0.0);
    assert!(
        (r.grf_over_weight - 1.0).abs() < 0.03,
        "the benchmark body must stand: {}",
        r.grf_over_weight
    );
    assert_eq!(r.stages_us.len(), 6);
    let json = serde_json::to_value(&r).unwrap();
    assert!(json["us_per_step"].is_number() && json["us_per_aba"].is_number());
}
