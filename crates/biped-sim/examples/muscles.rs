//! Prints the 32-muscle table (name, driving neuron, spans with moment arms, F_max) and each
//! muscle's maximum isometric torque about its joints (full activation, at rest) in the upright
//! reference posture and at the listed test angles.
//!
//! `cargo run -p biped-sim --example muscles`

use biped_sim::muscle::{muscles, MuscleState, Musculature};
use biped_sim::{BodyModel, SimState};

fn main() {
    let body = BodyModel::default_3d();
    let all = Musculature::default_walker().resolve(&body, 24).unwrap();
    let deg = std::f64::consts::PI / 180.0;
    // Joint torque at full activation of one muscle, with `angles` (DOF name, rad) set.
    let torque = |name: &str, angles: &[(&str, f64)]| -> Vec<(String, f64)> {
        let m = all.muscles[all.index(name).unwrap()].clone();
        let mus = Musculature {
            muscles: vec![m.clone()],
            ..all.spec().clone()
        }
        .resolve(&body, 24)
        .unwrap();
        let mut st = SimState::new(&body);
        for (d, q) in angles {
            st.qpos[body.qpos_offset() + body.dof_index(d).unwrap()] = *q;
        }
        st.refresh(&body);
        let mut ms = MuscleState::new(&mus, &body);
        ms.activation.iter_mut().for_each(|a| *a = 1.0);
        let y = vec![1e9; 24];
        let mut tau = vec![0.0; body.nv()];
        // Activation is already 1 and excitation 1: the Euler step keeps it at 1.
        muscles(&mus, &body, &st, &y, &mut ms, &mut tau, 0.0005);
        m.spans
            .iter()
            .map(|s| (s.dof.clone(), tau[body.qvel_offset() + s.index.unwrap()]))
            .collect()
    };
    println!("| muscle | neuron | spans (DOF r_max m) | F_max N | torque at 0 (N m) |");
    for m in &all.muscles {
        let spans: Vec<String> = m
            .spans
            .iter()
            .map(|s| format!("{} {:+.3}", s.dof, s.r_max))
            .collect();
        let t: Vec<String> = torque(&m.name, &[])
            .iter()
            .map(|(d, t)| format!("{d} {t:+.0}"))
            .collect();
        println!(
            "| {} | n{} | {} | {:.0} | {} |",
            m.name,
            m.neuron,
            spans.join(", "),
            m.f_max,
            t.join(", ")
        );
    }
    println!("\nJoint torques at full activation of all muscles acting one way (right side):");
    let sum = |names: &[&str], dof: &str, angles: &[(&str, f64)]| -> f64 {
        names
            .iter()
            .map(|n| {
                torque(n, angles)
                    .iter()
                    .filter(|(d, _)| d == dof)
                    .map(|(_, t)| t)
                    .sum::<f64>()
            })
            .sum()
    };
    let cases: [(&str, &[&str], &str, f64); 8] = [
        (
            "hip flexion at 0 deg",
            &["iliopsoas_r", "rectus_femoris_r"],
            "hip_r_flex",
            0.0,
        ),
        (
            "hip extension at 30 deg flexion",
            &["gluteus_max_r", "hamstrings_r"],
            "hip_r_flex",
            30.0,
        ),
        (
            "knee extension at 60 deg flexion",
            &["vasti_r", "rectus_femoris_r"],
            "knee_r_flex",
            60.0,
        ),
        (
            "knee flexion at 30 deg flexion",
            &["hamstrings_r", "biceps_short_r", "gastrocnemius_r"],
            "knee_r_flex",
            30.0,
        ),
        (
            "plantarflexion at 0 deg",
            &["soleus_r", "gastrocnemius_r", "peroneus_r"],
            "ankle_r_dorsi",
            0.0,
        ),
        (
            "dorsiflexion at 0 deg",
            &["tibialis_ant_r"],
            "ankle_r_dorsi",
            0.0,
        ),
        (
            "hip abduction at 0 deg",
            &["gluteus_med_r"],
            "hip_r_add",
            0.0,
        ),
        ("hip adduction at 0 deg", &["adductors_r"], "hip_r_add", 0.0),
    ];
    for (what, names, dof, at) in cases {
        println!("  {what}: {:+.0} N m", sum(names, dof, &[(dof, at * deg)]));
    }
}
