//! The planners on held-out maps: generated maps of every family
//! (`env_grid::mapgen`), sizes 24 to 160 a side, square and not, teams of
//! 2 to 12. DARP's plan must see every free cell, and where its tours are
//! short enough for every agent to walk to its route and see all of it
//! within the horizon, the episode must see every free cell.

mod common;

use std::collections::VecDeque;
use std::sync::Arc;

use baselines_classic::{DarpPlan, DarpPolicy};
use env_grid::{Env, EnvConfig, Grid, MapFamily, MapSpec, World};
use mvpm_policy::Policy;

const HORIZON: u32 = 1000;

fn world(spec: MapSpec) -> Arc<World> {
    Arc::new(World::new(spec.generate().unwrap(), EnvConfig::new(HORIZON)).unwrap())
}

/// Steps of a shortest path from `from` to every cell (legal moves).
fn distances(grid: &Grid, from: u32) -> Vec<u32> {
    let mut dist = vec![u32::MAX; grid.n_cells()];
    dist[from as usize] = 0;
    let mut queue = VecDeque::from([from]);
    while let Some(cell) = queue.pop_front() {
        let (row, col) = grid.position(cell);
        for action in grid.available(row, col).iter() {
            if let Some(next) = grid.apply(cell, action)
                && dist[next as usize] == u32::MAX
            {
                dist[next as usize] = dist[cell as usize] + 1;
                queue.push_back(next);
            }
        }
    }
    dist
}

/// The step by which the slowest agent has walked to its route and seen
/// all of it: its approach (to its entry, or the route's nearest cell) plus
/// one lap of a cycle, or one pass along a piece of a shared tour.
fn finish_bound(env: &Env, plan: &DarpPlan) -> usize {
    let grid = env.world().grid();
    plan.routes
        .iter()
        .zip(&plan.entries)
        .zip(env.agent_cells())
        .map(|((route, entry), &cell)| {
            let dist = distances(grid, cell);
            let approach = match entry {
                Some(e) => dist[*e as usize],
                None => route.iter().map(|&c| dist[c as usize]).min().unwrap(),
            } as usize;
            approach + if entry.is_some() { route.len() / 2 + 1 } else { route.len() }
        })
        .max()
        .unwrap()
}

/// Whether the plan's routes, walked once, see every free cell.
fn routes_see_everything(world: &World, plan: &DarpPlan) -> bool {
    let grid = world.grid();
    let mut seen = vec![false; grid.n_cells()];
    for &cell in plan.routes.iter().flatten() {
        let (row, col) = grid.position(cell);
        for (r, c) in world.footprint(row, col) {
            seen[r * grid.width() + c] = true;
        }
    }
    grid.free_cells().iter().all(|&c| seen[c as usize])
}

#[test]
fn darp_sees_every_cell_of_held_out_maps_its_tours_can_reach_in_time() {
    let sizes = [(24, 24), (40, 96), (160, 48)];
    let mut full = 0;
    for (k, &family) in <MapFamily as strum::VariantArray>::VARIANTS.iter().enumerate() {
        for (s, &(width, height)) in sizes.iter().enumerate() {
            let spec = MapSpec {
                family,
                width,
                height,
                seed: 100 + (k * 3 + s) as u64,
                density: None,
                corridor: None,
            };
            let world = world(spec);
            for n in [2, 7, 12] {
                let mut env = Env::new(world.clone(), n).unwrap();
                env.reset(11);
                let mut policy = DarpPolicy::default();
                policy.reset(&env, 11);
                let plan = policy.plan().unwrap().clone();
                let what = format!("{family} {width}x{height} with {n} agents");
                assert!(routes_see_everything(&world, &plan), "{what}: a free cell no route sees");
                let bound = finish_bound(&env, &plan);
                let (coverage, _) = common::play(&mut env, &mut policy);
                if bound <= HORIZON as usize {
                    assert_eq!(coverage, 1.0, "{what}: every agent's tour ends by step {bound}");
                    full += 1;
                }
            }
        }
    }
    // The bound is no excuse: most of these teams can see everything in time.
    // 44 of 54 with this planner; 32 before it let a team share the seeing tour.
    assert!(full >= 42, "only {full} of 54 cases finish within the horizon");
}
