//! # gp-core: genetic programming over flat trees, in groups
//!
//! A tree is a flat vector of [`Node`]s in prefix order; each node carries its subtree length,
//! so a subtree is a slice and crossover is a splice. A *group* holds one tree from each of K
//! sub-populations (the paper's heterogeneous populations); selection and evaluation act on
//! groups.
//!
//! This crate knows nothing of physics or MPI: problems plug in through an evaluator interface
//! that scores a batch of groups.

pub mod cases;
pub mod infix;
#[cfg(feature = "jit")]
pub mod jit;
pub mod primitives;
pub mod sexpr;
pub mod tape;
pub mod tree;

// Evolution: initialisation, operators, selection, groups, the engine and its persistence.
pub mod adaptive;
pub mod atomic;
pub mod checkpoint;
pub mod cmaes;
pub mod config;
pub mod engine;
pub mod group;
pub mod init;
pub mod islands;
pub mod memetic;
pub mod niches;
pub mod ops;
pub mod rng;
pub mod select;
pub mod stats;

pub use primitives::{Func, PrimitiveSet, Terminal};
pub use tree::{Node, NodeKind, Tree, TreeError};

pub use checkpoint::{Checkpoint, CheckpointError};
pub use config::{CaseFitness, ConfigError, GpConfig, Restart, RestartScore};
pub use engine::{
    Batch, Engine, EngineError, EngineState, EvalError, Evaluation, Evaluator, RayonEvaluator,
    SerialEvaluator, Termination,
};
pub use group::Group;
pub use select::{Adjust, Selection};
pub use stats::GenerationStats;
