//! DARP area division (Kapoutsis et al. 2017) with one Spanning Tree
//! Coverage cycle (Gabriely & Rimon 2003) per region.
//!
//! # Units and groups
//!
//! The map is tiled into units ([`Tiling`]), each visited at one viewpoint:
//! for `darp` (SPEC §14) the (2r+1)×(2r+1) sensing blocks of a radius-r
//! sensor, seen whole from their centres, so a lap of a region takes
//! (2r+1) steps per block instead of one per cell; for `darp-cell` (SPEC
//! §10's variant, kept for comparison) the map cells themselves. Units are
//! grouped 2×2 ([`MegaGrid`]); a group is usable when all four of its units
//! have viewpoints. DARP divides the largest 4-connected component of
//! usable groups among the agents; each agent's region is covered by
//! circumnavigating a spanning tree of its groups on the unit grid, a closed
//! loop through every unit of the region, moving viewpoint to viewpoint
//! (neighbouring blocks' centres are 2r+1 straight moves apart; other
//! viewpoints are joined by shortest paths).
//!
//! # Cells lost to coarse graining
//!
//! Free cells outside that component (in blocks that no one cell sees whole,
//! in groups holding such a block or an obstacle cell for `darp-cell`, on
//! the odd last row or column of units, in small pockets, along corridors
//! narrower than a block) are still seen: every free
//! cell that no agent's cycle sees is attached to the route whose cells are
//! nearest to it (a breadth-first search over legal moves from all routes at
//! once), and that route makes a detour there and back at the attachment
//! point, in cycle order. Agents without a region (more agents than usable
//! mega cells, or a map of one-cell corridors with none) patrol a
//! depth-first tour of every free cell instead. Because every free cell is
//! either seen from a viewpoint on some route or attached to one by a
//! detour, a lap of the routes sees the whole map, on any map
//! (`tests/any_map.rs`: random caves, perfect mazes of 1- and 2-wide
//! corridors, rooms with doors, scattered obstacles). Each route is a closed walk of
//! legal moves, followed forever, so the planner is persistent and never
//! deadlocks.
//!
//! # The division
//!
//! E_i(x) starts as the geodesic distance (breadth-first over legal moves on
//! the map, not Euclidean, which fails on cluttered maps) from agent i's
//! origin mega cell to x. Each iteration assigns every mega cell to the
//! agent with the smallest E_i, then updates
//! E_i ← E_i · m_i · C_i · rnd with the balance term
//! m_i = 1 + c·(k_i/f − 1) (k_i the region's size, f the fair share;
//! exactly 1 for a region at its share), the connectivity matrix C_i (1 for a
//! connected region, else the min-max normalised difference of the distances
//! to the component holding the agent and to its other components, in
//! [1 − 0.01, 1 + 0.01], as in the reference) and a random factor within
//! ±10⁻⁴; all E are renormalised by their maximum every iteration so they
//! never overflow. It stops when every region is connected and the largest
//! and smallest regions differ by at most the threshold, which starts at
//! max(1, 1% of the cells) and is relaxed by one cell every
//! [`DarpParams::relax_every`] iterations. After
//! [`DarpParams::max_iterations`] it stops anyway and reports
//! `converged: false` (on map3 this happens for about one start in six with
//! 6 or 9 agents, when several agents start in one room). It then falls back
//! to the best assignment it saw, judged after making every region
//! connected (each stray component goes to the smallest region it touches),
//! and balances that by moving boundary mega cells from larger regions to
//! smaller neighbours while every region stays connected. Keeping the raw
//! best assignment instead left regions of 7 to 176 mega cells on one such
//! start, and loops too long for map3's T = 400.

use std::collections::VecDeque;

use env_grid::{Env, Grid, World};
use rand::Rng;

use crate::paths::distances;

/// How a map is tiled into the units an STC cycle visits: map cells
/// (`darp-cell`, unit 1) or sensing blocks of (2r+1)×(2r+1) cells (`darp`,
/// SPEC §14), each visited at its viewpoint.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Tiling {
    /// Cells per side of a unit.
    pub unit: usize,
    /// Units per column and per row (blocks cut by the map's border count).
    pub height: usize,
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
    pub height: usize,
    pub width: usize,
    /// Cells per side of a unit (a group is 2·unit cells wide).
    pub unit: usize,
    /// The tiling's offset.
    pub offset: (usize, usize),
    /// Per group: whether it belongs to the component DARP divides (all four
    /// units have viewpoints, and it is in the largest such component).
    pub usable: Vec<bool>,
    /// Per group: the viewpoint of its top-left unit (where distances are measured from).
    anchors: Vec<u32>,
    /// Per group: which of its sides (up, right, down, left) lead to a neighbour.
    open: Vec<[bool; 4]>,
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
    fn covered_free_cells(&self, grid: &Grid) -> usize {
        grid.free_cells()
            .iter()
            .filter(|&&c| {
                let (row, col) = grid.position(c);
                self.of_cell(row, col).is_some_and(|m| self.usable[m])
            })
            .count()
    }

    /// The groups joined to `m` by an open side.
    fn neighbours(&self, m: usize) -> impl Iterator<Item = usize> + '_ {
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
    fn flood(&self, start: usize, seen: &mut [bool], inside: impl Fn(usize) -> bool) -> Vec<usize> {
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
fn within_moves(grid: &Grid, from: u32, to: u32, limit: usize) -> bool {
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

/// Iteration budget and constants of the division.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DarpParams {
    pub max_iterations: u32,
    /// Iterations between relaxations of the balance threshold by one cell.
    pub relax_every: u32,
    /// Step c of the balance term m_i.
    pub balance_step: f64,
    /// Half-width of the connectivity multiplier's range (reference: 0.01).
    pub connectivity_variation: f64,
    /// Half-width of the random factor (reference: 10⁻⁴).
    pub random_level: f64,
    /// Divisions tried per plan; the planner keeps the one whose longest
    /// route is shortest.
    pub divisions: u32,
}

impl Default for DarpParams {
    fn default() -> Self {
        DarpParams {
            max_iterations: 6_000,
            relax_every: 400,
            balance_step: 0.01,
            connectivity_variation: 0.01,
            random_level: 1e-4,
            divisions: 8,
        }
    }
}

/// How the division went.
#[derive(Debug, Clone, PartialEq)]
pub struct DarpOutcome {
    /// Per mega cell: the agent owning it (`None` when not usable).
    pub assignment: Vec<Option<usize>>,
    pub iterations: u32,
    /// The balance threshold in force when it stopped.
    pub threshold: usize,
    pub converged: bool,
}

impl DarpOutcome {
    /// Region sizes in mega cells, per agent.
    pub fn sizes(&self, n_agents: usize) -> Vec<usize> {
        region_sizes(&self.assignment, n_agents)
    }
}

/// Region sizes in mega cells, per agent.
fn region_sizes(assignment: &[Option<usize>], n_agents: usize) -> Vec<usize> {
    let mut sizes = vec![0; n_agents];
    for a in assignment.iter().flatten() {
        sizes[*a] += 1;
    }
    sizes
}

/// Largest minus smallest region.
fn spread(sizes: &[usize]) -> usize {
    sizes.iter().max().unwrap_or(&0) - sizes.iter().min().unwrap_or(&0)
}

/// Divides the usable mega cells among agents whose origins are the
/// distinct usable mega cells `origins`.
pub fn divide(
    grid: &Grid,
    mega: &MegaGrid,
    origins: &[usize],
    params: &DarpParams,
    rng: &mut impl Rng,
) -> DarpOutcome {
    let n = origins.len();
    let cells: Vec<usize> = (0..mega.usable.len()).filter(|&m| mega.usable[m]).collect();
    let n_cells = mega.usable.len();
    if n == 0 || cells.is_empty() {
        return DarpOutcome {
            assignment: vec![None; n_cells],
            iterations: 0,
            threshold: 0,
            converged: n == 0,
        };
    }
    let fair = cells.len() as f64 / n as f64;
    let mut metric: Vec<Vec<f64>> = origins
        .iter()
        .map(|&o| {
            let dist = distances(grid, mega.anchor(o));
            // In group steps: neighbouring groups' anchors are 2·unit moves apart.
            let step = (2 * mega.unit) as f64;
            (0..n_cells)
                .map(|m| {
                    let d = if mega.usable[m] { dist[mega.anchor(m) as usize] } else { u32::MAX };
                    if d != u32::MAX { f64::from(d) / step + 1.0 } else { f64::MAX }
                })
                .collect()
        })
        .collect();
    let mut threshold = ((cells.len() as f64 * 0.01).round() as usize).max(1);
    let mut assignment = vec![None; n_cells];
    let mut best: Option<(usize, Vec<Option<usize>>)> = None;
    for iteration in 1..=params.max_iterations {
        for &m in &cells {
            let owner = (0..n).min_by(|&a, &b| metric[a][m].total_cmp(&metric[b][m])).unwrap_or(0);
            assignment[m] = Some(owner);
        }
        for (agent, &o) in origins.iter().enumerate() {
            assignment[o] = Some(agent);
        }
        let sizes = region_sizes(&assignment, n);
        let components: Vec<Vec<Vec<usize>>> =
            (0..n).map(|agent| region_components(mega, &assignment, agent)).collect();
        let disconnected = components.iter().filter(|c| c.len() > 1).count();
        let spread_now = spread(&sizes);
        if disconnected == 0 && spread_now <= threshold {
            return DarpOutcome { assignment, iterations: iteration, threshold, converged: true };
        }
        let candidate = if disconnected == 0 {
            (spread_now, assignment.clone())
        } else {
            let joined = reconnect(mega, &assignment, origins, &components);
            (spread(&region_sizes(&joined, n)), joined)
        };
        if best.as_ref().is_none_or(|b| candidate.0 < b.0) {
            best = Some(candidate);
        }
        if iteration % params.relax_every == 0 {
            threshold += 1;
        }
        let mut max_metric = 0f64;
        for agent in 0..n {
            let balance = 1.0 + params.balance_step * (sizes[agent] as f64 / fair - 1.0);
            let connectivity = (components[agent].len() > 1).then(|| {
                connectivity_multiplier(
                    mega,
                    &components[agent],
                    origins[agent],
                    params.connectivity_variation,
                )
            });
            for &m in &cells {
                let c = connectivity.as_ref().map_or(1.0, |cm| cm[m]);
                let noise = 1.0 + rng.random_range(-params.random_level..=params.random_level);
                metric[agent][m] *= balance * c * noise;
                max_metric = max_metric.max(metric[agent][m]);
            }
        }
        if max_metric > 0.0 && max_metric.is_finite() {
            for row in &mut metric {
                for &m in &cells {
                    row[m] /= max_metric;
                }
            }
        }
    }
    let (_, assignment) = best.unwrap_or((0, assignment));
    let assignment = rebalance(mega, assignment, origins);
    DarpOutcome { assignment, iterations: params.max_iterations, threshold, converged: false }
}

/// A division by balanced growth, DARP's alternative where rooms meet
/// through narrow doors: every region starts at its agent's origin and the
/// smallest region that can still grow takes the unclaimed neighbour it
/// reached first (breadth-first); a region at its fair share (rounded up)
/// waits while another can still grow. Regions are connected by
/// construction and as even as the map's shape lets them be.
pub fn grow(mega: &MegaGrid, origins: &[usize]) -> DarpOutcome {
    let n = origins.len();
    let mut assignment = vec![None; mega.usable.len()];
    let mut frontiers: Vec<VecDeque<usize>> = vec![VecDeque::new(); n];
    let mut sizes = vec![0usize; n];
    for (agent, &o) in origins.iter().enumerate() {
        assignment[o] = Some(agent);
        sizes[agent] = 1;
        frontiers[agent].extend(mega.neighbours(o).filter(|&x| mega.usable[x]));
    }
    loop {
        // Drop claimed cells from the fronts, then grow the smallest region that can.
        for frontier in &mut frontiers {
            while frontier.front().is_some_and(|&m| assignment[m].is_some()) {
                frontier.pop_front();
            }
        }
        let fair = mega.n_usable().div_ceil(n.max(1));
        let can_grow = |a: &usize| !frontiers[*a].is_empty();
        let under = (0..n).filter(can_grow).filter(|&a| sizes[a] < fair).min_by_key(|&a| (sizes[a], a));
        let Some(agent) = under.or_else(|| (0..n).filter(can_grow).min_by_key(|&a| (sizes[a], a))) else {
            break;
        };
        let Some(m) = frontiers[agent].pop_front() else { continue };
        assignment[m] = Some(agent);
        sizes[agent] += 1;
        let fresh: Vec<usize> =
            mega.neighbours(m).filter(|&x| mega.usable[x] && assignment[x].is_none()).collect();
        frontiers[agent].extend(fresh);
    }
    let threshold = spread(&sizes);
    DarpOutcome { assignment, iterations: 0, threshold, converged: false }
}

/// Seeds for [`grow`] spread over the groups regardless of where the agents
/// stand: the first agent's origin, then each time the usable group
/// farthest (in open-side steps) from the seeds so far.
pub fn spread_seeds(mega: &MegaGrid, first: usize, n: usize) -> Vec<usize> {
    let mut seeds = vec![first];
    while seeds.len() < n {
        let dist = mega_distances(mega, &seeds);
        let next = (0..mega.usable.len())
            .filter(|&m| mega.usable[m] && !seeds.contains(&m))
            .max_by(|&a, &b| dist[a].total_cmp(&dist[b]).then(b.cmp(&a)));
        match next {
            Some(m) => seeds.push(m),
            None => break,
        }
    }
    seeds
}

/// Moves boundary mega cells from larger regions to smaller neighbouring
/// ones, keeping every region connected, until no such move is left (every
/// cycle is four steps per mega cell, so this shortens the longest loop).
///
/// Each move takes a cell from a region to a neighbour at least two cells
/// smaller, so the sum of squared sizes falls every move and the loop ends.
fn rebalance(mega: &MegaGrid, mut assignment: Vec<Option<usize>>, origins: &[usize]) -> Vec<Option<usize>> {
    let n = origins.len();
    let mut sizes = region_sizes(&assignment, n);
    loop {
        let mut donors: Vec<usize> = (0..n).collect();
        donors.sort_by_key(|&d| (std::cmp::Reverse(sizes[d]), d));
        let mut moved = false;
        'donors: for donor in donors {
            // Candidate cells of the donor with the smallest neighbouring region first.
            let mut candidates: Vec<(usize, usize, usize)> = Vec::new();
            for m in 0..assignment.len() {
                if assignment[m] != Some(donor) || origins[donor] == m {
                    continue;
                }
                let receiver = mega
                    .neighbours(m)
                    .filter_map(|x| assignment[x].filter(|&r| r != donor && sizes[r] + 1 < sizes[donor]))
                    .min_by_key(|&r| (sizes[r], r));
                if let Some(r) = receiver {
                    candidates.push((sizes[r], m, r));
                }
            }
            candidates.sort_unstable();
            for (_, m, receiver) in candidates {
                assignment[m] = None;
                let still_connected = region_components(mega, &assignment, donor).len() <= 1;
                if still_connected {
                    assignment[m] = Some(receiver);
                    sizes[donor] -= 1;
                    sizes[receiver] += 1;
                    moved = true;
                    break 'donors;
                }
                assignment[m] = Some(donor);
            }
        }
        if !moved {
            return assignment;
        }
    }
}

/// `assignment` with every region connected: each component of a region
/// that does not hold the agent's origin goes to the smallest neighbouring
/// region, preferring one whose own origin component it touches.
///
/// Each pass hands every stray component touching some region's origin
/// component to such a region, and the usable mega cells are connected, so
/// the origin components grow every pass until no stray is left.
/// `components` are `assignment`'s, per agent, as the division computed them.
fn reconnect(
    mega: &MegaGrid,
    assignment: &[Option<usize>],
    origins: &[usize],
    components: &[Vec<Vec<usize>>],
) -> Vec<Option<usize>> {
    let n = origins.len();
    let mut out = assignment.to_vec();
    let mut recomputed: Option<Vec<Vec<Vec<usize>>>> = None;
    for _pass in 0..=assignment.len() {
        let current = recomputed.as_deref().unwrap_or(components);
        let mut sizes = region_sizes(&out, n);
        let mut home = vec![false; out.len()];
        let mut strays = Vec::new();
        for (agent, (&origin, agent_components)) in origins.iter().zip(current).enumerate() {
            for component in agent_components {
                if component.contains(&origin) {
                    component.iter().for_each(|&m| home[m] = true);
                } else {
                    strays.push((agent, component.clone()));
                }
            }
        }
        if strays.is_empty() {
            break;
        }
        for (agent, component) in strays {
            let target = component
                .iter()
                .flat_map(|&m| mega.neighbours(m))
                .filter_map(|x| {
                    out[x].filter(|&owner| owner != agent).map(|owner| (!home[x], sizes[owner], owner))
                })
                .min();
            if let Some((_, _, owner)) = target {
                for &m in &component {
                    out[m] = Some(owner);
                }
                sizes[agent] -= component.len();
                sizes[owner] += component.len();
            }
        }
        recomputed = Some((0..n).map(|agent| region_components(mega, &out, agent)).collect());
    }
    out
}

/// The 4-connected components of `agent`'s region, the one holding its
/// origin first when it has one.
pub(crate) fn region_components(
    mega: &MegaGrid,
    assignment: &[Option<usize>],
    agent: usize,
) -> Vec<Vec<usize>> {
    let mut seen = vec![false; assignment.len()];
    let mut out = Vec::new();
    for start in 0..assignment.len() {
        if seen[start] || assignment[start] != Some(agent) {
            continue;
        }
        out.push(mega.flood(start, &mut seen, |m| assignment[m] == Some(agent)));
    }
    out
}

/// C_i for a disconnected region: small near the component holding the
/// origin, large near the others, min-max normalised into [1 − v, 1 + v].
fn connectivity_multiplier(
    mega: &MegaGrid,
    components: &[Vec<usize>],
    origin: usize,
    variation: f64,
) -> Vec<f64> {
    let home: Vec<usize> =
        components.iter().find(|c| c.contains(&origin)).cloned().unwrap_or_else(|| components[0].clone());
    let others: Vec<usize> = components.iter().filter(|c| !c.contains(&home[0])).flatten().copied().collect();
    let to_home = mega_distances(mega, &home);
    let to_others = mega_distances(mega, &others);
    let diff: Vec<f64> = (0..mega.usable.len()).map(|m| to_home[m] - to_others[m]).collect();
    let usable = |m: &usize| mega.usable[*m];
    let lo = (0..diff.len()).filter(usable).map(|m| diff[m]).fold(f64::INFINITY, f64::min);
    let hi = (0..diff.len()).filter(usable).map(|m| diff[m]).fold(f64::NEG_INFINITY, f64::max);
    let span = if hi > lo { hi - lo } else { 1.0 };
    diff.iter().map(|d| (d - lo) * (2.0 * variation / span) + (1.0 - variation)).collect()
}

/// Breadth-first distances over usable mega cells from a set of sources.
fn mega_distances(mega: &MegaGrid, sources: &[usize]) -> Vec<f64> {
    let mut dist = vec![f64::MAX; mega.usable.len()];
    let mut queue = VecDeque::new();
    for &s in sources {
        dist[s] = 0.0;
        queue.push_back(s);
    }
    while let Some(m) = queue.pop_front() {
        for n in mega.neighbours(m) {
            if mega.usable[n] && dist[n] == f64::MAX {
                dist[n] = dist[m] + 1.0;
                queue.push_back(n);
            }
        }
    }
    // Unreachable cells (none inside one component) count as far.
    let far = dist.iter().copied().filter(|d| *d < f64::MAX).fold(0.0, f64::max) + 1.0;
    dist.iter().map(|&d| if d == f64::MAX { far } else { d }).collect()
}

/// The STC cycle of a connected set of usable groups, as the viewpoints of
/// the units it visits: every unit of the groups once, consecutive units
/// (and last to first) orthogonal neighbours in the unit grid.
///
/// The spanning tree is breadth-first from the first group; each group's
/// four units start as a ring, and every tree edge replaces the two facing
/// sides of its groups by two bridges, merging their rings, so the tree's
/// n − 1 edges leave one ring around it.
pub fn stc_cycle(mega: &MegaGrid, component: &[usize], tiling: &Tiling) -> Vec<u32> {
    if component.is_empty() {
        return Vec::new();
    }
    let inside = {
        let mut v = vec![false; mega.usable.len()];
        for &m in component {
            v[m] = true;
        }
        v
    };
    // Unit graph on the (2h × 2w) units the groups cover.
    let sub_w = 2 * mega.width;
    let node =
        |m: usize, dr: usize, dc: usize| (2 * (m / mega.width) + dr) * sub_w + 2 * (m % mega.width) + dc;
    let mut adjacency: std::collections::HashMap<usize, Vec<usize>> = std::collections::HashMap::new();
    let link = |a: usize, b: usize, adjacency: &mut std::collections::HashMap<usize, Vec<usize>>| {
        adjacency.entry(a).or_default().push(b);
        adjacency.entry(b).or_default().push(a);
    };
    let unlink = |a: usize, b: usize, adjacency: &mut std::collections::HashMap<usize, Vec<usize>>| {
        if let Some(v) = adjacency.get_mut(&a) {
            v.retain(|&x| x != b);
        }
        if let Some(v) = adjacency.get_mut(&b) {
            v.retain(|&x| x != a);
        }
    };
    for &m in component {
        let (tl, tr, bl, br) = (node(m, 0, 0), node(m, 0, 1), node(m, 1, 0), node(m, 1, 1));
        link(tl, tr, &mut adjacency);
        link(tr, br, &mut adjacency);
        link(br, bl, &mut adjacency);
        link(bl, tl, &mut adjacency);
    }
    let mut in_tree = vec![false; mega.usable.len()];
    let mut queue = VecDeque::from([component[0]]);
    in_tree[component[0]] = true;
    while let Some(m) = queue.pop_front() {
        for n in mega.neighbours(m) {
            if !inside[n] || in_tree[n] {
                continue;
            }
            in_tree[n] = true;
            queue.push_back(n);
            let (a, b) = if n > m { (m, n) } else { (n, m) };
            if b == a + 1 {
                // b right of a.
                unlink(node(a, 0, 1), node(a, 1, 1), &mut adjacency);
                unlink(node(b, 0, 0), node(b, 1, 0), &mut adjacency);
                link(node(a, 0, 1), node(b, 0, 0), &mut adjacency);
                link(node(a, 1, 1), node(b, 1, 0), &mut adjacency);
            } else {
                // b below a.
                unlink(node(a, 1, 0), node(a, 1, 1), &mut adjacency);
                unlink(node(b, 0, 0), node(b, 0, 1), &mut adjacency);
                link(node(a, 1, 0), node(b, 0, 0), &mut adjacency);
                link(node(a, 1, 1), node(b, 0, 1), &mut adjacency);
            }
        }
    }
    let start = node(component[0], 0, 0);
    let mut cycle = vec![start];
    let mut previous = usize::MAX;
    let mut current = start;
    loop {
        let next = adjacency[&current].iter().copied().find(|&x| x != previous).unwrap_or(start);
        if next == start {
            break;
        }
        cycle.push(next);
        previous = current;
        current = next;
        if cycle.len() > 4 * component.len() {
            break;
        }
    }
    // Every unit of a usable group has a viewpoint (that is what usable means).
    cycle.iter().filter_map(|&s| tiling.viewpoint(s / sub_w, s % sub_w)).collect()
}

/// Origin mega cells: for each agent in index order, the nearest usable mega
/// cell (by legal moves from its cell) not taken by an earlier agent.
pub(crate) fn origins(env: &Env, mega: &MegaGrid) -> Vec<Option<usize>> {
    let grid = env.world().grid();
    let mut taken = vec![false; mega.usable.len()];
    env.agent_cells()
        .iter()
        .map(|&cell| {
            let dist = distances(grid, cell);
            let mut order: Vec<u32> = grid.free_cells().to_vec();
            order.sort_by_key(|&c| (dist[c as usize], c));
            let found = order.into_iter().find_map(|c| {
                let (row, col) = grid.position(c);
                let m = mega.of_cell(row, col)?;
                (mega.usable[m] && !taken[m] && dist[c as usize] != u32::MAX).then_some(m)
            });
            if let Some(m) = found {
                taken[m] = true;
            }
            found
        })
        .collect()
}
