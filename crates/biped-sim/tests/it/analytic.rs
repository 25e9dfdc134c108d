//! Analytic cases: a single segment as a pendulum, and a double pendulum against the hand-derived
//! mass matrix, Coriolis and gravity terms.

use biped_sim::{energy, step, BodyModel, Integrator, SimConfig, SimState, StepOutcome};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

const CONTACT: &str =
    "[contact]\nstiffness = 5e7\nexponent = 3.0\ndamping = 0.85\nfriction = 1.0\n\
                       tangential_stiffness = 1e4\ntangential_damping = 100.0\n";

/// A fixed base with a chain of links hinged about y: (mass kg, Iyy kg m^2, COM distance m,
/// length m) per link.
fn chain(links: &[(f64, f64, f64, f64)]) -> BodyModel {
    let mut s = format!(
        "[model]\nname = \"chain\"\ngravity = 9.81\nroot = \"fixed\"\n{CONTACT}\
         [[segments]]\nname = \"base\"\nmass = 1.0\ninertia = [1.0, 1.0, 1.0]\ncom = [0.0, 0.0, 0.0]\nlength = 0.0\n"
    );
    let mut parent = "base".to_string();
    let mut prev_len = 0.0;
    for (i, (m, iyy, c, l)) in links.iter().enumerate() {
        s += &format!(
            "[[segments]]\nname = \"link{i}\"\nparent = \"{parent}\"\npos = [0.0, 0.0, {}]\nmass = {m:?}\n\
             inertia = [{iyy:?}, {iyy:?}, 0.001]\ncom = [0.0, 0.0, {}]\nlength = {l:?}\n\
             [[segments.dofs]]\nname = \"j{i}\"\naxis = [0.0, 1.0, 0.0]\nrange = [-10.0, 10.0]\n",
            -prev_len, -c
        );
        parent = format!("link{i}");
        prev_len = *l;
    }
    BodyModel::from_toml_str(&s, "chain.toml").expect("valid chain")
}

fn cfg(dt: f64) -> SimConfig {
    SimConfig {
        dt,
        integrator: Integrator::Rk4,
        contact: false,
        passive: false,
        ..SimConfig::default()
    }
}

fn qacc(model: &BodyModel, q: &[f64], v: &[f64], tau: &[f64]) -> Vec<f64> {
    let mut st = SimState::with_config(model, cfg(1e-3));
    st.qpos.copy_from_slice(q);
    st.qvel.copy_from_slice(v);
    st.qfrc_applied.copy_from_slice(tau);
    biped_sim::forward(model, &mut st, false);
    st.qacc.clone()
}

#[test]
fn pendulum_acceleration_is_exact() {
    let (m, iyy, c) = (2.0, 0.05, 0.4);
    let model = chain(&[(m, iyy, c, 0.8)]);
    let ip = iyy + m * c * c;
    for th in [-2.5, -1.0, 0.0, 0.3, 1.2, 3.0] {
        for tau in [0.0, 1.5] {
            let a = qacc(&model, &[th], &[0.7], &[tau])[0];
            // Positive rotation about +y swings the bob (hanging along -z) towards -x.
            let expect = (tau - m * 9.81 * c * f64::sin(th)) / ip;
            assert!((a - expect).abs() < 1e-12, "theta {th}: {a} vs {expect}");
        }
    }
}

#[test]
fn pendulum_small_angle_period() {
    let (m, iyy, c) = (2.0, 0.05, 0.4);
    let model = chain(&[(m, iyy, c, 0.8)]);
    let period = 2.0 * std::f64::consts::PI * ((iyy + m * c * c) / (m * 9.81 * c)).sqrt();
    let mut st = SimState::with_config(&model, cfg(1e-3));
    let th0 = 0.01;
    st.qpos[0] = th0;
    st.refresh(&model);
    let e0 = energy(&model, &st).total();
    // Time of the 4th upward... simply: times where theta crosses zero going negative.
    let mut crossings = Vec::new();
    let mut prev = st.qpos[0];
    while st.time < 5.0 * period {
        assert_eq!(step(&model, &mut st, &[0.0]), StepOutcome::Ok);
        let q = st.qpos[0];
        if prev > 0.0 && q <= 0.0 {
            // Linear interpolation within the step.
            crossings.push(st.time - 1e-3 * q / (q - prev));
        }
        prev = q;
    }
    let measured = (crossings[crossings.len() - 1] - crossings[0]) / (crossings.len() - 1) as f64;
    // Finite amplitude lengthens the period by th0^2 / 16 = 6e-6.
    let expect = period * (1.0 + th0 * th0 / 16.0);
    assert!(
        (measured / expect - 1.0).abs() < 1e-5,
        "period {measured} vs {expect}"
    );
    let e1 = energy(&model, &st).total();
    assert!(
        (e1 - e0).abs() < 1e-10 * e0.abs().max(1.0),
        "energy {e0} -> {e1}"
    );
}

#[test]
fn pendulum_large_swing_conserves_energy_exactly_with_rk4() {
    let model = chain(&[(2.0, 0.05, 0.4, 0.8)]);
    let mut st = SimState::with_config(&model, cfg(2.5e-4));
    st.qpos[0] = 2.5;
    st.refresh(&model);
    let e0 = energy(&model, &st).total();
    for _ in 0..8000 {
        assert!(step(&model, &mut st, &[0.0]).is_ok());
    }
    let e1 = energy(&model, &st).total();
    assert!((e1 - e0).abs() < 1e-9, "energy drift {}", e1 - e0);
}

#[test]
fn double_pendulum_matches_hand_derived_equations() {
    let (m1, i1, c1, l1) = (3.0, 0.09, 0.35, 0.8);
    let (m2, i2, c2) = (1.5, 0.02, 0.25);
    let model = chain(&[(m1, i1, c1, l1), (m2, i2, c2, 0.6)]);
    let g = 9.81;
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    for _ in 0..200 {
        let q: [f64; 2] = [rng.random_range(-3.0..3.0), rng.random_range(-3.0..3.0)];
        let v: [f64; 2] = [rng.random_range(-4.0..4.0), rng.random_range(-4.0..4.0)];
        let tau: [f64; 2] = [rng.random_range(-10.0..10.0), rng.random_range(-10.0..10.0)];
        let (s2, co2) = q[1].sin_cos();
        // M qdd + h + G = tau, q2 relative to link 1.
        let m11 = i1 + i2 + m1 * c1 * c1 + m2 * (l1 * l1 + c2 * c2 + 2.0 * l1 * c2 * co2);
        let m12 = i2 + m2 * (c2 * c2 + l1 * c2 * co2);
        let m22 = i2 + m2 * c2 * c2;
        let h1 = -m2 * l1 * c2 * s2 * (2.0 * v[0] * v[1] + v[1] * v[1]);
        let h2 = m2 * l1 * c2 * s2 * v[0] * v[0];
        let g1 = g * (m1 * c1 * q[0].sin() + m2 * (l1 * q[0].sin() + c2 * (q[0] + q[1]).sin()));
        let g2 = g * m2 * c2 * (q[0] + q[1]).sin();
        let (r1, r2) = (tau[0] - h1 - g1, tau[1] - h2 - g2);
        let det = m11 * m22 - m12 * m12;
        let expect = [(m22 * r1 - m12 * r2) / det, (m11 * r2 - m12 * r1) / det];
        let got = qacc(&model, &q, &v, &tau);
        for k in 0..2 {
            assert!(
                (got[k] - expect[k]).abs() < 1e-10 * expect[k].abs().max(1.0),
                "q {q:?} v {v:?}: qacc {got:?} vs {expect:?}"
            );
        }
    }
}
