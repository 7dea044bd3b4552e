//! The world shared by environments: a map with its configuration and
//! everything derived from them once.

use entropy_reward::CellKind;

use crate::observation::BlockLayout;
use crate::sensor::FootprintTable;
use crate::{EnvConfig, EnvError, Grid, ObsLayout};

/// A map with its configuration and everything derived from them once:
/// sensor footprints from every cell and the padded cell layout. Shared,
/// read-only, by every environment on that map.
#[derive(Debug)]
pub struct World {
    pub(crate) grid: Grid,
    pub(crate) config: EnvConfig,
    /// Padding around the map in the information map's layout, so that an
    /// observation window never needs bounds checks.
    pub(crate) pad: usize,
    pub(crate) stride: usize,
    pub(crate) info_kinds: Vec<CellKind>,
    pub(crate) footprints: FootprintTable,
    /// `pooling[0]` at the state's block size; `pooling[obs_pool]` for the
    /// observation's global map (the same entry when the sizes agree).
    pub(crate) pooling: Vec<BlockLayout>,
    pub(crate) obs_pool: usize,
    /// Information-map index of every map cell (saves a division per lookup).
    pub(crate) info_of_cell: Vec<u32>,
}

impl World {
    /// The world of `grid` under `config`, validated; footprints and layout computed once.
    pub fn new(grid: Grid, config: EnvConfig) -> Result<World, EnvError> {
        config.validate()?;
        let pad = if config.observation.window { config.observation.window_radius as usize } else { 0 };
        let stride = grid.width() + 2 * pad;
        let padded_h = grid.height() + 2 * pad;
        let mut info_kinds = vec![CellKind::Outside; stride * padded_h];
        for row in 0..grid.height() {
            for col in 0..grid.width() {
                info_kinds[(row + pad) * stride + col + pad] =
                    if grid.is_free(row, col) { CellKind::Free } else { CellKind::Obstacle };
            }
        }
        let footprints = FootprintTable::new(&grid, config.sensor_radius, config.occlusion, |r, c| {
            ((r + pad) * stride + c + pad) as u32
        });
        let n_info = info_kinds.len();
        let index = |r: usize, c: usize| (r + pad) * stride + c + pad;
        let (h, w) = (grid.height(), grid.width());
        let state_pool = config.state.pool as usize;
        let global_pool = config.observation.global_pool as usize;
        let universal = config.observation.is_universal();
        let resolution = config.observation.resolution as usize;
        let mut pooling = if universal {
            // One partition for the observation's global maps and the state alike.
            vec![BlockLayout::adaptive(resolution, h, w, n_info, index)]
        } else {
            vec![BlockLayout::new(state_pool, h, w, n_info, index)]
        };
        let obs_pool = if universal || global_pool == state_pool {
            0
        } else {
            pooling.push(BlockLayout::new(global_pool, h, w, n_info, index));
            1
        };
        let info_of_cell = (0..grid.n_cells() as u32)
            .map(|cell| {
                let (r, c) = grid.position(cell);
                index(r, c) as u32
            })
            .collect();
        Ok(World { grid, config, pad, stride, info_kinds, footprints, pooling, obs_pool, info_of_cell })
    }

    /// The map.
    pub fn grid(&self) -> &Grid {
        &self.grid
    }

    /// The configuration.
    pub fn config(&self) -> &EnvConfig {
        &self.config
    }

    /// The cells an agent at (row, col) sees, as (row, col), in row-major order.
    pub fn footprint(&self, row: usize, col: usize) -> Vec<(usize, usize)> {
        let cell = (row * self.grid.width() + col) as u32;
        self.footprints.get(cell).iter().map(|&i| self.map_position(i as usize)).collect()
    }

    /// The information-map index of map cell `cell` (`row * width + col`),
    /// for reading λ through [`Env::info`].
    #[inline]
    pub fn info_index(&self, cell: u32) -> usize {
        self.info_of_cell[cell as usize] as usize
    }

    /// The sensor footprint from map cell `cell`, as information-map indices
    /// (empty on obstacles). No allocation: planners call it per candidate move.
    #[inline]
    pub fn footprint_indices(&self, cell: u32) -> &[u32] {
        self.footprints.get(cell)
    }

    fn map_position(&self, info_index: usize) -> (usize, usize) {
        (info_index / self.stride - self.pad, info_index % self.stride - self.pad)
    }

    /// Floats of one agent's observation for a team of `n_agents`.
    pub fn obs_len(&self, n_agents: usize) -> usize {
        self.obs_layout(n_agents).len()
    }

    /// Where each part of an agent's observation lies, for a team of `n_agents`.
    pub fn obs_layout(&self, n_agents: usize) -> ObsLayout {
        ObsLayout::new(&self.config.observation, self.grid.height(), self.grid.width(), n_agents)
    }

    /// Floats of the global state for a team of `n_agents`.
    pub fn state_len(&self, n_agents: usize) -> usize {
        if self.config.observation.is_universal() {
            3 * self.pooling[0].n_blocks()
        } else {
            2 * self.pooling[0].n_blocks() + 2 * n_agents
        }
    }

    /// About the heap bytes one environment of `n_agents` on this world
    /// takes (see [`Env::heap_bytes`]), to estimate before building many.
    pub fn env_bytes(&self, n_agents: usize) -> usize {
        let cells = self.info_kinds.len();
        let blocks: usize = self.pooling.iter().map(BlockLayout::n_blocks).sum();
        // Per information-map cell: kind, step last seen, S_c, union slot, saturation links.
        cells * (1 + 4 + 4 + 4 + 8) + blocks * 48 + n_agents * (self.footprints.max_len() * 8 + 64) + 4096
    }

    /// Bytes of the derived tables (footprints, layout), shared by all environments.
    pub fn heap_bytes(&self) -> usize {
        self.footprints.heap_bytes()
            + self.info_kinds.capacity() * size_of::<CellKind>()
            + self.pooling.iter().map(|p| p.n_blocks() * 8 + self.info_kinds.len() * 4).sum::<usize>()
            + self.info_of_cell.capacity() * size_of::<u32>()
    }
}
