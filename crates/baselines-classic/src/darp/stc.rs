//! One Spanning Tree Coverage cycle per region, and where each agent starts.

use std::collections::VecDeque;

use env_grid::Env;

use crate::paths::distances;

use super::{MegaGrid, Tiling};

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
