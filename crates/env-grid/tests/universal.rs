//! The universal layout (`observation.layout = "universal"`) over random
//! maps of any size and teams of any size: one observation length and one
//! state length everywhere, the pooled parts alike for every agent, the team
//! map a distribution over the team, the window's teammates counted where
//! they stand.

use std::sync::Arc;

use env_grid::{Action, Env, EnvConfig, Grid, ObsConfig, ObsKind, World};
use proptest::prelude::*;

fn universal(resolution: u32) -> EnvConfig {
    let mut config = EnvConfig::new(30);
    config.observation = ObsConfig { layout: ObsKind::Universal, resolution, ..ObsConfig::default() };
    config
}

/// A connected random map of 2..40 × 2..40 cells.
fn grid() -> impl Strategy<Value = Grid> {
    (2usize..40, 2usize..40)
        .prop_flat_map(|(h, w)| (Just(h), Just(w), prop::collection::vec(prop::bool::weighted(0.2), h * w)))
        .prop_filter_map("connected map with a free cell", |(h, w, blocked)| {
            Grid::from_obstacles(h, w, blocked, &[]).ok()
        })
}

/// One step in which agent a takes its ((m + a) mod available)-th available action.
fn step_by(env: &mut Env, m: u8) {
    let actions: Vec<Action> = (0..env.n_agents())
        .map(|a| {
            let mask = env.available_actions(a).unwrap();
            mask.nth((u32::from(m) + a as u32) % mask.count()).unwrap_or(Action::Stay)
        })
        .collect();
    env.step(&actions).unwrap();
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    #[test]
    fn lengths_follow_neither_the_map_nor_the_team(
        grid in grid(), n in 1usize..12, resolution in 1u32..10, seed in any::<u64>(), moves in prop::collection::vec(0u8..9, 20),
    ) {
        let n_agents = n.min(grid.n_free());
        let (h, w) = (grid.height(), grid.width());
        let config = universal(resolution);
        let side = 2 * config.observation.window_radius as usize + 1;
        let r2 = (resolution * resolution) as usize;
        let world = Arc::new(World::new(grid, config).unwrap());
        let mut env = Env::new(world, n_agents).unwrap();
        prop_assert_eq!(env.obs_len(), 3 * side * side + 3 * r2 + 2 + 9);
        prop_assert_eq!(env.state_len(), 3 * r2);
        env.reset(seed);
        let layout = env.obs_layout().clone();
        let mut obs = vec![0f32; n_agents * env.obs_len()];
        let mut state = vec![0f32; env.state_len()];
        for (step, &m) in moves.iter().enumerate() {
            env.write_observations(&mut obs).unwrap();
            env.write_state(&mut state).unwrap();
            let len = env.obs_len();
            let shared = layout.shared();
            for agent in 1..n_agents {
                prop_assert_eq!(&obs[shared.clone()], &obs[agent * len + shared.start..agent * len + shared.end]);
            }
            // The state's team map is the observation's, and sums to the whole team.
            let team = &obs[layout.global_team.clone()];
            prop_assert_eq!(team, &state[2 * r2..]);
            prop_assert!((team.iter().sum::<f32>() - 1.0).abs() < 1e-5);
            // Teammates in the window: every other agent within w rows and columns, once.
            let positions: Vec<(usize, usize)> = env.positions().collect();
            let radius = side / 2;
            for (agent, &(row, col)) in positions.iter().enumerate() {
                let window = &obs[agent * len + layout.window_teammates.start..agent * len + layout.window_teammates.end];
                let near = positions.iter().enumerate().filter(|&(j, &(r, c))| {
                    j != agent && r.abs_diff(row) <= radius && c.abs_diff(col) <= radius
                }).count();
                prop_assert_eq!(window.iter().sum::<f32>() as usize, near);
                prop_assert_eq!(obs[agent * len + layout.own_position.start], row as f32 / h as f32);
                prop_assert_eq!(obs[agent * len + layout.own_position.start + 1], col as f32 / w as f32);
            }
            for v in &obs {
                prop_assert!(v.is_finite() && *v >= 0.0 && *v <= n_agents as f32, "{v} at step {step}");
            }
            step_by(&mut env, m);
        }
    }
}

#[test]
fn the_papers_layout_writes_no_new_keys() {
    let text = serde_json::to_string(&EnvConfig::new(1000)).unwrap();
    assert!(!text.contains("layout") && !text.contains("resolution"), "{text}");
    let written = serde_json::to_string(&universal(8)).unwrap();
    assert!(written.contains("\"layout\":\"universal\""), "{written}");
    let back: EnvConfig = serde_json::from_str(&written).unwrap();
    assert_eq!(back, universal(8));
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(32))]

    /// The move gains against a count made here from the public API: per
    /// action, the footprint of the cell it leads to, e(λ) of its free cells
    /// and how many were never seen (a cell is never seen while S_c reads 0
    /// and it is free).
    #[test]
    fn move_gains_are_each_moves_footprint_values(
        grid in grid(), n in 1usize..6, seed in any::<u64>(), moves in prop::collection::vec(0u8..9, 12),
    ) {
        let n_agents = n.min(grid.n_free());
        let mut config = universal(4);
        config.observation.move_gains = true;
        let world = Arc::new(World::new(grid, config.clone()).unwrap());
        let mut env = Env::new(world.clone(), n_agents).unwrap();
        let side = 2 * config.observation.window_radius as usize + 1;
        prop_assert_eq!(env.obs_len(), 3 * side * side + 3 * 16 + 2 + 9 + 18);
        env.reset(seed);
        let layout = env.obs_layout().clone();
        let len = env.obs_len();
        let mut obs = vec![0f32; n_agents * len];
        let peak = config.entropy.max_on(config.lambda_max);
        for &m in &moves {
            env.write_observations(&mut obs).unwrap();
            let positions: Vec<(usize, usize)> = env.positions().collect();
            for (agent, &(row, col)) in positions.iter().enumerate() {
                let gains = &obs[agent * len + layout.move_gains.start..agent * len + layout.move_gains.end];
                let mask = env.available_actions(agent).unwrap();
                for (a, &action) in Action::ALL.iter().enumerate() {
                    if !mask.contains(action) {
                        prop_assert_eq!((gains[a], gains[9 + a]), (0.0, 0.0));
                        continue;
                    }
                    let (dr, dc) = action.delta();
                    let (r, c) = ((row as i64 + i64::from(dr)) as usize, (col as i64 + i64::from(dc)) as usize);
                    let (mut entropy, mut unseen) = (0.0, 0);
                    for (fr, fc) in world.footprint(r, c) {
                        if world.grid().is_free(fr, fc) {
                            entropy += config.entropy.value(env.lambda(fr, fc));
                            unseen += usize::from(env.coverage_state(fr, fc) == 0.0);
                        }
                    }
                    prop_assert!((f64::from(gains[a]) - entropy / (peak * 9.0)).abs() < 1e-6, "{} against {}", gains[a], entropy / (peak * 9.0));
                    prop_assert_eq!(gains[9 + a], unseen as f32 / 9.0);
                }
                // The footprint the agent stands in was seen last step: staying sees nothing never seen.
                prop_assert_eq!(Action::ALL[0], Action::Stay);
                prop_assert_eq!(gains[9], 0.0);
            }
            step_by(&mut env, m);
        }
    }
}

#[test]
fn move_gains_need_the_universal_layout() {
    let mut config = EnvConfig::new(100);
    config.observation.move_gains = true;
    let err = config.validate().unwrap_err().to_string();
    assert!(err.contains("observation.move_gains") && err.contains("universal"), "{err}");
    let mut config = universal(8);
    config.observation.move_gains = true;
    config.validate().unwrap();
    let text = serde_json::to_string(&universal(8)).unwrap();
    assert!(!text.contains("move_gains"), "{text}");
}
