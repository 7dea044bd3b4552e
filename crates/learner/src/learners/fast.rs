//! The fast path behind the `Learner` seam: [`FastEngine`]'s flat buffers
//! do the acting and the updates; the candle var maps it started from stay
//! as the shapes and names of a checkpoint's tensors.

use candle_nn::VarMap;

use super::{Learner, NetworkShapes, ReferenceLearner, diverged};
use crate::LearnerError;
use crate::checkpoint::{ADAM, CheckpointTensors, Network, load_vars};
use crate::config::{LearnerConfig, TrainConfig};
use crate::fast::FastEngine;
use crate::replay::Sample;
use crate::stats::UpdateStats;

/// The fast engine, and the candle var maps its weights are named after.
pub(crate) struct FastLearner {
    engine: FastEngine,
    online_vars: VarMap,
    target_vars: VarMap,
}

impl FastLearner {
    /// The fast twin of `reference`'s networks (weights, targets and all).
    pub(crate) fn from_reference(
        config: &LearnerConfig,
        shapes: NetworkShapes,
        reference: ReferenceLearner,
    ) -> Result<FastLearner, LearnerError> {
        let (online_vars, target_vars) = (reference.online_vars, reference.target_vars);
        let engine = FastEngine::new(config, shapes, &online_vars, &target_vars)?;
        Ok(FastLearner { engine, online_vars, target_vars })
    }
}

impl Learner for FastLearner {
    fn q_values(&mut self, obs: &[f32], rows: usize, q: &mut Vec<f32>) -> Result<(), LearnerError> {
        self.engine.q_values(obs, rows, q);
        Ok(())
    }

    fn update(
        &mut self,
        sample: &Sample,
        train: &TrainConfig,
        lr: f64,
        td_errors: &mut Vec<f32>,
    ) -> Result<UpdateStats, LearnerError> {
        let stats =
            self.engine.update(sample, lr, train.grad_norm_clip).map_err(|d| diverged(d.what, d.value))?;
        td_errors.clear();
        td_errors.extend_from_slice(self.engine.td_errors());
        Ok(stats)
    }

    fn update_target(&mut self) -> Result<(), LearnerError> {
        self.engine.update_target();
        Ok(())
    }

    fn soft_update_target(&mut self, tau: f64) -> Result<(), LearnerError> {
        self.engine.soft_update_target(tau as f32, (1.0 - tau) as f32);
        Ok(())
    }

    fn export(&self) -> Result<CheckpointTensors, LearnerError> {
        self.engine.export(&self.online_vars, &self.target_vars)?;
        let mut out = CheckpointTensors::default();
        out.insert_network(Network::Online, &self.online_vars)?;
        out.insert_network(Network::Target, &self.target_vars)?;
        out.extend(self.engine.moment_tensors(ADAM)?.into_iter().collect());
        Ok(out)
    }

    fn import(&mut self, tensors: &CheckpointTensors, adam_steps: u64) -> Result<(), LearnerError> {
        load_vars(&self.online_vars, tensors, Network::Online)?;
        load_vars(&self.target_vars, tensors, Network::Target)?;
        self.engine.import(&self.online_vars, &self.target_vars)?;
        self.engine.restore_moments(tensors.as_map(), ADAM, adam_steps)
    }

    fn adam_steps(&self) -> u64 {
        self.engine.steps_taken()
    }

    fn is_fast(&self) -> bool {
        true
    }

    #[cfg(test)]
    fn as_any_mut(&mut self) -> &mut dyn std::any::Any {
        self
    }
}
