//! [`LearnerError`].

use thiserror::Error;

/// Why training, a checkpoint or a learned policy failed.
#[derive(Debug, Error)]
pub enum LearnerError {
    #[error("config: {0}")]
    Config(String),
    #[error("checkpoint: {0}")]
    Checkpoint(String),
    /// The loss or the gradient stopped being finite: training diverged.
    #[error(
        "training diverged at update {update} (after {env_steps} environment steps): the {what} is {value}; lower train.lr or check the reward scale"
    )]
    Diverged { update: u64, env_steps: u64, what: &'static str, value: f64 },
    /// The stop hook asked for a stop inside a batch (see
    /// `Trainer::set_stop`); the trainer is mid-batch and must be dropped.
    #[error("stopped inside the batch that began after {episodes} episodes")]
    Stopped { episodes: u64 },
    #[error(transparent)]
    Env(#[from] env_grid::EnvError),
    #[error(transparent)]
    Kan(#[from] kan_layer::KanError),
    #[error(transparent)]
    Mixer(#[from] qmix_mixer::MixerError),
    #[error(transparent)]
    Candle(#[from] candle_core::Error),
    #[error(transparent)]
    Io(#[from] std::io::Error),
}
