//! Debug aid: a rigid box on 4 contact points, tilted slightly; prints its pitch over time.
use biped_sim::{step, BodyModel, SimState};
fn main() {
    let h: f64 = std::env::args()
        .nth(1)
        .map(|a| a.parse().unwrap())
        .unwrap_or(0.3);
    let src = format!("[model]\nname = \"box\"\ngravity = 9.81\nroot = \"free\"\n[contact]\nstiffness = 5e7\nexponent = 3.0\ndamping = 0.85\nfriction = 1.0\ntangential_stiffness = 1e4\ntangential_damping = 100.0\n[[segments]]\nname = \"box\"\nmass = 10.0\ninertia = [0.1, 0.1, 0.1]\ncom = [0.0, 0.0, {h}]\nlength = 0.2\ncontacts = [[-0.1, -0.1, 0.0], [-0.1, 0.1, 0.0], [0.1, -0.1, 0.0], [0.1, 0.1, 0.0]]\n");
    let model = BodyModel::from_toml_str(&src, "box").unwrap();
    let mut st = SimState::new(&model);
    st.qpos[2] = 0.0;
    let tau = vec![0.0; 6];
    for i in 0..20000 {
        if i == 4000 {
            st.qvel[4] = 0.05;
        }
        let out = step(&model, &mut st, &tau);
        if i % 1000 == 0 || !out.is_ok() {
            println!(
                "{:.2} z {:.5} pitch {:.5} x {:.5} grf {:.2?} {:?}",
                st.time, st.qpos[2], st.sensors.segment_angle[0].y, st.qpos[0], st.sensors.grf, out
            );
            if i == 19000 {
                for c in &st.contacts {
                    println!(
                        "  pos {:.5?} vel {:.5?} f {:.3?} anchor {:.5?}",
                        c.pos, c.vel, c.force, c.anchor
                    );
                }
                println!("qvel {:.4?}", st.qvel);
            }
            if !out.is_ok() {
                break;
            }
        }
    }
}
