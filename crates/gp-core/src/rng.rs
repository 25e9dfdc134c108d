//! Derived random streams.
//!
//! Every random draw in the engine comes from a stream that is a pure function of
//! `(run seed, generation, index, purpose)`: the four numbers are hashed with the SplitMix64
//! finaliser into a 256-bit ChaCha8 seed. Nothing carries random state from one generation to
//! the next, so a run does not depend on thread count, evaluation order or where it was resumed
//! from, and a checkpoint needs no generator state.
//!
//! Purposes keep unrelated uses of the same `(generation, index)` apart, e.g. initialising tree
//! `k` of group `i` uses `purpose = Purpose::INIT.at(k)` while breeding operation `i` uses
//! `Purpose::BREED`. Problems that need randomness in evaluation (noise, random starts) should
//! take it from [`stream`] with [`Purpose::EVAL`] and the group's index.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

/// The random generator every operator takes as its first argument.
pub type GpRng = ChaCha8Rng;

/// What a stream is used for; distinct purposes give independent streams.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Purpose(pub u64);

impl Purpose {
    /// Creating the initial trees (combine with the position via [`Purpose::at`]).
    pub const INIT: Purpose = Purpose(1 << 32);
    /// One breeding operation (operator choice, parent selection, crossover/mutation points).
    pub const BREED: Purpose = Purpose(2 << 32);
    /// Randomness a problem uses while evaluating a group.
    pub const EVAL: Purpose = Purpose(3 << 32);

    /// The same purpose specialised to sub-population position `k`.
    pub const fn at(self, k: usize) -> Purpose {
        Purpose(self.0 + k as u64)
    }
}

/// SplitMix64's output finaliser: a bijective 64-bit mixing function.
#[inline]
pub const fn mix64(mut z: u64) -> u64 {
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

const GOLDEN: u64 = 0x9E37_79B9_7F4A_7C15;

/// The random stream for `(seed, generation, index, purpose)`.
pub fn stream(seed: u64, generation: u64, index: u64, purpose: Purpose) -> GpRng {
    ChaCha8Rng::from_seed(stream_seed(seed, generation, index, purpose))
}

/// The 32-byte ChaCha seed of [`stream`]; exposed so other crates can derive the same bytes.
pub fn stream_seed(seed: u64, generation: u64, index: u64, purpose: Purpose) -> [u8; 32] {
    // Chain the inputs through the finaliser, each offset by a different odd constant, so that
    // swapping two inputs (e.g. generation 1 index 2 versus generation 2 index 1) changes the
    // result.
    let mut h = mix64(seed.wrapping_add(GOLDEN));
    h = mix64(h ^ generation.wrapping_add(0xD1B5_4A32_D192_ED03));
    h = mix64(h ^ index.wrapping_add(0xAEF1_7502_108E_F2D9));
    h = mix64(h ^ purpose.0.wrapping_add(0x8CB9_2BA7_2F3D_8DD7));
    // Expand to 256 bits as a SplitMix64 sequence started at h.
    let mut out = [0u8; 32];
    let mut state = h;
    for chunk in out.chunks_exact_mut(8) {
        state = state.wrapping_add(GOLDEN);
        chunk.copy_from_slice(&mix64(state).to_le_bytes());
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::Rng;

    #[test]
    fn streams_are_reproducible_and_distinct() {
        let a: u64 = stream(7, 1, 2, Purpose::BREED).random();
        let b: u64 = stream(7, 1, 2, Purpose::BREED).random();
        assert_eq!(a, b);
        let others = [
            stream(8, 1, 2, Purpose::BREED).random::<u64>(),
            stream(7, 2, 1, Purpose::BREED).random::<u64>(),
            stream(7, 1, 3, Purpose::BREED).random::<u64>(),
            stream(7, 1, 2, Purpose::INIT).random::<u64>(),
            stream(7, 1, 2, Purpose::INIT.at(1)).random::<u64>(),
        ];
        for o in others {
            assert_ne!(a, o);
        }
    }
}
