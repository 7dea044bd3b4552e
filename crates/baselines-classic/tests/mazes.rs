//! Footprint DARP on large perfect mazes of one-cell corridors between
//! one-cell walls (40–70 cells a side, 3 agents, T = 1000): wherever GBNN
//! sees every free cell, DARP must too, and every agent must patrol (none
//! idles while the others do the work).

mod common;

use std::sync::Arc;

use baselines_classic::DarpPolicy;
use common::maze;
use env_grid::{Env, EnvConfig, Grid, World};
use mvpm_policy::Policy;

fn world(text: &str) -> Arc<World> {
    Arc::new(World::new(Grid::parse(text, "maze").unwrap(), EnvConfig::new(1000)).unwrap())
}

/// Coverage of `policy` on `world` with 3 agents, and per agent the
/// distinct cells it stood on.
fn run(world: &Arc<World>, policy: &mut dyn Policy, seed: u64) -> (f64, Vec<usize>) {
    let mut env = Env::new(Arc::clone(world), 3).unwrap();
    env.reset(seed);
    policy.reset(&env, seed);
    let mut visited = vec![std::collections::BTreeSet::new(); 3];
    let mut actions = vec![env_grid::Action::Stay; 3];
    while !env.is_done() {
        for (agent, &cell) in env.agent_cells().iter().enumerate() {
            visited[agent].insert(cell);
        }
        policy.act(&env, &mut actions).unwrap();
        env.step(&actions).unwrap();
    }
    (env.metrics().coverage_rate, visited.iter().map(|v| v.len()).collect())
}

#[test]
fn darp_patrols_corridor_mazes_with_every_agent() {
    let mut failures = Vec::new();
    for (k, (rows, cols)) in
        [(21, 31), (25, 25), (20, 35), (35, 20), (30, 30), (33, 27)].into_iter().enumerate()
    {
        let seed = 1000 + k as u64;
        let text = maze(rows, cols, 1, seed);
        let world = world(&text);
        let n_free = world.grid().free_cells().len();
        let (gbnn, _) =
            run(&world, baselines_classic::policy(mvpm_policy::ClassicAlgorithm::Gbnn).as_mut(), seed);
        let (darp, visited) = run(&world, &mut DarpPolicy::default(), seed);
        eprintln!(
            "maze {rows}x{cols} ({} free): gbnn {gbnn:.3}, darp {darp:.3}, cells per agent {visited:?}",
            n_free
        );
        if gbnn == 1.0 && darp < 1.0 {
            failures.push(format!("{rows}×{cols} maze (seed {seed}): darp covers {darp:.3}, gbnn 1.000"));
        }
        // A patrolling agent walks a share of the maze: a tenth of its
        // fair third at least.
        if let Some(agent) = visited.iter().position(|&v| v < n_free / 30) {
            failures.push(format!(
                "{rows}×{cols} maze (seed {seed}): agent {agent} stood on only {} cells",
                visited[agent]
            ));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
