//! `mvpm report DIR --marl-eval FILE`: an experiment's results in the JSON
//! that InstaDeep's marl-eval reads (Gorsane et al. 2022; its README's "Data
//! Structure for Raw Experiment data"), so its IQM, performance-profile and
//! probability-of-improvement plots work on our runs:
//!
//! ```text
//! { "mvpm-<profile>": { "<map>-a<N>": { "<algorithm>": { "<seed>": {
//!     "step_<i>": { "step_count": env_steps, "return": [...], "coverage_rate": [...] },
//!     "absolute_metrics": { "return": [...], "coverage_rate": [...], "catch_rate": [...] } } } } } }
//! ```
//!
//! `step_<i>` are a learner's evaluations during training (the mean of each
//! evaluation's episodes, the only figure `metrics.csv` keeps of them);
//! `absolute_metrics` are the experiment's final evaluation, one value per
//! episode (episodes where no intruder spawned have no catch rate and are
//! left out of that list). Planners, untrained, have `absolute_metrics` only.

use std::collections::BTreeMap;
use std::path::Path;

use anyhow::Result;
use serde_json::{Map, Value, json};

use super::Spec;
use super::grid::{Run, RunKind};
use crate::layout::{EvalRecord, METRICS_FILE, MetricsRow};

/// The marl-eval document of the usable runs of the experiment in `dir`.
pub(super) fn marl_eval(
    dir: &Path,
    spec: &Spec,
    runs: &BTreeMap<RunKind, Vec<(Run, EvalRecord)>>,
) -> Result<Value> {
    let mut algorithms = Map::new();
    for (kind, files) in runs {
        let mut seeds = Map::new();
        for (run, record) in files {
            let mut entry = Map::new();
            if kind.learner().is_some() {
                let rows = MetricsRow::read(&run.train_dir(dir).join(METRICS_FILE))?;
                let evaluations =
                    rows.iter().filter_map(|r| Some((r.env_steps, r.eval_return?, r.eval_coverage)));
                for (i, (steps, ret, coverage)) in evaluations.enumerate() {
                    let mut step = json!({ "step_count": steps, "return": [ret] });
                    if let Some(coverage) = coverage {
                        step["coverage_rate"] = json!([coverage]);
                    }
                    entry.insert(format!("step_{i}"), step);
                }
            }
            let episodes = &record.per_episode;
            entry.insert(
                "absolute_metrics".into(),
                json!({
                    "return": episodes.iter().map(|e| e.total_reward).collect::<Vec<_>>(),
                    "coverage_rate": episodes.iter().map(|e| e.coverage_rate).collect::<Vec<_>>(),
                    "catch_rate": episodes.iter().filter_map(|e| e.catch_rate).collect::<Vec<_>>(),
                }),
            );
            seeds.insert(run.seed.to_string(), Value::Object(entry));
        }
        algorithms.insert(kind.label(), Value::Object(seeds));
    }
    let task = format!("{}-a{}", spec.map, spec.n_agents);
    Ok(json!({ format!("mvpm-{}", spec.profile.name()): { task: algorithms } }))
}
