//! Serde helpers for fixed-length number arrays read from TOML: a wrong element count is an
//! error (serde's `[f64; N]` reads the first N elements of a longer array and drops the rest,
//! so `inertia = [0.04, 0.04, 0.05, 1.0]` was accepted).
//!
//! ```ignore
//! #[serde(deserialize_with = "biped_sim::exact::array")]
//! inertia: [f64; 3],
//! ```

use serde::de::Error as _;
use serde::{Deserialize, Deserializer};

fn exact<E: serde::de::Error, const N: usize>(v: Vec<f64>) -> Result<[f64; N], E> {
    let n = v.len();
    v.try_into()
        .map_err(|_| E::custom(format!("expected an array of {N} numbers, found {n}")))
}

/// `[f64; N]` from an array of exactly N numbers.
pub fn array<'de, D: Deserializer<'de>, const N: usize>(d: D) -> Result<[f64; N], D::Error> {
    exact(Vec::<f64>::deserialize(d)?)
}

/// `Option<[f64; N]>` (with `#[serde(default)]`) from an array of exactly N numbers.
pub fn option_array<'de, D: Deserializer<'de>, const N: usize>(
    d: D,
) -> Result<Option<[f64; N]>, D::Error> {
    Option::<Vec<f64>>::deserialize(d)?.map(exact).transpose()
}

/// `Vec<[f64; N]>` from an array of arrays of exactly N numbers each.
pub fn vec_array<'de, D: Deserializer<'de>, const N: usize>(
    d: D,
) -> Result<Vec<[f64; N]>, D::Error> {
    Vec::<Vec<f64>>::deserialize(d)?
        .into_iter()
        .enumerate()
        .map(|(i, v)| exact(v).map_err(|e: D::Error| D::Error::custom(format!("element {i}: {e}"))))
        .collect()
}
