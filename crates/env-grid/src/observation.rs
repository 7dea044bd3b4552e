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

use std::ops::Range;

use entropy_reward::{Blocks, InfoMap};
use serde::{Deserialize, Serialize};

use crate::N_ACTIONS;

/// Which parts an observation has and how large they are.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ObsConfig {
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
}

impl Default for ObsConfig {
    fn default() -> Self {
        ObsConfig {
            window_radius: 5,
            global_pool: 5,
            window: true,
            global_map: true,
            own_position: true,
            other_positions: true,
            last_action: true,
            agent_id: true,
        }
    }
}

impl ObsConfig {
    /// The keys that switch an observation's parts on and off, for messages.
    pub const PART_KEYS: &'static str = "observation.window, observation.global_map, observation.own_position, observation.other_positions, observation.last_action and observation.agent_id";

    /// Whether any part is switched on (an observation of length 0 gives an
    /// agent network without inputs).
    pub fn any_part(&self) -> bool {
        self.window
            || self.global_map
            || self.own_position
            || self.other_positions
            || self.last_action
            || self.agent_id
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
    /// Side 2w+1 of the window.
    pub window_side: usize,
    len: usize,
}

impl ObsLayout {
    /// The layout of `config` on a `height × width` map with `n_agents` agents.
    pub fn new(config: &ObsConfig, height: usize, width: usize, n_agents: usize) -> Self {
        let side = 2 * config.window_radius as usize + 1;
        let pool = config.global_pool.max(1) as usize;
        let pooled = height.div_ceil(pool) * width.div_ceil(pool);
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
        let global_lambda = part(config.global_map, pooled);
        let own_position = part(config.own_position, 2);
        let other_positions = part(config.other_positions, 2 * (n_agents - 1));
        let last_action = part(config.last_action, N_ACTIONS);
        let agent_id = part(config.agent_id, n_agents);
        ObsLayout {
            window_coverage,
            window_lambda,
            global_lambda,
            own_position,
            other_positions,
            last_action,
            agent_id,
            window_side: side,
            len: at,
        }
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
        let mut block_of = vec![Blocks::NONE; n_info_cells];
        let mut count = vec![0u32; bh * bw];
        for row in 0..height {
            for col in 0..width {
                let b = (row / pool) * bw + col / pool;
                block_of[info_index(row, col)] = b as u32;
                count[b] += 1;
            }
        }
        let blocks = Blocks::new(block_of.into(), bh * bw).expect("every block index is below bh * bw");
        let inv_count = count.iter().map(|&n| 1.0 / n as f32).collect();
        BlockLayout { blocks, inv_count }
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
