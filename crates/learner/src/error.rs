//! [`LearnerError`].

use thiserror::Error;

/// Why training, a checkpoint or a learned policy failed.
#[derive(Debug, Error)]
pub enum LearnerError {
    #[error("config: {0}")]
    /// A config value out of range; the message names the key.
    Config(String),
    #[error("checkpoint: {0}")]
    /// A checkpoint that does not fit this learner.
    Checkpoint(String),
    /// The loss or the gradient stopped being finite: training diverged.
    #[error(
        "training diverged at update {update} (after {env_steps} environment steps): the {what} is {value}; lower train.lr or check the reward scale"
    )]
    Diverged {
        /// The update that diverged (1-based).
        update: u64,
        /// Environment steps of training then.
        env_steps: u64,
        /// What stopped being finite.
        what: &'static str,
        /// Its value.
        value: f64,
    },
    /// The stop hook asked for a stop inside a batch (see
    /// `Trainer::set_stop`); the trainer is mid-batch and must be dropped.
    #[error("stopped inside the batch that began after {episodes} episodes")]
    /// See [`Trainer::set_stop`](crate::Trainer::set_stop).
    Stopped {
        /// Training episodes before the abandoned batch.
        episodes: u64,
    },
    #[error(transparent)]
    /// The environment refused a step or a reset.
    Env(#[from] env_grid::EnvError),
    #[error(transparent)]
    /// A KAN layer could not be built.
    Kan(#[from] kan_layer::KanError),
    #[error(transparent)]
    /// A mixer could not be built.
    Mixer(#[from] qmix_mixer::MixerError),
    #[error(transparent)]
    /// A tensor operation failed.
    Candle(#[from] candle_core::Error),
    #[error(transparent)]
    /// Reading or writing the replay buffer failed.
    Io(#[from] std::io::Error),
}
