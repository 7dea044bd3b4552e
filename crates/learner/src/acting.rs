//! Greedy action selection over masked action values, shared by learned
//! policies, the trainer's ε-greedy rollouts and its evaluations.

use candle_core::{Device, Tensor};
use env_grid::{Action, Env, N_ACTIONS};

use crate::LearnerError;
use crate::agent::AgentNetwork;

/// The available action with the largest value in each row of `q`
/// (`rows × 9`), masks `avail` (`rows × 9`, 1 = available); ties go to the
/// lowest index, rows with nothing available to `Stay`.
pub fn masked_argmax(q: &[f32], avail: &[u8], out: &mut [u32]) {
    for (row, slot) in out.iter_mut().enumerate() {
        let mut best = 0u32;
        let mut best_q = f32::NEG_INFINITY;
        for a in 0..N_ACTIONS {
            if avail[row * N_ACTIONS + a] != 0 && q[row * N_ACTIONS + a] > best_q {
                best_q = q[row * N_ACTIONS + a];
                best = a as u32;
            }
        }
        *slot = best;
    }
}

/// Double Q-learning's bootstrap values: per row (`rows × 9` inputs), the
/// target network's value of the action the online network ranks best
/// among the available ones.
pub(crate) fn double_q_values(next_online: &[f32], next_target: &[f32], next_avail: &[u8]) -> Vec<f32> {
    let rows = next_online.len() / N_ACTIONS;
    let mut best = vec![0u32; rows];
    masked_argmax(next_online, next_avail, &mut best);
    best.iter().enumerate().map(|(row, &a)| next_target[row * N_ACTIONS + a as usize]).collect()
}

/// Action values of a batch of observations as a flat `rows × 9` vector.
pub(crate) fn q_values(agent: &dyn AgentNetwork, obs: &[f32], rows: usize) -> candle_core::Result<Vec<f32>> {
    let obs_len = obs.len() / rows.max(1);
    let x = Tensor::from_slice(obs, (rows, obs_len), &Device::Cpu)?;
    agent.forward(&x)?.flatten_all()?.to_vec1::<f32>()
}

/// The buffers of greedy team decisions: each agent's observation, mask and
/// choice. Learned policies and the trainer's evaluations both act through it.
#[derive(Debug, Default)]
pub(crate) struct GreedyActor {
    obs: Vec<f32>,
    avail: Vec<u8>,
    chosen: Vec<u32>,
    q: Vec<f32>,
}

impl GreedyActor {
    /// Writes each agent's available action of highest value into `actions`;
    /// `forward(obs, rows, q)` writes the action values (`rows × 9`) of the
    /// team's observations (`rows × obs_len`) into `q`, in one call.
    pub(crate) fn act(
        &mut self,
        env: &Env,
        forward: impl FnOnce(&[f32], usize, &mut Vec<f32>) -> Result<(), LearnerError>,
        actions: &mut [Action],
    ) -> Result<(), LearnerError> {
        let n = env.n_agents();
        self.obs.resize(n * env.obs_len(), 0.0);
        self.avail.resize(n * N_ACTIONS, 0);
        self.chosen.resize(n, 0);
        env.write_observations(&mut self.obs)?;
        env.write_available(&mut self.avail)?;
        forward(&self.obs, n, &mut self.q)?;
        masked_argmax(&self.q, &self.avail, &mut self.chosen);
        for (slot, &a) in actions.iter_mut().zip(&self.chosen) {
            *slot = Action::ALL[a as usize];
        }
        Ok(())
    }
}

/// [`GreedyActor::act`]'s `forward` for a candle module.
pub(crate) fn module_forward(
    module: impl FnOnce(&Tensor) -> candle_core::Result<Tensor>,
    obs: &[f32],
    rows: usize,
    q: &mut Vec<f32>,
) -> Result<(), LearnerError> {
    let x = Tensor::from_slice(obs, (rows, obs.len() / rows.max(1)), &Device::Cpu)?;
    *q = module(&x)?.flatten_all()?.to_vec1::<f32>()?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn double_q_takes_the_target_value_of_the_online_choice() {
        // Row 0: online prefers action 2, but it is unavailable, so action 5
        // (next best available) is chosen and the target's value of 5 is used.
        let mut online = vec![0f32; 2 * N_ACTIONS];
        let mut target = vec![0f32; 2 * N_ACTIONS];
        let mut avail = vec![1u8; 2 * N_ACTIONS];
        online[2] = 9.0;
        online[5] = 3.0;
        avail[2] = 0;
        target[5] = -1.5;
        target[2] = 100.0;
        // Row 1: online prefers 7; the target's own maximum (action 0) is ignored.
        online[N_ACTIONS + 7] = 1.0;
        target[N_ACTIONS + 7] = 0.25;
        target[N_ACTIONS] = 50.0;
        assert_eq!(double_q_values(&online, &target, &avail), vec![-1.5, 0.25]);
    }

    #[test]
    fn argmax_skips_unavailable_actions() {
        let mut q = vec![0f32; 18];
        q[3] = 5.0;
        q[4] = 2.0;
        q[9 + 8] = -1.0;
        let mut avail = vec![1u8; 18];
        avail[3] = 0;
        avail[9..17].fill(0);
        let mut out = [0u32; 2];
        masked_argmax(&q, &avail, &mut out);
        assert_eq!(out, [4, 8]);
    }
}
