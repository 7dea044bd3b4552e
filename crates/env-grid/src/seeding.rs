//! One u64 seed, many independent random streams.
//!
//! Every consumer of randomness draws from its own ChaCha8 stream of the same
//! key, so adding a draw in one place (a policy exploring more, a new intruder)
//! never shifts the numbers another place sees. Two algorithms evaluated on the
//! same episode seed therefore face the same start cells and the same intruder
//! schedule.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

/// The consumers of randomness, each with its own stream.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[repr(u64)]
pub enum Stream {
    /// Start cells of an episode.
    Env = 0,
    /// When intruders spawn.
    IntruderSpawn = 1,
    /// Where intruder k spawns and how it moves (indexed by k).
    Intruder = 2,
    /// Exploration of a policy (ε-greedy, random actions).
    Exploration = 3,
    /// Sampling from a replay buffer.
    Replay = 4,
    /// Initial network weights.
    WeightInit = 5,
    /// Seeds of evaluation episodes.
    Evaluation = 6,
}

/// The stream `stream` of `seed`.
pub fn stream_rng(seed: u64, stream: Stream) -> ChaCha8Rng {
    indexed_rng(seed, stream, 0)
}

/// Sub-stream `index` of stream `stream` of `seed` (e.g. one per intruder).
pub fn indexed_rng(seed: u64, stream: Stream, index: u64) -> ChaCha8Rng {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    // The low byte names the consumer, the rest its index: streams never collide.
    rng.set_stream((index << 8) | stream as u64);
    rng
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::Rng;

    #[test]
    fn streams_differ_and_repeat() {
        let a: u64 = stream_rng(7, Stream::Env).random();
        let b: u64 = stream_rng(7, Stream::Exploration).random();
        let c: u64 = indexed_rng(7, Stream::Intruder, 1).random();
        let d: u64 = indexed_rng(7, Stream::Intruder, 2).random();
        assert_ne!(a, b);
        assert_ne!(c, d);
        assert_eq!(a, stream_rng(7, Stream::Env).random::<u64>());
    }
}
