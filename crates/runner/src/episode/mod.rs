//! Episodes to watch: one episode of a team recorded step by step
//! ([`Film`]), drawn as an animated GIF ([`gif`]) or as a self-contained web
//! page with play, pause and a scrubber ([`html`]).
//!
//! A film keeps what the pictures need and no more: each step's positions,
//! the reward, the intruders and the catches. λ is not stored per step: the
//! cells a team sees follow from its positions through each cell's
//! footprint ([`Film::footprints`]), and λ from when each cell was last seen
//! through the table the environment reads ([`Film::lambda_table`]), so the
//! GIF, the page (which replays it in JavaScript) and the environment agree
//! bit for bit. `tests` below checks the replay against the environment.

pub mod gif;
pub mod html;

use anyhow::Result;
use env_grid::{Action, Env};
use mvpm_policy::Policy;
use serde::Serialize;

/// One step of a film (index 0 is the state after reset).
#[derive(Debug, Clone, Serialize)]
pub struct Shot {
    /// The step t.
    pub t: u32,
    /// Each agent's cell, `row * width + col`.
    pub agents: Vec<u32>,
    /// The team reward of this step (0 at reset).
    pub reward: f64,
    /// The team reward summed over steps 1..=t.
    pub total: f64,
    /// Covered free cells over free cells.
    pub coverage: f64,
    /// The cells of the live intruders.
    pub intruders: Vec<u32>,
    /// The cells where intruders were caught at this step.
    pub catches: Vec<u32>,
}

/// One team's episode, step by step.
#[derive(Debug, Clone, Serialize)]
pub struct Film {
    /// Who acted (the algorithm's name).
    pub label: String,
    /// Map rows.
    pub height: usize,
    /// Map columns.
    pub width: usize,
    /// Whether each cell is an obstacle, row-major.
    pub obstacles: Vec<bool>,
    /// The free cells an agent on each cell sees (empty for obstacles).
    pub footprints: Vec<Vec<u32>>,
    /// The horizon T.
    pub horizon: u32,
    /// λ_max.
    pub lambda_max: f64,
    /// λ of a free cell last seen `age` steps ago, for age 0..=⌈λ_max·T⌉
    /// (older cells read the last entry).
    pub lambda_table: Vec<f64>,
    /// The episode seed.
    pub seed: u64,
    /// Steps 0..=T.
    pub shots: Vec<Shot>,
}

impl Film {
    /// Plays one episode of `policy` in `env` from `seed` and records it.
    pub fn record(env: &mut Env, policy: &mut dyn Policy, seed: u64) -> Result<Film> {
        let label = policy.name().to_string();
        env.reset(seed);
        policy.reset(env, seed);
        let grid = env.world().grid();
        let (height, width) = (grid.height(), grid.width());
        let obstacles: Vec<bool> = (0..height * width).map(|i| !grid.is_free(i / width, i % width)).collect();
        let footprints = (0..height * width)
            .map(|i| {
                if obstacles[i] {
                    return Vec::new();
                }
                let cells = env.world().footprint(i / width, i % width).into_iter();
                cells.map(|(r, c)| (r * width + c) as u32).filter(|&c| !obstacles[c as usize]).collect()
            })
            .collect();
        let params = env.info().params();
        let lambda_table = (0..=params.saturation_age()).map(|age| params.lambda_of_age(age)).collect();
        let mut film = Film {
            label,
            height,
            width,
            obstacles,
            footprints,
            horizon: env.horizon(),
            lambda_max: params.lambda_max(),
            lambda_table,
            seed,
            shots: Vec::with_capacity(env.horizon() as usize + 1),
        };
        let mut last_cells = std::collections::HashMap::new();
        film.shots.push(film.shot(env, 0.0, 0.0, &mut last_cells));
        let mut actions = vec![Action::Stay; env.n_agents()];
        let mut total = 0.0;
        while !env.is_done() {
            policy.act(env, &mut actions)?;
            let outcome = env.step(&actions)?;
            total += outcome.team_reward;
            let shot = film.shot(env, outcome.team_reward, total, &mut last_cells);
            film.shots.push(shot);
        }
        Ok(film)
    }

    /// The state of `env` now. `last_cells` maps each live intruder to its
    /// cell; a caught intruder is drawn where it was last seen alive.
    fn shot(
        &self,
        env: &Env,
        reward: f64,
        total: f64,
        last_cells: &mut std::collections::HashMap<u32, u32>,
    ) -> Shot {
        let width = self.width;
        for spawn in &env.events().spawned {
            last_cells.insert(spawn.id, (spawn.row * width + spawn.col) as u32);
        }
        let catches = env.events().caught.iter().filter_map(|id| last_cells.remove(id)).collect();
        for id in &env.events().left {
            last_cells.remove(id);
        }
        for intruder in env.intruders() {
            last_cells.insert(intruder.id, intruder.cell);
        }
        Shot {
            t: env.t(),
            agents: env.agent_cells().to_vec(),
            reward,
            total,
            coverage: env.info().coverage_rate(),
            intruders: env.intruders().iter().map(|i| i.cell).collect(),
            catches,
        }
    }

    /// The team size.
    pub fn n_agents(&self) -> usize {
        self.shots.first().map_or(0, |s| s.agents.len())
    }
}

/// λ brought forward step by step: when each cell was last seen.
pub struct Replay<'a> {
    film: &'a Film,
    seen_at: Vec<i64>,
    t: i64,
}

impl<'a> Replay<'a> {
    /// Before reset: every free cell unseen.
    pub fn new(film: &'a Film) -> Replay<'a> {
        let never = -(film.lambda_table.len() as i64);
        Replay { film, seen_at: vec![never; film.obstacles.len()], t: 0 }
    }

    /// Takes in the cells the team sees at `shot`.
    pub fn advance(&mut self, shot: &Shot) {
        self.t = i64::from(shot.t);
        for &agent in &shot.agents {
            for &cell in &self.film.footprints[agent as usize] {
                self.seen_at[cell as usize] = self.t;
            }
        }
    }

    /// λ of every cell now.
    pub fn lambda(&self) -> Vec<f64> {
        let table = &self.film.lambda_table;
        let last = table.len() - 1;
        (0..self.seen_at.len())
            .map(|c| {
                if self.film.obstacles[c] {
                    0.0
                } else {
                    let age = (self.t - self.seen_at[c]).clamp(0, last as i64) as usize;
                    table[age]
                }
            })
            .collect()
    }
}

/// The colour of λ/λ_max = `v` in 0..=1: white → yellow → red → dark red,
/// the entropy maps' scale.
pub use crate::plots::heat_rgb as heat;

/// The heat colour of each of 256 levels, level = round(255 · λ/λ_max): the
/// page's colour table, and the colours a drawn λ is checked against.
pub fn heat_table() -> Vec<[u8; 3]> {
    (0..256).map(|level| heat(f64::from(level) / 255.0)).collect()
}

/// Agent colours for animations: none of them on the heat scale (no
/// yellow, orange or red), distinguishable from each other.
pub const AGENT_COLOURS: [[u8; 3]; 9] = [
    [31, 119, 180],
    [44, 160, 44],
    [148, 103, 189],
    [23, 190, 207],
    [227, 119, 194],
    [140, 86, 75],
    [0, 0, 128],
    [0, 128, 128],
    [127, 127, 127],
];

/// The colour of agent `i`.
pub fn agent_colour(i: usize) -> [u8; 3] {
    AGENT_COLOURS[i % AGENT_COLOURS.len()]
}

/// Obstacles: dark slate, apart from every heat colour and from black text.
pub const OBSTACLE: [u8; 3] = [64, 64, 72];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_replayed_lambda_is_the_environments_at_every_step() {
        let args = crate::EnvArgs::for_map(std::path::PathBuf::from("map3"), 3);
        let mut env = args.build_env().expect("three agents on the paper's map3");
        let mut policy = baselines_classic::policy(mvpm_policy::ClassicAlgorithm::Random);
        let film = Film::record(&mut env, policy.as_mut(), 7).expect("an episode plays");
        assert_eq!(film.shots.len(), env.horizon() as usize + 1);

        // Step through the same episode again and compare λ after each step.
        env.reset(7);
        policy.reset(&env, 7);
        let mut replay = Replay::new(&film);
        let mut actions = vec![Action::Stay; 3];
        for (t, shot) in film.shots.iter().enumerate() {
            if t > 0 {
                policy.act(&env, &mut actions).expect("random acts");
                env.step(&actions).expect("a legal step");
            }
            replay.advance(shot);
            let expected: Vec<f64> = env.lambda_map().iter().copied().collect();
            assert_eq!(replay.lambda(), expected, "λ at step {t}");
            assert_eq!(shot.agents, env.agent_cells(), "agents at step {t}");
        }
        assert_eq!(film.shots.last().map(|s| s.total), Some(env.metrics().total_reward));
    }

    #[test]
    fn heat_runs_from_white_to_dark_red_and_agents_stay_off_it() {
        let table = heat_table();
        assert_eq!(table[0], [255, 255, 255]);
        assert_eq!(table[255], [140, 0, 0]);
        for agent in AGENT_COLOURS {
            assert!(!table.contains(&agent), "{agent:?} is on the heat scale");
        }
    }
}
