//! The integration tests of `controller`, one test binary: each file below was a binary of its own,
//! and linking one instead of 4 is most of what `cargo test` saves (CI time, issue 11).
//! Run one file's tests with `cargo test -p controller --test it <file>::`.

mod ctl;
mod params;
mod problem;
mod reference;
