//! `mvpm bench env`: environment throughput on one thread; `mvpm bench
//! update`: the learners' fast path against the candle reference; `mvpm
//! bench decision`: team decision times side by side.

use std::sync::Arc;
use std::time::Instant;

use anyhow::{Context, Result, bail};
use baselines_classic::RandomPolicy;
use clap::Args;
use env_grid::{Action, Env, World};
use learner::{LearnerAlgorithm, LearnerConfig, Trainer};
use mvpm_policy::Policy;
use serde::Serialize;
use strum::VariantArray;

use crate::args::{EnvArgs, named};

mod decision;
mod profile;

pub use decision::{BenchDecisionArgs, DecisionRecord, Mode, run as run_decision};

#[derive(Debug, Args)]
pub struct BenchEnvArgs {
    #[command(flatten)]
    pub env: EnvArgs,
    /// Steps to time (episodes restart at the horizon).
    #[arg(long, value_name = "K", allow_negative_numbers = true, default_value_t = 200_000)]
    pub steps: u64,
    /// Seed of the first episode and of the random actions.
    #[arg(long, value_name = "S", allow_negative_numbers = true, default_value_t = 0)]
    pub seed: u64,
}

#[derive(Serialize)]
struct EnvBenchRecord {
    env_steps_per_s: f64,
    steps: u64,
    wall_s: f64,
    map: String,
    n_agents: usize,
    obs_len: usize,
    state_len: usize,
    /// Heap bytes of one environment beyond the shared map tables.
    env_heap_bytes: usize,
    /// Heap bytes of the shared map tables (footprints, layouts).
    world_heap_bytes: usize,
}

/// The most steps `bench env` times: minutes on any CPU, never an hours-long hang.
const MAX_BENCH_STEPS: u64 = 100_000_000;

/// The most updates `bench update` times per path and learner (a map2 × 6
/// update takes milliseconds; this is a few minutes of them).
const MAX_BENCH_UPDATES: u64 = 100_000;

pub fn run_env(args: &BenchEnvArgs) -> Result<()> {
    if !(1..=MAX_BENCH_STEPS).contains(&args.steps) {
        bail!("--steps must lie in 1..={MAX_BENCH_STEPS}, got {}", args.steps);
    }
    let mut env = args.env.build_env()?;
    let n_agents = env.n_agents();
    let mut policy = RandomPolicy::default();
    let mut actions = vec![Action::Stay; n_agents];
    let mut obs = vec![0.0f32; n_agents * env.obs_len()];
    let mut state = vec![0.0f32; env.state_len()];
    let mut seed = args.seed;
    env.reset(seed);
    // One stream of random actions across the episodes the bench runs.
    policy.reset(&env, seed);

    let mut run = |env: &mut Env, steps: u64| -> Result<()> {
        for _ in 0..steps {
            if env.is_done() {
                seed = seed.wrapping_add(1);
                env.reset(seed);
            }
            policy.act(env, &mut actions)?;
            env.step(&actions)?;
            env.write_observations(&mut obs)?;
            env.write_state(&mut state)?;
            std::hint::black_box((&obs, &state));
        }
        Ok(())
    };
    // Warm caches and grow the intruder lists before timing.
    run(&mut env, (args.steps / 10).min(10_000))?;
    let start = Instant::now();
    run(&mut env, args.steps)?;
    let wall_s = start.elapsed().as_secs_f64();

    let record = EnvBenchRecord {
        env_steps_per_s: args.steps as f64 / wall_s,
        steps: args.steps,
        wall_s,
        map: args.env.map.display().to_string(),
        n_agents,
        obs_len: env.obs_len(),
        state_len: env.state_len(),
        env_heap_bytes: env.heap_bytes(),
        world_heap_bytes: env.world().heap_bytes(),
    };
    use std::io::Write as _;
    writeln!(std::io::stdout(), "{}", serde_json::to_string(&record)?).context("writing to stdout")?;
    Ok(())
}

#[derive(Debug, Args)]
pub struct BenchUpdateArgs {
    #[command(flatten)]
    pub env: EnvArgs,
    /// Learners to time, each on the fast path and on the candle reference.
    #[arg(long, value_name = "A,B,..", value_delimiter = ',', value_parser = named::<LearnerAlgorithm>(),
          default_values_t = LearnerAlgorithm::VARIANTS.to_vec())]
    pub algos: Vec<LearnerAlgorithm>,
    /// Updates per path and learner, timed in `--rounds` interleaved rounds.
    #[arg(long, value_name = "U", allow_negative_numbers = true, default_value_t = 200)]
    pub updates: u64,
    /// Rounds the updates are split into; the paths alternate between rounds.
    #[arg(long, value_name = "R", allow_negative_numbers = true, default_value_t = 10)]
    pub rounds: u64,
    /// Exit non-zero when, for any learner, the reference's time per update
    /// divided by the fast path's is below this (1 = the fast path must not be slower).
    #[arg(long, value_name = "RATIO", allow_negative_numbers = true)]
    pub require_speedup: Option<f64>,
    /// One JSON object per learner instead of the table.
    #[arg(long)]
    pub json: bool,
    /// Instead of comparing the paths: train each learner on the fast path
    /// at `standard`'s settings and print where the time goes, phase by
    /// phase, with each phase's product rate against the core's measured
    /// FMA peak (`--updates`, `--rounds` and `--require-speedup` do not apply).
    #[arg(long)]
    pub profile: bool,
    /// With `--profile`: training batches timed per learner (one episode of
    /// every environment each), after one untimed batch; every learner's
    /// and thread count's batches run interleaved (their trainers all alive
    /// at once, about half a gigabyte each on map2 × 6).
    #[arg(long, value_name = "B", allow_negative_numbers = true, default_value_t = 3)]
    pub batches: u64,
    /// With `--profile`: the thread counts to profile each learner at
    /// (default: the process's, `RAYON_NUM_THREADS`).
    #[arg(long, value_name = "N,M,..", value_delimiter = ',')]
    pub threads: Vec<usize>,
    /// With `--profile` and two thread counts: exit non-zero when a learner's
    /// env steps/s at the most threads is below this many times its rate at
    /// the fewest (the median over the batches timed side by side).
    #[arg(long, value_name = "RATIO", allow_negative_numbers = true)]
    pub require_thread_speedup: Option<f64>,
    /// With `--profile`: exit non-zero when KAN-Mix's update takes more than
    /// this many times QMIX's (both profiled, at the fewest threads; the
    /// median over the batches timed side by side).
    #[arg(long, value_name = "RATIO", allow_negative_numbers = true)]
    pub require_kan_ratio: Option<f64>,
}

#[derive(Serialize)]
struct UpdateBenchRecord {
    algo: String,
    isa: String,
    cpu: String,
    threads: usize,
    updates: u64,
    fast_ms: f64,
    reference_ms: f64,
    speedup: f64,
}

/// A trainer of `algo` with one episode in its replay and no learning yet.
fn filled_trainer(
    algo: LearnerAlgorithm,
    fast: bool,
    world: &Arc<World>,
    n_agents: usize,
) -> Result<Trainer> {
    let mut config = LearnerConfig::new(algo);
    config.train.fast = fast;
    config.train.n_envs = 1;
    config.train.learning_starts = usize::MAX;
    let mut trainer =
        Trainer::new(config, world.clone(), n_agents, 0).with_context(|| format!("--agents {n_agents}"))?;
    trainer.train_batch().with_context(|| format!("{algo}: filling the replay"))?;
    Ok(trainer)
}

/// `mvpm bench update`: the fast path against the candle reference, update
/// for update, interleaved in one process so that a busy or throttled
/// machine slows both alike; the figure that matters is their ratio.
pub fn run_update(args: &BenchUpdateArgs) -> Result<()> {
    for (name, ratio) in [
        ("--require-thread-speedup", args.require_thread_speedup),
        ("--require-kan-ratio", args.require_kan_ratio),
    ] {
        if let Some(ratio) = ratio {
            if !(ratio.is_finite() && ratio > 0.0) {
                bail!("{name} must be a positive number, got {ratio}");
            }
            if !args.profile {
                bail!("{name} needs --profile");
            }
        }
    }
    if args.profile {
        return profile::run(args);
    }
    if args.rounds == 0 || args.updates < args.rounds {
        bail!("--updates must be at least --rounds, and --rounds at least 1");
    }
    if args.updates > MAX_BENCH_UPDATES {
        bail!("--updates must be at most {MAX_BENCH_UPDATES}, got {}", args.updates);
    }
    if let Some(ratio) = args.require_speedup
        && !(ratio.is_finite() && ratio > 0.0)
    {
        bail!("--require-speedup must be a positive number, got {ratio}");
    }
    if args.algos.is_empty() {
        bail!("--algos names no learner");
    }
    let env = args.env.build_env()?;
    let world = env.world().clone();
    let (isa, cpu) = (fast_kernels::isa(), crate::layout::cpu_name());
    let threads = crate::threads();
    let per_round = args.updates / args.rounds;
    let mut records = Vec::new();
    for &algo in &args.algos {
        let mut fast = filled_trainer(algo, true, &world, args.env.agents)?;
        if !fast.is_fast() {
            // `train.fast` takes the reference on this CPU: nothing to compare.
            eprintln!(
                "mvpm: {algo}: the fast path is not taken on {cpu} ({isa} fuses in software), train.fast uses the reference"
            );
            continue;
        }
        let mut reference = filled_trainer(algo, false, &world, args.env.agents)?;
        // One untimed update each: buffers grow, caches warm.
        fast.update()?;
        reference.update()?;
        let (mut fast_ms, mut reference_ms) = (Vec::new(), Vec::new());
        for round in 0..args.rounds {
            let time = |trainer: &mut Trainer| -> Result<f64> {
                let start = Instant::now();
                for _ in 0..per_round {
                    trainer.update()?;
                }
                Ok(start.elapsed().as_secs_f64() * 1e3 / per_round as f64)
            };
            if round % 2 == 0 {
                fast_ms.push(time(&mut fast)?);
                reference_ms.push(time(&mut reference)?);
            } else {
                reference_ms.push(time(&mut reference)?);
                fast_ms.push(time(&mut fast)?);
            }
        }
        let (fast_ms, reference_ms) = (median(&mut fast_ms), median(&mut reference_ms));
        let record = UpdateBenchRecord {
            algo: algo.to_string(),
            isa: isa.to_string(),
            cpu: cpu.clone(),
            threads,
            updates: per_round * args.rounds,
            fast_ms,
            reference_ms,
            speedup: reference_ms / fast_ms,
        };
        if args.json {
            println!("{}", serde_json::to_string(&record)?);
        } else {
            println!(
                "{:<8} {:>9.2} ms fast  {:>9.2} ms reference  {:>5.2}x  ({} updates, {} on {}, {} thread{})",
                record.algo,
                fast_ms,
                reference_ms,
                record.speedup,
                record.updates,
                record.isa,
                record.cpu,
                threads,
                if threads == 1 { "" } else { "s" }
            );
        }
        records.push(record);
    }
    if let Some(required) = args.require_speedup {
        let slow: Vec<String> = records
            .iter()
            .filter(|r| r.speedup < required)
            .map(|r| format!("{} {:.2}x", r.algo, r.speedup))
            .collect();
        if !slow.is_empty() {
            bail!(
                "the fast path ({isa}) is below {required}x the reference for {} on {cpu}",
                slow.join(", ")
            );
        }
    }
    Ok(())
}

/// The median of per-round times (the upper one of an even count).
fn median(values: &mut [f64]) -> f64 {
    values.sort_by(f64::total_cmp);
    values[values.len() / 2]
}
