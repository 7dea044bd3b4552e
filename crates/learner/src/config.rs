//! The learner's configuration: `[train]`, `[agent]` and `[mixer]` tables
//! of a TOML config, with SPEC §9's defaults. Unknown keys are rejected by
//! name when deserialising.

use qmix_mixer::{MixerConfig, MixerKind};
use serde::{Deserialize, Serialize};

use crate::LearnerError;

/// The four learners of SPEC §9.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub enum Algo {
    #[serde(rename = "iql")]
    Iql,
    #[serde(rename = "vdn")]
    Vdn,
    #[serde(rename = "qmix")]
    Qmix,
    #[serde(rename = "kan-mix")]
    KanMix,
}

impl Algo {
    pub const ALL: [Algo; 4] = [Algo::Iql, Algo::Vdn, Algo::Qmix, Algo::KanMix];

    pub fn name(self) -> &'static str {
        match self {
            Algo::Iql => "iql",
            Algo::Vdn => "vdn",
            Algo::Qmix => "qmix",
            Algo::KanMix => "kan-mix",
        }
    }

    pub fn from_name(name: &str) -> Result<Algo, LearnerError> {
        Algo::ALL
            .into_iter()
            .find(|a| a.name() == name)
            .ok_or_else(|| LearnerError::UnknownAlgorithm(name.into()))
    }

    /// The agent network the algorithm trains.
    pub fn agent_kind(self) -> AgentKind {
        match self {
            Algo::KanMix => AgentKind::Kan,
            _ => AgentKind::Mlp,
        }
    }

    pub fn mixer_kind(self) -> MixerKind {
        match self {
            Algo::Iql => MixerKind::None,
            Algo::Vdn => MixerKind::Vdn,
            Algo::Qmix | Algo::KanMix => MixerKind::Qmix,
        }
    }
}

/// A whole learner config.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LearnerConfig {
    pub algo: Algo,
    #[serde(default)]
    pub train: TrainConfig,
    #[serde(default)]
    pub agent: AgentConfig,
    #[serde(default)]
    pub mixer: MixerParams,
}

impl LearnerConfig {
    /// The defaults of SPEC §9 for `algo`.
    pub fn new(algo: Algo) -> LearnerConfig {
        LearnerConfig {
            algo,
            train: TrainConfig::default(),
            agent: AgentConfig::default(),
            mixer: MixerParams::default(),
        }
    }

    pub fn mixer_config(&self) -> MixerConfig {
        MixerConfig {
            kind: self.algo.mixer_kind(),
            embed: self.mixer.embed,
            hypernet_embed: self.mixer.hypernet_embed,
        }
    }

    /// Checks the ranges serde cannot.
    pub fn validate(&self) -> Result<(), LearnerError> {
        let t = &self.train;
        let bad = |what: &str| Err(LearnerError::Config(what.to_string()));
        if t.env_steps == 0 {
            return bad("train.env_steps must be at least 1");
        }
        if t.n_envs == 0 {
            return bad("train.n_envs must be at least 1");
        }
        if t.batch_size == 0 {
            return bad("train.batch_size must be at least 1");
        }
        if t.buffer_transitions == 0 {
            return bad("train.buffer_transitions must be at least 1");
        }
        if !(t.lr > 0.0 && t.lr.is_finite()) {
            return bad("train.lr must be positive");
        }
        if !(0.0..=1.0).contains(&t.gamma) {
            return bad("train.gamma must be in [0, 1]");
        }
        if !(0.0..=1.0).contains(&t.epsilon_start) || !(0.0..=1.0).contains(&t.epsilon_finish) {
            return bad("train.epsilon_start and train.epsilon_finish must be in [0, 1]");
        }
        if t.target_update_interval == 0 {
            return bad("train.target_update_interval must be at least 1");
        }
        if t.grad_norm_clip.is_nan() || t.grad_norm_clip <= 0.0 {
            return bad("train.grad_norm_clip must be positive");
        }
        if t.update_interval == 0 {
            return bad("train.update_interval must be at least 1");
        }
        if self.agent.hidden.is_empty() || self.agent.hidden.contains(&0) {
            return bad("agent.hidden must list at least one positive width");
        }
        if self.agent.kan_layers < 1 {
            return bad("agent.kan_layers must be at least 1");
        }
        if self.agent.kan_width == Some(0) {
            return bad("agent.kan_width must be positive");
        }
        if self.mixer.embed == 0 || self.mixer.hypernet_embed == 0 {
            return bad("mixer.embed and mixer.hypernet_embed must be positive");
        }
        Ok(())
    }
}

/// `[train]`: budgets and optimisation.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct TrainConfig {
    /// The training budget in environment steps (summed over the batch).
    pub env_steps: u64,
    /// Environments stepped together; episodes of the batch start and end together.
    pub n_envs: usize,
    /// Transitions per update (paper Table 1: 128).
    pub batch_size: usize,
    /// Replay capacity in transitions, rounded to whole episodes.
    pub buffer_transitions: usize,
    /// Transitions in the buffer before updates begin.
    pub learning_starts: usize,
    pub lr: f64,
    pub gamma: f64,
    pub epsilon_start: f64,
    pub epsilon_finish: f64,
    /// Environment steps over which ε falls linearly from start to finish.
    pub epsilon_anneal_steps: u64,
    /// Updates between hard target-network copies.
    pub target_update_interval: u64,
    /// Global gradient-norm clipping threshold.
    pub grad_norm_clip: f64,
    /// Environment steps per update.
    pub update_interval: u64,
    /// Environment steps between greedy evaluations (0: only at the end).
    pub eval_interval: u64,
    /// Greedy episodes per evaluation (0: none).
    pub eval_episodes: u32,
    /// Environment steps between checkpoints (taken at episode boundaries).
    pub checkpoint_interval: u64,
}

impl Default for TrainConfig {
    fn default() -> Self {
        TrainConfig {
            env_steps: 200_000,
            n_envs: 8,
            batch_size: 128,
            buffer_transitions: 50_000,
            learning_starts: 1_000,
            lr: 1e-3,
            gamma: 0.99,
            epsilon_start: 1.0,
            epsilon_finish: 0.05,
            epsilon_anneal_steps: 50_000,
            target_update_interval: 200,
            grad_norm_clip: 10.0,
            update_interval: 8,
            eval_interval: 20_000,
            eval_episodes: 2,
            checkpoint_interval: 20_000,
        }
    }
}

impl TrainConfig {
    /// ε after `env_steps` steps of training.
    pub fn epsilon(&self, env_steps: u64) -> f64 {
        if self.epsilon_anneal_steps == 0 {
            return self.epsilon_finish;
        }
        let frac = (env_steps as f64 / self.epsilon_anneal_steps as f64).min(1.0);
        self.epsilon_start + (self.epsilon_finish - self.epsilon_start) * frac
    }
}

/// Which agent network.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum AgentKind {
    Mlp,
    Kan,
}

/// `[agent]`: the shared agent network.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct AgentConfig {
    /// Hidden widths of the MLP agent (pymarl: 64, 64); the KAN agent is
    /// parameter-matched to the MLP these widths describe.
    pub hidden: Vec<usize>,
    /// KAN layers (paper Table 1: 3).
    pub kan_layers: usize,
    /// Hidden width of every KAN layer; absent: the width whose parameter
    /// count is closest to the MLP agent's.
    pub kan_width: Option<usize>,
    /// G: grid intervals of the KAN splines.
    pub kan_grid_size: usize,
    /// k: spline order.
    pub kan_spline_order: usize,
}

impl Default for AgentConfig {
    fn default() -> Self {
        AgentConfig {
            hidden: vec![64, 64],
            kan_layers: 3,
            kan_width: None,
            kan_grid_size: 5,
            kan_spline_order: 3,
        }
    }
}

/// `[mixer]`: QMIX's widths (ignored by IQL and VDN).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct MixerParams {
    pub embed: usize,
    pub hypernet_embed: usize,
}

impl Default for MixerParams {
    fn default() -> Self {
        let defaults = MixerConfig::default();
        MixerParams { embed: defaults.embed, hypernet_embed: defaults.hypernet_embed }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn epsilon_anneals_linearly() {
        let t = TrainConfig { epsilon_anneal_steps: 100, ..TrainConfig::default() };
        assert_eq!(t.epsilon(0), 1.0);
        assert!((t.epsilon(50) - 0.525).abs() < 1e-12);
        assert!((t.epsilon(1000) - 0.05).abs() < 1e-12);
    }

    #[test]
    fn algorithms_round_trip_by_name() {
        for algo in Algo::ALL {
            assert_eq!(Algo::from_name(algo.name()).unwrap(), algo);
        }
        assert!(Algo::from_name("qtran").is_err());
    }
}
