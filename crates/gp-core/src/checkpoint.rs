//! Checkpoint files: the whole run state, saved atomically and checked on load.
//!
//! Layout (all integers little-endian):
//!
//! | bytes | content |
//! |---|---|
//! | 0..16 | magic `EVOBIPED-GPCKPT\n` |
//! | 16..20 | format version (`u32`, currently [`FORMAT_VERSION`]) |
//! | 20..28 | payload length in bytes (`u64`) |
//! | 28..36 | FNV-1a 64 checksum of the payload (`u64`) |
//! | 36.. | payload: [`Checkpoint`] encoded by bincode 2 (serde, standard config) |
//!
//! Floats are stored as their bit patterns, so a loaded state is bit-identical to the saved
//! one. Writing goes to a temporary file in the same directory, which is synced and then
//! renamed over the target, so a crash never leaves a half-written checkpoint under the real
//! name ([`crate::atomic`], which also follows a symbolic link to its target). Any bump of [`FORMAT_VERSION`] is a breaking change to note in CHANGELOG.md.

use crate::config::GpConfig;
use crate::engine::EngineState;
use crate::primitives::PrimitiveSet;
use serde::{Deserialize, Serialize};
use std::fs;
use std::path::{Path, PathBuf};

/// First 16 bytes of every checkpoint file.
pub const MAGIC: &[u8; 16] = b"EVOBIPED-GPCKPT\n";
/// Version of the layout and payload encoding written by this build.
pub const FORMAT_VERSION: u32 = 4;
const HEADER_LEN: usize = 36;
/// Most bytes of text (strings: names, the config, score keys) a payload may decode to. bincode
/// allocates a string at the length its prefix states before reading it, so without a bound a
/// damaged length of 900 MB allocates 900 MB; real checkpoints hold well under 1 MiB of text.
pub const MAX_TEXT_BYTES: usize = 64 << 20;

/// Everything needed to resume a run exactly.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Checkpoint {
    /// The run's configuration. Stored as its JSON text because bincode cannot decode the
    /// internally tagged `selection` table that keeps the TOML form readable.
    #[serde(with = "config_as_json")]
    pub config: GpConfig,
    /// Primitive set of each position.
    pub prims: Vec<PrimitiveSet>,
    /// Population, generation, statistics, best so far, seed, frozen trees.
    pub state: EngineState,
    /// Identity of the run the checkpoint belongs to, chosen by the application (evobiped: a
    /// hash of what the run depends on) so that a checkpoint copied into another run is
    /// recognised; gp-core stores it and never interprets it. 0 when unset. (Format 3.)
    pub run_tag: u64,
}

mod config_as_json {
    use super::GpConfig;
    use serde::{de::Error as _, ser::Error as _, Deserialize, Deserializer, Serializer};

    pub fn serialize<S: Serializer>(c: &GpConfig, s: S) -> Result<S::Ok, S::Error> {
        let text = serde_json::to_string(c).map_err(S::Error::custom)?;
        s.serialize_str(&text)
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<GpConfig, D::Error> {
        let text = String::deserialize(d)?;
        serde_json::from_str(&text).map_err(D::Error::custom)
    }
}

/// What is wrong with a checkpoint file.
#[derive(Debug, thiserror::Error)]
pub enum CheckpointProblem {
    /// Reading or writing failed.
    #[error("I/O error: {0}")]
    Io(#[from] std::io::Error),
    /// Writing failed (the writer's message names the file, or the link's target).
    #[error("{}", .0.kind)]
    Write(crate::atomic::WriteError),
    /// The file does not start with the magic string.
    #[error("not a gp-core checkpoint (bad magic)")]
    BadMagic,
    /// Written by an incompatible version of the format.
    #[error("format version {found}, this build reads only version {expected}")]
    WrongVersion {
        /// Version in the file.
        found: u32,
        /// Version this build understands.
        expected: u32,
    },
    /// The file is shorter than its header says.
    #[error("truncated: expected {expected} bytes, found {found}")]
    Truncated {
        /// Length implied by the header.
        expected: u64,
        /// Actual length.
        found: u64,
    },
    /// Bytes follow the payload.
    #[error("{0} unexpected bytes after the payload")]
    TrailingBytes(u64),
    /// The payload does not match its checksum.
    #[error("checksum mismatch: header {stored:#018x}, payload {actual:#018x} (corrupted)")]
    Checksum {
        /// Checksum in the header.
        stored: u64,
        /// Checksum of the payload read.
        actual: u64,
    },
    /// The payload could not be encoded or decoded.
    #[error("payload encoding: {0}")]
    Encoding(String),
}

/// A checkpoint could not be saved or loaded.
#[derive(Debug, thiserror::Error)]
#[error("checkpoint {}: {problem}", path.display())]
pub struct CheckpointError {
    /// The file concerned.
    pub path: PathBuf,
    /// What went wrong.
    #[source]
    pub problem: CheckpointProblem,
}

/// FNV-1a, 64-bit: simple, stable, and enough to catch truncation and bit rot (this is an
/// integrity check, not a defence against deliberate tampering).
pub fn fnv1a64(bytes: &[u8]) -> u64 {
    let mut h = 0xcbf2_9ce4_8422_2325u64;
    for &b in bytes {
        h ^= b as u64;
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

impl Checkpoint {
    /// Encode as the bytes of a checkpoint file.
    pub fn to_bytes(&self) -> Result<Vec<u8>, CheckpointProblem> {
        let payload = bincode::serde::encode_to_vec(self, bincode::config::standard())
            .map_err(|e| CheckpointProblem::Encoding(e.to_string()))?;
        let mut out = Vec::with_capacity(HEADER_LEN + payload.len());
        out.extend_from_slice(MAGIC);
        out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
        out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
        out.extend_from_slice(&fnv1a64(&payload).to_le_bytes());
        out.extend_from_slice(&payload);
        Ok(out)
    }

    /// Decode the bytes of a checkpoint file, checking magic, version, length and checksum.
    pub fn from_bytes(bytes: &[u8]) -> Result<Checkpoint, CheckpointProblem> {
        if bytes.len() < MAGIC.len() || &bytes[..MAGIC.len()] != MAGIC {
            return Err(if MAGIC.starts_with(bytes) {
                CheckpointProblem::Truncated {
                    expected: HEADER_LEN as u64,
                    found: bytes.len() as u64,
                }
            } else {
                CheckpointProblem::BadMagic
            });
        }
        if bytes.len() < HEADER_LEN {
            return Err(CheckpointProblem::Truncated {
                expected: HEADER_LEN as u64,
                found: bytes.len() as u64,
            });
        }
        let u32_at = |i: usize| u32::from_le_bytes(bytes[i..i + 4].try_into().expect("4 bytes"));
        let u64_at = |i: usize| u64::from_le_bytes(bytes[i..i + 8].try_into().expect("8 bytes"));
        let version = u32_at(16);
        if version != FORMAT_VERSION {
            return Err(CheckpointProblem::WrongVersion {
                found: version,
                expected: FORMAT_VERSION,
            });
        }
        let len = u64_at(20);
        let stored = u64_at(28);
        let have = (bytes.len() - HEADER_LEN) as u64;
        if have < len {
            return Err(CheckpointProblem::Truncated {
                expected: HEADER_LEN as u64 + len,
                found: bytes.len() as u64,
            });
        }
        if have > len {
            return Err(CheckpointProblem::TrailingBytes(have - len));
        }
        let payload = &bytes[HEADER_LEN..];
        let actual = fnv1a64(payload);
        if actual != stored {
            return Err(CheckpointProblem::Checksum { stored, actual });
        }
        let config = bincode::config::standard().with_limit::<MAX_TEXT_BYTES>();
        let (ck, used) =
            bincode::serde::decode_from_slice(payload, config).map_err(|e| match e {
                bincode::error::DecodeError::LimitExceeded => CheckpointProblem::Encoding(format!(
                    "more text than the limit of {} MiB (a damaged length)",
                    MAX_TEXT_BYTES >> 20
                )),
                e => CheckpointProblem::Encoding(e.to_string()),
            })?;
        if used != payload.len() {
            return Err(CheckpointProblem::Encoding(format!(
                "payload decoded from {used} of {} bytes",
                payload.len()
            )));
        }
        Ok(ck)
    }

    /// Write to `path` atomically ([`crate::atomic::write_atomic`]: temporary file in the same
    /// directory, synced, renamed; through a symbolic link to its target).
    pub fn save(&self, path: &Path) -> Result<(), CheckpointError> {
        let wrap = |problem| CheckpointError {
            path: path.to_path_buf(),
            problem,
        };
        let bytes = self.to_bytes().map_err(wrap)?;
        crate::atomic::write_atomic(path, &bytes).map_err(|e| wrap(CheckpointProblem::Write(e)))
    }

    /// Read and check the checkpoint at `path`.
    pub fn load(path: &Path) -> Result<Checkpoint, CheckpointError> {
        let wrap = |problem| CheckpointError {
            path: path.to_path_buf(),
            problem,
        };
        let bytes = fs::read(path).map_err(|e| wrap(CheckpointProblem::Io(e)))?;
        Checkpoint::from_bytes(&bytes).map_err(wrap)
    }
}
