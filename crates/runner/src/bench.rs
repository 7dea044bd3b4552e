//! `mvpm bench env`: environment throughput on one thread.

use std::time::Instant;

use anyhow::{Context, Result, bail};
use baselines_classic::RandomPolicy;
use clap::Args;
use env_grid::{Action, Env};
use mvpm_policy::Policy;
use serde::Serialize;

use crate::args::EnvArgs;
use crate::config::build_env;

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

pub fn run_env(args: &BenchEnvArgs) -> Result<()> {
    if args.steps == 0 {
        bail!("--steps must be at least 1");
    }
    let mut env = build_env(&args.env)?;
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
