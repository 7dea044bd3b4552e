//! The seam between the world and whatever chooses the agents' actions.
//!
//! A [`Policy`] is asked once per step for one action per agent. It sees the
//! whole [`Env`]: a classic planner (`baselines-classic`) reads the map, λ and
//! the team's positions; a learned policy (`learner`) reads only each agent's
//! observation. Either way the evaluator, `mvpm rollout` and the experiment
//! drive them identically, through this trait alone, so neither side depends
//! on the other.
//!
//! The crate also names the algorithms: [`ClassicAlgorithm`],
//! [`LearnerAlgorithm`] and [`Algorithm`], the eight of SPEC §9 in table
//! order. Their names (`random`, `kan-mix`, …) come from one place, strum's
//! derives, which give `Display`, `FromStr` and the list of names that
//! command-line parsers offer; serde spells them the same.
//!
//! This crate does no IO and knows nothing of tensors.

#![deny(missing_docs)]
#![forbid(unsafe_code)]

mod algorithm;

use env_grid::{Action, Env};
use thiserror::Error;

pub use algorithm::{Algorithm, ClassicAlgorithm, LearnerAlgorithm, UnknownAlgorithm};

/// Why a policy could not choose.
#[derive(Debug, Error, Clone, PartialEq, Eq)]
pub enum PolicyError {
    /// The caller's action buffer has the wrong length.
    #[error("expected {expected} action slots (one per agent), got {found}")]
    ActionSlots {
        /// Agents in the environment.
        expected: usize,
        /// Slots given.
        found: usize,
    },
    /// A policy's own machinery failed (a learned policy's network, say).
    #[error("policy failed: {0}")]
    Failed(String),
}

/// Chooses every agent's action, step after step.
pub trait Policy {
    /// The algorithm's name as configs and reports spell it.
    fn name(&self) -> &'static str;

    /// Starts an episode; `env` has just been reset with `seed`.
    fn reset(&mut self, env: &Env, seed: u64);

    /// Writes one available action per agent into `actions`.
    fn act(&mut self, env: &Env, actions: &mut [Action]) -> Result<(), PolicyError>;
}

/// The check every [`Policy::act`] starts with: one slot per agent.
pub fn check_slots(env: &Env, actions: &[Action]) -> Result<(), PolicyError> {
    if actions.len() == env.n_agents() {
        Ok(())
    } else {
        Err(PolicyError::ActionSlots { expected: env.n_agents(), found: actions.len() })
    }
}
