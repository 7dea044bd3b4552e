use thiserror::Error;

/// What can go wrong building or running a KAN layer.
#[derive(Debug, Error)]
pub enum KanError {
    #[error("invalid KAN config: {0}")]
    Config(String),
    #[error("a KAN needs at least two widths (input and output), got {0}")]
    Widths(usize),
    #[error("expected input of {expected} features in the last dimension, got shape {found:?}")]
    InputShape { expected: usize, found: Vec<usize> },
    #[error("least-squares fit failed: {0}")]
    Fit(String),
    #[error(transparent)]
    Candle(#[from] candle_core::Error),
}
