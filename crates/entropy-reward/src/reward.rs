//! The reward seam: [`RewardModel`] turns the cells seen in a step into
//! gains; the paper's entropy reward and its coverage ablation, and
//! [`RewardKind`] naming them for configs.

use serde::{Deserialize, Serialize};
use strum::{Display, EnumString, IntoStaticStr, VariantArray, VariantNames};

use crate::{Entropy, InfoParams};

/// A free cell seen in the current step, as a reward model sees it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SeenCell {
    /// λ of the cell at the end of the previous step, before this look.
    pub lambda_before: f64,
    /// Steps since the cell was last seen, as of the previous step, capped at
    /// the saturation age ⌈λ_max·T⌉: `lambda_before` is a function of it.
    pub age_before: u32,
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
    /// The entropy of one cell the reward counts.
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

/// [`EntropyReward`] read from a table indexed by the cell's age: λ takes only
/// ⌈λ_max·T⌉ + 1 values, so the logarithms are computed once per episode
/// length instead of once per seen cell. Gains are bit-identical.
#[derive(Debug, Clone, PartialEq)]
pub struct TabulatedEntropyReward {
    table: Vec<f64>,
}

impl TabulatedEntropyReward {
    /// The model with `entropy` on an information map of `params`.
    pub fn new(entropy: Entropy, params: InfoParams) -> Self {
        let table =
            (0..=params.saturation_age()).map(|age| entropy.value(params.lambda_of_age(age))).collect();
        TabulatedEntropyReward { table }
    }
}

impl RewardModel for TabulatedEntropyReward {
    fn gains(&self, cells: &[SeenCell], gains: &mut [f64]) {
        let last = self.table.len() - 1;
        for (cell, gain) in cells.iter().zip(gains) {
            *gain = self.table[(cell.age_before as usize).min(last)];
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
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Default, Serialize, Deserialize)]
#[derive(Display, EnumString, IntoStaticStr, VariantArray, VariantNames)]
#[serde(rename_all = "snake_case")]
#[strum(serialize_all = "snake_case")]
pub enum RewardKind {
    #[default]
    /// The information entropy removed (type 1).
    Entropy,
    /// Newly covered cells (type 2).
    Coverage,
}

impl RewardKind {
    /// The model for this kind, measuring entropy with `entropy` where it matters.
    pub fn model(self, entropy: Entropy, params: InfoParams) -> Box<dyn RewardModel + Send + Sync> {
        match self {
            RewardKind::Entropy => Box::new(TabulatedEntropyReward::new(entropy, params)),
            RewardKind::Coverage => Box::new(CoverageReward),
        }
    }

    /// The name used in configs and traces.
    pub fn name(self) -> &'static str {
        self.into()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn coverage_rewards_first_visits_only() {
        let cells = [
            SeenCell { lambda_before: 0.5, age_before: 5, first_visit: true, n_observers: 1 },
            SeenCell { lambda_before: 0.5, age_before: 5, first_visit: false, n_observers: 2 },
        ];
        let mut gains = [f64::NAN; 2];
        CoverageReward.gains(&cells, &mut gains);
        assert_eq!(gains, [1.0, 0.0]);
    }

    #[test]
    fn entropy_reward_is_entropy_before() {
        let cells = [SeenCell { lambda_before: 0.25, age_before: 1, first_visit: false, n_observers: 1 }];
        let mut gains = [0.0];
        EntropyReward { entropy: Entropy::Bernoulli }.gains(&cells, &mut gains);
        assert_eq!(gains[0], Entropy::Bernoulli.value(0.25));
    }

    #[test]
    fn table_matches_the_formula_bit_for_bit() {
        for (horizon, lambda_max) in [(1000, 0.5), (333, 0.5), (7, 1.0), (400, 0.3)] {
            let params = InfoParams::new(horizon, lambda_max).unwrap();
            for entropy in [Entropy::SingleTerm, Entropy::Bernoulli] {
                let direct = EntropyReward { entropy };
                let table = TabulatedEntropyReward::new(entropy, params);
                let cells: Vec<SeenCell> = (0..=params.saturation_age() + 3)
                    .map(|age| {
                        let capped = age.min(params.saturation_age());
                        SeenCell {
                            lambda_before: params.lambda_of_age(capped),
                            age_before: capped,
                            first_visit: false,
                            n_observers: 1,
                        }
                    })
                    .collect();
                let (mut a, mut b) = (vec![0.0; cells.len()], vec![0.0; cells.len()]);
                direct.gains(&cells, &mut a);
                table.gains(&cells, &mut b);
                assert_eq!(a, b);
            }
        }
    }
}
