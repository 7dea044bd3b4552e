//! `mvpm eval`: an algorithm over E episodes, SPEC §8 metrics with 95% CIs.

use anyhow::{Result, bail};
use baselines_classic::ClassicAlgorithm;
use env_grid::seeding::{Stream, stream_rng};
use env_grid::{Action, EpisodeMetrics};
use rand::RngCore;
use serde::Serialize;

use crate::cli::EvalArgs;
use crate::config::build_env;

/// Mean and half-width of the 95% confidence interval (1.96·s/√n).
#[derive(Debug, Clone, Copy, Serialize)]
struct Estimate {
    mean: f64,
    ci95: f64,
}

impl Estimate {
    /// `None` when no episode defined the value (no intruder spawned or was caught).
    fn of(values: &[f64]) -> Option<Estimate> {
        let n = values.len();
        if n == 0 {
            return None;
        }
        let mean = values.iter().sum::<f64>() / n as f64;
        let ci95 = if n < 2 {
            0.0
        } else {
            let var = values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1) as f64;
            1.96 * (var / n as f64).sqrt()
        };
        Some(Estimate { mean, ci95 })
    }
}

#[derive(Serialize)]
struct EvalRecord {
    algorithm: &'static str,
    map: String,
    n_agents: usize,
    episodes: u32,
    seed: u64,
    total_reward: Option<Estimate>,
    coverage_rate: Option<Estimate>,
    catch_rate: Option<Estimate>,
    catch_step: Option<Estimate>,
    mean_idleness: Option<Estimate>,
    max_idleness: Option<Estimate>,
}

/// The seeds of evaluation episodes: the same for every algorithm given `seed`.
pub fn episode_seeds(seed: u64, episodes: u32) -> Vec<u64> {
    let mut rng = stream_rng(seed, Stream::Evaluation);
    (0..episodes).map(|_| rng.next_u64()).collect()
}

pub fn run(args: &EvalArgs) -> Result<()> {
    if args.episodes == 0 {
        bail!("--episodes must be at least 1");
    }
    let mut env = build_env(&args.env)?;
    let algorithm = ClassicAlgorithm::from(args.algo);
    let mut policy = algorithm.policy();
    let mut actions = vec![Action::Stay; env.n_agents()];
    let mut all: Vec<EpisodeMetrics> = Vec::new();
    for seed in episode_seeds(args.seed, args.episodes) {
        env.reset(seed);
        policy.reset(&env, seed);
        while !env.is_done() {
            policy.act(&env, &mut actions)?;
            env.step(&actions)?;
        }
        all.push(env.metrics());
    }
    let column = |f: &dyn Fn(&EpisodeMetrics) -> Option<f64>| {
        Estimate::of(&all.iter().filter_map(f).collect::<Vec<_>>())
    };
    let record = EvalRecord {
        algorithm: algorithm.name(),
        map: args.env.map.display().to_string(),
        n_agents: env.n_agents(),
        episodes: args.episodes,
        seed: args.seed,
        total_reward: column(&|m| Some(m.total_reward)),
        coverage_rate: column(&|m| Some(m.coverage_rate)),
        catch_rate: column(&|m| m.catch_rate),
        catch_step: column(&|m| m.mean_catch_step),
        mean_idleness: column(&|m| Some(m.mean_idleness)),
        max_idleness: column(&|m| Some(f64::from(m.max_idleness))),
    };
    if args.json {
        println!("{}", serde_json::to_string(&record)?);
    } else {
        println!(
            "{} on {} with {} agents, {} episodes (seed {})",
            record.algorithm, record.map, record.n_agents, record.episodes, record.seed
        );
        let rows = [
            ("total reward", record.total_reward),
            ("coverage rate", record.coverage_rate),
            ("catch rate", record.catch_rate),
            ("catch step", record.catch_step),
            ("mean idleness", record.mean_idleness),
            ("max idleness", record.max_idleness),
        ];
        for (name, estimate) in rows {
            match estimate {
                Some(e) => println!("  {name:<14} {:>10.4} ± {:.4}", e.mean, e.ci95),
                None => println!("  {name:<14} {:>10}", "n/a"),
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn estimate_of_constant_has_zero_width() {
        let e = Estimate::of(&[2.0, 2.0, 2.0]).unwrap();
        assert_eq!((e.mean, e.ci95), (2.0, 0.0));
        assert!(Estimate::of(&[]).is_none());
        let e = Estimate::of(&[1.0, 3.0]).unwrap();
        assert!((e.ci95 - 1.96 * (2.0f64 / 2.0).sqrt()).abs() < 1e-12);
    }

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
