//! Breadth-first search, the one search every planner's fallback and DARP's
//! geometry use: over the map's legal moves, or over any graph of `u32`
//! nodes whose neighbours the caller lists.

use env_grid::{Action, Grid};

const UNSEEN: u32 = u32::MAX;

/// Scratch for breadth-first searches: after a search, the distance from the
/// nearest source and the parent of every reached node.
#[derive(Debug, Clone, Default)]
pub(crate) struct Bfs {
    distance: Vec<u32>,
    parent: Vec<u32>,
    queue: Vec<u32>,
}

impl Bfs {
    /// Searches `n_nodes` nodes from `sources` (distance 0), expanding a node
    /// with `neighbours(node, push)`, which calls `push` for each neighbour
    /// in the order they are to be explored. Every reached node is handed to
    /// `visit(node, distance)` in order of distance (sources included); the
    /// search stops at the first node for which `visit` returns `true`, and
    /// returns it.
    pub(crate) fn run(
        &mut self,
        n_nodes: usize,
        sources: &[u32],
        mut neighbours: impl FnMut(u32, &mut dyn FnMut(u32)),
        mut visit: impl FnMut(u32, u32) -> bool,
    ) -> Option<u32> {
        self.distance.clear();
        self.distance.resize(n_nodes, UNSEEN);
        self.parent.clear();
        self.parent.resize(n_nodes, UNSEEN);
        self.queue.clear();
        for &source in sources {
            if self.distance[source as usize] == UNSEEN {
                self.distance[source as usize] = 0;
                self.parent[source as usize] = source;
                self.queue.push(source);
            }
        }
        let mut head = 0;
        while head < self.queue.len() {
            let node = self.queue[head];
            head += 1;
            let d = self.distance[node as usize];
            if visit(node, d) {
                return Some(node);
            }
            let (distance, parent, queue) = (&mut self.distance, &mut self.parent, &mut self.queue);
            neighbours(node, &mut |next| {
                if distance[next as usize] == UNSEEN {
                    distance[next as usize] = d + 1;
                    parent[next as usize] = node;
                    queue.push(next);
                }
            });
        }
        None
    }

    /// The nodes from a source to `node` along the last search's parents,
    /// both ends included (empty if `node` was not reached).
    pub(crate) fn path_to(&self, node: u32) -> Vec<u32> {
        if self.parent.get(node as usize).is_none_or(|&p| p == UNSEEN) {
            return Vec::new();
        }
        let mut path = vec![node];
        let mut at = node;
        while self.parent[at as usize] != at {
            at = self.parent[at as usize];
            path.push(at);
        }
        path.reverse();
        path
    }

    /// Searches the map's legal moves from `sources` (see [`Bfs::run`]).
    pub(crate) fn run_moves(
        &mut self,
        grid: &Grid,
        sources: &[u32],
        visit: impl FnMut(u32, u32) -> bool,
    ) -> Option<u32> {
        self.run(grid.n_cells(), sources, |cell, push| legal_moves(grid, cell, push), visit)
    }

    /// The first move from `start` toward `cell` along the last search's
    /// parents (`Stay` if `cell` is `start` or was not reached).
    pub(crate) fn first_move(&self, grid: &Grid, start: u32, cell: u32) -> Action {
        let path = self.path_to(cell);
        match path.as_slice() {
            [first, second, ..] if *first == start => {
                move_between(grid, *first, *second).unwrap_or(Action::Stay)
            }
            _ => Action::Stay,
        }
    }

    /// The first move of a shortest path from `start` to the nearest other
    /// cell where `found` holds (`Stay` when none is reachable).
    /// The nearest cell (one move or more away) where `found` holds, and
    /// the first move of a shortest path to it.
    pub(crate) fn nearest(
        &mut self,
        grid: &Grid,
        start: u32,
        mut found: impl FnMut(u32) -> bool,
    ) -> Option<(u32, Action)> {
        let cell = self.run_moves(grid, &[start], |cell, d| d > 0 && found(cell))?;
        Some((cell, self.first_move(grid, start, cell)))
    }

    pub(crate) fn toward_nearest(
        &mut self,
        grid: &Grid,
        start: u32,
        mut found: impl FnMut(u32) -> bool,
    ) -> Action {
        match self.run_moves(grid, &[start], |cell, d| d > 0 && found(cell)) {
            Some(cell) => self.first_move(grid, start, cell),
            None => Action::Stay,
        }
    }
}

/// The cells one legal move from `cell`, in action order.
pub(crate) fn legal_moves(grid: &Grid, cell: u32, push: &mut dyn FnMut(u32)) {
    let (row, col) = grid.position(cell);
    for action in grid.available(row, col).iter() {
        if let Some(next) = grid.apply(cell, action) {
            push(next);
        }
    }
}

/// Geodesic distances (legal moves) from `from` to every map cell.
pub(crate) fn distances(grid: &Grid, from: u32) -> Vec<u32> {
    let mut bfs = Bfs::default();
    bfs.run_moves(grid, &[from], |_, _| false);
    bfs.distance
}

/// A shortest path of legal moves from `from` to `to`, both included
/// (`[from]` when they are equal, empty when `to` is unreachable).
pub(crate) fn shortest_path(grid: &Grid, from: u32, to: u32) -> Vec<u32> {
    let mut bfs = Bfs::default();
    match bfs.run_moves(grid, &[from], |cell, _| cell == to) {
        Some(_) => bfs.path_to(to),
        None => Vec::new(),
    }
}

/// The move from `from` to the neighbouring cell `to`, if one is legal.
pub(crate) fn move_between(grid: &Grid, from: u32, to: u32) -> Option<Action> {
    if from == to {
        return Some(Action::Stay);
    }
    let (row, col) = grid.position(from);
    grid.available(row, col).iter().find(|&a| grid.apply(from, a) == Some(to))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paths_go_around_walls_and_first_moves_start_them() {
        let grid = Grid::parse(".....\n.###.\n.....\n", "t").unwrap();
        let (from, to) = (5 * 2 + 2, 2);
        let path = shortest_path(&grid, from, to);
        assert_eq!(path.first(), Some(&from));
        assert_eq!(path.last(), Some(&to));
        assert_eq!(path.len() as u32 - 1, distances(&grid, from)[to as usize]);
        for pair in path.windows(2) {
            assert!(move_between(&grid, pair[0], pair[1]).is_some());
        }
        let mut bfs = Bfs::default();
        let first = bfs.toward_nearest(&grid, from, |cell| cell == to);
        assert_eq!(grid.apply(from, first), Some(path[1]));
        assert_eq!(shortest_path(&grid, from, from), vec![from]);
        assert_eq!(bfs.toward_nearest(&grid, from, |_| false), Action::Stay);
    }
}
