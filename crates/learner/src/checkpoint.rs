//! How a training checkpoint names its tensors, kept in this one place:
//! the online networks under `online.`, the target networks under
//! `target.`, the online networks of the best greedy evaluation so far
//! (`train.keep_best`) under `best.`, Adam's moments under `adam.m.` and
//! `adam.v.`; inside a
//! network, the agent under `agent.` and the mixer under `mixer.`.
//! Everything else (the runner's evaluator, model-cost reports) asks
//! [`CheckpointTensors`] instead of spelling a prefix.

use std::collections::HashMap;

use candle_core::{Tensor, Var};
use candle_nn::VarMap;

use crate::LearnerError;

/// The prefix of the agent network's variables inside a network's var map.
pub(crate) const AGENT: &str = "agent";
/// The prefix of the mixer's variables inside a network's var map.
pub(crate) const MIXER: &str = "mixer";
/// The prefix of the optimiser's moments.
pub(crate) const ADAM: &str = "adam";

/// Which copy of the networks.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Network {
    /// The networks being trained (and acted with).
    Online,
    /// The slowly copied targets of the TD update.
    Target,
    /// The online networks as they were at the best in-training greedy
    /// evaluation (`train.keep_best`), which a policy then acts with.
    Best,
}

impl Network {
    fn prefix(self) -> &'static str {
        match self {
            Network::Online => "online.",
            Network::Target => "target.",
            Network::Best => "best.",
        }
    }
}

/// The tensors of a training checkpoint: networks, targets and optimiser
/// moments, as a safetensors file holds them.
#[derive(Debug, Clone, Default)]
pub struct CheckpointTensors {
    tensors: HashMap<String, Tensor>,
}

impl CheckpointTensors {
    /// Wraps tensors read from a checkpoint file.
    pub fn from_map(tensors: HashMap<String, Tensor>) -> Self {
        CheckpointTensors { tensors }
    }

    /// The tensors by name, for writing.
    pub fn as_map(&self) -> &HashMap<String, Tensor> {
        &self.tensors
    }

    /// Elements of the online mixer's tensors: its trained parameters.
    pub fn mixer_params(&self) -> usize {
        let prefix = format!("{}{MIXER}.", Network::Online.prefix());
        self.tensors.iter().filter(|(name, _)| name.starts_with(&prefix)).map(|(_, t)| t.elem_count()).sum()
    }

    /// Copies of every variable of `varmap` as network `network`.
    pub(crate) fn insert_network(&mut self, network: Network, varmap: &VarMap) -> Result<(), LearnerError> {
        for (name, var) in sorted_vars(varmap)? {
            // A copy, so later updates do not show through.
            self.tensors.insert(format!("{}{name}", network.prefix()), var.as_tensor().copy()?);
        }
        Ok(())
    }

    pub(crate) fn extend(&mut self, tensors: HashMap<String, Tensor>) {
        self.tensors.extend(tensors);
    }

    /// Whether it holds tensors of network `network`.
    pub fn has(&self, network: Network) -> bool {
        self.tensors.keys().any(|name| name.starts_with(network.prefix()))
    }

    /// The tensors of network `from`, named as network `to`.
    pub(crate) fn network_as(&self, from: Network, to: Network) -> CheckpointTensors {
        let tensors = self
            .tensors
            .iter()
            .filter_map(|(name, t)| {
                let rest = name.strip_prefix(from.prefix())?;
                Some((format!("{}{rest}", to.prefix()), t.clone()))
            })
            .collect();
        CheckpointTensors { tensors }
    }
}

/// The variables of a var map in name order.
pub(crate) fn sorted_vars(varmap: &VarMap) -> Result<Vec<(String, Var)>, LearnerError> {
    let data = varmap.data().lock().map_err(|_| LearnerError::Config("var map lock poisoned".into()))?;
    let mut vars: Vec<(String, Var)> = data.iter().map(|(k, v)| (k.clone(), v.clone())).collect();
    vars.sort_by(|a, b| a.0.cmp(&b.0));
    Ok(vars)
}

/// Sets every variable of `varmap` from network `network` of `checkpoint`.
pub(crate) fn load_vars(
    varmap: &VarMap,
    checkpoint: &CheckpointTensors,
    network: Network,
) -> Result<(), LearnerError> {
    for (name, var) in sorted_vars(varmap)? {
        var.set(lookup(&checkpoint.tensors, &format!("{}{name}", network.prefix()), var.dims())?)?;
    }
    Ok(())
}

/// The tensor `key` of a checkpoint, which must have the shape `dims`.
pub(crate) fn lookup<'a>(
    tensors: &'a HashMap<String, Tensor>,
    key: &str,
    dims: &[usize],
) -> Result<&'a Tensor, LearnerError> {
    let t = tensors.get(key).ok_or_else(|| LearnerError::Checkpoint(format!("missing tensor `{key}`")))?;
    if t.dims() != dims {
        return Err(LearnerError::Checkpoint(format!(
            "`{key}` has shape {:?}, expected {dims:?} (was the checkpoint made with another config?)",
            t.dims()
        )));
    }
    Ok(t)
}
