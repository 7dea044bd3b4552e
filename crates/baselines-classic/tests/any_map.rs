//! Every classic planner on random valid maps: legal moves only, no panic,
//! and, given time, every free cell seen (random sees most, not surely).
//! The maps: caves carved by random steps, perfect mazes with corridors one
//! or two cells wide, rooms joined by doors, and open maps with many small
//! obstacles (keeping the component of the first free cell).

mod common;

use std::sync::Arc;

use baselines_classic::DarpPolicy;
use common::{Mix, maze, play, render, text_world};
use env_grid::Env;
use mvpm_policy::{ClassicAlgorithm, Policy};
use proptest::prelude::*;

/// A valid map text: free cells carved out of solid rock, each step opening
/// a neighbour (`direction` 0–3) of an already open cell (`pick`), so the
/// free cells are always 4-connected; few steps leave one-cell corridors and
/// pockets, many leave open rooms with scattered pillars.
fn carve(height: usize, width: usize, steps: &[(usize, u8)]) -> String {
    let mut free = vec![false; height * width];
    let mut open = vec![0usize];
    free[0] = true;
    for &(pick, direction) in steps {
        let cell = open[pick % open.len()];
        let (r, c) = (cell / width, cell % width);
        let next = match direction % 4 {
            0 if r > 0 => cell - width,
            1 if r + 1 < height => cell + width,
            2 if c > 0 => cell - 1,
            3 if c + 1 < width => cell + 1,
            _ => continue,
        };
        if !free[next] {
            free[next] = true;
            open.push(next);
        }
    }
    let mut text = String::new();
    for r in 0..height {
        for c in 0..width {
            text.push(if free[r * width + c] { '.' } else { '#' });
        }
        text.push('\n');
    }
    text
}

/// Rooms of `room` cells square behind one-cell walls, with a door of one
/// or two cells at a random place in every wall between two rooms.
fn rooms(rows: usize, cols: usize, room: usize, seed: u64) -> String {
    let mut rng = Mix(seed);
    let pitch = room + 1;
    let (height, width) = (rows * pitch - 1, cols * pitch - 1);
    let mut free = vec![true; height * width];
    for r in 0..height {
        for c in 0..width {
            if (r + 1) % pitch == 0 || (c + 1) % pitch == 0 {
                free[r * width + c] = false;
            }
        }
    }
    for i in 0..rows {
        for j in 0..cols {
            let door = 1 + rng.below(2);
            if j + 1 < cols {
                let at = rng.below(room + 1 - door);
                for k in 0..door {
                    free[(i * pitch + at + k) * width + (j + 1) * pitch - 1] = true;
                }
            }
            if i + 1 < rows {
                let at = rng.below(room + 1 - door);
                for k in 0..door {
                    free[((i + 1) * pitch - 1) * width + j * pitch + at + k] = true;
                }
            }
        }
    }
    render(height, width, &free)
}

/// An open map with obstacles dropped at random (about one cell in
/// `one_in`), keeping only the free cells reachable from the first one.
fn scattered(height: usize, width: usize, one_in: usize, seed: u64) -> String {
    let mut rng = Mix(seed);
    let mut free: Vec<bool> = (0..height * width).map(|i| i == 0 || rng.below(one_in) != 0).collect();
    let mut reached = vec![false; height * width];
    let mut queue = std::collections::VecDeque::from([0usize]);
    reached[0] = true;
    while let Some(cell) = queue.pop_front() {
        let (r, c) = (cell / width, cell % width);
        let around = [
            (r > 0).then(|| cell - width),
            (r + 1 < height).then(|| cell + width),
            (c > 0).then(|| cell - 1),
            (c + 1 < width).then(|| cell + 1),
        ];
        for n in around.into_iter().flatten() {
            if free[n] && !reached[n] {
                reached[n] = true;
                queue.push_back(n);
            }
        }
    }
    for (f, r) in free.iter_mut().zip(&reached) {
        *f &= *r;
    }
    render(height, width, &free)
}

fn with_free(text: String) -> (String, usize) {
    let n_free = text.chars().filter(|&ch| ch == '.').count();
    (text, n_free)
}

/// Mazes, rooms and scattered obstacles, up to about 24 × 24 cells.
fn structured_maps() -> impl Strategy<Value = (String, usize)> {
    prop_oneof![
        (2usize..=8, 2usize..=8, any::<u64>()).prop_map(|(r, c, s)| with_free(maze(r, c, 1, s))),
        (2usize..=6, 2usize..=6, any::<u64>()).prop_map(|(r, c, s)| with_free(maze(r, c, 2, s))),
        (1usize..=4, 1usize..=4, 2usize..=6, any::<u64>())
            .prop_map(|(r, c, k, s)| with_free(rooms(r, c, k, s))),
        (4usize..=20, 4usize..=20, 3usize..=8, any::<u64>())
            .prop_map(|(h, w, k, s)| with_free(scattered(h, w, k, s))),
    ]
}

fn maps() -> impl Strategy<Value = (String, usize)> {
    (3usize..=14, 3usize..=14)
        .prop_flat_map(|(h, w)| {
            (Just(h), Just(w), proptest::collection::vec((any::<usize>(), any::<u8>()), 1..=3 * h * w))
        })
        .prop_map(|(h, w, steps)| {
            let text = carve(h, w, &steps);
            let n_free = text.chars().filter(|&ch| ch == '.').count();
            (text, n_free)
        })
}

/// Every planner on `text`: legal moves (checked by `play`), and full
/// coverage within 6 · free cells + 20 steps for all but random (the
/// lower bound, free cells ÷ (N · (4r + 1)), is far below that).
fn check_planners(text: &str, n_free: usize, agents_wanted: usize, seed: u64) -> Result<(), TestCaseError> {
    let n_agents = agents_wanted.min(n_free);
    let horizon = (6 * n_free) as u32 + 20;
    let world = text_world(text, horizon);
    for algorithm in <ClassicAlgorithm as strum::VariantArray>::VARIANTS.iter().copied() {
        let mut env = Env::new(Arc::clone(&world), n_agents).unwrap();
        env.reset(seed);
        let mut policy = baselines_classic::policy(algorithm);
        policy.reset(&env, seed);
        let (coverage, _) = play(&mut env, policy.as_mut());
        if algorithm.name() != "random" {
            prop_assert_eq!(coverage, 1.0, "{} with {} agents on\n{}", algorithm.name(), n_agents, text);
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, ..ProptestConfig::default() })]

    #[test]
    fn planners_see_every_cell_of_mazes_rooms_and_scattered_obstacles(
        (text, n_free) in structured_maps(),
        agents_wanted in 1usize..=6,
        seed in any::<u64>(),
    ) {
        check_planners(&text, n_free, agents_wanted, seed)?;
    }

    #[test]
    fn planners_move_legally_and_see_every_cell(
        (text, n_free) in maps(),
        agents_wanted in 1usize..=6,
        seed in any::<u64>(),
    ) {
        let n_agents = agents_wanted.min(n_free);
        // Long enough for a depth-first tour or an STC loop with detours.
        let horizon = (6 * n_free) as u32 + 20;
        let world = text_world(&text, horizon);
        for algorithm in <ClassicAlgorithm as strum::VariantArray>::VARIANTS.iter().copied() {
            let mut env = Env::new(Arc::clone(&world), n_agents).unwrap();
            env.reset(seed);
            let mut policy = baselines_classic::policy(algorithm);
            policy.reset(&env, seed);
            let (coverage, _) = play(&mut env, policy.as_mut());
            if algorithm.name() != "random" {
                prop_assert_eq!(coverage, 1.0, "{} with {} agents on\n{}", algorithm.name(), n_agents, text);
            }
        }
        // DARP's regions partition the usable mega cells, each connected.
        let mut env = Env::new(Arc::clone(&world), n_agents).unwrap();
        env.reset(seed);
        let mut darp = DarpPolicy::default();
        darp.reset(&env, seed);
        let plan = darp.plan().unwrap();
        for (m, owner) in plan.outcome.assignment.iter().enumerate() {
            prop_assert_eq!(owner.is_some(), plan.mega.usable[m]);
        }
        for components in &plan.regions {
            prop_assert!(components.len() <= 1, "a disconnected region on\n{}", text);
        }
    }
}
