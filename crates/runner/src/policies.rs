//! One place that turns `--algo`/`--policy` (and `--checkpoint`) into an
//! environment and a policy, so rollout and eval treat every algorithm alike.

use std::path::Path;
use std::sync::Arc;

use anyhow::{Context, Result, bail};
use env_grid::{Env, World};
use learner::LearnedPolicy;
use mvpm_policy::{Algorithm, Policy};

use crate::args::EnvArgs;
use crate::config::{build_env, load_grid};
use crate::train::{ResolvedRun, latest_checkpoint, load_tensors};

/// Model cost of a learned policy (paper Fig. 13).
#[derive(Debug, Clone, Copy, serde::Serialize, serde::Deserialize)]
pub struct ModelCost {
    /// Trained parameters of the agent network (the part that decides).
    pub agent_params: usize,
    /// Trained parameters of the mixer (training only).
    pub mixer_params: usize,
    /// Bytes of the agent network's f32 parameters.
    pub agent_bytes: usize,
}

pub struct Built {
    pub env: Env,
    pub policy: Box<dyn Policy>,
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
    match algorithm {
        Algorithm::Classic(algorithm) => {
            if checkpoint.is_some() {
                bail!("--checkpoint applies to learned algorithms only, not {}", algorithm.name());
            }
            Ok(Built { env: build_env(env_args)?, policy: baselines_classic::policy(algorithm), cost: None })
        }
        Algorithm::Learner(algo) => {
            let Some(dir) = checkpoint else {
                bail!(
                    "{} is a learner: pass --checkpoint DIR (a run directory of `mvpm train`)",
                    algo.name()
                );
            };
            let run = ResolvedRun::load(dir)?;
            if run.learner.algo != algo {
                bail!("{}: the run trained {}, not {}", dir.display(), run.learner.algo.name(), algo.name());
            }
            let latest =
                latest_checkpoint(dir)?.with_context(|| format!("{}: no checkpoint yet", dir.display()))?;
            let mut env_config = run.env.clone();
            if let Some(file) = &env_args.config {
                let (config, changed) = crate::config::with_config_file(&env_config, file, &env_args.map)?;
                if !changed.is_empty() {
                    crate::note!(
                        "{}: changes {} of the environment {} was trained on",
                        file.display(),
                        changed.join(", "),
                        dir.display()
                    );
                }
                env_config = config;
            }
            if let Some(reward) = env_args.reward {
                env_config.reward = reward;
            }
            if let Some(model) = env_args.intruders {
                env_config.intruders.model = model;
            }
            env_config.validate().with_context(|| format!("the environment of {}", dir.display()))?;
            if !same_file(Path::new(&run.run.map), &env_args.map) {
                crate::note!(
                    "{} was trained on {} and is evaluated on {} (a test of how it generalises)",
                    dir.display(),
                    run.run.map,
                    env_args.map.display()
                );
            }
            let map = env_args.map.display().to_string();
            let world =
                Arc::new(World::new(load_grid(&env_args.map)?, env_config).with_context(|| map.clone())?);
            let env = Env::new(world, env_args.agents)
                .with_context(|| format!("--agents {} on {map}", env_args.agents))?;
            let tensors = load_tensors(&latest)?;
            let policy =
                LearnedPolicy::from_checkpoint(&run.learner, env.obs_len(), &tensors).with_context(|| {
                    format!(
                        "{} (trained on {} with {} agents)",
                        latest.display(),
                        run.run.map,
                        run.run.n_agents
                    )
                })?;
            let mixer_params = tensors.mixer_params();
            let agent_params = policy.agent().n_params();
            let cost = ModelCost { agent_params, mixer_params, agent_bytes: agent_params * 4 };
            Ok(Built { env, policy: Box::new(policy), cost: Some(cost) })
        }
    }
}

/// Whether two paths name the same file (by canonical path when both exist).
fn same_file(a: &Path, b: &Path) -> bool {
    match (a.canonicalize(), b.canonicalize()) {
        (Ok(a), Ok(b)) => a == b,
        _ => a == b,
    }
}
