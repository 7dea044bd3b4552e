//! Every on-disk format the runner writes, one type per format, written
//! and read here alone: the rows of `metrics.csv` (read by column name),
//! evaluation files, summary rows, and the names of a run directory's
//! files. The scripts ask the binary (`mvpm experiment --print-dir`,
//! `mvpm report --json`) rather than spelling these again.

use std::collections::HashMap;
use std::path::Path;

use anyhow::{Context, Result, bail};
use env_grid::EpisodeMetrics;
use learner::EpisodeRow;
use serde::{Deserialize, Serialize};

use crate::run_kind::RunKind;

mod provenance;
pub use provenance::{PROVENANCE_FILE, Provenance, Sitting, cpu_name, outcome};

/// Model cost of a learned policy (paper Fig. 13).
#[derive(Debug, Clone, Copy, Serialize, Deserialize)]
pub struct ModelCost {
    /// Trained parameters of the agent network (the part that decides).
    pub agent_params: usize,
    /// Trained parameters of the mixer (training only).
    pub mixer_params: usize,
    /// Bytes of the agent network's f32 parameters.
    pub agent_bytes: usize,
}

/// A training run's metrics: one row per training episode.
pub const METRICS_FILE: &str = "metrics.csv";

/// A training run's resolved config (learner tables, `[env]`, `[run]`).
pub const CONFIG_FILE: &str = "config.toml";

/// The copy of the map a training run or an experiment keeps.
pub const MAP_FILE: &str = "map.txt";

/// Marks a training run whose budget is spent and whose last checkpoint is written.
pub const DONE_FILE: &str = "DONE";

/// A training run's checkpoints, one directory per checkpoint.
pub const CHECKPOINTS_DIR: &str = "checkpoints";

/// An experiment's training runs, one `mvpm train` directory per run.
pub const TRAIN_DIR: &str = "train";

/// An experiment's evaluation files, one per run.
pub const EVAL_DIR: &str = "eval";

/// An experiment's options (its `Spec`).
pub const EXPERIMENT_FILE: &str = "experiment.toml";

/// An experiment's environment layer, which its runs and evaluations read.
pub const ENV_FILE: &str = "env.toml";

/// An experiment's summary: the table as CSV, JSON rows and Markdown.
pub const SUMMARY_CSV: &str = "summary.csv";
/// See [`SUMMARY_CSV`].
pub const SUMMARY_JSON: &str = "summary.json";
/// See [`SUMMARY_CSV`].
pub const SUMMARY_MD: &str = "summary.md";

/// One row of `metrics.csv`.
#[derive(Debug, Clone, PartialEq)]
pub struct MetricsRow {
    /// Environment steps of training after the episode's batch.
    pub env_steps: u64,
    /// The episode's index.
    pub episode: u64,
    /// Σ_t team reward of the ε-greedy episode.
    pub episode_return: f64,
    /// Its coverage rate.
    pub coverage: f64,
    /// Means over the batch's updates (empty before the first).
    pub loss: Option<f64>,
    /// See [`loss`](Self::loss).
    pub grad_norm: Option<f64>,
    /// See [`loss`](Self::loss).
    pub td_error_abs: Option<f64>,
    /// See [`loss`](Self::loss).
    pub q_taken_mean: Option<f64>,
    /// ε at the end of the episode.
    pub epsilon: f64,
    /// Training wall time so far, seconds.
    pub wall_s: f64,
    /// The greedy evaluation run after this episode, when one was due.
    pub eval_return: Option<f64>,
    /// See [`eval_return`](Self::eval_return).
    pub eval_coverage: Option<f64>,
    /// See [`eval_return`](Self::eval_return) (empty when no intruder spawned).
    pub eval_catch_rate: Option<f64>,
}

impl MetricsRow {
    /// The columns, in order.
    pub const COLUMNS: [&'static str; 13] = [
        "env_steps",
        "episode",
        "return",
        "coverage",
        "loss",
        "grad_norm",
        "td_error_abs",
        "q_taken_mean",
        "epsilon",
        "wall_s",
        "eval_return",
        "eval_coverage",
        "eval_catch_rate",
    ];

    /// The header line, newline included.
    pub fn header() -> String {
        format!("{}\n", Self::COLUMNS.join(","))
    }

    /// The row of a trainer's episode at training wall time `wall_s`.
    pub fn of(row: &EpisodeRow, wall_s: f64) -> MetricsRow {
        let eval = row.eval.as_ref();
        MetricsRow {
            env_steps: row.env_steps,
            episode: row.episode,
            episode_return: row.episode_return,
            coverage: row.coverage,
            loss: row.loss,
            grad_norm: row.grad_norm,
            td_error_abs: row.td_error_abs,
            q_taken_mean: row.q_taken_mean,
            epsilon: row.epsilon,
            wall_s,
            eval_return: eval.map(|e| e.total_reward),
            eval_coverage: eval.map(|e| e.coverage_rate),
            eval_catch_rate: eval.and_then(|e| e.catch_rate),
        }
    }

    /// The row as a line of the file (wall time to the millisecond), newline included.
    pub fn to_line(&self) -> String {
        let opt = |v: Option<f64>| v.map_or_else(String::new, |x| format!("{x}"));
        format!(
            "{},{},{},{},{},{},{},{},{},{:.3},{},{},{}\n",
            self.env_steps,
            self.episode,
            self.episode_return,
            self.coverage,
            opt(self.loss),
            opt(self.grad_norm),
            opt(self.td_error_abs),
            opt(self.q_taken_mean),
            self.epsilon,
            self.wall_s,
            opt(self.eval_return),
            opt(self.eval_coverage),
            opt(self.eval_catch_rate),
        )
    }

    /// The rows of a metrics file, read by column name; a line cut short (a
    /// run killed mid-write) ends the rows.
    pub fn read(path: &Path) -> Result<Vec<MetricsRow>> {
        let text =
            std::fs::read_to_string(path).with_context(|| format!("cannot read {}", path.display()))?;
        let mut lines = text.lines();
        let header = lines.next().unwrap_or_default();
        let at: HashMap<&str, usize> = header.split(',').enumerate().map(|(i, name)| (name, i)).collect();
        let mut index = [0usize; 13];
        for (slot, name) in index.iter_mut().zip(Self::COLUMNS) {
            *slot = *at.get(name).with_context(|| format!("{}: no column `{name}`", path.display()))?;
        }
        let mut rows = Vec::new();
        for line in lines {
            let fields: Vec<&str> = line.split(',').collect();
            let field = |k: usize| fields.get(index[k]).copied();
            let number = |k: usize| field(k).and_then(|f| f.parse::<f64>().ok());
            let optional = |k: usize| match field(k) {
                Some("") => Some(None),
                Some(f) => f.parse::<f64>().ok().map(Some),
                None => None,
            };
            let row = (|| {
                Some(MetricsRow {
                    env_steps: field(0)?.parse().ok()?,
                    episode: field(1)?.parse().ok()?,
                    episode_return: number(2)?,
                    coverage: number(3)?,
                    loss: optional(4)?,
                    grad_norm: optional(5)?,
                    td_error_abs: optional(6)?,
                    q_taken_mean: optional(7)?,
                    epsilon: number(8)?,
                    wall_s: number(9)?,
                    eval_return: optional(10)?,
                    eval_coverage: optional(11)?,
                    eval_catch_rate: optional(12)?,
                })
            })();
            match row {
                Some(row) => rows.push(row),
                None if fields.len() < Self::COLUMNS.len() => break,
                None => bail!("{}: malformed row `{line}`", path.display()),
            }
        }
        Ok(rows)
    }
}

/// Mean and half-width of the 95% confidence interval (1.96·s/√n).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Estimate {
    /// The mean.
    pub mean: f64,
    /// Half the width of its 95 % confidence interval; `None` (JSON `null`)
    /// for one sample, where no interval is defined.
    pub ci95: Option<f64>,
}

/// `mean ± ci` to `digits` places, the way every table and line prints an
/// estimate: `n/a` for an undefined interval (one sample) or mean.
pub fn pm(mean: Option<f64>, ci95: Option<f64>, digits: usize) -> String {
    match (mean, ci95) {
        (Some(m), Some(h)) => format!("{m:.digits$} ± {h:.digits$}"),
        (Some(m), None) => format!("{m:.digits$} ± n/a"),
        (None, _) => "n/a".into(),
    }
}

impl Estimate {
    /// `None` when no episode defined the value (no intruder spawned or was caught).
    pub fn of(values: &[f64]) -> Option<Estimate> {
        let n = values.len();
        if n == 0 {
            return None;
        }
        let mean = values.iter().sum::<f64>() / n as f64;
        let ci95 = (n >= 2).then(|| {
            let var = values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1) as f64;
            1.96 * (var / n as f64).sqrt()
        });
        Some(Estimate { mean, ci95 })
    }

    /// Whether the two 95 % intervals are apart; never for an undefined one.
    pub fn apart(&self, other: &Estimate) -> bool {
        match (self.ci95, other.ci95) {
            (Some(a), Some(b)) => (self.mean - other.mean).abs() > a + b,
            _ => false,
        }
    }

    /// `mean ± ci` to `digits` places (see [`pm`]).
    pub fn pm(&self, digits: usize) -> String {
        pm(Some(self.mean), self.ci95, digits)
    }
}

/// An evaluation file (`mvpm eval --json`, `eval/<run>.json` of an
/// experiment): written by `eval`, read by `report` and the experiment's
/// status, one type for both.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct EvalRecord {
    /// The algorithm evaluated.
    pub algorithm: String,
    /// The map, as given.
    pub map: String,
    /// Agents of the team.
    pub n_agents: usize,
    /// Evaluation episodes.
    pub episodes: u32,
    /// The seed the episodes' seeds derive from.
    pub seed: u64,
    /// Σ_t team reward of an episode.
    pub total_reward: Option<Estimate>,
    /// Share of free cells seen at least once.
    pub coverage_rate: Option<Estimate>,
    /// Share of intruders caught (episodes where one spawned).
    pub catch_rate: Option<Estimate>,
    /// Step of a catch after the intruder's spawn (episodes with a catch).
    pub catch_step: Option<Estimate>,
    /// Mean steps since a free cell was last seen.
    pub mean_idleness: Option<Estimate>,
    /// The longest such idleness.
    pub max_idleness: Option<Estimate>,
    /// Mean existence probability λ over the free cells.
    pub mean_lambda: Option<Estimate>,
    /// Mean wall time of one team decision (all agents), microseconds.
    pub decision_us: f64,
    /// Parameters and memory of a learned policy.
    pub model: Option<ModelCost>,
    /// Map rows.
    pub height: usize,
    /// Map columns.
    pub width: usize,
    /// Every episode's metrics, in seed order (for pooling over seeds).
    pub per_episode: Vec<EpisodeSummary>,
    /// Final e(λ) per map cell (row-major, 0 on obstacles) of the first episode.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub entropy_map: Option<Vec<f64>>,
    /// The team reward earned in each window of this many steps
    /// (`mvpm eval --reward-window`), over the episodes: where in an episode
    /// one team earns more than another. Absent unless asked for.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub reward_windows: Option<RewardWindows>,
    /// CRC-32 of the map's bytes: which map, whatever its path or name
    /// (absent from files written before evaluations recorded it).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub map_crc32: Option<u32>,
    /// The environment the episodes ran in: horizon, reward, intruders, λ
    /// semantics, every key a profile sets (absent from older files).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub env: Option<env_grid::EnvConfig>,
}

/// What makes evaluations comparable, the way a reader expects them: the
/// map's contents, the team, the environment and the episodes.
#[derive(Debug, Clone, PartialEq)]
pub struct EvalContext {
    /// CRC-32 of the map's bytes.
    pub map_crc32: u32,
    /// Agents of the team.
    pub n_agents: usize,
    /// The environment.
    pub env: env_grid::EnvConfig,
    /// The seed the episodes' seeds derive from, and how many there are.
    pub episodes: Option<(u64, u32)>,
}

/// The team reward of an episode split into consecutive windows of `steps`
/// steps (steps 1..=steps, then steps+1..=2·steps, …; the last window is
/// shorter when the horizon is not a multiple), mean ± 95 % CI per window
/// over the episodes pooled. The windows' means sum to the total reward's.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RewardWindows {
    /// Steps per window.
    pub steps: u32,
    /// The episode's horizon T, where the last window ends.
    pub horizon: u32,
    /// One estimate per window, in episode order.
    pub windows: Vec<Estimate>,
}

impl RewardWindows {
    /// The windows of `steps` steps of a `horizon`-step episode pooled over
    /// `episodes` (each the list of its windows' rewards); `None` when there
    /// are no episodes or one has a window too many or too few.
    pub fn pooled<'a>(
        steps: u32,
        horizon: u32,
        episodes: impl IntoIterator<Item = &'a [f64]>,
    ) -> Option<RewardWindows> {
        let episodes: Vec<&[f64]> = episodes.into_iter().collect();
        let n_windows = horizon.div_ceil(steps.max(1)) as usize;
        if episodes.is_empty() || episodes.iter().any(|e| e.len() != n_windows) {
            return None;
        }
        let windows = (0..n_windows)
            .map(|w| Estimate::of(&episodes.iter().map(|e| e[w]).collect::<Vec<_>>()))
            .collect::<Option<Vec<_>>>()?;
        Some(RewardWindows { steps, horizon, windows })
    }

    /// The windows of eval-file `episodes` pooled (each its own
    /// [`EpisodeSummary::reward_windows`]); `None` when one has none, or as
    /// [`RewardWindows::pooled`].
    pub fn of_episodes<'a>(
        steps: u32,
        horizon: u32,
        episodes: impl IntoIterator<Item = &'a EpisodeSummary>,
    ) -> Option<RewardWindows> {
        let windows =
            episodes.into_iter().map(|e| e.reward_windows.as_deref()).collect::<Option<Vec<_>>>()?;
        RewardWindows::pooled(steps, horizon, windows)
    }

    /// Each window's first and last step (1-based, inclusive).
    pub fn spans(&self) -> impl Iterator<Item = (u32, u32)> + '_ {
        (0..self.windows.len() as u32).map(|w| (w * self.steps + 1, ((w + 1) * self.steps).min(self.horizon)))
    }

    /// A Markdown table, one row per `(label, windows)`, one column per
    /// window (`steps 1–100`, …), the first row's windows naming the columns.
    pub fn markdown(rows: &[(&str, &RewardWindows)]) -> String {
        let Some((_, first)) = rows.first() else { return String::new() };
        let mut table = String::from("| algorithm |");
        let mut rule = String::from("| --- |");
        for (start, end) in first.spans() {
            table.push_str(&format!(" steps {start}–{end} |"));
            rule.push_str(" --- |");
        }
        table.push('\n');
        table.push_str(&rule);
        table.push('\n');
        for (label, windows) in rows {
            table.push_str(&format!("| {label} |"));
            for e in &windows.windows {
                table.push_str(&format!(" {} |", e.pm(1)));
            }
            table.push('\n');
        }
        table
    }
}

/// One evaluation episode in an eval file: the subset of
/// [`EpisodeMetrics`] the reports aggregate, and the seed that replays it.
/// This is the files' schema, so it changes only with them.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct EpisodeSummary {
    /// The episode's seed: `mvpm rollout --seed` / `mvpm render --seed` replay it.
    /// (Absent from files written before it was recorded.)
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub seed: Option<u64>,
    /// Σ_t team reward.
    pub total_reward: f64,
    /// Share of free cells seen at least once.
    pub coverage_rate: f64,
    /// Share of intruders caught (none when none spawned).
    pub catch_rate: Option<f64>,
    /// Mean step of a catch after the spawn (none without a catch).
    pub catch_step: Option<f64>,
    /// Mean idleness of the free cells.
    pub mean_idleness: f64,
    /// The longest idleness.
    pub max_idleness: u32,
    /// The team reward of each window of [`EvalRecord::reward_windows`]'s
    /// steps (absent unless the evaluation was asked for them).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub reward_windows: Option<Vec<f64>>,
}

impl EpisodeSummary {
    /// The summary of episode `seed`'s metrics.
    pub fn of(seed: u64, m: &EpisodeMetrics) -> EpisodeSummary {
        EpisodeSummary {
            seed: Some(seed),
            total_reward: m.total_reward,
            coverage_rate: m.coverage_rate,
            catch_rate: m.catch_rate,
            catch_step: m.mean_catch_step,
            mean_idleness: m.mean_idleness,
            max_idleness: m.max_idleness,
            reward_windows: None,
        }
    }
}

/// One row of an experiment's summary: one algorithm, mean ± 95 % CI over
/// runs × episodes, the paper's numbers beside (`summary.json` holds a
/// list of them; `summary.csv` the same columns).
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct SummaryRow {
    /// The row's algorithm, written as its label (`kan-mix-coverage` for the
    /// Table 5 ablation).
    pub algorithm: RunKind,
    /// Runs pooled into the row.
    pub runs: usize,
    /// Episodes pooled into the row.
    pub episodes: usize,
    /// Mean total reward.
    pub total_reward_mean: Option<f64>,
    /// Its 95 % CI half-width.
    pub total_reward_ci95: Option<f64>,
    /// Mean coverage rate.
    pub coverage_rate_mean: Option<f64>,
    /// Its 95 % CI half-width.
    pub coverage_rate_ci95: Option<f64>,
    /// Mean catch rate.
    pub catch_rate_mean: Option<f64>,
    /// Its 95 % CI half-width.
    pub catch_rate_ci95: Option<f64>,
    /// Mean catch step.
    pub catch_step_mean: Option<f64>,
    /// Its 95 % CI half-width.
    pub catch_step_ci95: Option<f64>,
    /// Mean idleness.
    pub mean_idleness_mean: Option<f64>,
    /// Its 95 % CI half-width.
    pub mean_idleness_ci95: Option<f64>,
    /// Mean wall time of one team decision, microseconds.
    pub decision_us: f64,
    /// Parameters of a learner's agent network.
    pub agent_params: Option<usize>,
    /// The paper's total reward (Tables 2–4).
    pub paper_total_reward: Option<f64>,
    /// The paper's coverage rate.
    pub paper_coverage_rate: Option<f64>,
    /// The paper's catch rate.
    pub paper_catch_rate: Option<f64>,
    /// The paper's catch step.
    pub paper_catch_step: Option<f64>,
    /// Runs of this algorithm not finished yet, left out of the row (a
    /// partial report); absent when every run is in.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub missing: Vec<String>,
    /// The team reward per window of an episode, pooled like the other
    /// columns, when every pooled evaluation has them (`--reward-window`);
    /// in the JSON only.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub reward_windows: Option<RewardWindows>,
}

impl SummaryRow {
    /// `summary.csv`'s header line; `missing_runs` is the last column of a
    /// partial report only.
    pub fn csv_header(partial: bool) -> String {
        let missing = if partial { ",missing_runs" } else { "" };
        format!(
            "algorithm,runs,episodes,total_reward_mean,total_reward_ci95,coverage_rate_mean,coverage_rate_ci95,catch_rate_mean,catch_rate_ci95,catch_step_mean,catch_step_ci95,mean_idleness_mean,mean_idleness_ci95,decision_us,agent_params,paper_total_reward,paper_coverage_rate,paper_catch_rate,paper_catch_step{missing}\n"
        )
    }

    /// The row as a line of `summary.csv` (see [`csv_header`](Self::csv_header)).
    pub fn csv_line(&self, partial: bool) -> String {
        let r = self;
        let mut csv = String::new();
        let o = |v: Option<f64>| v.map_or_else(String::new, |x| x.to_string());
        csv.push_str(&format!(
            "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
            r.algorithm,
            r.runs,
            r.episodes,
            o(r.total_reward_mean),
            o(r.total_reward_ci95),
            o(r.coverage_rate_mean),
            o(r.coverage_rate_ci95),
            o(r.catch_rate_mean),
            o(r.catch_rate_ci95),
            o(r.catch_step_mean),
            o(r.catch_step_ci95),
            o(r.mean_idleness_mean),
            o(r.mean_idleness_ci95),
            r.decision_us,
            r.agent_params.map_or_else(String::new, |p| p.to_string()),
            o(r.paper_total_reward),
            o(r.paper_coverage_rate),
            o(r.paper_catch_rate),
            o(r.paper_catch_step),
        ));
        if partial {
            csv.push(',');
            csv.push_str(&r.missing.join(" "));
        }
        csv.push('\n');
        csv
    }
}

impl EvalRecord {
    /// The file's context, `None` for a file written before evaluations
    /// recorded their map and environment.
    pub fn context(&self) -> Option<EvalContext> {
        Some(EvalContext {
            map_crc32: self.map_crc32?,
            n_agents: self.n_agents,
            env: self.env.clone()?,
            episodes: Some((self.seed, self.episodes)),
        })
    }

    /// How this file differs from what `expected` describes (episodes only
    /// where `expected` names them), `None` when it does not.
    pub fn mismatch(&self, expected: &EvalContext) -> Option<String> {
        let Some(found) = self.context() else {
            return Some("it records no map or environment (written by an older mvpm)".into());
        };
        if found.map_crc32 != expected.map_crc32 {
            return Some(format!(
                "it was evaluated on another map (CRC-32 {:08x}, expected {:08x})",
                found.map_crc32, expected.map_crc32
            ));
        }
        if found.n_agents != expected.n_agents {
            return Some(format!(
                "it was evaluated with {} agents, not {}",
                found.n_agents, expected.n_agents
            ));
        }
        if found.env != expected.env {
            let table = |env: &env_grid::EnvConfig| toml::Table::try_from(env).unwrap_or_default();
            let first = crate::config::first_difference(&table(&found.env), &table(&expected.env))
                .map_or_else(String::new, |(key, there, here)| {
                    format!(": {key} is {there} there, {here} here")
                });
            return Some(format!("it was evaluated in another environment{first}"));
        }
        if let Some((seed, episodes)) = expected.episodes
            && (self.seed, self.episodes) != (seed, episodes)
        {
            return Some(format!(
                "it holds {} episodes from seed {}, not {episodes} from seed {seed}",
                self.episodes, self.seed
            ));
        }
        None
    }

    /// Reads an evaluation file.
    pub fn read(path: &Path) -> Result<EvalRecord> {
        let text = crate::files::read_text(path, crate::files::MAX_EVAL_BYTES, "")?;
        serde_json::from_str(&text).with_context(|| format!("{} is malformed", path.display()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn estimate_of_constant_has_zero_width() {
        let e = Estimate::of(&[2.0, 2.0, 2.0]).unwrap();
        assert_eq!((e.mean, e.ci95), (2.0, Some(0.0)));
        assert!(Estimate::of(&[]).is_none());
        let e = Estimate::of(&[1.0, 3.0]).unwrap();
        assert!((e.ci95.unwrap() - 1.96 * (2.0f64 / 2.0).sqrt()).abs() < 1e-12);
        // One sample has a mean and no interval: never "± 0".
        let one = Estimate::of(&[4.0]).unwrap();
        assert_eq!((one.mean, one.ci95), (4.0, None));
        assert_eq!(one.pm(1), "4.0 ± n/a");
        assert_eq!(serde_json::to_string(&one).unwrap(), r#"{"mean":4.0,"ci95":null}"#);
        assert!(!one.apart(&Estimate { mean: 100.0, ci95: Some(0.0) }));
        assert!(e.apart(&Estimate { mean: 100.0, ci95: Some(0.0) }));
    }

    #[test]
    fn reward_windows_pool_only_whole_episodes() {
        // A 250-step episode in windows of 100: 1–100, 101–200, 201–250.
        let (a, b) = ([1.0, 2.0, 3.0], [3.0, 4.0, 5.0]);
        let pooled = RewardWindows::pooled(100, 250, [&a[..], &b[..]]).unwrap();
        assert_eq!(pooled.windows.iter().map(|e| e.mean).collect::<Vec<_>>(), [2.0, 3.0, 4.0]);
        assert_eq!(pooled.spans().collect::<Vec<_>>(), [(1, 100), (101, 200), (201, 250)]);
        // An episode with a window too few or too many, or none at all, is no pool.
        assert!(RewardWindows::pooled(100, 250, [&a[..], &b[..2]]).is_none());
        assert!(RewardWindows::pooled(100, 200, [&a[..]]).is_none());
        assert!(RewardWindows::pooled(100, 250, std::iter::empty::<&[f64]>()).is_none());
        let table = RewardWindows::markdown(&[("greedy", &pooled)]);
        assert!(
            table.starts_with("| algorithm | steps 1–100 | steps 101–200 | steps 201–250 |\n"),
            "{table}"
        );
        assert!(table.ends_with("| greedy | 2.0 ± 2.0 | 3.0 ± 2.0 | 4.0 ± 2.0 |\n"), "{table}");
    }

    #[test]
    fn metrics_rows_round_trip_by_name() {
        let row = MetricsRow {
            env_steps: 800,
            episode: 7,
            episode_return: 12.5,
            coverage: 0.25,
            loss: None,
            grad_norm: Some(1.5),
            td_error_abs: Some(0.125),
            q_taken_mean: Some(-2.0),
            epsilon: 0.05,
            wall_s: 1.23456,
            eval_return: Some(30.0),
            eval_coverage: Some(0.5),
            eval_catch_rate: None,
        };
        assert_eq!(row.to_line(), "800,7,12.5,0.25,,1.5,0.125,-2,0.05,1.235,30,0.5,\n");
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join(METRICS_FILE);
        std::fs::write(&path, format!("{}{}800,8,1", MetricsRow::header(), row.to_line())).unwrap();
        let read = MetricsRow::read(&path).unwrap();
        assert_eq!(read, vec![MetricsRow { wall_s: 1.235, ..row }], "the cut last line ends the rows");
    }
}
