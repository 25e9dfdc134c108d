#!/usr/bin/env bash
# Every check and test of the project, from a fresh machine: installs what is missing (OpenMPI and
# libclang for the `mpi` feature, headless Chromium for the viewer and report tests, via apt), then
# formatting, lints (warnings are errors), and all tests with and without the `mpi` feature. CI
# (.ci/run) calls exactly this script.
set -euo pipefail
cd "$(dirname "$0")/.."

# Each phase is stamped with the seconds since the script started, so a CI log shows where the
# time goes.
log() { printf '\n=== [%4ds] %s\n' "$SECONDS" "$*"; }

need_mpi_packages() {
  command -v mpirun >/dev/null 2>&1 || return 0
  [ -e /usr/include/x86_64-linux-gnu/openmpi/mpi.h ] || [ -e /usr/lib/x86_64-linux-gnu/openmpi/include/mpi.h ] || return 0
  ls /usr/lib/llvm-*/lib/clang/*/include/stddef.h >/dev/null 2>&1 || return 0
  ls /usr/lib/x86_64-linux-gnu/libclang*.so* /usr/lib/llvm-*/lib/libclang*.so* >/dev/null 2>&1 || return 0
  return 1
}

if need_mpi_packages; then
  log "installing OpenMPI and libclang (apt)"
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends \
    libopenmpi-dev openmpi-bin libclang1-14 libclang-common-14-dev >/dev/null
fi

# crates/evobiped/tests/it/browser.rs opens `simulate --html` and `report` pages in headless
# Chromium (WebGL through SwiftShader); Debian's package is chromium-headless-shell.
if ! command -v chromium-headless-shell >/dev/null 2>&1 && [ -z "${EVOBIPED_CHROMIUM:-}" ]; then
  log "installing headless Chromium (apt)"
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends chromium-headless-shell >/dev/null
fi

# mpirun as root inside CI containers, oversubscribed 2-core machines, loopback only.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export OMPI_MCA_rmaps_base_oversubscribe=1
export OMPI_MCA_btl=self,vader OMPI_MCA_oob_tcp_if_include=lo OMPI_MCA_btl_tcp_if_include=lo
export CARGO_TERM_COLOR=never
# A clean build gains nothing from the incremental cache it would write (CI builds from scratch).
export CARGO_INCREMENTAL=${CARGO_INCREMENTAL:-0}

log "cargo fmt --check"
cargo fmt --all -- --check

# Compiler warnings are errors in every build below. The same flags for clippy and the tests
# let the tests reuse clippy's build scripts and proc macros (a different RUSTFLAGS rebuilds
# everything; so after this script a plain `cargo build` compiles the workspace afresh).
export RUSTFLAGS="${RUSTFLAGS:-} -D warnings"

# One clippy run, with the `mpi` feature: no code is compiled only without it (no
# `cfg(not(feature = "mpi"))` anywhere; the repo test checks that), so this run lints every
# line, and the build without MPI is checked by `cargo test` below (warnings are errors there
# too). A second clippy run without the feature took 2-3 minutes of CI for nothing.
log "cargo clippy (all targets, the mpi feature on, warnings are errors)"
cargo clippy --workspace --all-targets --locked --features evobiped/mpi -- -D warnings

# The default build has the `jit` feature (Cranelift); the build without it must stay clean too.
log "cargo clippy without default features (no jit)"
cargo clippy -p evobiped --all-targets --locked --no-default-features -- -D warnings

log "cargo test (no MPI)"
cargo test --workspace --locked

# The `mpi` feature changes only the evobiped crate (its MPI binaries, `dist`'s MPI code and
# tests/mpi.rs); every other test ran above with identical code, so only the MPI tests run
# again. (The library's unit tests are not rebuilt with the feature: none lives in the MPI-only
# modules `dist::master` and `dist::worker`, so they would run the same code a second time.)
log "cargo test --features mpi (evobiped: the MPI tests)"
cargo test -p evobiped --locked --features mpi --test mpi

log "all checks and tests passed"
