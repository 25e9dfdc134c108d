//! Prints a zero-feedback walk's heel strikes and end (debugging aid).
use biped_sim::{simulate, WalkConfig, Walker, ZeroFeedback};
fn main() {
    let w = Walker::default_3d();
    let r = simulate(&w, &WalkConfig::default(), &mut ZeroFeedback, None);
    println!("{}", serde_json::to_string_pretty(&r).unwrap());
}
