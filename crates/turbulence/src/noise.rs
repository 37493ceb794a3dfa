//! The seeded white noise: ChaCha20 (rand_chacha) from the seed, standard normal numbers by
//! rand_distr's ziggurat. ChaCha20's output is defined bit for bit by its specification and the
//! seed expansion (`seed_from_u64`) by rand_core's documented algorithm, so the same seed gives the
//! same numbers on every machine; the generator's whole state is its seed, stream and position,
//! which [`Noise::to_parts`] exposes for FMU state.

use rand_chacha::rand_core::SeedableRng;
use rand_chacha::ChaCha20Rng;
use rand_distr::{Distribution, StandardNormal};

/// A seeded source of independent standard normal numbers.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Noise {
    rng: ChaCha20Rng,
}

/// Everything that determines the generator's future output.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct NoiseParts {
    /// ChaCha20 key: the 32-byte seed expanded from the Integer seed.
    pub key: [u8; 32],
    /// ChaCha20 stream number (0 for a generator made by [`Noise::from_seed`]).
    pub stream: u64,
    /// Position in the key stream, in 32-bit words.
    pub word_pos: u128,
}

impl Noise {
    /// The generator for a seed (the FMU's Integer seed is taken as its 32-bit pattern).
    #[must_use]
    pub fn from_seed(seed: i32) -> Self {
        Self {
            rng: ChaCha20Rng::seed_from_u64(u64::from(seed as u32)),
        }
    }

    /// The next standard normal number.
    pub fn normal(&mut self) -> f64 {
        StandardNormal.sample(&mut self.rng)
    }

    /// The next `N` standard normal numbers, in order.
    pub fn normals<const N: usize>(&mut self) -> [f64; N] {
        std::array::from_fn(|_| self.normal())
    }

    /// The generator's whole state, to save as FMU state.
    #[must_use]
    pub fn to_parts(&self) -> NoiseParts {
        NoiseParts {
            key: self.rng.get_seed(),
            stream: self.rng.get_stream(),
            word_pos: self.rng.get_word_pos(),
        }
    }

    /// The generator at saved parts: the same numbers follow as after [`Noise::to_parts`].
    #[must_use]
    pub fn from_parts(parts: &NoiseParts) -> Self {
        let mut rng = ChaCha20Rng::from_seed(parts.key);
        rng.set_stream(parts.stream);
        rng.set_word_pos(parts.word_pos);
        Self { rng }
    }
}
