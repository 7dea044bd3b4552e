//! The learner's configuration: `[train]`, `[agent]` and `[mixer]` tables
//! of a TOML config, with SPEC §9's defaults. Unknown keys are rejected by
//! name when deserialising.

use mvpm_policy::LearnerAlgorithm;
use qmix_mixer::{MixerConfig, MixerKind};
use serde::{Deserialize, Serialize};

use crate::LearnerError;

/// A whole learner config.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LearnerConfig {
    /// Which learner: it fixes the agent network and the mixer.
    pub algo: LearnerAlgorithm,
    /// `[train]`: budgets and optimisation.
    #[serde(default)]
    pub train: TrainConfig,
    /// `[agent]`: the shared agent network.
    #[serde(default)]
    pub agent: AgentConfig,
    /// `[mixer]`: QMIX's widths (ignored by IQL and VDN).
    #[serde(default)]
    pub mixer: MixerConfig,
}

impl LearnerConfig {
    /// The defaults of SPEC §9 for `algo`.
    pub fn new(algo: LearnerAlgorithm) -> LearnerConfig {
        LearnerConfig {
            algo,
            train: TrainConfig::default(),
            agent: AgentConfig::default(),
            mixer: MixerConfig::default(),
        }
    }

    /// The agent network the algorithm trains: KAN-Mix's KAN, else the MLP.
    pub fn agent_kind(&self) -> AgentKind {
        match self.algo {
            LearnerAlgorithm::KanMix => AgentKind::Kan,
            LearnerAlgorithm::Iql | LearnerAlgorithm::Vdn | LearnerAlgorithm::Qmix => AgentKind::Mlp,
        }
    }

    /// The mixer the algorithm trains through.
    pub fn mixer_kind(&self) -> MixerKind {
        match self.algo {
            LearnerAlgorithm::Iql => MixerKind::None,
            LearnerAlgorithm::Vdn => MixerKind::Vdn,
            LearnerAlgorithm::Qmix | LearnerAlgorithm::KanMix => MixerKind::Qmix,
        }
    }

    /// Refuses a configuration under which no update could ever happen on
    /// episodes of `horizon` steps: a batch (or `learning_starts`) larger
    /// than the replay buffer holds or than the whole budget, or an update
    /// interval longer than the budget. (A [`Trainer`](crate::Trainer)
    /// accepts them, for callers that drive updates themselves.)
    pub fn check_updates_possible(&self, horizon: usize) -> Result<(), LearnerError> {
        let t = &self.train;
        let ready = t.learning_starts.max(t.batch_size);
        let capacity = crate::ReplayBuffer::capacity_for(t.buffer_transitions, horizon, t.n_envs);
        let which = if t.batch_size >= t.learning_starts {
            format!("train.batch_size = {}", t.batch_size)
        } else {
            format!("train.learning_starts = {}", t.learning_starts)
        };
        let never = |why: String| Err(LearnerError::Config(format!("{why}: no update could ever happen")));
        if ready > capacity {
            return never(format!(
                "{which} exceeds the {capacity} transitions the replay buffer holds (train.buffer_transitions = {}, rounded to whole episodes of {horizon} steps)",
                t.buffer_transitions
            ));
        }
        if ready as u64 > t.env_steps {
            return never(format!("{which} exceeds the training budget train.env_steps = {}", t.env_steps));
        }
        if t.update_interval > t.env_steps {
            return never(format!(
                "train.update_interval = {} exceeds the training budget train.env_steps = {}",
                t.update_interval, t.env_steps
            ));
        }
        if t.n_step > horizon {
            // Every return would end at the episode's end: n-step in name only.
            return Err(LearnerError::Config(format!(
                "train.n_step = {} exceeds the episode's horizon of {horizon} steps; at most {horizon} steps can be summed",
                t.n_step
            )));
        }
        Ok(())
    }

    /// The environment steps training takes for a budget of
    /// `train.env_steps`: whole batches of `n_envs` episodes of `horizon`
    /// steps, so a budget between two batches is rounded up.
    pub fn steps_trained(&self, horizon: usize) -> u64 {
        let batch = (self.train.n_envs * horizon.max(1)) as u64;
        self.train.env_steps.div_ceil(batch) * batch
    }

    /// The most greedy episodes of one evaluation during training.
    pub const MAX_EVAL_EPISODES: u32 = 100_000;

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
        if t.eval_episodes > Self::MAX_EVAL_EPISODES {
            return bad(&format!(
                "train.eval_episodes must be at most {}, got {}",
                Self::MAX_EVAL_EPISODES,
                t.eval_episodes
            ));
        }
        if !(t.target_tau > 0.0 && t.target_tau <= 1.0) {
            return bad("train.target_tau must be in (0, 1] (1: hard target copies)");
        }
        if !(t.reward_scale.is_finite() && t.reward_scale > 0.0) {
            return bad("train.reward_scale must be positive and finite");
        }
        if !(1..=TrainConfig::MAX_N_STEP).contains(&t.n_step) {
            return bad(&format!(
                "train.n_step must be in 1..={}, got {}",
                TrainConfig::MAX_N_STEP,
                t.n_step
            ));
        }
        if let Some(finish) = t.lr_finish
            && !(finish > 0.0 && finish.is_finite())
        {
            return bad("train.lr_finish must be positive");
        }
        if let Some(finish) = t.lr_finish
            && finish > t.lr
        {
            return bad(&format!(
                "train.lr_finish ({finish}) must be at most train.lr ({}): the schedule decays, it never rises",
                t.lr
            ));
        }
        if t.lr_finish.is_none() && !t.lr_schedule.is_linear() {
            return bad(
                "train.lr_schedule = \"cosine\" needs train.lr_finish, the rate it decays to (without it lr stays constant)",
            );
        }
        if t.epsilon_finish > t.epsilon_start {
            return bad(&format!(
                "train.epsilon_finish ({}) must be at most train.epsilon_start ({}): exploration anneals, it never rises",
                t.epsilon_finish, t.epsilon_start
            ));
        }
        if !(0.0..=1.0).contains(&t.priority_alpha) {
            return bad("train.priority_alpha must be in [0, 1] (0: uniform replay)");
        }
        if !(0.0..=1.0).contains(&t.priority_beta) {
            return bad("train.priority_beta must be in [0, 1]");
        }
        if t.keep_best && t.eval_episodes == 0 {
            return bad("train.keep_best needs greedy evaluations to choose from: set train.eval_episodes");
        }
        if t.agent_rewards && self.algo != LearnerAlgorithm::Iql {
            return bad("train.agent_rewards applies to IQL only (a mixer learns from the team reward)");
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
        let kan = kan_layer::KanConfig::MAX_GRID_SIZE;
        if !(1..=kan).contains(&self.agent.kan_grid_size) {
            return bad(&format!(
                "agent.kan_grid_size must be in 1..={kan}, got {}",
                self.agent.kan_grid_size
            ));
        }
        let order = kan_layer::KanConfig::MAX_SPLINE_ORDER;
        if self.agent.kan_spline_order > order {
            return bad(&format!(
                "agent.kan_spline_order must be at most {order}, got {}",
                self.agent.kan_spline_order
            ));
        }
        if self.agent.kan_width == Some(0) {
            return bad("agent.kan_width must be positive");
        }
        if self.mixer.embed == 0 || self.mixer.hypernet_embed == 0 {
            return bad("mixer.embed and mixer.hypernet_embed must be positive");
        }
        if let Some(&n) = t.team_sizes.iter().find(|&&n| !(1..=MAX_TEAM).contains(&n)) {
            return bad(&format!("train.team_sizes: {n} is not a team size in 1..={MAX_TEAM}"));
        }
        if t.team_sizes.windows(2).any(|w| w[0] >= w[1]) {
            return bad("train.team_sizes must list each size once, smallest first");
        }
        if t.team_sizes.len() > 1
            && self.mixer_kind() == MixerKind::Qmix
            && self.mixer.form == qmix_mixer::MixerForm::Slots
        {
            return bad(
                "train.team_sizes with several sizes needs a mixer that takes any team: QMIX's slots are built for one; set mixer.form = \"agents\"",
            );
        }
        Ok(())
    }
}

/// The largest team size `train.team_sizes` may hold.
pub const MAX_TEAM: usize = 32;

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
    /// Adam's learning rate.
    pub lr: f64,
    /// The discount γ.
    pub gamma: f64,
    /// ε at the start of training.
    pub epsilon_start: f64,
    /// ε after `epsilon_anneal_steps`.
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
    /// The fast path (flat buffers, hand-written passes) for updates and
    /// acting; `false` runs everything through candle's autograd, the
    /// reference the fast path is tested against. Both give the same
    /// results up to float rounding, each the same bits on every run.
    /// A CPU whose fast kernels could only fuse in software (x86-64 without
    /// FMA) gets the reference either way: see `Trainer::is_fast`.
    pub fast: bool,
    /// Soft (Polyak) target updates: after every update the targets move
    /// to τ·online + (1 − τ)·target. 1, the paper's recipe: hard copies
    /// every `target_update_interval` updates instead.
    #[serde(skip_serializing_if = "is_one")]
    pub target_tau: f64,
    /// The factor rewards are multiplied by before they enter the TD
    /// targets (paper-fit's rewards are small); returns in `metrics.csv`
    /// and every evaluation stay unscaled.
    #[serde(skip_serializing_if = "is_one")]
    pub reward_scale: f64,
    /// Steps per TD return: the target of (s_t, a_t) is
    /// Σ_{k<n} γᵏ·r_{t+k} + γⁿ·Q(s_{t+n}), fewer steps where the stored
    /// episode ends first. 1, the paper's recipe: one-step double Q.
    #[serde(skip_serializing_if = "is_one_step")]
    pub n_step: usize,
    /// The learning rate at the end of the budget: absent, `lr` throughout
    /// (the paper's); given, `lr` decays to it over `env_steps` along
    /// `lr_schedule`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub lr_finish: Option<f64>,
    /// The shape of the decay to `lr_finish`.
    #[serde(skip_serializing_if = "LrSchedule::is_linear")]
    pub lr_schedule: LrSchedule,
    /// IQL only: each agent learns from its own share of the team reward
    /// (the cells it newly sees) instead of the team's whole reward.
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub agent_rewards: bool,
    /// Prioritised replay's exponent α: transitions are drawn with
    /// probability ∝ (|TD error| + 10⁻⁶)^α. 0, the paper's recipe: uniform
    /// draws.
    #[serde(skip_serializing_if = "is_zero")]
    pub priority_alpha: f64,
    /// Prioritised replay's importance-sampling exponent β at the start of
    /// training; it rises linearly to 1 over `env_steps` (Schaul et al.).
    /// Unused with uniform draws.
    #[serde(skip_serializing_if = "is_default_beta")]
    pub priority_beta: f64,
    /// Keep the online networks of the best in-training greedy evaluation
    /// (`eval_episodes` episodes every `eval_interval` steps, on seeds of
    /// their own) and act with them after training: a checkpoint holds them
    /// beside the online ones. `false`, the paper's: act with the last.
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub keep_best: bool,
    /// Team sizes training draws from: each batch of episodes plays one,
    /// drawn uniformly from the team-draw stream by the batch's first
    /// episode, and its transitions go to a replay share of that size (an
    /// update samples one share, chosen in proportion to what each holds).
    /// Empty, the default: every episode plays the run's one team size.
    /// A set needs observations of one length for every size (the universal
    /// layout) and a mixer that takes any team (IQL, VDN, or QMIX's
    /// `mixer.form = "agents"`).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub team_sizes: Vec<usize>,
}

fn is_zero(x: &f64) -> bool {
    *x == 0.0
}

fn is_default_beta(x: &f64) -> bool {
    *x == TrainConfig::DEFAULT_PRIORITY_BETA
}

fn is_one(x: &f64) -> bool {
    *x == 1.0
}

fn is_one_step(n: &usize) -> bool {
    *n == 1
}

/// How the learning rate falls from `lr` to `lr_finish` over the budget.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum LrSchedule {
    /// In a straight line.
    #[default]
    Linear,
    /// Along half a cosine: slowly at first and at the end.
    Cosine,
}

impl LrSchedule {
    fn is_linear(&self) -> bool {
        *self == LrSchedule::Linear
    }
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
            fast: true,
            target_tau: 1.0,
            reward_scale: 1.0,
            n_step: 1,
            lr_finish: None,
            lr_schedule: LrSchedule::Linear,
            agent_rewards: false,
            priority_alpha: 0.0,
            priority_beta: TrainConfig::DEFAULT_PRIORITY_BETA,
            keep_best: false,
            team_sizes: Vec::new(),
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

    /// The learning rate after `env_steps` steps of training.
    pub fn lr_at(&self, env_steps: u64) -> f64 {
        let Some(finish) = self.lr_finish else { return self.lr };
        let frac = (env_steps as f64 / self.env_steps.max(1) as f64).min(1.0);
        match self.lr_schedule {
            LrSchedule::Linear => self.lr + (finish - self.lr) * frac,
            LrSchedule::Cosine => {
                finish + (self.lr - finish) * 0.5 * (1.0 + (std::f64::consts::PI * frac).cos())
            }
        }
    }

    /// How the replay forms a sample's return: `n_step` rewards discounted by `gamma`.
    pub fn returns(&self) -> crate::Returns {
        crate::Returns { n_step: self.n_step, gamma: self.gamma }
    }

    /// Rewards the replay stores per transition for a team of `n_agents`:
    /// each agent's with `agent_rewards`, else the team's one.
    pub fn reward_width(&self, n_agents: usize) -> usize {
        if self.agent_rewards { n_agents } else { 1 }
    }

    /// Steps per return a TD target may span at most.
    pub const MAX_N_STEP: usize = 1000;

    /// β at the start of training (Schaul et al.'s 0.4).
    pub const DEFAULT_PRIORITY_BETA: f64 = 0.4;

    /// Whether the replay draws by priority.
    pub fn is_prioritised(&self) -> bool {
        self.priority_alpha > 0.0
    }

    /// The importance-sampling exponent after `env_steps` steps: from
    /// `priority_beta` up to 1 at the end of the budget.
    pub fn priority_beta_at(&self, env_steps: u64) -> f64 {
        let frac = (env_steps as f64 / self.env_steps.max(1) as f64).min(1.0);
        self.priority_beta + (1.0 - self.priority_beta) * frac
    }
}

/// Which agent network.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum AgentKind {
    /// pymarl's [in, 64, 64, 9] ReLU network.
    Mlp,
    /// A KAN of efficient-kan layers (the paper's KAN-Mix agent).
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
    fn learning_rates_decay_to_the_finish_over_the_budget() {
        let constant = TrainConfig { env_steps: 100, ..TrainConfig::default() };
        assert_eq!((constant.lr_at(0), constant.lr_at(1000)), (1e-3, 1e-3));
        let linear = TrainConfig { lr_finish: Some(1e-4), ..constant.clone() };
        assert_eq!(linear.lr_at(0), 1e-3);
        assert!((linear.lr_at(50) - 5.5e-4).abs() < 1e-15);
        assert!((linear.lr_at(100) - 1e-4).abs() < 1e-15 && linear.lr_at(500) == linear.lr_at(100));
        let cosine = TrainConfig { lr_schedule: LrSchedule::Cosine, ..linear.clone() };
        assert!((cosine.lr_at(50) - 5.5e-4).abs() < 1e-15, "the midpoint is shared");
        assert!(cosine.lr_at(10) > linear.lr_at(10) && cosine.lr_at(90) < linear.lr_at(90));
        assert!((cosine.lr_at(100) - 1e-4).abs() < 1e-15);
        let mut config = LearnerConfig::new(LearnerAlgorithm::Qmix);
        config.train.lr_finish = Some(0.0);
        assert!(config.validate().unwrap_err().to_string().contains("train.lr_finish"));
        config.train.lr_finish = None;
        config.train.n_step = 0;
        assert!(config.validate().unwrap_err().to_string().contains("train.n_step must be in 1..=1000"));
        // Schedules that rise, or a shape with nothing to decay to, are refused.
        config.train.n_step = 1;
        config.train.lr_finish = Some(2e-3);
        assert!(config.validate().unwrap_err().to_string().contains("never rises"));
        config.train.lr_finish = None;
        config.train.lr_schedule = LrSchedule::Cosine;
        assert!(config.validate().unwrap_err().to_string().contains("needs train.lr_finish"));
        config.train.lr_schedule = LrSchedule::Linear;
        (config.train.epsilon_start, config.train.epsilon_finish) = (0.1, 0.5);
        assert!(config.validate().unwrap_err().to_string().contains("train.epsilon_finish (0.5)"));
        (config.train.epsilon_start, config.train.epsilon_finish) = (1.0, 0.05);
        config.validate().unwrap();
        config.train.n_step = 40;
        let err = config.check_updates_possible(30).unwrap_err().to_string();
        assert!(err.contains("train.n_step = 40 exceeds the episode's horizon of 30"), "{err}");
    }

    #[test]
    fn a_budget_trains_whole_batches() {
        let mut config = LearnerConfig::new(LearnerAlgorithm::Vdn);
        (config.train.env_steps, config.train.n_envs) = (1600, 8);
        assert_eq!(config.steps_trained(1000), 8000);
        config.train.env_steps = 16_000;
        assert_eq!(config.steps_trained(1000), 16_000);
    }

    #[test]
    fn priorities_are_off_by_default_and_beta_rises_to_one() {
        let t = TrainConfig { env_steps: 100, ..TrainConfig::default() };
        assert!(!t.is_prioritised());
        // The paper's recipe writes no priority keys, so its configs read back unchanged.
        let written = toml::to_string(&t).unwrap();
        assert!(!written.contains("priority"), "{written}");
        let t = TrainConfig { priority_alpha: 0.6, ..t };
        assert!(t.is_prioritised() && toml::to_string(&t).unwrap().contains("priority_alpha = 0.6"));
        assert_eq!(t.priority_beta_at(0), 0.4);
        assert!((t.priority_beta_at(50) - 0.7).abs() < 1e-15);
        assert_eq!((t.priority_beta_at(100), t.priority_beta_at(1000)), (1.0, 1.0));
        let mut config = LearnerConfig::new(LearnerAlgorithm::KanMix);
        config.train.priority_alpha = 1.5;
        assert!(config.validate().unwrap_err().to_string().contains("train.priority_alpha"));
        config.train.priority_alpha = 0.6;
        config.train.priority_beta = -0.1;
        assert!(config.validate().unwrap_err().to_string().contains("train.priority_beta"));
    }

    #[test]
    fn configurations_that_never_update_are_refused() {
        let mut config = LearnerConfig::new(LearnerAlgorithm::Qmix);
        config.check_updates_possible(1000).unwrap();
        config.train.batch_size = 100_000;
        config.train.buffer_transitions = 10;
        let err = config.check_updates_possible(100).unwrap_err().to_string();
        assert!(err.contains("train.batch_size = 100000") && err.contains("no update"), "{err}");
        let mut config = LearnerConfig::new(LearnerAlgorithm::Qmix);
        config.train.learning_starts = 300_000;
        config.train.buffer_transitions = 400_000;
        assert!(config.check_updates_possible(1000).unwrap_err().to_string().contains("train.env_steps"));
        let mut config = LearnerConfig::new(LearnerAlgorithm::Vdn);
        config.train.update_interval = 1 << 40;
        assert!(config.check_updates_possible(1000).unwrap_err().to_string().contains("update_interval"));
    }

    #[test]
    fn each_algorithm_has_its_networks() {
        let kinds = |algo| {
            let c = LearnerConfig::new(algo);
            (c.agent_kind(), c.mixer_kind())
        };
        assert_eq!(kinds(LearnerAlgorithm::Iql), (AgentKind::Mlp, MixerKind::None));
        assert_eq!(kinds(LearnerAlgorithm::Vdn), (AgentKind::Mlp, MixerKind::Vdn));
        assert_eq!(kinds(LearnerAlgorithm::Qmix), (AgentKind::Mlp, MixerKind::Qmix));
        assert_eq!(kinds(LearnerAlgorithm::KanMix), (AgentKind::Kan, MixerKind::Qmix));
    }
}
