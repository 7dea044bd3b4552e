//! "A warm `Env::step` does not allocate": counted by a global allocator.
//!
//! The environment's buffers (intruder list, the information map's union
//! scratch) grow to their working size during an episode; replaying the
//! same episode then must not allocate once. Only the test's own thread is
//! counted, so the harness's threads do not disturb the count.

use std::sync::Arc;

use counting_alloc::allocations;
use env_grid::seeding::{Stream, stream_rng};
use env_grid::{Action, Env, EnvConfig, Grid, World};

#[global_allocator]
static ALLOCATOR: counting_alloc::Counting = counting_alloc::Counting;

fn episode_actions(env: &mut Env, seed: u64) -> Vec<Vec<Action>> {
    env.reset(seed);
    let mut rng = stream_rng(seed, Stream::Exploration);
    let mut all = Vec::new();
    while !env.is_done() {
        let actions: Vec<Action> = env.action_masks().map(|m| m.sample(&mut rng)).collect();
        env.step(&actions).unwrap();
        all.push(actions);
    }
    all
}

#[test]
fn a_warm_step_does_not_allocate() {
    for (map, horizon, n_agents) in [("map2", 1000, 6), ("map3", 400, 9), ("map1", 300, 3)] {
        let path = format!("{}/../../maps/{map}.txt", env!("CARGO_MANIFEST_DIR"));
        let grid = Grid::parse(&std::fs::read_to_string(&path).unwrap(), &path).unwrap();
        let world = Arc::new(World::new(grid, EnvConfig::new(horizon)).unwrap());
        let mut env = Env::new(world, n_agents).unwrap();
        let actions = episode_actions(&mut env, 11);
        assert!(env.metrics().spawned > 0, "{map}: the episode should exercise intruders");
        env.reset(11);
        let n = allocations(|| {
            for step in &actions {
                env.step(step).unwrap();
            }
        });
        assert_eq!(n, 0, "{map} with {n_agents} agents: {n} allocations in a replayed episode");
    }
}

/// The counter does count: a fresh environment's first episode grows its buffers.
#[test]
fn a_cold_episode_does_allocate() {
    let path = format!("{}/../../maps/map2.txt", env!("CARGO_MANIFEST_DIR"));
    let grid = Grid::parse(&std::fs::read_to_string(&path).unwrap(), &path).unwrap();
    let world = Arc::new(World::new(grid, EnvConfig::new(1000)).unwrap());
    let mut env = Env::new(world, 6).unwrap();
    let n = allocations(|| {
        episode_actions(&mut env, 11);
    });
    assert!(n > 0);
}
