//! DARP's division and STC's cycles on the paper maps, and the planner on
//! maps DARP cannot divide well.

mod common;

use std::collections::HashSet;
use std::sync::Arc;

use baselines_classic::DarpPolicy;
use common::{paper_world, play, text_world};
use env_grid::{Env, Grid, World};
use mvpm_policy::Policy;

const PAPER: [(&str, u32); 3] = [("map1", 1000), ("map2", 1000), ("map3", 400)];

fn legal(grid: &Grid, from: u32, to: u32) -> bool {
    let (row, col) = grid.position(from);
    grid.available(row, col).iter().any(|a| grid.apply(from, a) == Some(to))
}

#[test]
fn cell_scale_regions_partition_the_mega_cells_connected_and_balanced() {
    for (map, horizon) in PAPER {
        let world = paper_world(map, horizon);
        for n_agents in [3, 6, 9] {
            let mut env = Env::new(Arc::clone(&world), n_agents).unwrap();
            env.reset(11);
            let mut darp = DarpPolicy::cell();
            darp.reset(&env, 11);
            let plan = darp.plan().unwrap();
            let outcome = &plan.outcome;
            for (m, owner) in outcome.assignment.iter().enumerate() {
                assert_eq!(owner.is_some(), plan.mega.usable[m], "{map}/{n_agents}: mega cell {m}");
            }
            let sizes = outcome.sizes(n_agents);
            let spread = sizes.iter().max().unwrap() - sizes.iter().min().unwrap();
            assert!(
                outcome.converged,
                "{map}/{n_agents}: no convergence in {} iterations",
                outcome.iterations
            );
            assert!(
                spread <= outcome.threshold,
                "{map}/{n_agents}: sizes {sizes:?}, threshold {}",
                outcome.threshold
            );
            // The threshold starts at 1% of the cells and was relaxed at most a few cells.
            let usable = plan.mega.usable.iter().filter(|&&u| u).count();
            assert!(
                outcome.threshold <= usable / 100 + 8,
                "{map}/{n_agents}: threshold {}",
                outcome.threshold
            );
            for (agent, components) in plan.regions.iter().enumerate() {
                assert_eq!(components.len(), 1, "{map}/{n_agents}: region {agent} is not connected");
            }
        }
    }
}

#[test]
fn footprint_regions_partition_the_usable_groups_connected() {
    for (map, horizon) in PAPER {
        let world = paper_world(map, horizon);
        for n_agents in [3, 6, 9] {
            let mut env = Env::new(Arc::clone(&world), n_agents).unwrap();
            env.reset(11);
            let mut darp = DarpPolicy::default();
            darp.reset(&env, 11);
            let plan = darp.plan().unwrap();
            assert_eq!(plan.mega.unit, 3, "radius 1: 3 × 3 sensing blocks");
            for (m, owner) in plan.outcome.assignment.iter().enumerate() {
                assert_eq!(owner.is_some(), plan.mega.usable[m], "{map}/{n_agents}: group {m}");
            }
            for (agent, components) in plan.regions.iter().enumerate() {
                assert_eq!(components.len(), 1, "{map}/{n_agents}: region {agent} is not connected");
            }
            // Most of the map lies in usable groups (the rest is seen by detours).
            let usable = plan.mega.usable.iter().filter(|&&u| u).count();
            assert!(usable * 36 >= world.grid().free_cells().len() * 8 / 10, "{map}: {usable} usable groups");
        }
    }
}

#[test]
fn each_footprint_cycle_visits_every_block_of_its_region_at_its_viewpoint() {
    for (map, horizon) in PAPER {
        let world = paper_world(map, horizon);
        for n_agents in [3, 6, 9] {
            let mut env = Env::new(Arc::clone(&world), n_agents).unwrap();
            env.reset(5);
            let mut darp = DarpPolicy::default();
            darp.reset(&env, 5);
            let plan = darp.plan().unwrap();
            let tiling = &plan.mega.tiling;
            for (agent, (components, cycles)) in plan.regions.iter().zip(&plan.cycles).enumerate() {
                for (component, cycle) in components.iter().zip(cycles) {
                    let expected: HashSet<u32> = component
                        .iter()
                        .flat_map(|&m| {
                            let (r, c) = (2 * (m / plan.mega.width), 2 * (m % plan.mega.width));
                            [(r, c), (r, c + 1), (r + 1, c), (r + 1, c + 1)]
                        })
                        .map(|(r, c)| {
                            tiling.viewpoint(r, c).expect("a usable group's blocks have viewpoints")
                        })
                        .collect();
                    let visited: HashSet<u32> = cycle.iter().copied().collect();
                    assert_eq!(visited.len(), cycle.len(), "{map}/{n_agents}/{agent}: a block twice");
                    assert_eq!(visited, expected, "{map}/{n_agents}/{agent}: not every block");
                    // Consecutive viewpoints are a few moves apart (neighbouring blocks).
                    let grid = world.grid();
                    for k in 0..cycle.len() {
                        let ((ra, ca), (rb, cb)) =
                            (grid.position(cycle[k]), grid.position(cycle[(k + 1) % cycle.len()]));
                        assert!(
                            ra.abs_diff(rb).max(ca.abs_diff(cb)) <= 4,
                            "{map}/{n_agents}/{agent}: blocks apart"
                        );
                    }
                }
            }
            // Every block's viewpoint sees all of its free cells.
            for br in 0..tiling.height {
                for bc in 0..tiling.width {
                    let Some(v) = tiling.viewpoint(br, bc) else { continue };
                    let (r, c) = world.grid().position(v);
                    let seen = world.footprint(r, c);
                    let rows = (br * 3).saturating_sub(tiling.offset.0)
                        ..((br + 1) * 3).saturating_sub(tiling.offset.0).min(world.grid().height());
                    for row in rows {
                        let cols = (bc * 3).saturating_sub(tiling.offset.1)
                            ..((bc + 1) * 3).saturating_sub(tiling.offset.1).min(world.grid().width());
                        for col in cols {
                            if world.grid().is_free(row, col) {
                                assert!(
                                    seen.contains(&(row, col)),
                                    "{map}: block ({br}, {bc}) viewpoint misses ({row}, {col})"
                                );
                            }
                        }
                    }
                }
            }
        }
    }
}

#[test]
fn each_cell_scale_stc_cycle_is_a_closed_loop_through_its_region() {
    for (map, horizon) in PAPER {
        let world = paper_world(map, horizon);
        let grid = world.grid();
        for n_agents in [3, 6, 9] {
            let mut env = Env::new(Arc::clone(&world), n_agents).unwrap();
            env.reset(5);
            let mut darp = DarpPolicy::cell();
            darp.reset(&env, 5);
            let plan = darp.plan().unwrap();
            for (agent, (components, cycles)) in plan.regions.iter().zip(&plan.cycles).enumerate() {
                for (component, cycle) in components.iter().zip(cycles) {
                    let expected: HashSet<u32> = component
                        .iter()
                        .flat_map(|&m| {
                            let (r, c) = (2 * (m / plan.mega.width), 2 * (m % plan.mega.width));
                            [(r, c), (r, c + 1), (r + 1, c), (r + 1, c + 1)]
                        })
                        .map(|(r, c)| (r * grid.width() + c) as u32)
                        .collect();
                    let visited: HashSet<u32> = cycle.iter().copied().collect();
                    assert_eq!(visited.len(), cycle.len(), "{map}/{n_agents}/{agent}: a sub-cell twice");
                    assert_eq!(visited, expected, "{map}/{n_agents}/{agent}: not every sub-cell");
                    for k in 0..cycle.len() {
                        let (a, b) = (cycle[k], cycle[(k + 1) % cycle.len()]);
                        let ((ra, ca), (rb, cb)) = (grid.position(a), grid.position(b));
                        assert_eq!(
                            ra.abs_diff(rb) + ca.abs_diff(cb),
                            1,
                            "{map}/{n_agents}/{agent}: not orthogonal"
                        );
                        assert!(legal(grid, a, b), "{map}/{n_agents}/{agent}: illegal move");
                    }
                }
            }
        }
    }
}

/// One episode from `seed`, after checking that every route is a closed
/// walk of legal moves; see [`play`].
fn episode(world: &Arc<World>, n_agents: usize, seed: u64) -> (f64, u32) {
    episode_of(DarpPolicy::default(), world, n_agents, seed)
}

fn episode_of(mut policy: DarpPolicy, world: &Arc<World>, n_agents: usize, seed: u64) -> (f64, u32) {
    let mut env = Env::new(Arc::clone(world), n_agents).unwrap();
    env.reset(seed);
    policy.reset(&env, seed);
    let plan = policy.plan().unwrap().clone();
    let grid = world.grid();
    for route in &plan.routes {
        for k in 0..route.len() {
            let (a, b) = (route[k], route[(k + 1) % route.len()]);
            assert!(a == b || legal(grid, a, b), "a route's consecutive cells must be one legal move apart");
        }
    }
    play(&mut env, &mut policy)
}

#[test]
fn darp_covers_the_paper_maps_and_keeps_moving() {
    for (map, horizon) in PAPER {
        let world = paper_world(map, horizon);
        for n_agents in [3, 6, 9] {
            for seed in [3, 4] {
                let (coverage, still) = episode(&world, n_agents, seed);
                assert!(still <= 1, "{map}/{n_agents}: an agent idled {still} steps");
                assert_eq!(coverage, 1.0, "{map}/{n_agents}/{seed}");
            }
            let (coverage, _) = episode_of(DarpPolicy::cell(), &world, n_agents, 3);
            if map == "map3" && n_agents == 3 {
                // Cell-scale STC visits every cell: ~790 steps for a third of
                // map3, longer than its T = 400 (SPEC §14's reason).
                assert!(coverage > 0.6, "darp-cell {map}/{n_agents}: coverage {coverage}");
            } else {
                assert_eq!(coverage, 1.0, "darp-cell {map}/{n_agents}");
            }
        }
    }
}

#[test]
fn darp_covers_map3_with_three_agents_when_they_start_in_one_room() {
    // Starts that defeated the first footprint-scale planner: DARP cannot
    // balance regions when two agents start in one room, and the longest
    // lap ran 650-790 steps; balanced growth from seeds spread over the map
    // hands the regions to the nearest agents instead.
    let world = paper_world("map3", 400);
    for seed in [7_539_808_045_771_372_441u64, 10_778_034_554_253_991_578, 12_388_846_759_656_354_223] {
        let (coverage, still) = episode(&world, 3, seed);
        assert_eq!(coverage, 1.0, "seed {seed}");
        assert!(still <= 1);
    }
}

#[test]
fn darp_survives_maps_it_cannot_divide() {
    // One-cell corridors: every 2×2 block holds an obstacle.
    let corridors = ".#.#.#.#.\n.........\n.#.#.#.#.\n.........\n.#.#.#.#.\n";
    // Non-square, with a pocket only reachable through a one-cell door.
    let rooms = "............##....\n............##....\n..................\n.....####.....#...\n.....#..#.....#...\n.....#........#...\n";
    // Four mega cells for six agents.
    let small = "....\n....\n....\n....\n";
    for (text, n_agents, horizon) in [(corridors, 3, 200), (rooms, 1, 400), (rooms, 4, 200), (small, 6, 50)] {
        let world = text_world(text, horizon);
        let (coverage, still) = episode(&world, n_agents, 1);
        assert_eq!(coverage, 1.0, "{n_agents} agents on\n{text}");
        assert!(still <= 1, "{n_agents} agents idled {still} steps on\n{text}");
    }
}

#[test]
fn an_unconverged_division_falls_back_to_connected_balanced_regions() {
    // With this seed five of the nine agents start in map3's bottom-right
    // room and DARP's iteration does not settle within its budget; before the
    // fallback reconnected and rebalanced the best assignment, the regions
    // were 7 to 176 mega cells and the team covered 0.89 of the map.
    let world = paper_world("map3", 400);
    let (n_agents, seed) = (9, 16_106_031_675_465_038_908);
    let mut env = Env::new(Arc::clone(&world), n_agents).unwrap();
    env.reset(seed);
    let mut darp = DarpPolicy::cell();
    darp.reset(&env, seed);
    let plan = darp.plan().unwrap();
    assert!(!plan.outcome.converged, "this seed is meant to exercise the fallback");
    for (m, owner) in plan.outcome.assignment.iter().enumerate() {
        assert_eq!(owner.is_some(), plan.mega.usable[m], "mega cell {m}");
    }
    for (agent, components) in plan.regions.iter().enumerate() {
        assert_eq!(components.len(), 1, "region {agent} is not connected");
    }
    let sizes = plan.outcome.sizes(n_agents);
    let spread = sizes.iter().max().unwrap() - sizes.iter().min().unwrap();
    assert!(spread <= plan.outcome.threshold, "sizes {sizes:?}, threshold {}", plan.outcome.threshold);
    let (coverage, still) = episode_of(DarpPolicy::cell(), &world, n_agents, seed);
    assert_eq!(coverage, 1.0);
    assert!(still <= 1, "an agent idled {still} steps");
}
