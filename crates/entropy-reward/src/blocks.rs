//! Running sums of λ and S_c over partitions of the map ([`Blocks`]) and over
//! all free cells, so that pooled maps and Σλ cost O(1) per block.

use std::sync::Arc;

use crate::{InfoError, InfoParams};

/// A partition of the map's cells into blocks (say k×k squares for pooling)
/// whose sums of λ and S_c the map keeps up to date as it steps.
#[derive(Debug, Clone)]
pub struct Blocks {
    block_of: Arc<[u32]>,
    n_blocks: usize,
}

impl Blocks {
    /// `block_of[cell]` is the block of each cell, or [`Blocks::NONE`].
    pub const NONE: u32 = u32::MAX;

    /// The partition `block_of` describes; every block index must be below `n_blocks`.
    pub fn new(block_of: Arc<[u32]>, n_blocks: usize) -> Result<Self, InfoError> {
        if let Some(&bad) = block_of.iter().find(|&&b| b != Blocks::NONE && b as usize >= n_blocks) {
            return Err(InfoError::BlockOutOfRange { block: bad, n_blocks });
        }
        Ok(Blocks { block_of, n_blocks })
    }

    /// Blocks in the partition.
    pub fn n_blocks(&self) -> usize {
        self.n_blocks
    }
}

/// Running sums over blocks. A free cell is either *growing* (seen less than
/// the saturation age ago: λ = (t − seen_at)/T) or *saturated* (λ = λ_max), so
/// Σλ of a block is (n_growing·t − Σ seen_at)/T + n_saturated·λ_max.
///
/// Counts and step sums are kept in f64, where they are exact (below 2^53),
/// so that reading every block is one vectorisable pass.
#[derive(Debug, Clone)]
pub(crate) struct BlockSums {
    blocks: Blocks,
    pub(crate) n_growing: Vec<f64>,
    pub(crate) sum_seen_at: Vec<f64>,
    pub(crate) n_saturated: Vec<f64>,
    pub(crate) coverage: Vec<f64>,
}

impl BlockSums {
    pub(crate) fn new(blocks: Blocks) -> Self {
        let n = blocks.n_blocks();
        BlockSums {
            blocks,
            n_growing: vec![0.0; n],
            sum_seen_at: vec![0.0; n],
            n_saturated: vec![0.0; n],
            coverage: vec![0.0; n],
        }
    }

    pub(crate) fn clear(&mut self) {
        self.n_growing.fill(0.0);
        self.sum_seen_at.fill(0.0);
        self.n_saturated.fill(0.0);
        self.coverage.fill(0.0);
    }

    #[inline]
    pub(crate) fn block(&self, cell: usize) -> Option<usize> {
        let block = self.blocks.block_of.get(cell).copied().unwrap_or(Blocks::NONE);
        (block != Blocks::NONE).then_some(block as usize)
    }

    #[inline]
    pub(crate) fn seen(&mut self, cell: usize, was_saturated: bool, old_seen_at: i32, t: i32) {
        if let Some(b) = self.block(cell) {
            if was_saturated {
                self.n_saturated[b] -= 1.0;
                self.n_growing[b] += 1.0;
                self.sum_seen_at[b] += f64::from(t);
            } else {
                self.sum_seen_at[b] += f64::from(t - old_seen_at);
            }
        }
    }

    #[inline]
    pub(crate) fn saturated(&mut self, cell: usize, seen_at: i32) {
        if let Some(b) = self.block(cell) {
            self.n_growing[b] -= 1.0;
            self.sum_seen_at[b] -= f64::from(seen_at);
            self.n_saturated[b] += 1.0;
        }
    }

    #[inline]
    pub(crate) fn covered(&mut self, cell: usize, state: f32) {
        if let Some(b) = self.block(cell) {
            self.coverage[b] += f64::from(state);
        }
    }

    #[inline]
    pub(crate) fn lambda_sum(&self, b: usize, t: i32, params: &InfoParams) -> f64 {
        (self.n_growing[b] * f64::from(t) - self.sum_seen_at[b]) * params.inv_horizon
            + self.n_saturated[b] * params.lambda_max()
    }

    pub(crate) fn heap_bytes(&self) -> usize {
        self.n_growing.capacity() * 4 * size_of::<f64>()
    }
}

/// The same running sums over all free cells at once, for Σλ in O(1).
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct TotalSums {
    pub(crate) n_growing: i64,
    pub(crate) sum_seen_at: i64,
    pub(crate) n_saturated: i64,
}

impl TotalSums {
    /// A free cell seen at `t`, last seen at `old_seen_at` (or saturated).
    #[inline]
    pub(crate) fn seen(&mut self, was_saturated: bool, old_seen_at: i32, t: i32) {
        if was_saturated {
            self.n_saturated -= 1;
            self.n_growing += 1;
            self.sum_seen_at += i64::from(t);
        } else {
            self.sum_seen_at += i64::from(t - old_seen_at);
        }
    }

    /// A free cell last seen at `seen_at` reached λ_max.
    #[inline]
    pub(crate) fn saturated(&mut self, seen_at: i32) {
        self.n_growing -= 1;
        self.sum_seen_at -= i64::from(seen_at);
        self.n_saturated += 1;
    }
}
