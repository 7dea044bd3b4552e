//! `mvpm render`: one episode as pictures — the agents' trajectories
//! (paper Fig. 10) and the final entropy map (Fig. 12).

use std::path::Path;

use std::path::PathBuf;

use anyhow::{Context, Result};
use clap::Args;
use env_grid::{Action, Env};
use mvpm_policy::Policy;
use ndarray::Array2;

use crate::args::{EnvArgs, PolicyArgs};
use crate::plots;

#[derive(Debug, Args)]
pub struct RenderArgs {
    #[command(flatten)]
    pub env: EnvArgs,
    #[command(flatten)]
    pub policy: PolicyArgs,
    /// Episode seed.
    #[arg(long, value_name = "S", allow_negative_numbers = true, default_value_t = 0)]
    pub seed: u64,
    /// Directory the PNGs go to.
    #[arg(long, value_name = "DIR")]
    pub out: PathBuf,
}

/// What one episode leaves for the pictures.
#[derive(Debug)]
pub struct EpisodeRecord {
    /// Per agent: its cell after reset and after every step.
    pub paths: Vec<Vec<(usize, usize)>>,
    /// Final e(λ) of every cell, H×W.
    pub entropy: Array2<f64>,
    pub coverage: f64,
    pub total_reward: f64,
}

pub fn record_episode(env: &mut Env, policy: &mut dyn Policy, seed: u64) -> Result<EpisodeRecord> {
    env.reset(seed);
    policy.reset(env, seed);
    let mut paths: Vec<Vec<(usize, usize)>> = env.positions().map(|p| vec![p]).collect();
    let mut actions = vec![Action::Stay; env.n_agents()];
    while !env.is_done() {
        policy.act(env, &mut actions)?;
        env.step(&actions)?;
        for (path, p) in paths.iter_mut().zip(env.positions()) {
            path.push(p);
        }
    }
    let metrics = env.metrics();
    Ok(EpisodeRecord {
        paths,
        entropy: env.entropy_map(),
        coverage: metrics.coverage_rate,
        total_reward: metrics.total_reward,
    })
}

/// Writes `trajectories_<name>.png` and `entropy_<name>.png` into `dir`.
pub fn write_pictures(dir: &Path, name: &str, env: &Env, record: &EpisodeRecord) -> Result<()> {
    crate::files::create_dir(dir)?;
    let grid = env.world().grid();
    let config = env.world().config();
    let max = config.entropy.max_on(config.lambda_max);
    let caption = format!(
        "{name}: {} agents, T = {}, coverage {:.3}, reward {:.0}",
        env.n_agents(),
        env.horizon(),
        record.coverage,
        record.total_reward
    );
    plots::trajectories(&dir.join(format!("trajectories_{name}.png")), grid, &record.paths, &caption)?;
    plots::entropy_map(
        &dir.join(format!("entropy_{name}.png")),
        grid,
        record.entropy.view(),
        max,
        &format!("{name}: final entropy e(λ) (white 0, dark red {max:.3})"),
    )?;
    Ok(())
}

pub fn run(args: &RenderArgs) -> Result<()> {
    let built = crate::policies::build(&args.env, args.policy.algo, args.policy.checkpoint.as_deref())?;
    let (mut env, mut policy) = (built.env, built.policy);
    let record = record_episode(&mut env, policy.as_mut(), args.seed)?;
    let name = policy.name();
    write_pictures(&args.out, name, &env, &record)?;
    use std::io::Write as _;
    writeln!(
        std::io::stdout(),
        "{}: wrote trajectories_{name}.png and entropy_{name}.png (coverage {:.3}, reward {:.1})",
        args.out.display(),
        record.coverage,
        record.total_reward
    )
    .context("writing to stdout")
}
