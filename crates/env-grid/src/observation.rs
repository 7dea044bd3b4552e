//! Per-agent observations and the global state (SPEC §3, §7).
//!
//! # Observation layout
//!
//! One f32 vector per agent, parts in this order (each can be switched off in
//! [`ObsConfig`]; the offsets are in [`ObsLayout`]):
//!
//! | part | length | values |
//! | --- | --- | --- |
//! | window S_c | (2w+1)² | coverage state around the agent, row-major from the top-left; outside the map reads 1 (as an obstacle) |
//! | window λ | (2w+1)² | λ/λ_max around the agent; 0 outside the map and on obstacles |
//! | global λ | ⌈H/k⌉·⌈W/k⌉ | λ/λ_max average-pooled over k×k blocks (edge blocks over their cells in the map), row-major |
//! | own position | 2 | row/H, col/W |
//! | other agents | 2(N−1) | (row_j − row)/H, (col_j − col)/W for every other agent j, in index order |
//! | last action | 9 | one-hot of the agent's previous action; zeros at t = 0 |
//! | agent id | N | one-hot of the agent's index |
//!
//! With the defaults (w = 5, k = 5) on a 50×50 map with 6 agents that is
//! 121 + 121 + 100 + 2 + 10 + 9 + 6 = 369 floats.
//!
//! # Global state layout
//!
//! [pooled S_c (⌈H/k⌉·⌈W/k⌉) | pooled λ/λ_max (same) | row/H, col/W of every agent],
//! with k = `state.pool`; k = 1 is the full 2·H·W + 2N state.
//!
//! # The universal layout (`observation.layout = "universal"`)
//!
//! An observation and a state whose lengths depend neither on the map nor
//! on the team size, so one network can act on any map with any number of
//! agents. Nothing in it is indexed by agent (no id, no list of the others);
//! the teammates are channels of the window and a pooled map instead. The
//! global maps are average-pooled to a fixed R × R (`observation.resolution`,
//! default 8) with adaptive blocks (SPEC §15): block row i spans map rows
//! ⌊i·H/R⌋ ..< ⌊(i+1)·H/R⌋ and block column j columns ⌊j·W/R⌋ ..< ⌊(j+1)·W/R⌋,
//! so blocks differ by at most one row or column and a map narrower than R
//! leaves some blocks empty (they read 0).
//!
//! | part | length | values |
//! | --- | --- | --- |
//! | window S_c | (2w+1)² | as above |
//! | window λ | (2w+1)² | as above |
//! | window teammates | (2w+1)² | how many other agents stand on each window cell |
//! | global λ | R² | λ/λ_max, block means over the block's cells |
//! | global S_c | R² | S_c, block means |
//! | global team | R² | the share of the team (this agent included) in each block |
//! | own position | 2 | row/H, col/W |
//! | last action | 9 | as above |
//! | move gains | 2 · 9 | per action (in `Action::ALL` order), only with `move_gains`: the entropy e(λ)/e(λ_max) of the free cells the footprint from the move's cell sees, over the footprint's (2r+1)² cells, then the share of those cells never seen; 0 for an unavailable action |
//!
//! With w = 5 and R = 8 that is 3·121 + 3·64 + 2 + 9 = 566 floats on every
//! map and for every N (584 with `move_gains`). The move gains are the
//! one-step values greedy ranks moves by (its claims by teammates, its
//! frontier search and its bonuses left out): the window holds them too,
//! but as λ, which the network would have to turn into entropy over the
//! right 3 × 3 blocks itself. Measured (`docs/GENERALISATION.md`'s
//! ablation): they speed learning up (+2.2 % of greedy's reward at 100K
//! steps) but add nothing at the benchmark's 400K, so they are off unless
//! set. `global_map` and `window` switch the three global and the three
//! window parts; `other_positions` and `agent_id` do not apply (they are
//! sized by N). The three global parts are the same for every agent of a
//! step.
//!
//! The universal state is [global S_c (R²) | global λ (R²) | global team
//! (R²)], 3·R² floats; `state.pool` does not apply.

use std::ops::Range;

use entropy_reward::{Blocks, InfoMap};
use serde::{Deserialize, Serialize};

use crate::N_ACTIONS;

/// How an observation and the state are laid out.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ObsKind {
    /// The paper's: sized by the map (pooled k × k blocks) and by N (the
    /// other agents' positions, the agent id, every agent in the state).
    #[default]
    Paper,
    /// The same length on every map and for every team size (module docs).
    Universal,
}

impl ObsKind {
    fn is_paper(&self) -> bool {
        *self == ObsKind::Paper
    }
}

fn is_default_resolution(r: &u32) -> bool {
    *r == DEFAULT_RESOLUTION
}

/// The universal layout's pooled side R unless configured.
pub const DEFAULT_RESOLUTION: u32 = 8;

/// Which parts an observation has and how large they are.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ObsConfig {
    /// The layout; the paper's unless set (and then not written, so every
    /// config written before the universal layout reads back the same).
    #[serde(skip_serializing_if = "ObsKind::is_paper")]
    pub layout: ObsKind,
    /// Side R of the universal layout's pooled maps.
    #[serde(skip_serializing_if = "is_default_resolution")]
    pub resolution: u32,
    /// Radius w of the egocentric window, (2w+1)×(2w+1) cells.
    pub window_radius: u32,
    /// Block size k of the pooled global λ map.
    pub global_pool: u32,
    /// The local window of coverage and λ.
    pub window: bool,
    /// The pooled global λ map.
    pub global_map: bool,
    /// The agent's own position.
    pub own_position: bool,
    /// The other agents' positions.
    pub other_positions: bool,
    /// The agent's last action (one-hot).
    pub last_action: bool,
    /// The agent's id (one-hot).
    pub agent_id: bool,
    /// Universal layout: each move's footprint gain and never-seen share
    /// (off unless set, and then not written, so configs written before
    /// read back the same).
    #[serde(skip_serializing_if = "is_false")]
    pub move_gains: bool,
}

// Not config's `is_default`: config imports this module, and no two
// source files import each other (`scripts/module-cycles.py`).
fn is_false(b: &bool) -> bool {
    !*b
}

impl Default for ObsConfig {
    fn default() -> Self {
        ObsConfig {
            layout: ObsKind::Paper,
            resolution: DEFAULT_RESOLUTION,
            window_radius: 5,
            global_pool: 5,
            window: true,
            global_map: true,
            own_position: true,
            other_positions: true,
            last_action: true,
            agent_id: true,
            move_gains: false,
        }
    }
}

impl ObsConfig {
    /// The keys that switch an observation's parts on and off, for messages.
    pub const PART_KEYS: &'static str = "observation.window, observation.global_map, observation.own_position, observation.other_positions, observation.last_action and observation.agent_id";

    /// Whether any part is switched on (an observation of length 0 gives an
    /// agent network without inputs).
    pub fn any_part(&self) -> bool {
        let sized_by_n = self.layout == ObsKind::Paper && (self.other_positions || self.agent_id);
        self.window || self.global_map || self.own_position || self.last_action || sized_by_n
    }

    /// Whether observations and state have the same length on every map and for every N.
    pub fn is_universal(&self) -> bool {
        self.layout == ObsKind::Universal
    }
}

/// Where each part of an observation lies; empty ranges for parts switched off.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ObsLayout {
    /// Where the window's coverage values lie in the observation.
    pub window_coverage: Range<usize>,
    /// Where the window's λ values lie.
    pub window_lambda: Range<usize>,
    /// Where the pooled global λ map lies.
    pub global_lambda: Range<usize>,
    /// Where the own position lies.
    pub own_position: Range<usize>,
    /// Where the other agents' positions lie.
    pub other_positions: Range<usize>,
    /// Where the last action lies.
    pub last_action: Range<usize>,
    /// Where the agent id lies.
    pub agent_id: Range<usize>,
    /// Universal layout with `move_gains`: each action's footprint gain,
    /// then its never-seen share.
    pub move_gains: Range<usize>,
    /// Universal layout: where the window's teammate counts lie.
    pub window_teammates: Range<usize>,
    /// Universal layout: where the pooled global S_c map lies.
    pub global_coverage: Range<usize>,
    /// Universal layout: where the pooled map of the team lies.
    pub global_team: Range<usize>,
    /// Side 2w+1 of the window.
    pub window_side: usize,
    len: usize,
}

impl ObsLayout {
    /// The layout of `config` on a `height × width` map with `n_agents` agents.
    pub fn new(config: &ObsConfig, height: usize, width: usize, n_agents: usize) -> Self {
        let side = 2 * config.window_radius as usize + 1;
        let universal = config.is_universal();
        let pooled = if universal {
            (config.resolution as usize).pow(2)
        } else {
            let pool = config.global_pool.max(1) as usize;
            height.div_ceil(pool) * width.div_ceil(pool)
        };
        let mut at = 0;
        let mut part = |on: bool, len: usize| {
            let start = at;
            if on {
                at += len;
            }
            start..at
        };
        let window_coverage = part(config.window, side * side);
        let window_lambda = part(config.window, side * side);
        let window_teammates = part(universal && config.window, side * side);
        let global_lambda = part(config.global_map, pooled);
        let global_coverage = part(universal && config.global_map, pooled);
        let global_team = part(universal && config.global_map, pooled);
        let own_position = part(config.own_position, 2);
        let other_positions = part(!universal && config.other_positions, 2 * (n_agents - 1));
        let last_action = part(config.last_action, N_ACTIONS);
        let agent_id = part(!universal && config.agent_id, n_agents);
        let move_gains = part(universal && config.move_gains, 2 * N_ACTIONS);
        ObsLayout {
            window_coverage,
            window_lambda,
            global_lambda,
            own_position,
            other_positions,
            last_action,
            agent_id,
            move_gains,
            window_teammates,
            global_coverage,
            global_team,
            window_side: side,
            len: at,
        }
    }

    /// The columns every agent of a step sees alike: the pooled global maps
    /// (contiguous in both layouts).
    pub fn shared(&self) -> Range<usize> {
        let end = [&self.global_lambda, &self.global_coverage, &self.global_team]
            .iter()
            .filter(|r| !r.is_empty())
            .map(|r| r.end)
            .max()
            .unwrap_or(self.global_lambda.end);
        self.global_lambda.start..end.max(self.global_lambda.start)
    }

    /// The columns of an agent's own features: everything but the shared
    /// block, as the part before it and the part after it. What a mixer
    /// that weighs each agent by its own situation reads.
    pub fn own(&self) -> [Range<usize>; 2] {
        let shared = self.shared();
        [0..shared.start, shared.end..self.len]
    }

    /// Floats per agent observation.
    pub fn len(&self) -> usize {
        self.len
    }

    /// Whether the observation holds nothing.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }
}

/// The k×k blocks of one pooling size over the information map's padded
/// layout, shared by every environment of a world.
#[derive(Debug, Clone)]
pub(crate) struct BlockLayout {
    pub(crate) blocks: Blocks,
    /// 1 / cells of the block inside the map (edge blocks are smaller).
    inv_count: Vec<f32>,
    /// The block of every map cell (`row * width + col`).
    pub(crate) cell_block: Vec<u32>,
}

impl BlockLayout {
    /// `info_index(row, col)` is the information map's index of a map cell;
    /// `n_info_cells` the size of that map.
    pub(crate) fn new(
        pool: usize,
        height: usize,
        width: usize,
        n_info_cells: usize,
        info_index: impl Fn(usize, usize) -> usize,
    ) -> Self {
        let (bh, bw) = (height.div_ceil(pool), width.div_ceil(pool));
        Self::of_blocks(bh * bw, height, width, n_info_cells, info_index, |row, col| {
            (row / pool) * bw + col / pool
        })
    }

    /// R × R adaptive blocks (SPEC §15): block row i spans map rows
    /// ⌊i·H/R⌋ ..< ⌊(i+1)·H/R⌋, and columns alike; a block without cells (a
    /// map narrower than R) reads 0.
    pub(crate) fn adaptive(
        side: usize,
        height: usize,
        width: usize,
        n_info_cells: usize,
        info_index: impl Fn(usize, usize) -> usize,
    ) -> Self {
        let spans = |len: usize| -> Vec<usize> {
            let mut block = vec![0; len];
            for i in 0..side {
                for b in &mut block[i * len / side..(i + 1) * len / side] {
                    *b = i;
                }
            }
            block
        };
        let (rows, cols) = (spans(height), spans(width));
        Self::of_blocks(side * side, height, width, n_info_cells, info_index, |row, col| {
            rows[row] * side + cols[col]
        })
    }

    /// The partition that puts map cell (row, col) in block `block(row, col)`.
    fn of_blocks(
        n_blocks: usize,
        height: usize,
        width: usize,
        n_info_cells: usize,
        info_index: impl Fn(usize, usize) -> usize,
        block: impl Fn(usize, usize) -> usize,
    ) -> Self {
        let mut block_of = vec![Blocks::NONE; n_info_cells];
        let mut cell_block = vec![0u32; height * width];
        let mut count = vec![0u32; n_blocks];
        for row in 0..height {
            for col in 0..width {
                let b = block(row, col);
                block_of[info_index(row, col)] = b as u32;
                cell_block[row * width + col] = b as u32;
                count[b] += 1;
            }
        }
        let blocks = Blocks::new(block_of.into(), n_blocks).expect("every block index is below n_blocks");
        // An empty block (a map narrower than the adaptive side) reads 0.
        let inv_count = count.iter().map(|&n| if n == 0 { 0.0 } else { 1.0 / n as f32 }).collect();
        BlockLayout { blocks, inv_count, cell_block }
    }

    pub(crate) fn n_blocks(&self) -> usize {
        self.inv_count.len()
    }
}

/// Block means of S_c and λ/λ_max at one pooling size, refreshed every step
/// from the information map's running block sums.
#[derive(Debug, Clone)]
pub(crate) struct PooledMeans {
    pub(crate) coverage: Vec<f32>,
    pub(crate) lambda: Vec<f32>,
}

impl PooledMeans {
    pub(crate) fn new(n_blocks: usize) -> Self {
        PooledMeans { coverage: vec![0.0; n_blocks], lambda: vec![0.0; n_blocks] }
    }

    /// Reads partition `partition` of `info`, laid out as `layout`.
    pub(crate) fn refresh(&mut self, info: &InfoMap, partition: usize, layout: &BlockLayout) {
        info.fill_block_means(partition, &layout.inv_count, &mut self.lambda, &mut self.coverage);
    }

    pub(crate) fn heap_bytes(&self) -> usize {
        (self.coverage.capacity() + self.lambda.capacity()) * size_of::<f32>()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_layout_is_369_on_map2_with_6_agents() {
        let layout = ObsLayout::new(&ObsConfig::default(), 50, 50, 6);
        assert_eq!(layout.len(), 369);
        assert_eq!(layout.window_lambda, 121..242);
        assert_eq!(layout.global_lambda, 242..342);
        assert_eq!(layout.agent_id, 363..369);
    }

    #[test]
    fn the_universal_layout_has_one_length_on_every_map_and_for_every_team() {
        let config = ObsConfig { layout: ObsKind::Universal, ..ObsConfig::default() };
        let lengths: Vec<usize> = [(50, 50, 6), (24, 128, 2), (7, 3, 1), (100, 61, 32)]
            .into_iter()
            .map(|(h, w, n)| ObsLayout::new(&config, h, w, n).len())
            .collect();
        assert_eq!(lengths, vec![566; 4]);
        let layout = ObsLayout::new(&config, 50, 50, 6);
        assert_eq!(layout.shared(), 363..555);
        assert!(layout.agent_id.is_empty() && layout.other_positions.is_empty());
        assert_eq!(ObsLayout::new(&ObsConfig::default(), 50, 50, 6).shared(), 242..342);
    }

    #[test]
    fn adaptive_blocks_cover_the_map_and_leave_blocks_past_a_narrow_map_empty() {
        use entropy_reward::{CellKind, InfoParams};
        // A 2×5 map pooled to 4×4: row edges 0, 0, 1, 1, 2 put the rows in block
        // rows 1 and 3; column edges 0, 1, 2, 3, 5 the columns in 0, 1, 2, 3, 3.
        let mut info = InfoMap::new(vec![CellKind::Free; 10], InfoParams::new(10, 0.5).unwrap());
        let layout = BlockLayout::adaptive(4, 2, 5, 10, |r, c| r * 5 + c);
        let partition = info.add_blocks(layout.blocks.clone());
        let mut means = PooledMeans::new(layout.n_blocks());
        means.refresh(&info, partition, &layout);
        let filled: Vec<usize> = (0..16).filter(|&b| means.lambda[b] > 0.0).collect();
        assert_eq!(filled, vec![4, 5, 6, 7, 12, 13, 14, 15]);
        assert!(means.lambda.iter().all(|&l| l == 0.0 || l == 1.0));
        assert_eq!(layout.cell_block[4], 7, "(0, 4) is in block row 1, column 3");
    }

    #[test]
    fn parts_switch_off() {
        let config = ObsConfig { window: false, global_map: false, ..ObsConfig::default() };
        let layout = ObsLayout::new(&config, 7, 9, 1);
        assert_eq!(layout.len(), 2 + 9 + 1);
        assert!(layout.other_positions.is_empty());
    }

    #[test]
    fn edge_blocks_average_over_their_cells() {
        use entropy_reward::{CellKind, InfoParams};
        // A 3×3 map with one obstacle at (0, 0), pooled 2×2: blocks of 4, 2, 2, 1 cells.
        let mut kinds = vec![CellKind::Free; 9];
        kinds[0] = CellKind::Obstacle;
        let mut info = InfoMap::new(kinds, InfoParams::new(10, 0.5).unwrap());
        let layout = BlockLayout::new(2, 3, 3, 9, |r, c| r * 3 + c);
        let partition = info.add_blocks(layout.blocks.clone());
        let mut means = PooledMeans::new(layout.n_blocks());
        means.refresh(&info, partition, &layout);
        assert_eq!(means.lambda, vec![0.75, 1.0, 1.0, 1.0]);
        assert_eq!(means.coverage, vec![0.0; 4]);
    }
}
