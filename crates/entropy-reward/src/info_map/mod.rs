//! [`InfoMap`]: λ, the coverage state and idleness of every cell, stepped by
//! footprints, with the running sums that make Σλ and pooled maps O(1).
//! `observe` holds the three passes of a look, `expiry` the lists that say
//! which cells saturate at the end of each step.

mod expiry;
mod observe;

use crate::blocks::{BlockSums, TotalSums};
use crate::{Blocks, InfoParams, SeenCell};
use expiry::SeenLists;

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
    /// The growing cells by the step they were last seen.
    seen_lists: SeenLists,
    // Scratch reused every step so that stepping never allocates.
    /// Per cell: its slot in the union of the step being observed, or
    /// `NO_SLOT`; reset for the union's cells once the step is applied.
    union_slot: Vec<u32>,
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
            seen_lists: SeenLists::new(n, params.saturation_age()),
            union_slot: vec![NO_SLOT; n],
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
        self.seen_lists.clear();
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
            sums.clear();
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
        let growth = self.params.inv_horizon / self.params.lambda_max();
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

    /// The parameters λ grows and is capped by.
    pub fn params(&self) -> InfoParams {
        self.params
    }

    /// Cells of the padded layout (free, obstacle and border alike).
    pub fn n_cells(&self) -> usize {
        self.kinds.len()
    }

    /// What each cell of the layout is.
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
        let per_step = (self.params.inv_horizon / self.params.lambda_max()) as f32;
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

    /// Free cells of the map.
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
        growing as f64 * self.params.inv_horizon + self.totals.n_saturated as f64 * self.params.lambda_max()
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
            + self.union_slot.capacity() * size_of::<u32>()
            + self.seen.capacity() * size_of::<SeenCell>()
            + (self.seen_cells.capacity() + self.entry_slot.capacity()) * size_of::<u32>()
            + self.gains.capacity() * size_of::<f64>()
            + self.partitions.iter().map(BlockSums::heap_bytes).sum::<usize>()
            + self.seen_lists.heap_bytes()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Entropy, EntropyReward};
    use crate::{Footprints, InfoError};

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
}
