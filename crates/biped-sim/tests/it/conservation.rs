//! Conservation laws of the full 29-DOF body in flight (contact and passive elements off): free
//! fall of the centre of mass, linear and angular momentum, and the convergence order of the
//! energy drift of each integrator.

use biped_sim::{energy, momentum, step, BodyModel, Integrator, SimConfig, SimState};
use nalgebra::Vector3;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

fn flight(model: &BodyModel, integrator: Integrator, dt: f64, seed: u64) -> SimState {
    let cfg = SimConfig {
        dt,
        integrator,
        contact: false,
        passive: false,
        ..SimConfig::default()
    };
    let mut st = SimState::with_config(model, cfg);
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let vo = model.qvel_offset();
    for v in &mut st.qvel[vo..] {
        *v = rng.random_range(-3.0..3.0);
    }
    if vo == 6 {
        for k in 0..6 {
            st.qvel[k] = rng.random_range(-1.0..1.0);
        }
    }
    st.qpos[2] = 3.0;
    st.refresh(model);
    st
}

fn run(model: &BodyModel, st: &mut SimState, seconds: f64, mut each: impl FnMut(&SimState)) {
    let tau = vec![0.0; model.nv()];
    let n = (seconds / st.config.dt).round() as usize;
    for _ in 0..n {
        assert!(step(model, st, &tau).is_ok());
        each(st);
    }
}

#[test]
fn rigid_free_fall_follows_the_discrete_parabola_exactly() {
    // Without rotation every point of the body falls like the integrator's own parabola.
    let model = BodyModel::default_3d();
    let dt = 5e-4;
    let cfg = SimConfig {
        dt,
        contact: false,
        passive: false,
        ..SimConfig::default()
    };
    let mut st = SimState::with_config(&model, cfg);
    st.qvel[0] = 0.3;
    st.qvel[2] = 1.0;
    let (x0, z0) = (st.qpos[0], st.qpos[2]);
    let tau = vec![0.0; model.nv()];
    for n in 1..=2000 {
        assert!(step(&model, &mut st, &tau).is_ok());
        let t = n as f64 * dt;
        // Semi-implicit Euler: z_n = z0 + v0 t - g dt^2 n (n + 1) / 2.
        let z = z0 + 1.0 * t - 9.81 * dt * dt * (n * (n + 1)) as f64 / 2.0;
        assert!(
            (st.qpos[2] - z).abs() < 1e-10,
            "step {n}: z {} vs {z}",
            st.qpos[2]
        );
        assert!((st.qpos[0] - (x0 + 0.3 * t)).abs() < 1e-12);
        assert!(
            st.qvel[6..].iter().all(|v| v.abs() < 1e-9),
            "joints must stay still"
        );
    }
}

#[test]
fn tumbling_com_follows_gravity() {
    let model = BodyModel::default_3d();
    for (integrator, dt, tol) in [
        (Integrator::Rk4, 5e-4, 1e-9),
        (Integrator::SemiImplicitEuler, 5e-4, 2e-3),
    ] {
        let mut st = flight(&model, integrator, dt, 1);
        let (c0, v0) = (st.sensors.com, st.sensors.com_velocity);
        let mut worst: f64 = 0.0;
        run(&model, &mut st, 1.0, |s| {
            let t = s.time;
            let expect = c0 + v0 * t - Vector3::new(0.0, 0.0, 0.5 * 9.81 * t * t);
            worst = worst.max((s.sensors.com - expect).norm());
        });
        assert!(
            worst < tol,
            "{integrator:?}: COM off the parabola by {worst} m"
        );
    }
}

#[test]
fn momentum_is_conserved_in_flight() {
    let model = BodyModel::default_3d();
    let mass = model.total_mass();
    for (integrator, tol) in [
        (Integrator::Rk4, 1e-8),
        (Integrator::SemiImplicitEuler, 2e-2),
    ] {
        let mut st = flight(&model, integrator, 5e-4, 2);
        let (p0, l0) = momentum(&model, &st);
        assert!(
            l0.norm() > 1.0,
            "the test needs a tumbling body, |L| = {}",
            l0.norm()
        );
        let (mut worst_p, mut worst_l): (f64, f64) = (0.0, 0.0);
        run(&model, &mut st, 1.0, |s| {
            let (p, l) = momentum(&model, s);
            let p_expect = p0 - Vector3::new(0.0, 0.0, mass * 9.81 * s.time);
            worst_p = worst_p.max((p - p_expect).norm() / p0.norm().max(1.0));
            worst_l = worst_l.max((l - l0).norm() / l0.norm());
        });
        assert!(
            worst_p < tol,
            "{integrator:?}: linear momentum error {worst_p}"
        );
        assert!(
            worst_l < tol,
            "{integrator:?}: angular momentum error {worst_l}"
        );
    }
}

/// Largest |E(t) - E(0)| over 1 s of tumbling flight.
fn energy_drift(integrator: Integrator, dt: f64) -> f64 {
    let model = BodyModel::default_3d();
    let mut st = flight(&model, integrator, dt, 3);
    let e0 = energy(&model, &st).total();
    let mut worst: f64 = 0.0;
    run(&model, &mut st, 1.0, |s| {
        worst = worst.max((energy(&model, s).total() - e0).abs())
    });
    worst
}

fn measured_order(integrator: Integrator, dts: [f64; 3]) -> (f64, [f64; 3]) {
    let e = dts.map(|dt| energy_drift(integrator, dt));
    // Least-squares slope of log(drift) against log(dt).
    let x: Vec<f64> = dts.iter().map(|d| d.ln()).collect();
    let y: Vec<f64> = e.iter().map(|d| d.ln()).collect();
    let (mx, my) = (x.iter().sum::<f64>() / 3.0, y.iter().sum::<f64>() / 3.0);
    let num: f64 = x.iter().zip(&y).map(|(a, b)| (a - mx) * (b - my)).sum();
    let den: f64 = x.iter().map(|a| (a - mx) * (a - mx)).sum();
    (num / den, e)
}

#[test]
fn energy_drift_shrinks_with_the_integrators_order() {
    let (p1, e1) = measured_order(Integrator::SemiImplicitEuler, [1e-3, 5e-4, 2.5e-4]);
    assert!(
        (0.8..1.5).contains(&p1),
        "semi-implicit Euler order {p1}, drifts {e1:?}"
    );
    let (p4, e4) = measured_order(Integrator::Rk4, [2e-3, 1e-3, 5e-4]);
    assert!((3.5..4.7).contains(&p4), "RK4 order {p4}, drifts {e4:?}");
    println!("energy drift order: semi-implicit Euler {p1:.2} {e1:?}; RK4 {p4:.2} {e4:?}");
}
