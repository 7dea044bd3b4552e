//! The fast path behind the `Learner` seam: [`FastEngine`]'s flat buffers
//! do the acting and the updates; the candle var maps it started from stay
//! as the shapes and names of a checkpoint's tensors. For the tests,
//! `both_paths` differentiates one sample on this path and on the
//! reference (here, so the seam's module never imports the fast engine).

use candle_nn::VarMap;

#[cfg(test)]
use super::named_trainable;
use super::{Learner, NetworkShapes, ReferenceLearner, diverged};
use crate::LearnerError;
use crate::checkpoint::{ADAM, CheckpointTensors, Network, load_vars};
use crate::config::{LearnerConfig, TrainConfig};
use crate::fast::FastEngine;
use crate::profile::Profile;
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
    fn q_values(
        &mut self,
        obs: &[f32],
        rows: usize,
        n_agents: usize,
        q: &mut Vec<f32>,
    ) -> Result<(), LearnerError> {
        self.engine.q_values(obs, rows, n_agents, q);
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
        let stats = self
            .engine
            .update(sample, lr, train.grad_norm_clip, profile)
            .map_err(|d| diverged(d.what, d.value))?;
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
}

/// What [`both_paths`] measured on each path: statistics, named gradients
/// of every trained variable, the online agent's action values, and each
/// transition's absolute TD error.
#[cfg(test)]
pub(crate) struct PathComparison {
    pub reference: PathMeasures,
    pub fast: PathMeasures,
}

/// One path's statistics, named gradients, action values and TD errors.
#[cfg(test)]
pub(crate) type PathMeasures = (UpdateStats, Vec<(String, Vec<f32>)>, Vec<f32>, Vec<f32>);

/// `sample` differentiated by `reference` and by a fast engine made from
/// its networks, without a step on either.
#[cfg(test)]
pub(crate) fn both_paths(
    reference: &ReferenceLearner,
    config: &LearnerConfig,
    shapes: NetworkShapes,
    sample: &Sample,
) -> Result<PathComparison, LearnerError> {
    let mut reference_td = Vec::new();
    let (reference_stats, grads) = reference.gradients(sample, Some(&mut reference_td))?;
    let trainable =
        named_trainable(reference.agent.as_ref(), reference.mixer.as_ref(), &reference.online_vars)?;
    let mut reference_grads = Vec::new();
    for (name, var) in &trainable {
        let grad = grads.get(var.as_tensor()).map(|g| g.flatten_all()?.to_vec1::<f32>()).transpose()?;
        reference_grads.push((name.clone(), grad.unwrap_or_else(|| vec![0.0; var.elem_count()])));
    }
    let rows = sample.actions.len();
    let reference_q = crate::acting::q_values(reference.agent.as_ref(), &sample.obs, rows)?;
    let mut engine = FastEngine::new(config, shapes, &reference.online_vars, &reference.target_vars)?;
    let fast_stats = engine.gradients(sample).map_err(|d| diverged(d.what, d.value))?;
    let mut fast_grads = Vec::new();
    for (name, tensor) in engine.gradient_tensors()? {
        fast_grads.push((name, tensor.flatten_all()?.to_vec1::<f32>()?));
    }
    let mut fast_q = Vec::new();
    engine.q_values(&sample.obs, rows, rows / sample.discounts.len().max(1), &mut fast_q);
    let reference_norm = reference.grad_norm(&grads)?;
    Ok(PathComparison {
        reference: (
            UpdateStats { grad_norm: reference_norm, ..reference_stats },
            reference_grads,
            reference_q,
            reference_td,
        ),
        fast: (fast_stats, fast_grads, fast_q, engine.td_errors().to_vec()),
    })
}
