//! Named random streams of a seed: every random process of an episode draws from its own
//! stream, derived here from the episode's seed, so that one process never shifts another's
//! draws (the plume does not depend on the robot, a layout not on the wind). The streams are
//! listed in one place so that no two coincide; each derivation is frozen, since recorded
//! results depend on its bytes.

use rand::SeedableRng;
use rand_xoshiro::Xoshiro256PlusPlus;

/// The generator every stream is.
pub type StreamRng = Xoshiro256PlusPlus;

/// Mixed into the seed for the layout's stream (ASCII "layout").
const LAYOUT_MIX: u64 = 0x6c61_796f_7574;

/// A random stream of an episode's seed.
///
/// ```
/// use anfis_osl::base::Stream;
/// use rand::RngExt;
///
/// let (mut a, mut b) = (Stream::Wind.of(7), Stream::Plume.of(7));
/// assert_ne!(a.random::<u64>(), b.random::<u64>());
/// assert_eq!(Stream::Layout.of(7), Stream::Layout.of(7));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stream {
    /// The wind field's boundary noise: the seed itself.
    Wind,
    /// The plume's releases and dispersion: the wind's stream jumped ahead 2^128 draws.
    Plume,
    /// A preset's seeded layout (source, start, mean wind): the seed mixed with a constant.
    Layout,
}

impl Stream {
    /// This stream of `seed`.
    pub fn of(self, seed: u64) -> StreamRng {
        match self {
            Stream::Wind => StreamRng::seed_from_u64(seed),
            Stream::Plume => {
                let mut rng = StreamRng::seed_from_u64(seed);
                rng.jump();
                rng
            }
            Stream::Layout => StreamRng::seed_from_u64(seed ^ LAYOUT_MIX),
        }
    }
}
