//! The agent network shared by all agents: observation → one value per action.

use candle_core::{DType, Device, Module, Tensor, Var};
use candle_nn::{Linear, VarBuilder, VarMap};
use env_grid::N_ACTIONS;
use kan_layer::{Kan, KanConfig};
use rand::Rng;
use seeded_init::{linear, linear_params, linear_vars};

use crate::LearnerError;
use crate::config::{AgentConfig, AgentKind, LearnerConfig};

/// Maps a batch of observations `(rows, obs_len)` to action values `(rows, 9)`.
///
/// One network serves every agent (its observation carries the agent id and
/// last action), so a whole team, or a whole replay batch of teams, is one
/// forward call.
pub trait AgentNetwork: std::fmt::Debug + Send + Sync {
    /// Action values `[rows, 9]` of observations `[rows, obs_len]`.
    fn forward(&self, obs: &Tensor) -> candle_core::Result<Tensor>;

    /// Trainable parameters.
    fn n_params(&self) -> usize;

    /// The variables an optimiser trains (the KAN's grids are not among
    /// them), sharing storage with the var map the network was built into.
    fn trainable_vars(&self) -> candle_core::Result<Vec<Var>>;

    /// Layer widths from the observation to the action values.
    fn widths(&self) -> &[usize];

    /// A frozen copy for acting with fixed weights, when that is faster
    /// than [`forward`](Self::forward) (the KAN precomputes its fused
    /// weights); `None`: act with `forward`.
    fn frozen(&self) -> candle_core::Result<Option<Box<dyn Module + Send + Sync>>> {
        Ok(None)
    }
}

/// pymarl's feed-forward agent: Linear-ReLU layers, a linear head.
#[derive(Debug, Clone)]
pub struct MlpAgent {
    layers: Vec<Linear>,
    widths: Vec<usize>,
}

impl MlpAgent {
    /// Layers are named `layer{i}` under `prefix`.
    pub fn init(
        widths: &[usize],
        varmap: &VarMap,
        prefix: &str,
        device: &Device,
        rng: &mut impl Rng,
    ) -> candle_core::Result<MlpAgent> {
        let layers = widths
            .windows(2)
            .enumerate()
            .map(|(i, w)| linear(w[0], w[1], varmap, &format!("{prefix}.layer{i}"), device, rng))
            .collect::<Result<_, _>>()?;
        Ok(MlpAgent { layers, widths: widths.to_vec() })
    }
}

/// Parameters of an MLP with these widths.
pub fn mlp_params(widths: &[usize]) -> usize {
    widths.windows(2).map(|w| linear_params(w[0], w[1])).sum()
}

impl AgentNetwork for MlpAgent {
    fn forward(&self, obs: &Tensor) -> candle_core::Result<Tensor> {
        let mut x = obs.clone();
        let last = self.layers.len() - 1;
        for (i, layer) in self.layers.iter().enumerate() {
            x = layer.forward(&x)?;
            if i < last {
                x = x.relu()?;
            }
        }
        Ok(x)
    }

    fn n_params(&self) -> usize {
        mlp_params(&self.widths)
    }

    fn trainable_vars(&self) -> candle_core::Result<Vec<Var>> {
        linear_vars(&self.layers.iter().collect::<Vec<_>>())
    }

    fn widths(&self) -> &[usize] {
        &self.widths
    }
}

/// The KAN-Mix agent: a stack of efficient-kan layers.
#[derive(Debug, Clone)]
pub struct KanAgent {
    kan: Kan,
    widths: Vec<usize>,
}

impl AgentNetwork for KanAgent {
    fn forward(&self, obs: &Tensor) -> candle_core::Result<Tensor> {
        self.kan.forward(obs)
    }

    fn n_params(&self) -> usize {
        self.kan.n_params()
    }

    fn trainable_vars(&self) -> candle_core::Result<Vec<Var>> {
        Ok(self.kan.trainable_vars())
    }

    fn frozen(&self) -> candle_core::Result<Option<Box<dyn Module + Send + Sync>>> {
        Ok(Some(Box::new(self.kan.snapshot()?)))
    }

    fn widths(&self) -> &[usize] {
        &self.widths
    }
}

/// Parameters of a KAN with these widths (base, spline and scaler weights).
pub fn kan_params(config: &KanConfig, widths: &[usize]) -> usize {
    widths.windows(2).map(|w| config.layer_params(w[0], w[1])).sum()
}

/// The KAN layer config of an agent config (efficient-kan's defaults otherwise).
pub fn kan_config(agent: &AgentConfig) -> KanConfig {
    KanConfig::new().with_grid_size(agent.kan_grid_size).with_spline_order(agent.kan_spline_order)
}

/// The widths of the agent network `agent` describes for observations of
/// `obs_len`: the MLP's `[obs, hidden.., 9]`, or the KAN's
/// `[obs, w × (layers − 1), 9]` with `w` from the config or, when absent,
/// the width whose parameter count is closest to that MLP's.
pub fn agent_widths(kind: AgentKind, agent: &AgentConfig, obs_len: usize) -> Vec<usize> {
    let mut mlp = vec![obs_len];
    mlp.extend(&agent.hidden);
    mlp.push(N_ACTIONS);
    match kind {
        AgentKind::Mlp => mlp,
        AgentKind::Kan => {
            let kan_widths = |w: usize| {
                let mut widths = vec![obs_len];
                widths.extend(std::iter::repeat_n(w, agent.kan_layers - 1));
                widths.push(N_ACTIONS);
                widths
            };
            let width = agent.kan_width.unwrap_or_else(|| {
                let target = mlp_params(&mlp) as f64;
                let config = kan_config(agent);
                (1..=1024)
                    .min_by(|&a, &b| {
                        let da = (kan_params(&config, &kan_widths(a)) as f64 - target).abs();
                        let db = (kan_params(&config, &kan_widths(b)) as f64 - target).abs();
                        da.total_cmp(&db)
                    })
                    .unwrap_or(1)
            });
            kan_widths(width)
        }
    }
}

/// Builds a freshly initialised agent network into `varmap` under `prefix`.
pub fn build_agent(
    kind: AgentKind,
    agent: &AgentConfig,
    obs_len: usize,
    varmap: &VarMap,
    prefix: &str,
    device: &Device,
    rng: &mut impl Rng,
) -> Result<Box<dyn AgentNetwork>, LearnerError> {
    let widths = agent_widths(kind, agent, obs_len);
    Ok(match kind {
        AgentKind::Mlp => Box::new(MlpAgent::init(&widths, varmap, prefix, device, rng)?),
        AgentKind::Kan => {
            let vb = VarBuilder::from_varmap(varmap, DType::F32, device).pp(prefix);
            let kan = Kan::init(&kan_config(agent), &widths, vb, rng)?;
            Box::new(KanAgent { kan, widths })
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    #[test]
    fn kan_is_parameter_matched_to_the_mlp() {
        let agent = AgentConfig::default();
        for obs_len in [360, 369, 378] {
            let mlp = mlp_params(&agent_widths(AgentKind::Mlp, &agent, obs_len)) as f64;
            let kan = kan_params(&kan_config(&agent), &agent_widths(AgentKind::Kan, &agent, obs_len)) as f64;
            assert!((kan - mlp).abs() / mlp <= 0.10, "obs {obs_len}: kan {kan} vs mlp {mlp}");
        }
    }

    #[test]
    fn parameter_counts_match_the_networks() {
        let agent = AgentConfig::default();
        for kind in [AgentKind::Mlp, AgentKind::Kan] {
            let varmap = VarMap::new();
            let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
            let net = build_agent(kind, &agent, 40, &varmap, "agent", &Device::Cpu, &mut rng).unwrap();
            let trained: usize = net.trainable_vars().unwrap().iter().map(|v| v.elem_count()).sum();
            assert_eq!(net.n_params(), trained, "{kind:?}");
            let out = net.forward(&Tensor::zeros((5, 40), DType::F32, &Device::Cpu).unwrap()).unwrap();
            assert_eq!(out.dims(), &[5, N_ACTIONS]);
        }
    }
}

/// The networks a config builds, counted without building them.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct NetworkEstimate {
    /// The agent network's widths, input first.
    pub agent_widths: Vec<usize>,
    /// Its trained parameters.
    pub agent_params: usize,
    /// The mixer's trained parameters (0 for IQL).
    pub mixer_params: usize,
    /// The MLP agent's parameters for the same observations (the KAN's
    /// width is matched to it).
    pub mlp_agent_params: usize,
    /// The KAN agent's widths for the same observations.
    pub kan_agent_widths: Vec<usize>,
    /// The KAN agent's parameters.
    pub kan_agent_params: usize,
}

impl LearnerConfig {
    /// The networks this config builds for observations laid out as
    /// `layout`, states of `state_len` and `n_agents` agents, without
    /// building them: what a preflight estimates memory from and a run's
    /// first line reports.
    pub fn network_estimate(
        &self,
        layout: &env_grid::ObsLayout,
        state_len: usize,
        n_agents: usize,
    ) -> NetworkEstimate {
        let obs_len = layout.len();
        let agent_input = layout.own().iter().map(|r| r.len()).sum();
        let mixer = qmix_mixer::MixerShape { n_agents, state_len, agent_input };
        let widths = agent_widths(self.agent_kind(), &self.agent, obs_len);
        let mlp_widths = agent_widths(AgentKind::Mlp, &self.agent, obs_len);
        let kan_widths = agent_widths(AgentKind::Kan, &self.agent, obs_len);
        let kan = kan_params(&kan_config(&self.agent), &kan_widths);
        let mlp = mlp_params(&mlp_widths);
        NetworkEstimate {
            agent_params: match self.agent_kind() {
                AgentKind::Mlp => mlp,
                AgentKind::Kan => kan,
            },
            agent_widths: widths,
            mixer_params: qmix_mixer::mixer_params(self.mixer_kind(), &self.mixer, mixer),
            mlp_agent_params: mlp,
            kan_agent_widths: kan_widths,
            kan_agent_params: kan,
        }
    }
}
