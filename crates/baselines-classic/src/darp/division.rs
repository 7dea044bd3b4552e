//! DARP's division of the usable groups among the agents, and the balanced
//! growth and spread seeds the planner tries beside it.

use std::collections::VecDeque;

use env_grid::Grid;
use rand::Rng;

use crate::paths::distances;

use super::MegaGrid;

/// Iteration budget and constants of the division.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DarpParams {
    /// Iterations before the division stops unconverged.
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
    /// Iterations run.
    pub iterations: u32,
    /// The balance threshold in force when it stopped.
    pub threshold: usize,
    /// Whether every region was connected and balanced within the threshold.
    pub converged: bool,
}

impl DarpOutcome {
    /// Region sizes in mega cells, per agent.
    pub fn sizes(&self, n_agents: usize) -> Vec<usize> {
        region_sizes(&self.assignment, n_agents)
    }
}

/// Region sizes in mega cells, per agent.
pub(super) fn region_sizes(assignment: &[Option<usize>], n_agents: usize) -> Vec<usize> {
    let mut sizes = vec![0; n_agents];
    for a in assignment.iter().flatten() {
        sizes[*a] += 1;
    }
    sizes
}

/// Largest minus smallest region.
pub(super) fn spread(sizes: &[usize]) -> usize {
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
pub(super) fn rebalance(
    mega: &MegaGrid,
    mut assignment: Vec<Option<usize>>,
    origins: &[usize],
) -> Vec<Option<usize>> {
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
pub(super) fn reconnect(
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
pub(super) fn connectivity_multiplier(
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
pub(super) fn mega_distances(mega: &MegaGrid, sources: &[usize]) -> Vec<f64> {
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
