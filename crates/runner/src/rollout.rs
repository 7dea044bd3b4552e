//! `mvpm rollout`: one episode as JSON Lines (SPEC §12).

use std::io::{BufWriter, Write};

use std::path::PathBuf;

use anyhow::{Context, Result, bail};
use clap::Args;
use env_grid::{Action, Env};
use mvpm_policy::{Algorithm, ClassicAlgorithm};
use serde::Serialize;

use crate::args::EnvArgs;

#[derive(Debug, Args)]
pub struct RolloutArgs {
    #[command(flatten)]
    pub env: EnvArgs,
    /// Episode seed.
    #[arg(long, value_name = "S", allow_negative_numbers = true)]
    pub seed: u64,
    /// Steps to run (default: the horizon T).
    #[arg(long, value_name = "K", allow_negative_numbers = true)]
    pub steps: Option<u32>,
    /// The policy that picks the actions (default: the learner of
    /// --checkpoint, else random).
    #[arg(long, value_parser = crate::args::algorithm())]
    pub policy: Option<Algorithm>,
    /// A learner's run directory, for a learned --policy.
    #[arg(long, value_name = "DIR")]
    pub checkpoint: Option<PathBuf>,
}

#[derive(Serialize)]
struct ResetRecord<'a> {
    event: &'static str,
    height: usize,
    width: usize,
    n_agents: usize,
    horizon: u32,
    seed: u64,
    reward: &'a str,
    positions: Vec<[usize; 2]>,
    /// SPEC §13 intruder settings only: the intruders of reset.
    #[serde(flatten, skip_serializing_if = "Option::is_none")]
    intruders: Option<ResetIntruders<'a>>,
}

/// What a reset line says of intruders when they can appear at reset or be
/// missed at their spawn (SPEC §13).
#[derive(Serialize)]
struct ResetIntruders<'a> {
    spawned: Vec<[u64; 3]>,
    caught: &'a [u32],
    missed: &'a [u32],
    intruders: Vec<[u64; 3]>,
}

#[derive(Serialize)]
struct StepRecord<'a> {
    event: &'static str,
    t: u32,
    actions: Vec<u8>,
    positions: Vec<[usize; 2]>,
    team_reward: f64,
    agent_rewards: &'a [f64],
    coverage: f64,
    lambda_mean: f64,
    entropy_total: f64,
    spawned: Vec<[u64; 3]>,
    caught: &'a [u32],
    /// SPEC §13 intruder settings only: intruders missed at their spawn.
    #[serde(skip_serializing_if = "Option::is_none")]
    missed: Option<&'a [u32]>,
    intruders: Vec<[u64; 3]>,
}

#[derive(Serialize)]
struct SummaryRecord {
    event: &'static str,
    total_reward: f64,
    coverage_rate: f64,
    spawned: u32,
    caught: u32,
    catch_rate: Option<f64>,
    mean_catch_step: Option<f64>,
    mean_idleness: f64,
    max_idleness: u32,
}

pub fn run(args: &RolloutArgs) -> Result<()> {
    let policy = match (args.policy, &args.checkpoint) {
        (Some(policy), _) => policy,
        (None, Some(checkpoint)) => crate::policies::trained_algorithm(checkpoint)?,
        (None, None) => Algorithm::Classic(ClassicAlgorithm::Random),
    };
    let built = crate::policies::build(&args.env, policy, args.checkpoint.as_deref())?;
    let (mut env, mut policy) = (built.env, built.policy);
    let horizon = env.horizon();
    let steps = args.steps.unwrap_or(horizon);
    if steps == 0 {
        bail!("--steps must be at least 1");
    }
    if steps > horizon {
        bail!("--steps {steps} exceeds the horizon T = {horizon} of {}", args.env.map.display());
    }
    let reward_name = env.world().config().reward.name();
    env.reset(args.seed);

    let mut out = BufWriter::new(std::io::stdout().lock());
    let grid = env.world().grid();
    write_line(
        &mut out,
        &ResetRecord {
            event: "reset",
            height: grid.height(),
            width: grid.width(),
            n_agents: env.n_agents(),
            horizon,
            seed: args.seed,
            reward: reward_name,
            positions: positions(&env),
            intruders: env.world().config().uses_section_13_intruders().then(|| ResetIntruders {
                spawned: spawned(&env),
                caught: &env.events().caught,
                missed: &env.events().missed,
                intruders: live_intruders(&env),
            }),
        },
    )?;

    policy.reset(&env, args.seed);
    let mut actions = vec![Action::Stay; env.n_agents()];
    for _ in 0..steps {
        policy.act(&env, &mut actions)?;
        let outcome = env.step(&actions)?;
        write_line(&mut out, &StepRecord::of(&env, &actions, outcome.team_reward))?;
    }

    let metrics = env.metrics();
    write_line(
        &mut out,
        &SummaryRecord {
            event: "summary",
            total_reward: metrics.total_reward,
            coverage_rate: metrics.coverage_rate,
            spawned: metrics.spawned,
            caught: metrics.caught,
            catch_rate: metrics.catch_rate,
            mean_catch_step: metrics.mean_catch_step,
            mean_idleness: metrics.mean_idleness,
            max_idleness: metrics.max_idleness,
        },
    )?;
    out.flush().context("writing the trace to stdout")?;
    Ok(())
}

impl<'a> StepRecord<'a> {
    /// The step `env` has just taken with `actions`.
    fn of(env: &'a Env, actions: &[Action], team_reward: f64) -> StepRecord<'a> {
        let events = env.events();
        let section_13 = env.world().config().uses_section_13_intruders();
        StepRecord {
            event: "step",
            t: env.t(),
            actions: actions.iter().map(|a| a.index()).collect(),
            positions: positions(env),
            team_reward,
            agent_rewards: env.agent_rewards(),
            coverage: env.info().coverage_rate(),
            lambda_mean: env.lambda_mean(),
            entropy_total: env.entropy_total(),
            spawned: spawned(env),
            caught: &events.caught,
            missed: section_13.then_some(&events.missed[..]),
            intruders: live_intruders(env),
        }
    }
}

/// `[id, row, col]` of the intruders spawned in the last step (or at reset).
pub fn spawned(env: &Env) -> Vec<[u64; 3]> {
    env.events().spawned.iter().map(|s| [u64::from(s.id), s.row as u64, s.col as u64]).collect()
}

/// `[id, row, col]` of every live intruder.
pub fn live_intruders(env: &Env) -> Vec<[u64; 3]> {
    let grid = env.world().grid();
    env.intruders()
        .iter()
        .map(|i| {
            let (row, col) = grid.position(i.cell);
            [u64::from(i.id), row as u64, col as u64]
        })
        .collect()
}

fn positions(env: &Env) -> Vec<[usize; 2]> {
    env.positions().map(|(r, c)| [r, c]).collect()
}

fn write_line(out: &mut impl Write, record: &impl Serialize) -> Result<()> {
    serde_json::to_writer(&mut *out, record).context("writing the trace to stdout")?;
    out.write_all(b"\n").context("writing the trace to stdout")?;
    Ok(())
}
