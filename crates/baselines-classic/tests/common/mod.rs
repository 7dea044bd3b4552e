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
