//! `mvpm eval`: an algorithm over E episodes, SPEC §8 metrics with 95% CIs.

use std::io::Write;

use anyhow::{Context, Result};
use clap::Args;
use env_grid::seeding::{Stream, stream_rng};
use env_grid::{Action, EpisodeMetrics};
use mvpm_policy::Policy;
use rand::RngCore;

use crate::args::{EnvArgs, PolicyArgs};
use crate::layout::{EpisodeSummary, Estimate, EvalRecord, RewardWindows};

#[derive(Debug, Args)]
pub struct EvalArgs {
    #[command(flatten)]
    pub env: EnvArgs,
    #[command(flatten)]
    pub policy: PolicyArgs,
    /// Evaluation episodes; their seeds derive from --seed, the same for every algorithm.
    #[arg(long, value_name = "E", allow_negative_numbers = true, default_value_t = 20)]
    pub episodes: u32,
    /// Seed from which the episode seeds derive.
    #[arg(long, value_name = "S", allow_negative_numbers = true, default_value_t = 0)]
    pub seed: u64,
    /// Print one JSON object instead of a table.
    #[arg(long)]
    pub json: bool,
    /// With --json: add the first episode's final entropy map (for plots).
    #[arg(long, requires = "json")]
    pub entropy_map: bool,
    /// Also the team reward earned in each window of K steps (steps 1..=K,
    /// K+1..=2K, …), mean ± 95 % CI over the episodes: where in an episode
    /// one team earns more than another (the first sweep of the map, or
    /// the patrol after it).
    #[arg(long, value_name = "K", allow_negative_numbers = true)]
    pub reward_window: Option<i64>,
    /// A KAN learner decides with its first layer split as training's own
    /// acting does (what a team's agents observe alike once, discrete
    /// columns looked up): about half the decision time for the universal
    /// KAN-Mix; an action tied with another within rounding may differ
    /// from the default's, which reproduces every committed evaluation.
    #[arg(long)]
    pub split_decisions: bool,
}

/// What an evaluation records beside the metrics.
#[derive(Debug, Clone, Copy, Default)]
pub struct Extras {
    /// The first episode's final entropy map.
    pub entropy_map: bool,
    /// The team reward per window of this many steps.
    pub reward_window: Option<u32>,
    /// Decide with the split first layer (`--split-decisions`).
    pub split_decisions: bool,
}

/// The seeds of evaluation episodes: the same for every algorithm given `seed`.
pub fn episode_seeds(seed: u64, episodes: u32) -> Vec<u64> {
    let mut rng = stream_rng(seed, Stream::Evaluation);
    (0..episodes).map(|_| rng.next_u64()).collect()
}

/// What evaluating one algorithm gave: every episode's seed, metrics and,
/// when asked for, the team reward of each window.
struct Evaluation {
    episodes: Vec<(u64, EpisodeMetrics, Option<Vec<f64>>)>,
    /// Mean wall time of one team decision.
    decision_us: f64,
    /// The first episode's final e(λ), row-major.
    first_entropy_map: Vec<f64>,
}

/// Runs `policy` on one episode per seed, splitting each episode's team
/// reward into windows of `reward_window` steps when given.
fn evaluate(
    env: &mut env_grid::Env,
    policy: &mut dyn Policy,
    seeds: &[u64],
    reward_window: Option<u32>,
) -> Result<Evaluation> {
    let mut actions = vec![Action::Stay; env.n_agents()];
    let mut episodes = Vec::with_capacity(seeds.len());
    let n_windows = reward_window.map_or(0, |k| env.horizon().div_ceil(k) as usize);
    let (mut deciding, mut decisions) = (std::time::Duration::ZERO, 0u64);
    let mut first_entropy_map = Vec::new();
    for &seed in seeds {
        env.reset(seed);
        policy.reset(env, seed);
        let mut windows = vec![0.0; n_windows];
        while !env.is_done() {
            let start = std::time::Instant::now();
            policy.act(env, &mut actions)?;
            deciding += start.elapsed();
            decisions += 1;
            let outcome = env.step(&actions)?;
            if let Some(k) = reward_window {
                // `t` is the step just taken, 1-based.
                windows[((env.t() - 1) / k) as usize] += outcome.team_reward;
            }
        }
        episodes.push((seed, env.metrics(), reward_window.is_some().then_some(windows)));
        if first_entropy_map.is_empty() {
            first_entropy_map = env.entropy_map().iter().copied().collect();
        }
    }
    let decision_us = deciding.as_secs_f64() * 1e6 / decisions.max(1) as f64;
    Ok(Evaluation { episodes, decision_us, first_entropy_map })
}

pub fn run(args: &EvalArgs) -> Result<()> {
    crate::args::check_count("--episodes", u64::from(args.episodes), 1, crate::args::MAX_EPISODES)?;
    let reward_window = args.reward_window.map(window_steps).transpose()?;
    let extras =
        Extras { entropy_map: args.entropy_map, reward_window, split_decisions: args.split_decisions };
    let record = record(
        &args.env,
        args.policy.algo,
        args.policy.checkpoint.as_deref(),
        args.episodes,
        args.seed,
        extras,
    )?;
    let mut out = std::io::stdout().lock();
    if args.json {
        writeln!(out, "{}", serde_json::to_string(&record)?)
    } else {
        print_table(&mut out, &record)
    }
    .context("writing the evaluation to stdout")
}

/// `--reward-window K` as steps: at least 1 (at most the horizon, checked
/// once the environment is known).
pub fn window_steps(k: i64) -> Result<u32> {
    crate::args::check_count("--reward-window", u64::try_from(k).unwrap_or(0), 1, u64::from(u32::MAX))?;
    Ok(k as u32)
}

/// An evaluation of `algorithm` on the environment `env_args` describe
/// (a learner from the latest checkpoint of run directory `checkpoint`):
/// `episodes` episodes from `seed`, with what `extras` asks for beside.
pub fn record(
    env_args: &EnvArgs,
    algorithm: mvpm_policy::Algorithm,
    checkpoint: Option<&std::path::Path>,
    episodes: u32,
    seed: u64,
    extras: Extras,
) -> Result<EvalRecord> {
    let map_crc32 = crc32fast::hash(&crate::env_source::MapSource::from_arg(&env_args.map)?.bytes()?);
    let built = crate::policies::build_with(env_args, algorithm, checkpoint, extras.split_decisions)?;
    let (mut env, mut policy) = (built.env, built.policy);
    let horizon = env.horizon();
    if let Some(k) = extras.reward_window.filter(|&k| k > horizon) {
        anyhow::bail!("--reward-window must be at most the episode's horizon {horizon}, got {k}");
    }
    let seeds = episode_seeds(seed, episodes);
    let evaluation = evaluate(&mut env, policy.as_mut(), &seeds, extras.reward_window)?;
    let (all, per_episode): (Vec<EpisodeMetrics>, Vec<EpisodeSummary>) = evaluation
        .episodes
        .into_iter()
        .map(|(seed, m, reward_windows)| {
            let summary = EpisodeSummary { reward_windows, ..EpisodeSummary::of(seed, &m) };
            (m, summary)
        })
        .unzip();
    let column = |f: &dyn Fn(&EpisodeMetrics) -> Option<f64>| {
        Estimate::of(&all.iter().filter_map(f).collect::<Vec<_>>())
    };
    Ok(EvalRecord {
        algorithm: policy.name().to_string(),
        map: env_args.map.display().to_string(),
        n_agents: env.n_agents(),
        episodes,
        seed,
        total_reward: column(&|m| Some(m.total_reward)),
        coverage_rate: column(&|m| Some(m.coverage_rate)),
        catch_rate: column(&|m| m.catch_rate),
        catch_step: column(&|m| m.mean_catch_step),
        mean_idleness: column(&|m| Some(m.mean_idleness)),
        max_idleness: column(&|m| Some(f64::from(m.max_idleness))),
        mean_lambda: column(&|m| Some(m.mean_lambda)),
        decision_us: evaluation.decision_us,
        model: built.cost,
        height: env.world().grid().height(),
        width: env.world().grid().width(),
        entropy_map: extras.entropy_map.then_some(evaluation.first_entropy_map),
        reward_windows: extras
            .reward_window
            .and_then(|k| RewardWindows::of_episodes(k, horizon, &per_episode)),
        per_episode,
        map_crc32: Some(map_crc32),
        env: Some(env.world().config().clone()),
    })
}

/// A CI's half-width as the table prints it: `n/a` where one episode leaves it undefined.
fn ci_text(ci95: Option<f64>) -> String {
    ci95.map_or_else(|| "n/a".into(), |h| format!("{h:.4}"))
}

fn print_table(out: &mut impl Write, record: &EvalRecord) -> std::io::Result<()> {
    writeln!(
        out,
        "{} on {} with {} agents, {} episodes (seed {})",
        record.algorithm, record.map, record.n_agents, record.episodes, record.seed
    )?;
    let rows = [
        ("total reward", record.total_reward),
        ("coverage rate", record.coverage_rate),
        ("catch rate", record.catch_rate),
        ("catch step", record.catch_step),
        ("mean idleness", record.mean_idleness),
        ("max idleness", record.max_idleness),
        ("mean lambda", record.mean_lambda),
    ];
    for (name, estimate) in rows {
        match estimate {
            Some(e) => writeln!(out, "  {name:<14} {:>10.4} ± {}", e.mean, ci_text(e.ci95))?,
            None => writeln!(out, "  {name:<14} {:>10}", "n/a")?,
        }
    }
    if let Some(windows) = &record.reward_windows {
        writeln!(out, "  team reward per window of {} steps:", windows.steps)?;
        for ((start, end), e) in windows.spans().zip(&windows.windows) {
            writeln!(out, "    steps {:>5}–{:<5} {:>10.4} ± {}", start, end, e.mean, ci_text(e.ci95))?;
        }
    }
    writeln!(out, "  {:<14} {:>10.1} µs", "decision time", record.decision_us)?;
    if let Some(cost) = record.model {
        writeln!(out, "  {:<14} {:>10} ({} bytes)", "agent params", cost.agent_params, cost.agent_bytes)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn seeds_are_shared_and_distinct() {
        let seeds = episode_seeds(5, 10);
        assert_eq!(seeds, episode_seeds(5, 10));
        let mut sorted = seeds.clone();
        sorted.sort_unstable();
        sorted.dedup();
        assert_eq!(sorted.len(), 10);
    }
}
