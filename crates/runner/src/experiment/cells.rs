//! What `report --tables` reads and compares: the cells of the paper's
//! grid (one (profile, map, agents) cell's rows from its experiment
//! directories), the metrics of a row, and the run kinds of the tables.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use env_grid::RewardKind;
use mvpm_policy::{Algorithm, ClassicAlgorithm, LearnerAlgorithm};
use serde::Deserialize;

use super::grid::RunKind;
use crate::layout::SummaryRow as Row;
use crate::layout::{EXPERIMENT_FILE, SUMMARY_JSON};

/// The paper's maps and team sizes (Tables 2–4).
pub(super) const MAPS: [&str; 3] = ["map1", "map2", "map3"];
pub(super) const AGENTS: [usize; 3] = [3, 6, 9];
/// Rows of Tables 2–4 in the paper's order, `greedy` (ours alone) last.
pub(super) const RANDOM: RunKind = RunKind::Classic(ClassicAlgorithm::Random);
pub(super) const GBNN: RunKind = RunKind::Classic(ClassicAlgorithm::Gbnn);
pub(super) const DARP: RunKind = RunKind::Classic(ClassicAlgorithm::Darp);
pub(super) const GREEDY: RunKind = RunKind::Classic(ClassicAlgorithm::Greedy);
pub(super) const IQL: RunKind = RunKind::learner_run(LearnerAlgorithm::Iql);
pub(super) const VDN: RunKind = RunKind::learner_run(LearnerAlgorithm::Vdn);
pub(super) const QMIX: RunKind = RunKind::learner_run(LearnerAlgorithm::Qmix);
pub(super) const KAN_MIX: RunKind = RunKind::learner_run(LearnerAlgorithm::KanMix);
pub(super) const KAN_MIX_COVERAGE: RunKind =
    RunKind::Learner { algo: LearnerAlgorithm::KanMix, reward: RewardKind::Coverage };
/// The rows of Tables 2–4, in their order (ours beyond the paper's last).
pub(super) const ALGORITHMS: [RunKind; 8] = [RANDOM, GBNN, DARP, IQL, VDN, QMIX, KAN_MIX, GREEDY];
pub(super) const PROFILES: [&str; 2] = ["spec", "paper-fit"];

#[derive(Debug, Deserialize)]
pub(super) struct CellSpec {
    pub(super) map: String,
    pub(super) n_agents: usize,
    #[serde(default = "default_profile")]
    pub(super) profile: String,
    pub(super) preset: String,
    pub(super) seeds: u32,
    pub(super) eval_episodes: u32,
    #[serde(default)]
    pub(super) algorithms: Vec<Algorithm>,
    /// CRC-32 of the map's bytes (absent from older experiments).
    #[serde(default)]
    pub(super) map_crc32: Option<u32>,
    /// The fewest runs any learner of the summary has (its finished seeds),
    /// filled from the summary rather than read.
    #[serde(skip)]
    pub(super) finished_seeds: Option<usize>,
}

impl CellSpec {
    /// Training seeds, or `—` where the directory holds no learner (its
    /// `seeds` then trained nothing); a summary some of whose learners
    /// finished fewer seeds says how many of how many.
    pub(super) fn seeds_text(&self) -> String {
        if !self.algorithms.is_empty() && self.algorithms.iter().all(|a| matches!(a, Algorithm::Classic(_))) {
            return "— (planners only)".into();
        }
        match self.finished_seeds {
            Some(done) if done < self.seeds as usize => format!("{done} of {} (partial)", self.seeds),
            _ => self.seeds.to_string(),
        }
    }
}

pub(super) fn default_profile() -> String {
    "spec".into()
}

/// A summary row's mean and CI, as the tables compare them.
pub(super) use crate::layout::Estimate as Value;

/// A row's mean with its CI, `None` where the row has no mean.
fn value(mean: Option<f64>, ci95: Option<f64>) -> Option<Value> {
    Some(Value { mean: mean?, ci95 })
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub(super) enum Metric {
    TotalReward,
    Coverage,
    CatchRate,
    CatchStep,
}

impl Metric {
    pub(super) const ALL: [Metric; 4] =
        [Metric::TotalReward, Metric::Coverage, Metric::CatchRate, Metric::CatchStep];

    pub(super) fn name(self) -> &'static str {
        match self {
            Metric::TotalReward => "total reward",
            Metric::Coverage => "coverage rate",
            Metric::CatchRate => "catch rate",
            Metric::CatchStep => "catch step",
        }
    }

    pub(super) fn digits(self) -> usize {
        match self {
            Metric::TotalReward | Metric::CatchStep => 1,
            Metric::Coverage | Metric::CatchRate => 3,
        }
    }

    pub(super) fn of(self, row: &Row) -> Option<Value> {
        match self {
            Metric::TotalReward => value(row.total_reward_mean, row.total_reward_ci95),
            Metric::Coverage => value(row.coverage_rate_mean, row.coverage_rate_ci95),
            Metric::CatchRate => value(row.catch_rate_mean, row.catch_rate_ci95),
            Metric::CatchStep => value(row.catch_step_mean, row.catch_step_ci95),
        }
    }

    pub(super) fn index(self) -> usize {
        self as usize
    }
}

/// The rows of one (profile, map, agents) cell, from one or more experiment
/// directories (say, the classic planners' and the learners' runs apart).
#[derive(Debug)]
pub(super) struct Cell {
    pub(super) dirs: Vec<(PathBuf, CellSpec)>,
    pub(super) rows: BTreeMap<RunKind, Row>,
    /// The directory each row came from.
    pub(super) origin: BTreeMap<RunKind, PathBuf>,
}

/// One experiment directory: what it asked for and its summary rows.
pub(super) fn load_dir(dir: &Path) -> Result<(CellSpec, Vec<Row>)> {
    let spec_path = dir.join(EXPERIMENT_FILE);
    let text = crate::files::read_text(&spec_path, crate::files::MAX_CONFIG_BYTES, "")?;
    let mut spec: CellSpec = toml::from_str(&text)
        .map_err(|e| anyhow::anyhow!("{}: {}", spec_path.display(), e.message().replace('\n', " ")))?;
    // The paper's tables hold the paper's maps: a map is one by its
    // contents, whatever its name (older experiments go by the name).
    match crate::env_source::paper_map_recorded(spec.map_crc32, &spec.map) {
        Some(name) => spec.map = name.to_string(),
        None => bail!(
            "{}: its map `{}` is not one of the paper's maps (by its contents), so it has no place in the paper's tables",
            spec_path.display(),
            spec.map
        ),
    }
    let summary_path = dir.join(SUMMARY_JSON);
    let text = crate::files::read_text(&summary_path, crate::files::MAX_EVAL_BYTES, "")?;
    let mut rows: Vec<Row> =
        serde_json::from_str(&text).with_context(|| format!("{} is malformed", summary_path.display()))?;
    spec.finished_seeds =
        rows.iter().filter(|row| row.algorithm.learner().is_some()).map(|row| row.runs).min();
    // An algorithm none of whose runs finished has nothing to show, and
    // must not hide its row from another directory of the same cell.
    rows.retain(|row| row.runs > 0);
    Ok((spec, rows))
}

impl Cell {
    pub(super) fn value(&self, algorithm: RunKind, metric: Metric) -> Option<Value> {
        self.rows.get(&algorithm).and_then(|r| metric.of(r))
    }
}

pub(super) type Key = (String, String, usize);

/// A cell of the profile being written, by map and team size.
pub(super) type CellOf<'a> = dyn Fn(&str, usize) -> Option<&'a Cell> + 'a;

/// Our value of `metric` for `algorithm` in a cell, `n/a` where the row has
/// none (no intruder caught) and `not run` where the row is missing.
pub(super) fn ours_text(cell: Option<&Cell>, algorithm: RunKind, metric: Metric) -> String {
    match cell.and_then(|c| c.rows.get(&algorithm)) {
        Some(row) => metric.of(row).map_or_else(|| "n/a".to_string(), |v| v.pm(metric.digits())),
        None => "not run".into(),
    }
}

pub(super) fn paper_value(v: Option<f64>, metric: Metric) -> String {
    v.map_or_else(|| "—".into(), |x| format!("{x:.*}", metric.digits()))
}
