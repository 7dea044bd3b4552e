//! One training update (batch 128, map2, 6 agents) of every learner on the
//! fast path, and of QMIX and KAN-Mix on the candle reference path; one
//! greedy team decision (6 agents, one forward) of each agent network.

use std::sync::Arc;

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use env_grid::{Action, Env, EnvConfig, Grid, World};
use learner::{LearnerAlgorithm, LearnerConfig, Trainer};
use mvpm_policy::Policy;

const MAP2: &str = include_str!("../../../maps/map2.txt");

fn world() -> Arc<World> {
    let grid = Grid::parse(MAP2, "maps/map2.txt").expect("map2 parses");
    Arc::new(World::new(grid, EnvConfig::new(1000)).expect("valid config"))
}

fn trainer(algo: LearnerAlgorithm, fast: bool) -> Trainer {
    let mut config = LearnerConfig::new(algo);
    config.train.fast = fast;
    config.train.n_envs = 1;
    // Fill the buffer with one episode without learning from it.
    config.train.learning_starts = usize::MAX;
    let mut trainer = Trainer::new(config, world(), 6, 0).expect("trainer builds");
    trainer.train_batch().expect("one episode runs");
    trainer
}

/// candle re-counts the CPUs on every matmul unless this is set (as `mvpm` does).
fn pin_threads() {
    if std::env::var_os("RAYON_NUM_THREADS").is_none() {
        // SAFETY: set before any benchmark spawns threads.
        unsafe { std::env::set_var("RAYON_NUM_THREADS", "1") };
    }
}

fn update(c: &mut Criterion) {
    pin_threads();
    let mut group = c.benchmark_group("train_update_map2_a6_b128");
    group.sample_size(20);
    let runs = [
        (LearnerAlgorithm::Iql, true),
        (LearnerAlgorithm::Vdn, true),
        (LearnerAlgorithm::Qmix, true),
        (LearnerAlgorithm::KanMix, true),
        (LearnerAlgorithm::Qmix, false),
        (LearnerAlgorithm::KanMix, false),
    ];
    for (algo, fast) in runs {
        let mut trainer = trainer(algo, fast);
        let name = format!("{}{}", algo.name(), if fast { "" } else { "-reference" });
        group.bench_function(BenchmarkId::from_parameter(name), |b| {
            b.iter(|| trainer.update().expect("update runs"))
        });
    }
    group.finish();
}

fn decision(c: &mut Criterion) {
    pin_threads();
    let mut group = c.benchmark_group("decision_map2_a6");
    for (algo, fast) in [
        (LearnerAlgorithm::Qmix, true),
        (LearnerAlgorithm::KanMix, true),
        (LearnerAlgorithm::Qmix, false),
        (LearnerAlgorithm::KanMix, false),
    ] {
        let trainer = trainer(algo, fast);
        let mut policy = trainer.policy().expect("policy");
        let name = format!("{}{}", algo.name(), if fast { "" } else { "-reference" });
        let mut env = Env::new(world(), 6).expect("env");
        env.reset(1);
        let mut actions = vec![Action::Stay; 6];
        group.bench_function(BenchmarkId::from_parameter(name), |b| {
            b.iter(|| policy.act(&env, &mut actions).expect("act"))
        });
    }
    group.finish();
}

criterion_group!(benches, update, decision);
criterion_main!(benches);
