//! Speed of the walking simulation with zero feedback against the bare body step, and the
//! zero-feedback walk's result, for the 3D and the planar walker.
//!
//! `cargo run --release -p biped-sim --example bench_walk [steps]`

use biped_sim::{bench_walk, simulate, WalkConfig, Walker, ZeroFeedback};

fn main() {
    let steps: usize = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(40_000);
    for (name, w) in [("3d", Walker::default_3d()), ("planar", Walker::planar())] {
        let r = simulate(&w, &WalkConfig::default(), &mut ZeroFeedback, None);
        println!(
            "{name}: zero feedback: {} after {:.3} s, distance {:.3} m, steps {}, fitness {:.2}, energy {:.1} J",
            r.end, r.time, r.distance, r.steps, r.fitness, r.energy
        );
        let b = bench_walk(&w, steps);
        println!(
            "{name}: {} steps: walk {:.3} us/step, body step {:.3} us/step, neuro-muscular + sensors {:.3} us/step, ratio walk/body {:.3}",
            b.steps, b.us_per_step_walk, b.us_per_body_step, b.us_per_neuromuscular, b.ratio
        );
        let stages: Vec<String> = b
            .stages_us
            .iter()
            .map(|(n, t)| format!("{n} {t:.3}"))
            .collect();
        println!("{name}: stages (us/step, timed run): {}", stages.join(", "));
    }
}
