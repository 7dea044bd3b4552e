//! The paper's own numbers (Tables 2–5, `data/paper/`), printed beside ours.

use env_grid::RewardKind;
use mvpm_policy::LearnerAlgorithm;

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
    let Some(name) = kind.paper_label() else { return [None; 4] };
    let matches = |f: &[&str]| f.len() == 7 && f[0] == map_no && f[1] == agents && f[2] == name;
    rows(PAPER_TABLES)
        .find(|f| matches(f))
        .map_or([None; 4], |f| [cell(f[3]), cell(f[4]), cell(f[5]), cell(f[6])])
}

/// Table 5's (none, coverage, catch rate, catch step) of KAN-Mix trained with
/// `reward`.
pub fn paper_ablation_row(map: &str, n_agents: usize, reward: RewardKind) -> [Option<f64>; 4] {
    let reward = reward.name();
    let Some(map_no) = map.strip_prefix("map") else { return [None; 4] };
    let agents = n_agents.to_string();
    let cell = |s: &str| s.trim().parse::<f64>().ok();
    rows(PAPER_ABLATION)
        .find(|f| f.len() == 6 && f[0] == map_no && f[1] == agents && f[2] == reward)
        .map_or([None; 4], |f| [None, cell(f[3]), cell(f[4]), cell(f[5])])
}

/// The comma-separated fields of each data line of a CSV table.
fn rows(table: &'static str) -> impl Iterator<Item = Vec<&'static str>> {
    table.lines().skip(1).map(|line| line.split(',').collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    use mvpm_policy::ClassicAlgorithm;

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
        assert_eq!(paper_ablation_row("map1", 3, RewardKind::Coverage), paper_row("map1", 3, ablation));
        assert_eq!(
            paper_ablation_row("map1", 3, RewardKind::Entropy),
            [None, Some(0.929), Some(1.0), Some(127.0)]
        );
    }
}
