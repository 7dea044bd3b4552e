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
use crate::shapes::NetworkShapes;

/// A trained agent acting greedily: each agent from its own observation.
pub struct LearnedPolicy {
    name: &'static str,
    agent: Box<dyn AgentNetwork>,
    frozen: Option<Box<dyn candle_core::Module + Send + Sync>>,
    /// The fast path's twin of `agent`, where training would take the fast
    /// path ([`takes_fast_path`](crate::takes_fast_path)); it acts when present.
    fast: Option<FastActor>,
    /// Whether decisions split the first layer as training's own acting
    /// does ([`set_split_decisions`](Self::set_split_decisions)).
    split: bool,
    actor: GreedyActor,
}

/// An agent network on flat parameters, for acting.
#[derive(Debug)]
struct FastActor {
    agent: FastAgent,
    params: Vec<f32>,
    buffers: AgentBuffers,
    /// The columns and team size the first layer is split for: decisions
    /// compute what a team's agents observe alike once, as training's own
    /// acting and evaluations do (a new map or team size re-splits).
    split_for: Option<SplitKey>,
}

/// The shared and discrete columns and the team size of a split.
type SplitKey = ((usize, usize), [(usize, usize); 4], usize);

impl FastActor {
    /// Splits the agent's first layer for `env`'s observations unless it
    /// already is (`None`: leaves it whole); the fused weights are rebuilt
    /// for the new parts.
    ///
    /// Training's discrete columns, and the window's teammate counts
    /// besides: mostly 0 or 1, looked up then, and a row with two teammates
    /// on one cell goes through the kernel (training keeps them in the
    /// kernel, whose backward would otherwise fall back for a whole batch).
    fn split_for(&mut self, env: Option<&Env>) -> Result<(), LearnerError> {
        let Some(env) = env else {
            if self.split_for.take().is_some() {
                // Fewer than two parts: the layer whole again.
                self.agent.split_columns(0..0, &[], 1)?;
                self.buffers = AgentBuffers::default();
            }
            return Ok(());
        };
        let n_agents = env.n_agents();
        let layout = env.obs_layout();
        let shapes = NetworkShapes::of(layout, env.obs_len(), env.state_len(), n_agents);
        let teammates = (layout.window_teammates.start, layout.window_teammates.end);
        let [a, b, c] = shapes.discrete_obs;
        let key = (shapes.shared_obs, [a, b, c, teammates], n_agents);
        if self.split_for != Some(key) {
            let discrete = key.1.map(|(start, end)| start..end);
            self.agent.split_columns(shapes.shared_obs.0..shapes.shared_obs.1, &discrete, n_agents)?;
            self.buffers = AgentBuffers::default();
            self.split_for = Some(key);
        }
        Ok(())
    }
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
            policy.fast =
                Some(FastActor { agent, params, buffers: AgentBuffers::default(), split_for: None });
        }
        Ok(policy)
    }

    /// Acts with `agent`'s current weights (frozen now, when it has a faster frozen form).
    pub fn new(name: &'static str, agent: Box<dyn AgentNetwork>) -> Result<LearnedPolicy, LearnerError> {
        let frozen = agent.frozen()?;
        Ok(LearnedPolicy { name, agent, frozen, fast: None, split: false, actor: GreedyActor::default() })
    }

    /// The agent network that decides.
    pub fn agent(&self) -> &dyn AgentNetwork {
        self.agent.as_ref()
    }

    /// Whether it acts on the fast path (exactly where training would).
    pub fn is_fast(&self) -> bool {
        self.fast.is_some()
    }

    /// With `on`, a KAN agent on the fast path decides as training's own
    /// acting and evaluations do: the columns every agent of the team
    /// observes alike (the pooled global maps) once per team, the discrete
    /// ones (cell states, one-hot codes, the window's teammate counts)
    /// looked up. Measured on map2 × 6 (`mvpm bench decision`, Zen 3): the
    /// universal KAN-Mix decides in 0.5–0.6 of the time. The sums are
    /// re-associated, so an action whose value ties another's within
    /// rounding may differ from the default's, which keeps every committed
    /// evaluation's bits. Nothing changes for an MLP agent.
    pub fn set_split_decisions(&mut self, on: bool) {
        self.split = on;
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
        if let Some(fast) = &mut self.fast {
            fast.split_for(self.split.then_some(env)).map_err(|e| PolicyError::Failed(e.to_string()))?;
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

#[cfg(test)]
mod tests {
    use std::sync::Arc;

    use env_grid::{Env, EnvConfig, Grid, ObsKind, World};
    use mvpm_policy::Policy;

    use crate::{LearnerAlgorithm, LearnerConfig, Trainer};

    /// The first layer is whole unless split decisions are asked for (so a
    /// default evaluation never rests on the split's rounding), split for
    /// the environment acted in when they are, and whole again after.
    #[test]
    fn decisions_split_the_first_layer_only_when_asked() {
        let mut config = EnvConfig::new(20);
        config.observation.layout = ObsKind::Universal;
        let grid = Grid::parse(&format!("{}\n", vec![".".repeat(8); 6].join("\n")), "open").unwrap();
        let world = Arc::new(World::new(grid, config).unwrap());
        let mut learner = LearnerConfig::new(LearnerAlgorithm::KanMix);
        learner.train.n_envs = 1;
        learner.train.buffer_transitions = 200;
        let trainer = Trainer::new(learner, world.clone(), 3, 1).unwrap();
        let mut policy = trainer.policy().unwrap();
        if !policy.is_fast() {
            // A CPU whose training takes the reference: nothing to split.
            return;
        }
        let mut env = Env::new(world, 3).unwrap();
        env.reset(2);
        let mut actions = vec![env_grid::Action::Stay; 3];
        let split = |p: &super::LearnedPolicy| p.fast.as_ref().unwrap().split_for;
        policy.act(&env, &mut actions).unwrap();
        assert_eq!(split(&policy), None, "whole by default");
        policy.set_split_decisions(true);
        policy.act(&env, &mut actions).unwrap();
        let layout = env.obs_layout();
        let key = split(&policy).expect("split when asked");
        assert_eq!(key.0, (layout.shared().start, layout.shared().end));
        assert_eq!(key.1[3], (layout.window_teammates.start, layout.window_teammates.end));
        assert_eq!(key.2, 3);
        policy.set_split_decisions(false);
        policy.act(&env, &mut actions).unwrap();
        assert_eq!(split(&policy), None, "whole again");
    }
}
