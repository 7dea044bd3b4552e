//! [`GreedyPolicy`]: coordinated greedy information gain.

use env_grid::seeding::{Stream, TieBreak, stream_rng};
use env_grid::{Action, Env};
use mvpm_policy::{Policy, PolicyError, check_slots};
use rand_chacha::ChaCha8Rng;

use crate::paths::Bfs;
use crate::pressed_for_time;

/// Coordinated greedy information gain (beyond the paper; after Machado et
/// al.'s greedy patrolling agents).
///
/// Each step the agents plan one after another. Agent i takes the available
/// move whose footprint has the largest information gain Σ e(λ) (SPEC §5;
/// never-seen cells above the maximum entropy, see `gain`),
/// counting only cells no teammate claimed earlier in the same step; ties go
/// to a uniform draw. While cells remain unseen, an agent with none in reach
/// takes the first step of a shortest path to the nearest cell that sees one
/// (frontier exploration, so the team covers the map); when no move gains
/// anything it heads for the cell with the best unclaimed footprint gain per
/// step of distance, so it never stays put while value remains elsewhere.
#[derive(Debug, Clone)]
pub struct GreedyPolicy {
    rng: ChaCha8Rng,
    /// Per information-map cell: the stamp of the step that claimed it.
    claimed: Vec<u32>,
    stamp: u32,
    paths: Bfs,
    /// Per information-map index of a free cell: the indices of its free
    /// 8-neighbours, `u32::MAX` for obstacles and the map's outside.
    neighbours: Vec<[u32; 8]>,
    /// Per information-map index: whether it is a free map cell. Only free
    /// cells are worth a look: an obstacle is never "covered" in the
    /// information map's sense, and counting it as never seen drew agents
    /// toward walls.
    free: Vec<bool>,
    /// Per information-map index: how many of the cell's 8 neighbours lie
    /// outside the map.
    outside: Vec<u8>,
    /// The extra value of a never-seen border cell (see [`BORDER_BONUS`]);
    /// 0 unless the team is pressed for time.
    border_bonus: f64,
}

/// Extra value of a never-seen cell whose 8 neighbours are all seen or
/// blocked (scaled by the fraction that are). Without it the team sweeps
/// diagonally through open space and leaves single cells along walls and
/// between sweeps, which a short horizon (map3, T = 400) has no time to
/// come back for: with obstacles no longer counted as unseen and frontier
/// targets claimed, map3 with 3 agents reaches full coverage in 38 of 50
/// episodes without it, 48 with 2.0, 46 with 1.0, 30 with 3.0 and 47 with
/// 6.0 (`mvpm eval --episodes 50 --seed 0`); 2.0 also gives map2 with 6
/// agents its best total reward of those but 0.0's.
const EDGE_BONUS: f64 = 2.0;

/// Extra value of a never-seen cell on the map's border (scaled by its
/// neighbours outside the map, 3 on a side, 5 in a corner), when the team is
/// pressed for time ([`pressed_for_time`]: map3 with 3 agents; no other paper
/// cell). The cells a short horizon leaves unseen are border strips and
/// corners the sweeps passed by; with the bonus map3 with 3 agents is fully
/// covered in 147 of 150 episodes (`mvpm eval --episodes 50`, seeds 0, 1, 2:
/// 50, 49, 48) against 145 without (48, 47, 50), and earns 2 % more (1458
/// against 1428 on seed 0); 4.0 covers fewer, 8.0 as many with less reward.
const BORDER_BONUS: f64 = 2.0;

impl Default for GreedyPolicy {
    fn default() -> Self {
        GreedyPolicy {
            rng: stream_rng(0, Stream::Exploration),
            claimed: Vec::new(),
            stamp: 0,
            paths: Bfs::default(),
            neighbours: Vec::new(),
            free: Vec::new(),
            outside: Vec::new(),
            border_bonus: 0.0,
        }
    }
}

impl GreedyPolicy {
    /// Unclaimed value of the footprint from `cell`: e(λ) per seen cell, and
    /// 1 + max e (plus the edge bonus) per never-seen cell, so that a first
    /// look always outweighs a second one. (With the paper's −λ ln λ, which
    /// peaks at 1/e, an unseen cell at λ = 0.5 would otherwise be worth less
    /// than one seen 0.37·T steps ago, and a greedy team could leave corners
    /// unseen forever.)
    fn gain(&self, env: &Env, cell: u32) -> f64 {
        let world = env.world();
        let entropy = world.config().entropy;
        let unseen = 1.0 + entropy.max_on(world.config().lambda_max);
        let info = env.info();
        world
            .footprint_indices(cell)
            .iter()
            .filter(|&&c| self.free[c as usize] && self.claimed[c as usize] != self.stamp)
            .map(|&c| {
                let c = c as usize;
                if info.is_covered(c) {
                    entropy.value(info.lambda(c))
                } else {
                    unseen
                        + EDGE_BONUS * self.enclosure(env, c)
                        + self.border_bonus * f64::from(self.outside[c]) / 3.0
                }
            })
            .sum()
    }

    /// Fraction of a free cell's 8 neighbours that are seen, blocked or
    /// outside the map.
    fn enclosure(&self, env: &Env, info_index: usize) -> f64 {
        let info = env.info();
        let closed = self.neighbours[info_index]
            .iter()
            .filter(|&&n| n == u32::MAX || info.is_covered(n as usize))
            .count();
        closed as f64 / 8.0
    }

    /// Whether the footprint from `cell` holds a never-seen, unclaimed cell.
    fn sees_new(&self, env: &Env, cell: u32) -> bool {
        let info = env.info();
        env.world().footprint_indices(cell).iter().any(|&c| {
            self.free[c as usize] && !info.is_covered(c as usize) && self.claimed[c as usize] != self.stamp
        })
    }

    /// The first move of a shortest path from `start` to the nearest cell
    /// that sees a never-seen, unclaimed cell (frontier exploration). The
    /// never-seen cells that target sees are claimed for this step, so a
    /// teammate planning after this agent heads for another frontier instead
    /// of following it there.
    fn head_for_frontier(&mut self, env: &Env, start: u32) -> Action {
        let mut paths = std::mem::take(&mut self.paths);
        let grid = env.world().grid();
        let found = paths.nearest(grid, start, |cell| self.sees_new(env, cell)).or_else(|| {
            // Every frontier is some teammate's target: share the nearest one.
            let info = env.info();
            paths.nearest(grid, start, |cell| {
                env.world()
                    .footprint_indices(cell)
                    .iter()
                    .any(|&c| self.free[c as usize] && !info.is_covered(c as usize))
            })
        });
        self.paths = paths;
        let Some((target, first)) = found else { return Action::Stay };
        let info = env.info();
        for &c in env.world().footprint_indices(target) {
            if self.free[c as usize] && !info.is_covered(c as usize) {
                self.claimed[c as usize] = self.stamp;
            }
        }
        first
    }

    /// The first move of a shortest path from `start` to the reachable cell
    /// with the largest unclaimed footprint gain per step, gain / (1 + d).
    fn head_for_value(&mut self, env: &Env, start: u32) -> Action {
        let mut paths = std::mem::take(&mut self.paths);
        let (mut best_score, mut best_cell) = (0.0, start);
        let grid = env.world().grid();
        paths.run_moves(grid, &[start], |cell, d| {
            let score = if d > 0 { self.gain(env, cell) / f64::from(1 + d) } else { 0.0 };
            if score > best_score {
                (best_score, best_cell) = (score, cell);
            }
            false
        });
        let best_move = paths.first_move(grid, start, best_cell);
        self.paths = paths;
        best_move
    }
}

/// Per information-map index: whether it stands for a free map cell.
fn free_cells(env: &Env) -> Vec<bool> {
    let world = env.world();
    let mut free = vec![false; env.info().n_cells()];
    for &cell in world.grid().free_cells() {
        free[world.info_index(cell)] = true;
    }
    free
}

/// Per information-map index: the indices of the free 8-neighbours of the
/// map cell it stands for (`u32::MAX` elsewhere).
fn free_neighbours(env: &Env) -> Vec<[u32; 8]> {
    let world = env.world();
    let grid = world.grid();
    let mut neighbours = vec![[u32::MAX; 8]; env.info().n_cells()];
    for cell in 0..grid.n_cells() as u32 {
        let (row, col) = grid.position(cell);
        let list = &mut neighbours[world.info_index(cell)];
        for (slot, action) in Action::ALL.iter().filter(|a| **a != Action::Stay).enumerate() {
            let (dr, dc) = action.delta();
            if let Some((r, c)) = grid.neighbour(row, col, dr, dc).filter(|&(r, c)| grid.is_free(r, c)) {
                list[slot] = world.info_index((r * grid.width() + c) as u32) as u32;
            }
        }
    }
    neighbours
}

/// Per information-map index: the number of the map cell's 8 neighbours
/// that lie outside the map.
fn outside_neighbours(env: &Env) -> Vec<u8> {
    let world = env.world();
    let grid = world.grid();
    let mut outside = vec![0u8; env.info().n_cells()];
    for cell in 0..grid.n_cells() as u32 {
        let (row, col) = grid.position(cell);
        outside[world.info_index(cell)] = Action::ALL
            .iter()
            .filter(|a| **a != Action::Stay)
            .filter(|a| {
                let (dr, dc) = a.delta();
                grid.neighbour(row, col, dr, dc).is_none()
            })
            .count() as u8;
    }
    outside
}

impl Policy for GreedyPolicy {
    fn name(&self) -> &'static str {
        "greedy"
    }

    fn reset(&mut self, env: &Env, seed: u64) {
        self.rng = stream_rng(seed, Stream::Exploration);
        self.claimed.clear();
        self.claimed.resize(env.info().n_cells(), 0);
        self.stamp = 0;
        self.neighbours = free_neighbours(env);
        self.free = free_cells(env);
        self.outside = outside_neighbours(env);
        self.border_bonus = if pressed_for_time(env) { BORDER_BONUS } else { 0.0 };
    }

    fn act(&mut self, env: &Env, actions: &mut [Action]) -> Result<(), PolicyError> {
        check_slots(env, actions)?;
        if self.claimed.len() != env.info().n_cells() {
            self.claimed = vec![0; env.info().n_cells()];
            self.neighbours = free_neighbours(env);
            self.free = free_cells(env);
            self.outside = outside_neighbours(env);
        }
        self.stamp = self.stamp.wrapping_add(1);
        if self.stamp == 0 {
            self.claimed.fill(0);
            self.stamp = 1;
        }
        let world = env.world();
        let grid = world.grid();
        for (agent_idx, action) in actions.iter_mut().enumerate() {
            let cell = env.agent_cells()[agent_idx];
            let (row, col) = grid.position(cell);
            let mut pick = TieBreak::new(Action::Stay, f64::NEG_INFINITY, 1e-12);
            for candidate in grid.available(row, col).iter() {
                let Some(target) = grid.apply(cell, candidate) else { continue };
                pick.offer(candidate, self.gain(env, target), &mut self.rng);
            }
            let mut best = pick.best();
            let unseen_left = env.info().n_covered() < env.info().n_free();
            let new_nearby = grid
                .available(row, col)
                .iter()
                .filter_map(|a| grid.apply(cell, a))
                .any(|target| self.sees_new(env, target));
            if unseen_left && !new_nearby {
                best = self.head_for_frontier(env, cell);
            } else if pick.score() <= 1e-12 {
                best = self.head_for_value(env, cell);
            }
            let target = grid.apply(cell, best).unwrap_or(cell);
            for &c in world.footprint_indices(target) {
                self.claimed[c as usize] = self.stamp;
            }
            *action = best;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use std::sync::Arc;

    use env_grid::{EnvConfig, Grid, World};

    use super::*;

    #[test]
    fn border_cells_are_worth_more_only_when_the_team_is_pressed() {
        let text = ".".repeat(30) + "\n" + &".".repeat(30) + "\n" + &".".repeat(30) + "\n";
        let grid = Grid::parse(&text, "strip").unwrap();
        for (horizon, pressed) in [(20, true), (1000, false)] {
            let world = Arc::new(World::new(grid.clone(), EnvConfig::new(horizon)).unwrap());
            let env = Env::new(Arc::clone(&world), 1).unwrap();
            let mut greedy = GreedyPolicy::default();
            greedy.reset(&env, 0);
            assert_eq!(greedy.border_bonus > 0.0, pressed, "T = {horizon}");
            let at = |row: usize, col: usize| greedy.outside[world.info_index((row * 30 + col) as u32)];
            assert_eq!((at(0, 0), at(0, 5), at(1, 5), at(2, 29)), (5, 3, 0, 5));
        }
    }

    #[test]
    fn never_seen_obstacles_are_worth_nothing() {
        // Every free cell is seen from the middle of the 3 × 3 room; the
        // wall to its right never is (S_c stays 0 for an unseen obstacle),
        // and used to count as three never-seen cells from the room's right
        // column, drawing agents toward walls.
        let grid = Grid::parse("...##\n...##\n...##\n", "room").unwrap();
        let world = Arc::new(World::new(grid, EnvConfig::new(20)).unwrap());
        let mut env = Env::new(Arc::clone(&world), 1).unwrap();
        let seed = (0..500u64)
            .find(|&s| {
                env.reset(s);
                env.agent_cells()[0] == 6
            })
            .expect("some seed starts the agent in the middle");
        env.reset(seed);
        let mut greedy = GreedyPolicy::default();
        greedy.reset(&env, seed);
        greedy.stamp = 1;
        assert_eq!(env.info().n_covered(), env.info().n_free());
        let right_column = 7; // (1, 2)
        assert!(!greedy.sees_new(&env, right_column), "only obstacles are unseen from there");
        let unseen = 1.0 + world.config().entropy.max_on(world.config().lambda_max);
        assert!(greedy.gain(&env, right_column) < unseen, "gain {}", greedy.gain(&env, right_column));
    }
}
