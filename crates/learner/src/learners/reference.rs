//! candle's networks and autograd: the update as the paper's PyTorch code
//! writes it, and the reference the fast path is tested against.

use candle_core::{Device, Tensor, Var};
use candle_nn::VarMap;
use qmix_mixer::Mixer;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use super::{
    Learner, NetworkShapes, NetworkSizes, Networks, build_networks, diverged, named_trainable, paired_vars,
};
use crate::LearnerError;
use crate::acting::{double_q_values, q_values};
use crate::adam::Adam;
use crate::agent::AgentNetwork;
use crate::checkpoint::{ADAM, CheckpointTensors, Network, load_vars};
use crate::config::{LearnerConfig, TrainConfig};
use crate::profile::{Laps, Phase, Profile};
use crate::replay::Sample;
use crate::stats::UpdateStats;

/// The online and target networks as candle modules, trained by [`Adam`]
/// over candle's gradients.
pub(crate) struct ReferenceLearner {
    pub(super) agent: Box<dyn AgentNetwork>,
    pub(super) mixer: Box<dyn Mixer>,
    target_agent: Box<dyn AgentNetwork>,
    target_mixer: Box<dyn Mixer>,
    pub(super) online_vars: VarMap,
    pub(super) target_vars: VarMap,
    /// (online, target) variable pairs in name order.
    var_pairs: Vec<(Var, Var)>,
    adam: Adam,
    shapes: NetworkShapes,
}

impl ReferenceLearner {
    /// Networks drawn from `rng`; the targets start as copies.
    pub(crate) fn new(
        config: &LearnerConfig,
        shapes: NetworkShapes,
        rng: &mut ChaCha8Rng,
    ) -> Result<ReferenceLearner, LearnerError> {
        let Networks { agent, mixer, vars: online_vars } = build_networks(config, shapes, rng)?;
        // The target networks' own draws are overwritten by the copy below.
        let mut scratch = ChaCha8Rng::seed_from_u64(0);
        let Networks { agent: target_agent, mixer: target_mixer, vars: target_vars } =
            build_networks(config, shapes, &mut scratch)?;
        let var_pairs = paired_vars(&online_vars, &target_vars)?;
        let adam =
            Adam::new(named_trainable(agent.as_ref(), mixer.as_ref(), &online_vars)?, config.train.lr)?;
        let mut learner = ReferenceLearner {
            agent,
            mixer,
            target_agent,
            target_mixer,
            online_vars,
            target_vars,
            var_pairs,
            adam,
            shapes,
        };
        learner.update_target()?;
        Ok(learner)
    }

    /// Each agent's own features `(batch, n_agents, k)` out of `obs`
    /// (`rows × obs_len`), for a mixer that reads them.
    fn agent_features(&self, obs: &Tensor, batch: usize) -> Result<Option<Tensor>, LearnerError> {
        if self.mixer.agent_input() == 0 {
            return Ok(None);
        }
        let parts = self
            .shapes
            .own_obs
            .iter()
            .filter(|(start, end)| end > start)
            .map(|&(start, end)| obs.narrow(1, start, end - start))
            .collect::<candle_core::Result<Vec<_>>>()?;
        let own = Tensor::cat(&parts, 1)?;
        let n_agents = obs.dim(0)? / batch.max(1);
        Ok(Some(own.reshape((batch, n_agents, self.shapes.own_len()))?))
    }

    pub(crate) fn sizes(&self) -> NetworkSizes {
        NetworkSizes {
            agent_widths: self.agent.widths().to_vec(),
            agent_params: self.agent.n_params(),
            mixer_params: self.mixer.n_params(),
        }
    }

    /// The loss on `sample` and its gradients, through candle's autograd
    /// (`grad_norm` left 0); each transition's mean absolute TD error into
    /// `td_errors` when asked.
    pub(super) fn gradients(
        &self,
        sample: &Sample,
        td_errors: Option<&mut Vec<f32>>,
    ) -> Result<(UpdateStats, candle_core::backprop::GradStore), LearnerError> {
        let NetworkShapes { obs_len, state_len, .. } = self.shapes;
        let batch = sample.discounts.len();
        // A training whose team sizes vary samples one size per batch.
        let n_agents = sample.actions.len() / batch.max(1);
        let rows = batch * n_agents;
        let s = sample;
        let device = Device::Cpu;
        let obs = Tensor::from_slice(&s.obs, (rows, obs_len), &device)?;
        let next_obs = Tensor::from_slice(&s.next_obs, (rows, obs_len), &device)?;
        let state = Tensor::from_slice(&s.state, (batch, state_len), &device)?;
        let next_state = Tensor::from_slice(&s.next_state, (batch, state_len), &device)?;
        let actions = Tensor::from_slice(&s.actions, (rows, 1), &device)?;
        let rewards = Tensor::from_slice(&s.rewards, (batch, s.rewards.len() / batch.max(1)), &device)?;
        let discounts = Tensor::from_slice(&s.discounts, (batch, 1), &device)?;

        // Double Q: the online network picks the next action among the
        // available ones, the target network values it.
        let next_online = self.agent.forward(&next_obs)?.flatten_all()?.to_vec1::<f32>()?;
        let next_target = self.target_agent.forward(&next_obs)?.flatten_all()?.to_vec1::<f32>()?;
        let target_q = Tensor::from_vec(
            double_q_values(&next_online, &next_target, &s.next_avail),
            (batch, n_agents),
            &device,
        )?;
        let next_agents = self.agent_features(&next_obs, batch)?;
        let target_tot = self.target_mixer.mix(&target_q, &next_state, next_agents.as_ref())?.detach();
        // Episodes end only at the time limit, which is not a terminal state
        // of the task, so every target bootstraps.
        let targets = rewards.broadcast_add(&target_tot.broadcast_mul(&discounts)?)?.detach();

        let q_taken = self.agent.forward(&obs)?.gather(&actions, 1)?.reshape((batch, n_agents))?;
        let agents = self.agent_features(&obs, batch)?;
        let q_tot = self.mixer.mix(&q_taken, &state, agents.as_ref())?;
        let td = (q_tot - targets)?;
        let loss = if s.weights.is_empty() {
            td.sqr()?.mean_all()?
        } else {
            let weights = Tensor::from_slice(&s.weights, (batch, 1), &device)?;
            td.sqr()?.broadcast_mul(&weights)?.mean_all()?
        };
        if let Some(td_errors) = td_errors {
            *td_errors = td.abs()?.mean(1)?.to_vec1::<f32>()?;
        }
        let stats = UpdateStats {
            loss: f64::from(loss.to_scalar::<f32>()?),
            grad_norm: 0.0,
            td_error_abs: f64::from(td.abs()?.mean_all()?.to_scalar::<f32>()?),
            q_taken_mean: f64::from(q_taken.mean_all()?.to_scalar::<f32>()?),
        };
        if !stats.loss.is_finite() {
            return Err(diverged("TD loss", stats.loss));
        }
        Ok((stats, loss.backward()?))
    }

    /// The global norm of `grads`, as the update clips it.
    #[cfg(test)]
    pub(super) fn grad_norm(&self, grads: &candle_core::backprop::GradStore) -> Result<f64, LearnerError> {
        Ok(self.adam.grad_norm(grads)?)
    }
}

impl Learner for ReferenceLearner {
    fn q_values(
        &mut self,
        obs: &[f32],
        rows: usize,
        _n_agents: usize,
        q: &mut Vec<f32>,
    ) -> Result<(), LearnerError> {
        *q = q_values(self.agent.as_ref(), obs, rows)?;
        Ok(())
    }

    fn update(
        &mut self,
        sample: &Sample,
        train: &TrainConfig,
        lr: f64,
        td_errors: &mut Vec<f32>,
        profile: Option<&mut Profile>,
    ) -> Result<UpdateStats, LearnerError> {
        // candle's graph is not split into phases: the whole update is one.
        let mut laps = Laps::new(profile);
        self.adam.set_lr(lr);
        let (stats, grads) = self.gradients(sample, Some(td_errors))?;
        let grad_norm = self.adam.grad_norm(&grads)?;
        if !grad_norm.is_finite() {
            return Err(diverged("gradient norm", grad_norm));
        }
        self.adam.step_with_norm(&grads, grad_norm, train.grad_norm_clip)?;
        laps.lap(Phase::ReferenceUpdate);
        Ok(UpdateStats { grad_norm, ..stats })
    }

    fn update_target(&mut self) -> Result<(), LearnerError> {
        for (online, target) in &self.var_pairs {
            target.set(online.as_tensor())?;
        }
        Ok(())
    }

    fn soft_update_target(&mut self, tau: f64) -> Result<(), LearnerError> {
        for (online, target) in &self.var_pairs {
            let mixed = ((online.as_tensor() * tau)? + (target.as_tensor() * (1.0 - tau))?)?;
            target.set(&mixed)?;
        }
        Ok(())
    }

    fn export(&self) -> Result<CheckpointTensors, LearnerError> {
        let mut out = CheckpointTensors::default();
        out.insert_network(Network::Online, &self.online_vars)?;
        out.insert_network(Network::Target, &self.target_vars)?;
        out.extend(self.adam.state_tensors(ADAM));
        Ok(out)
    }

    fn import(&mut self, tensors: &CheckpointTensors, adam_steps: u64) -> Result<(), LearnerError> {
        load_vars(&self.online_vars, tensors, Network::Online)?;
        load_vars(&self.target_vars, tensors, Network::Target)?;
        self.adam.restore(tensors.as_map(), ADAM, adam_steps)
    }

    fn adam_steps(&self) -> u64 {
        self.adam.steps_taken()
    }
}
