//! The two reference walks to the last bit: `evobiped simulate --controller
//! configs/reference.ctl --body planar` and `... configs/reference-3d.ctl --body 3d` (20 s, the
//! files' `[walk]` tables) walk exactly the distances recorded here. Any change to the walk,
//! the body or the controller path that changes a result fails this test; a change that is
//! meant to change results updates these numbers and says so in CHANGELOG.md.

use biped_sim::{simulate, WalkResult, Walker};
use controller::{read_ctl, resolve, Overrides, TapeFeedback};
use std::path::PathBuf;

/// Walks the controller file `name` as `evobiped simulate` does without overrides.
fn walk(name: &str, base: Walker) -> WalkResult {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../configs")
        .join(name);
    let ctl = read_ctl(&path, base.sensor_names(), base.num_oscillators())
        .unwrap_or_else(|e| panic!("{e}"));
    let (walker, params) =
        resolve(&base, ctl.tail.as_ref(), &Overrides::default()).unwrap_or_else(|e| panic!("{e}"));
    simulate(
        &walker,
        &params.walk,
        &mut TapeFeedback::new(&ctl.networks),
        None,
    )
}

/// Checks `r` against the recorded distance and step count, bit for bit.
fn check(r: &WalkResult, distance: f64, steps: u32) {
    assert_eq!(
        r.distance.to_bits(),
        distance.to_bits(),
        "distance {:?}, recorded {distance:?} ({})",
        r.distance,
        r.end
    );
    assert_eq!(r.steps, steps, "{}", r.end);
}

#[test]
fn planar_reference_walks_the_recorded_distance_to_the_bit() {
    check(
        &walk("reference.ctl", Walker::planar()),
        24.50301398857879,
        40,
    );
}

#[test]
fn reference_3d_walks_the_recorded_distance_to_the_bit() {
    check(
        &walk("reference-3d.ctl", Walker::default_3d()),
        26.755436594422783,
        39,
    );
}
