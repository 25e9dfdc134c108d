//! # biped-sim: the 3D 12-segment human body
//!
//! Reduced-coordinate rigid-body dynamics, ground contact and passive joint structures of the
//! paper's walker. This crate knows nothing of genetic programming or MPI.
