//! Standing: passive elements and contact on, a joint PD posture controller; the body must stand
//! for 10 s without drifting or sinking and carry exactly its weight, on a slope too (the
//! reaction opposite to the tilted gravity). The controller: joint PD to the reference posture
//! leaned over the feet, plus ankle feedback of the COM (posture.rs).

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

/// A body standing on a slope below the friction angle (the posture controller, the slope's
/// gravity tilt added as the walk's ground stage adds it) feels a total ground reaction equal to
/// its weight: once settled, the vector sum of the contact forces is `m g (sin a, 0, cos a)` in
/// the slope frame, opposite to the tilted gravity `g (-sin a, 0, -cos a)`. The body stands on
/// flat ground for 2 s, the slope is ramped in over the next 2 s (the ankle strategy cannot catch
/// a sudden tilt: the flat-ground posture has the true vertical through the centre of mass at the
/// heels), then it stands 6 s more; the last 2 s are measured.
#[test]
fn body_standing_on_a_slope_feels_a_ground_reaction_equal_to_its_weight() {
    for (model, slope_percent) in [
        (BodyModel::default_3d(), 5.0),
        (BodyModel::default_3d(), -5.0),
        (BodyModel::planar(), 8.0),
    ] {
        let mut st = SimState::new(&model);
        let (k, d) = (2000.0, 1000.0);
        let mut pd =
            PostureController::new(&model, 2000.0, 20.0, st.config.dt).balance(&model, k, d);
        // Leaning into the slope: the ankle pitch targets lean by a further tan a, and the ankle
        // COM feedback aims at `com.x = centre + com.z tan a` (the true vertical through the
        // feet's centre) instead of `centre`.
        let ankles: Vec<usize> = (0..model.dofs.len())
            .filter(|&j| {
                let dof = &model.dofs[j];
                model.segments[dof.segment].foot.is_some() && dof.axis.y.abs() > 1.0 - 1e-9
            })
            .collect();
        let flat_target = pd.target.clone();
        let vo = model.qvel_offset();
        let mut tau = vec![0.0; model.nv()];
        let n = (10.0 / st.config.dt).round() as usize;
        let weight = model.total_mass() * model.gravity;
        let full = biped_sim::walk::Ground {
            slope_percent,
            ..Default::default()
        };
        let a = full.angle();
        let want = nalgebra::Vector3::new(a.sin(), 0.0, a.cos()) * weight;
        let (mut sum, mut count, mut worst) = (nalgebra::Vector3::zeros(), 0usize, 0.0f64);
        for _ in 0..n {
            let ramp = ((st.time - 2.0) / 2.0).clamp(0.0, 1.0);
            let ground = biped_sim::walk::Ground {
                slope_percent: slope_percent * ramp,
                ..Default::default()
            };
            let tan_a = ground.slope_percent / 100.0;
            for &j in &ankles {
                pd.target[j] = flat_target[j] - tan_a * model.dofs[j].axis.y;
            }
            pd.torques(&model, &st, &mut tau);
            for &j in &ankles {
                tau[vo + j] -= model.dofs[j].axis.y * k * st.sensors.com.z * tan_a;
            }
            ground.apply(&model, &st, &mut tau);
            let out = step(&model, &mut st, &tau);
            assert_eq!(out, StepOutcome::Ok, "{slope_percent} %, t = {}", st.time);
            if st.time > 8.0 {
                assert_eq!(st.sensors.foot_contact, [true, true], "t = {}", st.time);
                let grf: nalgebra::Vector3<f64> = st.contacts.iter().map(|c| c.force).sum();
                worst = worst.max((grf - want).norm());
                sum += grf;
                count += 1;
            }
        }
        let mean = sum / count as f64;
        println!(
            "{} on {slope_percent} %: mean reaction {:?} N vs {:?} N, mean error {:.2e} of the \
             weight, worst step {:.2e}",
            model.name,
            mean.as_slice(),
            want.as_slice(),
            (mean - want).norm() / weight,
            worst / weight
        );
        assert!(
            (mean - want).norm() < 1e-7 * weight,
            "{slope_percent} %: mean {mean:?} vs {want:?}"
        );
        assert!(
            worst < 1e-5 * weight,
            "{slope_percent} %: worst step {worst} N off"
        );
    }
}

/// The body standing (the posture controller) for `seconds` with its feet 1 m ahead of the
/// start and `height` (m) higher, on `step` (if any): the final root height (m) and the total
/// ground reaction (N).
fn stand_on(
    model: &BodyModel,
    step: Option<biped_sim::contact::GroundStep>,
    height: f64,
    seconds: f64,
) -> (f64, nalgebra::Vector3<f64>) {
    let mut st = SimState::new(model);
    st.config.step = step;
    st.qpos[0] += 1.0;
    st.qpos[2] += height;
    st.refresh(model);
    let pd =
        PostureController::new(model, 2000.0, 20.0, st.config.dt).balance(model, 2000.0, 1000.0);
    let mut tau = vec![0.0; model.nv()];
    let n = (seconds / st.config.dt).round() as usize;
    for _ in 0..n {
        pd.torques(model, &st, &mut tau);
        assert_eq!(
            step_body(model, &mut st, &tau),
            StepOutcome::Ok,
            "t = {}",
            st.time
        );
    }
    let grf = st.contacts.iter().map(|c| c.force).sum();
    (st.xpos[0].z, grf)
}

use biped_sim::step as step_body;

/// A body standing on the upper level of a step up (5 cm, its riser 0.5 m behind the feet)
/// rests at the step's height: its root is 5 cm above where it rests on flat ground, and the
/// top carries its weight; on the lower level of a step down (-5 cm) it rests 5 cm lower.
#[test]
fn body_standing_on_a_step_rests_at_its_height() {
    let model = BodyModel::default_3d();
    let weight = model.total_mass() * model.gravity;
    let (flat, _) = stand_on(&model, None, 0.0, 3.0);
    for h in [0.05, -0.05] {
        let step = biped_sim::contact::GroundStep {
            distance: 0.5,
            height: h,
        };
        let (z, grf) = stand_on(&model, Some(step), h, 3.0);
        println!("step {h} m: root {z} m vs flat {flat} m + {h}; reaction {grf:?}");
        assert!(
            (z - flat - h).abs() < 1e-6,
            "step {h}: root at {z}, flat {flat}"
        );
        assert!((grf.z / weight - 1.0).abs() < 1e-3, "{grf:?}");
        assert!(grf.x.abs() < 1e-2 * weight, "{grf:?}");
    }
}
