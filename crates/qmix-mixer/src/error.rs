//! [`MixerError`].

use thiserror::Error;

/// Why a mixer could not be built or run.
#[derive(Debug, Error)]
pub enum MixerError {
    /// A width or count that cannot make a mixer.
    #[error("mixer config: {0}")]
    Config(String),
    /// An error of the candle operations underneath.
    #[error(transparent)]
    Candle(#[from] candle_core::Error),
}
