//! The planar body is the 3D body with the lateral DOFs locked: started with sagittal-only
//! motion, the 3D body must move exactly like the planar one.

use biped_sim::{step, BodyModel, SimConfig, SimState};

#[test]
fn sagittal_motion_of_the_3d_body_equals_the_planar_body() {
    let (m3, m2) = (BodyModel::default_3d(), BodyModel::planar());
    let cfg = SimConfig {
        contact: true,
        passive: true,
        ..SimConfig::default()
    };
    let (mut s3, mut s2) = (
        SimState::with_config(&m3, cfg),
        SimState::with_config(&m2, cfg),
    );
    // Same sagittal joint velocities in both, mirror-symmetric between the sides (otherwise the
    // legs' y offsets make sagittal forces yaw and roll the free 3D pelvis, which the planar body's
    // locked DOFs resist), and a small drop onto the ground.
    let right: Vec<String> = m2
        .dofs
        .iter()
        .map(|d| d.name.replace("_l_", "_r_"))
        .collect();
    for (j2, d) in m2.dofs.iter().enumerate().skip(3) {
        let j3 = m3.dof_index(&d.name).unwrap();
        let k = right.iter().position(|n| *n == right[j2]).unwrap();
        let v = 0.5 * ((k as f64) * 1.7).sin();
        s2.qvel[j2] = v;
        s3.qvel[6 + j3] = v;
    }
    s2.qpos[1] += 0.02;
    s3.qpos[2] += 0.02;
    s2.refresh(&m2);
    s3.refresh(&m3);
    let (t3, t2) = (vec![0.0; m3.nv()], vec![0.0; m2.nv()]);
    for _ in 0..1000 {
        assert!(step(&m3, &mut s3, &t3).is_ok() && step(&m2, &mut s2, &t2).is_ok());
    }
    // Root: x, z and pitch; every shared joint angle; ground reaction forces. (Not bitwise: the
    // 3D body's lateral passive moments at zero angle are tiny but not zero, and the sums differ.)
    assert!((s3.qpos[0] - s2.qpos[0]).abs() < 1e-6 && (s3.qpos[2] - s2.qpos[1]).abs() < 1e-6);
    assert!((s3.segment_angle(0).y - s2.qpos[2]).abs() < 1e-6);
    for (j2, d) in m2.dofs.iter().enumerate().skip(3) {
        let j3 = m3.dof_index(&d.name).unwrap();
        assert!(
            (s3.qpos[7 + j3] - s2.qpos[j2]).abs() < 1e-6,
            "{}: {} vs {}",
            d.name,
            s3.qpos[7 + j3],
            s2.qpos[j2]
        );
    }
    assert!(
        (s3.sensors.grf - s2.sensors.grf).norm() < 1e-3,
        "{} vs {}",
        s3.sensors.grf,
        s2.sensors.grf
    );
    assert!(
        s3.sensors.grf.z > 100.0,
        "the test must include ground contact"
    );
    // And nothing lateral happened in 3D.
    assert!(s3.qpos[1].abs() < 1e-12 && s3.segment_angle(0).x.abs() < 1e-12);
}
