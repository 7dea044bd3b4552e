//! The `Learner` seam: what an update path does, behind one trait, so the
//! trainer keeps the episode loop, the replay buffer and the counters and
//! asks one object for action values, updates, target copies and the
//! tensors of a checkpoint.
//!
//! Two implementations: [`ReferenceLearner`], candle's networks and
//! autograd (what the fast path is tested against), and [`FastLearner`],
//! the hand-written passes over flat buffers of [`crate::fast`]. Both start
//! from the same candle networks drawn from the weight-init stream, name
//! their tensors the same way, and so load each other's checkpoints.
//! [`build`] is the one place that picks between them. A recipe option
//! (a new target, a schedule) is written once in the trainer, or once per
//! learner behind this trait.

mod fast;
mod reference;

use candle_core::{Device, Var};
use candle_nn::VarMap;
use qmix_mixer::Mixer;
use rand_chacha::ChaCha8Rng;

use crate::LearnerError;
use crate::agent::{AgentNetwork, build_agent};
use crate::checkpoint::{AGENT, CheckpointTensors, MIXER, sorted_vars};
use crate::config::{LearnerConfig, TrainConfig};
use crate::profile::Profile;
use crate::replay::Sample;
pub(crate) use crate::shapes::NetworkShapes;
use crate::stats::UpdateStats;
pub(crate) use fast::FastLearner;
#[cfg(test)]
pub(crate) use fast::{PathComparison, both_paths};
pub(crate) use reference::ReferenceLearner;

/// An update path: the online and target networks and their optimiser.
pub(crate) trait Learner: Send {
    /// Writes the online agent's action values (`rows × 9`) of `rows`
    /// observations (`rows × obs_len`, `n_agents` per transition) into `q`.
    fn q_values(
        &mut self,
        obs: &[f32],
        rows: usize,
        n_agents: usize,
        q: &mut Vec<f32>,
    ) -> Result<(), LearnerError>;

    /// One double-Q TD step on `sample`: loss (each transition's squared TD
    /// errors weighted by `sample.weights` where it has them), gradients,
    /// clipping, Adam with learning rate `lr` (the schedule's, at the
    /// trainer's step). Writes each transition's mean absolute TD error
    /// into `td_errors` (`batch` of them, the priorities of prioritised
    /// replay). A non-finite loss or gradient norm is
    /// [`LearnerError::Diverged`] with the update and step counters left 0
    /// (the trainer fills them). With `profile`, the update's phases are
    /// timed into it.
    fn update(
        &mut self,
        sample: &Sample,
        train: &TrainConfig,
        lr: f64,
        td_errors: &mut Vec<f32>,
        profile: Option<&mut Profile>,
    ) -> Result<UpdateStats, LearnerError>;

    /// Copies the online networks into the targets.
    fn update_target(&mut self) -> Result<(), LearnerError>;

    /// Moves the targets towards the online networks: τ·online + (1 − τ)·target.
    fn soft_update_target(&mut self, tau: f64) -> Result<(), LearnerError>;

    /// Online and target networks and the optimiser's moments, named for a
    /// checkpoint (the same names on both paths).
    fn export(&self) -> Result<CheckpointTensors, LearnerError>;

    /// Loads what [`export`](Self::export) wrote, with the optimiser's step count.
    fn import(&mut self, tensors: &CheckpointTensors, adam_steps: u64) -> Result<(), LearnerError>;

    /// Optimiser steps taken (Adam's bias correction depends on it).
    fn adam_steps(&self) -> u64;
}

/// Widths and parameter counts of the networks a trainer built.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct NetworkSizes {
    /// The agent network's layer widths, input first.
    pub agent_widths: Vec<usize>,
    /// Trained parameters of the agent network.
    pub agent_params: usize,
    /// Trained parameters of the mixer (0 for IQL).
    pub mixer_params: usize,
}

/// The learner `config` asks for: the fast path where `train.fast` is set
/// and pays on this CPU, else candle's reference; its networks drawn from
/// `rng` (the weight-init stream), the targets copies of them.
pub(crate) fn build(
    config: &LearnerConfig,
    shapes: NetworkShapes,
    rng: &mut ChaCha8Rng,
) -> Result<(Box<dyn Learner>, NetworkSizes), LearnerError> {
    let reference = ReferenceLearner::new(config, shapes, rng)?;
    let sizes = reference.sizes();
    if takes_fast_path(config) {
        return Ok((Box::new(FastLearner::from_reference(config, shapes, reference)?), sizes));
    }
    Ok((Box::new(reference), sizes))
}

/// Whether a learner of `config` trains and acts on the fast path on this
/// machine: `train.fast` is set and the path pays here, everywhere its
/// products are fused in hardware (AVX-512, AVX2, aarch64, or a build for
/// a CPU with FMA), or where `MVPM_ISA` asks for a path by name. An x86-64
/// CPU without FMA would run the fast path's multiply-adds in software,
/// slower than candle's reference, so it gets the reference. The one
/// decision: training (`build`) and acting (`LearnedPolicy`) both ask it.
pub fn takes_fast_path(config: &LearnerConfig) -> bool {
    config.train.fast && (fast_kernels::isa().fuses_in_hardware() || fast_kernels::Isa::is_forced())
}

/// An agent network and a mixer, with the var map holding both.
pub(crate) struct Networks {
    pub agent: Box<dyn AgentNetwork>,
    pub mixer: Box<dyn Mixer>,
    pub vars: VarMap,
}

/// An agent network and a mixer of `config`'s kinds, drawn from `rng` into a
/// fresh var map (agent first, then mixer).
pub(crate) fn build_networks(
    config: &LearnerConfig,
    shapes: NetworkShapes,
    rng: &mut ChaCha8Rng,
) -> Result<Networks, LearnerError> {
    let device = Device::Cpu;
    let vars = VarMap::new();
    let agent = build_agent(config.agent_kind(), &config.agent, shapes.obs_len, &vars, AGENT, &device, rng)?;
    let mixer =
        qmix_mixer::build(config.mixer_kind(), &config.mixer, shapes.mixer(), &vars, MIXER, &device, rng)?;
    Ok(Networks { agent, mixer, vars })
}

/// (online, target) variable pairs, in name order, for the target copies.
pub(crate) fn paired_vars(online: &VarMap, target: &VarMap) -> Result<Vec<(Var, Var)>, LearnerError> {
    let (online, target) = (sorted_vars(online)?, sorted_vars(target)?);
    if online.len() != target.len() || online.iter().zip(&target).any(|((a, _), (b, _))| a != b) {
        return Err(LearnerError::Config("online and target networks hold different variables".into()));
    }
    Ok(online.into_iter().zip(target).map(|((_, a), (_, b))| (a, b)).collect())
}

/// What the networks say they train (a KAN's knot grids are buffers), named
/// as the var map names them, for the optimiser's checkpoint.
pub(crate) fn named_trainable(
    agent: &dyn AgentNetwork,
    mixer: &dyn Mixer,
    vars: &VarMap,
) -> Result<Vec<(String, Var)>, LearnerError> {
    let trainable: std::collections::HashSet<_> =
        agent.trainable_vars()?.iter().chain(&mixer.trainable_vars()?).map(|v| v.id()).collect();
    let named: Vec<(String, Var)> =
        sorted_vars(vars)?.into_iter().filter(|(_, var)| trainable.contains(&var.id())).collect();
    if named.len() != trainable.len() {
        return Err(LearnerError::Config(format!(
            "{} trainable variables are not in the var map the networks were built into",
            trainable.len() - named.len()
        )));
    }
    Ok(named)
}

/// A diverged update as a learner reports it (the trainer adds its counters).
pub(crate) fn diverged(what: &'static str, value: f64) -> LearnerError {
    LearnerError::Diverged { update: 0, env_steps: 0, what, value }
}
