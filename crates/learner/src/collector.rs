//! The rollout side of training, as EPyMARL's runner is to its learner: a
//! batch of environments stepped together, ε-greedy actions from the
//! learner's values and the exploration stream, and every transition
//! written into the replay buffer. It owns what only collection touches
//! (the batch, its buffers, the exploration stream, the scratch of action
//! choice); the trainer decides when to collect, update and evaluate.

use std::sync::Arc;

use env_grid::seeding::{Stream, indexed_rng};
use env_grid::{BatchBuffers, EnvBatch, N_ACTIONS, World};
use rand::{Rng, RngCore};
use rand_chacha::ChaCha8Rng;

use crate::LearnerError;
use crate::acting::masked_argmax;
use crate::config::TrainConfig;
use crate::learners::Learner;
use crate::profile::{Laps, Phase, Profile};
use crate::replay::ReplayBuffer;

/// Collects ε-greedy episodes of a batch of environments into a replay buffer.
pub(crate) struct Collector {
    batch: EnvBatch,
    /// The maps episodes draw from (one: every episode on it, no draw).
    pool: Vec<Arc<World>>,
    /// The team sizes batches draw from (one: no draw), and which the
    /// batch plays now.
    teams: Vec<usize>,
    team: usize,
    buffers: BatchBuffers,
    exploration_rng: ChaCha8Rng,
    /// The replay slot of each environment's episode.
    slots: Vec<usize>,
    /// The step of the episode the next transition is.
    step: usize,
    /// Σ team reward of each environment's episode so far.
    returns: Vec<f64>,
    actions: Vec<u8>,
    chosen: Vec<u32>,
    q: Vec<f32>,
    /// One transition's rewards as the replay stores them.
    stored_rewards: Vec<f32>,
}

impl Collector {
    /// `n_envs` environments on the maps of `pool` (each episode draws one
    /// when there are several) with a team of each size of `teams` (each
    /// batch draws one when there are several), exploring with the
    /// exploration stream of `seed`.
    pub fn new(
        pool: &[Arc<World>],
        teams: &[usize],
        n_envs: usize,
        seed: u64,
    ) -> Result<Collector, LearnerError> {
        let Some(first) = pool.first() else {
            return Err(LearnerError::Config("a training needs at least one map".into()));
        };
        let Some(&n_agents) = teams.first() else {
            return Err(LearnerError::Config("a training needs a team size".into()));
        };
        let batch = EnvBatch::new(Arc::clone(first), n_agents, n_envs)?;
        let buffers = batch.buffers();
        Ok(Collector {
            batch,
            pool: pool.to_vec(),
            teams: teams.to_vec(),
            team: 0,
            buffers,
            exploration_rng: indexed_rng(seed, Stream::Exploration, 0),
            slots: Vec::new(),
            step: 0,
            returns: Vec::new(),
            actions: vec![0; n_envs * n_agents],
            chosen: vec![0; n_envs * n_agents],
            q: Vec::new(),
            stored_rewards: Vec::new(),
        })
    }

    /// The environments.
    pub fn batch(&self) -> &EnvBatch {
        &self.batch
    }

    /// The exploration stream, for a checkpoint.
    pub fn exploration_rng(&self) -> &ChaCha8Rng {
        &self.exploration_rng
    }

    /// Continues the exploration stream from a checkpoint.
    pub fn set_exploration_rng(&mut self, rng: ChaCha8Rng) {
        self.exploration_rng = rng;
    }

    /// Σ team reward of each environment's episode so far.
    pub fn returns(&self) -> &[f64] {
        &self.returns
    }

    /// Draws the team size of the batch of episodes `first_episode`
    /// onwards of run `seed` from its own sub-stream (a resumed run draws
    /// what the uninterrupted one would have) and rebuilds the batch for
    /// it; returns its index. One size: no draw.
    pub fn draw_team(&mut self, seed: u64, first_episode: u64) -> Result<usize, LearnerError> {
        if self.teams.len() > 1 {
            let mut draw = indexed_rng(seed, Stream::TeamDraw, 1 + first_episode);
            let team = draw.random_range(0..self.teams.len());
            if team != self.team {
                let (n_agents, n_envs) = (self.teams[team], self.batch.n_envs());
                self.batch = EnvBatch::new(Arc::clone(&self.pool[0]), n_agents, n_envs)?;
                self.buffers = self.batch.buffers();
                self.actions = vec![0; n_envs * n_agents];
                self.chosen = vec![0; n_envs * n_agents];
                self.team = team;
            }
        }
        Ok(self.team)
    }

    /// Starts one episode in every environment, episodes `first_episode`
    /// onwards of run `seed` (each its own environment seed), each in a
    /// replay slot of its own.
    pub fn begin(
        &mut self,
        seed: u64,
        first_episode: u64,
        replay: &mut ReplayBuffer,
    ) -> Result<(), LearnerError> {
        let n_envs = self.batch.n_envs();
        if self.pool.len() > 1 {
            // Episode e plays the map its own sub-stream draws, so a resumed
            // run draws what the uninterrupted one would have.
            for k in 0..n_envs {
                let mut draw = indexed_rng(seed, Stream::MapDraw, 1 + first_episode + k as u64);
                let world = &self.pool[draw.random_range(0..self.pool.len())];
                self.batch.set_world(k, world)?;
            }
        }
        let seeds: Vec<u64> = (0..n_envs)
            .map(|k| indexed_rng(seed, Stream::Env, 1 + first_episode + k as u64).next_u64())
            .collect();
        self.batch.reset(&seeds, &mut self.buffers)?;
        self.slots = (0..n_envs).map(|_| replay.begin_episode()).collect();
        self.step = 0;
        self.returns = vec![0.0; n_envs];
        self.store_inputs(replay);
        Ok(())
    }

    /// One ε-greedy step of every environment, its transitions written into
    /// `replay` (rewards as `train` says they are stored); whether the
    /// episodes ended.
    pub fn step(
        &mut self,
        epsilon: f64,
        learner: &mut dyn Learner,
        train: &TrainConfig,
        replay: &mut ReplayBuffer,
        profile: Option<&mut Profile>,
    ) -> Result<bool, LearnerError> {
        let mut laps = Laps::new(profile);
        let n_agents = self.batch.n_agents();
        self.choose_actions(epsilon, learner)?;
        laps.lap(Phase::Act);
        let done = self.batch.step(&self.actions, &mut self.buffers)?;
        laps.lap(Phase::EnvStep);
        let scale = train.reward_scale as f32;
        for (k, episode_return) in self.returns.iter_mut().enumerate() {
            let reward = self.buffers.team_rewards[k];
            *episode_return += f64::from(reward);
            let rewards = match train.agent_rewards {
                true => &self.buffers.agent_rewards[k * n_agents..(k + 1) * n_agents],
                false => std::slice::from_ref(&self.buffers.team_rewards[k]),
            };
            // Only the TD targets see the scale (1 leaves the bits alone).
            let stored = &mut self.stored_rewards;
            stored.clear();
            stored.extend(rewards.iter().map(|&r| if scale == 1.0 { r } else { r * scale }));
            replay.write_transition(
                self.slots[k],
                self.step,
                &self.actions[k * n_agents..(k + 1) * n_agents],
                stored,
            );
        }
        self.step += 1;
        self.store_inputs(replay);
        laps.lap(Phase::ReplayWrite);
        Ok(done)
    }

    fn store_inputs(&mut self, replay: &mut ReplayBuffer) {
        let n_agents = self.batch.n_agents();
        let (obs_len, state_len) = (self.batch.obs_len() * n_agents, self.batch.state_len());
        let avail_len = n_agents * N_ACTIONS;
        for (k, &slot) in self.slots.iter().enumerate() {
            replay.write_step_inputs(
                slot,
                self.step,
                &self.buffers.obs[k * obs_len..(k + 1) * obs_len],
                &self.buffers.state[k * state_len..(k + 1) * state_len],
                &self.buffers.avail[k * avail_len..(k + 1) * avail_len],
            );
        }
    }

    /// ε-greedy over each agent's available actions, all agents of all
    /// environments in one forward.
    fn choose_actions(&mut self, epsilon: f64, learner: &mut dyn Learner) -> Result<(), LearnerError> {
        let rows = self.actions.len();
        if epsilon < 1.0 {
            learner.q_values(&self.buffers.obs, rows, self.batch.n_agents(), &mut self.q)?;
            masked_argmax(&self.q, &self.buffers.avail, &mut self.chosen);
        }
        for row in 0..rows {
            let avail = &self.buffers.avail[row * N_ACTIONS..(row + 1) * N_ACTIONS];
            let explore = self.exploration_rng.random::<f64>() < epsilon;
            self.actions[row] = if explore {
                let n = avail.iter().filter(|&&a| a != 0).count();
                let pick = self.exploration_rng.random_range(0..n.max(1));
                avail.iter().enumerate().filter(|(_, a)| **a != 0).nth(pick).map_or(0, |(i, _)| i as u8)
            } else {
                self.chosen[row] as u8
            };
        }
        Ok(())
    }
}
