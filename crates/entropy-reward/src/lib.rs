//! The information side of persistent monitoring: what the team does not know,
//! how fast it forgets, and how much a look is worth.
//!
//! Every cell of the world carries an *existence probability* λ, the chance
//! that an intruder hides there (the paper's eq. 4). A cell that some agent
//! sees drops to λ = 0; an unseen free cell grows by 1/T per step up to λ_max.
//! [`InfoMap`] holds that state for a flat array of cells. It knows nothing of
//! rows, columns or sensors: the environment crate decides which cells an agent
//! sees and hands them over as [`Footprints`], and this crate turns them into
//! rewards.
//!
//! The worth of a look is measured in *entropy* ([`Entropy`]): the paper's
//! single term e(λ) = −λ ln λ, or the full Bernoulli entropy. A
//! [`RewardModel`] turns each newly seen cell into a gain — [`EntropyReward`]
//! (the paper's type 1: the entropy the look removed) or [`CoverageReward`]
//! (type 2: one for a cell seen for the first time). A cell seen by several
//! agents in one step counts once and its gain is split equally between them,
//! so the agents' rewards add up to the team's and no agent earns by shadowing
//! another.
//!
//! λ is stored lazily as the step at which a cell was last seen, so a step
//! costs time in proportion to the cells seen, not to the size of the map, and
//! λ never drifts from its closed form min(λ_max, (t − t_seen)/T).
//!
//! This crate does no IO and depends on no tensor library.

#![deny(missing_docs)]
#![forbid(unsafe_code)]
// Library code reports failures as errors; unwrap stays in tests.
#![cfg_attr(not(test), warn(clippy::unwrap_used))]

mod blocks;
mod entropy;
mod error;
mod footprints;
mod info_map;
mod params;
mod reward;

pub use blocks::Blocks;
pub use entropy::Entropy;
pub use error::InfoError;
pub use footprints::Footprints;
pub use info_map::{CellKind, InfoMap, StepGain};
pub use params::{InfoParams, MAX_HORIZON};
pub use reward::{CoverageReward, EntropyReward, RewardKind, RewardModel, SeenCell, TabulatedEntropyReward};
