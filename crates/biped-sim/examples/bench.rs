//! Prints `bench_standing` for the default body as JSON: `cargo run --release -p biped-sim
//! --example bench [-- STEPS]`.
fn main() {
    let steps = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(20000);
    let model = biped_sim::BodyModel::default_3d();
    let r = biped_sim::bench_standing(&model, steps);
    println!(
        "{}",
        serde_json::to_string_pretty(&r).expect("serialisable")
    );
}
