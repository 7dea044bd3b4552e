//! Whole-environment behaviour on the paper maps.

use std::sync::Arc;

use env_grid::seeding::{Stream, stream_rng};
use env_grid::{Action, Env, EnvBatch, EnvConfig, EnvError, Grid, World};

fn world(name: &str, config: EnvConfig) -> Arc<World> {
    let path = format!("{}/../../maps/{name}.txt", env!("CARGO_MANIFEST_DIR"));
    let grid = Grid::parse(&std::fs::read_to_string(&path).unwrap(), &path).unwrap();
    Arc::new(World::new(grid, config).unwrap())
}

fn random_actions(env: &Env, rng: &mut rand_chacha::ChaCha8Rng) -> Vec<Action> {
    (0..env.n_agents()).map(|i| env.available_actions(i).unwrap().sample(rng)).collect()
}

#[test]
fn one_environment_stays_under_100_kib_beyond_its_map() {
    let world = world("map2", EnvConfig::new(1000));
    let mut env = Env::new(Arc::clone(&world), 6).unwrap();
    let mut rng = stream_rng(0, Stream::Exploration);
    for _ in 0..1000 {
        let actions = random_actions(&env, &mut rng);
        env.step(&actions).unwrap();
    }
    assert!(env.heap_bytes() < 100 * 1024, "{} bytes", env.heap_bytes());
}

#[test]
fn unavailable_action_is_an_error_and_changes_nothing() {
    let world = world("map2", EnvConfig::new(1000));
    let mut env = Env::new(world, 2).unwrap();
    env.reset(9);
    // Walk agent 0 up until the map's edge makes `Up` unavailable.
    while env.available_actions(0).unwrap().contains(Action::Up) {
        env.step(&[Action::Up, Action::Stay]).unwrap();
    }
    let (t, positions) = (env.t(), env.positions().collect::<Vec<_>>());
    let err = env.step(&[Action::Up, Action::Stay]).unwrap_err();
    assert!(matches!(err, EnvError::UnavailableAction { agent_idx: 0, action: Action::Up, .. }), "{err}");
    assert_eq!((env.t(), env.positions().collect::<Vec<_>>()), (t, positions));
    assert!(matches!(env.step(&[Action::Stay]), Err(EnvError::ActionCount { expected: 2, found: 1 })));
}

#[test]
fn a_refused_step_leaves_every_observable_unchanged() {
    let world = world("map2", EnvConfig::new(1000));
    let mut env = Env::new(world, 3).unwrap();
    env.reset(4);
    let mut rng = stream_rng(4, Stream::Exploration);
    for _ in 0..300 {
        let actions = random_actions(&env, &mut rng);
        env.step(&actions).unwrap();
    }
    let snapshot = |env: &Env| {
        let mut obs = vec![0f32; env.n_agents() * env.obs_len()];
        env.write_observations(&mut obs).unwrap();
        let mut state = vec![0f32; env.state_len()];
        env.write_state(&mut state).unwrap();
        let intruders: Vec<(u32, u32)> = env.intruders().iter().map(|i| (i.id, i.cell)).collect();
        (obs, state, env.lambda_map(), env.metrics(), intruders, env.agent_rewards().to_vec())
    };
    let before = snapshot(&env);
    let blocked = (0..env.n_agents())
        .flat_map(|agent| Action::ALL.into_iter().map(move |a| (agent, a)))
        .find(|&(agent, a)| !env.available_actions(agent).unwrap().contains(a))
        .expect("some agent has an unavailable move on map2");
    let mut actions = vec![Action::Stay; env.n_agents()];
    actions[blocked.0] = blocked.1;
    assert!(env.step(&actions).is_err());
    assert!(env.step(&[Action::Stay]).is_err());
    assert!(before == snapshot(&env), "a refused step changed the environment");
}

#[test]
fn agent_indices_are_checked() {
    let world = world("map2", EnvConfig::new(100));
    let env = Env::new(world, 2).unwrap();
    assert!(matches!(env.available_actions(2), Err(EnvError::AgentIndex { agent_idx: 2, n_agents: 2 })));
    assert_eq!(env.action_masks().len(), 2);
}

#[test]
fn grid_shaped_maps_agree_with_the_cell_accessors() {
    let world = world("map2", EnvConfig::new(1000));
    let mut env = Env::new(Arc::clone(&world), 6).unwrap();
    let mut rng = stream_rng(2, Stream::Exploration);
    for _ in 0..150 {
        let actions = random_actions(&env, &mut rng);
        env.step(&actions).unwrap();
    }
    let (lambda, coverage, idleness, entropy) =
        (env.lambda_map(), env.coverage_map(), env.idleness_map(), env.entropy_map());
    assert_eq!(lambda.dim(), (50, 50));
    assert_eq!(coverage.dim(), (50, 50));
    let grid = world.grid();
    for row in 0..50 {
        for col in 0..50 {
            assert_eq!(lambda[[row, col]], env.lambda(row, col));
            assert_eq!(coverage[[row, col]], env.coverage_state(row, col));
            assert_eq!(entropy[[row, col]], world.config().entropy.value(env.lambda(row, col)));
            if grid.is_free(row, col) {
                let seen = env.info().last_seen(world.info_index((row * 50 + col) as u32));
                assert_eq!(idleness[[row, col]], env.t() - seen.unwrap_or(0));
            } else {
                assert_eq!(idleness[[row, col]], 0);
            }
        }
    }
}

#[test]
fn episode_ends_at_the_horizon() {
    let world = world("map3", EnvConfig::new(400));
    let mut env = Env::new(world, 3).unwrap();
    let mut rng = stream_rng(1, Stream::Exploration);
    for t in 1..=400 {
        let outcome = env.step(&random_actions(&env, &mut rng)).unwrap();
        assert_eq!(outcome.done, t == 400);
    }
    let err = env.step(&[Action::Stay; 3]).unwrap_err();
    assert_eq!(err, EnvError::EpisodeOver { horizon: 400 });
    env.reset(2);
    assert_eq!(env.t(), 0);
}

#[test]
fn pooled_state_and_global_map_match_brute_force() {
    let world = world("map2", EnvConfig::new(60));
    let mut env = Env::new(Arc::clone(&world), 4).unwrap();
    let mut rng = stream_rng(3, Stream::Exploration);
    let mut state = vec![0.0; env.state_len()];
    let mut obs = vec![0.0; env.obs_len()];
    for _ in 0..60 {
        env.step(&random_actions(&env, &mut rng)).unwrap();
        env.write_state(&mut state).unwrap();
        env.write_observation(0, &mut obs).unwrap();
        for br in 0..10 {
            for bc in 0..10 {
                let cells: Vec<(usize, usize)> =
                    (0..5).flat_map(|r| (0..5).map(move |c| (br * 5 + r, bc * 5 + c))).collect();
                let coverage =
                    cells.iter().map(|&(r, c)| f64::from(env.coverage_state(r, c))).sum::<f64>() / 25.0;
                let lambda = cells.iter().map(|&(r, c)| env.lambda(r, c)).sum::<f64>() / 25.0 / 0.5;
                let b = br * 10 + bc;
                assert!((f64::from(state[b]) - coverage).abs() < 1e-5, "S_c block {b}");
                assert!((f64::from(state[100 + b]) - lambda).abs() < 1e-5, "λ block {b}");
                assert_eq!(obs[env.obs_layout().global_lambda.start + b], state[100 + b]);
            }
        }
        let (row, col) = env.positions().last().unwrap();
        assert_eq!(state[200 + 6], row as f32 / 50.0);
        assert_eq!(state[200 + 7], col as f32 / 50.0);
        let brute_mean =
            (0..50).flat_map(|r| (0..50).map(move |c| (r, c))).map(|(r, c)| env.lambda(r, c)).sum::<f64>()
                / 1933.0;
        assert!((env.lambda_mean() - brute_mean).abs() < 1e-12);
    }
}

#[test]
fn observation_window_reads_the_map_around_the_agent() {
    let world = world("map2", EnvConfig::new(1000));
    let mut env = Env::new(world, 2).unwrap();
    env.reset(4);
    let mut rng = stream_rng(4, Stream::Exploration);
    let mut obs = vec![0.0; env.obs_len()];
    for _ in 0..200 {
        env.step(&random_actions(&env, &mut rng)).unwrap();
        env.write_observation(1, &mut obs).unwrap();
        let layout = env.obs_layout().clone();
        let (row, col) = env.positions().nth(1).unwrap();
        let other = env.positions().next().unwrap();
        for dr in 0..11 {
            for dc in 0..11 {
                let (r, c) = (row as i64 + dr as i64 - 5, col as i64 + dc as i64 - 5);
                let k = dr * 11 + dc;
                let inside = r >= 0 && c >= 0 && r < 50 && c < 50;
                let (coverage, lambda) = if inside {
                    (env.coverage_state(r as usize, c as usize), env.lambda(r as usize, c as usize) / 0.5)
                } else {
                    (1.0, 0.0)
                };
                assert_eq!(obs[layout.window_coverage.start + k], coverage, "S_c at ({r}, {c})");
                assert!((f64::from(obs[layout.window_lambda.start + k]) - lambda).abs() < 1e-6);
            }
        }
        // The centre cell is always seen this step.
        assert_eq!(obs[layout.window_lambda.start + 60], 0.0);
        assert_eq!(obs[layout.window_coverage.start + 60], 0.5);
        assert_eq!(obs[layout.own_position.clone()], [row as f32 / 50.0, col as f32 / 50.0]);
        assert_eq!(
            obs[layout.other_positions.clone()],
            [(other.0 as f32 - row as f32) / 50.0, (other.1 as f32 - col as f32) / 50.0]
        );
        let last = env.last_actions()[1].unwrap().index() as usize;
        let one_hot: Vec<f32> = (0..9).map(|k| if k == last { 1.0 } else { 0.0 }).collect();
        assert_eq!(&obs[layout.last_action.clone()], &one_hot[..]);
        assert_eq!(&obs[layout.agent_id.clone()], &[0.0, 1.0]);
    }
}

#[test]
fn batch_matches_single_environments() {
    let world = world("map2", EnvConfig::new(100));
    let mut batch = EnvBatch::new(Arc::clone(&world), 3, 4).unwrap();
    let mut buffers = batch.buffers();
    let seeds = [10, 11, 12, 13];
    batch.reset(&seeds, &mut buffers).unwrap();
    let mut singles: Vec<Env> = seeds
        .iter()
        .map(|&s| {
            let mut env = Env::new(Arc::clone(&world), 3).unwrap();
            env.reset(s);
            env
        })
        .collect();
    let mut rng = stream_rng(5, Stream::Exploration);
    let (obs_len, state_len) = (batch.obs_len(), batch.state_len());
    for t in 1..=100 {
        let mut actions = Vec::new();
        for env in &singles {
            actions.extend(random_actions(env, &mut rng));
        }
        let codes: Vec<u8> = actions.iter().map(|a| a.index()).collect();
        let done = batch.step(&codes, &mut buffers).unwrap();
        assert_eq!(done, t == 100);
        for (k, env) in singles.iter_mut().enumerate() {
            let outcome = env.step(&actions[k * 3..(k + 1) * 3]).unwrap();
            assert_eq!(buffers.team_rewards[k], outcome.team_reward as f32);
            let mut obs = vec![0.0; 3 * obs_len];
            env.write_observations(&mut obs).unwrap();
            assert_eq!(&buffers.obs[k * 3 * obs_len..(k + 1) * 3 * obs_len], &obs[..]);
            let mut state = vec![0.0; state_len];
            env.write_state(&mut state).unwrap();
            assert_eq!(&buffers.state[k * state_len..(k + 1) * state_len], &state[..]);
            let mut avail = vec![0; 27];
            env.write_available(&mut avail).unwrap();
            assert_eq!(&buffers.avail[k * 27..(k + 1) * 27], &avail[..]);
        }
    }
    assert!(matches!(batch.step(&[9; 12], &mut buffers), Err(EnvError::InvalidAction(9))));
}

#[test]
fn intruders_face_the_same_schedule_under_different_policies() {
    let mut config = EnvConfig::new(1000);
    config.intruders.spawn_prob = 0.05;
    let world = world("map1", config);
    let spawn_times = |policy_seed: u64| {
        let mut env = Env::new(Arc::clone(&world), 3).unwrap();
        env.reset(77);
        let mut rng = stream_rng(policy_seed, Stream::Exploration);
        let mut times = Vec::new();
        for _ in 0..1000 {
            env.step(&random_actions(&env, &mut rng)).unwrap();
            times.extend(env.events().spawned.iter().map(|s| (env.t(), s.id)));
        }
        times
    };
    let (a, b) = (spawn_times(1), spawn_times(2));
    assert!(a.len() > 20);
    assert_eq!(a, b, "spawn steps and ids do not depend on the policy");
}

#[test]
fn evasive_and_static_intruders_behave() {
    for model in [env_grid::IntruderModel::Static, env_grid::IntruderModel::Evasive] {
        let mut config = EnvConfig::new(1000);
        config.intruders.model = model;
        config.intruders.spawn_prob = 0.2;
        config.intruders.lifetime = Some(30);
        let world = world("map2", config);
        let mut env = Env::new(world, 2).unwrap();
        let mut rng = stream_rng(8, Stream::Exploration);
        let mut before: Vec<(u32, u32)> = Vec::new();
        for _ in 0..500 {
            env.step(&random_actions(&env, &mut rng)).unwrap();
            for intruder in env.intruders() {
                if let Some(&(_, cell)) = before.iter().find(|(id, _)| *id == intruder.id)
                    && model == env_grid::IntruderModel::Static
                {
                    assert_eq!(cell, intruder.cell);
                }
                assert!(env.t() - intruder.spawned_at < 30, "lifetime enforced");
            }
            before = env.intruders().iter().map(|i| (i.id, i.cell)).collect();
        }
        let metrics = env.metrics();
        assert_eq!(metrics.spawned, metrics.caught + metrics.missed + env.intruders().len() as u32);
        assert!(metrics.missed > 0);
    }
}
