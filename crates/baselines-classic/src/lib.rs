//! Classic planners for persistent monitoring, behind the [`Policy`] seam
//! that learned policies implement too.
//!
//! A policy is asked once per step for one action per agent. It sees the
//! whole [`Env`](env_grid::Env): planners such as the coordinated greedy one
//! read the map, λ and the team's positions; a learned policy would read only
//! each agent's observation through [`Env::write_observation`](env_grid::Env::write_observation).
//! Either way the evaluator drives them identically.
//!
//! - [`RandomPolicy`]: uniform over each agent's available actions.
//! - [`GbnnPolicy`]: the Glasius bio-inspired neural network, with cell
//!   inputs that grow with λ so the activity field keeps patrolling.
//! - [`DarpPolicy`]: DARP divides the map's 2×2 mega cells into one
//!   connected, balanced region per agent ([`darp`]); each agent loops a
//!   Spanning Tree Coverage cycle of its region, with detours to the cells
//!   the coarse graining lost.
//! - [`GreedyPolicy`]: agents plan one after another; each takes the move
//!   whose footprint removes the most entropy, not counting cells a teammate
//!   already claimed this step, and heads by shortest path for the most
//!   valuable cell when no move gains anything.
//!
//! Randomness comes from the exploration stream of the episode seed, so a
//! policy's draws never disturb the environment's.
//!
//! This crate does no IO and knows nothing of tensors.

// Library code reports failures as errors; unwrap stays in tests.
#![cfg_attr(not(test), warn(clippy::unwrap_used))]

pub mod darp;
mod darp_policy;
mod gbnn;
mod greedy;
mod paths;
mod policy;
mod random;

pub use darp_policy::{DarpPlan, DarpPolicy, MegaGridSummary};
pub use gbnn::GbnnPolicy;
pub use greedy::GreedyPolicy;
pub use policy::{ClassicAlgorithm, Policy, PolicyError};
pub use random::RandomPolicy;
