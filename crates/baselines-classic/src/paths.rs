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
