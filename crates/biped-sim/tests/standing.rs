//! Standing: passive elements and contact on, a joint PD posture controller; the body must stand
//! for 10 s without drifting or sinking and carry exactly its weight. The controller: joint PD to
//! the reference posture leaned over the feet, plus ankle feedback of the COM (posture.rs).

use biped_sim::{step, BodyModel, Integrator, PostureController, SimState, StepOutcome};

/// One logged step: time s, COM m, GRF N, root height m, foot contact flags.
type Row = (f64, [f64; 3], [f64; 3], f64, [bool; 2]);

fn stand(model: &BodyModel, seconds: f64, integrator: Integrator) -> Vec<Row> {
    let mut st = SimState::new(model);
    st.config.integrator = integrator;
    let pd =
        PostureController::new(model, 2000.0, 20.0, st.config.dt).balance(model, 2000.0, 1000.0);
    let mut tau = vec![0.0; model.nv()];
    let mut log = Vec::new();
    let n = (seconds / st.config.dt).round() as usize;
    for _ in 0..n {
        pd.torques(model, &st, &mut tau);
        let out = step(model, &mut st, &tau);
        assert_eq!(out, StepOutcome::Ok, "t = {}", st.time);
        let s = &st.sensors;
        log.push((
            st.time,
            s.com.into(),
            s.grf.into(),
            st.xpos[0].z,
            s.foot_contact,
        ));
    }
    log
}

fn check_standing(model: &BodyModel, seconds: f64, integrator: Integrator) {
    let log = stand(model, seconds, integrator);
    let weight = model.total_mass() * model.gravity;
    let settle = log.iter().position(|r| r.0 >= 2.0).unwrap();
    let (c_ref, z_ref) = (log[settle].1, log[settle].3);
    let mut drift: f64 = 0.0;
    let mut sink: f64 = 0.0;
    for r in &log[settle..] {
        drift = drift.max(((r.1[0] - c_ref[0]).powi(2) + (r.1[1] - c_ref[1]).powi(2)).sqrt());
        sink = sink.max((r.3 - z_ref).abs());
        assert_eq!(r.4, [true, true], "both feet on the ground at t = {}", r.0);
    }
    let last: Vec<_> = log.iter().filter(|r| r.0 > seconds - 1.0).collect();
    let fz = last.iter().map(|r| r.2[2]).sum::<f64>() / last.len() as f64;
    let fx = last
        .iter()
        .map(|r| r.2[0].abs().max(r.2[1].abs()))
        .fold(0.0, f64::max);
    println!(
        "{}: COM drift {drift:.2e} m, root height change {sink:.2e} m, GRF_z / weight {:.6}, max |GRF_xy| {fx:.2e} N, root height {:.4} m",
        model.name,
        fz / weight,
        log.last().unwrap().3
    );
    assert!(drift < 1e-3, "COM drifted {drift} m after settling");
    assert!(sink < 1e-3, "root height changed {sink} m after settling");
    assert!(
        (fz / weight - 1.0).abs() < 1e-3,
        "GRF_z / weight = {}",
        fz / weight
    );
    assert!(fx < 0.01 * weight, "horizontal GRF {fx} N");
    // Penetration of the settled feet is the static one of k d^3 = weight / 8.
    let d = (weight / 8.0 / model.contact.stiffness).cbrt();
    let expect_root = model.standing_root_height() - d;
    assert!(
        (log.last().unwrap().3 - expect_root).abs() < 5e-3,
        "root height vs {expect_root}"
    );
}

#[test]
fn body_stands_ten_seconds_without_drifting_or_sinking() {
    check_standing(
        &BodyModel::default_3d(),
        10.0,
        Integrator::SemiImplicitEuler,
    );
}

#[test]
fn planar_body_stands() {
    check_standing(&BodyModel::planar(), 5.0, Integrator::SemiImplicitEuler);
}

#[test]
fn body_stands_with_rk4() {
    check_standing(&BodyModel::default_3d(), 4.0, Integrator::Rk4);
}
