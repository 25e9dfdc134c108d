//! Prints the sensor (GP terminal) table and its count beside the paper's 121, and the
//! oscillator names.
//!
//! `cargo run -p biped-sim --example terminals`

use biped_sim::terminals::{sensor_table, PAPER_TERMINAL_COUNT};
use biped_sim::Walker;

fn main() {
    let t = sensor_table();
    for (i, s) in t.iter().enumerate() {
        println!("{i:3} {:6} {:6} {}", s.name, s.unit, s.description);
    }
    println!(
        "{} sensors (the paper's Table 3 text says {PAPER_TERMINAL_COUNT}; its listed categories sum to 116 plus the ERC)",
        t.len()
    );
    let w = Walker::default_3d();
    for (k, n) in w.oscillator_names().iter().enumerate() {
        println!(
            "oscillator {k:2}: {n} (neurons n{} flexor, n{} extensor)",
            2 * k,
            2 * k + 1
        );
    }
}
