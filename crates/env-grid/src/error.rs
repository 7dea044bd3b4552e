//! [`MapError`] (a map file that cannot be loaded) and [`EnvError`] (a
//! world or a step that cannot be made).

use thiserror::Error;

use crate::Action;

/// A map file that cannot be loaded. Every message names the file, and the
/// line and column (1-based, as in the file) where that makes sense.
#[derive(Debug, Error, Clone, PartialEq, Eq)]
// Each variant\'s #[error] message says what it and its fields are.
#[allow(missing_docs)]
pub enum MapError {
    #[error("{origin}:{line}:{column}: unknown character {found:?} (expected '.', '#' or 'S')")]
    UnknownChar { origin: String, line: usize, column: usize, found: char },
    #[error(
        "{origin}:{line}:{column}: row has {found} cells but the first row (line {first_line}) has {expected}"
    )]
    RaggedRow { origin: String, line: usize, column: usize, found: usize, expected: usize, first_line: usize },
    #[error("{origin}:{line}:1: empty map: no rows")]
    Empty { origin: String, line: usize },
    #[error(
        "{origin}:{line}:1: blank line inside the map (rows must follow one another; use a `;` comment line)"
    )]
    BlankLine { origin: String, line: usize },
    #[error("{origin}:{line}:{column}: not UTF-8 text (a map holds '.', '#', 'S' and `;` comments)")]
    InvalidUtf8 { origin: String, line: usize, column: usize },
    #[error("{origin}:{line}:{column}: map has no free cell")]
    NoFreeCell { origin: String, line: usize, column: usize },
    #[error(
        "{origin}:{line}:{column}: free cells are not 4-connected: {} components of sizes {} (this cell is in the one of {size})",
        sizes.len(),
        sizes.iter().map(|s| s.to_string()).collect::<Vec<_>>().join(", ")
    )]
    Disconnected { origin: String, line: usize, column: usize, sizes: Vec<usize>, size: usize },
    #[error("{origin}: map of {height}x{width} cells is too large (at most {max} cells)")]
    TooLarge { origin: String, height: usize, width: usize, max: usize },
    #[error("{origin}:{line}:1: MovingAI header: {message}")]
    Header { origin: String, line: usize, message: String },
    #[error(
        "{origin}:{line}:{column}: unknown character {found:?} in a MovingAI map (expected '.', 'G' or 'S' free, '@', 'O', 'T' or 'W' obstacle)"
    )]
    UnknownMovingAi { origin: String, line: usize, column: usize, found: char },
}

/// An environment that cannot be built or stepped.
#[derive(Debug, Error, Clone, PartialEq)]
// Each variant\'s #[error] message says what it and its fields are.
#[allow(missing_docs)]
pub enum EnvError {
    #[error("invalid environment config: {0}")]
    Config(String),
    #[error("at least one agent is needed, got 0")]
    NoAgents,
    #[error("cannot place {n_agents} agents: the map has only {n_free} free cells")]
    TooManyAgents { n_agents: usize, n_free: usize },
    #[error("expected {expected} actions (one per agent), got {found}")]
    ActionCount { expected: usize, found: usize },
    #[error("action index {0} is not an action (0..=8)")]
    InvalidAction(u8),
    #[error("agent {agent_idx} at row {row}, column {col} cannot take action {action:?}")]
    UnavailableAction { agent_idx: usize, action: Action, row: usize, col: usize },
    #[error("the episode ended at step {horizon}; call reset before stepping again")]
    EpisodeOver { horizon: u32 },
    #[error("{what} buffer has {found} elements, expected {expected}")]
    BufferSize { what: &'static str, expected: usize, found: usize },
    #[error("agent index {agent_idx} out of range for {n_agents} agents")]
    AgentIndex { agent_idx: usize, n_agents: usize },
    #[error(transparent)]
    Info(#[from] entropy_reward::InfoError),
}

/// Beside the error it gives, so that `action` needs nothing of this file.
impl TryFrom<u8> for Action {
    type Error = EnvError;

    fn try_from(index: u8) -> Result<Self, Self::Error> {
        Action::from_index(index).ok_or(EnvError::InvalidAction(index))
    }
}
