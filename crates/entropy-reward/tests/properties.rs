//! Invariants of entropy, λ dynamics and reward splitting, over random maps and
//! random footprints.

use entropy_reward::{
    CellKind, CoverageReward, Entropy, EntropyReward, Footprints, InfoMap, InfoParams, RewardModel,
};
use proptest::prelude::*;

fn kinds() -> impl Strategy<Value = Vec<CellKind>> {
    prop::collection::vec(
        prop_oneof![
            6 => Just(CellKind::Free),
            1 => Just(CellKind::Obstacle),
            1 => Just(CellKind::Outside),
        ],
        1..40,
    )
}

/// A sequence of steps, each a list of per-agent footprints (sets of cells).
fn episode(n_cells: usize) -> impl Strategy<Value = Vec<Vec<Vec<u32>>>> {
    let footprint =
        prop::collection::btree_set(0..n_cells as u32, 0..6).prop_map(|s| s.into_iter().collect::<Vec<_>>());
    let n_agents = 1..4usize;
    n_agents
        .prop_flat_map(move |n| prop::collection::vec(prop::collection::vec(footprint.clone(), n..=n), 1..25))
}

fn map_and_episode() -> impl Strategy<Value = (Vec<CellKind>, Vec<Vec<Vec<u32>>>, u32)> {
    (kinds(), 1..30u32).prop_flat_map(|(k, horizon)| {
        let n = k.len();
        (Just(k), episode(n), Just(horizon))
    })
}

fn footprints(agents: &[Vec<u32>]) -> Footprints {
    let mut f = Footprints::default();
    for a in agents {
        f.push_agent(a);
    }
    f
}

fn union(agents: &[Vec<u32>]) -> Vec<usize> {
    let mut all: Vec<usize> = agents.iter().flatten().map(|&c| c as usize).collect();
    all.sort_unstable();
    all.dedup();
    all
}

proptest! {
    #[test]
    fn entropy_bounds_on_half_interval(lambda in 0.0f64..=0.5) {
        for e in [Entropy::SingleTerm, Entropy::Bernoulli] {
            prop_assert_eq!(e.value(0.0), 0.0);
            let v = e.value(lambda);
            prop_assert!(v >= 0.0);
            prop_assert!(v <= e.max_on(0.5) + 1e-15);
        }
    }

    #[test]
    fn bernoulli_monotone_on_half_interval(a in 0.0f64..=0.5, b in 0.0f64..=0.5) {
        let (lo, hi) = if a <= b { (a, b) } else { (b, a) };
        prop_assert!(Entropy::Bernoulli.value(lo) <= Entropy::Bernoulli.value(hi));
    }

    #[test]
    fn lambda_stays_in_range_and_rewards_add_up(
        (kinds, steps, horizon) in map_and_episode(),
        lambda_max in 0.05f64..=1.0,
        coverage in any::<bool>(),
    ) {
        let mut map = InfoMap::new(kinds.clone(), InfoParams::new(horizon, lambda_max).unwrap());
        let entropy = EntropyReward { entropy: Entropy::SingleTerm };
        let model: &dyn RewardModel = if coverage { &CoverageReward } else { &entropy };
        let mut previous_union: Vec<usize> = Vec::new();
        for agents in &steps {
            let f = footprints(agents);
            let seen = union(agents);
            let entropy_before: f64 = seen.iter().map(|&c| Entropy::SingleTerm.value(map.lambda(c))).sum();
            let mut rewards = vec![f64::NAN; agents.len()];
            let gain = map.step(&f, model, &mut rewards).unwrap();

            // Σ_i r_i is R_t: nothing lost or counted twice by the split.
            let sum: f64 = rewards.iter().sum();
            prop_assert!((sum - gain.team_reward).abs() <= 1e-12 * (1.0 + gain.team_reward.abs()));

            for (c, kind) in kinds.iter().enumerate() {
                let l = map.lambda(c);
                prop_assert!((0.0..=lambda_max).contains(&l));
                if *kind != CellKind::Free {
                    prop_assert_eq!(l, 0.0);
                }
            }
            for &c in &seen {
                prop_assert_eq!(map.lambda(c), 0.0);
            }

            if !coverage {
                // The entropy reward is exactly the entropy removed from the seen cells.
                let entropy_after: f64 = seen.iter().map(|&c| Entropy::SingleTerm.value(map.lambda(c))).sum();
                prop_assert!((gain.team_reward - (entropy_before - entropy_after)).abs() < 1e-9);
            }

            // A cell seen on two consecutive steps earns nothing the second time.
            if seen.iter().all(|c| previous_union.contains(c)) {
                prop_assert_eq!(gain.team_reward, 0.0);
            }
            previous_union = seen;
        }
    }

    #[test]
    fn coverage_counts_free_cells_once((kinds, steps, horizon) in map_and_episode()) {
        let mut map = InfoMap::new(kinds.clone(), InfoParams::new(horizon, 0.5).unwrap());
        let mut ever = std::collections::BTreeSet::new();
        let mut total_new = 0;
        for agents in &steps {
            let mut rewards = vec![0.0; agents.len()];
            let gain = map.step(&footprints(agents), &CoverageReward, &mut rewards).unwrap();
            total_new += gain.newly_covered;
            prop_assert_eq!(gain.team_reward, f64::from(gain.newly_covered));
            ever.extend(union(agents).into_iter().filter(|&c| kinds[c] == CellKind::Free));
        }
        prop_assert_eq!(total_new as usize, ever.len());
        prop_assert_eq!(map.n_covered() as usize, ever.len());
    }
}

proptest! {
    /// The O(1) totals and block sums, with saturation settled by the map
    /// itself at the end of every step, equal a brute-force sum over cells at
    /// every step.
    #[test]
    fn running_sums_match_brute_force(
        (kinds, steps, horizon) in map_and_episode(),
        lambda_max in 0.05f64..=1.0,
        n_blocks in 1usize..5,
    ) {
        use std::sync::Arc;
        use entropy_reward::Blocks;

        let n = kinds.len();
        let block_of: Arc<[u32]> = (0..n)
            .map(|c| if c % 7 == 6 { Blocks::NONE } else { (c % n_blocks) as u32 })
            .collect();
        let mut map = InfoMap::new(kinds.clone(), InfoParams::new(horizon, lambda_max).unwrap());
        let partition = map.add_blocks(Blocks::new(Arc::clone(&block_of), n_blocks).unwrap());
        let mut initial = Footprints::default();
        initial.push_agent(&[0]);
        map.observe_initial(&initial).unwrap();
        for (k, agents) in steps.iter().enumerate() {
            let t = k + 1;
            let f = footprints(agents);
            let mut rewards = vec![0.0; agents.len()];
            map.step(&f, &CoverageReward, &mut rewards).unwrap();

            let brute: f64 = (0..n).map(|c| map.lambda(c)).sum();
            prop_assert!((map.lambda_total() - brute).abs() < 1e-9, "t = {}: {} vs {}", t, map.lambda_total(), brute);
            for b in 0..n_blocks {
                let cells = (0..n).filter(|&c| block_of[c] == b as u32);
                let lambda: f64 = cells.clone().map(|c| map.lambda(c)).sum();
                let coverage: f64 = cells.map(|c| f64::from(map.coverage_state()[c])).sum();
                prop_assert!((map.lambda_block_sum(partition, b) - lambda).abs() < 1e-9);
                prop_assert!((map.coverage_block_sum(partition, b) - coverage).abs() < 1e-9);
            }
        }
    }
}
