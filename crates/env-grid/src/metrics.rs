//! Episode metrics (SPEC §8).

use serde::Serialize;

/// What one episode achieved so far (or in all, once it ended).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct EpisodeMetrics {
    /// Steps taken since reset.
    pub steps: u32,
    /// Σ_t R_t with the environment's reward model.
    pub total_reward: f64,
    /// Free cells seen at least once / free cells.
    pub coverage_rate: f64,
    /// Intruders spawned in the episode.
    pub spawned: u32,
    /// Intruders caught in the episode.
    pub caught: u32,
    /// Intruders that left uncaught after their lifetime, or were drawn
    /// inside the team's view at their spawn under `spawn_in_view = "miss"`.
    pub missed: u32,
    /// caught / spawned; `None` when none spawned.
    pub catch_rate: Option<f64>,
    /// Mean steps from spawn to catch over caught intruders; `None` when none caught.
    pub mean_catch_step: Option<f64>,
    /// Steps since a free cell was last seen, averaged over free cells and steps 1..=t.
    pub mean_idleness: f64,
    /// The worst idleness of any free cell at any step 1..=t.
    pub max_idleness: u32,
    /// Mean λ over free cells, averaged over steps 1..=t.
    pub mean_lambda: f64,
}

/// Means of a few metrics over several episodes (a learner's greedy
/// evaluations during training).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct MeanMetrics {
    /// Mean Σ_t R_t.
    pub total_reward: f64,
    /// Mean coverage rate.
    pub coverage_rate: f64,
    /// Mean catch rate over the episodes in which an intruder spawned;
    /// `None` when none did.
    pub catch_rate: Option<f64>,
}

impl MeanMetrics {
    /// The means over `episodes` (zeros when there are none).
    pub fn of(episodes: &[EpisodeMetrics]) -> MeanMetrics {
        let n = episodes.len().max(1) as f64;
        let catches: Vec<f64> = episodes.iter().filter_map(|m| m.catch_rate).collect();
        MeanMetrics {
            total_reward: episodes.iter().map(|m| m.total_reward).sum::<f64>() / n,
            coverage_rate: episodes.iter().map(|m| m.coverage_rate).sum::<f64>() / n,
            catch_rate: (!catches.is_empty()).then(|| catches.iter().sum::<f64>() / catches.len() as f64),
        }
    }
}

/// Running sums from which [`EpisodeMetrics`] are read off.
#[derive(Debug, Clone, Default)]
pub(crate) struct Totals {
    pub(crate) total_reward: f64,
    pub(crate) sum_mean_idleness: f64,
    pub(crate) sum_mean_lambda: f64,
    pub(crate) spawned: u32,
    pub(crate) caught: u32,
    pub(crate) missed: u32,
    pub(crate) sum_catch_steps: u64,
}

impl Totals {
    pub(crate) fn metrics(&self, steps: u32, coverage_rate: f64, max_idleness: u32) -> EpisodeMetrics {
        let per_step = |sum: f64| if steps == 0 { 0.0 } else { sum / f64::from(steps) };
        EpisodeMetrics {
            steps,
            total_reward: self.total_reward,
            coverage_rate,
            spawned: self.spawned,
            caught: self.caught,
            missed: self.missed,
            catch_rate: (self.spawned > 0).then(|| f64::from(self.caught) / f64::from(self.spawned)),
            mean_catch_step: (self.caught > 0).then(|| self.sum_catch_steps as f64 / f64::from(self.caught)),
            mean_idleness: per_step(self.sum_mean_idleness),
            max_idleness,
            mean_lambda: per_step(self.sum_mean_lambda),
        }
    }
}
