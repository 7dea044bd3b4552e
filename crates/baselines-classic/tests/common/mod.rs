//! What the integration tests share: worlds and one checked episode loop.

// Each test crate uses a part of this module.
#![allow(dead_code)]

use std::sync::Arc;

use env_grid::{Action, Env, EnvConfig, Grid, World};
use mvpm_policy::Policy;

/// One of the paper maps from `maps/`, with horizon T.
pub fn paper_world(name: &str, horizon: u32) -> Arc<World> {
    let path = format!("{}/../../maps/{name}.txt", env!("CARGO_MANIFEST_DIR"));
    let grid = Grid::parse(&std::fs::read_to_string(&path).unwrap(), &path).unwrap();
    Arc::new(World::new(grid, EnvConfig::new(horizon)).unwrap())
}

/// A map given as text, with horizon T.
pub fn text_world(text: &str, horizon: u32) -> Arc<World> {
    Arc::new(World::new(Grid::parse(text, "test").unwrap(), EnvConfig::new(horizon)).unwrap())
}

/// Plays `policy` on `env` (both already reset) to the horizon, asserting
/// that every action it picks is available; returns the coverage and the
/// longest run of steps in which some agent stayed put while unseen free
/// cells remained.
pub fn play(env: &mut Env, policy: &mut dyn Policy) -> (f64, u32) {
    let n_agents = env.n_agents();
    let mut actions = vec![Action::Stay; n_agents];
    let (mut still, mut longest_still) = (vec![0u32; n_agents], 0);
    while !env.is_done() {
        policy.act(env, &mut actions).unwrap();
        for (agent_idx, &a) in actions.iter().enumerate() {
            assert!(
                env.available_actions(agent_idx).unwrap().contains(a),
                "{} chose an unavailable action",
                policy.name()
            );
        }
        let unseen_left = env.info().n_covered() < env.info().n_free();
        env.step(&actions).unwrap();
        for (s, &a) in still.iter_mut().zip(&actions) {
            *s = if a == Action::Stay && unseen_left { *s + 1 } else { 0 };
            longest_still = longest_still.max(*s);
        }
    }
    (env.metrics().coverage_rate, longest_still)
}

/// SplitMix64, for the generators below (one proptest seed, a whole map).
pub struct Mix(pub u64);

impl Mix {
    pub fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    pub fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
}

pub fn render(height: usize, width: usize, free: &[bool]) -> String {
    let mut text = String::new();
    for r in 0..height {
        for c in 0..width {
            text.push(if free[r * width + c] { '.' } else { '#' });
        }
        text.push('\n');
    }
    text
}

/// A perfect maze (one path between any two places) of `rows × cols` maze
/// cells with corridors `wide` cells wide and walls one cell thick, by a
/// randomised depth-first search.
pub fn maze(rows: usize, cols: usize, wide: usize, seed: u64) -> String {
    let mut rng = Mix(seed);
    let pitch = wide + 1;
    let (height, width) = (rows * pitch - 1, cols * pitch - 1);
    let mut free = vec![false; height * width];
    let open_block = |free: &mut Vec<bool>, r0: usize, c0: usize, h: usize, w: usize| {
        for r in r0..r0 + h {
            for c in c0..c0 + w {
                free[r * width + c] = true;
            }
        }
    };
    let mut visited = vec![false; rows * cols];
    let mut stack = vec![0usize];
    visited[0] = true;
    open_block(&mut free, 0, 0, wide, wide);
    while let Some(&cell) = stack.last() {
        let (r, c) = (cell / cols, cell % cols);
        let mut next = Vec::new();
        if r > 0 && !visited[cell - cols] {
            next.push(cell - cols);
        }
        if r + 1 < rows && !visited[cell + cols] {
            next.push(cell + cols);
        }
        if c > 0 && !visited[cell - 1] {
            next.push(cell - 1);
        }
        if c + 1 < cols && !visited[cell + 1] {
            next.push(cell + 1);
        }
        if next.is_empty() {
            stack.pop();
            continue;
        }
        let n = next[rng.below(next.len())];
        let (nr, nc) = (n / cols, n % cols);
        visited[n] = true;
        open_block(&mut free, nr * pitch, nc * pitch, wide, wide);
        // The wall between the two maze cells.
        let (wr, wc, h, w) = if nr != r {
            (r.max(nr) * pitch - 1, c * pitch, 1, wide)
        } else {
            (r * pitch, c.max(nc) * pitch - 1, wide, 1)
        };
        open_block(&mut free, wr, wc, h, w);
        stack.push(n);
    }
    render(height, width, &free)
}
