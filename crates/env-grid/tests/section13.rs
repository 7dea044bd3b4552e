//! The paper-fit settings of SPEC §13: λ growth on its own horizon, `iid`
//! intruders over their support, intruders spawned once at reset, and what
//! becomes of one drawn inside the team's view.

use std::sync::Arc;

use env_grid::seeding::{Stream, stream_rng};
use env_grid::{
    Action, Env, EnvConfig, Grid, IntruderModel, IntruderSpawn, IntruderSupport, SpawnInView, World,
};

/// 6×6 with obstacles.
const SMALL: &str = "......\n.##...\n.##.#.\n....#.\n.#..#.\n.#....\n";

fn env(text: &str, n_agents: usize, config: EnvConfig) -> Env {
    let grid = Grid::parse(text, "t").unwrap();
    Env::new(Arc::new(World::new(grid, config).unwrap()), n_agents).unwrap()
}

fn once(support: IntruderSupport, in_view: SpawnInView) -> EnvConfig {
    let mut config = EnvConfig::new(50);
    config.intruders.model = IntruderModel::Iid;
    config.intruder_support = support;
    config.intruder_spawn = IntruderSpawn::Once;
    config.spawn_in_view = in_view;
    config
}

/// The map cells the team sees now (the union of the footprints).
fn in_view(env: &Env) -> Vec<bool> {
    let world = env.world();
    let grid = world.grid();
    let mut seen = vec![false; grid.n_cells()];
    for (row, col) in env.positions() {
        for (r, c) in world.footprint(row, col) {
            seen[r * grid.width() + c] = true;
        }
    }
    seen
}

#[test]
fn lambda_grows_by_one_over_lambda_horizon() {
    for (horizon, lambda_horizon) in [(100, None), (100, Some(7)), (20, Some(10_000))] {
        let mut config = EnvConfig::new(horizon);
        config.lambda_horizon = lambda_horizon;
        let growth = f64::from(lambda_horizon.unwrap_or(horizon));
        let mut env = env("..........\n", 1, config);
        env.reset(3);
        let start = env.positions().next().unwrap();
        // Walk away along the row and back: the start cell stays unseen a while.
        let away = if start.1 < 5 { Action::Right } else { Action::Left };
        for t in 1..=4u32 {
            env.step(&[away]).unwrap();
            if t >= 2 {
                let unseen_for = f64::from(t - 1);
                let expected = (unseen_for / growth).min(0.5);
                let got = env.lambda(start.0, start.1);
                assert!((got - expected).abs() <= 1e-15 * expected, "t = {t}: {got} vs {expected}");
            }
        }
        assert_eq!(env.horizon(), horizon, "the episode still lasts T steps");
    }
}

#[test]
fn spawns_in_view_are_uniform_and_missed_or_caught_at_once() {
    for support in [IntruderSupport::Grid, IntruderSupport::Free] {
        for rule in [SpawnInView::Miss, SpawnInView::Catch0] {
            let mut env = env(SMALL, 1, once(support, rule));
            let n_cells = env.world().grid().n_cells();
            let mut counts = vec![0u32; n_cells];
            let (mut spawned, mut in_view_at_spawn) = (0u32, 0u32);
            for seed in 0..7_200 {
                env.reset(seed);
                let events = env.events();
                assert_eq!(events.spawned.len(), 1, "one intruder at reset");
                let s = events.spawned[0];
                let cell = s.row * 6 + s.col;
                counts[cell] += 1;
                spawned += 1;
                let visible = in_view(&env)[cell];
                if visible {
                    in_view_at_spawn += 1;
                }
                let m = env.metrics();
                assert_eq!(m.spawned, 1);
                match rule {
                    SpawnInView::Miss => {
                        assert_eq!(
                            (events.missed.len(), m.missed),
                            (usize::from(visible), u32::from(visible))
                        );
                        assert!(events.caught.is_empty());
                    }
                    SpawnInView::Catch0 => {
                        assert_eq!(
                            (events.caught.len(), m.caught),
                            (usize::from(visible), u32::from(visible))
                        );
                        if visible {
                            assert_eq!(m.mean_catch_step, Some(0.0));
                        }
                    }
                    SpawnInView::Exclude => unreachable!(),
                }
                assert_eq!(env.intruders().len(), usize::from(!visible), "live only if unseen");
            }
            let grid = env.world().grid();
            let support_cells: Vec<usize> = (0..n_cells)
                .filter(|&c| support == IntruderSupport::Grid || grid.is_free(c / 6, c % 6))
                .collect();
            let expected = f64::from(spawned) / support_cells.len() as f64;
            let chi: f64 =
                support_cells.iter().map(|&c| (f64::from(counts[c]) - expected).powi(2) / expected).sum();
            assert!(chi < 66.6, "{support}/{rule}: χ² = {chi}");
            assert!(
                support_cells.len() == n_cells
                    || (0..n_cells).all(|c| grid.is_free(c / 6, c % 6) || counts[c] == 0)
            );
            assert!(in_view_at_spawn > 0 && in_view_at_spawn < spawned);
        }
    }
}

#[test]
fn excluded_spawns_are_never_in_view() {
    let mut env = env(SMALL, 2, once(IntruderSupport::Grid, SpawnInView::Exclude));
    for seed in 0..2_000 {
        env.reset(seed);
        let view = in_view(&env);
        for s in &env.events().spawned {
            assert!(!view[s.row * 6 + s.col], "seed {seed}: spawned in view");
        }
        assert_eq!(env.metrics().missed, 0);
    }
}

#[test]
fn iid_intruders_stand_on_obstacles_and_are_caught_wherever_the_team_looks() {
    let mut config = once(IntruderSupport::Grid, SpawnInView::Miss);
    config.intruder_count = 3;
    let mut env = env(SMALL, 1, config);
    let mut rng = stream_rng(1, Stream::Exploration);
    let mut on_obstacle = 0;
    for seed in 0..300 {
        env.reset(seed);
        while !env.is_done() {
            let actions: Vec<Action> = env.action_masks().map(|m| m.sample(&mut rng)).collect();
            env.step(&actions).unwrap();
            assert!(env.events().spawned.is_empty(), "no spawns after reset under \"once\"");
            // A live intruder is never in view, obstacle or not: it would have been caught.
            let view = in_view(&env);
            let grid = env.world().grid();
            for intruder in env.intruders() {
                let c = intruder.cell as usize;
                assert!(!view[c]);
                on_obstacle += usize::from(!grid.is_free(c / 6, c % 6));
            }
        }
        let m = env.metrics();
        assert_eq!(m.spawned, 3);
        assert_eq!(m.caught + m.missed + env.intruders().len() as u32, 3);
    }
    assert!(on_obstacle > 0, "grid-supported intruders stand on obstacles");
}
