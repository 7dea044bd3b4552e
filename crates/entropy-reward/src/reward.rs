use serde::{Deserialize, Serialize};

use crate::Entropy;

/// A free cell seen in the current step, as a reward model sees it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SeenCell {
    /// λ of the cell at the end of the previous step, before this look.
    pub lambda_before: f64,
    /// Whether no agent had seen the cell before in this episode.
    pub first_visit: bool,
    /// How many agents see the cell in this step (at least one).
    pub n_observers: u32,
}

/// Turns the cells seen in one step into their gains.
///
/// The gain of a cell is the team's reward for it; [`InfoMap`](crate::InfoMap)
/// splits it between the agents that saw the cell. A model receives the whole
/// step at once, so a dynamically dispatched model costs one call per step.
pub trait RewardModel {
    /// Writes the gain of `cells[k]` into `gains[k]`; both have the same length.
    fn gains(&self, cells: &[SeenCell], gains: &mut [f64]);

    /// The name used in configs and traces.
    fn name(&self) -> &'static str;
}

/// The paper's type-1 reward (eqs. 7–8): the entropy a look removes,
/// g = e(λ_before) − e(0) = e(λ_before).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct EntropyReward {
    pub entropy: Entropy,
}

impl RewardModel for EntropyReward {
    fn gains(&self, cells: &[SeenCell], gains: &mut [f64]) {
        for (cell, gain) in cells.iter().zip(gains) {
            *gain = self.entropy.value(cell.lambda_before);
        }
    }

    fn name(&self) -> &'static str {
        "entropy"
    }
}

/// The paper's type-2 reward (Table 5 ablation): one for each free cell seen for
/// the first time in the episode.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct CoverageReward;

impl RewardModel for CoverageReward {
    fn gains(&self, cells: &[SeenCell], gains: &mut [f64]) {
        for (cell, gain) in cells.iter().zip(gains) {
            *gain = if cell.first_visit { 1.0 } else { 0.0 };
        }
    }

    fn name(&self) -> &'static str {
        "coverage"
    }
}

/// The reward models that configs can name.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RewardKind {
    #[default]
    Entropy,
    Coverage,
}

impl RewardKind {
    /// The model for this kind, measuring entropy with `entropy` where it matters.
    pub fn model(self, entropy: Entropy) -> Box<dyn RewardModel + Send + Sync> {
        match self {
            RewardKind::Entropy => Box::new(EntropyReward { entropy }),
            RewardKind::Coverage => Box::new(CoverageReward),
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            RewardKind::Entropy => "entropy",
            RewardKind::Coverage => "coverage",
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn coverage_rewards_first_visits_only() {
        let cells = [
            SeenCell { lambda_before: 0.5, first_visit: true, n_observers: 1 },
            SeenCell { lambda_before: 0.5, first_visit: false, n_observers: 2 },
        ];
        let mut gains = [f64::NAN; 2];
        CoverageReward.gains(&cells, &mut gains);
        assert_eq!(gains, [1.0, 0.0]);
    }

    #[test]
    fn entropy_reward_is_entropy_before() {
        let cells = [SeenCell { lambda_before: 0.25, first_visit: false, n_observers: 1 }];
        let mut gains = [0.0];
        EntropyReward { entropy: Entropy::Bernoulli }.gains(&cells, &mut gains);
        assert_eq!(gains[0], Entropy::Bernoulli.value(0.25));
    }
}
