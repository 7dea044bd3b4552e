//! Environment steps per second on map2: random actions, every agent's
//! observation and the pooled global state built every step.

use std::sync::Arc;

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use env_grid::seeding::{Stream, stream_rng};
use env_grid::{Action, Env, EnvConfig, Grid, World};

const MAP2: &str = include_str!("../../../maps/map2.txt");

fn env_step(c: &mut Criterion) {
    let grid = Grid::parse(MAP2, "maps/map2.txt").expect("map2 parses");
    let world = Arc::new(World::new(grid, EnvConfig::new(1000)).expect("valid config"));
    let mut group = c.benchmark_group("env_step_map2");
    for n_agents in [3usize, 6, 9] {
        let mut env = Env::new(Arc::clone(&world), n_agents).expect("agents fit");
        let mut rng = stream_rng(1, Stream::Exploration);
        let mut actions = vec![Action::Stay; n_agents];
        let mut obs = vec![0.0f32; n_agents * env.obs_len()];
        let mut state = vec![0.0f32; env.state_len()];
        let mut seed = 0;
        group.throughput(Throughput::Elements(1));
        group.bench_function(BenchmarkId::new("with_obs", n_agents), |b| {
            b.iter(|| {
                if env.is_done() {
                    seed += 1;
                    env.reset(seed);
                }
                for (agent_idx, action) in actions.iter_mut().enumerate() {
                    *action = env.available_actions(agent_idx).unwrap().sample(&mut rng);
                }
                env.step(&actions).expect("available actions");
                env.write_observations(&mut obs).expect("sized");
                env.write_state(&mut state).expect("sized");
                std::hint::black_box((&obs, &state));
            })
        });
    }
    group.finish();
}

criterion_group!(benches, env_step);
criterion_main!(benches);
