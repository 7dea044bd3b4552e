//! [`RandomPolicy`]: uniform over each agent's available actions.

use env_grid::seeding::{Stream, stream_rng};
use env_grid::{Action, Env};
use mvpm_policy::{Policy, PolicyError, check_slots};
use rand_chacha::ChaCha8Rng;

/// Uniform over each agent's available actions (the paper's Random row).
#[derive(Debug, Clone)]
pub struct RandomPolicy {
    rng: ChaCha8Rng,
}

impl Default for RandomPolicy {
    fn default() -> Self {
        RandomPolicy { rng: stream_rng(0, Stream::Exploration) }
    }
}

impl Policy for RandomPolicy {
    fn name(&self) -> &'static str {
        "random"
    }

    fn reset(&mut self, _env: &Env, seed: u64) {
        self.rng = stream_rng(seed, Stream::Exploration);
    }

    fn act(&mut self, env: &Env, actions: &mut [Action]) -> Result<(), PolicyError> {
        check_slots(env, actions)?;
        for (action, mask) in actions.iter_mut().zip(env.action_masks()) {
            *action = mask.sample(&mut self.rng);
        }
        Ok(())
    }
}
