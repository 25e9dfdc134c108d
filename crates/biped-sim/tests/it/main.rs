//! The integration tests of `biped-sim`, one test binary: each file below was a binary of its own,
//! and linking one instead of 9 is most of what `cargo test` saves (CI time, issue 11).
//! Run one file's tests with `cargo test -p biped-sim --test it <file>::`.

mod analytic;
mod api;
mod conservation;
mod contact;
mod model_file;
mod planar_vs_3d;
mod stability;
mod standing;
mod walk;
