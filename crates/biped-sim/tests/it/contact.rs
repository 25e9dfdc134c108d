//! Ground contact: a rigid block on four contact points sticks below the friction limit (held by
//! its anchors, no creep) and slides with Coulomb friction above it; a dropped body comes to rest
//! carrying its weight.

use biped_sim::{step, BodyModel, SimState, StepOutcome};

fn block(friction: f64) -> BodyModel {
    // 10 kg cube of side 0.2 m, frame origin at the centre of its bottom face.
    let src = format!(
        "[model]\nname = \"block\"\ngravity = 9.81\nroot = \"free\"\n\
         [contact]\nstiffness = 5e7\nexponent = 3.0\ndamping = 0.85\nfriction = {friction:?}\n\
         tangential_stiffness = 1e4\ntangential_damping = 100.0\n\
         [[segments]]\nname = \"block\"\nmass = 10.0\ninertia = [0.0667, 0.0667, 0.0667]\n\
         com = [0.0, 0.0, 0.1]\nlength = 0.2\n\
         contacts = [[-0.1, -0.1, 0.0], [-0.1, 0.1, 0.0], [0.1, -0.1, 0.0], [0.1, 0.1, 0.0]]\n"
    );
    BodyModel::from_toml_str(&src, "block.toml").unwrap()
}

/// Pushes the block horizontally with `force` N at its bottom centre for `seconds`; returns
/// (x, vx) samples once per 0.1 s.
fn push(model: &BodyModel, force: f64, seconds: f64) -> Vec<(f64, f64)> {
    let mut st = SimState::new(model);
    let mut tau = [0.0; 6];
    let mut out = Vec::new();
    let n = (seconds / st.config.dt).round() as usize;
    for i in 1..=n {
        // Let the block settle for 0.5 s before pushing.
        tau[0] = if st.time >= 0.5 { force } else { 0.0 };
        assert_eq!(step(model, &mut st, &tau), StepOutcome::Ok);
        if i % 200 == 0 {
            out.push((st.qpos[0], st.qvel[0]));
        }
    }
    out
}

#[test]
fn block_sticks_below_the_friction_limit_without_creeping() {
    let model = block(1.0);
    let w = 10.0 * 9.81;
    // Far enough inside the cone that the pitching moment of the push cannot unload the rear
    // points onto it.
    let f = 0.3 * w;
    let log = push(&model, f, 3.0);
    let (x_end, v_end) = *log.last().unwrap();
    let (x_mid, _) = log[log.len() - 11]; // 1 s earlier
                                          // Held by the four anchor springs: x = F / (4 k_t).
    let expect = f / (4.0 * 1e4);
    assert!(
        (x_end - expect).abs() < 0.02 * expect,
        "x {x_end} vs spring deflection {expect}"
    );
    // Velocity-regularised friction (v_reg = 0.01 m/s) would creep about 3 mm/s here; what is
    // left with anchors is the decaying rocking of the block on its normal springs.
    assert!(
        (x_end - x_mid).abs() < 1e-5,
        "creep {} m in 1 s",
        x_end - x_mid
    );
    assert!(v_end.abs() < 1e-4);
}

#[test]
fn block_slides_with_coulomb_friction_above_the_limit() {
    for mu in [0.5, 1.0] {
        let model = block(mu);
        let w = 10.0 * 9.81;
        let f = 1.5 * mu * w;
        let log = push(&model, f, 2.0);
        // Between t = 1.0 s and 2.0 s: a = (F - mu W) / m.
        let (v1, v2) = (log[9].1, log[19].1);
        let a = v2 - v1;
        let expect = (f - mu * w) / 10.0;
        assert!(
            (a - expect).abs() < 0.01 * expect,
            "mu {mu}: a {a} vs {expect}"
        );
    }
}

#[test]
fn dropped_body_lands_and_carries_its_weight() {
    let model = BodyModel::default_3d();
    let mut st = SimState::new(&model);
    st.config.passive = true;
    st.qpos[2] += 0.05; // 5 cm drop
    st.qpos[6 + model.dof_index("knee_r_flex").unwrap()] = 0.0;
    let pd = biped_sim::PostureController::new(&model, 2000.0, 20.0, st.config.dt)
        .balance(&model, 2000.0, 1000.0);
    let mut tau = vec![0.0; model.nv()];
    let mut airborne_seen = false;
    for _ in 0..6000 {
        pd.torques(&model, &st, &mut tau);
        assert_eq!(step(&model, &mut st, &tau), StepOutcome::Ok);
        airborne_seen |= st.sensors.foot_contact == [false, false];
    }
    assert!(airborne_seen, "the body must start in the air");
    assert_eq!(st.sensors.foot_contact, [true, true]);
    let weight = model.total_mass() * model.gravity;
    assert!(
        (st.sensors.grf.z / weight - 1.0).abs() < 1e-3,
        "GRF {} vs weight {weight}",
        st.sensors.grf.z
    );
    let per_foot = st.sensors.foot_force.map(|f| f.z / weight);
    assert!(
        (per_foot[0] - 0.5).abs() < 1e-3 && (per_foot[1] - 0.5).abs() < 1e-3,
        "{per_foot:?}"
    );
    // No point deeper than the static penetration of its own load (a few cm at most).
    assert!(st.contacts.iter().all(|c| c.pos.z > -0.02 && c.active));
}
