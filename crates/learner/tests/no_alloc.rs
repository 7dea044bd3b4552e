//! "A warm update does not allocate" on the fast path, for every learner:
//! counted by a global allocator on the test's own thread.

use std::sync::Arc;

use counting_alloc::allocations;
use env_grid::{EnvConfig, Grid, World};
use learner::{LearnerAlgorithm, LearnerConfig, Trainer};

#[global_allocator]
static ALLOCATOR: counting_alloc::Counting = counting_alloc::Counting;

const MAP: &str = "\
..........
..##......
..........
......#...
......#...
..........
";

#[test]
fn a_warm_fast_update_does_not_allocate() {
    let grid = Grid::parse(MAP, "small").unwrap();
    let world = Arc::new(World::new(grid, EnvConfig::new(40)).unwrap());
    for algo in
        [LearnerAlgorithm::Iql, LearnerAlgorithm::Vdn, LearnerAlgorithm::Qmix, LearnerAlgorithm::KanMix]
    {
        let mut config = LearnerConfig::new(algo);
        config.train.n_envs = 2;
        config.train.batch_size = 32;
        config.train.learning_starts = usize::MAX;
        // Every update copies the target, so that path is warm too.
        config.train.target_update_interval = 1;
        let mut trainer = Trainer::new(config, Arc::clone(&world), 3, 5).unwrap();
        trainer.train_batch().unwrap();
        trainer.update().unwrap();
        trainer.update().unwrap();
        let n = allocations(|| {
            trainer.update().unwrap();
        });
        assert_eq!(n, 0, "{}: a warm update allocated {n} times", algo.name());
    }
}
