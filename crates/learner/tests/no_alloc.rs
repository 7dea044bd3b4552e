//! "A warm update does not allocate" on the fast path, for every learner:
//! counted by a global allocator on the test's own thread.

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::sync::Arc;

use env_grid::{EnvConfig, Grid, World};
use learner::{LearnerAlgorithm, LearnerConfig, Trainer};

struct Counting;

thread_local! {
    static COUNTING: Cell<bool> = const { Cell::new(false) };
    static ALLOCATIONS: Cell<u64> = const { Cell::new(0) };
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        if COUNTING.with(Cell::get) {
            ALLOCATIONS.with(|n| n.set(n.get() + 1));
        }
        // SAFETY: forwarded unchanged to the system allocator.
        unsafe { System.alloc(layout) }
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: `ptr` came from `alloc` above, with this layout.
        unsafe { System.dealloc(ptr, layout) }
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        if COUNTING.with(Cell::get) {
            ALLOCATIONS.with(|n| n.set(n.get() + 1));
        }
        // SAFETY: forwarded unchanged to the system allocator.
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static ALLOCATOR: Counting = Counting;

fn allocations(work: impl FnOnce()) -> u64 {
    ALLOCATIONS.with(|n| n.set(0));
    COUNTING.with(|c| c.set(true));
    work();
    COUNTING.with(|c| c.set(false));
    ALLOCATIONS.with(Cell::get)
}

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
