use env_grid::{Action, Env};
use thiserror::Error;

/// Why a policy could not choose.
#[derive(Debug, Error, Clone, PartialEq, Eq)]
pub enum PolicyError {
    #[error("expected {expected} action slots (one per agent), got {found}")]
    ActionSlots { expected: usize, found: usize },
    #[error("unknown classic algorithm `{0}` (expected one of: random, gbnn, darp, greedy)")]
    UnknownAlgorithm(String),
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

/// The classic algorithms this crate provides, by name.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ClassicAlgorithm {
    Random,
    Gbnn,
    Darp,
    Greedy,
}

impl ClassicAlgorithm {
    pub const ALL: [ClassicAlgorithm; 4] =
        [ClassicAlgorithm::Random, ClassicAlgorithm::Gbnn, ClassicAlgorithm::Darp, ClassicAlgorithm::Greedy];

    pub fn name(self) -> &'static str {
        match self {
            ClassicAlgorithm::Random => "random",
            ClassicAlgorithm::Gbnn => "gbnn",
            ClassicAlgorithm::Darp => "darp",
            ClassicAlgorithm::Greedy => "greedy",
        }
    }

    pub fn from_name(name: &str) -> Result<Self, PolicyError> {
        Self::ALL
            .into_iter()
            .find(|a| a.name() == name)
            .ok_or_else(|| PolicyError::UnknownAlgorithm(name.into()))
    }

    /// A fresh policy of this algorithm.
    pub fn policy(self) -> Box<dyn Policy> {
        match self {
            ClassicAlgorithm::Random => Box::new(crate::RandomPolicy::default()),
            ClassicAlgorithm::Gbnn => Box::new(crate::GbnnPolicy::default()),
            ClassicAlgorithm::Darp => Box::new(crate::DarpPolicy::default()),
            ClassicAlgorithm::Greedy => Box::new(crate::GreedyPolicy::default()),
        }
    }
}

pub(crate) fn check_slots(env: &Env, actions: &[Action]) -> Result<(), PolicyError> {
    if actions.len() == env.n_agents() {
        Ok(())
    } else {
        Err(PolicyError::ActionSlots { expected: env.n_agents(), found: actions.len() })
    }
}
