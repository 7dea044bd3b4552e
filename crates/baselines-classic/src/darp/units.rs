//! The units an STC cycle visits ([`Tiling`]) and their 2×2 groups, the
//! cells DARP divides ([`MegaGrid`]).

use std::collections::VecDeque;

use env_grid::{Grid, World};

/// How a map is tiled into the units an STC cycle visits: map cells
/// (`darp-cell`, unit 1) or sensing blocks of (2r+1)×(2r+1) cells (`darp`,
/// SPEC §14), each visited at its viewpoint.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Tiling {
    /// Cells per side of a unit.
    pub unit: usize,
    /// Units per column and per row (blocks cut by the map's border count).
    pub height: usize,
    /// Units per row.
    pub width: usize,
    /// Cells the unit grid is shifted up and left by (the first row and
    /// column of units may be cut short).
    pub offset: (usize, usize),
    /// Per unit, row-major: the free cell from which every free cell of the
    /// unit is seen (the cell itself for unit 1), if there is one.
    pub viewpoints: Vec<Option<u32>>,
}

impl Tiling {
    /// Every map cell a unit; free cells are their own viewpoints.
    pub fn cells(grid: &Grid) -> Tiling {
        let viewpoints = (0..grid.n_cells() as u32)
            .map(|c| {
                let (row, col) = grid.position(c);
                grid.is_free(row, col).then_some(c)
            })
            .collect();
        Tiling { unit: 1, height: grid.height(), width: grid.width(), offset: (0, 0), viewpoints }
    }

    /// (2r+1)×(2r+1) sensing blocks. A block's viewpoint is its centre
    /// when the centre's footprint sees every free cell of the block (any
    /// fully free block, for the square sensor), else the free cell of the
    /// block nearest the centre that does; a block with no such cell (a
    /// one-cell wall through its middle, say) has none, and its free cells
    /// are left to the planner's detours. Of the (2r+1)² ways to lay the
    /// blocks over the map (the offset of the first block row and column),
    /// the one that leaves the most free cells inside usable groups wins
    /// (ties: the smallest offset), so walls fall on block edges where they can.
    pub fn blocks(world: &World) -> Tiling {
        let unit = 2 * world.config().sensor_radius as usize + 1;
        let mut best: Option<(usize, Tiling)> = None;
        for row_offset in 0..2 * unit {
            for col_offset in 0..2 * unit {
                let tiling = Tiling::blocks_at(world, (row_offset, col_offset));
                let covered = MegaGrid::new(&tiling, world.grid()).covered_free_cells(world.grid());
                if best.as_ref().is_none_or(|(b, _)| covered > *b) {
                    best = Some((covered, tiling));
                }
            }
        }
        best.map(|(_, t)| t).unwrap_or_else(|| Tiling::blocks_at(world, (0, 0)))
    }

    /// [`blocks`](Self::blocks) laid with the first full block starting at
    /// `offset` (row, col) cells: unit (ur, uc) covers rows
    /// `ur·unit − offset.0 ..` of the map (cut by the border).
    pub fn blocks_at(world: &World, offset: (usize, usize)) -> Tiling {
        let grid = world.grid();
        let unit = 2 * world.config().sensor_radius as usize + 1;
        let (height, width) =
            ((grid.height() + offset.0).div_ceil(unit), (grid.width() + offset.1).div_ceil(unit));
        let mut viewpoints = Vec::with_capacity(height * width);
        let span = |index: usize, shift: usize, limit: usize| {
            (index * unit).saturating_sub(shift)..((index + 1) * unit).saturating_sub(shift).min(limit)
        };
        for br in 0..height {
            for bc in 0..width {
                let (rows, cols) = (span(br, offset.0, grid.height()), span(bc, offset.1, grid.width()));
                let free: Vec<(usize, usize)> = rows
                    .clone()
                    .flat_map(|r| cols.clone().map(move |c| (r, c)))
                    .filter(|&(r, c)| grid.is_free(r, c))
                    .collect();
                let centre = (
                    (br * unit + unit / 2).saturating_sub(offset.0),
                    (bc * unit + unit / 2).saturating_sub(offset.1),
                );
                let mut candidates = free.clone();
                candidates.sort_by_key(|&(r, c)| (r.abs_diff(centre.0).max(c.abs_diff(centre.1)), r, c));
                let viewpoint = candidates.into_iter().find(|&(r, c)| {
                    let seen = world.footprint(r, c);
                    free.iter().all(|cell| seen.contains(cell))
                });
                viewpoints.push(viewpoint.map(|(r, c)| (r * grid.width() + c) as u32));
            }
        }
        Tiling { unit, height, width, offset, viewpoints }
    }

    /// Whether the viewpoints of units `a` and `b` (indices into the unit
    /// grid) are joined by a walk of at most `unit + 1` legal moves: the
    /// straight line of a fully free pair of blocks, or a step around a
    /// corner, but not a way round a wall.
    pub fn direct(&self, grid: &Grid, a: usize, b: usize) -> bool {
        let (Some(from), Some(to)) = (self.viewpoints[a], self.viewpoints[b]) else { return false };
        within_moves(grid, from, to, self.unit + 1)
    }

    /// The viewpoint of unit (row, col) of the unit grid.
    pub fn viewpoint(&self, row: usize, col: usize) -> Option<u32> {
        self.viewpoints[row * self.width + col]
    }
}

/// 2×2 groups of units, the cells DARP divides (each group is four units
/// of the tiling).
#[derive(Debug, Clone)]
pub struct MegaGrid {
    /// Groups per column.
    pub height: usize,
    /// Groups per row.
    pub width: usize,
    /// Cells per side of a unit (a group is 2·unit cells wide).
    pub unit: usize,
    /// The tiling's offset.
    pub offset: (usize, usize),
    /// Per group: whether it belongs to the component DARP divides (all four
    /// units have viewpoints, and it is in the largest such component).
    pub usable: Vec<bool>,
    /// Per group: the viewpoint of its top-left unit (where distances are measured from).
    pub(super) anchors: Vec<u32>,
    /// Per group: which of its sides (up, right, down, left) lead to a neighbour.
    pub(super) open: Vec<[bool; 4]>,
}

impl MegaGrid {
    /// The groups of `tiling` on `grid`. A group is usable when its four
    /// units have viewpoints joined in a ring of direct moves (see
    /// [`Tiling::direct`]); two usable groups are neighbours when both unit
    /// pairs facing each other are direct, so no spanning-tree edge and no
    /// region crosses a wall. DARP divides the largest component.
    pub fn new(tiling: &Tiling, grid: &Grid) -> MegaGrid {
        let (height, width) = (tiling.height / 2, tiling.width / 2);
        let unit = |r: usize, c: usize, dr: usize, dc: usize| (2 * r + dr) * tiling.width + 2 * c + dc;
        let direct = |a: usize, b: usize| tiling.direct(grid, a, b);
        let mut whole = vec![false; height * width];
        let mut anchors = vec![0u32; height * width];
        for r in 0..height {
            for c in 0..width {
                let [tl, tr, bl, br] = [(0, 0), (0, 1), (1, 0), (1, 1)].map(|(dr, dc)| unit(r, c, dr, dc));
                whole[r * width + c] = direct(tl, tr) && direct(tr, br) && direct(br, bl) && direct(bl, tl);
                anchors[r * width + c] = tiling.viewpoints[tl].unwrap_or(0);
            }
        }
        // Open sides, [up, right, down, left], between whole groups.
        let mut open = vec![[false; 4]; height * width];
        for r in 0..height {
            for c in 0..width {
                let m = r * width + c;
                if c + 1 < width && whole[m] && whole[m + 1] {
                    let side = direct(unit(r, c, 0, 1), unit(r, c + 1, 0, 0))
                        && direct(unit(r, c, 1, 1), unit(r, c + 1, 1, 0));
                    open[m][1] = side;
                    open[m + 1][3] = side;
                }
                if r + 1 < height && whole[m] && whole[m + width] {
                    let side = direct(unit(r, c, 1, 0), unit(r + 1, c, 0, 0))
                        && direct(unit(r, c, 1, 1), unit(r + 1, c, 0, 1));
                    open[m][2] = side;
                    open[m + width][0] = side;
                }
            }
        }
        let mut mega = MegaGrid {
            height,
            width,
            unit: tiling.unit,
            offset: tiling.offset,
            usable: whole.clone(),
            anchors,
            open,
        };
        // Keep the largest component (the first one on ties).
        let mut seen = vec![false; height * width];
        let mut best: Vec<usize> = Vec::new();
        for start in 0..height * width {
            if !whole[start] || seen[start] {
                continue;
            }
            let members = mega.flood(start, &mut seen, |m| whole[m]);
            if members.len() > best.len() {
                best = members;
            }
        }
        mega.usable = vec![false; height * width];
        for m in best {
            mega.usable[m] = true;
        }
        mega
    }

    /// Groups DARP divides.
    pub fn n_usable(&self) -> usize {
        self.usable.iter().filter(|&&u| u).count()
    }

    /// The map cell group `m` is measured from (its top-left unit's viewpoint).
    pub fn anchor(&self, m: usize) -> u32 {
        self.anchors[m]
    }

    /// The group holding map cell (row, col), if it is inside the groups.
    pub fn of_cell(&self, row: usize, col: usize) -> Option<usize> {
        let (r, c) = ((row + self.offset.0) / (2 * self.unit), (col + self.offset.1) / (2 * self.unit));
        (r < self.height && c < self.width).then_some(r * self.width + c)
    }

    /// Free cells inside usable groups (what the STC cycles see without detours).
    pub(super) fn covered_free_cells(&self, grid: &Grid) -> usize {
        grid.free_cells()
            .iter()
            .filter(|&&c| {
                let (row, col) = grid.position(c);
                self.of_cell(row, col).is_some_and(|m| self.usable[m])
            })
            .count()
    }

    /// The groups joined to `m` by an open side.
    pub(super) fn neighbours(&self, m: usize) -> impl Iterator<Item = usize> + '_ {
        let (r, c, w) = (m / self.width, m % self.width, self.width);
        let open = self.open[m];
        let up = (open[0] && r > 0).then(|| m - w);
        let right = (open[1] && c + 1 < w).then(|| m + 1);
        let down = (open[2] && r + 1 < self.height).then(|| m + w);
        let left = (open[3] && c > 0).then(|| m - 1);
        [up, right, down, left].into_iter().flatten()
    }

    /// The connected set containing `start` among groups where `inside`
    /// holds and not yet `seen`; marks them seen, so one `seen` serves a
    /// sweep over all components.
    pub(super) fn flood(
        &self,
        start: usize,
        seen: &mut [bool],
        inside: impl Fn(usize) -> bool,
    ) -> Vec<usize> {
        let mut queue = VecDeque::from([start]);
        seen[start] = true;
        let mut out = Vec::new();
        while let Some(m) = queue.pop_front() {
            out.push(m);
            for n in self.neighbours(m) {
                if !seen[n] && inside(n) {
                    seen[n] = true;
                    queue.push_back(n);
                }
            }
        }
        out
    }
}

/// Whether `to` is at most `limit` legal moves from `from` (a breadth-first
/// search cut at that depth).
pub(super) fn within_moves(grid: &Grid, from: u32, to: u32, limit: usize) -> bool {
    let (fr, fc) = grid.position(from);
    let (tr, tc) = grid.position(to);
    if fr.abs_diff(tr).max(fc.abs_diff(tc)) > limit {
        return false;
    }
    let mut frontier = vec![from];
    let mut seen = std::collections::HashSet::from([from]);
    for _ in 0..limit {
        let mut next = Vec::new();
        for &cell in &frontier {
            if cell == to {
                return true;
            }
            let (row, col) = grid.position(cell);
            for action in grid.available(row, col).iter() {
                if let Some(n) = grid.apply(cell, action)
                    && seen.insert(n)
                {
                    next.push(n);
                }
            }
        }
        frontier = next;
    }
    frontier.contains(&to)
}
