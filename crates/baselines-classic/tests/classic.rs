//! The classic planners on the paper maps.

mod common;

use std::sync::Arc;

use common::{paper_world, play, text_world};
use env_grid::{Action, Env, World};
use mvpm_policy::{ClassicAlgorithm, Policy};

/// One episode from `seed`; see [`play`].
fn episode(world: &Arc<World>, n_agents: usize, policy: &mut dyn Policy, seed: u64) -> (f64, u32) {
    let mut env = Env::new(Arc::clone(world), n_agents).unwrap();
    env.reset(seed);
    policy.reset(&env, seed);
    play(&mut env, policy)
}

#[test]
fn greedy_covers_every_paper_map_and_keeps_moving() {
    for (map, horizon) in [("map1", 1000), ("map2", 1000), ("map3", 400)] {
        let world = paper_world(map, horizon);
        for n_agents in [3, 6, 9] {
            let mut policy = baselines_classic::policy(ClassicAlgorithm::Greedy);
            let (coverage, still) = episode(&world, n_agents, policy.as_mut(), 7);
            assert_eq!(coverage, 1.0, "{map} with {n_agents} agents");
            assert!(still <= 2, "{map} with {n_agents} agents: an agent idled {still} steps");
        }
    }
}

#[test]
fn policies_repeat_with_their_seed() {
    let world = paper_world("map2", 200);
    for algorithm in <ClassicAlgorithm as strum::VariantArray>::VARIANTS.iter().copied() {
        let run = |seed| {
            let mut env = Env::new(Arc::clone(&world), 4).unwrap();
            env.reset(seed);
            let mut policy = baselines_classic::policy(algorithm);
            policy.reset(&env, seed);
            let mut actions = vec![Action::Stay; 4];
            let mut trace = Vec::new();
            while !env.is_done() {
                policy.act(&env, &mut actions).unwrap();
                env.step(&actions).unwrap();
                trace.extend(actions.iter().map(|a| a.index()));
            }
            trace
        };
        assert_eq!(run(3), run(3), "{}", algorithm.name());
        assert_ne!(run(3), run(4), "{}", algorithm.name());
    }
}

#[test]
fn wrong_slot_count_is_an_error() {
    let world = paper_world("map1", 10);
    let env = Env::new(world, 2).unwrap();
    let mut policy = baselines_classic::policy(ClassicAlgorithm::Random);
    policy.reset(&env, 0);
    assert!(policy.act(&env, &mut [Action::Stay]).is_err());
    assert!("darpa".parse::<ClassicAlgorithm>().is_err());
}

#[test]
fn gbnn_covers_the_paper_maps_and_keeps_moving() {
    for (map, horizon) in [("map1", 1000), ("map2", 1000), ("map3", 400)] {
        let world = paper_world(map, horizon);
        for n_agents in [3, 6, 9] {
            let mut policy = baselines_classic::policy(ClassicAlgorithm::Gbnn);
            let (coverage, still) = episode(&world, n_agents, policy.as_mut(), 7);
            if (map, n_agents) == ("map3", 3) {
                // T = 400 is too short for GBNN's local rule with 3 agents on
                // map3's 2,380 cells: 0.97 mean coverage over 50 episodes.
                assert!(coverage > 0.8, "{map} with {n_agents} agents: coverage {coverage}");
            } else {
                assert_eq!(coverage, 1.0, "{map} with {n_agents} agents");
            }
            assert!(still <= 2, "{map} with {n_agents} agents: an agent idled {still} steps");
        }
    }
}

#[test]
fn gbnn_does_not_circle_while_cells_remain_unseen() {
    // Found by tests/any_map.rs. Before the circling escape and the corner
    // rule for synapses, one agent shuttled between the two top-left cells of
    // the first map for ever (coverage 0.9), and on the second kept to its
    // left part (0.59 in 296 steps).
    let cases = [
        ("..#.\n.#..\n....\n", 16_841_886_774_489_745_643u64),
        (
            "....#..#...#\n.##...#..#..\n......###...\n......##...#\n...........#\n",
            11_200_445_564_513_773_871,
        ),
    ];
    for (text, seed) in cases {
        let n_free = text.chars().filter(|&ch| ch == '.').count() as u32;
        let world = text_world(text, 6 * n_free + 20);
        let mut policy = baselines_classic::policy(ClassicAlgorithm::Gbnn);
        let (coverage, _) = episode(&world, 1, policy.as_mut(), seed);
        assert_eq!(coverage, 1.0, "on\n{text}");
    }
}

#[test]
fn gbnn_activity_reads_as_a_grid_and_peaks_where_agents_head() {
    use baselines_classic::GbnnPolicy;
    let world = common::paper_world("map2", 1000);
    let mut env = env_grid::Env::new(world, 3).unwrap();
    env.reset(5);
    let mut policy = GbnnPolicy::default();
    assert_eq!(policy.activity().dim(), (0, 0));
    policy.reset(&env, 5);
    let mut actions = vec![env_grid::Action::Stay; 3];
    for _ in 0..20 {
        policy.act(&env, &mut actions).unwrap();
        env.step(&actions).unwrap();
    }
    let activity = policy.activity();
    assert_eq!(activity.dim(), (50, 50));
    let grid = env.world().grid();
    // Obstacles are inhibited, unseen free space excited.
    let obstacle = (0..50 * 50).find(|&i| !grid.is_free(i / 50, i % 50)).unwrap();
    assert!(activity[[obstacle / 50, obstacle % 50]] <= 0.0);
    assert!(activity.iter().any(|&a| a > 0.0));
}
