//! The figures of an experiment: training curves (paper Fig. 11), model
//! cost (Fig. 13), and one evaluation episode's trajectories (Fig. 10) and
//! final entropy map (Fig. 12) per algorithm.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use anyhow::Result;
use env_grid::RewardKind;
use mvpm_policy::{ClassicAlgorithm, LearnerAlgorithm};

use super::Spec;
use super::grid::{Run, RunKind};
use crate::args::EnvArgs;
use crate::layout::{Estimate, EvalRecord, METRICS_FILE, MetricsRow};
use crate::plots;

/// Where a learner's greedy-evaluation return stops rising, by the plateau
/// criterion of [`plateau`].
#[derive(Debug, Clone, PartialEq)]
pub struct Plateau {
    /// The learner's row label.
    pub learner: String,
    /// The environment steps at which the criterion first held.
    pub at: Option<u64>,
    /// The last evaluation's steps.
    pub last: u64,
}

/// The plateau criterion on evaluations `(steps, one value per seed)` in
/// step order: the first evaluation from the sixth on at which the mean of
/// the last three evaluations (all seeds pooled) lies within the 95 % CI of
/// the three before them. Returns its steps.
pub fn plateau(evals: &[(u64, Vec<f64>)]) -> Option<u64> {
    (5..evals.len()).find_map(|i| {
        let pooled = |range: std::ops::Range<usize>| -> Vec<f64> {
            evals[range].iter().flat_map(|(_, v)| v.iter().copied()).collect()
        };
        let before = Estimate::of(&pooled(i - 5..i - 2))?;
        let last = Estimate::of(&pooled(i - 2..i + 1))?;
        ((last.mean - before.mean).abs() <= before.ci95?).then_some(evals[i].0)
    })
}

/// Training curves (Fig. 11): per learner, the ε-greedy episode return
/// with a 95 % CI band and the coverage averaged over seeds, and the
/// greedy-evaluation return as its mean over seeds with a 95 % CI band and
/// its plateau marked, beside the planners' returns (greedy, GBNN, DARP) as
/// horizontal lines; a team trained on the coverage reward, which earns
/// another quantity, on a picture of its own. Returns each learner's plateau.
pub fn training(
    dir: &Path,
    by_algorithm: &BTreeMap<RunKind, Vec<(Run, EvalRecord)>>,
) -> Result<Vec<Plateau>> {
    let mut train_series = Vec::new();
    let mut eval_series = Vec::new();
    let mut coverage_series = Vec::new();
    let mut plateaus = Vec::new();
    for (kind, files) in by_algorithm {
        let name = kind.label();
        let mut returns: BTreeMap<u64, Vec<f64>> = BTreeMap::new();
        let mut coverages: BTreeMap<u64, Vec<f64>> = BTreeMap::new();
        let mut evals: BTreeMap<u64, Vec<f64>> = BTreeMap::new();
        for (run, _) in files.iter().filter(|(r, _)| r.kind.learner().is_some()) {
            let path = run.train_dir(dir).join(METRICS_FILE);
            let Ok(rows) = MetricsRow::read(&path) else { continue };
            for row in rows {
                returns.entry(row.env_steps).or_default().push(row.episode_return);
                coverages.entry(row.env_steps).or_default().push(row.coverage);
                if let Some(er) = row.eval_return {
                    evals.entry(row.env_steps).or_default().push(er);
                }
            }
        }
        if returns.is_empty() {
            continue;
        }
        // One seed defines no interval: its band has no width.
        let band = |values: &BTreeMap<u64, Vec<f64>>| -> Vec<(f64, f64, f64)> {
            values
                .iter()
                .filter_map(|(&s, v)| Estimate::of(v).map(|e| (s as f64, e.mean, e.ci95.unwrap_or(0.0))))
                .collect()
        };
        coverage_series.push((
            name.clone(),
            coverages.iter().map(|(&s, v)| (s as f64, v.iter().sum::<f64>() / v.len() as f64)).collect(),
        ));
        let points = band(&evals);
        let evals: Vec<(u64, Vec<f64>)> = evals.into_iter().collect();
        let last = evals.last().map_or(0, |(s, _)| *s);
        let at = plateau(&evals);
        train_series
            .push((*kind, plots::BandSeries { name: name.clone(), points: band(&returns), plateau: None }));
        eval_series
            .push((*kind, plots::BandSeries { name: name.clone(), points, plateau: at.map(|a| a as f64) }));
        plateaus.push(Plateau { learner: name, at, last });
    }
    if train_series.is_empty() {
        return Ok(plateaus);
    }
    // The coverage-reward team earns another quantity: its curves get a
    // picture of their own rather than squashing the others' axis.
    let coverage_reward =
        |kind: &RunKind| matches!(kind, RunKind::Learner { reward: RewardKind::Coverage, .. });
    let (own_reward, entropy): (Vec<_>, Vec<_>) =
        eval_series.into_iter().partition(|(k, _)| coverage_reward(k));
    let entropy: Vec<plots::BandSeries> = entropy.into_iter().map(|(_, s)| s).collect();
    let training: Vec<plots::BandSeries> =
        train_series.into_iter().filter(|(k, _)| !coverage_reward(k)).map(|(_, s)| s).collect();
    plots::bands(
        &dir.join("training_return.png"),
        &training,
        &[],
        "Training episode return (ε-greedy; mean over episodes and seeds, 95 % CI)",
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
    // The planners' returns on the experiment's evaluation episodes.
    let references: Vec<(String, f64)> =
        [ClassicAlgorithm::Greedy, ClassicAlgorithm::Gbnn, ClassicAlgorithm::Darp]
            .into_iter()
            .filter_map(|algo| {
                let files = by_algorithm.get(&RunKind::Classic(algo))?;
                let means: Vec<f64> =
                    files.iter().filter_map(|(_, f)| f.total_reward.map(|e| e.mean)).collect();
                (!means.is_empty())
                    .then(|| (algo.name().to_string(), means.iter().sum::<f64>() / means.len() as f64))
            })
            .collect();
    plots::bands(
        &dir.join("eval_return.png"),
        &entropy,
        &references,
        "Greedy evaluation return during training (mean over seeds, 95 % CI)",
        "environment steps",
        "return",
    )?;
    if !own_reward.is_empty() {
        let own: Vec<plots::BandSeries> = own_reward.into_iter().map(|(_, s)| s).collect();
        plots::bands(
            &dir.join("eval_return_coverage_reward.png"),
            &own,
            &[],
            "Trained on the coverage reward: greedy evaluation of its own reward",
            "environment steps",
            "coverage reward",
        )?;
    }
    Ok(plateaus)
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

/// The pictures a collected cell keeps beside its summary (docs/results/):
/// the curves, the model cost, and the episode pictures of the paper's
/// headline team (KAN-Mix), its baseline (QMIX), the classic planner it is
/// compared with (DARP) and the strongest planner (greedy), with the
/// idleness maps of KAN-Mix and greedy. `mvpm report DIR --json` lists those
/// that exist, so scripts copy what the binary names.
pub const SUMMARY_PICTURES: [&str; 11] = [
    "training_return.png",
    "eval_return.png",
    "eval_return_coverage_reward.png",
    "model_cost.png",
    "trajectories_kan-mix.png",
    "entropy_kan-mix.png",
    "idleness_kan-mix.png",
    "trajectories_qmix.png",
    "trajectories_darp.png",
    "trajectories_greedy.png",
    "idleness_greedy.png",
];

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
            config: Some(dir.join(crate::layout::ENV_FILE)),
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_plateau_is_where_the_last_three_evaluations_stop_leaving_the_ci_of_the_three_before() {
        let evals = |means: &[f64]| -> Vec<(u64, Vec<f64>)> {
            means.iter().enumerate().map(|(i, &m)| (1000 * (i as u64 + 1), vec![m - 1.0, m + 1.0])).collect()
        };
        // Rising by 10 per evaluation, then flat from the seventh.
        let rising = evals(&[10.0, 20.0, 30.0, 40.0, 50.0, 60.0, 70.0, 70.0, 70.0, 70.0, 70.0, 70.0]);
        assert_eq!(plateau(&rising), Some(11_000));
        assert_eq!(plateau(&rising[..8]), None, "still rising");
        assert_eq!(plateau(&evals(&[5.0; 6])), Some(6000));
        assert_eq!(plateau(&evals(&[5.0; 5])), None, "too few evaluations");
    }
}
