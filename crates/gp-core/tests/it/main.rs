//! The integration tests of `gp-core`, one test binary: each file below was a binary of its own,
//! and linking one instead of 6 is most of what `cargo test` saves (CI time, issue 11).
//! Run one file's tests with `cargo test -p gp-core --test it <file>::`.

#[path = "../common/mod.rs"]
mod common;

mod config_toml;
mod engine;
mod ops_props;
mod sexpr_roundtrip;
mod simplify;
mod tape_equivalence;
