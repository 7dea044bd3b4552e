//! The paper's own numbers (Tables 2–5, `data/paper/`), printed beside ours.

use env_grid::RewardKind;
use mvpm_policy::{ClassicAlgorithm, LearnerAlgorithm};

use super::grid::RunKind;

const PAPER_TABLES: &str = include_str!("../../../../data/paper/paper_tables.csv");
const PAPER_ABLATION: &str = include_str!("../../../../data/paper/reward_ablation.csv");

/// The paper's (total reward, coverage, catch rate, catch step) for a run's row.
pub fn paper_row(map: &str, n_agents: usize, kind: RunKind) -> [Option<f64>; 4] {
    let Some(map_no) = map.strip_prefix("map") else { return [None; 4] };
    let agents = n_agents.to_string();
    let cell = |s: &str| s.trim().parse::<f64>().ok();
    // Table 5 has KAN-Mix with the coverage reward (no reward column); Tables 2–4
    // the entropy-trained learners and the paper's classic planners.
    let ablation = RunKind::Learner { algo: LearnerAlgorithm::KanMix, reward: RewardKind::Coverage };
    if kind == ablation {
        let matches = |f: &[&str]| f.len() == 6 && f[0] == map_no && f[1] == agents && f[2] == "coverage";
        return rows(PAPER_ABLATION)
            .find(|f| matches(f))
            .map_or([None; 4], |f| [None, cell(f[3]), cell(f[4]), cell(f[5])]);
    }
    let Some(name) = paper_name(kind) else { return [None; 4] };
    let matches = |f: &[&str]| f.len() == 7 && f[0] == map_no && f[1] == agents && f[2] == name;
    rows(PAPER_TABLES)
        .find(|f| matches(f))
        .map_or([None; 4], |f| [cell(f[3]), cell(f[4]), cell(f[5]), cell(f[6])])
}

/// The paper's (total reward, coverage, catch rate, catch step) in Tables
/// 2–4 for one of our algorithm labels (`kan-mix`, `darp`, ...).
pub fn paper_table_row(map: &str, n_agents: usize, algorithm: &str) -> [Option<f64>; 4] {
    let Some(map_no) = map.strip_prefix("map") else { return [None; 4] };
    let name = match algorithm {
        "random" => "Random",
        "gbnn" => "GBNN",
        "darp" | "darp-cell" => "DARP",
        "iql" => "IQL",
        "vdn" => "VDN",
        "qmix" => "QMIX",
        "kan-mix" => "KAN-Mix",
        _ => return [None; 4],
    };
    let agents = n_agents.to_string();
    let cell = |s: &str| s.trim().parse::<f64>().ok();
    rows(PAPER_TABLES)
        .find(|f| f.len() == 7 && f[0] == map_no && f[1] == agents && f[2] == name)
        .map_or([None; 4], |f| [cell(f[3]), cell(f[4]), cell(f[5]), cell(f[6])])
}

/// Table 5's (none, coverage, catch rate, catch step) of KAN-Mix trained with
/// `reward` (`entropy` or `coverage`).
pub fn paper_ablation_row(map: &str, n_agents: usize, reward: &str) -> [Option<f64>; 4] {
    let Some(map_no) = map.strip_prefix("map") else { return [None; 4] };
    let agents = n_agents.to_string();
    let cell = |s: &str| s.trim().parse::<f64>().ok();
    rows(PAPER_ABLATION)
        .find(|f| f.len() == 6 && f[0] == map_no && f[1] == agents && f[2] == reward)
        .map_or([None; 4], |f| [None, cell(f[3]), cell(f[4]), cell(f[5])])
}

/// The paper's name of a row of Tables 2–4 (none for our `greedy` or other rewards).
fn paper_name(kind: RunKind) -> Option<&'static str> {
    Some(match kind {
        RunKind::Learner { reward, .. } if reward != RewardKind::Entropy => return None,
        RunKind::Classic(ClassicAlgorithm::Random) => "Random",
        RunKind::Classic(ClassicAlgorithm::Gbnn) => "GBNN",
        RunKind::Classic(ClassicAlgorithm::Darp | ClassicAlgorithm::DarpCell) => "DARP",
        RunKind::Classic(ClassicAlgorithm::Greedy) => return None,
        RunKind::Learner { algo: LearnerAlgorithm::Iql, .. } => "IQL",
        RunKind::Learner { algo: LearnerAlgorithm::Vdn, .. } => "VDN",
        RunKind::Learner { algo: LearnerAlgorithm::Qmix, .. } => "QMIX",
        RunKind::Learner { algo: LearnerAlgorithm::KanMix, .. } => "KAN-Mix",
    })
}

/// The comma-separated fields of each data line of a CSV table.
fn rows(table: &'static str) -> impl Iterator<Item = Vec<&'static str>> {
    table.lines().skip(1).map(|line| line.split(',').collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paper_numbers_are_found() {
        let learner = |algo| RunKind::Learner { algo, reward: RewardKind::Entropy };
        assert_eq!(
            paper_row("map2", 6, learner(LearnerAlgorithm::KanMix)),
            [Some(1245.4), Some(0.876), Some(1.0), Some(48.0)]
        );
        assert_eq!(paper_row("map2", 6, RunKind::Classic(ClassicAlgorithm::Darp))[0], None);
        let ablation = RunKind::Learner { algo: LearnerAlgorithm::KanMix, reward: RewardKind::Coverage };
        assert_eq!(paper_row("map1", 3, ablation), [None, Some(0.616), Some(0.991), Some(131.0)]);
        assert_eq!(paper_row("custom", 6, learner(LearnerAlgorithm::Qmix)), [None; 4]);
        assert_eq!(paper_row("map2", 6, RunKind::Classic(ClassicAlgorithm::Greedy)), [None; 4]);
        assert_eq!(
            paper_table_row("map2", 6, "kan-mix"),
            paper_row("map2", 6, learner(LearnerAlgorithm::KanMix))
        );
        assert_eq!(paper_table_row("map2", 6, "greedy"), [None; 4]);
        assert_eq!(paper_ablation_row("map1", 3, "coverage"), paper_row("map1", 3, ablation));
        assert_eq!(paper_ablation_row("map1", 3, "entropy"), [None, Some(0.929), Some(1.0), Some(127.0)]);
    }
}
