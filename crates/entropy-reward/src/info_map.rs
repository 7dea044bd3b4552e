//! The existence-probability map and the bookkeeping of who saw what.

use std::sync::Arc;

use crate::{InfoError, RewardModel, SeenCell};

/// Horizons above this would bring step arithmetic near `i32` overflow.
pub const MAX_HORIZON: u32 = 1 << 28;

/// `seen_at` of cells that never hold an intruder: so far in the future that
/// λ = clamp((t − seen_at)/T, 0, λ_max) is always 0.
const NEVER_GROWS: i32 = i32::MAX / 2;

/// The union slot of a footprint entry that is not a free cell.
const NO_SLOT: u32 = u32::MAX;

/// What a cell of the information map is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CellKind {
    /// A free cell: λ grows while unseen; counts for coverage and reward.
    Free,
    /// An obstacle: λ = 0 always; S_c becomes 1 once seen.
    Obstacle,
    /// Padding outside the map: λ = 0 and S_c = 1 always, never counted.
    Outside,
}

/// The parameters of the λ dynamics (paper eq. 4).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InfoParams {
    horizon: u32,
    lambda_max: f64,
    /// 1/T, so that λ costs a multiplication.
    inv_horizon: f64,
    /// ⌈λ_max·T⌉, the age at which λ reaches λ_max.
    saturation_age: u32,
}

impl InfoParams {
    /// λ grows by `1/horizon` per unseen step, up to `lambda_max` (paper: 0.5).
    pub fn new(horizon: u32, lambda_max: f64) -> Result<Self, InfoError> {
        if horizon == 0 {
            return Err(InfoError::ZeroHorizon(horizon));
        }
        if horizon > MAX_HORIZON {
            return Err(InfoError::HorizonTooLarge(horizon));
        }
        // Written so that NaN is rejected too.
        if !(lambda_max > 0.0 && lambda_max <= 1.0) {
            return Err(InfoError::LambdaMaxOutOfRange(lambda_max));
        }
        let saturation_age = (lambda_max * f64::from(horizon)).ceil() as u32;
        Ok(InfoParams { horizon, lambda_max, inv_horizon: 1.0 / f64::from(horizon), saturation_age })
    }

    pub fn horizon(&self) -> u32 {
        self.horizon
    }

    /// Steps after which an unseen cell's λ reaches λ_max: ⌈λ_max·T⌉.
    pub fn saturation_age(&self) -> u32 {
        self.saturation_age
    }

    /// λ of a free cell last seen `age` steps ago: min(λ_max, age/T). Every
    /// λ of the map is computed here, so tables built from it agree bit for bit.
    #[inline]
    pub fn lambda_of_age(&self, age: u32) -> f64 {
        if age >= self.saturation_age {
            self.lambda_max
        } else {
            (f64::from(age) * self.inv_horizon).min(self.lambda_max)
        }
    }

    pub fn lambda_max(&self) -> f64 {
        self.lambda_max
    }
}

/// The cells each agent sees in one step, agent after agent (compressed rows).
///
/// A footprint is a set: one agent lists a cell at most once. Different agents
/// may list the same cell.
#[derive(Debug, Clone, Default)]
pub struct Footprints {
    cells: Vec<u32>,
    ends: Vec<u32>,
}

impl Footprints {
    pub fn with_capacity(n_agents: usize, cells_per_agent: usize) -> Self {
        Footprints {
            cells: Vec::with_capacity(n_agents * cells_per_agent),
            ends: Vec::with_capacity(n_agents),
        }
    }

    pub fn clear(&mut self) {
        self.cells.clear();
        self.ends.clear();
    }

    /// Appends the footprint of the next agent.
    pub fn push_agent(&mut self, cells: &[u32]) {
        self.cells.extend_from_slice(cells);
        self.ends.push(self.cells.len() as u32);
    }

    pub fn n_agents(&self) -> usize {
        self.ends.len()
    }

    /// The cells agent `agent_idx` sees.
    pub fn agent(&self, agent_idx: usize) -> &[u32] {
        let start = if agent_idx == 0 { 0 } else { self.ends[agent_idx - 1] as usize };
        &self.cells[start..self.ends[agent_idx] as usize]
    }

    /// Every listed cell, agent after agent, repeats included.
    pub fn all_cells(&self) -> &[u32] {
        &self.cells
    }
}

/// A partition of the map's cells into blocks (say k×k squares for pooling)
/// whose sums of λ and S_c the map keeps up to date as it steps.
#[derive(Debug, Clone)]
pub struct Blocks {
    block_of: Arc<[u32]>,
    n_blocks: usize,
}

impl Blocks {
    /// `block_of[cell]` is the block of each cell, or [`Blocks::NONE`].
    pub const NONE: u32 = u32::MAX;

    pub fn new(block_of: Arc<[u32]>, n_blocks: usize) -> Result<Self, InfoError> {
        if let Some(&bad) = block_of.iter().find(|&&b| b != Blocks::NONE && b as usize >= n_blocks) {
            return Err(InfoError::BlockOutOfRange { block: bad, n_blocks });
        }
        Ok(Blocks { block_of, n_blocks })
    }

    pub fn n_blocks(&self) -> usize {
        self.n_blocks
    }
}

/// Running sums over blocks. A free cell is either *growing* (seen less than
/// the saturation age ago: λ = (t − seen_at)/T) or *saturated* (λ = λ_max), so
/// Σλ of a block is (n_growing·t − Σ seen_at)/T + n_saturated·λ_max.
///
/// Counts and step sums are kept in f64, where they are exact (below 2^53),
/// so that reading every block is one vectorisable pass.
#[derive(Debug, Clone)]
struct BlockSums {
    blocks: Blocks,
    n_growing: Vec<f64>,
    sum_seen_at: Vec<f64>,
    n_saturated: Vec<f64>,
    coverage: Vec<f64>,
}

impl BlockSums {
    fn new(blocks: Blocks) -> Self {
        let n = blocks.n_blocks();
        BlockSums {
            blocks,
            n_growing: vec![0.0; n],
            sum_seen_at: vec![0.0; n],
            n_saturated: vec![0.0; n],
            coverage: vec![0.0; n],
        }
    }

    #[inline]
    fn block(&self, cell: usize) -> Option<usize> {
        let block = self.blocks.block_of.get(cell).copied().unwrap_or(Blocks::NONE);
        (block != Blocks::NONE).then_some(block as usize)
    }

    #[inline]
    fn seen(&mut self, cell: usize, was_saturated: bool, old_seen_at: i32, t: i32) {
        if let Some(b) = self.block(cell) {
            if was_saturated {
                self.n_saturated[b] -= 1.0;
                self.n_growing[b] += 1.0;
                self.sum_seen_at[b] += f64::from(t);
            } else {
                self.sum_seen_at[b] += f64::from(t - old_seen_at);
            }
        }
    }

    #[inline]
    fn saturated(&mut self, cell: usize, seen_at: i32) {
        if let Some(b) = self.block(cell) {
            self.n_growing[b] -= 1.0;
            self.sum_seen_at[b] -= f64::from(seen_at);
            self.n_saturated[b] += 1.0;
        }
    }

    #[inline]
    fn covered(&mut self, cell: usize, state: f32) {
        if let Some(b) = self.block(cell) {
            self.coverage[b] += f64::from(state);
        }
    }

    #[inline]
    fn lambda_sum(&self, b: usize, t: i32, params: &InfoParams) -> f64 {
        (self.n_growing[b] * f64::from(t) - self.sum_seen_at[b]) * params.inv_horizon
            + self.n_saturated[b] * params.lambda_max
    }
}

/// The same running sums over all free cells at once, for Σλ in O(1).
#[derive(Debug, Clone, Copy, Default)]
struct TotalSums {
    n_growing: i64,
    sum_seen_at: i64,
    n_saturated: i64,
}

/// What one step of observation produced.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct StepGain {
    /// R_t = Σ g_c over the union of the footprints, each cell once.
    pub team_reward: f64,
    /// Free cells in the union of the footprints.
    pub n_seen: u32,
    /// Free cells seen for the first time in the episode.
    pub newly_covered: u32,
}

/// λ, coverage state and idleness of every cell, stepped by footprints.
///
/// Cells are addressed by a flat index chosen by the caller; the map does not
/// know the geometry. Internally λ is the closed form
/// λ_c(t) = clamp((t − seen_at_c)/T, 0, λ_max), which is exactly what the
/// recursion λ ← min(λ_max, λ + 1/T) computes in real arithmetic, without its
/// rounding drift; a never-seen free cell has `seen_at` far enough in the past
/// to read λ_max from the start.
#[derive(Debug, Clone)]
pub struct InfoMap {
    params: InfoParams,
    kinds: Vec<CellKind>,
    seen_at: Vec<i32>,
    coverage_state: Vec<f32>,
    t: i32,
    never_seen_at: i32,
    n_free: u32,
    n_covered: u32,
    /// Σ over free cells of the step last seen (0 for never seen): gives the
    /// mean idleness in O(1).
    sum_last_seen: i64,
    /// Largest idleness reached by a cell just before it was seen again.
    max_gap: u32,
    /// Age at which λ reaches λ_max: ⌈λ_max·T⌉ steps.
    saturation_age: i32,
    /// Sums over all free cells, and over each registered partition.
    totals: TotalSums,
    partitions: Vec<BlockSums>,
    // Scratch reused every step so that stepping never allocates.
    /// Per cell: the stamp of the last pass that touched it (high 32 bits)
    /// and its union slot in that pass (low 32 bits). One word, one cache
    /// access per footprint cell.
    scratch: Vec<u64>,
    stamp_now: u32,
    seen: Vec<SeenCell>,
    seen_cells: Vec<u32>,
    entry_slot: Vec<u32>,
    gains: Vec<f64>,
}

impl InfoMap {
    /// A map over `kinds.len()` cells, reset to the start of an episode.
    pub fn new(kinds: Vec<CellKind>, params: InfoParams) -> Self {
        let n = kinds.len();
        let n_free = kinds.iter().filter(|&&k| k == CellKind::Free).count() as u32;
        let never_seen_at = -(params.saturation_age() as i32);
        let mut map = InfoMap {
            params,
            kinds,
            seen_at: vec![NEVER_GROWS; n],
            coverage_state: vec![0.0; n],
            t: 0,
            never_seen_at,
            n_free,
            n_covered: 0,
            sum_last_seen: 0,
            max_gap: 0,
            saturation_age: -never_seen_at,
            totals: TotalSums::default(),
            partitions: Vec::new(),
            scratch: vec![0; n],
            stamp_now: 0,
            seen: Vec::new(),
            seen_cells: Vec::new(),
            entry_slot: Vec::new(),
            gains: Vec::new(),
        };
        map.reset();
        map
    }

    /// Back to t = 0: every free cell unseen at λ = λ_max, nothing covered.
    pub fn reset(&mut self) {
        self.t = 0;
        for ((kind, seen_at), state) in self.kinds.iter().zip(&mut self.seen_at).zip(&mut self.coverage_state)
        {
            (*seen_at, *state) = match kind {
                CellKind::Free => (self.never_seen_at, 0.0),
                CellKind::Obstacle => (NEVER_GROWS, 0.0),
                CellKind::Outside => (NEVER_GROWS, 1.0),
            };
        }
        self.n_covered = 0;
        self.sum_last_seen = 0;
        self.max_gap = 0;
        self.recompute_sums();
    }

    /// Registers a partition whose block sums the map keeps from now on; its
    /// index for [`InfoMap::lambda_block_sum`] is returned.
    pub fn add_blocks(&mut self, blocks: Blocks) -> usize {
        self.partitions.push(BlockSums::new(blocks));
        self.recompute_sums();
        self.partitions.len() - 1
    }

    /// Rebuilds every block sum from the cells (after reset or a new partition).
    fn recompute_sums(&mut self) {
        self.totals = TotalSums::default();
        for sums in &mut self.partitions {
            sums.n_growing.fill(0.0);
            sums.sum_seen_at.fill(0.0);
            sums.n_saturated.fill(0.0);
            sums.coverage.fill(0.0);
        }
        for c in 0..self.kinds.len() {
            let covered = self.coverage_state[c] != 0.0;
            let free = self.kinds[c] == CellKind::Free;
            let growing = free && covered && self.t - self.seen_at[c] < self.saturation_age;
            if free {
                if growing {
                    self.totals.n_growing += 1;
                    self.totals.sum_seen_at += i64::from(self.seen_at[c]);
                } else {
                    self.totals.n_saturated += 1;
                }
            }
            for sums in &mut self.partitions {
                let Some(b) = sums.block(c) else { continue };
                sums.coverage[b] += f64::from(self.coverage_state[c]);
                if growing {
                    sums.n_growing[b] += 1.0;
                    sums.sum_seen_at[b] += f64::from(self.seen_at[c]);
                } else if free {
                    sums.n_saturated[b] += 1.0;
                }
            }
        }
    }

    /// The initial look at t = 0 (SPEC §4 `reset`): λ → 0 and coverage marked
    /// under the footprints, no reward.
    pub fn observe_initial(&mut self, footprints: &Footprints) -> Result<StepGain, InfoError> {
        let mut discard = vec![0.0; footprints.n_agents()];
        let gain = self.observe(footprints, &crate::CoverageReward, &mut discard)?;
        Ok(StepGain { team_reward: 0.0, ..gain })
    }

    /// One step (SPEC §4, steps 4–5): t ← t + 1, the gains of the union of the
    /// footprints measured against λ(t − 1) and split between observers into
    /// `agent_rewards`, then λ and coverage updated.
    ///
    /// On error nothing has changed.
    pub fn step(
        &mut self,
        footprints: &Footprints,
        model: &dyn RewardModel,
        agent_rewards: &mut [f64],
    ) -> Result<StepGain, InfoError> {
        self.t += 1;
        let result = self.observe(footprints, model, agent_rewards);
        if result.is_err() {
            self.t -= 1;
        }
        result
    }

    fn observe(
        &mut self,
        footprints: &Footprints,
        model: &dyn RewardModel,
        agent_rewards: &mut [f64],
    ) -> Result<StepGain, InfoError> {
        if agent_rewards.len() != footprints.n_agents() {
            return Err(InfoError::RewardSlots {
                footprints: footprints.n_agents(),
                rewards: agent_rewards.len(),
            });
        }
        let n_cells = self.kinds.len();
        let cells = footprints.all_cells();
        if let Some(&cell) = cells.iter().max().filter(|&&c| c as usize >= n_cells) {
            return Err(InfoError::CellOutOfRange { cell, n_cells });
        }
        self.next_stamp();
        let (t, before, stamp_now, saturation_age) =
            (self.t, self.t - 1, self.stamp_now, self.saturation_age);
        // Local slices, so the compiler knows the arrays do not alias each
        // other and keeps their addresses in registers across the loops.
        let seen_at = &mut self.seen_at[..];
        let coverage = &mut self.coverage_state[..];
        let scratch = &mut self.scratch[..];
        let seen = &mut self.seen;
        let seen_cells = &mut self.seen_cells;
        let entry_slot = &mut self.entry_slot;
        let partitions = &mut self.partitions[..];
        seen.clear();
        seen_cells.clear();
        seen.reserve(cells.len());
        seen_cells.reserve(cells.len());
        entry_slot.clear();
        entry_slot.resize(cells.len(), NO_SLOT);

        // Pass 1: the union of the footprints, each free cell once with its
        // observer count, and the union slot of every footprint entry.
        // Obstacles seen for the first time are marked on the way.
        for (&cell, entry) in cells.iter().zip(entry_slot.iter_mut()) {
            let c = cell as usize;
            // seen_at tells the kind: only free cells are ever stamped with a step.
            let cell_seen_at = seen_at[c];
            if cell_seen_at == NEVER_GROWS {
                // Padding reads S_c = 1 from the start, so this is an obstacle seen first now.
                if coverage[c] == 0.0 {
                    coverage[c] = 1.0;
                    for sums in partitions.iter_mut() {
                        sums.covered(c, 1.0);
                    }
                }
                continue;
            }
            let mark = scratch[c];
            let slot = if (mark >> 32) as u32 == stamp_now {
                mark as u32
            } else {
                let slot = seen.len() as u32;
                scratch[c] = (u64::from(stamp_now) << 32) | u64::from(slot);
                let age_before = (before - cell_seen_at).clamp(0, saturation_age) as u32;
                seen.push(SeenCell {
                    lambda_before: self.params.lambda_of_age(age_before),
                    age_before,
                    first_visit: coverage[c] == 0.0,
                    n_observers: 0,
                });
                seen_cells.push(cell);
                slot
            };
            seen[slot as usize].n_observers += 1;
            *entry = slot;
        }

        // Pass 2: gains, and each observer's share of them.
        let n_seen = seen.len();
        let gains = &mut self.gains;
        gains.clear();
        gains.resize(n_seen, 0.0);
        model.gains(seen, gains);
        // R_t = Σ_c g_c over the union; the agents' shares add up to it up to rounding.
        let team_reward = gains.iter().sum();
        for (gain, cell) in gains.iter_mut().zip(seen.iter()) {
            if cell.n_observers > 1 {
                *gain /= f64::from(cell.n_observers);
            }
        }
        let mut start = 0;
        for (agent_idx, reward) in agent_rewards.iter_mut().enumerate() {
            let end = start + footprints.agent(agent_idx).len();
            let mut sum = 0.0;
            for &slot in &entry_slot[start..end] {
                if slot != NO_SLOT {
                    sum += gains[slot as usize];
                }
            }
            *reward = sum;
            start = end;
        }

        // Pass 3: λ, coverage, idleness and block sums of the union.
        let mut newly_covered = 0;
        for (&cell, cell_info) in seen_cells.iter().zip(seen.iter()) {
            let c = cell as usize;
            let first = cell_info.first_visit;
            let old_seen_at = seen_at[c];
            // Saturation is settled at the end of each step by `expire`, so a
            // cell of age ⌈λ_max·T⌉ or more at t − 1 was saturated then.
            let was_saturated = first || t - 1 - old_seen_at >= saturation_age;
            if was_saturated {
                self.totals.n_saturated -= 1;
                self.totals.n_growing += 1;
                self.totals.sum_seen_at += i64::from(t);
            } else {
                self.totals.sum_seen_at += i64::from(t - old_seen_at);
            }
            for sums in partitions.iter_mut() {
                sums.seen(c, was_saturated, old_seen_at, t);
                if first {
                    sums.covered(c, 0.5);
                }
            }
            let last_seen = if first { 0 } else { old_seen_at };
            self.sum_last_seen += i64::from(t - last_seen);
            // Idleness at t − 1 is the peak of this gap; steps before 1 are not scored.
            if t >= 2 {
                self.max_gap = self.max_gap.max((t - 1 - last_seen) as u32);
            }
            seen_at[c] = t;
            if first {
                coverage[c] = 0.5;
                newly_covered += 1;
            }
        }
        self.n_covered += newly_covered;
        Ok(StepGain { team_reward, n_seen: n_seen as u32, newly_covered })
    }

    /// Settles saturation at the end of step t: `long_ago` must hold the
    /// footprints of step t − [`saturation_age`](InfoMap::saturation_age) (for
    /// t at least that age). Cells seen then and not since reach λ_max now.
    ///
    /// Only the block sums and [`lambda_total`](InfoMap::lambda_total) depend
    /// on it; λ of a single cell is always exact. Listing cells that were not
    /// seen then is harmless; leaving out some that were makes the sums drift.
    pub fn expire(&mut self, long_ago: &Footprints) -> Result<(), InfoError> {
        let then = self.t - self.saturation_age;
        if then < 0 {
            return Ok(());
        }
        let n_cells = self.kinds.len();
        if let Some(&cell) = long_ago.all_cells().iter().find(|&&c| c as usize >= n_cells) {
            return Err(InfoError::CellOutOfRange { cell, n_cells });
        }
        self.next_stamp();
        for &cell in long_ago.all_cells() {
            let c = cell as usize;
            if self.seen_at[c] != then || (self.scratch[c] >> 32) as u32 == self.stamp_now {
                continue;
            }
            self.scratch[c] = u64::from(self.stamp_now) << 32;
            self.totals.n_growing -= 1;
            self.totals.sum_seen_at -= i64::from(then);
            self.totals.n_saturated += 1;
            for sums in &mut self.partitions {
                sums.saturated(c, then);
            }
        }
        Ok(())
    }

    /// Steps after which an unseen cell's λ reaches λ_max: ⌈λ_max·T⌉.
    pub fn saturation_age(&self) -> u32 {
        self.saturation_age as u32
    }

    /// Σλ over the free cells of block `block` of partition `partition`. O(1).
    #[inline]
    pub fn lambda_block_sum(&self, partition: usize, block: usize) -> f64 {
        self.partitions[partition].lambda_sum(block, self.t, &self.params)
    }

    /// Block means of a partition in one pass: λ/λ_max into `lambda_out` and
    /// S_c into `coverage_out`, each block's sums scaled by `inv_count[b]`
    /// (one over the number of cells the caller averages over).
    pub fn fill_block_means(
        &self,
        partition: usize,
        inv_count: &[f32],
        lambda_out: &mut [f32],
        coverage_out: &mut [f32],
    ) {
        let sums = &self.partitions[partition];
        let t = f64::from(self.t);
        let growth = self.params.inv_horizon / self.params.lambda_max;
        let growing = sums.n_growing.iter().zip(&sums.sum_seen_at).zip(&sums.n_saturated);
        for ((lambda, inv), ((&n_growing, &sum_seen_at), &n_saturated)) in
            lambda_out.iter_mut().zip(inv_count).zip(growing)
        {
            *lambda = ((n_growing * t - sum_seen_at) * growth + n_saturated) as f32 * inv;
        }
        for ((coverage, inv), &sum) in coverage_out.iter_mut().zip(inv_count).zip(&sums.coverage) {
            *coverage = sum as f32 * inv;
        }
    }

    /// Σ S_c over the cells (free and obstacle) of block `block`. O(1).
    #[inline]
    pub fn coverage_block_sum(&self, partition: usize, block: usize) -> f64 {
        self.partitions[partition].coverage[block]
    }

    fn next_stamp(&mut self) {
        self.stamp_now = self.stamp_now.wrapping_add(1);
        if self.stamp_now == 0 {
            self.scratch.fill(0);
            self.stamp_now = 1;
        }
    }

    /// Steps since `c` was seen, as of step `t`, capped at the saturation age
    /// (0 for cells that never hold an intruder).
    #[inline]
    fn age_at(&self, c: usize, t: i32) -> u32 {
        (t - self.seen_at[c]).clamp(0, self.saturation_age) as u32
    }

    #[inline]
    fn lambda_at(&self, c: usize, t: i32) -> f64 {
        if self.kinds[c] == CellKind::Free { self.params.lambda_of_age(self.age_at(c, t)) } else { 0.0 }
    }

    /// The current step t (0 after reset).
    pub fn t(&self) -> u32 {
        self.t as u32
    }

    pub fn params(&self) -> InfoParams {
        self.params
    }

    pub fn n_cells(&self) -> usize {
        self.kinds.len()
    }

    pub fn kinds(&self) -> &[CellKind] {
        &self.kinds
    }

    /// λ of `cell` now; 0 for obstacles and padding. Panics if `cell` is out of range.
    pub fn lambda(&self, cell: usize) -> f64 {
        self.lambda_at(cell, self.t)
    }

    /// Writes a square observation window: for each of its `side` rows, the
    /// cells `top_left + row·stride ..+ side`, S_c into `coverage_out` and
    /// λ/λ_max into `lambda_out` (each `side²` long, row-major).
    ///
    /// Panics if the window reaches past the map; callers pad the map.
    #[inline]
    pub fn fill_window(
        &self,
        top_left: usize,
        stride: usize,
        side: usize,
        coverage_out: &mut [f32],
        lambda_out: &mut [f32],
    ) {
        let per_step = (self.params.inv_horizon / self.params.lambda_max) as f32;
        let t = self.t;
        let rows = coverage_out.chunks_exact_mut(side).zip(lambda_out.chunks_exact_mut(side));
        for (row, (coverage_row, lambda_row)) in rows.enumerate() {
            let start = top_left + row * stride;
            // Equal-length slices let the compiler drop bounds checks and vectorise.
            let coverage_in = &self.coverage_state[start..start + side];
            let seen_at = &self.seen_at[start..start + side];
            let lambda_row = &mut lambda_row[..side];
            let coverage_row = &mut coverage_row[..side];
            for k in 0..side {
                coverage_row[k] = coverage_in[k];
                lambda_row[k] = ((t - seen_at[k]) as f32 * per_step).clamp(0.0, 1.0);
            }
        }
    }

    /// The coverage state S_c of every cell (paper eq. 3): 0 never seen,
    /// 0.5 seen and free, 1 seen obstacle or padding.
    pub fn coverage_state(&self) -> &[f32] {
        &self.coverage_state
    }

    /// Whether `cell` has been seen in this episode (padding counts as seen).
    pub fn is_covered(&self, cell: usize) -> bool {
        self.coverage_state[cell] != 0.0
    }

    pub fn n_free(&self) -> u32 {
        self.n_free
    }

    /// Free cells seen at least once in this episode.
    pub fn n_covered(&self) -> u32 {
        self.n_covered
    }

    /// Covered free cells over free cells (0 on a map without free cells).
    pub fn coverage_rate(&self) -> f64 {
        if self.n_free == 0 { 0.0 } else { f64::from(self.n_covered) / f64::from(self.n_free) }
    }

    /// Σ λ over free cells, in f64. O(1), kept exact by [`InfoMap::expire`].
    pub fn lambda_total(&self) -> f64 {
        let growing = self.totals.n_growing * i64::from(self.t) - self.totals.sum_seen_at;
        growing as f64 * self.params.inv_horizon + self.totals.n_saturated as f64 * self.params.lambda_max
    }

    /// Σ e(λ) over free cells, in f64. O(cells).
    pub fn entropy_total(&self, entropy: crate::Entropy) -> f64 {
        self.free_cells().map(|c| entropy.value(self.lambda(c))).sum()
    }

    /// Mean over free cells of the steps since each was last seen (reset
    /// counts as seen at step 0). O(1).
    pub fn mean_idleness(&self) -> f64 {
        if self.n_free == 0 {
            return 0.0;
        }
        f64::from(self.t) - self.sum_last_seen as f64 / f64::from(self.n_free)
    }

    /// The largest idleness any free cell reached at any step 1..=t. O(cells).
    pub fn max_idleness(&self) -> u32 {
        if self.t < 1 {
            return 0;
        }
        let now = self
            .free_cells()
            .map(|c| {
                let last_seen = if self.is_covered(c) { self.seen_at[c] } else { 0 };
                (self.t - last_seen) as u32
            })
            .max()
            .unwrap_or(0);
        now.max(self.max_gap)
    }

    /// The step at which a free cell was last seen, `None` if never in this episode.
    pub fn last_seen(&self, cell: usize) -> Option<u32> {
        (self.kinds[cell] == CellKind::Free && self.is_covered(cell)).then(|| self.seen_at[cell] as u32)
    }

    /// Idleness of one free cell now: steps since it was last seen.
    pub fn idleness(&self, cell: usize) -> u32 {
        let last_seen = if self.is_covered(cell) { self.seen_at[cell] } else { 0 };
        (self.t - last_seen).max(0) as u32
    }

    fn free_cells(&self) -> impl Iterator<Item = usize> + '_ {
        self.kinds.iter().enumerate().filter(|(_, k)| **k == CellKind::Free).map(|(c, _)| c)
    }

    /// Heap bytes held by this map (state and scratch), for memory budgets.
    pub fn heap_bytes(&self) -> usize {
        self.kinds.capacity() * size_of::<CellKind>()
            + self.seen_at.capacity() * size_of::<i32>()
            + self.coverage_state.capacity() * size_of::<f32>()
            + self.scratch.capacity() * size_of::<u64>()
            + self.seen.capacity() * size_of::<SeenCell>()
            + (self.seen_cells.capacity() + self.entry_slot.capacity()) * size_of::<u32>()
            + self.gains.capacity() * size_of::<f64>()
            + self.partitions.iter().map(|p| p.n_growing.capacity() * 4 * size_of::<f64>()).sum::<usize>()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Entropy, EntropyReward};

    fn line(n: usize, horizon: u32) -> InfoMap {
        InfoMap::new(vec![CellKind::Free; n], InfoParams::new(horizon, 0.5).unwrap())
    }

    fn single(cells: &[&[u32]]) -> Footprints {
        let mut f = Footprints::default();
        for c in cells {
            f.push_agent(c);
        }
        f
    }

    #[test]
    fn lambda_follows_the_recursion() {
        let mut map = line(3, 4);
        let model = EntropyReward::default();
        let mut r = [0.0];
        map.observe_initial(&single(&[&[0]])).unwrap();
        assert_eq!(map.lambda(0), 0.0);
        assert_eq!(map.lambda(1), 0.5);
        let mut expected = 0.0f64;
        for _ in 0..4 {
            map.step(&single(&[&[2]]), &model, &mut r).unwrap();
            expected = (expected + 0.25).min(0.5);
            assert_eq!(map.lambda(0), expected);
            assert_eq!(map.lambda(2), 0.0);
        }
    }

    #[test]
    fn shared_cell_is_split_and_sums_to_team() {
        let mut map = line(4, 10);
        let model = EntropyReward { entropy: Entropy::SingleTerm };
        let mut r = [0.0; 2];
        let gain = map.step(&single(&[&[0, 1], &[1, 2]]), &model, &mut r).unwrap();
        let e = Entropy::SingleTerm.value(0.5);
        assert_eq!(r[0], e + e / 2.0);
        assert_eq!(r[1], e / 2.0 + e);
        assert_eq!(gain.team_reward, 3.0 * e);
        assert!((r[0] + r[1] - gain.team_reward).abs() < 1e-15);
        assert_eq!(gain.n_seen, 3);
        assert_eq!(gain.newly_covered, 3);
    }

    #[test]
    fn idleness_counts_reset_as_seen() {
        let mut map = line(2, 100);
        let model = EntropyReward::default();
        let mut r = [0.0];
        map.observe_initial(&single(&[&[0]])).unwrap();
        for _ in 0..3 {
            map.step(&single(&[&[0]]), &model, &mut r).unwrap();
        }
        // Cell 0 always seen (idleness 0), cell 1 never (idleness t).
        assert_eq!(map.mean_idleness(), 1.5);
        assert_eq!(map.max_idleness(), 3);
        map.step(&single(&[&[1]]), &model, &mut r).unwrap();
        assert_eq!(map.max_idleness(), 3);
        assert_eq!(map.idleness(0), 1);
    }

    #[test]
    fn bad_cell_leaves_state_unchanged() {
        let mut map = line(2, 10);
        let err = map.step(&single(&[&[5]]), &EntropyReward::default(), &mut [0.0]).unwrap_err();
        assert_eq!(err, InfoError::CellOutOfRange { cell: 5, n_cells: 2 });
        assert_eq!(map.t(), 0);
    }

    #[test]
    fn params_are_validated() {
        assert!(InfoParams::new(0, 0.5).is_err());
        assert!(InfoParams::new(10, 0.0).is_err());
        assert!(InfoParams::new(10, f64::NAN).is_err());
        assert!(InfoParams::new(10, 1.0).is_ok());
    }
}
