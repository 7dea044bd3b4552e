//! One environment stepping through an episode on a [`World`].

use std::sync::Arc;

use entropy_reward::{CellKind, Footprints, InfoMap, RewardModel};
use ndarray::{Array2, ArrayView2, Axis, Slice};
use rand::Rng;
use rand_chacha::ChaCha8Rng;

use crate::intruder::{Intruder, SupportCells};
use crate::metrics::Totals;
use crate::observation::PooledMeans;
use crate::seeding::{Stream, indexed_rng, stream_rng};
use crate::world::World;
use crate::{
    Action, ActionMask, EnvError, EpisodeMetrics, IntruderModel, IntruderSpawn, N_ACTIONS, ObsConfig,
    ObsLayout, SpawnInView,
};

/// What one step returned.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepOutcome {
    /// R_t, the gain of the union of the footprints (the agents' rewards add up to it).
    pub team_reward: f64,
    /// The episode reached its horizon (a time limit, not a terminal state).
    pub done: bool,
}

/// An intruder that appeared in the last step.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SpawnEvent {
    /// The intruder's id.
    pub id: u32,
    /// Its row.
    pub row: usize,
    /// Its column.
    pub col: usize,
}

/// The intruder events of the last step.
#[derive(Debug, Clone, Default)]
pub struct StepEvents {
    /// Intruders spawned this step.
    pub spawned: Vec<SpawnEvent>,
    /// Ids of the intruders caught this step.
    pub caught: Vec<u32>,
    /// Intruders that left uncaught after their lifetime.
    pub left: Vec<u32>,
    /// Intruders drawn inside the team's view at their spawn and counted as
    /// missed (`spawn_in_view = "miss"`, SPEC §13).
    pub missed: Vec<u32>,
}

impl StepEvents {
    fn clear(&mut self) {
        self.spawned.clear();
        self.caught.clear();
        self.left.clear();
        self.missed.clear();
    }
}

/// One MVPM environment: N agents on a shared [`World`], stepped through
/// episodes of T steps in the order of SPEC §4.
///
/// After construction the environment is reset with seed 0; stepping never
/// allocates once the intruder lists have grown to their working size.
pub struct Env {
    world: Arc<World>,
    n_agents: usize,
    obs_layout: ObsLayout,
    info: InfoMap,
    reward: Box<dyn RewardModel + Send + Sync>,
    /// Map cell of each agent.
    agents: Vec<u32>,
    /// (row, col) of each agent, kept beside `agents` for the observations.
    agent_positions: Vec<(usize, usize)>,
    last_actions: Vec<Option<Action>>,
    agent_rewards: Vec<f64>,
    footprints: Footprints,
    intruders: Vec<Intruder>,
    n_spawn_draws: u64,
    spawn_rng: ChaCha8Rng,
    seed: u64,
    events: StepEvents,
    /// Block means for each of the world's pooling layouts, in the same order.
    pools: Vec<PooledMeans>,
    /// The agents' cells after the moves of the step being taken, before
    /// they are committed.
    next_cells: Vec<u32>,
    totals: Totals,
}

impl std::fmt::Debug for Env {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Env")
            .field("n_agents", &self.n_agents)
            .field("t", &self.info.t())
            .field("seed", &self.seed)
            .field("agents", &self.agents)
            .finish_non_exhaustive()
    }
}

impl Env {
    /// An environment with `n_agents` agents, reset with seed 0.
    pub fn new(world: Arc<World>, n_agents: usize) -> Result<Env, EnvError> {
        if n_agents == 0 {
            return Err(EnvError::NoAgents);
        }
        let n_free = world.grid.n_free();
        if n_agents > n_free {
            return Err(EnvError::TooManyAgents { n_agents, n_free });
        }
        let config = &world.config;
        let grid = &world.grid;
        let params = config.info_params()?;
        let (h, w) = (grid.height(), grid.width());
        if ObsLayout::new(&config.observation, h, w, n_agents).is_empty() {
            // Only the teammates' positions are on, and a team of one has none.
            return Err(EnvError::Config(format!(
                "the observation is empty with {n_agents} agent: observation.other_positions holds 2(N - 1) = 0 numbers, and the other parts ({}) are off",
                ObsConfig::PART_KEYS
            )));
        }
        let mut info = InfoMap::new(world.info_kinds.clone(), params);
        for (k, layout) in world.pooling.iter().enumerate() {
            let partition = info.add_blocks(layout.blocks.clone());
            debug_assert_eq!(partition, k);
        }
        let mut env = Env {
            obs_layout: ObsLayout::new(&config.observation, h, w, n_agents),
            pools: world.pooling.iter().map(|p| PooledMeans::new(p.n_blocks())).collect(),
            next_cells: vec![0; n_agents],
            info,
            reward: config.reward.model(config.entropy, params),
            agents: vec![0; n_agents],
            agent_positions: vec![(0, 0); n_agents],
            last_actions: vec![None; n_agents],
            agent_rewards: vec![0.0; n_agents],
            footprints: Footprints::with_capacity(n_agents, world.footprints.max_len()),
            intruders: Vec::new(),
            n_spawn_draws: 0,
            spawn_rng: stream_rng(0, Stream::IntruderSpawn),
            seed: 0,
            events: StepEvents::default(),
            totals: Totals::default(),
            n_agents,
            world,
        };
        env.reset(0);
        Ok(env)
    }

    /// Starts a new episode (SPEC §4 `reset`): t = 0, agents placed from the
    /// seed's env stream, λ = λ_max everywhere, the initial footprints seen
    /// without reward, no intruders.
    pub fn reset(&mut self, seed: u64) {
        let grid = &self.world.grid;
        let mut rng = stream_rng(seed, Stream::Env);
        let candidates =
            if grid.start_cells().len() >= self.n_agents { grid.start_cells() } else { grid.free_cells() };
        let picked = rand::seq::index::sample(&mut rng, candidates.len(), self.n_agents);
        for ((agent, position), k) in self.agents.iter_mut().zip(&mut self.agent_positions).zip(picked) {
            *agent = candidates[k];
            *position = grid.position(*agent);
        }
        self.seed = seed;
        self.last_actions.fill(None);
        self.agent_rewards.fill(0.0);
        self.intruders.clear();
        self.n_spawn_draws = 0;
        self.spawn_rng = stream_rng(seed, Stream::IntruderSpawn);
        self.events.clear();
        self.totals = Totals::default();
        self.info.reset();
        self.collect_footprints();
        // The footprint table only holds valid indices, so this cannot fail.
        let _ = self.info.observe_initial(&self.footprints);
        if self.world.config.intruder_spawn == IntruderSpawn::Once {
            for _ in 0..self.world.config.intruder_count {
                self.spawn(0);
            }
        }
        self.refresh_pools();
    }

    /// One step with one action per agent (SPEC §4). An unavailable action,
    /// a wrong number of actions or a step past the horizon is an error and
    /// leaves the environment unchanged.
    pub fn step(&mut self, actions: &[Action]) -> Result<StepOutcome, EnvError> {
        let horizon = self.world.config.horizon;
        if self.info.t() >= horizon {
            return Err(EnvError::EpisodeOver { horizon });
        }
        if actions.len() != self.n_agents {
            return Err(EnvError::ActionCount { expected: self.n_agents, found: actions.len() });
        }
        let grid = &self.world.grid;
        for (agent_idx, (&(row, col), &action)) in self.agent_positions.iter().zip(actions).enumerate() {
            if !grid.available(row, col).contains(action) {
                return Err(EnvError::UnavailableAction { agent_idx, action, row, col });
            }
        }

        // 2. The moves, held back until the information map has taken the
        // step, so that an error there leaves the environment as it was.
        for ((next, &cell), &action) in self.next_cells.iter_mut().zip(&self.agents).zip(actions) {
            *next = grid.apply(cell, action).unwrap_or(cell);
        }
        // 4–5. Footprints, reward from λ(t−1), λ and coverage update (t ← t + 1).
        // Intruders (step 3) neither see nor change λ, so they can move after.
        self.footprints.clear();
        for &cell in &self.next_cells {
            self.footprints.push_agent(self.world.footprints.get(cell));
        }
        let gain = match self.info.step(&self.footprints, self.reward.as_ref(), &mut self.agent_rewards) {
            Ok(gain) => gain,
            Err(err) => {
                self.collect_footprints();
                return Err(err.into());
            }
        };
        for ((((cell, position), &next), &action), last) in self
            .agents
            .iter_mut()
            .zip(&mut self.agent_positions)
            .zip(&self.next_cells)
            .zip(actions)
            .zip(&mut self.last_actions)
        {
            *cell = next;
            *position = grid.position(next);
            *last = Some(action);
        }
        // 3. Move the intruders.
        let config = &self.world.config;
        let (intruders, support) = (config.intruders, SupportCells::of(grid, config.intruder_support));
        for intruder in &mut self.intruders {
            intruder.advance(grid, intruders.model, intruders.sight, &self.agents, support);
        }
        let t = self.info.t();
        self.events.clear();
        // 6. Catch intruders standing in U(t); then those past their lifetime leave.
        self.catch_intruders(t);
        // 7. Spawn.
        let poisson = self.world.config.intruder_spawn == IntruderSpawn::Poisson;
        if poisson && intruders.spawn_prob > 0.0 && self.spawn_rng.random_bool(intruders.spawn_prob) {
            self.spawn(t);
        }

        self.refresh_pools();
        let n_free = f64::from(self.info.n_free());
        self.totals.total_reward += gain.team_reward;
        self.totals.sum_mean_idleness += self.info.mean_idleness();
        self.totals.sum_mean_lambda += self.info.lambda_total() / n_free;
        Ok(StepOutcome { team_reward: gain.team_reward, done: t >= horizon })
    }

    /// Removes the intruders standing in U(t) (caught) and those past their
    /// lifetime (missed), recording both.
    fn catch_intruders(&mut self, t: u32) {
        let lifetime = self.world.config.intruders.lifetime;
        let world = &*self.world;
        let (footprints, events, totals) = (&self.footprints, &mut self.events, &mut self.totals);
        self.intruders.retain(|intruder| {
            if in_view(footprints, world.info_index(intruder.cell)) {
                events.caught.push(intruder.id);
                totals.caught += 1;
                totals.sum_catch_steps += u64::from(t - intruder.spawned_at);
                false
            } else if lifetime.is_some_and(|life| t - intruder.spawned_at >= life) {
                events.left.push(intruder.id);
                totals.missed += 1;
                false
            } else {
                true
            }
        });
    }

    /// Intruder k spawns at step `t` at a cell drawn uniformly from its
    /// support (the free cells, or for `iid` intruders the configured
    /// support), from its own stream. Under `spawn_in_view = "exclude"` the
    /// draw is restricted to cells outside U(t) — rejection first, an exact
    /// count when the team sees most of the map, no intruder (its id
    /// skipped) when it sees all of it; otherwise an intruder drawn inside
    /// U(t) is missed or caught on the spot.
    fn spawn(&mut self, t: u32) {
        let id = self.n_spawn_draws;
        self.n_spawn_draws += 1;
        let mut rng = indexed_rng(self.seed, Stream::Intruder, id);
        let world = &*self.world;
        let config = &world.config;
        let support = if config.intruders.model == IntruderModel::Iid {
            SupportCells::of(&world.grid, config.intruder_support)
        } else {
            SupportCells::Listed(world.grid.free_cells())
        };
        let footprints = &self.footprints;
        let visible = |cell: u32| in_view(footprints, world.info_index(cell));
        let cell = match config.spawn_in_view {
            SpawnInView::Exclude => {
                let mut chosen = (0..64).map(|_| support.draw(&mut rng)).find(|&c| !visible(c));
                if chosen.is_none() {
                    let n_outside = support.iter().filter(|&c| !visible(c)).count();
                    if n_outside > 0 {
                        let k = rng.random_range(0..n_outside);
                        chosen = support.iter().filter(|&c| !visible(c)).nth(k);
                    }
                }
                match chosen {
                    Some(cell) => cell,
                    None => return,
                }
            }
            SpawnInView::Miss | SpawnInView::Catch0 => support.draw(&mut rng),
        };
        let (row, col) = world.grid.position(cell);
        let id = id as u32;
        self.events.spawned.push(SpawnEvent { id, row, col });
        self.totals.spawned += 1;
        if visible(cell) {
            match config.spawn_in_view {
                SpawnInView::Miss => {
                    self.events.missed.push(id);
                    self.totals.missed += 1;
                    return;
                }
                SpawnInView::Catch0 => {
                    self.events.caught.push(id);
                    self.totals.caught += 1;
                    return;
                }
                SpawnInView::Exclude => {}
            }
        }
        self.intruders.push(Intruder { id, cell, spawned_at: t, rng });
    }

    fn collect_footprints(&mut self) {
        self.footprints.clear();
        for &cell in &self.agents {
            self.footprints.push_agent(self.world.footprints.get(cell));
        }
    }

    fn refresh_pools(&mut self) {
        for (partition, (means, layout)) in self.pools.iter_mut().zip(&self.world.pooling).enumerate() {
            means.refresh(&self.info, partition, layout);
        }
    }

    /// The world this environment runs on.
    pub fn world(&self) -> &Arc<World> {
        &self.world
    }

    /// Agents of the team.
    pub fn n_agents(&self) -> usize {
        self.n_agents
    }

    /// The current step t (0 right after reset).
    pub fn t(&self) -> u32 {
        self.info.t()
    }

    /// The episode length T.
    pub fn horizon(&self) -> u32 {
        self.world.config.horizon
    }

    /// Whether the episode reached its horizon.
    pub fn is_done(&self) -> bool {
        self.info.t() >= self.world.config.horizon
    }

    /// The seed of the current episode.
    pub fn seed(&self) -> u64 {
        self.seed
    }

    /// (row, col) of every agent.
    pub fn positions(&self) -> impl ExactSizeIterator<Item = (usize, usize)> + '_ {
        self.agent_positions.iter().copied()
    }

    /// The map cell (`row * width + col`) of every agent.
    pub fn agent_cells(&self) -> &[u32] {
        &self.agents
    }

    /// The agents' rewards of the last step (zeros after reset).
    pub fn agent_rewards(&self) -> &[f64] {
        &self.agent_rewards
    }

    /// The last action of every agent (`None` after reset).
    pub fn last_actions(&self) -> &[Option<Action>] {
        &self.last_actions
    }

    /// The actions agent `agent_idx` may take now.
    pub fn available_actions(&self, agent_idx: usize) -> Result<ActionMask, EnvError> {
        let &(row, col) = self
            .agent_positions
            .get(agent_idx)
            .ok_or(EnvError::AgentIndex { agent_idx, n_agents: self.n_agents })?;
        Ok(self.world.grid.available(row, col))
    }

    /// The actions every agent may take now, agent after agent.
    pub fn action_masks(&self) -> impl ExactSizeIterator<Item = ActionMask> + '_ {
        self.agent_positions.iter().map(|&(row, col)| self.world.grid.available(row, col))
    }

    /// Availability of every action of every agent, 1 or 0, `n_agents × 9`.
    pub fn write_available(&self, out: &mut [u8]) -> Result<(), EnvError> {
        check_len("available-actions", self.n_agents * N_ACTIONS, out.len())?;
        for (mask, chunk) in self.action_masks().zip(out.chunks_exact_mut(N_ACTIONS)) {
            mask.write_u8(chunk);
        }
        Ok(())
    }

    /// The live intruders after the last step.
    pub fn intruders(&self) -> &[Intruder] {
        &self.intruders
    }

    /// Intruder events of the last step.
    pub fn events(&self) -> &StepEvents {
        &self.events
    }

    /// λ of the cell at (row, col).
    pub fn lambda(&self, row: usize, col: usize) -> f64 {
        self.info.lambda(self.world.info_index((row * self.world.grid.width() + col) as u32))
    }

    /// Coverage state S_c of (row, col): 0 unseen, 0.5 seen free, 1 seen obstacle.
    pub fn coverage_state(&self, row: usize, col: usize) -> f32 {
        self.info.coverage_state()[self.world.info_index((row * self.world.grid.width() + col) as u32)]
    }

    /// Mean λ over free cells now, in f64. O(cells).
    pub fn lambda_mean(&self) -> f64 {
        self.info.lambda_total() / f64::from(self.info.n_free())
    }

    /// Σ e(λ) over free cells now, with the configured entropy. O(cells).
    pub fn entropy_total(&self) -> f64 {
        self.info.entropy_total(self.world.config.entropy)
    }

    /// λ of every cell now, H×W (0 on obstacles).
    pub fn lambda_map(&self) -> Array2<f64> {
        self.cell_map(|info, i| info.lambda(i))
    }

    /// e(λ) of every cell now with the configured entropy, H×W (0 on obstacles).
    pub fn entropy_map(&self) -> Array2<f64> {
        let entropy = self.world.config.entropy;
        self.cell_map(|info, i| entropy.value(info.lambda(i)))
    }

    /// Steps since each free cell was last seen (reset counts as seen), H×W
    /// (0 on obstacles).
    pub fn idleness_map(&self) -> Array2<u32> {
        self.cell_map(|info, i| if info.kinds()[i] == CellKind::Free { info.idleness(i) } else { 0 })
    }

    /// The coverage state S_c of every cell (0 never seen, 0.5 seen free,
    /// 1 seen obstacle), H×W: a view into the information map, no copy.
    pub fn coverage_map(&self) -> ArrayView2<'_, f32> {
        let (pad, stride) = (self.world.pad, self.world.stride);
        let (h, w) = (self.world.grid.height(), self.world.grid.width());
        let padded = self.info.coverage_state();
        // The padded layout is (h + 2·pad) rows of `stride`; the map is its interior.
        ArrayView2::from_shape((h + 2 * pad, stride), padded)
            .expect("the padded layout holds (h + 2·pad)·stride cells")
            .slice_axis_move(Axis(0), Slice::from(pad..pad + h))
            .slice_axis_move(Axis(1), Slice::from(pad..pad + w))
    }

    fn cell_map<T>(&self, value: impl Fn(&InfoMap, usize) -> T) -> Array2<T> {
        let grid = &self.world.grid;
        Array2::from_shape_fn((grid.height(), grid.width()), |(row, col)| {
            value(&self.info, self.world.info_index((row * grid.width() + col) as u32))
        })
    }

    /// The information map itself, for callers that need more than the accessors.
    pub fn info(&self) -> &InfoMap {
        &self.info
    }

    /// Metrics of the episode so far.
    pub fn metrics(&self) -> EpisodeMetrics {
        self.totals.metrics(self.info.t(), self.info.coverage_rate(), self.info.max_idleness())
    }

    /// Where each part of an agent's observation lies.
    pub fn obs_layout(&self) -> &ObsLayout {
        &self.obs_layout
    }

    /// Floats per agent observation.
    pub fn obs_len(&self) -> usize {
        self.obs_layout.len()
    }

    /// Floats in the global state.
    pub fn state_len(&self) -> usize {
        self.world.state_len(self.n_agents)
    }

    /// Writes agent `agent_idx`'s observation (layout in [`crate::observation`]).
    pub fn write_observation(&self, agent_idx: usize, out: &mut [f32]) -> Result<(), EnvError> {
        if agent_idx >= self.n_agents {
            return Err(EnvError::AgentIndex { agent_idx, n_agents: self.n_agents });
        }
        check_len("observation", self.obs_len(), out.len())?;
        self.fill_observation(agent_idx, out);
        Ok(())
    }

    /// Writes every agent's observation, agent after agent: `n_agents × obs_len`.
    pub fn write_observations(&self, out: &mut [f32]) -> Result<(), EnvError> {
        let len = self.obs_len();
        check_len("observations", self.n_agents * len, out.len())?;
        if len > 0 {
            for (agent_idx, chunk) in out.chunks_exact_mut(len).enumerate() {
                self.fill_observation(agent_idx, chunk);
            }
        }
        Ok(())
    }

    fn fill_observation(&self, agent_idx: usize, out: &mut [f32]) {
        let world = &*self.world;
        let layout = &self.obs_layout;
        let grid = &world.grid;
        let (h, w) = (grid.height() as f32, grid.width() as f32);
        let cell = self.agents[agent_idx];
        let (row, col) = self.agent_positions[agent_idx];

        if !layout.window_coverage.is_empty() {
            let side = layout.window_side;
            let radius = side / 2;
            // pad >= radius, so the window's top-left corner is inside the padded map.
            let top_left = world.info_index(cell) - radius * world.stride - radius;
            // The λ window follows the S_c window directly.
            let (head, tail) = out.split_at_mut(layout.window_lambda.start);
            let coverage_out = &mut head[layout.window_coverage.clone()];
            let lambda_out = &mut tail[..layout.window_lambda.len()];
            self.info.fill_window(top_left, world.stride, side, coverage_out, lambda_out);
        }
        if !layout.window_teammates.is_empty() {
            let part = &mut out[layout.window_teammates.clone()];
            part.fill(0.0);
            let (side, radius) = (layout.window_side, layout.window_side / 2);
            for (other_idx, &(orow, ocol)) in self.agent_positions.iter().enumerate() {
                let (dr, dc) = (orow + radius, ocol + radius);
                if other_idx == agent_idx || dr < row || dc < col || dr - row >= side || dc - col >= side {
                    continue;
                }
                part[(dr - row) * side + (dc - col)] += 1.0;
            }
        }
        if !layout.global_lambda.is_empty() {
            out[layout.global_lambda.clone()].copy_from_slice(&self.pools[world.obs_pool].lambda);
        }
        if !layout.global_coverage.is_empty() {
            out[layout.global_coverage.clone()].copy_from_slice(&self.pools[world.obs_pool].coverage);
            self.fill_team_map(&mut out[layout.global_team.clone()]);
        }
        if !layout.own_position.is_empty() {
            out[layout.own_position.start] = row as f32 / h;
            out[layout.own_position.start + 1] = col as f32 / w;
        }
        if !layout.other_positions.is_empty() {
            let mut at = layout.other_positions.start;
            for (other_idx, &(orow, ocol)) in self.agent_positions.iter().enumerate() {
                if other_idx == agent_idx {
                    continue;
                }
                out[at] = (orow as f32 - row as f32) / h;
                out[at + 1] = (ocol as f32 - col as f32) / w;
                at += 2;
            }
        }
        if !layout.last_action.is_empty() {
            let part = &mut out[layout.last_action.clone()];
            part.fill(0.0);
            if let Some(action) = self.last_actions[agent_idx] {
                part[usize::from(action.index())] = 1.0;
            }
        }
        if !layout.agent_id.is_empty() {
            let part = &mut out[layout.agent_id.clone()];
            part.fill(0.0);
            part[agent_idx] = 1.0;
        }
        if !layout.move_gains.is_empty() {
            self.fill_move_gains(cell, &mut out[layout.move_gains.clone()]);
        }
    }

    /// Per action, the entropy the footprint from its cell would see (over
    /// e(λ_max) per footprint cell) and its never-seen share; 0 for an
    /// unavailable action.
    fn fill_move_gains(&self, cell: u32, out: &mut [f32]) {
        out.fill(0.0);
        let world = &*self.world;
        let config = world.config();
        let peak = config.entropy.max_on(config.lambda_max);
        let side = f64::from(2 * config.sensor_radius + 1);
        let per_cell = if peak > 0.0 { 1.0 / (peak * side * side) } else { 0.0 };
        let kinds = self.info.kinds();
        for (a, &action) in Action::ALL.iter().enumerate() {
            let Some(to) = world.grid.apply(cell, action) else { continue };
            let (mut entropy, mut unseen) = (0.0f64, 0u32);
            for &c in world.footprint_indices(to) {
                let c = c as usize;
                if kinds[c] == CellKind::Free {
                    entropy += config.entropy.value(self.info.lambda(c));
                    unseen += u32::from(!self.info.is_covered(c));
                }
            }
            out[a] = (entropy * per_cell) as f32;
            out[N_ACTIONS + a] = (f64::from(unseen) / (side * side)) as f32;
        }
    }

    /// Writes the global state for the mixer (layout in [`crate::observation`]).
    pub fn write_state(&self, out: &mut [f32]) -> Result<(), EnvError> {
        check_len("state", self.state_len(), out.len())?;
        let pooled = &self.pools[0];
        let n = pooled.lambda.len();
        out[..n].copy_from_slice(&pooled.coverage);
        out[n..2 * n].copy_from_slice(&pooled.lambda);
        if self.world.config.observation.is_universal() {
            self.fill_team_map(&mut out[2 * n..]);
            return Ok(());
        }
        let grid = &self.world.grid;
        let (h, w) = (grid.height() as f32, grid.width() as f32);
        for (slot, (row, col)) in out[2 * n..].chunks_exact_mut(2).zip(self.positions()) {
            slot[0] = row as f32 / h;
            slot[1] = col as f32 / w;
        }
        Ok(())
    }

    /// The universal layout's pooled map of the team: the share of the
    /// agents standing in each block of the state's partition.
    fn fill_team_map(&self, out: &mut [f32]) {
        out.fill(0.0);
        let share = 1.0 / self.n_agents as f32;
        let cell_block = &self.world.pooling[0].cell_block;
        for &cell in &self.agents {
            out[cell_block[cell as usize] as usize] += share;
        }
    }

    /// Heap bytes this environment holds beyond the shared [`World`].
    pub fn heap_bytes(&self) -> usize {
        self.info.heap_bytes()
            + self.agents.capacity() * size_of::<u32>()
            + self.agent_positions.capacity() * size_of::<(usize, usize)>()
            + self.last_actions.capacity() * size_of::<Option<Action>>()
            + self.agent_rewards.capacity() * size_of::<f64>()
            + size_of_val(self.footprints.all_cells())
            + self.intruders.capacity() * size_of::<Intruder>()
            + self.pools.iter().map(PooledMeans::heap_bytes).sum::<usize>()
            + self.next_cells.capacity() * size_of::<u32>()
            + self.events.spawned.capacity() * size_of::<SpawnEvent>()
            + (self.events.caught.capacity() + self.events.left.capacity() + self.events.missed.capacity())
                * size_of::<u32>()
    }
}

/// Whether information-map cell `index` lies in the union of `footprints`
/// (the team's view U(t)), obstacles included.
fn in_view(footprints: &Footprints, index: usize) -> bool {
    footprints.all_cells().contains(&(index as u32))
}

fn check_len(what: &'static str, expected: usize, found: usize) -> Result<(), EnvError> {
    if expected == found { Ok(()) } else { Err(EnvError::BufferSize { what, expected, found }) }
}
