//! [`KanError`], and its conversion into candle's error so that `?` works
//! in functions of either result type.

use std::path::PathBuf;

use candle_core::DType;
use thiserror::Error;

/// What can go wrong building, fitting, saving or loading a KAN.
#[derive(Debug, Error)]
pub enum KanError {
    /// A [`KanConfig`](crate::KanConfig) field is out of range; the message names it.
    #[error("invalid KAN config: {0}")]
    Config(String),
    /// The widths of a network cannot describe one: fewer than two, or a zero.
    #[error("invalid KAN widths {widths:?}: {reason}")]
    Widths {
        /// The widths as given.
        widths: Vec<usize>,
        /// What is wrong with them.
        reason: &'static str,
    },
    /// The layer's tensors are of a dtype the fused op does not compute in.
    #[error("KAN layers compute in f32 or f64, not {0:?}")]
    UnsupportedDtype(DType),
    /// The layer was built on a device the fused op has no kernel for.
    #[error(
        "KAN layers run on the CPU only (the fused B-spline op has no {0} kernel): build the layer on Device::Cpu"
    )]
    UnsupportedDevice(String),
    /// The input's last dimension is not the layer's width.
    #[error("expected input of {expected} features in the last dimension, got shape {found:?}")]
    InputShape {
        /// The layer's input width.
        expected: usize,
        /// The shape it was given.
        found: Vec<usize>,
    },
    /// A sample handed to `update_grid` holds NaN or an infinity.
    #[error("update_grid: sample {sample}, input {input} is {value} (samples must be finite)")]
    NonFinite {
        /// Row of the sample.
        sample: usize,
        /// Input (column) of the value.
        input: usize,
        /// The value itself.
        value: f64,
    },
    /// The least-squares fit of the spline coefficients failed.
    #[error("least-squares fit failed: {0}")]
    Fit(String),
    /// A file given to [`Kan::load`](crate::Kan::load) or
    /// [`Kan::save`](crate::Kan::save) could not be used.
    #[error("{}: {message}", path.display())]
    File {
        /// The file.
        path: PathBuf,
        /// What went wrong with it.
        message: String,
    },
    /// An error of the candle operations underneath.
    #[error(transparent)]
    Candle(#[from] candle_core::Error),
}

impl From<KanError> for candle_core::Error {
    fn from(err: KanError) -> Self {
        match err {
            KanError::Candle(inner) => inner,
            other => candle_core::Error::wrap(other),
        }
    }
}
