//! The integration tests of `evobiped`, one test binary: each file below was a binary of its own,
//! and linking one instead of 13 is most of what `cargo test` saves (CI time, issue 11).
//! Run one file's tests with `cargo test -p evobiped --test it <file>::`.

#[path = "../common/mod.rs"]
mod common;

mod bad_input;
mod browser;
mod cli;
mod ctl;
mod evolve;
mod motion;
mod pushes;
mod reference_bits;
mod report;
mod shipped;
mod simulate;
mod stability;
mod tune;
