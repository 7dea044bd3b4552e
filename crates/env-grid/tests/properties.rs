//! Invariants of the environment over random connected maps, configs and actions.

use std::sync::Arc;

use env_grid::{Action, Env, EnvConfig, Grid, N_ACTIONS, ObsConfig, World};
use proptest::prelude::*;

/// A connected random map of 2..10 × 2..10 cells.
fn grid() -> impl Strategy<Value = Grid> {
    (2usize..10, 2usize..10)
        .prop_flat_map(|(h, w)| (Just(h), Just(w), prop::collection::vec(prop::bool::weighted(0.25), h * w)))
        .prop_filter_map("connected map with a free cell", |(h, w, blocked)| {
            Grid::from_obstacles(h, w, blocked, &[]).ok()
        })
}

#[derive(Debug, Clone)]
struct Case {
    grid: Grid,
    config: EnvConfig,
    n_agents: usize,
    seed: u64,
    /// One choice per agent per step, taken modulo the available actions.
    choices: Vec<Vec<u8>>,
}

fn case() -> impl Strategy<Value = Case> {
    (
        grid(),
        1u32..40,
        0.1f64..=1.0,
        1u32..3,
        any::<bool>(),
        0u32..4,
        1u32..4,
        1u32..4,
        any::<u64>(),
        1usize..4,
    )
        .prop_flat_map(
            |(grid, horizon, lambda_max, radius, occlusion, window, global_pool, pool, seed, n)| {
                let n_agents = n.min(grid.n_free());
                let mut config = EnvConfig::new(horizon);
                config.lambda_max = lambda_max;
                config.sensor_radius = radius;
                config.occlusion = occlusion;
                config.intruders.spawn_prob = 0.3;
                config.observation = ObsConfig { window_radius: window, global_pool, ..ObsConfig::default() };
                config.state.pool = pool;
                let steps = horizon as usize;
                let choices = prop::collection::vec(prop::collection::vec(any::<u8>(), n_agents), steps);
                (Just(grid), Just(config), Just(n_agents), Just(seed), choices)
            },
        )
        .prop_map(|(grid, config, n_agents, seed, choices)| Case {
            grid,
            config,
            n_agents,
            seed,
            choices,
        })
}

/// The SPEC's available actions, computed independently of the crate.
fn spec_available(grid: &Grid, row: usize, col: usize) -> Vec<Action> {
    let free = |r: i64, c: i64| r >= 0 && c >= 0 && grid.is_free(r as usize, c as usize);
    Action::ALL
        .into_iter()
        .filter(|a| {
            let (dr, dc) = a.delta();
            let (r, c) = (row as i64, col as i64);
            free(r + i64::from(dr), c + i64::from(dc))
                && (dr == 0 || dc == 0 || (free(r + i64::from(dr), c) && free(r, c + i64::from(dc))))
        })
        .collect()
}

/// Every observation and state of an episode, for comparing runs.
fn run(case: &Case) -> Vec<(Vec<f32>, Vec<f32>, f64)> {
    let world = Arc::new(World::new(case.grid.clone(), case.config.clone()).unwrap());
    let mut env = Env::new(world, case.n_agents).unwrap();
    env.reset(case.seed);
    let mut trace = Vec::new();
    for step in &case.choices {
        let actions: Vec<Action> = step
            .iter()
            .enumerate()
            .map(|(i, &k)| {
                let mask = env.available_actions(i).unwrap();
                mask.nth(u32::from(k) % mask.count()).unwrap()
            })
            .collect();
        let outcome = env.step(&actions).unwrap();
        let mut obs = vec![0.0; env.n_agents() * env.obs_len()];
        let mut state = vec![0.0; env.state_len()];
        env.write_observations(&mut obs).unwrap();
        env.write_state(&mut state).unwrap();
        trace.push((obs, state, outcome.team_reward));
    }
    trace
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 128, ..ProptestConfig::default() })]

    #[test]
    fn stepping_keeps_the_invariants(case in case()) {
        let grid = &case.grid;
        let world = Arc::new(World::new(grid.clone(), case.config.clone()).unwrap());
        let mut env = Env::new(Arc::clone(&world), case.n_agents).unwrap();
        env.reset(case.seed);
        let mut coverage = env.info().coverage_rate();
        for step in &case.choices {
            let mut actions = Vec::new();
            for (agent_idx, (row, col)) in env.positions().enumerate() {
                prop_assert!(grid.is_free(row, col), "agent on an obstacle or outside");
                let available: Vec<Action> = env.available_actions(agent_idx).unwrap().iter().collect();
                prop_assert_eq!(&available, &spec_available(grid, row, col));
                actions.push(available[usize::from(step[agent_idx]) % available.len()]);
            }
            // An unavailable action, where one exists, is refused without a change.
            if let Some(bad) = Action::ALL.into_iter().find(|a| !env.available_actions(0).unwrap().contains(*a)) {
                let mut wrong = actions.clone();
                wrong[0] = bad;
                let before: Vec<_> = env.positions().collect();
                prop_assert!(env.step(&wrong).is_err());
                prop_assert_eq!(env.positions().collect::<Vec<_>>(), before);
            }
            let outcome = env.step(&actions).unwrap();
            let shares: f64 = env.agent_rewards().iter().sum();
            prop_assert!((shares - outcome.team_reward).abs() < 1e-9);

            let now = env.info().coverage_rate();
            prop_assert!(now >= coverage, "coverage fell");
            coverage = now;
            for (row, col) in env.positions() {
                let footprint = world.footprint(row, col);
                if case.config.sensor_radius == 1 {
                    let r = row as i64;
                    let c = col as i64;
                    let block = (r - 1..=r + 1)
                        .flat_map(|rr| (c - 1..=c + 1).map(move |cc| (rr, cc)))
                        .filter(|&(rr, cc)| rr >= 0 && cc >= 0 && rr < grid.height() as i64 && cc < grid.width() as i64)
                        .map(|(rr, cc)| (rr as usize, cc as usize))
                        .collect::<Vec<_>>();
                    prop_assert_eq!(&footprint, &block);
                }
                for (r, c) in footprint {
                    prop_assert_eq!(env.lambda(r, c), 0.0, "a seen cell has λ = 0");
                    prop_assert!(env.coverage_state(r, c) > 0.0);
                }
            }
            for r in 0..grid.height() {
                for c in 0..grid.width() {
                    let l = env.lambda(r, c);
                    prop_assert!((0.0..=case.config.lambda_max).contains(&l));
                }
            }
            let brute: f64 = (0..grid.height())
                .flat_map(|r| (0..grid.width()).map(move |c| (r, c)))
                .map(|(r, c)| env.lambda(r, c))
                .sum::<f64>() / grid.n_free() as f64;
            prop_assert!((env.lambda_mean() - brute).abs() < 1e-9);
            for intruder in env.intruders() {
                let (r, c) = grid.position(intruder.cell);
                prop_assert!(grid.is_free(r, c));
            }
        }
        prop_assert!(env.is_done());
        let metrics = env.metrics();
        prop_assert!(metrics.max_idleness as f64 >= metrics.mean_idleness);
    }

    #[test]
    fn observation_length_matches_the_layout(case in case()) {
        let world = Arc::new(World::new(case.grid.clone(), case.config.clone()).unwrap());
        let env = Env::new(world, case.n_agents).unwrap();
        let layout = env.obs_layout();
        let side = 2 * case.config.observation.window_radius as usize + 1;
        let pool = case.config.observation.global_pool as usize;
        let pooled = case.grid.height().div_ceil(pool) * case.grid.width().div_ceil(pool);
        let n = case.n_agents;
        prop_assert_eq!(env.obs_len(), 2 * side * side + pooled + 2 + 2 * (n - 1) + N_ACTIONS + n);
        let parts = [
            &layout.window_coverage, &layout.window_lambda, &layout.global_lambda, &layout.own_position,
            &layout.other_positions, &layout.last_action, &layout.agent_id,
        ];
        prop_assert_eq!(parts.iter().map(|p| p.len()).sum::<usize>(), env.obs_len());
        for pair in parts.windows(2) {
            prop_assert_eq!(pair[0].end, pair[1].start);
        }
        let state_pool = case.config.state.pool as usize;
        let blocks = case.grid.height().div_ceil(state_pool) * case.grid.width().div_ceil(state_pool);
        prop_assert_eq!(env.state_len(), 2 * blocks + 2 * n);
        let mut too_short = vec![0.0; env.obs_len() - 1];
        prop_assert!(env.write_observation(0, &mut too_short).is_err());
    }

    #[test]
    fn same_seed_same_episode(case in case()) {
        prop_assert_eq!(run(&case), run(&case));
    }
}
