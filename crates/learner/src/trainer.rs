//! The training loop: ε-greedy rollouts over an environment batch, replay
//! (uniform or prioritised), double-Q TD updates through the mixer, target
//! updates, greedy evaluations (with `train.keep_best`, the best one's
//! networks kept to act with), and checkpoints that resume bit for bit.

use std::sync::Arc;

use env_grid::seeding::{Stream, indexed_rng};
use env_grid::{Env, MeanMetrics, World};
use mvpm_policy::LearnerAlgorithm;
use rand::{RngCore, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use crate::LearnerError;
use crate::acting::GreedyActor;
use crate::checkpoint::{CheckpointTensors, Network};
use crate::collector::Collector;
use crate::config::LearnerConfig;
use crate::learners::{self, Learner, NetworkShapes, NetworkSizes};
use crate::policy::LearnedPolicy;
use crate::profile::{Laps, Phase, Profile};
use crate::replay::{ReplayBuffer, ReplayShape, Sample};
use crate::stats::{StatsMean, UpdateStats};

/// One finished training episode (a row of `metrics.csv`).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct EpisodeRow {
    /// Environment steps of training after this episode's batch.
    pub env_steps: u64,
    /// The episode's index in the run.
    pub episode: u64,
    /// Σ_t team reward of the episode.
    pub episode_return: f64,
    /// The episode's coverage rate.
    pub coverage: f64,
    /// Means over the updates made while this episode's batch ran (`None`: no update yet).
    pub loss: Option<f64>,
    /// See `loss`.
    pub grad_norm: Option<f64>,
    /// See `loss`.
    pub td_error_abs: Option<f64>,
    /// See `loss`.
    pub q_taken_mean: Option<f64>,
    /// ε at the end of the episode.
    pub epsilon: f64,
    /// Means over the greedy evaluation episodes run after this episode,
    /// if an evaluation was due.
    pub eval: Option<MeanMetrics>,
}

/// A ChaCha generator's position, enough to continue its stream exactly.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct RngState {
    /// The generator's 32-byte seed.
    pub seed: Vec<u8>,
    /// Its stream.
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

/// How far training has come: the trainer's counters, and the same struct
/// in its checkpoint state, so a checkpoint holds them by construction.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct Counters {
    /// Environment steps of training so far.
    pub env_steps: u64,
    /// Training episodes so far.
    pub episodes: u64,
    /// Updates so far.
    pub updates: u64,
    /// Greedy evaluations so far.
    pub evaluations: u64,
    /// Environment steps not yet turned into updates.
    pub pending_update_steps: u64,
    /// The step count at which the next evaluation is due.
    pub next_eval_at: u64,
}

/// Everything a checkpoint holds besides tensors and the replay buffer.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TrainerState {
    /// The learner trained.
    pub algo: LearnerAlgorithm,
    /// The run's seed.
    pub seed: u64,
    /// The counters, written among the state's own keys (`state.json` reads
    /// as it did before they were one struct).
    #[serde(flatten)]
    pub counters: Counters,
    /// Optimiser steps taken.
    pub adam_steps: u64,
    /// The exploration stream's position.
    pub exploration_rng: RngState,
    /// The replay-sampling stream's position.
    pub replay_rng: RngState,
    /// With `train.keep_best`: the best greedy evaluation so far, whose
    /// networks the checkpoint's tensors hold as [`Network::Best`].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub best_eval: Option<BestEval>,
}

/// The in-training greedy evaluation a `train.keep_best` run acts with.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct BestEval {
    /// Environment steps of training when it ran.
    pub env_steps: u64,
    /// Its mean total reward.
    pub eval_return: f64,
}

/// Trains one learner on one world: collection (the [`Collector`]), the
/// updates it interleaves (replay draws, TD updates, targets) and the
/// greedy evaluations, with the counters that say how far it has come.
pub struct Trainer {
    config: LearnerConfig,
    seed: u64,
    collector: Collector,
    eval_env: Env,
    /// The update path (candle's reference or the fast one): the networks,
    /// their targets and the optimiser.
    learner: Box<dyn Learner>,
    sizes: NetworkSizes,
    /// One replay share per team size training plays (one, as a rule).
    replays: Vec<ReplayBuffer>,
    sample: Sample,
    replay_rng: ChaCha8Rng,
    counters: Counters,
    /// The last update's absolute TD errors, one per sampled transition.
    td_errors: Vec<f32>,
    /// With `train.keep_best`: the best evaluation so far and its online
    /// networks, named as [`Network::Best`].
    best: Option<(BestEval, CheckpointTensors)>,
    /// Polled between environment steps and updates (see [`Trainer::set_stop`]).
    stop: Option<fn() -> bool>,
    /// Where the time goes, when asked (see [`Trainer::set_profiling`]).
    profile: Option<Box<Profile>>,
}

impl std::fmt::Debug for Trainer {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Trainer")
            .field("algo", &self.config.algo)
            .field("seed", &self.seed)
            .field("counters", &self.counters)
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
        Trainer::on_maps(config, vec![Arc::clone(&world)], world, n_agents, seed)
    }

    /// A fresh learner whose every training episode plays a map of `pool`,
    /// drawn from the map-draw stream of `seed` by the episode's index (one
    /// map: no draw, as [`Trainer::new`]). The maps must give one
    /// observation and state length (the universal layout) and one horizon;
    /// evaluations during training play `eval_world`.
    pub fn on_maps(
        config: LearnerConfig,
        pool: Vec<Arc<World>>,
        eval_world: Arc<World>,
        n_agents: usize,
        seed: u64,
    ) -> Result<Trainer, LearnerError> {
        config.validate()?;
        let t = &config.train;
        // The sizes training plays: the run's own unless a set is given.
        let teams = if t.team_sizes.is_empty() { vec![n_agents] } else { t.team_sizes.clone() };
        let collector = Collector::new(&pool, &teams, t.n_envs, seed)?;
        // Refused before any training: every map the collector may draw,
        // and the evaluations' map, must fit its batch.
        for world in pool.iter().chain([&eval_world]) {
            collector.batch().check_world(world)?;
        }
        let world = eval_world;
        let eval_env = Env::new(Arc::clone(&world), n_agents)?;
        let (obs_len, state_len) = (collector.batch().obs_len(), collector.batch().state_len());
        let largest = teams.iter().copied().max().unwrap_or(n_agents);
        if teams.len() > 1 || teams[0] != n_agents {
            check_team_sizes(&pool, &teams, &eval_env, obs_len, state_len)?;
        }
        let horizon = world.config().horizon as usize;
        // A KAN's first layer groups a transition's rows by the largest team
        // (a smaller one regroups per batch); QMIX's slots need the one size.
        let shapes = NetworkShapes::of(eval_env.obs_layout(), obs_len, state_len, largest);
        let mut init_rng = indexed_rng(seed, Stream::WeightInit, 0);
        let (learner, sizes) = learners::build(&config, shapes, &mut init_rng)?;
        // Each share holds its part of the capacity (at least a batch of episodes).
        let capacity = t.buffer_transitions / teams.len();
        let replays = teams
            .iter()
            .map(|&n| {
                let shape =
                    ReplayShape { n_agents: n, obs_len, state_len, horizon, reward_width: t.reward_width(n) };
                match t.is_prioritised() {
                    true => ReplayBuffer::prioritised(shape, capacity, t.n_envs, t.priority_alpha),
                    false => ReplayBuffer::new(shape, capacity, t.n_envs),
                }
            })
            .collect();
        let counters = Counters {
            env_steps: 0,
            episodes: 0,
            updates: 0,
            evaluations: 0,
            pending_update_steps: 0,
            next_eval_at: if t.eval_interval == 0 { u64::MAX } else { t.eval_interval },
        };
        Ok(Trainer {
            seed,
            collector,
            eval_env,
            learner,
            sizes,
            replays,
            sample: Sample::default(),
            replay_rng: indexed_rng(seed, Stream::Replay, 0),
            counters,
            td_errors: Vec::new(),
            best: None,
            stop: None,
            profile: None,
            config,
        })
    }

    /// The learner's configuration.
    pub fn config(&self) -> &LearnerConfig {
        &self.config
    }

    /// How far training has come.
    pub fn counters(&self) -> Counters {
        self.counters
    }

    /// Environment steps of training so far.
    pub fn env_steps(&self) -> u64 {
        self.counters.env_steps
    }

    /// Training episodes so far.
    pub fn episodes(&self) -> u64 {
        self.counters.episodes
    }

    /// Updates so far.
    pub fn updates(&self) -> u64 {
        self.counters.updates
    }

    /// Whether the training budget `train.env_steps` is spent.
    pub fn is_done(&self) -> bool {
        self.counters.env_steps >= self.config.train.env_steps
    }

    /// Widths and parameter counts of the networks.
    pub fn network_sizes(&self) -> &NetworkSizes {
        &self.sizes
    }

    /// Whether updates and acting run on the fast path.
    pub fn is_fast(&self) -> bool {
        learners::takes_fast_path(&self.config)
    }

    /// The online agent's action values (`rows × 9`) of `rows` observations
    /// (`n_agents` per transition).
    pub fn q_values(&mut self, obs: &[f32], rows: usize, n_agents: usize) -> Result<Vec<f32>, LearnerError> {
        let mut q = Vec::new();
        self.learner.q_values(obs, rows, n_agents, &mut q)?;
        Ok(q)
    }

    /// The replay buffer: one share per team size training plays, in the
    /// order of `train.team_sizes` (one, as a rule).
    pub fn replays(&self) -> &[ReplayBuffer] {
        &self.replays
    }

    /// Writes the replay shares one after another, as
    /// [`restore`](Self::restore) reads them.
    pub fn write_replay(&self, w: &mut impl std::io::Write) -> Result<(), LearnerError> {
        for share in &self.replays {
            share.write_to(w)?;
        }
        Ok(())
    }

    /// Transitions in the replay shares together.
    fn replay_len(&self) -> usize {
        self.replays.iter().map(ReplayBuffer::len).sum()
    }

    /// How the agents' observations are laid out (the evaluation map's).
    pub fn obs_layout(&self) -> &env_grid::ObsLayout {
        self.eval_env.obs_layout()
    }

    /// Makes [`train_batch`](Self::train_batch) poll `stop` before every
    /// environment step, update and evaluation step, and return
    /// [`LearnerError::Stopped`] as soon as it says so: a batch can take
    /// minutes (a large map, many updates), a stop should take
    /// milliseconds. A stopped trainer is mid-batch and is dropped; its
    /// last checkpoint is where training continues, exactly.
    pub fn set_stop(&mut self, stop: fn() -> bool) {
        self.stop = Some(stop);
    }

    /// Starts (or, with `false`, stops and drops) timing every phase of
    /// training into a [`Profile`]; a trainer that is not profiled reads no
    /// clock.
    pub fn set_profiling(&mut self, on: bool) {
        self.profile = on.then(Box::default);
    }

    /// The phases timed since profiling started.
    pub fn profile(&self) -> Option<&Profile> {
        self.profile.as_deref()
    }

    fn check_stop(&self, episodes: u64) -> Result<(), LearnerError> {
        match self.stop {
            Some(stop) if stop() => Err(LearnerError::Stopped { episodes }),
            _ => Ok(()),
        }
    }

    /// Runs one episode in every environment of the batch, learning as it
    /// goes, and returns one row per episode; the last row carries a greedy
    /// evaluation when one was due (every `train.eval_interval` steps and at
    /// the end of training).
    pub fn train_batch(&mut self) -> Result<Vec<EpisodeRow>, LearnerError> {
        let n_envs = self.collector.batch().n_envs() as u64;
        let team = self.collector.draw_team(self.seed, self.counters.episodes)?;
        self.collector.begin(self.seed, self.counters.episodes, &mut self.replays[team])?;
        let mut stats = StatsMean::default();
        let t = &self.config.train;
        let (update_interval, ready) = (t.update_interval, t.learning_starts.max(t.batch_size));
        loop {
            self.check_stop(self.counters.episodes)?;
            let epsilon = self.config.train.epsilon(self.counters.env_steps);
            let done = self.collector.step(
                epsilon,
                self.learner.as_mut(),
                &self.config.train,
                &mut self.replays[team],
                self.profile.as_deref_mut(),
            )?;
            self.counters.env_steps += n_envs;
            self.counters.pending_update_steps += n_envs;
            while self.counters.pending_update_steps >= update_interval {
                self.counters.pending_update_steps -= update_interval;
                if self.replay_len() >= ready {
                    self.check_stop(self.counters.episodes)?;
                    stats.add(self.update()?);
                }
            }
            if done {
                break;
            }
        }
        let Counters { env_steps, episodes, .. } = self.counters;
        let epsilon = self.config.train.epsilon(env_steps);
        let envs = self.collector.batch().envs();
        let mut rows: Vec<EpisodeRow> = (0..n_envs as usize)
            .map(|k| EpisodeRow {
                env_steps,
                episode: episodes + k as u64,
                episode_return: self.collector.returns()[k],
                coverage: envs[k].metrics().coverage_rate,
                loss: stats.mean(|s| s.loss),
                grad_norm: stats.mean(|s| s.grad_norm),
                td_error_abs: stats.mean(|s| s.td_error_abs),
                q_taken_mean: stats.mean(|s| s.q_taken_mean),
                epsilon,
                eval: None,
            })
            .collect();
        self.counters.episodes += n_envs;
        let eval_due = env_steps >= self.counters.next_eval_at || self.is_done();
        if eval_due && self.config.train.eval_episodes > 0 {
            let started = self.profile.is_some().then(std::time::Instant::now);
            let eval = self.evaluate(episodes)?;
            if let (Some(profile), Some(started)) = (self.profile.as_deref_mut(), started) {
                profile.add(Phase::Evaluation, started.elapsed().as_secs_f64(), 0);
            }
            if self.config.train.keep_best
                && self.best.as_ref().is_none_or(|(b, _)| eval.total_reward > b.eval_return)
            {
                let best = BestEval { env_steps, eval_return: eval.total_reward };
                self.best = Some((best, self.learner.export()?.network_as(Network::Online, Network::Best)));
            }
            if let Some(last) = rows.last_mut() {
                last.eval = Some(eval);
            }
            while self.counters.next_eval_at <= env_steps {
                self.counters.next_eval_at =
                    self.counters.next_eval_at.saturating_add(self.config.train.eval_interval.max(1));
            }
        }
        Ok(rows)
    }

    /// One TD update on a replay batch; returns its statistics.
    pub fn update(&mut self) -> Result<UpdateStats, LearnerError> {
        let t = &self.config.train;
        let mut profile = self.profile.as_deref_mut();
        // The share sampled, whose priorities the TD errors update.
        let share = draw_share(&self.replays, &mut self.replay_rng);
        {
            let mut laps = Laps::new(profile.as_deref_mut());
            let beta = t.priority_beta_at(self.counters.env_steps);
            self.replays[share].sample(
                t.batch_size,
                t.returns(),
                beta,
                &mut self.replay_rng,
                &mut self.sample,
            );
            laps.lap(Phase::ReplaySample);
        }
        let lr = t.lr_at(self.counters.env_steps);
        let (update, env_steps) = (self.counters.updates + 1, self.counters.env_steps);
        let stats = self
            .learner
            .update(&self.sample, t, lr, &mut self.td_errors, profile.as_deref_mut())
            .map_err(|err| match err {
                LearnerError::Diverged { what, value, .. } => {
                    LearnerError::Diverged { update, env_steps, what, value }
                }
                other => other,
            })?;
        let mut laps = Laps::new(profile);
        self.replays[share].update_priorities(&self.sample.indices, &self.td_errors);
        laps.lap(Phase::ReplaySample);
        self.counters.updates += 1;
        if t.target_tau < 1.0 {
            self.learner.soft_update_target(t.target_tau)?;
        } else if self.counters.updates.is_multiple_of(t.target_update_interval) {
            self.learner.update_target()?;
        }
        laps.lap(Phase::TargetUpdate);
        Ok(stats)
    }

    /// Copies the online networks into the targets.
    pub fn update_target(&mut self) -> Result<(), LearnerError> {
        self.learner.update_target()
    }

    /// Greedy episodes on their own environment: they never enter the
    /// buffer or the step count.
    fn evaluate(&mut self, batch_start: u64) -> Result<MeanMetrics, LearnerError> {
        let n_episodes = self.config.train.eval_episodes;
        let mut actor = GreedyActor::default();
        let learner = &mut self.learner;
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
                let n_agents = self.eval_env.n_agents();
                actor.act(
                    &self.eval_env,
                    |obs, rows, q| learner.q_values(obs, rows, n_agents, q),
                    &mut actions,
                )?;
                self.eval_env.step(&actions)?;
            }
            episodes.push(self.eval_env.metrics());
        }
        self.counters.evaluations += 1;
        Ok(MeanMetrics::of(&episodes))
    }

    /// The current greedy policy, detached from training.
    pub fn policy(&self) -> Result<LearnedPolicy, LearnerError> {
        LearnedPolicy::from_checkpoint(
            &self.config,
            self.collector.batch().obs_len(),
            &self.checkpoint_tensors()?,
        )
    }

    /// Networks, targets and optimiser moments (and with `train.keep_best`
    /// the best evaluation's networks), named for a safetensors file.
    pub fn checkpoint_tensors(&self) -> Result<CheckpointTensors, LearnerError> {
        let mut tensors = self.learner.export()?;
        if let Some((_, best)) = &self.best {
            tensors.extend(best.as_map().clone());
        }
        Ok(tensors)
    }

    /// With `train.keep_best`: the best greedy evaluation so far, whose
    /// networks [`policy`](Self::policy) acts with.
    pub fn best_eval(&self) -> Option<BestEval> {
        self.best.as_ref().map(|(b, _)| *b)
    }

    /// Counters and generator positions.
    pub fn state(&self) -> TrainerState {
        TrainerState {
            algo: self.config.algo,
            seed: self.seed,
            counters: self.counters,
            adam_steps: self.learner.adam_steps(),
            exploration_rng: RngState::of(self.collector.exploration_rng()),
            replay_rng: RngState::of(&self.replay_rng),
            best_eval: self.best_eval(),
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
        self.learner.import(tensors, state.adam_steps)?;
        self.best = match state.best_eval {
            Some(best) if tensors.has(Network::Best) => {
                Some((best, tensors.network_as(Network::Best, Network::Best)))
            }
            Some(_) => {
                return Err(LearnerError::Checkpoint("the best evaluation's networks are missing".into()));
            }
            None => None,
        };
        for share in &mut self.replays {
            share.read_part(replay)?;
        }
        crate::replay::expect_end(replay)?;
        self.counters = state.counters;
        self.collector.set_exploration_rng(state.exploration_rng.restore()?);
        self.replay_rng = state.replay_rng.restore()?;
        Ok(())
    }
}

/// The replay share an update samples: with one, it (no draw, so a run of
/// one team size draws what it always did); with several, one chosen in
/// proportion to the transitions each holds.
fn draw_share(replays: &[ReplayBuffer], rng: &mut ChaCha8Rng) -> usize {
    if replays.len() < 2 {
        return 0;
    }
    let total: usize = replays.iter().map(ReplayBuffer::len).sum();
    let mut pick = rand::Rng::random_range(rng, 0..total.max(1));
    for (k, share) in replays.iter().enumerate() {
        if pick < share.len() {
            return k;
        }
        pick -= share.len();
    }
    replays.len() - 1
}

/// Refuses a set of team sizes the maps or the observations cannot take:
/// every map must seat the largest team, and every size must give the
/// evaluations' observation and state lengths (the universal layout's).
fn check_team_sizes(
    pool: &[Arc<World>],
    teams: &[usize],
    eval_env: &Env,
    obs_len: usize,
    state_len: usize,
) -> Result<(), LearnerError> {
    let largest = teams.iter().copied().max().unwrap_or(1);
    for world in pool {
        // Env::new checks the free cells; one environment is cheap.
        Env::new(Arc::clone(world), largest)?;
        for &n in teams {
            if world.obs_len(n) != obs_len || world.state_len(n) != state_len {
                return Err(LearnerError::Config(format!(
                    "train.team_sizes: {n} agents observe {} floats and {} of state, {} agents {obs_len} and {state_len}: sizes that change the observation need observation.layout = \"universal\"",
                    world.obs_len(n),
                    world.state_len(n),
                    teams[0]
                )));
            }
        }
    }
    if eval_env.obs_len() != obs_len || eval_env.state_len() != state_len {
        return Err(LearnerError::Config(format!(
            "the evaluations' {} agents observe {} floats, training's {obs_len}: a team size of its own needs observation.layout = \"universal\"",
            eval_env.n_agents(),
            eval_env.obs_len()
        )));
    }
    Ok(())
}

#[cfg(test)]
impl Trainer {
    /// The replay buffer, to set priorities by hand.
    pub(crate) fn replay_mut(&mut self) -> &mut ReplayBuffer {
        &mut self.replays[0]
    }

    /// One replay batch drawn with `seed`, differentiated on both paths
    /// (see [`learners::both_paths`]), from the trainer's current networks.
    pub(crate) fn both_paths(&mut self, seed: u64) -> Result<learners::PathComparison, LearnerError> {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let t = &self.config.train;
        let beta = t.priority_beta_at(self.counters.env_steps);
        self.replays[0].sample(t.batch_size, t.returns(), beta, &mut rng, &mut self.sample);
        let batch = self.collector.batch();
        let (obs_len, state_len, n_agents) = (batch.obs_len(), batch.state_len(), batch.n_agents());
        let shapes = NetworkShapes::of(self.eval_env.obs_layout(), obs_len, state_len, n_agents);
        // A reference learner holding the trainer's networks, whichever path it is on.
        let mut reference = learners::ReferenceLearner::new(&self.config, shapes, &mut rng)?;
        reference.import(&self.learner.export()?, self.learner.adam_steps())?;
        learners::both_paths(&reference, &self.config, shapes, &self.sample)
    }
}
