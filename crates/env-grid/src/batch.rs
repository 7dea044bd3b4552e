//! Several environments stepped together, writing into caller-owned buffers.

use std::sync::Arc;

use rayon::prelude::*;

use crate::{Action, Env, EnvError, N_ACTIONS, World};

/// Flat buffers for a whole batch, owned by the caller and reused every step.
#[derive(Debug, Clone, PartialEq)]
pub struct BatchBuffers {
    /// `n_envs × n_agents × obs_len` observations.
    pub obs: Vec<f32>,
    /// `n_envs × state_len` global states.
    pub state: Vec<f32>,
    /// `n_envs × n_agents × 9` action availability (1 or 0).
    pub avail: Vec<u8>,
    /// `n_envs` team rewards of the last step.
    pub team_rewards: Vec<f32>,
    /// `n_envs × n_agents` agent rewards of the last step.
    pub agent_rewards: Vec<f32>,
}

/// `n_envs` environments on one world with the same number of agents.
///
/// All episodes have the same horizon, so the batch is reset and ends as one.
#[derive(Debug)]
pub struct EnvBatch {
    envs: Vec<Env>,
    actions: Vec<Action>,
}

impl EnvBatch {
    /// `n_envs` environments of `n_agents` agents each on `world`.
    pub fn new(world: Arc<World>, n_agents: usize, n_envs: usize) -> Result<EnvBatch, EnvError> {
        if n_envs == 0 {
            return Err(EnvError::Config("an environment batch needs at least one environment".into()));
        }
        let envs =
            (0..n_envs).map(|_| Env::new(Arc::clone(&world), n_agents)).collect::<Result<Vec<_>, _>>()?;
        Ok(EnvBatch { envs, actions: Vec::with_capacity(n_agents) })
    }

    /// Puts environment k on `world` for its next episode (a new
    /// environment when the world differs; reset it before stepping). The
    /// world must fit the batch ([`EnvBatch::check_world`]).
    pub fn set_world(&mut self, k: usize, world: &Arc<World>) -> Result<(), EnvError> {
        let Some(env) = self.envs.get(k) else {
            return Err(EnvError::Config(format!("no environment {k} in a batch of {}", self.n_envs())));
        };
        if Arc::ptr_eq(env.world(), world) {
            return Ok(());
        }
        self.check_world(world)?;
        self.envs[k] = Env::new(Arc::clone(world), self.n_agents())?;
        Ok(())
    }

    /// Whether an environment on `world` could join the batch: the batch's
    /// observation and state lengths (a pool of maps of different sizes
    /// needs the universal layout) and its horizon (a batch's episodes end
    /// together).
    pub fn check_world(&self, world: &World) -> Result<(), EnvError> {
        let n_agents = self.n_agents();
        let (obs_len, state_len) = (self.obs_len(), self.state_len());
        if world.obs_len(n_agents) != obs_len || world.state_len(n_agents) != state_len {
            return Err(EnvError::Config(format!(
                "a map of the pool gives observations of {} and states of {} floats, the batch's are {obs_len} and \
                 {state_len}: maps of different sizes share a batch under observation.layout = \"universal\" only",
                world.obs_len(n_agents),
                world.state_len(n_agents)
            )));
        }
        let horizon = self.envs[0].horizon();
        if world.config().horizon != horizon {
            return Err(EnvError::Config(format!(
                "a map of the pool has horizon {}, the batch's is {horizon}: a batch's episodes end together",
                world.config().horizon
            )));
        }
        Ok(())
    }

    /// Environments in the batch.
    pub fn n_envs(&self) -> usize {
        self.envs.len()
    }

    /// Agents in each environment.
    pub fn n_agents(&self) -> usize {
        self.envs[0].n_agents()
    }

    /// Length of one agent's observation.
    pub fn obs_len(&self) -> usize {
        self.envs[0].obs_len()
    }

    /// Length of one environment's global state.
    pub fn state_len(&self) -> usize {
        self.envs[0].state_len()
    }

    /// The environments, in batch order.
    pub fn envs(&self) -> &[Env] {
        &self.envs
    }

    /// Buffers of the right sizes for this batch.
    pub fn buffers(&self) -> BatchBuffers {
        let (n_envs, n_agents) = (self.n_envs(), self.n_agents());
        BatchBuffers {
            obs: vec![0.0; n_envs * n_agents * self.obs_len()],
            state: vec![0.0; n_envs * self.state_len()],
            avail: vec![0; n_envs * n_agents * N_ACTIONS],
            team_rewards: vec![0.0; n_envs],
            agent_rewards: vec![0.0; n_envs * n_agents],
        }
    }

    /// Resets environment k with `seeds[k]` and writes the first observations.
    pub fn reset(&mut self, seeds: &[u64], out: &mut BatchBuffers) -> Result<(), EnvError> {
        if seeds.len() != self.n_envs() {
            return Err(EnvError::BufferSize { what: "seeds", expected: self.n_envs(), found: seeds.len() });
        }
        self.check(out)?;
        for (env, &seed) in self.envs.iter_mut().zip(seeds) {
            env.reset(seed);
        }
        out.team_rewards.fill(0.0);
        out.agent_rewards.fill(0.0);
        self.write(out)
    }

    /// Steps every environment with its agents' action indices
    /// (`n_envs × n_agents`) and writes observations, states, masks and
    /// rewards. Returns whether the episodes reached their horizon.
    ///
    /// The environments step on rayon's threads where there are several
    /// (each owns its generators, so the bits are those of one thread).
    /// An action index out of range is refused before any environment
    /// steps; an environment's own error (an unavailable action) is that
    /// of the first failing environment, after the others have stepped.
    pub fn step(&mut self, actions: &[u8], out: &mut BatchBuffers) -> Result<bool, EnvError> {
        let n_agents = self.n_agents();
        if actions.len() != self.n_envs() * n_agents {
            return Err(EnvError::ActionCount { expected: self.n_envs() * n_agents, found: actions.len() });
        }
        self.check(out)?;
        self.actions.clear();
        for &a in actions {
            self.actions.push(Action::try_from(a)?);
        }
        let (obs_chunk, state_chunk, avail_chunk) =
            (n_agents * self.obs_len(), self.state_len(), n_agents * N_ACTIONS);
        let step_one = |env: &mut Env,
                        actions: &[Action],
                        team: &mut f32,
                        agents: &mut [f32],
                        obs: &mut [f32],
                        state: &mut [f32],
                        avail: &mut [u8]|
         -> Result<bool, EnvError> {
            let outcome = env.step(actions)?;
            *team = outcome.team_reward as f32;
            for (slot, &r) in agents.iter_mut().zip(env.agent_rewards()) {
                *slot = r as f32;
            }
            write_env(env, obs, state, avail)?;
            Ok(outcome.done)
        };
        let BatchBuffers { obs, state, avail, team_rewards, agent_rewards } = out;
        if self.envs.len() < 2 || rayon::current_num_threads() < 2 {
            let mut done = true;
            for (k, env) in self.envs.iter_mut().enumerate() {
                done &= step_one(
                    env,
                    &self.actions[k * n_agents..(k + 1) * n_agents],
                    &mut team_rewards[k],
                    &mut agent_rewards[k * n_agents..(k + 1) * n_agents],
                    &mut obs[k * obs_chunk..(k + 1) * obs_chunk],
                    &mut state[k * state_chunk..(k + 1) * state_chunk],
                    &mut avail[k * avail_chunk..(k + 1) * avail_chunk],
                )?;
            }
            return Ok(done);
        }
        let outcomes: Vec<Result<bool, EnvError>> = self
            .envs
            .par_iter_mut()
            .zip(self.actions.par_chunks(n_agents))
            .zip(team_rewards.par_iter_mut())
            .zip(agent_rewards.par_chunks_mut(n_agents))
            .zip(obs.par_chunks_mut(obs_chunk.max(1)))
            .zip(state.par_chunks_mut(state_chunk.max(1)))
            .zip(avail.par_chunks_mut(avail_chunk.max(1)))
            .map(|((((((env, actions), team), agents), obs), state), avail)| {
                step_one(env, actions, team, agents, obs, state, avail)
            })
            .collect();
        let mut done = true;
        for outcome in outcomes {
            done &= outcome?;
        }
        Ok(done)
    }

    fn check(&self, out: &BatchBuffers) -> Result<(), EnvError> {
        let expected = self.buffers_shape();
        let found = (
            out.obs.len(),
            out.state.len(),
            out.avail.len(),
            out.team_rewards.len(),
            out.agent_rewards.len(),
        );
        if expected != found {
            return Err(EnvError::BufferSize {
                what: "batch",
                expected: expected.0 + expected.1 + expected.2 + expected.3 + expected.4,
                found: found.0 + found.1 + found.2 + found.3 + found.4,
            });
        }
        Ok(())
    }

    fn buffers_shape(&self) -> (usize, usize, usize, usize, usize) {
        let (n_envs, n_agents) = (self.n_envs(), self.n_agents());
        (
            n_envs * n_agents * self.obs_len(),
            n_envs * self.state_len(),
            n_envs * n_agents * N_ACTIONS,
            n_envs,
            n_envs * n_agents,
        )
    }

    fn write(&self, out: &mut BatchBuffers) -> Result<(), EnvError> {
        let n_agents = self.n_agents();
        let obs_chunk = n_agents * self.obs_len();
        let state_chunk = self.state_len();
        let avail_chunk = n_agents * N_ACTIONS;
        for (k, env) in self.envs.iter().enumerate() {
            write_env(
                env,
                &mut out.obs[k * obs_chunk..(k + 1) * obs_chunk],
                &mut out.state[k * state_chunk..(k + 1) * state_chunk],
                &mut out.avail[k * avail_chunk..(k + 1) * avail_chunk],
            )?;
        }
        Ok(())
    }
}

/// One environment's observations, state and action masks into its chunks
/// of the batch's buffers.
fn write_env(env: &Env, obs: &mut [f32], state: &mut [f32], avail: &mut [u8]) -> Result<(), EnvError> {
    env.write_observations(obs)?;
    env.write_state(state)?;
    env.write_available(avail)
}
