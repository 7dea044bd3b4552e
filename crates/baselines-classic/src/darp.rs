//! DARP area division (Kapoutsis et al. 2017) with one Spanning Tree
//! Coverage cycle (Gabriely & Rimon 2003) per region.
//!
//! # Mega cells
//!
//! The map is cut into 2×2 mega cells, row-major from the top-left; a mega
//! cell is usable when all four of its sub-cells are free. DARP divides the
//! largest 4-connected component of usable mega cells among the agents; each
//! agent's region is covered by circumnavigating a spanning tree of its mega
//! cells on the sub-cell grid, a closed loop of orthogonal moves through
//! every sub-cell of the region.
//!
//! # Cells lost to coarse graining
//!
//! Free cells outside that component (in mega cells holding an obstacle, on
//! the odd last row or column, in small pockets) are still seen: every free
//! cell that no agent's cycle sees is attached to the route whose cells are
//! nearest to it (a breadth-first search over legal moves from all routes at
//! once), and that route makes a detour there and back at the attachment
//! point, in cycle order. Agents without a region (more agents than usable
//! mega cells, or a map of one-cell corridors with none) patrol a
//! depth-first tour of every free cell instead. Each route is a closed walk of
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

use env_grid::{Env, Grid};
use rand::Rng;

use crate::paths::distances;

/// The 2×2 coarse graining of a map.
#[derive(Debug, Clone)]
pub struct MegaGrid {
    pub height: usize,
    pub width: usize,
    /// Per mega cell: whether it belongs to the component DARP divides.
    pub usable: Vec<bool>,
}

impl MegaGrid {
    pub fn new(grid: &Grid) -> MegaGrid {
        let (height, width) = (grid.height() / 2, grid.width() / 2);
        let mut all_free = vec![false; height * width];
        for r in 0..height {
            for c in 0..width {
                all_free[r * width + c] =
                    (0..2).all(|dr| (0..2).all(|dc| grid.is_free(2 * r + dr, 2 * c + dc)));
            }
        }
        // Keep the largest 4-connected component (the first one on ties).
        let mut component = vec![usize::MAX; height * width];
        let mut seen = vec![false; height * width];
        let mut best = (0usize, usize::MAX);
        let mut n_components = 0;
        for start in 0..height * width {
            if !all_free[start] || seen[start] {
                continue;
            }
            let members = flood(height, width, start, &mut seen, |m| all_free[m]);
            for &m in &members {
                component[m] = n_components;
            }
            if members.len() > best.0 {
                best = (members.len(), n_components);
            }
            n_components += 1;
        }
        let usable = component.iter().map(|&k| k == best.1 && best.0 > 0).collect();
        MegaGrid { height, width, usable }
    }

    pub fn n_usable(&self) -> usize {
        self.usable.iter().filter(|&&u| u).count()
    }

    /// The top-left sub-cell of mega cell `m`, as a map cell index.
    pub fn top_left(&self, m: usize, map_width: usize) -> u32 {
        let (r, c) = (m / self.width, m % self.width);
        (2 * r * map_width + 2 * c) as u32
    }

    /// The mega cell holding map cell (row, col), if it is inside the mega grid.
    pub fn of_cell(&self, row: usize, col: usize) -> Option<usize> {
        let (r, c) = (row / 2, col / 2);
        (r < self.height && c < self.width).then_some(r * self.width + c)
    }

    fn neighbours(&self, m: usize) -> impl Iterator<Item = usize> + '_ {
        neighbours4(self.height, self.width, m)
    }
}

fn neighbours4(height: usize, width: usize, m: usize) -> impl Iterator<Item = usize> {
    let (r, c) = (m / width, m % width);
    let up = (r > 0).then(|| m - width);
    let down = (r + 1 < height).then(|| m + width);
    let left = (c > 0).then(|| m - 1);
    let right = (c + 1 < width).then(|| m + 1);
    [up, right, down, left].into_iter().flatten()
}

/// The 4-connected set containing `start` among cells where `inside` holds
/// and not yet `seen`; marks them seen, so one `seen` serves a sweep over
/// all components.
fn flood(
    height: usize,
    width: usize,
    start: usize,
    seen: &mut [bool],
    inside: impl Fn(usize) -> bool,
) -> Vec<usize> {
    let mut queue = VecDeque::from([start]);
    seen[start] = true;
    let mut out = Vec::new();
    while let Some(m) = queue.pop_front() {
        out.push(m);
        for n in neighbours4(height, width, m) {
            if !seen[n] && inside(n) {
                seen[n] = true;
                queue.push_back(n);
            }
        }
    }
    out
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
}

impl Default for DarpParams {
    fn default() -> Self {
        DarpParams {
            max_iterations: 6_000,
            relax_every: 400,
            balance_step: 0.01,
            connectivity_variation: 0.01,
            random_level: 1e-4,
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
            let dist = distances(grid, mega.top_left(o, grid.width()));
            (0..n_cells)
                .map(|m| {
                    let d = dist[mega.top_left(m, grid.width()) as usize];
                    if mega.usable[m] && d != u32::MAX { f64::from(d) / 2.0 + 1.0 } else { f64::MAX }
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
        out.push(flood(mega.height, mega.width, start, &mut seen, |m| assignment[m] == Some(agent)));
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

/// The STC cycle of a connected set of usable mega cells: every sub-cell
/// once, consecutive cells (and last to first) orthogonally adjacent.
///
/// The spanning tree is breadth-first from the first cell; each mega cell's
/// four sub-cells start as a ring, and every tree edge replaces the two
/// facing sides of its cells by two bridges, merging their rings, so the
/// tree's n − 1 edges leave one ring around it.
pub fn stc_cycle(mega: &MegaGrid, component: &[usize], map_width: usize) -> Vec<u32> {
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
    // Sub-cell graph on a (2h × 2w) grid; node = 2r·(2w) + 2c style index.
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
    cycle.iter().map(|&s| ((s / sub_w) * map_width + s % sub_w) as u32).collect()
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
