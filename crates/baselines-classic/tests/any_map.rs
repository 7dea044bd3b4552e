//! Every classic planner on random valid maps: legal moves only, no panic,
//! and, given time, every free cell seen (random sees most, not surely).

use std::sync::Arc;

use baselines_classic::{ClassicAlgorithm, DarpPolicy, Policy};
use env_grid::{Action, Env, EnvConfig, Grid, World};
use proptest::prelude::*;

/// A valid map text: random obstacles, then every free cell outside the
/// largest 4-connected free component blocked (the loader rejects maps whose
/// free cells are not connected).
fn map_text(height: usize, width: usize, blocked: &[bool]) -> Option<String> {
    let free = |cell: usize| !blocked[cell];
    let mut component = vec![usize::MAX; height * width];
    let mut sizes = Vec::new();
    for start in 0..height * width {
        if !free(start) || component[start] != usize::MAX {
            continue;
        }
        let id = sizes.len();
        let mut stack = vec![start];
        component[start] = id;
        let mut size = 0;
        while let Some(cell) = stack.pop() {
            size += 1;
            let (r, c) = (cell / width, cell % width);
            let mut push = |n: usize| {
                if free(n) && component[n] == usize::MAX {
                    component[n] = id;
                    stack.push(n);
                }
            };
            if r > 0 {
                push(cell - width);
            }
            if r + 1 < height {
                push(cell + width);
            }
            if c > 0 {
                push(cell - 1);
            }
            if c + 1 < width {
                push(cell + 1);
            }
        }
        sizes.push(size);
    }
    let largest = (0..sizes.len()).max_by_key(|&id| (sizes[id], std::cmp::Reverse(id)))?;
    let mut text = String::new();
    for r in 0..height {
        for c in 0..width {
            text.push(if component[r * width + c] == largest { '.' } else { '#' });
        }
        text.push('\n');
    }
    Some(text)
}

fn maps() -> impl Strategy<Value = (String, usize)> {
    (3usize..=14, 3usize..=14)
        .prop_flat_map(|(h, w)| {
            (Just(h), Just(w), proptest::collection::vec(proptest::bool::weighted(0.3), h * w))
        })
        .prop_filter_map("no free cell", |(h, w, blocked)| {
            let text = map_text(h, w, &blocked)?;
            let n_free = text.chars().filter(|&ch| ch == '.').count();
            Some((text, n_free))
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
        let world = Arc::new(World::new(Grid::parse(&text, "generated").unwrap(), EnvConfig::new(horizon)).unwrap());
        for algorithm in ClassicAlgorithm::ALL {
            let mut env = Env::new(Arc::clone(&world), n_agents).unwrap();
            env.reset(seed);
            let mut policy = algorithm.policy();
            policy.reset(&env, seed);
            let mut actions = vec![Action::Stay; n_agents];
            while !env.is_done() {
                policy.act(&env, &mut actions).unwrap();
                for (agent_idx, &a) in actions.iter().enumerate() {
                    prop_assert!(env.available_actions(agent_idx).contains(a), "{}: unavailable action on\n{text}", algorithm.name());
                }
                env.step(&actions).unwrap();
            }
            if algorithm.name() != "random" {
                prop_assert_eq!(env.metrics().coverage_rate, 1.0, "{} with {} agents on\n{}", algorithm.name(), n_agents, text);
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
