//! Breadth-first search over legal moves, shared by the planners' fallbacks.

use env_grid::{Action, Grid};

/// Scratch for a breadth-first search from one cell over the moves the grid
/// allows, remembering for every reached cell the first move of a shortest
/// path to it.
#[derive(Debug, Clone, Default)]
pub(crate) struct FirstMoves {
    distance: Vec<u32>,
    first_move: Vec<u8>,
    queue: Vec<u32>,
}

impl FirstMoves {
    /// Visits every cell reachable from `start` in order of distance (start
    /// excluded), calling `visit(cell, distance, first_move)`; stops early
    /// when `visit` returns `true`.
    pub(crate) fn search(
        &mut self,
        grid: &Grid,
        start: u32,
        mut visit: impl FnMut(u32, u32, Action) -> bool,
    ) {
        self.distance.clear();
        self.distance.resize(grid.n_cells(), u32::MAX);
        self.first_move.clear();
        self.first_move.resize(grid.n_cells(), 0);
        self.queue.clear();
        self.distance[start as usize] = 0;
        self.queue.push(start);
        let mut head = 0;
        while head < self.queue.len() {
            let cell = self.queue[head];
            head += 1;
            let d = self.distance[cell as usize];
            if d > 0 && visit(cell, d, Action::ALL[usize::from(self.first_move[cell as usize])]) {
                return;
            }
            let (row, col) = grid.position(cell);
            for action in grid.available(row, col).iter() {
                let Some(next) = grid.apply(cell, action) else { continue };
                if self.distance[next as usize] == u32::MAX {
                    self.distance[next as usize] = d + 1;
                    self.first_move[next as usize] =
                        if d == 0 { action.index() } else { self.first_move[cell as usize] };
                    self.queue.push(next);
                }
            }
        }
    }
}

impl FirstMoves {
    /// The first move of a shortest path from `start` to the nearest other
    /// cell where `found` holds (`Stay` when none is reachable).
    pub(crate) fn toward_nearest(
        &mut self,
        grid: &Grid,
        start: u32,
        mut found: impl FnMut(u32) -> bool,
    ) -> Action {
        let mut toward = Action::Stay;
        self.search(grid, start, |cell, _, first_move| {
            let hit = found(cell);
            if hit {
                toward = first_move;
            }
            hit
        });
        toward
    }
}

/// A shortest path of legal moves from `from` to `to`, both included
/// (`[from]` when they are equal, empty when `to` is unreachable).
pub(crate) fn shortest_path(grid: &Grid, from: u32, to: u32) -> Vec<u32> {
    if from == to {
        return vec![from];
    }
    let mut parent = vec![u32::MAX; grid.n_cells()];
    parent[from as usize] = from;
    let mut queue = std::collections::VecDeque::from([from]);
    while let Some(cell) = queue.pop_front() {
        let (row, col) = grid.position(cell);
        for action in grid.available(row, col).iter() {
            let Some(next) = grid.apply(cell, action) else { continue };
            if parent[next as usize] != u32::MAX {
                continue;
            }
            parent[next as usize] = cell;
            if next == to {
                let mut path = vec![to];
                let mut at = to;
                while at != from {
                    at = parent[at as usize];
                    path.push(at);
                }
                path.reverse();
                return path;
            }
            queue.push_back(next);
        }
    }
    Vec::new()
}

/// The move from `from` to the neighbouring cell `to`, if one is legal.
pub(crate) fn move_between(grid: &Grid, from: u32, to: u32) -> Option<Action> {
    if from == to {
        return Some(Action::Stay);
    }
    let (row, col) = grid.position(from);
    grid.available(row, col).iter().find(|&a| grid.apply(from, a) == Some(to))
}
