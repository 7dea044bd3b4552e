//! What a run of an experiment trains and evaluates, named as every
//! summary names its rows: a leaf that the formats (`layout`) and the
//! experiment's grid both read.

use env_grid::RewardKind;
use mvpm_policy::{Algorithm, ClassicAlgorithm, LearnerAlgorithm};

/// What a run trains and evaluates. The derived order is the tables' order:
/// classic planners, then learners, each learner's entropy-reward runs
/// before its ablation with the coverage reward.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum RunKind {
    /// A planner: no training, one evaluation.
    Classic(ClassicAlgorithm),
    /// A learner trained (and scored) with `reward`.
    Learner { algo: LearnerAlgorithm, reward: RewardKind },
}

impl RunKind {
    /// The row name in the summary: the algorithm, with the reward appended
    /// when it is not the default (`kan-mix-coverage`, the Table 5 ablation).
    pub fn label(self) -> String {
        match self {
            RunKind::Classic(a) => a.name().to_string(),
            RunKind::Learner { algo, reward: RewardKind::Entropy } => algo.name().to_string(),
            RunKind::Learner { algo, reward } => format!("{}-{}", algo.name(), reward.name()),
        }
    }

    /// The algorithm that acts.
    pub fn algorithm(self) -> Algorithm {
        match self {
            RunKind::Classic(a) => Algorithm::Classic(a),
            RunKind::Learner { algo, .. } => Algorithm::Learner(algo),
        }
    }

    /// The learner, for runs that train.
    pub fn learner(self) -> Option<(LearnerAlgorithm, RewardKind)> {
        match self {
            RunKind::Learner { algo, reward } => Some((algo, reward)),
            RunKind::Classic(_) => None,
        }
    }

    /// The run kind of a [`label`](Self::label).
    pub fn from_label(label: &str) -> Option<RunKind> {
        if let Ok(classic) = label.parse::<ClassicAlgorithm>() {
            return Some(RunKind::Classic(classic));
        }
        if let Ok(algo) = label.parse::<LearnerAlgorithm>() {
            return Some(RunKind::Learner { algo, reward: RewardKind::Entropy });
        }
        let (algo, reward) = label.rsplit_once('-')?;
        Some(RunKind::Learner { algo: algo.parse().ok()?, reward: reward.parse().ok()? })
    }

    /// The entropy-reward run of a learner.
    pub const fn learner_run(algo: LearnerAlgorithm) -> RunKind {
        RunKind::Learner { algo, reward: RewardKind::Entropy }
    }

    /// The paper's name of its row in Tables 2–4 (none for `greedy`, which
    /// is beyond the paper, or a learner trained with another reward).
    pub fn paper_label(self) -> Option<&'static str> {
        match self {
            RunKind::Learner { reward, .. } if reward != RewardKind::Entropy => None,
            RunKind::Classic(ClassicAlgorithm::Random) => Some("Random"),
            RunKind::Classic(ClassicAlgorithm::Gbnn) => Some("GBNN"),
            RunKind::Classic(ClassicAlgorithm::Darp | ClassicAlgorithm::DarpCell) => Some("DARP"),
            RunKind::Classic(ClassicAlgorithm::Greedy) => None,
            RunKind::Learner { algo: LearnerAlgorithm::Iql, .. } => Some("IQL"),
            RunKind::Learner { algo: LearnerAlgorithm::Vdn, .. } => Some("VDN"),
            RunKind::Learner { algo: LearnerAlgorithm::Qmix, .. } => Some("QMIX"),
            RunKind::Learner { algo: LearnerAlgorithm::KanMix, .. } => Some("KAN-Mix"),
        }
    }
}

impl std::fmt::Display for RunKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.label())
    }
}

/// Written and read as its label (`kan-mix`, `kan-mix-coverage`), as the
/// summaries name their rows.
impl serde::Serialize for RunKind {
    fn serialize<S: serde::Serializer>(&self, out: S) -> Result<S::Ok, S::Error> {
        out.serialize_str(&self.label())
    }
}

impl<'de> serde::Deserialize<'de> for RunKind {
    fn deserialize<D: serde::Deserializer<'de>>(input: D) -> Result<RunKind, D::Error> {
        let label = String::deserialize(input)?;
        RunKind::from_label(&label).ok_or_else(|| serde::de::Error::custom(format!("no algorithm `{label}`")))
    }
}
