//! [`InfoError`].

use thiserror::Error;

/// What can go wrong when building an [`InfoMap`](crate::InfoMap).
#[derive(Debug, Error, Clone, PartialEq)]
// Each variant\'s #[error] message says what it and its fields are.
#[allow(missing_docs)]
pub enum InfoError {
    /// The horizon T must be at least one step.
    #[error("horizon must be at least 1 step, got {0}")]
    ZeroHorizon(u32),
    /// The horizon must stay far enough from `i32::MAX` for step arithmetic.
    /// The horizon given, and the largest one allowed.
    #[error("horizon {0} is too large (at most {1})")]
    HorizonTooLarge(u32, u32),
    /// λ_max must lie in (0, 1].
    #[error("lambda_max must lie in (0, 1], got {0}")]
    LambdaMaxOutOfRange(f64),
    /// A footprint named a cell index past the end of the map.
    #[error("cell index {cell} is outside the map of {n_cells} cells")]
    CellOutOfRange { cell: u32, n_cells: usize },
    /// A block partition named a block past its count.
    #[error("block {block} is outside a partition of {n_blocks} blocks")]
    BlockOutOfRange { block: u32, n_blocks: usize },
    /// The number of per-agent reward slots differs from the number of footprints.
    #[error("{footprints} footprints but {rewards} agent reward slots")]
    RewardSlots { footprints: usize, rewards: usize },
}
