//! The `darp` planner: DARP regions, STC cycles, detours for lost cells.

use env_grid::seeding::{Stream, stream_rng};
use env_grid::{Action, Env, Grid, World};

use crate::darp::{
    DarpOutcome, DarpParams, MegaGrid, Tiling, divide, grow, origins, region_components, spread_seeds,
    stc_cycle,
};
use crate::paths::distances;
use mvpm_policy::{Policy, PolicyError, check_slots};

use crate::paths::{Bfs, move_between, shortest_path};

/// What the planner decided at reset.
#[derive(Debug, Clone, PartialEq)]
pub struct DarpPlan {
    /// The groups it was made on.
    pub mega: MegaGridSummary,
    /// DARP's division of the groups.
    pub outcome: DarpOutcome,
    /// Per agent: its region's mega cells as 4-connected components.
    pub regions: Vec<Vec<Vec<usize>>>,
    /// Per agent: the STC cycle of each component of its region.
    pub cycles: Vec<Vec<Vec<u32>>>,
    /// Per agent: the closed walk it follows forever (cycles, joins and detours).
    pub routes: Vec<Vec<u32>>,
    /// Per agent with a piece of a shared tour: the piece's nearer end,
    /// where it joins its route (so that one pass along the piece sees all
    /// of it). Other agents join their route at its nearest cell.
    pub entries: Vec<Option<u32>>,
}

/// Shape of the group grid a plan was made on.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct MegaGridSummary {
    /// Groups per column.
    pub height: usize,
    /// Groups per row.
    pub width: usize,
    /// Cells per side of a unit (a group is 2·unit cells wide).
    pub unit: usize,
    /// Per group: whether DARP divides it.
    pub usable: Vec<bool>,
    /// The tiling the groups are made of.
    pub tiling: Tiling,
}

/// The size of the units an STC cycle visits.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum DarpScale {
    /// Sensing blocks of (2r+1)×(2r+1) cells (`darp`, SPEC §14).
    #[default]
    Footprint,
    /// Single map cells, 2×2 mega cells for DARP (`darp-cell`, SPEC §10).
    Cell,
}

/// DARP + STC, persistent (see [`crate::darp`] for the method).
#[derive(Debug, Clone, Default)]
pub struct DarpPolicy {
    params: DarpParams,
    scale: DarpScale,
    plan: Option<DarpPlan>,
    cursors: Vec<Option<usize>>,
    /// Per agent, per map cell: its first position on the agent's route.
    position_on_route: Vec<Vec<u32>>,
    paths: Bfs,
}

impl DarpPolicy {
    /// The planner with DARP parameters `params`.
    pub fn with_params(params: DarpParams) -> DarpPolicy {
        DarpPolicy { params, ..DarpPolicy::default() }
    }

    /// The planner on units of `scale`.
    pub fn with_scale(scale: DarpScale) -> DarpPolicy {
        DarpPolicy { scale, ..DarpPolicy::default() }
    }

    /// `darp-cell`: STC over single map cells, one division (SPEC §10, as
    /// it was before footprint-scale DARP).
    pub fn cell() -> DarpPolicy {
        let params = DarpParams { divisions: 1, ..DarpParams::default() };
        DarpPolicy { params, scale: DarpScale::Cell, ..DarpPolicy::default() }
    }

    /// The size of the units its cycles visit.
    pub fn scale(&self) -> DarpScale {
        self.scale
    }

    /// The plan of the current episode (after [`Policy::reset`]).
    pub fn plan(&self) -> Option<&DarpPlan> {
        self.plan.as_ref()
    }
}

/// Appends `cell` to `route`, inserting a shortest path when it is not a
/// neighbour of the route's last cell.
fn push_stitched(grid: &Grid, route: &mut Vec<u32>, cell: u32) {
    match route.last() {
        None => route.push(cell),
        Some(&last) if last == cell => {}
        Some(&last) if move_between(grid, last, cell).is_some() => route.push(cell),
        Some(&last) => route.extend(shortest_path(grid, last, cell).into_iter().skip(1)),
    }
}

/// Closes a route into a loop: the last cell leads back to the first.
fn close_loop(grid: &Grid, route: &mut Vec<u32>) {
    let (Some(&first), Some(&last)) = (route.first(), route.last()) else { return };
    if route.len() > 1 && move_between(grid, last, first).is_none() {
        let path = shortest_path(grid, last, first);
        route.extend(path.iter().skip(1).take(path.len().saturating_sub(2)));
    }
}

/// A closed walk from `start` from which every free cell reachable from it
/// is seen: the Euler tour (down and back up every edge) of a spanning tree
/// of the reachable cells, with every leaf whose footprint the rest of the
/// tree also sees pruned away, repeatedly. On one-cell corridors between
/// one-cell walls a corridor's last cells are seen from before its end, and
/// the footprint reaches across the walls, so the tour is far shorter than
/// one through every cell.
fn seeing_tour(world: &World, start: u32) -> Vec<u32> {
    let grid = world.grid();
    let n_cells = grid.n_cells();
    // Breadth-first spanning tree over straight moves.
    let mut parent = vec![u32::MAX; n_cells];
    let mut order = vec![start];
    parent[start as usize] = start;
    let mut next = 0;
    while next < order.len() {
        let cell = order[next];
        next += 1;
        let (row, col) = grid.position(cell);
        for action in grid.available(row, col).iter().filter(|a| !a.is_diagonal()) {
            if let Some(n) = grid.apply(cell, action)
                && parent[n as usize] == u32::MAX
            {
                parent[n as usize] = cell;
                order.push(n);
            }
        }
    }
    // What a cell's footprint sees that matters: free cells (obstacles in
    // the footprint need no one's eye).
    let n_info =
        order.iter().flat_map(|&c| world.footprint_indices(c).iter()).max().map_or(0, |&m| m as usize + 1);
    let mut free = vec![false; n_info];
    for &cell in grid.free_cells() {
        if let Some(slot) = free.get_mut(world.info_index(cell)) {
            *slot = true;
        }
    }
    let sees = |cell: u32| world.footprint_indices(cell).iter().copied().filter(|&i| free[i as usize]);
    let mut seen_by = vec![0u32; n_info];
    for &cell in &order {
        for i in sees(cell) {
            seen_by[i as usize] += 1;
        }
    }
    let mut children = vec![0u32; n_cells];
    for &cell in &order[1..] {
        children[parent[cell as usize] as usize] += 1;
    }
    // Prune leaves (deepest first) while the rest of the tree sees all they see.
    let mut kept = vec![false; n_cells];
    for &cell in &order {
        kept[cell as usize] = true;
    }
    let mut leaves: Vec<u32> =
        order.iter().copied().filter(|&c| c != start && children[c as usize] == 0).collect();
    while let Some(leaf) = leaves.pop() {
        if sees(leaf).any(|i| seen_by[i as usize] < 2) {
            continue;
        }
        kept[leaf as usize] = false;
        for i in sees(leaf) {
            seen_by[i as usize] -= 1;
        }
        let up = parent[leaf as usize];
        children[up as usize] -= 1;
        if up != start && children[up as usize] == 0 {
            leaves.push(up);
        }
    }
    // The Euler tour of what is kept, children in breadth-first order.
    let mut kids: Vec<Vec<u32>> = vec![Vec::new(); n_cells];
    for &cell in &order[1..] {
        if kept[cell as usize] {
            kids[parent[cell as usize] as usize].push(cell);
        }
    }
    let mut tour = vec![start];
    let mut stack = vec![(start, 0usize)];
    while let Some((cell, k)) = stack.last_mut() {
        let cell = *cell;
        if let Some(&child) = kids[cell as usize].get(*k) {
            *k += 1;
            tour.push(child);
            stack.push((child, 0));
        } else {
            stack.pop();
            if let Some(&(back, _)) = stack.last() {
                tour.push(back);
            }
        }
    }
    // The walk ends back at the start; the loop closes there.
    if tour.len() > 1 {
        tour.pop();
    }
    tour
}

/// Routes for `agents` (those DARP gave no region) that share the
/// patrol of the seeing tour from the first one's cell: the closed tour cut
/// into as many consecutive pieces of equal length (each at least two
/// cells), each walked forth and back by one agent. Of a few placements of the cuts, and with pieces given
/// nearest first, the one whose slowest agent (its walk to its piece plus
/// one pass along it) finishes first.
fn shared_tour(env: &Env, agents: &[usize]) -> Vec<Vec<u32>> {
    let world = env.world();
    let grid = world.grid();
    let cells = env.agent_cells();
    let tour = seeing_tour(world, cells[agents[0]]);
    let n = agents.len();
    if tour.len() < 2 * n {
        return agents.iter().map(|_| tour.clone()).collect();
    }
    let from: Vec<Vec<u32>> = agents.iter().map(|&a| distances(grid, cells[a])).collect();
    let len = tour.len();
    let mut best: Option<(usize, Vec<Vec<u32>>)> = None;
    const PLACEMENTS: usize = 8;
    for shift in (0..PLACEMENTS).map(|p| p * len / (n * PLACEMENTS)) {
        let pieces: Vec<Vec<u32>> = (0..n)
            .map(|k| (k * len / n..(k + 1) * len / n).map(|i| tour[(i + shift) % len]).collect())
            .collect();
        let mut pairs = Vec::with_capacity(n * n);
        for (p, cells) in pieces.iter().enumerate() {
            for (k, dist) in from.iter().enumerate() {
                let ends = [cells[0], cells[cells.len() - 1]];
                let approach = ends.iter().map(|&c| dist[c as usize]).min().unwrap_or(u32::MAX);
                pairs.push((approach as usize + cells.len(), p, k));
            }
        }
        pairs.sort_unstable();
        let (mut owner, mut taken, mut slowest) = (vec![usize::MAX; n], vec![false; n], 0);
        for (cost, p, k) in pairs {
            if owner[p] == usize::MAX && !taken[k] {
                owner[p] = k;
                taken[k] = true;
                slowest = slowest.max(cost);
            }
        }
        if best.as_ref().is_none_or(|(b, _)| slowest < *b) {
            let mut routes = vec![Vec::new(); n];
            for (p, mut cells) in pieces.into_iter().enumerate() {
                // Entered at its nearer end, then forth and back: the piece,
                // then reversed to its second cell.
                let dist = &from[owner[p]];
                if dist[cells[cells.len() - 1] as usize] < dist[cells[0] as usize] {
                    cells.reverse();
                }
                let mut route = cells.clone();
                route.extend(cells.iter().rev().skip(1).take(cells.len().saturating_sub(2)));
                routes[owner[p]] = route;
            }
            best = Some((slowest, routes));
        }
    }
    best.map(|(_, routes)| routes).unwrap_or_default()
}

fn plan(env: &Env, params: &DarpParams, scale: DarpScale, seed: u64) -> DarpPlan {
    let world = env.world();
    let grid = world.grid();
    let n_agents = env.n_agents();
    let tiling = match scale {
        DarpScale::Footprint => Tiling::blocks(world),
        DarpScale::Cell => Tiling::cells(grid),
    };
    let mega = MegaGrid::new(&tiling, grid);
    let agent_origins = origins(env, &mega);
    let darp_agents: Vec<usize> = (0..n_agents).filter(|&a| agent_origins[a].is_some()).collect();
    let origin_cells: Vec<usize> = darp_agents.iter().filter_map(|&a| agent_origins[a]).collect();
    let mut rng = stream_rng(seed, Stream::Exploration);
    // Several divisions (DARP's random factor makes each different) and the
    // one whose longest route is shortest: on maps of rooms joined by doors
    // DARP may not settle, and a lap longer than T leaves cells unseen.
    let mut best: Option<(usize, Candidate)> = None;
    let reindex = |division: DarpOutcome| {
        // Re-index the assignment from DARP's agents to the team's.
        let assignment: Vec<Option<usize>> =
            division.assignment.iter().map(|a| a.map(|k| darp_agents[k])).collect();
        DarpOutcome { assignment, ..division }
    };
    // A plan is as good as its slowest agent: the walk to its route plus the
    // steps until it has seen all of it (one lap of a cycle; one pass along
    // a piece of a shared tour, which it then walks back).
    let from_agents: Vec<Vec<u32>> = env.agent_cells().iter().map(|&c| distances(grid, c)).collect();
    let consider = |outcome: DarpOutcome, best: &mut Option<(usize, Candidate)>| {
        let candidate = routes_of(env, &mega, &tiling, outcome);
        let slowest = candidate
            .routes
            .iter()
            .zip(&from_agents)
            .zip(&candidate.entries)
            .map(|((route, dist), entry)| {
                let approach = match entry {
                    Some(entry) => dist[*entry as usize],
                    None => route.iter().map(|&c| dist[c as usize]).min().unwrap_or(0),
                };
                let pass = if entry.is_some() { route.len() / 2 + 1 } else { route.len() };
                approach as usize + pass
            })
            .max()
            .unwrap_or(0);
        if best.as_ref().is_none_or(|(b, _)| slowest < *b) {
            *best = Some((slowest, candidate));
        }
    };
    for _ in 0..params.divisions.max(1) {
        let division = divide(grid, &mega, &origin_cells, params, &mut rng);
        consider(reindex(division), &mut best);
    }
    if params.divisions > 1 && !origin_cells.is_empty() {
        // Balanced growth from the agents' origins, and from seeds spread
        // over the map with the regions then handed to the nearest agents
        // (when several agents start in one room, the room cannot hold
        // their fair shares, and someone must walk to another).
        consider(reindex(grow(&mega, &origin_cells)), &mut best);
        for &first in &origin_cells {
            let seeds = spread_seeds(&mega, first, origin_cells.len());
            if seeds.len() == origin_cells.len() {
                let grown = grow(&mega, &seeds);
                let owners = nearest_owners(&mega, &grown.assignment, &darp_agents, &from_agents);
                let assignment = grown.assignment.iter().map(|a| a.map(|k| owners[k])).collect();
                consider(DarpOutcome { assignment, ..grown }, &mut best);
            }
        }
    }
    // Where no division lets every agent finish its approach and one lap
    // within the episode (groups too few for the team on mazes, random
    // obstacles or shelf rows, so most cells hang off one agent's detours),
    // the team shares the seeing tour instead, each agent a piece of it: when
    // that finishes within the horizon, or else sees more of the map by its
    // end. Divisions that fit the horizon are kept as they were, and so is
    // SPEC §10's cell-scale planner, which divides whatever it takes.
    let horizon = env.world().config().horizon as usize;
    if scale == DarpScale::Footprint && best.as_ref().is_some_and(|(slowest, _)| *slowest > horizon) {
        let none = DarpOutcome {
            assignment: vec![None; mega.usable.len()],
            iterations: 0,
            threshold: 0,
            converged: false,
        };
        let mut shared = None;
        consider(none, &mut shared);
        if let (Some((slowest, candidate)), Some((_, division))) = (shared, &best) {
            let seen = |c: &Candidate| seen_within(env, &c.routes, &c.entries, &from_agents, horizon);
            if slowest <= horizon || seen(&candidate) > seen(division) {
                best = Some((slowest, candidate));
            }
        }
    }
    let Some((_, Candidate { outcome, regions, cycles, routes, entries })) = best else {
        unreachable!("at least one division is tried")
    };
    DarpPlan {
        mega: MegaGridSummary {
            height: mega.height,
            width: mega.width,
            unit: mega.unit,
            usable: mega.usable.clone(),
            tiling,
        },
        outcome,
        regions,
        cycles,
        routes,
        entries,
    }
}

/// The agent each region of `assignment` (regions `0..agents.len()`) goes
/// to: pairs taken nearest first (distance from the agent's cell to the
/// region's closest group anchor), each agent and region once.
fn nearest_owners(
    mega: &MegaGrid,
    assignment: &[Option<usize>],
    agents: &[usize],
    from_agents: &[Vec<u32>],
) -> Vec<usize> {
    let n = agents.len();
    let mut pairs = Vec::with_capacity(n * n);
    for region in 0..n {
        for (k, &agent) in agents.iter().enumerate() {
            let d = (0..assignment.len())
                .filter(|&m| assignment[m] == Some(region))
                .map(|m| from_agents[agent][mega.anchor(m) as usize])
                .min()
                .unwrap_or(u32::MAX);
            pairs.push((d, region, k));
        }
    }
    pairs.sort_unstable();
    let (mut owner, mut taken) = (vec![usize::MAX; n], vec![false; n]);
    for (_, region, k) in pairs {
        if owner[region] == usize::MAX && !taken[k] {
            owner[region] = k;
            taken[k] = true;
        }
    }
    owner
}

/// Marks in `seen` (one flag per map cell) every cell the footprint from `cell` sees.
fn mark_seen(world: &World, seen: &mut [bool], cell: u32) {
    let grid = world.grid();
    let (row, col) = grid.position(cell);
    for (r, c) in world.footprint(row, col) {
        seen[r * grid.width() + c] = true;
    }
}

/// The free cells a team sees within `horizon` steps walking `routes` as
/// the policy does: each agent to its entry (or its route's nearest cell),
/// then along the route for the steps that remain.
fn seen_within(
    env: &Env,
    routes: &[Vec<u32>],
    entries: &[Option<u32>],
    from: &[Vec<u32>],
    horizon: usize,
) -> usize {
    let world = env.world();
    let grid = world.grid();
    let mut seen = vec![false; grid.n_cells()];
    for ((route, entry), dist) in routes.iter().zip(entries).zip(from) {
        if route.is_empty() {
            continue;
        }
        let start = match entry {
            Some(e) => route.iter().position(|c| c == e).unwrap_or(0),
            None => (0..route.len()).min_by_key(|&p| dist[route[p] as usize]).unwrap_or(0),
        };
        let approach = dist[route[start] as usize] as usize;
        for k in 0..horizon.saturating_sub(approach).min(route.len()) {
            mark_seen(world, &mut seen, route[(start + k) % route.len()]);
        }
    }
    grid.free_cells().iter().filter(|&&c| seen[c as usize]).count()
}

/// A division with its regions, cycles and routes (detours added).
struct Candidate {
    outcome: DarpOutcome,
    regions: Vec<Vec<Vec<usize>>>,
    cycles: Vec<Vec<Vec<u32>>>,
    routes: Vec<Vec<u32>>,
    entries: Vec<Option<u32>>,
}

fn routes_of(env: &Env, mega: &MegaGrid, tiling: &Tiling, outcome: DarpOutcome) -> Candidate {
    let grid = env.world().grid();
    let n_agents = env.n_agents();
    let mut regions = Vec::with_capacity(n_agents);
    let mut cycles = Vec::with_capacity(n_agents);
    let mut routes = Vec::with_capacity(n_agents);
    for agent in 0..n_agents {
        let components = region_components(mega, &outcome.assignment, agent);
        let agent_cycles: Vec<Vec<u32>> = components.iter().map(|c| stc_cycle(mega, c, tiling)).collect();
        let mut route = Vec::new();
        for cycle in &agent_cycles {
            for &cell in cycle {
                push_stitched(grid, &mut route, cell);
            }
        }
        close_loop(grid, &mut route);
        regions.push(components);
        cycles.push(agent_cycles);
        routes.push(route);
    }
    // Agents DARP gave no region (more agents than usable groups, or a map
    // of one-cell corridors with none) share one tour that sees every cell
    // they can reach, each patrolling a piece of it.
    let regionless: Vec<usize> = (0..n_agents).filter(|&a| routes[a].is_empty()).collect();
    let mut shared = vec![false; n_agents];
    if !regionless.is_empty() {
        for (agent, route) in regionless.iter().zip(shared_tour(env, &regionless)) {
            routes[*agent] = route;
            close_loop(grid, &mut routes[*agent]);
            shared[*agent] = true;
        }
    }
    add_detours(env, &mut routes);
    let entries = (0..n_agents).map(|agent| shared[agent].then(|| routes[agent][0])).collect();
    Candidate { outcome, regions, cycles, routes, entries }
}

/// Attaches every free cell no route sees to the nearest route, which then
/// visits it at the attachment point.
fn add_detours(env: &Env, routes: &mut [Vec<u32>]) {
    let world = env.world();
    let grid = world.grid();
    let mut seen = vec![false; grid.n_cells()];
    for route in routes.iter() {
        for &cell in route {
            mark_seen(world, &mut seen, cell);
        }
    }
    // Multi-source search from every route cell: nearest (agent, position).
    let mut owner: Vec<Option<(usize, usize)>> = vec![None; grid.n_cells()];
    let mut queue = std::collections::VecDeque::new();
    for (agent, route) in routes.iter().enumerate() {
        for (p, &cell) in route.iter().enumerate() {
            if owner[cell as usize].is_none() {
                owner[cell as usize] = Some((agent, p));
                queue.push_back(cell);
            }
        }
    }
    while let Some(cell) = queue.pop_front() {
        let (row, col) = grid.position(cell);
        for action in grid.available(row, col).iter() {
            if let Some(next) = grid.apply(cell, action)
                && owner[next as usize].is_none()
            {
                owner[next as usize] = owner[cell as usize];
                queue.push_back(next);
            }
        }
    }
    let mut attached: Vec<Vec<(usize, u32)>> = vec![Vec::new(); routes.len()];
    for &cell in grid.free_cells() {
        if !seen[cell as usize]
            && let Some((agent, p)) = owner[cell as usize]
        {
            attached[agent].push((p, cell));
        }
    }
    for (agent, mut targets) in attached.into_iter().enumerate() {
        if targets.is_empty() {
            continue;
        }
        targets.sort_unstable();
        let old = std::mem::take(&mut routes[agent]);
        let mut route = Vec::with_capacity(old.len() + 4 * targets.len());
        let mut next_target = 0;
        for (p, &cell) in old.iter().enumerate() {
            push_stitched(grid, &mut route, cell);
            while next_target < targets.len() && targets[next_target].0 == p {
                let target = targets[next_target].1;
                next_target += 1;
                if seen[target as usize] {
                    continue;
                }
                let start = route.len();
                push_stitched(grid, &mut route, target);
                for &c in &route[start.saturating_sub(1)..] {
                    mark_seen(world, &mut seen, c);
                }
            }
        }
        close_loop(grid, &mut route);
        routes[agent] = route;
    }
}

impl Policy for DarpPolicy {
    fn name(&self) -> &'static str {
        match self.scale {
            DarpScale::Footprint => "darp",
            DarpScale::Cell => "darp-cell",
        }
    }

    fn reset(&mut self, env: &Env, seed: u64) {
        let plan = plan(env, &self.params, self.scale, seed);
        let n_cells = env.world().grid().n_cells();
        self.position_on_route = plan
            .routes
            .iter()
            .map(|route| {
                let mut at = vec![u32::MAX; n_cells];
                for (p, &cell) in route.iter().enumerate().rev() {
                    at[cell as usize] = p as u32;
                }
                at
            })
            .collect();
        self.cursors = vec![None; env.n_agents()];
        self.plan = Some(plan);
    }

    fn act(&mut self, env: &Env, actions: &mut [Action]) -> Result<(), PolicyError> {
        check_slots(env, actions)?;
        if self.plan.is_none() || self.cursors.len() != env.n_agents() {
            self.reset(env, env.seed());
        }
        let Some(plan) = self.plan.as_ref() else { return Ok(()) };
        let grid = env.world().grid();
        for (agent, slot) in actions.iter_mut().enumerate() {
            let cell = env.agent_cells()[agent];
            let route = &plan.routes[agent];
            let entry = plan.entries[agent];
            if self.cursors[agent].is_none() && entry.is_none_or(|e| e == cell) {
                let p = self.position_on_route[agent][cell as usize];
                if p != u32::MAX {
                    self.cursors[agent] = Some(p as usize);
                }
            }
            *slot = match self.cursors[agent] {
                Some(mut p) => {
                    if route[p] == cell {
                        p = (p + 1) % route.len();
                    }
                    self.cursors[agent] = Some(p);
                    let target = route[p];
                    match move_between(grid, cell, target) {
                        Some(action) => action,
                        None => {
                            // Off the route (cannot happen on a stitched route): walk back.
                            self.paths.toward_nearest(grid, cell, |c| c == target)
                        }
                    }
                }
                // Not on the route yet: a shortest path to its entry, or to
                // its nearest cell.
                None => match entry {
                    Some(entry) => self.paths.toward_nearest(grid, cell, |c| c == entry),
                    None => {
                        let on_route = &self.position_on_route[agent];
                        self.paths.toward_nearest(grid, cell, |c| on_route[c as usize] != u32::MAX)
                    }
                },
            };
        }
        Ok(())
    }
}
