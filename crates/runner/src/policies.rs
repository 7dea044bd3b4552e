//! One place that turns `--algo`/`--policy` (and `--checkpoint`) into an
//! environment and a policy, so rollout and eval treat every algorithm alike.

use std::path::Path;
use std::sync::Arc;

use anyhow::{Context, Result, bail};
use env_grid::{Env, EnvConfig, World};
use learner::LearnedPolicy;
use mvpm_policy::{Algorithm, Policy};
use toml::Table;

use crate::args::EnvArgs;
pub use crate::layout::ModelCost;
use crate::train::{
    ResolvedRun, first_differing_row, latest_checkpoint, load_tensors, read_state, trained_map,
};

/// An environment and the policy that acts in it.
pub struct Built {
    /// The environment.
    pub env: Env,
    /// The policy.
    pub policy: Box<dyn Policy>,
    /// A learned policy's parameters and memory.
    pub cost: Option<ModelCost>,
}

impl std::fmt::Debug for Built {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Built")
            .field("env", &self.env)
            .field("policy", &self.policy.name())
            .field("cost", &self.cost)
            .finish()
    }
}

/// The environment and policy the flags describe. A learned policy comes
/// from the latest checkpoint of its run directory and runs on the run's
/// environment config (map and agents from the flags, `--reward` and
/// `--intruders` still override).
pub fn build(env_args: &EnvArgs, algorithm: Algorithm, checkpoint: Option<&Path>) -> Result<Built> {
    build_with(env_args, algorithm, checkpoint, false)
}

/// [`build`], a learned KAN agent deciding with its first layer split as
/// training's acting does when `split_decisions` (faster; ties within
/// rounding may break otherwise: [`LearnedPolicy::set_split_decisions`]).
pub fn build_with(
    env_args: &EnvArgs,
    algorithm: Algorithm,
    checkpoint: Option<&Path>,
    split_decisions: bool,
) -> Result<Built> {
    match algorithm {
        Algorithm::Classic(algorithm) => {
            if checkpoint.is_some() {
                bail!("--checkpoint applies to learned algorithms only, not {}", algorithm.name());
            }
            Ok(Built { env: env_args.build_env()?, policy: baselines_classic::policy(algorithm), cost: None })
        }
        Algorithm::Learner(algo) => {
            let Some(dir) = checkpoint else {
                bail!(
                    "{} is a learner: pass --checkpoint DIR (a run directory of `mvpm train`)",
                    algo.name()
                );
            };
            let (dir, chosen) = run_and_checkpoint(dir)?;
            let dir = dir.as_path();
            let run = ResolvedRun::load(dir)?;
            let latest = match chosen {
                Some(checkpoint) => {
                    crate::train::verify(&checkpoint)?;
                    checkpoint
                }
                None => latest_checkpoint(dir)?
                    .with_context(|| format!("{}: no checkpoint yet", dir.display()))?,
            };
            // The checksummed state says what was trained; `config.toml` is
            // editable, so it must agree.
            let trained = read_state(&latest)?.trainer.algo;
            if trained != algo {
                bail!("{}: the run trained {}, not {}", dir.display(), trained.name(), algo.name());
            }
            if run.learner.algo != trained {
                bail!(
                    "{}: config.toml says {} but its checkpoint {} holds {}: the config was edited",
                    dir.display(),
                    run.learner.algo.name(),
                    latest.display(),
                    trained.name()
                );
            }
            let env_config = evaluation_env(dir, &run, env_args)?;
            let source = env_args.source()?;
            let map = source.map.label();
            let world = Arc::new(World::new(source.map.grid()?, env_config).with_context(|| map.clone())?);
            let env = Env::new(world, env_args.agents)
                .with_context(|| format!("--agents {} on {map}", env_args.agents))?;
            let tensors = load_tensors(&latest)?;
            let universal = run.env.observation.is_universal();
            let mut policy =
                LearnedPolicy::from_checkpoint(&run.learner, env.obs_len(), &tensors).with_context(|| {
                    // Only the paper's layout is sized by the map and the team.
                    let hint = if universal {
                        ""
                    } else {
                        "; its observation is the paper's, sized by the map and the team: a team for any map and \
                         any N trains with observation.layout = \"universal\" ([env.observation] in --config)"
                    };
                    format!(
                        "{} (trained on {} with {} agents{hint})",
                        latest.display(),
                        run.run.map,
                        run.run.n_agents
                    )
                })?;
            policy.set_split_decisions(split_decisions);
            let mixer_params = tensors.mixer_params();
            let agent_params = policy.agent().n_params();
            let cost = ModelCost { agent_params, mixer_params, agent_bytes: agent_params * 4 };
            Ok(Built { env, policy: Box::new(policy), cost: Some(cost) })
        }
    }
}

/// The learner a `--checkpoint` run directory (or one of its checkpoints)
/// trained, from its checksummed state: what acts when no algorithm is named.
pub fn trained_algorithm(arg: &Path) -> Result<Algorithm> {
    let (dir, chosen) = run_and_checkpoint(arg)?;
    let checkpoint = match chosen {
        Some(checkpoint) => checkpoint,
        None => latest_checkpoint(&dir)?.with_context(|| format!("{}: no checkpoint yet", dir.display()))?,
    };
    Ok(Algorithm::Learner(read_state(&checkpoint)?.trainer.algo))
}

/// A `--checkpoint` argument as (run directory, checkpoint): a run
/// directory acts with its latest checkpoint; one of its checkpoints
/// (`run/checkpoints/<steps>`, or a link to one) acts with that one.
/// Symbolic links are followed, so a linked run or checkpoint works.
fn run_and_checkpoint(arg: &Path) -> Result<(std::path::PathBuf, Option<std::path::PathBuf>)> {
    let path = std::fs::canonicalize(arg).with_context(|| format!("--checkpoint {}", arg.display()))?;
    if path.join("state.json").is_file() && !path.join(crate::layout::CONFIG_FILE).exists() {
        let run = path.parent().and_then(Path::parent).with_context(|| {
            format!("--checkpoint {}: a checkpoint outside a run directory", arg.display())
        })?;
        return Ok((run.to_path_buf(), Some(path)));
    }
    Ok((path, None))
}

/// The environment a checkpoint is evaluated on: the one it was trained
/// on, with what the command line sets on top (`--config`'s keys,
/// `--reward`, `--intruders`). Every setting that differs from training
/// gets a note naming its source, and one line lists the settings taken
/// from the checkpoint that the command line alone would have set
/// otherwise (another map's own horizon, a profile the flags leave out).
fn evaluation_env(dir: &Path, run: &ResolvedRun, env_args: &EnvArgs) -> Result<EnvConfig> {
    let trained = &run.env;
    let source = env_args.source()?;
    let (env_config, sources) =
        source.resolve_over(trained).with_context(|| format!("the environment of {}", dir.display()))?;
    let (was, now) = (Table::try_from(trained)?, Table::try_from(&env_config)?);
    for (key, origin) in &sources {
        crate::note!(
            "{origin} changes {key} to {} ({} was trained with {})",
            show(&now, key),
            dir.display(),
            show(&was, key)
        );
    }
    // What the flags would give without the checkpoint: the evaluated map's
    // own defaults, --config and the flags.
    if let Ok(alone) = source.resolve() {
        let alone = Table::try_from(&alone)?;
        let kept: Vec<String> = crate::config::changed_keys(&alone, &now)
            .into_iter()
            .map(|key| {
                format!("{key} = {} (the map and flags alone give {})", show(&now, &key), show(&alone, &key))
            })
            .collect();
        if !kept.is_empty() {
            crate::note!(
                "from the checkpoint {}: {}; a --config [env] table sets them",
                dir.display(),
                kept.join(", ")
            );
        }
    }
    let given = source.map.bytes().ok();
    let differs = match (trained_map(dir, &run.run), &given) {
        (Some((trained, _)), Some(given)) => first_differing_row(&trained, given).is_some(),
        _ => true,
    };
    if differs {
        crate::note!(
            "{} was trained on {} and is evaluated on {} (a test of how it generalises)",
            dir.display(),
            run.run.map,
            env_args.map.display()
        );
    }
    Ok(env_config)
}

/// The value at dotted `key` of a table, as TOML writes it ("(unset)" when absent).
fn show(table: &Table, key: &str) -> String {
    crate::config::lookup(table, key).map_or_else(|| "(unset)".into(), toml::Value::to_string)
}
