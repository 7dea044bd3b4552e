//! What one update reports, and their mean over a batch of episodes: a leaf
//! both update paths and the trainer use.

/// Loss and friends of one update.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct UpdateStats {
    /// Mean squared TD error of the batch.
    pub loss: f64,
    /// Global gradient norm before clipping.
    pub grad_norm: f64,
    /// Mean |TD error|.
    pub td_error_abs: f64,
    /// Mean action value of the actions taken.
    pub q_taken_mean: f64,
}

/// The running mean of the updates of one batch of episodes.
#[derive(Debug, Default)]
pub(crate) struct StatsMean {
    sum: UpdateStats,
    n: u64,
}

impl StatsMean {
    pub(crate) fn add(&mut self, s: UpdateStats) {
        self.sum.loss += s.loss;
        self.sum.grad_norm += s.grad_norm;
        self.sum.td_error_abs += s.td_error_abs;
        self.sum.q_taken_mean += s.q_taken_mean;
        self.n += 1;
    }

    /// The mean of one field, `None` before any update.
    pub(crate) fn mean(&self, field: impl Fn(&UpdateStats) -> f64) -> Option<f64> {
        (self.n > 0).then(|| field(&self.sum) / self.n as f64)
    }
}
