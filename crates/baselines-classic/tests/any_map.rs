//! Every classic planner on random valid maps: legal moves only, no panic,
//! and, given time, every free cell seen (random sees most, not surely).

mod common;

use std::sync::Arc;

use baselines_classic::DarpPolicy;
use common::{play, text_world};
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

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, ..ProptestConfig::default() })]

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
