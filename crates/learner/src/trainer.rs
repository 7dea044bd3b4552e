//! The training loop: ε-greedy rollouts over an environment batch, replay,
//! double-Q TD updates through the mixer, hard target updates, greedy
//! evaluations, and checkpoints that resume bit for bit.

use std::sync::Arc;

use candle_core::{Device, Tensor, Var};
use candle_nn::VarMap;
use env_grid::seeding::{Stream, indexed_rng};
use env_grid::{BatchBuffers, Env, EnvBatch, MeanMetrics, N_ACTIONS, World};
use mvpm_policy::LearnerAlgorithm;
use qmix_mixer::Mixer;
use rand::{Rng, RngCore, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use crate::LearnerError;
use crate::acting::{GreedyActor, masked_argmax, module_forward, q_values};
use crate::adam::Adam;
use crate::agent::{AgentNetwork, build_agent};
use crate::checkpoint::{ADAM, AGENT, CheckpointTensors, MIXER, Network, load_vars, sorted_vars};
use crate::config::LearnerConfig;
use crate::fast::FastEngine;
use crate::policy::LearnedPolicy;
use crate::replay::{ReplayBuffer, ReplayShape, Sample};

/// One finished training episode (a row of `metrics.csv`).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct EpisodeRow {
    /// Environment steps of training after this episode's batch.
    pub env_steps: u64,
    pub episode: u64,
    /// Σ_t team reward of the episode.
    pub episode_return: f64,
    pub coverage: f64,
    /// Means over the updates made while this episode's batch ran (`None`: no update yet).
    pub loss: Option<f64>,
    pub grad_norm: Option<f64>,
    pub td_error_abs: Option<f64>,
    pub q_taken_mean: Option<f64>,
    /// ε at the end of the episode.
    pub epsilon: f64,
    /// Means over the greedy evaluation episodes run after this episode,
    /// if an evaluation was due.
    pub eval: Option<MeanMetrics>,
}

/// Loss and friends of one update.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct UpdateStats {
    pub loss: f64,
    pub grad_norm: f64,
    pub td_error_abs: f64,
    pub q_taken_mean: f64,
}

/// A ChaCha generator's position, enough to continue its stream exactly.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct RngState {
    pub seed: Vec<u8>,
    pub stream: u64,
    /// The 128-bit word position, in decimal (JSON numbers stop at 64 bits).
    pub word_pos: String,
}

impl RngState {
    fn of(rng: &ChaCha8Rng) -> RngState {
        RngState {
            seed: rng.get_seed().to_vec(),
            stream: rng.get_stream(),
            word_pos: rng.get_word_pos().to_string(),
        }
    }

    fn restore(&self) -> Result<ChaCha8Rng, LearnerError> {
        let bad = || LearnerError::Checkpoint("malformed random-number-generator state".into());
        let seed: [u8; 32] = self.seed.as_slice().try_into().map_err(|_| bad())?;
        let mut rng = ChaCha8Rng::from_seed(seed);
        rng.set_stream(self.stream);
        rng.set_word_pos(self.word_pos.parse::<u128>().map_err(|_| bad())?);
        Ok(rng)
    }
}

/// Everything a checkpoint holds besides tensors and the replay buffer.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TrainerState {
    pub algo: LearnerAlgorithm,
    pub seed: u64,
    pub env_steps: u64,
    pub episodes: u64,
    pub updates: u64,
    pub evaluations: u64,
    /// Environment steps not yet turned into updates.
    pub pending_update_steps: u64,
    pub next_eval_at: u64,
    pub adam_steps: u64,
    pub exploration_rng: RngState,
    pub replay_rng: RngState,
}

/// Trains one learner on one world.
pub struct Trainer {
    config: LearnerConfig,
    seed: u64,
    batch: EnvBatch,
    buffers: BatchBuffers,
    eval_env: Env,
    agent: Box<dyn AgentNetwork>,
    mixer: Box<dyn Mixer>,
    target_agent: Box<dyn AgentNetwork>,
    target_mixer: Box<dyn Mixer>,
    online_vars: VarMap,
    target_vars: VarMap,
    /// (online, target) variable pairs in name order.
    var_pairs: Vec<(Var, Var)>,
    adam: Adam,
    replay: ReplayBuffer,
    sample: Sample,
    exploration_rng: ChaCha8Rng,
    replay_rng: ChaCha8Rng,
    env_steps: u64,
    episodes: u64,
    updates: u64,
    evaluations: u64,
    pending_update_steps: u64,
    next_eval_at: u64,
    actions: Vec<u8>,
    slots: Vec<usize>,
    chosen: Vec<u32>,
    /// The fast path (`train.fast`): when present it does the updates and
    /// the acting, and the candle networks are brought up to date from it
    /// whenever they are read.
    fast: Option<FastEngine>,
    q: Vec<f32>,
    /// Polled between environment steps and updates (see [`Trainer::set_stop`]).
    stop: Option<fn() -> bool>,
}

impl std::fmt::Debug for Trainer {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Trainer")
            .field("algo", &self.config.algo)
            .field("seed", &self.seed)
            .field("env_steps", &self.env_steps)
            .field("episodes", &self.episodes)
            .field("updates", &self.updates)
            .finish_non_exhaustive()
    }
}

impl Trainer {
    /// A fresh learner: weights drawn from the weight-init stream of `seed`.
    pub fn new(
        config: LearnerConfig,
        world: Arc<World>,
        n_agents: usize,
        seed: u64,
    ) -> Result<Trainer, LearnerError> {
        config.validate()?;
        let t = &config.train;
        let batch = EnvBatch::new(Arc::clone(&world), n_agents, t.n_envs)?;
        let eval_env = Env::new(Arc::clone(&world), n_agents)?;
        let (obs_len, state_len) = (batch.obs_len(), batch.state_len());
        let horizon = world.config().horizon as usize;
        let shapes = NetworkShapes { obs_len, state_len, n_agents };
        let mut init_rng = indexed_rng(seed, Stream::WeightInit, 0);
        let Networks { agent, mixer, vars: online_vars } = build_networks(&config, shapes, &mut init_rng)?;
        // The target networks start as copies; their own draws are overwritten.
        let mut scratch = ChaCha8Rng::seed_from_u64(0);
        let Networks { agent: target_agent, mixer: target_mixer, vars: target_vars } =
            build_networks(&config, shapes, &mut scratch)?;
        let var_pairs = paired_vars(&online_vars, &target_vars)?;
        let adam = Adam::new(named_trainable(agent.as_ref(), mixer.as_ref(), &online_vars)?, t.lr)?;

        let shape = ReplayShape { n_agents, obs_len, state_len, horizon };
        let replay = ReplayBuffer::new(shape, t.buffer_transitions, t.n_envs);
        let buffers = batch.buffers();
        let mut trainer = Trainer {
            seed,
            batch,
            buffers,
            eval_env,
            agent,
            mixer,
            target_agent,
            target_mixer,
            online_vars,
            target_vars,
            var_pairs,
            adam,
            replay,
            sample: Sample::default(),
            exploration_rng: indexed_rng(seed, Stream::Exploration, 0),
            replay_rng: indexed_rng(seed, Stream::Replay, 0),
            env_steps: 0,
            episodes: 0,
            updates: 0,
            evaluations: 0,
            pending_update_steps: 0,
            next_eval_at: if config.train.eval_interval == 0 { u64::MAX } else { config.train.eval_interval },
            actions: vec![0; config.train.n_envs * n_agents],
            slots: Vec::new(),
            chosen: vec![0; config.train.n_envs * n_agents],
            fast: None,
            q: Vec::new(),
            stop: None,
            config,
        };
        trainer.update_target()?;
        if trainer.config.train.fast && fast_path_pays() {
            let engine = FastEngine::new(
                &trainer.config,
                obs_len,
                state_len,
                n_agents,
                &trainer.online_vars,
                &trainer.target_vars,
            )?;
            trainer.fast = Some(engine);
        }
        Ok(trainer)
    }

    pub fn config(&self) -> &LearnerConfig {
        &self.config
    }

    pub fn env_steps(&self) -> u64 {
        self.env_steps
    }

    pub fn episodes(&self) -> u64 {
        self.episodes
    }

    pub fn updates(&self) -> u64 {
        self.updates
    }

    /// Whether the training budget `train.env_steps` is spent.
    pub fn is_done(&self) -> bool {
        self.env_steps >= self.config.train.env_steps
    }

    /// The online agent network (its weights brought up to date from the
    /// fast path first, when that is training).
    pub fn agent(&self) -> Result<&dyn AgentNetwork, LearnerError> {
        self.sync_networks()?;
        Ok(self.agent.as_ref())
    }

    /// The target agent network, up to date like [`agent`](Self::agent).
    pub fn target_agent(&self) -> Result<&dyn AgentNetwork, LearnerError> {
        self.sync_networks()?;
        Ok(self.target_agent.as_ref())
    }

    /// The online mixer, up to date like [`agent`](Self::agent).
    pub fn mixer(&self) -> Result<&dyn Mixer, LearnerError> {
        self.sync_networks()?;
        Ok(self.mixer.as_ref())
    }

    /// Writes the fast path's weights into the candle networks (nothing to
    /// do on the reference path).
    fn sync_networks(&self) -> Result<(), LearnerError> {
        match &self.fast {
            Some(engine) => engine.export(&self.online_vars, &self.target_vars),
            None => Ok(()),
        }
    }

    /// Whether updates and acting run on the fast path.
    pub fn is_fast(&self) -> bool {
        self.fast.is_some()
    }

    pub fn replay(&self) -> &ReplayBuffer {
        &self.replay
    }

    /// Runs one episode in every environment of the batch, learning as it
    /// goes, and returns one row per episode; the last row carries a greedy
    /// evaluation when one was due (every `train.eval_interval` steps and at
    /// the end of training).
    /// Makes [`train_batch`](Self::train_batch) poll `stop` before every
    /// environment step, update and evaluation step, and return
    /// [`LearnerError::Stopped`] as soon as it says so: a batch can take
    /// minutes (a large map, many updates), a stop should take
    /// milliseconds. A stopped trainer is mid-batch and is dropped; its
    /// last checkpoint is where training continues, exactly.
    pub fn set_stop(&mut self, stop: fn() -> bool) {
        self.stop = Some(stop);
    }

    fn check_stop(&self, episodes: u64) -> Result<(), LearnerError> {
        match self.stop {
            Some(stop) if stop() => Err(LearnerError::Stopped { episodes }),
            _ => Ok(()),
        }
    }

    pub fn train_batch(&mut self) -> Result<Vec<EpisodeRow>, LearnerError> {
        let n_envs = self.batch.n_envs();
        let n_agents = self.batch.n_agents();
        let (obs_len, state_len) = (self.batch.obs_len() * n_agents, self.batch.state_len());
        let avail_len = n_agents * N_ACTIONS;
        let seeds: Vec<u64> = (0..n_envs)
            .map(|k| indexed_rng(self.seed, Stream::Env, 1 + self.episodes + k as u64).next_u64())
            .collect();
        self.batch.reset(&seeds, &mut self.buffers)?;
        self.slots = (0..n_envs).map(|_| self.replay.begin_episode()).collect();
        self.store_inputs(0, obs_len, state_len, avail_len);
        let mut returns = vec![0f64; n_envs];
        let mut stats = StatsMean::default();
        let t = &self.config.train;
        let (update_interval, ready) = (t.update_interval, t.learning_starts.max(t.batch_size));
        let mut step = 0usize;
        loop {
            self.check_stop(self.episodes)?;
            let epsilon = self.config.train.epsilon(self.env_steps);
            self.choose_actions(epsilon)?;
            let done = self.batch.step(&self.actions, &mut self.buffers)?;
            for (k, episode_return) in returns.iter_mut().enumerate() {
                let reward = self.buffers.team_rewards[k];
                *episode_return += f64::from(reward);
                self.replay.write_transition(
                    self.slots[k],
                    step,
                    &self.actions[k * n_agents..(k + 1) * n_agents],
                    reward,
                );
            }
            step += 1;
            self.store_inputs(step, obs_len, state_len, avail_len);
            self.env_steps += n_envs as u64;
            self.pending_update_steps += n_envs as u64;
            while self.pending_update_steps >= update_interval {
                self.pending_update_steps -= update_interval;
                if self.replay.len() >= ready {
                    self.check_stop(self.episodes)?;
                    stats.add(self.update()?);
                }
            }
            if done {
                break;
            }
        }
        let epsilon = self.config.train.epsilon(self.env_steps);
        let mut rows: Vec<EpisodeRow> = (0..n_envs)
            .map(|k| EpisodeRow {
                env_steps: self.env_steps,
                episode: self.episodes + k as u64,
                episode_return: returns[k],
                coverage: self.batch.envs()[k].metrics().coverage_rate,
                loss: stats.mean(|s| s.loss),
                grad_norm: stats.mean(|s| s.grad_norm),
                td_error_abs: stats.mean(|s| s.td_error_abs),
                q_taken_mean: stats.mean(|s| s.q_taken_mean),
                epsilon,
                eval: None,
            })
            .collect();
        self.episodes += n_envs as u64;
        let eval_due = self.env_steps >= self.next_eval_at || self.is_done();
        if eval_due && self.config.train.eval_episodes > 0 {
            let eval = self.evaluate(self.episodes - n_envs as u64)?;
            if let Some(last) = rows.last_mut() {
                last.eval = Some(eval);
            }
            while self.next_eval_at <= self.env_steps {
                self.next_eval_at = self.next_eval_at.saturating_add(self.config.train.eval_interval.max(1));
            }
        }
        Ok(rows)
    }

    fn store_inputs(&mut self, t: usize, obs_len: usize, state_len: usize, avail_len: usize) {
        for (k, &slot) in self.slots.iter().enumerate() {
            self.replay.write_step_inputs(
                slot,
                t,
                &self.buffers.obs[k * obs_len..(k + 1) * obs_len],
                &self.buffers.state[k * state_len..(k + 1) * state_len],
                &self.buffers.avail[k * avail_len..(k + 1) * avail_len],
            );
        }
    }

    /// ε-greedy over each agent's available actions, all agents of all
    /// environments in one forward.
    fn choose_actions(&mut self, epsilon: f64) -> Result<(), LearnerError> {
        let rows = self.actions.len();
        if epsilon < 1.0 {
            match self.fast.as_mut() {
                Some(engine) => engine.q_values(&self.buffers.obs, rows, &mut self.q),
                None => self.q = q_values(self.agent.as_ref(), &self.buffers.obs, rows)?,
            }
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

    /// One TD update on a replay batch; returns its statistics.
    pub fn update(&mut self) -> Result<UpdateStats, LearnerError> {
        let t = &self.config.train;
        self.replay.sample(t.batch_size, &mut self.replay_rng, &mut self.sample);
        if let Some(engine) = self.fast.as_mut() {
            let (updates, env_steps) = (self.updates, self.env_steps);
            let stats = engine.update(&self.sample, t.gamma as f32, t.lr, t.grad_norm_clip).map_err(|d| {
                LearnerError::Diverged { update: updates + 1, env_steps, what: d.what, value: d.value }
            })?;
            self.updates += 1;
            if self.updates.is_multiple_of(t.target_update_interval) {
                self.update_target()?;
            }
            return Ok(stats);
        }
        let (stats, grads) = self.reference_gradients()?;
        let grad_norm = self.adam.grad_norm(&grads)?;
        if !grad_norm.is_finite() {
            return Err(self.diverged("gradient norm", grad_norm));
        }
        self.adam.step_with_norm(&grads, grad_norm, t.grad_norm_clip)?;
        self.updates += 1;
        if self.updates.is_multiple_of(t.target_update_interval) {
            self.update_target()?;
        }
        Ok(UpdateStats { grad_norm, ..stats })
    }

    /// The reference path's loss on the current sample (`self.sample`) and
    /// its gradients, through candle's autograd (`grad_norm` left 0).
    fn reference_gradients(&self) -> Result<(UpdateStats, candle_core::backprop::GradStore), LearnerError> {
        let t = &self.config.train;
        let shape = self.replay.shape();
        let (batch, n_agents) = (self.sample.rewards.len(), shape.n_agents);
        let rows = batch * n_agents;
        let s = &self.sample;
        let device = Device::Cpu;
        let obs = Tensor::from_slice(&s.obs, (rows, shape.obs_len), &device)?;
        let next_obs = Tensor::from_slice(&s.next_obs, (rows, shape.obs_len), &device)?;
        let state = Tensor::from_slice(&s.state, (batch, shape.state_len), &device)?;
        let next_state = Tensor::from_slice(&s.next_state, (batch, shape.state_len), &device)?;
        let actions = Tensor::from_slice(&s.actions, (rows, 1), &device)?;
        let rewards = Tensor::from_slice(&s.rewards, (batch, 1), &device)?;

        // Double Q: the online network picks the next action among the
        // available ones, the target network values it.
        let next_online = self.agent.forward(&next_obs)?.flatten_all()?.to_vec1::<f32>()?;
        let next_target = self.target_agent.forward(&next_obs)?.flatten_all()?.to_vec1::<f32>()?;
        let target_q = Tensor::from_vec(
            double_q_values(&next_online, &next_target, &s.next_avail),
            (batch, n_agents),
            &device,
        )?;
        let target_tot = self.target_mixer.mix(&target_q, &next_state)?.detach();
        // Episodes end only at the time limit, which is not a terminal state
        // of the task, so every target bootstraps.
        let targets = rewards.broadcast_add(&(target_tot * t.gamma)?)?.detach();

        let q_taken = self.agent.forward(&obs)?.gather(&actions, 1)?.reshape((batch, n_agents))?;
        let q_tot = self.mixer.mix(&q_taken, &state)?;
        let td = (q_tot - targets)?;
        let loss = td.sqr()?.mean_all()?;
        let stats = UpdateStats {
            loss: f64::from(loss.to_scalar::<f32>()?),
            grad_norm: 0.0,
            td_error_abs: f64::from(td.abs()?.mean_all()?.to_scalar::<f32>()?),
            q_taken_mean: f64::from(q_taken.mean_all()?.to_scalar::<f32>()?),
        };
        if !stats.loss.is_finite() {
            return Err(self.diverged("TD loss", stats.loss));
        }
        Ok((stats, loss.backward()?))
    }

    fn diverged(&self, what: &'static str, value: f64) -> LearnerError {
        LearnerError::Diverged { update: self.updates + 1, env_steps: self.env_steps, what, value }
    }

    /// Copies the online networks into the targets.
    pub fn update_target(&mut self) -> Result<(), LearnerError> {
        if let Some(engine) = self.fast.as_mut() {
            engine.update_target();
            return Ok(());
        }
        for (online, target) in &self.var_pairs {
            target.set(online.as_tensor())?;
        }
        Ok(())
    }

    /// Greedy episodes on their own environment: they never enter the
    /// buffer or the step count.
    fn evaluate(&mut self, batch_start: u64) -> Result<MeanMetrics, LearnerError> {
        let n_episodes = self.config.train.eval_episodes;
        let mut actor = GreedyActor::default();
        let agent = self.agent.as_ref();
        let mut fast = self.fast.as_mut();
        let mut episodes = Vec::with_capacity(n_episodes as usize);
        for j in 0..n_episodes {
            // The same episodes at every evaluation: the points of a
            // learning curve differ by the policy alone, and a run extended
            // past its budget evaluates as a fresh run of the longer budget.
            let seed = indexed_rng(self.seed, Stream::Evaluation, 1 + u64::from(j)).next_u64();
            self.eval_env.reset(seed);
            let mut actions = vec![env_grid::Action::Stay; self.eval_env.n_agents()];
            while !self.eval_env.is_done() {
                if let Some(stop) = self.stop
                    && stop()
                {
                    return Err(LearnerError::Stopped { episodes: batch_start });
                }
                actor.act(
                    &self.eval_env,
                    |obs, rows, q| match fast.as_deref_mut() {
                        Some(engine) => {
                            engine.q_values(obs, rows, q);
                            Ok(())
                        }
                        None => module_forward(|x| agent.forward(x), obs, rows, q),
                    },
                    &mut actions,
                )?;
                self.eval_env.step(&actions)?;
            }
            episodes.push(self.eval_env.metrics());
        }
        self.evaluations += 1;
        Ok(MeanMetrics::of(&episodes))
    }

    /// The current greedy policy, detached from training.
    pub fn policy(&self) -> Result<LearnedPolicy, LearnerError> {
        LearnedPolicy::from_checkpoint(&self.config, self.batch.obs_len(), &self.checkpoint_tensors()?)
    }

    /// Networks, targets and optimiser moments, named for a safetensors file.
    pub fn checkpoint_tensors(&self) -> Result<CheckpointTensors, LearnerError> {
        self.sync_networks()?;
        let mut out = CheckpointTensors::default();
        out.insert_network(Network::Online, &self.online_vars)?;
        out.insert_network(Network::Target, &self.target_vars)?;
        match &self.fast {
            Some(engine) => out.extend(engine.moment_tensors(ADAM)?.into_iter().collect()),
            None => out.extend(self.adam.state_tensors(ADAM)),
        }
        Ok(out)
    }

    /// Counters and generator positions.
    pub fn state(&self) -> TrainerState {
        TrainerState {
            algo: self.config.algo,
            seed: self.seed,
            env_steps: self.env_steps,
            episodes: self.episodes,
            updates: self.updates,
            evaluations: self.evaluations,
            pending_update_steps: self.pending_update_steps,
            next_eval_at: self.next_eval_at,
            adam_steps: self.fast.as_ref().map_or(self.adam.steps_taken(), FastEngine::steps_taken),
            exploration_rng: RngState::of(&self.exploration_rng),
            replay_rng: RngState::of(&self.replay_rng),
        }
    }

    /// Continues from a checkpoint of a trainer with the same config, world and seed.
    pub fn restore(
        &mut self,
        state: &TrainerState,
        tensors: &CheckpointTensors,
        replay: &mut impl std::io::Read,
    ) -> Result<(), LearnerError> {
        if state.algo != self.config.algo || state.seed != self.seed {
            return Err(LearnerError::Checkpoint(format!(
                "checkpoint is of {} seed {}, this run is {} seed {}",
                state.algo,
                state.seed,
                self.config.algo.name(),
                self.seed
            )));
        }
        load_vars(&self.online_vars, tensors, Network::Online)?;
        load_vars(&self.target_vars, tensors, Network::Target)?;
        match self.fast.as_mut() {
            Some(engine) => {
                engine.import(&self.online_vars, &self.target_vars)?;
                engine.restore_moments(tensors.as_map(), ADAM, state.adam_steps)?;
            }
            None => self.adam.restore(tensors.as_map(), ADAM, state.adam_steps)?,
        }
        self.replay.read_from(replay)?;
        self.env_steps = state.env_steps;
        self.episodes = state.episodes;
        self.updates = state.updates;
        self.evaluations = state.evaluations;
        self.pending_update_steps = state.pending_update_steps;
        self.next_eval_at = state.next_eval_at;
        self.exploration_rng = state.exploration_rng.restore()?;
        self.replay_rng = state.replay_rng.restore()?;
        Ok(())
    }
}

/// What the networks' shapes depend on.
#[derive(Debug, Clone, Copy)]
struct NetworkShapes {
    obs_len: usize,
    state_len: usize,
    n_agents: usize,
}

/// An agent network and a mixer, with the var map holding both.
struct Networks {
    agent: Box<dyn AgentNetwork>,
    mixer: Box<dyn Mixer>,
    vars: VarMap,
}

/// An agent network and a mixer of `config`'s kinds, drawn from `rng` into a
/// fresh var map (agent first, then mixer).
fn build_networks(
    config: &LearnerConfig,
    shapes: NetworkShapes,
    rng: &mut ChaCha8Rng,
) -> Result<Networks, LearnerError> {
    let device = Device::Cpu;
    let vars = VarMap::new();
    let agent = build_agent(config.agent_kind(), &config.agent, shapes.obs_len, &vars, AGENT, &device, rng)?;
    let mixer = qmix_mixer::build(
        config.mixer_kind(),
        &config.mixer,
        shapes.n_agents,
        shapes.state_len,
        &vars,
        MIXER,
        &device,
        rng,
    )?;
    Ok(Networks { agent, mixer, vars })
}

/// (online, target) variable pairs, in name order, for the target copies.
fn paired_vars(online: &VarMap, target: &VarMap) -> Result<Vec<(Var, Var)>, LearnerError> {
    let (online, target) = (sorted_vars(online)?, sorted_vars(target)?);
    if online.len() != target.len() || online.iter().zip(&target).any(|((a, _), (b, _))| a != b) {
        return Err(LearnerError::Config("online and target networks hold different variables".into()));
    }
    Ok(online.into_iter().zip(target).map(|((_, a), (_, b))| (a, b)).collect())
}

/// What the networks say they train (a KAN's knot grids are buffers), named
/// as the var map names them, for the optimiser's checkpoint.
fn named_trainable(
    agent: &dyn AgentNetwork,
    mixer: &dyn Mixer,
    vars: &VarMap,
) -> Result<Vec<(String, Var)>, LearnerError> {
    let trainable: std::collections::HashSet<_> =
        agent.trainable_vars()?.iter().chain(&mixer.trainable_vars()?).map(|v| v.id()).collect();
    let named: Vec<(String, Var)> =
        sorted_vars(vars)?.into_iter().filter(|(_, var)| trainable.contains(&var.id())).collect();
    if named.len() != trainable.len() {
        return Err(LearnerError::Config(format!(
            "{} trainable variables are not in the var map the networks were built into",
            trainable.len() - named.len()
        )));
    }
    Ok(named)
}

/// Double Q-learning's bootstrap values: per row (`rows × 9` inputs), the
/// target network's value of the action the online network ranks best
/// among the available ones.
pub fn double_q_values(next_online: &[f32], next_target: &[f32], next_avail: &[u8]) -> Vec<f32> {
    let rows = next_online.len() / N_ACTIONS;
    let mut best = vec![0u32; rows];
    masked_argmax(next_online, next_avail, &mut best);
    best.iter().enumerate().map(|(row, &a)| next_target[row * N_ACTIONS + a as usize]).collect()
}

#[derive(Default)]
struct StatsMean {
    sum: UpdateStats,
    n: u64,
}

impl StatsMean {
    fn add(&mut self, s: UpdateStats) {
        self.sum.loss += s.loss;
        self.sum.grad_norm += s.grad_norm;
        self.sum.td_error_abs += s.td_error_abs;
        self.sum.q_taken_mean += s.q_taken_mean;
        self.n += 1;
    }

    fn mean(&self, field: impl Fn(&UpdateStats) -> f64) -> Option<f64> {
        (self.n > 0).then(|| field(&self.sum) / self.n as f64)
    }
}

#[cfg(test)]
impl Trainer {
    /// One replay batch drawn with `seed`, differentiated on both paths:
    /// (reference, fast) statistics, named gradients of every trained
    /// variable, and the online agent's action values of the batch's
    /// observations. The trainer must be on the reference path.
    pub(crate) fn both_paths(&mut self, seed: u64) -> Result<PathComparison, LearnerError> {
        assert!(self.fast.is_none(), "compare from a reference-path trainer");
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        self.replay.sample(self.config.train.batch_size, &mut rng, &mut self.sample);
        let (reference_stats, grads) = self.reference_gradients()?;
        let trainable = named_trainable(self.agent.as_ref(), self.mixer.as_ref(), &self.online_vars)?;
        let mut reference_grads = Vec::new();
        for (name, var) in &trainable {
            let grad = grads.get(var.as_tensor()).map(|g| g.flatten_all()?.to_vec1::<f32>()).transpose()?;
            reference_grads.push((name.clone(), grad.unwrap_or_else(|| vec![0.0; var.elem_count()])));
        }
        let rows = self.sample.actions.len();
        let reference_q = q_values(self.agent.as_ref(), &self.sample.obs, rows)?;
        let (obs_len, state_len, n_agents) =
            (self.batch.obs_len(), self.batch.state_len(), self.batch.n_agents());
        let mut engine = FastEngine::new(
            &self.config,
            obs_len,
            state_len,
            n_agents,
            &self.online_vars,
            &self.target_vars,
        )?;
        let fast_stats = engine
            .gradients(&self.sample, self.config.train.gamma as f32)
            .map_err(|d| self.diverged(d.what, d.value))?;
        let mut fast_grads = Vec::new();
        for (name, tensor) in engine.gradient_tensors()? {
            fast_grads.push((name, tensor.flatten_all()?.to_vec1::<f32>()?));
        }
        let mut fast_q = Vec::new();
        engine.q_values(&self.sample.obs, rows, &mut fast_q);
        let reference_norm = self.adam.grad_norm(&grads)?;
        Ok(PathComparison {
            reference: (
                UpdateStats { grad_norm: reference_norm, ..reference_stats },
                reference_grads,
                reference_q,
            ),
            fast: (fast_stats, fast_grads, fast_q),
        })
    }
}

/// What [`Trainer::both_paths`] measured on each path.
#[cfg(test)]
pub(crate) struct PathComparison {
    pub reference: (UpdateStats, Vec<(String, Vec<f32>)>, Vec<f32>),
    pub fast: (UpdateStats, Vec<(String, Vec<f32>)>, Vec<f32>),
}

/// Whether `train.fast` takes the fast path on this machine: everywhere its
/// products are fused in hardware (AVX-512, AVX2, aarch64, or a build for
/// a CPU with FMA), or where `MVPM_ISA` asks for a path by name. An x86-64
/// CPU without FMA would run the fast path's multiply-adds in software,
/// slower than candle's reference, so it gets the reference.
fn fast_path_pays() -> bool {
    fast_kernels::isa().fuses_in_hardware() || fast_kernels::Isa::is_forced()
}
