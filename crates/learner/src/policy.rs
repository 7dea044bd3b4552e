//! A trained agent network behind the same [`Policy`] seam the classic
//! planners implement.

use candle_core::Device;
use candle_nn::VarMap;
use env_grid::{Action, Env};
use mvpm_policy::{Policy, PolicyError};
use rand::SeedableRng;

use crate::LearnerError;
use crate::acting::{GreedyActor, module_forward};
use crate::agent::{AgentNetwork, build_agent};
use crate::checkpoint::{CheckpointTensors, Network, load_vars};
use crate::config::LearnerConfig;
use crate::fast::{AgentBuffers, FastAgent, Layout, fast_agent, var_getter};

/// A trained agent acting greedily: each agent from its own observation.
pub struct LearnedPolicy {
    name: &'static str,
    agent: Box<dyn AgentNetwork>,
    frozen: Option<Box<dyn candle_core::Module + Send + Sync>>,
    /// The fast path's twin of `agent`, where training would take the fast
    /// path ([`takes_fast_path`](crate::takes_fast_path)); it acts when present.
    fast: Option<FastActor>,
    actor: GreedyActor,
}

/// An agent network on flat parameters, for acting.
#[derive(Debug)]
struct FastActor {
    agent: FastAgent,
    params: Vec<f32>,
    buffers: AgentBuffers,
}

impl std::fmt::Debug for LearnedPolicy {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("LearnedPolicy")
            .field("name", &self.name)
            .field("agent", &self.agent)
            .finish_non_exhaustive()
    }
}

impl LearnedPolicy {
    /// The online agent network of a training checkpoint, for a learner of
    /// `config` with observations of `obs_len`: with `train.keep_best`, the
    /// one of its best greedy evaluation, where the checkpoint holds one.
    pub fn from_checkpoint(
        config: &LearnerConfig,
        obs_len: usize,
        checkpoint: &CheckpointTensors,
    ) -> Result<LearnedPolicy, LearnerError> {
        let varmap = VarMap::new();
        // The draws are overwritten by the stored weights.
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(0);
        let agent = build_agent(
            config.agent_kind(),
            &config.agent,
            obs_len,
            &varmap,
            crate::checkpoint::AGENT,
            &Device::Cpu,
            &mut rng,
        )?;
        let network = match config.train.keep_best && checkpoint.has(Network::Best) {
            true => Network::Best,
            false => Network::Online,
        };
        load_vars(&varmap, checkpoint, network)?;
        let mut policy = LearnedPolicy::new(config.algo.name(), agent)?;
        // The same decision as training's: a CPU whose training takes the
        // reference also acts with it.
        if crate::learners::takes_fast_path(config) {
            let mut layout = Layout::default();
            let get = var_getter(&varmap);
            let agent = fast_agent(config, obs_len, crate::checkpoint::AGENT, &mut layout, &get)?;
            let mut params = vec![0f32; layout.len()];
            layout.import(&get, &mut params)?;
            policy.fast = Some(FastActor { agent, params, buffers: AgentBuffers::default() });
        }
        Ok(policy)
    }

    /// Acts with `agent`'s current weights (frozen now, when it has a faster frozen form).
    pub fn new(name: &'static str, agent: Box<dyn AgentNetwork>) -> Result<LearnedPolicy, LearnerError> {
        let frozen = agent.frozen()?;
        Ok(LearnedPolicy { name, agent, frozen, fast: None, actor: GreedyActor::default() })
    }

    /// The agent network that decides.
    pub fn agent(&self) -> &dyn AgentNetwork {
        self.agent.as_ref()
    }

    /// Whether it acts on the fast path (exactly where training would).
    pub fn is_fast(&self) -> bool {
        self.fast.is_some()
    }
}

impl Policy for LearnedPolicy {
    fn name(&self) -> &'static str {
        self.name
    }

    fn reset(&mut self, _env: &Env, _seed: u64) {}

    fn act(&mut self, env: &Env, actions: &mut [Action]) -> Result<(), PolicyError> {
        let n = env.n_agents();
        if actions.len() != n {
            return Err(PolicyError::ActionSlots { expected: n, found: actions.len() });
        }
        let (agent, frozen, fast) = (&self.agent, &self.frozen, &mut self.fast);
        self.actor
            .act(
                env,
                |obs, rows, q| match (fast, frozen) {
                    (Some(fast), _) => {
                        // The parameters never change: version 0 throughout.
                        fast.agent.infer(&fast.params, 0, obs, rows, &mut fast.buffers, q);
                        Ok(())
                    }
                    (None, Some(frozen)) => module_forward(|x| frozen.forward(x), obs, rows, q),
                    (None, None) => module_forward(|x| agent.forward(x), obs, rows, q),
                },
                actions,
            )
            .map_err(|e| PolicyError::Failed(e.to_string()))
    }
}
