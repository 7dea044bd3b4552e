//! One u64 seed, many independent random streams.
//!
//! Every consumer of randomness draws from its own ChaCha8 stream of the same
//! key, so adding a draw in one place (a policy exploring more, a new intruder)
//! never shifts the numbers another place sees. Two algorithms evaluated on the
//! same episode seed therefore face the same start cells and the same intruder
//! schedule.

use rand::{Rng, SeedableRng};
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
    /// Generated maps (`mapgen`).
    MapGen = 7,
    /// Which map of a training pool an episode plays (indexed by episode).
    MapDraw = 8,
    /// Which team size of a training's set a batch of episodes plays
    /// (indexed by the batch's first episode).
    TeamDraw = 9,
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

/// The best-scoring of a run of candidates, ties broken uniformly at random
/// by reservoir sampling: each candidate that ties the best so far replaces
/// it with probability 1/(number tied), one draw per tie and none otherwise.
/// Planners and evasive intruders pick their moves through it.
#[derive(Debug, Clone, Copy)]
pub struct TieBreak<T> {
    best: T,
    score: f64,
    tolerance: f64,
    ties: u32,
}

impl<T: Copy> TieBreak<T> {
    /// Starts from `fallback` at `score`: a candidate must beat `score` by
    /// more than `tolerance` to be taken, and scores within `tolerance` of
    /// the best count as ties.
    pub fn new(fallback: T, score: f64, tolerance: f64) -> Self {
        TieBreak { best: fallback, score, tolerance, ties: 0 }
    }

    /// Considers `candidate` at `score`.
    #[inline]
    pub fn offer(&mut self, candidate: T, score: f64, rng: &mut impl Rng) {
        if score > self.score + self.tolerance {
            (self.best, self.score, self.ties) = (candidate, score, 1);
        } else if (score - self.score).abs() <= self.tolerance {
            self.ties += 1;
            if rng.random_range(0..self.ties) == 0 {
                self.best = candidate;
            }
        }
    }

    /// The chosen candidate (the fallback if none was taken).
    pub fn best(&self) -> T {
        self.best
    }

    /// Its score.
    pub fn score(&self) -> f64 {
        self.score
    }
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

    #[test]
    fn ties_are_broken_uniformly() {
        let mut rng = stream_rng(1, Stream::Exploration);
        let mut counts = [0u32; 3];
        for _ in 0..3000 {
            let mut pick = TieBreak::new(usize::MAX, f64::NEG_INFINITY, 1e-12);
            for (k, score) in [2.0, 1.0, 2.0, 0.5, 2.0].into_iter().enumerate() {
                pick.offer(k, score, &mut rng);
            }
            counts[pick.best() / 2] += 1;
        }
        assert!(counts.iter().all(|&c| (900..1100).contains(&c)), "{counts:?}");
    }
}
