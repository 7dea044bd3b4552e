//! The figures of an experiment: training curves (paper Fig. 11), model
//! cost (Fig. 13), and one evaluation episode's trajectories (Fig. 10) and
//! final entropy map (Fig. 12) per algorithm.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use anyhow::Result;
use env_grid::RewardKind;
use mvpm_policy::LearnerAlgorithm;

use super::Spec;
use super::grid::{Run, RunKind};
use crate::args::EnvArgs;
use crate::layout::{EvalRecord, METRICS_FILE, MetricsRow};
use crate::plots;

/// Training curves (Fig. 11): per learner, episode return and greedy
/// evaluation return against environment steps, averaged over seeds.
pub fn training(dir: &Path, by_algorithm: &BTreeMap<RunKind, Vec<(Run, EvalRecord)>>) -> Result<()> {
    let mut train_series = Vec::new();
    let mut eval_series = Vec::new();
    let mut coverage_series = Vec::new();
    for (kind, files) in by_algorithm {
        let name = kind.label();
        let mut returns: BTreeMap<u64, (f64, f64, usize)> = BTreeMap::new();
        let mut evals: BTreeMap<u64, (f64, usize)> = BTreeMap::new();
        for (run, _) in files.iter().filter(|(r, _)| r.kind.learner().is_some()) {
            let path = run.train_dir(dir).join(METRICS_FILE);
            let Ok(rows) = MetricsRow::read(&path) else { continue };
            for row in rows {
                let e = returns.entry(row.env_steps).or_default();
                e.0 += row.episode_return;
                e.1 += row.coverage;
                e.2 += 1;
                if let Some(er) = row.eval_return {
                    let e = evals.entry(row.env_steps).or_default();
                    e.0 += er;
                    e.1 += 1;
                }
            }
        }
        if returns.is_empty() {
            continue;
        }
        train_series
            .push((name.clone(), returns.iter().map(|(&s, &(r, _, n))| (s as f64, r / n as f64)).collect()));
        coverage_series
            .push((name.clone(), returns.iter().map(|(&s, &(_, c, n))| (s as f64, c / n as f64)).collect()));
        eval_series.push((name, evals.iter().map(|(&s, &(r, n))| (s as f64, r / n as f64)).collect()));
    }
    if train_series.is_empty() {
        return Ok(());
    }
    plots::curves(
        &dir.join("training_return.png"),
        &train_series,
        "Training episode return (ε-greedy)",
        "environment steps",
        "return",
    )?;
    plots::curves(
        &dir.join("training_coverage.png"),
        &coverage_series,
        "Training episode coverage",
        "environment steps",
        "coverage rate",
    )?;
    plots::curves(
        &dir.join("eval_return.png"),
        &eval_series,
        "Greedy evaluation return during training",
        "environment steps",
        "return",
    )?;
    Ok(())
}

/// Model cost (Fig. 13): parameters, memory and decision time of QMIX and KAN-Mix.
pub fn model_cost(dir: &Path, by_algorithm: &BTreeMap<RunKind, Vec<(Run, EvalRecord)>>) -> Result<()> {
    let mut models = Vec::new();
    let (mut params, mut memory, mut decision, mut mixer) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    for (kind, files) in by_algorithm {
        let compared = [LearnerAlgorithm::Qmix, LearnerAlgorithm::KanMix]
            .map(|algo| RunKind::Learner { algo, reward: RewardKind::Entropy });
        if !compared.contains(kind) {
            continue;
        }
        let Some(model) = files.first().and_then(|(_, f)| f.model.as_ref()) else { continue };
        models.push(kind.label());
        params.push(model.agent_params as f64);
        memory.push(model.agent_bytes as f64 / 1024.0);
        mixer.push(model.mixer_params as f64);
        decision.push(files.iter().map(|(_, f)| f.decision_us).sum::<f64>() / files.len() as f64);
    }
    if models.is_empty() {
        return Ok(());
    }
    plots::bars(
        &dir.join("model_cost.png"),
        &models,
        &[
            ("agent parameters".into(), params),
            ("agent memory (KiB)".into(), memory),
            ("decision time per step (µs)".into(), decision),
            ("mixer parameters".into(), mixer),
        ],
        "Model cost: QMIX vs KAN-Mix",
    )
}

/// Trajectories (Fig. 10) and final entropy maps (Fig. 12) of the first
/// evaluation episode, per algorithm (learners: their seed-0 run).
pub fn episodes(
    dir: &Path,
    spec: &Spec,
    by_algorithm: &BTreeMap<RunKind, Vec<(Run, EvalRecord)>>,
) -> Result<()> {
    let seed = crate::eval::episode_seeds(spec.eval_seed, 1)[0];
    for (kind, files) in by_algorithm {
        let Some((run, _)) = files.first() else { continue };
        let env_args = EnvArgs {
            config: Some(dir.join("env.toml")),
            ..EnvArgs::for_map(PathBuf::from(&spec.map_path), spec.n_agents)
        };
        let checkpoint = kind.learner().map(|_| run.train_dir(dir));
        let built = crate::policies::build(&env_args, kind.algorithm(), checkpoint.as_deref())?;
        let (mut env, mut policy) = (built.env, built.policy);
        let record = crate::render::record_episode(&mut env, policy.as_mut(), seed)?;
        crate::render::write_pictures(dir, &kind.label(), &env, &record)?;
    }
    Ok(())
}
