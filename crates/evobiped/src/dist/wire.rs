//! The master/worker wire format: every MPI message is one byte vector, a fixed 24-byte header
//! followed by a bincode payload.
//!
//! | bytes | content |
//! |---|---|
//! | 0..4 | magic `EVBW` |
//! | 4..6 | wire version (`u16` LE, [`WIRE_VERSION`]) |
//! | 6 | message kind ([`Kind`]) |
//! | 7 | reserved, 0 |
//! | 8..16 | job id (`u64` LE; the index in the generation's batch, 0 for control messages) |
//! | 16..24 | payload length in bytes (`u64` LE) |
//! | 24.. | payload: the kind's struct, bincode 2 (serde, standard config) |
//!
//! The conversation: the master broadcasts a [`Hello`] (its build version, the resolved run
//! configuration as TOML and that text's hash); each worker builds its problem from the text and
//! answers [`Ready`] (its own version and the hash of the configuration as *it* parsed and
//! re-serialized it, or the error that stopped it). Then [`Job`]s go out and [`Outcome`]s come
//! back, several in flight per worker, until the master sends `Stop`. Floats travel as their bit
//! patterns, so an evaluation computed on a worker is bit-identical to one computed locally.
//! Any change to this layout or to a payload struct bumps [`WIRE_VERSION`]; a master and a
//! worker of different versions refuse each other at start-up with a clear error.

use gp_core::{Evaluation, Group};
use serde::{de::DeserializeOwned, Deserialize, Serialize};

/// First four bytes of every message.
pub const MAGIC: [u8; 4] = *b"EVBW";
/// Version of the header layout and payload structs.
pub const WIRE_VERSION: u16 = 3;
/// Length of the fixed header.
pub const HEADER_LEN: usize = 24;

/// What a message carries.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u8)]
pub enum Kind {
    /// Master to all (broadcast): version and configuration.
    Hello = 1,
    /// Worker to master: ready, or why not.
    Ready = 2,
    /// Master to worker: evaluate one group.
    Job = 3,
    /// Worker to master: the evaluation of one job.
    Outcome = 4,
    /// Master to worker: no more work; exit.
    Stop = 5,
}

impl Kind {
    fn from_u8(b: u8) -> Option<Kind> {
        Some(match b {
            1 => Kind::Hello,
            2 => Kind::Ready,
            3 => Kind::Job,
            4 => Kind::Outcome,
            5 => Kind::Stop,
            _ => return None,
        })
    }
}

/// The master's opening broadcast.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Hello {
    /// `CARGO_PKG_VERSION` of the master's build.
    pub build_version: String,
    /// The resolved run configuration, canonical TOML.
    pub config_toml: String,
    /// Text of the fixed controller (`problem.fixed_from`), which also configures the walker.
    pub fixed_ctl: Option<String>,
    /// Hash of both (see `crate::evolve::run_hash`).
    pub config_hash: u64,
}

/// A worker's answer to [`Hello`].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Ready {
    /// `CARGO_PKG_VERSION` of the worker's build.
    pub build_version: String,
    /// Hash of the configuration as the worker parsed and re-serialized it, with the fixed
    /// controller's text.
    pub config_hash: u64,
    /// Why the worker cannot work (bad configuration, problem construction failed), if so.
    pub error: Option<String>,
}

/// One group to evaluate.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Job {
    /// Generation being evaluated (checked against the master's on return).
    pub generation: u64,
    /// Population index of the group (for log messages).
    pub index: u64,
    /// The group.
    pub group: Group,
    /// The walk's time limit for this job, s, when the run's growing horizon is on
    /// ([`gp_core::Batch::horizon`]).
    pub horizon: Option<f64>,
    /// The fitness case to walk ([`gp_core::Batch::case`]; 0 = the configured walk).
    /// (Version 3.)
    pub case: u32,
}

/// The evaluation of one job.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Outcome {
    /// Generation of the job.
    pub generation: u64,
    /// The evaluation (a failed one, see [`crate::evolve::failed_evaluation`], if it panicked).
    pub evaluation: Evaluation,
    /// The panic message, if the simulation panicked.
    pub failure: Option<String>,
    /// Wall-clock seconds the worker spent evaluating (for timings only, never for results).
    pub seconds: f64,
}

/// A message that cannot be decoded.
#[derive(Debug, PartialEq, thiserror::Error)]
pub enum WireError {
    /// Shorter than the header or than the header says.
    #[error("message truncated: {found} bytes, expected {expected}")]
    Truncated {
        /// Bytes expected.
        expected: usize,
        /// Bytes received.
        found: usize,
    },
    /// Does not start with `EVBW`.
    #[error("not an evobiped message (bad magic)")]
    BadMagic,
    /// Sent by a build with another wire version.
    #[error("wire version {found}, this build speaks version {expected}: master and workers must be the same build")]
    Version {
        /// Version in the message.
        found: u16,
        /// Version of this build.
        expected: u16,
    },
    /// Unknown message kind, or not the kind expected here.
    #[error("unexpected message kind {found} (expected {expected})")]
    Kind {
        /// Kind byte received.
        found: u8,
        /// What was expected.
        expected: String,
    },
    /// The payload does not decode.
    #[error("payload: {0}")]
    Payload(String),
}

/// Encode a message of `kind` for job `job` with `payload`.
pub fn encode<T: Serialize>(kind: Kind, job: u64, payload: &T) -> Vec<u8> {
    let body = bincode::serde::encode_to_vec(payload, bincode::config::standard())
        .expect("wire payloads always serialize");
    let mut out = Vec::with_capacity(HEADER_LEN + body.len());
    out.extend_from_slice(&MAGIC);
    out.extend_from_slice(&WIRE_VERSION.to_le_bytes());
    out.push(kind as u8);
    out.push(0);
    out.extend_from_slice(&job.to_le_bytes());
    out.extend_from_slice(&(body.len() as u64).to_le_bytes());
    out.extend_from_slice(&body);
    out
}

/// A decoded header and the payload bytes behind it.
#[derive(Debug)]
pub struct Message<'a> {
    /// The kind.
    pub kind: Kind,
    /// The job id.
    pub job: u64,
    payload: &'a [u8],
}

impl<'a> Message<'a> {
    /// Check the header of `bytes`.
    pub fn parse(bytes: &'a [u8]) -> Result<Message<'a>, WireError> {
        if bytes.len() < HEADER_LEN {
            return Err(WireError::Truncated {
                expected: HEADER_LEN,
                found: bytes.len(),
            });
        }
        if bytes[0..4] != MAGIC {
            return Err(WireError::BadMagic);
        }
        let version = u16::from_le_bytes([bytes[4], bytes[5]]);
        if version != WIRE_VERSION {
            return Err(WireError::Version {
                found: version,
                expected: WIRE_VERSION,
            });
        }
        let kind = Kind::from_u8(bytes[6]).ok_or_else(|| WireError::Kind {
            found: bytes[6],
            expected: "a known kind".into(),
        })?;
        let job = u64::from_le_bytes(bytes[8..16].try_into().expect("8 bytes"));
        let len = u64::from_le_bytes(bytes[16..24].try_into().expect("8 bytes")) as usize;
        let expected = HEADER_LEN.saturating_add(len);
        if bytes.len() != expected {
            return Err(WireError::Truncated {
                expected,
                found: bytes.len(),
            });
        }
        Ok(Message {
            kind,
            job,
            payload: &bytes[HEADER_LEN..],
        })
    }

    /// Require kind `kind`.
    pub fn expect(self, kind: Kind) -> Result<Message<'a>, WireError> {
        if self.kind != kind {
            return Err(WireError::Kind {
                found: self.kind as u8,
                expected: format!("{kind:?}"),
            });
        }
        Ok(self)
    }

    /// Decode the payload.
    pub fn payload<T: DeserializeOwned>(&self) -> Result<T, WireError> {
        let (value, used) =
            bincode::serde::decode_from_slice(self.payload, bincode::config::standard())
                .map_err(|e| WireError::Payload(e.to_string()))?;
        if used != self.payload.len() {
            return Err(WireError::Payload(format!(
                "decoded {used} of {} payload bytes",
                self.payload.len()
            )));
        }
        Ok(value)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use gp_core::{Func, NodeKind, Tree};

    fn group() -> Group {
        let t = Tree::from_prefix(&[
            NodeKind::Func(Func::Add),
            NodeKind::Var(3),
            NodeKind::Const(-0.0),
        ])
        .unwrap();
        Group::new(vec![
            t,
            Tree::leaf(NodeKind::Const(f64::NAN)),
            Tree::leaf(NodeKind::Const(1.0 / 3.0)),
        ])
    }

    #[test]
    fn every_kind_round_trips_bit_for_bit() {
        let job = Job {
            generation: 7,
            index: 993,
            group: group(),
            horizon: Some(4.5),
            case: 2,
        };
        let bytes = encode(Kind::Job, 42, &job);
        let m = Message::parse(&bytes).unwrap().expect(Kind::Job).unwrap();
        assert_eq!(m.job, 42);
        let back: Job = m.payload().unwrap();
        assert!(back.group.bit_eq(&job.group));
        assert_eq!(
            (back.generation, back.index, back.horizon, back.case),
            (7, 993, Some(4.5), 2)
        );

        let outcome = Outcome {
            generation: 7,
            evaluation: Evaluation::new(0.1 + 0.2)
                .with_score("steps", 3.0)
                .with_score("distance", -1e-300)
                .with_success(true),
            failure: Some("boom".into()),
            seconds: 0.25,
        };
        let bytes = encode(Kind::Outcome, u64::MAX, &outcome);
        let m = Message::parse(&bytes).unwrap();
        assert_eq!((m.kind, m.job), (Kind::Outcome, u64::MAX));
        let back: Outcome = m.payload().unwrap();
        assert_eq!(back, outcome);
        assert_eq!(
            back.evaluation.fitness.to_bits(),
            outcome.evaluation.fitness.to_bits()
        );

        let hello = Hello {
            build_version: "0.1.0".into(),
            config_toml: "[gp]\npopulation_size = 4\n".into(),
            fixed_ctl: Some("f0 = 1.5\n".into()),
            config_hash: 0xdead_beef,
        };
        let back: Hello = Message::parse(&encode(Kind::Hello, 0, &hello))
            .unwrap()
            .payload()
            .unwrap();
        assert_eq!(back, hello);
        let ready = Ready {
            build_version: "0.1.0".into(),
            config_hash: 1,
            error: None,
        };
        let back: Ready = Message::parse(&encode(Kind::Ready, 0, &ready))
            .unwrap()
            .payload()
            .unwrap();
        assert_eq!(back, ready);
        let stop = encode(Kind::Stop, 0, &());
        assert_eq!(stop.len(), HEADER_LEN);
        assert_eq!(Message::parse(&stop).unwrap().kind, Kind::Stop);
    }

    #[test]
    fn bad_messages_are_named() {
        let good = encode(
            Kind::Job,
            1,
            &Job {
                generation: 0,
                index: 0,
                group: group(),
                horizon: None,
                case: 0,
            },
        );
        assert!(matches!(
            Message::parse(&good[..10]),
            Err(WireError::Truncated { .. })
        ));
        assert!(matches!(
            Message::parse(&good[..good.len() - 1]),
            Err(WireError::Truncated { .. })
        ));
        let mut v = good.clone();
        v[4] = 9;
        let e = Message::parse(&v).unwrap_err();
        assert!(matches!(e, WireError::Version { found: 9, .. }));
        assert!(e.to_string().contains("same build"), "{e}");
        let mut m = good.clone();
        m[0] = b'X';
        assert_eq!(Message::parse(&m).unwrap_err(), WireError::BadMagic);
        let mut k = good.clone();
        k[6] = 77;
        assert!(matches!(
            Message::parse(&k),
            Err(WireError::Kind { found: 77, .. })
        ));
        let wrong = Message::parse(&good).unwrap().expect(Kind::Outcome);
        assert!(matches!(wrong, Err(WireError::Kind { found: 3, .. })));
        // A payload of the wrong type does not decode silently.
        let hello = encode(Kind::Hello, 0, &7u8);
        assert!(Message::parse(&hello).unwrap().payload::<Hello>().is_err());
    }
}
