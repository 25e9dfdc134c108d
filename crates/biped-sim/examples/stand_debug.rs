//! Prints a standing trace (debug aid): time, COM, root height, contact flags, GRF, and at the
//! end the joint angles and contact points. Env: KP, KD (joint PD), KC, DC (ankle COM feedback),
//! DT (time step, s), RK4 (set to use RK4); args: --planar, --t=SECONDS.
use biped_sim::{step, BodyModel, PostureController, SimState};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let model = if args.iter().any(|a| a == "--planar") {
        BodyModel::planar()
    } else {
        BodyModel::default_3d()
    };
    let t_end: f64 = args
        .iter()
        .find_map(|a| a.strip_prefix("--t=").map(|v| v.parse().unwrap()))
        .unwrap_or(10.0);
    let mut st = SimState::new(&model);
    st.config.dt = std::env::var("DT")
        .map(|v| v.parse().unwrap())
        .unwrap_or(5e-4);
    if std::env::var("RK4").is_ok() {
        st.config.integrator = biped_sim::Integrator::Rk4;
    }
    let kp: f64 = std::env::var("KP")
        .map(|v| v.parse().unwrap())
        .unwrap_or(2000.0);
    let kd: f64 = std::env::var("KD")
        .map(|v| v.parse().unwrap())
        .unwrap_or(20.0);
    let mut pd = PostureController::new(&model, kp, kd, st.config.dt);
    let kc: f64 = std::env::var("KC")
        .map(|v| v.parse().unwrap())
        .unwrap_or(1000.0);
    let dc: f64 = std::env::var("DC")
        .map(|v| v.parse().unwrap())
        .unwrap_or(300.0);
    pd = pd.balance(&model, kc, dc);
    println!("targets {:?}", pd.target);
    let mut tau = vec![0.0; model.nv()];
    while st.time < t_end {
        pd.torques(&model, &st, &mut tau);
        let out = step(&model, &mut st, &tau);
        let s = &st.sensors;
        let i = (st.time / st.config.dt).round() as usize;
        if i % ((0.25 / st.config.dt).round() as usize) == 0 || !out.is_ok() {
            println!(
                "{:.3} com {:.4} {:.4} {:.4} z {:.4} feet {:?} grf {:.1} {:.1} {:.1} {:?}",
                st.time,
                s.com.x,
                s.com.y,
                s.com.z,
                st.xpos[0].z,
                s.foot_contact,
                s.grf.x,
                s.grf.y,
                s.grf.z,
                out
            );
        }
        if !out.is_ok() {
            break;
        }
    }
    for (d, q) in model.dofs.iter().zip(&st.sensors.joint_angle) {
        print!("{}={:.4} ", d.name, q);
    }
    println!();
    for c in &st.contacts {
        println!(
            "  pos {:.4?} f {:.2?} anchor {:.4?}",
            c.pos, c.force, c.anchor
        );
    }
    println!("pelvis angles {:?}", st.segment_angle(0));
}
