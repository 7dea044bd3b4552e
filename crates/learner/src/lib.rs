//! Value-decomposition multi-agent Q-learning for persistent monitoring:
//! IQL, VDN, QMIX and the paper's KAN-Mix (QMIX with a KAN agent network).
//!
//! The pieces, each behind a small seam:
//!
//! - an [`AgentNetwork`] shared by all agents (their observations carry the
//!   agent id and last action): [`MlpAgent`] (pymarl's [in, 64, 64, 9]
//!   ReLU network) or [`KanAgent`] (three efficient-kan layers from
//!   `kan-layer`, its width chosen so its parameter count matches the MLP's);
//! - a [`Mixer`](qmix_mixer::Mixer) from `qmix-mixer` (none, VDN, QMIX);
//! - a preallocated [`ReplayBuffer`] of whole episodes, stored compactly;
//! - [`Adam`] with global gradient-norm clipping, whose moments a checkpoint
//!   can hold;
//! - the [`Trainer`], which rolls ε-greedy episodes over an
//!   [`EnvBatch`](env_grid::EnvBatch), learns from double-Q targets with
//!   unavailable actions masked, copies the targets every few updates and
//!   evaluates greedily on episodes that never enter the buffer;
//! - [`LearnedPolicy`], a trained agent network behind the
//!   [`Policy`](mvpm_policy::Policy) seam the classic planners use, so
//!   one evaluator scores every algorithm.
//!
//! All randomness (weights, exploration, replay sampling, episode seeds)
//! derives from one seed through separate ChaCha streams, and a checkpoint
//! ([`CheckpointTensors`] from [`Trainer::checkpoint_tensors`], which alone
//! knows how the tensors are named; counters and generator
//! positions from [`Trainer::state`], the buffer from
//! [`ReplayBuffer::write_to`]) resumes to exactly the run that was never
//! interrupted. This crate does no file IO: the runner decides where bytes go.

#![deny(missing_docs)]
#![cfg_attr(not(test), warn(clippy::unwrap_used))]
#![forbid(unsafe_code)]

mod acting;
mod adam;
mod agent;
mod checkpoint;
mod collector;
mod config;
mod error;
mod fast;
mod learners;
mod policy;
mod profile;
mod replay;
mod shapes;
mod stats;
mod trainer;

pub use acting::masked_argmax;
pub use adam::Adam;
pub use agent::{AgentNetwork, KanAgent, MlpAgent, NetworkEstimate, build_agent};
pub use checkpoint::{CheckpointTensors, Network};
pub use config::{AgentConfig, AgentKind, LearnerConfig, LrSchedule, MAX_TEAM, TrainConfig};
pub use error::LearnerError;
pub use learners::{NetworkSizes, takes_fast_path};
pub use mvpm_policy::LearnerAlgorithm;
pub use policy::LearnedPolicy;
pub use profile::{Phase, PhaseTotals, Profile};
pub use replay::{ReplayBuffer, ReplayShape, Returns, Sample};
pub use stats::UpdateStats;
pub use trainer::{BestEval, Counters, EpisodeRow, RngState, Trainer, TrainerState};
