//! The world of multi-agent visibility-based persistent monitoring (MVPM).
//!
//! Several drones patrol an occupancy [`Grid`] with obstacles. Each sees the
//! (2r+1)×(2r+1) block around it (r = 1: the 3×3 block inscribed in its
//! detection circle). Every free cell carries the probability λ that an
//! intruder hides there; a look resets it to 0 and it grows again by 1/T per
//! step. The team is rewarded for the entropy it removes, and judged by how
//! much it covers and how quickly it catches randomly appearing intruders.
//!
//! A [`World`] is a map plus its [`EnvConfig`], with everything derived from
//! them once (sensor footprints from every cell, the padded cell layout); it is
//! shared read-only. An [`Env`] is one episode's mutable state on a world:
//! agent cells, the information map of the [`entropy_reward`] crate, the live
//! intruders and the metrics. [`EnvBatch`] steps several environments and
//! writes observations, global states and action masks into buffers its
//! caller owns, for learners that act on many episodes at once.
//!
//! The order of a step is the SPEC's (§4): check the actions, move the agents,
//! move the intruders, reward the union of footprints against λ(t−1), update λ
//! and coverage, catch, spawn. A step never allocates once warm, and costs
//! time in proportion to the footprints and observations, plus one pass over
//! the map for the pooled λ map that observations and states share.
//!
//! Randomness comes from [`seeding`]: one u64 seed, a separate ChaCha stream
//! per consumer. The same seed gives the same episode, byte for byte.
//!
//! This crate does no IO: maps are parsed from text the caller has read.

#![deny(missing_docs)]
#![forbid(unsafe_code)]
// Library code reports failures as errors; unwrap stays in tests.
#![cfg_attr(not(test), warn(clippy::unwrap_used))]

mod action;
mod batch;
mod config;
mod env;
mod error;
mod grid;
mod intruder;
pub mod mapgen;
mod metrics;
pub mod observation;
pub mod seeding;
mod sensor;
mod world;

pub use action::{Action, ActionMask, N_ACTIONS};
pub use batch::{BatchBuffers, EnvBatch};
pub use config::{EnvConfig, MAX_RADIUS, StateConfig};
pub use env::{Env, SpawnEvent, StepEvents, StepOutcome};
pub use error::{EnvError, MapError};
pub use grid::{Grid, MAX_CELLS};
pub use mapgen::{MapFamily, MapSpec};

pub use intruder::{Intruder, IntruderConfig, IntruderModel, IntruderSpawn, IntruderSupport, SpawnInView};
pub use metrics::{EpisodeMetrics, MeanMetrics};
pub use observation::{DEFAULT_RESOLUTION, ObsConfig, ObsKind, ObsLayout};
pub use world::World;

pub use entropy_reward::{Entropy, RewardKind};
