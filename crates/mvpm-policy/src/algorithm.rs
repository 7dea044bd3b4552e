//! The names of the algorithms: one strum derive per enum, serde spelling
//! them the same way.

use std::fmt;
use std::str::FromStr;

use serde::{Deserialize, Deserializer, Serialize, Serializer};
use strum::{Display, EnumMessage, EnumString, IntoStaticStr, VariantArray, VariantNames};
use thiserror::Error;

/// The classic planners of `baselines-classic`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[derive(Display, EnumString, IntoStaticStr, VariantArray, VariantNames, EnumMessage)]
#[serde(rename_all = "kebab-case")]
#[strum(serialize_all = "kebab-case")]
pub enum ClassicAlgorithm {
    /// Uniform over each agent's available actions.
    #[strum(message = "uniform over each agent's available actions")]
    Random,
    /// The Glasius bio-inspired neural network, persistent.
    #[strum(message = "Glasius bio-inspired neural network coverage, persistent")]
    Gbnn,
    /// DARP area division and one spanning-tree coverage cycle per region.
    #[strum(message = "DARP area division with one spanning-tree coverage cycle per region")]
    Darp,
    /// Coordinated greedy information gain (beyond the paper).
    #[strum(message = "coordinated greedy information gain")]
    Greedy,
    /// DARP with STC over single map cells (SPEC §10's variant, for
    /// comparison; not in the experiment's default set).
    #[strum(message = "DARP with a spanning-tree cycle over single cells (SPEC 10's variant)")]
    DarpCell,
}

/// The learners of `learner`: a shared agent network and a mixer.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[derive(Display, EnumString, IntoStaticStr, VariantArray, VariantNames, EnumMessage)]
#[serde(rename_all = "kebab-case")]
#[strum(serialize_all = "kebab-case")]
pub enum LearnerAlgorithm {
    /// Independent Q-learning: MLP agent, no mixer.
    #[strum(message = "a trained IQL agent (MLP, no mixer)")]
    Iql,
    /// VDN: MLP agent, sum mixer.
    #[strum(message = "a trained VDN agent (MLP, sum mixer)")]
    Vdn,
    /// QMIX: MLP agent, monotonic hypernetwork mixer.
    #[strum(message = "a trained QMIX agent (MLP, hypernetwork mixer)")]
    Qmix,
    /// The paper's KAN-Mix: KAN agent, QMIX mixer.
    #[strum(message = "a trained KAN-Mix agent (KAN, hypernetwork mixer)")]
    KanMix,
}

impl ClassicAlgorithm {
    /// The name configs, reports and the command line use.
    pub fn name(self) -> &'static str {
        self.into()
    }
}

impl LearnerAlgorithm {
    /// The name configs, reports and the command line use.
    pub fn name(self) -> &'static str {
        self.into()
    }
}

/// Any of the algorithms of SPEC §9.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Algorithm {
    /// A planner that needs no training.
    Classic(ClassicAlgorithm),
    /// A learner, evaluated from a training checkpoint.
    Learner(LearnerAlgorithm),
}

/// A name that is none of the algorithms.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
#[error("unknown algorithm `{0}` (expected one of: {names})", names = Algorithm::names().join(", "))]
pub struct UnknownAlgorithm(pub String);

impl Algorithm {
    /// Every algorithm in the order of the paper's tables: the classic
    /// planners, then the learners.
    pub fn all() -> impl Iterator<Item = Algorithm> {
        let classic = <ClassicAlgorithm as VariantArray>::VARIANTS.iter().map(|&a| Algorithm::Classic(a));
        classic.chain(<LearnerAlgorithm as VariantArray>::VARIANTS.iter().map(|&a| Algorithm::Learner(a)))
    }

    /// The algorithms of the paper's tables (and greedy), in table order:
    /// what an experiment runs unless told otherwise (`darp-cell` is only
    /// for comparison).
    pub fn table() -> impl Iterator<Item = Algorithm> {
        Algorithm::all().filter(|a| *a != Algorithm::Classic(ClassicAlgorithm::DarpCell))
    }

    /// Every algorithm's name, in table order.
    pub fn names() -> Vec<&'static str> {
        Algorithm::all().map(Algorithm::name).collect()
    }

    /// The name configs, reports and the command line use.
    pub fn name(self) -> &'static str {
        match self {
            Algorithm::Classic(a) => a.name(),
            Algorithm::Learner(a) => a.name(),
        }
    }

    /// One line saying what it is (for `--help`).
    pub fn description(self) -> &'static str {
        let message = match self {
            Algorithm::Classic(a) => a.get_message(),
            Algorithm::Learner(a) => a.get_message(),
        };
        message.unwrap_or("")
    }

    /// The learner, if this is one.
    pub fn learner(self) -> Option<LearnerAlgorithm> {
        match self {
            Algorithm::Learner(a) => Some(a),
            Algorithm::Classic(_) => None,
        }
    }
}

impl fmt::Display for Algorithm {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Algorithm {
    type Err = UnknownAlgorithm;

    fn from_str(name: &str) -> Result<Self, Self::Err> {
        Algorithm::all().find(|a| a.name() == name).ok_or_else(|| UnknownAlgorithm(name.into()))
    }
}

impl From<ClassicAlgorithm> for Algorithm {
    fn from(a: ClassicAlgorithm) -> Self {
        Algorithm::Classic(a)
    }
}

impl From<LearnerAlgorithm> for Algorithm {
    fn from(a: LearnerAlgorithm) -> Self {
        Algorithm::Learner(a)
    }
}

impl Serialize for Algorithm {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.serialize_str(self.name())
    }
}

impl<'de> Deserialize<'de> for Algorithm {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        let name = String::deserialize(deserializer)?;
        name.parse().map_err(serde::de::Error::custom)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_in_table_order() {
        let names = Algorithm::names();
        assert_eq!(names, ["random", "gbnn", "darp", "greedy", "darp-cell", "iql", "vdn", "qmix", "kan-mix"]);
        let table: Vec<&str> = Algorithm::table().map(Algorithm::name).collect();
        assert_eq!(table, ["random", "gbnn", "darp", "greedy", "iql", "vdn", "qmix", "kan-mix"]);
        for algorithm in Algorithm::all() {
            assert_eq!(algorithm.name().parse::<Algorithm>().unwrap(), algorithm);
            assert_eq!(algorithm.to_string(), algorithm.name());
            assert!(!algorithm.description().is_empty());
            let json = serde_json::to_string(&algorithm).unwrap();
            assert_eq!(serde_json::from_str::<Algorithm>(&json).unwrap(), algorithm);
        }
        assert_eq!(serde_json::to_string(&LearnerAlgorithm::KanMix).unwrap(), "\"kan-mix\"");
        assert_eq!("kan-mix".parse::<LearnerAlgorithm>().unwrap(), LearnerAlgorithm::KanMix);
    }

    #[test]
    fn unknown_names_list_the_known_ones() {
        let err = "qtran".parse::<Algorithm>().unwrap_err().to_string();
        assert!(err.contains("qtran") && err.contains("kan-mix"), "{err}");
        assert!(serde_json::from_str::<Algorithm>("\"qtran\"").is_err());
    }
}
