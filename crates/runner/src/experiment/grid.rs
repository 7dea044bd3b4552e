//! The run grid of an experiment: which runs there are (a classic planner
//! once; a learner, with the reward it is trained on, once per seed), in
//! the order of the paper's tables, where each run's files go, and which
//! of them a shard takes.

use std::path::{Path, PathBuf};

use anyhow::{Result, bail};
use env_grid::RewardKind;
use mvpm_policy::{Algorithm, LearnerAlgorithm};

use crate::layout::{EVAL_DIR, TRAIN_DIR};
pub use crate::run_kind::RunKind;

/// One run of the grid.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub struct Run {
    pub kind: RunKind,
    /// The training seed (0 for classic planners).
    pub seed: u64,
}

impl Run {
    /// The run's directory and file name: `gbnn`, `qmix-s1`, `kan-mix-coverage-s0`.
    pub fn id(&self) -> String {
        match self.kind {
            RunKind::Classic(_) => self.kind.label(),
            RunKind::Learner { .. } => format!("{}-s{}", self.kind.label(), self.seed),
        }
    }

    /// Where its evaluation goes; a parseable file there marks it evaluated.
    pub fn eval_path(&self, dir: &Path) -> PathBuf {
        dir.join(EVAL_DIR).join(format!("{}.json", self.id()))
    }

    /// Its `mvpm train` run directory.
    pub fn train_dir(&self, dir: &Path) -> PathBuf {
        dir.join(TRAIN_DIR).join(self.id())
    }
}

/// Every run of `algorithms` (plus KAN-Mix with the coverage reward when
/// `ablation`), learners once per seed, in table order.
pub fn grid(algorithms: &[Algorithm], seeds: u64, ablation: bool) -> Vec<Run> {
    let mut kinds: Vec<RunKind> = algorithms
        .iter()
        .map(|&a| match a {
            Algorithm::Classic(a) => RunKind::Classic(a),
            Algorithm::Learner(algo) => RunKind::Learner { algo, reward: RewardKind::Entropy },
        })
        .collect();
    if ablation {
        kinds.push(RunKind::Learner { algo: LearnerAlgorithm::KanMix, reward: RewardKind::Coverage });
    }
    let mut runs: Vec<Run> = kinds
        .into_iter()
        .flat_map(|kind| {
            let seeds = if kind.learner().is_some() { 0..seeds } else { 0..1 };
            seeds.map(move |seed| Run { kind, seed })
        })
        .collect();
    runs.sort();
    runs.dedup();
    runs
}

/// `--shard i/n`: every n-th run of the sorted grid, starting at i.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    pub index: usize,
    pub count: usize,
}

impl Shard {
    /// The whole grid.
    pub const ALL: Shard = Shard { index: 0, count: 1 };

    pub fn parse(text: &str) -> Result<Shard> {
        let parse = || -> Option<(usize, usize)> {
            let (i, n) = text.split_once('/')?;
            Some((i.trim().parse().ok()?, n.trim().parse().ok()?))
        };
        match parse() {
            Some((index, count)) if count > 0 && index < count => Ok(Shard { index, count }),
            _ => bail!("--shard {text}: expected i/n with 0 ≤ i < n"),
        }
    }

    /// The runs of the grid this shard takes.
    pub fn take(self, runs: &[Run]) -> Vec<Run> {
        runs.iter().enumerate().filter(|(k, _)| k % self.count == self.index).map(|(_, r)| *r).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn labels_round_trip() {
        for run in grid(&Algorithm::table().collect::<Vec<_>>(), 1, true) {
            assert_eq!(RunKind::from_label(&run.kind.label()), Some(run.kind));
        }
        assert_eq!(RunKind::from_label("nope"), None);
    }

    #[test]
    fn shards_partition_the_grid() {
        assert_eq!(Shard::parse("1/3").unwrap(), Shard { index: 1, count: 3 });
        assert!(Shard::parse("3/3").is_err());
        assert!(Shard::parse("x").is_err());
        let runs = grid(&Algorithm::table().collect::<Vec<_>>(), 2, true);
        let mut taken: Vec<Run> = (0..3).flat_map(|i| Shard { index: i, count: 3 }.take(&runs)).collect();
        taken.sort();
        assert_eq!(taken, runs);
    }

    #[test]
    fn the_grid_is_in_table_order_with_the_ablation_last() {
        let runs = grid(&Algorithm::table().collect::<Vec<_>>(), 2, true);
        let ids: Vec<String> = runs.iter().map(Run::id).collect();
        assert_eq!(
            ids,
            [
                "random",
                "gbnn",
                "darp",
                "greedy",
                "iql-s0",
                "iql-s1",
                "vdn-s0",
                "vdn-s1",
                "qmix-s0",
                "qmix-s1",
                "kan-mix-s0",
                "kan-mix-s1",
                "kan-mix-coverage-s0",
                "kan-mix-coverage-s1"
            ]
        );
    }
}
