//! Classic planners for persistent monitoring, behind the
//! [`Policy`](mvpm_policy::Policy) seam of `mvpm-policy`, which learned
//! policies implement too.
//!
//! A policy is asked once per step for one action per agent. It sees the
//! whole [`Env`](env_grid::Env): planners such as the coordinated greedy one
//! read the map, λ and the team's positions; a learned policy would read only
//! each agent's observation through [`Env::write_observation`](env_grid::Env::write_observation).
//! Either way the evaluator drives them identically.
//!
//! - [`RandomPolicy`]: uniform over each agent's available actions.
//! - [`GbnnPolicy`]: the Glasius bio-inspired neural network; a cell's input
//!   is the value of the footprint seen from it (never-seen cells first, seen
//!   ones growing with λ), so the activity field keeps patrolling.
//! - [`DarpPolicy`]: DARP divides the map's 2×2 groups of sensing blocks
//!   (one footprint each, SPEC §14) into one connected, balanced region per
//!   agent ([`darp`]); each agent loops a Spanning Tree Coverage cycle
//!   through its blocks' viewpoints, with detours to the cells the coarse
//!   graining lost, and agents left without a region (one-cell corridors,
//!   where no group is usable) share a tour that sees every cell.
//!   [`DarpPolicy::cell`] is SPEC §10's variant on 2×2 mega cells of map cells.
//! - [`GreedyPolicy`]: agents plan one after another; each takes the move
//!   whose footprint removes the most entropy, not counting cells a teammate
//!   already claimed this step, and heads by shortest path for the most
//!   valuable cell when no move gains anything.
//!
//! Given enough time, every planner but random sees every cell of any
//! valid map (`tests/any_map.rs`, `tests/mazes.rs`); how much of it they see
//! within the paper maps' horizons is measured in docs/BENCHMARKS.md.
//!
//! Randomness comes from the exploration stream of the episode seed, so a
//! policy's draws never disturb the environment's.
//!
//! This crate does no IO and knows nothing of tensors.

#![deny(missing_docs)]
#![forbid(unsafe_code)]
// Library code reports failures as errors; unwrap stays in tests.
#![cfg_attr(not(test), warn(clippy::unwrap_used))]

pub mod darp;
mod darp_policy;
mod gbnn;
mod greedy;
mod paths;
mod random;

use mvpm_policy::{ClassicAlgorithm, Policy};

pub use darp_policy::{DarpPlan, DarpPolicy, DarpScale, MegaGridSummary};
pub use gbnn::GbnnPolicy;
pub use greedy::GreedyPolicy;
pub use random::RandomPolicy;

/// A fresh policy of a classic algorithm.
pub fn policy(algorithm: ClassicAlgorithm) -> Box<dyn Policy> {
    match algorithm {
        ClassicAlgorithm::Random => Box::new(RandomPolicy::default()),
        ClassicAlgorithm::Gbnn => Box::new(GbnnPolicy::default()),
        ClassicAlgorithm::Darp => Box::new(DarpPolicy::default()),
        ClassicAlgorithm::DarpCell => Box::new(DarpPolicy::cell()),
        ClassicAlgorithm::Greedy => Box::new(GreedyPolicy::default()),
    }
}

/// Free cells per agent-step of the horizon above which a team counts as
/// pressed for time: each agent must see more than this many new cells a
/// step on average to cover the map within T (map3 with 3 agents, 2.0; every
/// other paper cell is below 1.0). GBNN and greedy change their exploration
/// then (see their docs).
const PRESSED: f64 = 1.5;

/// Whether the team on `env` is pressed for time (see [`PRESSED`]).
pub(crate) fn pressed_for_time(env: &env_grid::Env) -> bool {
    let cells_per_agent_step =
        env.info().n_free() as f64 / (env.n_agents() as f64 * f64::from(env.horizon()));
    cells_per_agent_step > PRESSED
}
