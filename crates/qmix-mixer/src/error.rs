use thiserror::Error;

/// Why a mixer could not be built or run.
#[derive(Debug, Error)]
pub enum MixerError {
    #[error("unknown mixer `{0}` (expected one of: none, vdn, qmix)")]
    UnknownKind(String),
    #[error("mixer config: {0}")]
    Config(String),
    #[error(transparent)]
    Candle(#[from] candle_core::Error),
}
