//! Intruders: the extrinsic test of a patrol (SPEC §6).

use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};
use strum::{Display, EnumString, IntoStaticStr, VariantArray, VariantNames};

use crate::Grid;
use crate::seeding::TieBreak;

/// How an intruder moves.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[derive(Display, EnumString, IntoStaticStr, VariantArray, VariantNames)]
#[serde(rename_all = "snake_case")]
#[strum(serialize_all = "snake_case")]
pub enum IntruderModel {
    /// Each step a uniform draw among the moves available from its cell, stay included.
    #[default]
    RandomWalk,
    /// Never moves.
    Static,
    /// Flees the nearest agent once one is within `sight`; random walk otherwise.
    Evasive,
    /// Re-drawn uniformly from the support at every step (SPEC §13).
    Iid,
}

/// Where an `iid` intruder's cell is drawn from (SPEC §13).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[derive(Display, EnumString, IntoStaticStr, VariantArray, VariantNames)]
#[serde(rename_all = "snake_case")]
#[strum(serialize_all = "snake_case")]
pub enum IntruderSupport {
    /// Every free cell.
    #[default]
    Free,
    /// All H×W cells, obstacles included (the paper-fit profile).
    Grid,
}

/// When intruders appear (SPEC §6 and §13).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[derive(Display, EnumString, IntoStaticStr, VariantArray, VariantNames)]
#[serde(rename_all = "snake_case")]
#[strum(serialize_all = "snake_case")]
pub enum IntruderSpawn {
    /// One with probability `spawn_prob` each step.
    #[default]
    Poisson,
    /// `intruder_count` of them at reset, t = 0, and none after.
    Once,
}

/// What becomes of an intruder drawn inside the team's view at its spawn (SPEC §13).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[derive(Display, EnumString, IntoStaticStr, VariantArray, VariantNames)]
#[serde(rename_all = "snake_case")]
#[strum(serialize_all = "snake_case")]
pub enum SpawnInView {
    /// It is not: spawn cells are drawn outside U (SPEC §6).
    #[default]
    Exclude,
    /// It counts as spawned and missed, and is removed (the paper-fit profile).
    Miss,
    /// It is caught at once, catch step 0.
    #[strum(serialize = "catch0")]
    #[serde(rename = "catch0")]
    Catch0,
}

impl IntruderModel {
    /// The name used in configs and on the command line.
    pub fn name(self) -> &'static str {
        self.into()
    }
}

/// When intruders appear under SPEC §6, how they move and how long they stay
/// (SPEC §13's spawn and support settings sit beside it in
/// [`EnvConfig`](crate::EnvConfig)).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct IntruderConfig {
    /// How an intruder moves.
    pub model: IntruderModel,
    /// Probability that one intruder spawns in a step (default 0.01).
    pub spawn_prob: f64,
    /// Chebyshev distance at which an evasive intruder notices an agent.
    pub sight: u32,
    /// Steps after which an uncaught intruder leaves and counts as missed.
    pub lifetime: Option<u32>,
}

impl Default for IntruderConfig {
    fn default() -> Self {
        IntruderConfig { model: IntruderModel::RandomWalk, spawn_prob: 0.01, sight: 4, lifetime: None }
    }
}

/// The cells an intruder may be drawn at: all of the map's, or its free ones.
#[derive(Debug, Clone, Copy)]
pub(crate) enum SupportCells<'a> {
    All(u32),
    Listed(&'a [u32]),
}

impl SupportCells<'_> {
    /// The support of `support` on `grid`.
    pub(crate) fn of(grid: &Grid, support: IntruderSupport) -> SupportCells<'_> {
        match support {
            IntruderSupport::Grid => SupportCells::All(grid.n_cells() as u32),
            IntruderSupport::Free => SupportCells::Listed(grid.free_cells()),
        }
    }

    pub(crate) fn len(self) -> usize {
        match self {
            SupportCells::All(n) => n as usize,
            SupportCells::Listed(cells) => cells.len(),
        }
    }

    pub(crate) fn get(self, k: usize) -> u32 {
        match self {
            SupportCells::All(_) => k as u32,
            SupportCells::Listed(cells) => cells[k],
        }
    }

    /// A uniform draw.
    pub(crate) fn draw(self, rng: &mut ChaCha8Rng) -> u32 {
        use rand::Rng;
        self.get(rng.random_range(0..self.len()))
    }

    pub(crate) fn iter(self) -> impl Iterator<Item = u32> {
        (0..self.len()).map(move |k| self.get(k))
    }
}

/// A live intruder. Each owns its random stream, so one intruder's draws never
/// shift another's.
#[derive(Debug, Clone)]
pub struct Intruder {
    /// Its id, unique within the episode.
    pub id: u32,
    /// Map cell, `row * width + col`.
    pub cell: u32,
    /// The step at which it spawned.
    pub spawned_at: u32,
    pub(crate) rng: ChaCha8Rng,
}

impl Intruder {
    /// Moves one step under `model`, given the agents' map cells and, for
    /// `iid`, the support its cell is drawn from.
    pub(crate) fn advance(
        &mut self,
        grid: &Grid,
        model: IntruderModel,
        sight: u32,
        agents: &[u32],
        support: SupportCells<'_>,
    ) {
        if model == IntruderModel::Iid {
            self.cell = support.draw(&mut self.rng);
            return;
        }
        let (row, col) = grid.position(self.cell);
        let mask = grid.available(row, col);
        let next = match model {
            IntruderModel::Static | IntruderModel::Iid => return,
            IntruderModel::RandomWalk => self.random_move(grid, mask),
            IntruderModel::Evasive => {
                let threatened = agents.iter().any(|&a| {
                    let (ar, ac) = grid.position(a);
                    ar.abs_diff(row).max(ac.abs_diff(col)) <= sight as usize
                });
                if threatened { self.flee(grid, mask, agents) } else { self.random_move(grid, mask) }
            }
        };
        self.cell = next;
    }

    fn random_move(&mut self, grid: &Grid, mask: crate::ActionMask) -> u32 {
        let action = mask.sample(&mut self.rng);
        grid.apply(self.cell, action).unwrap_or(self.cell)
    }

    /// The available move farthest (squared Euclidean) from the nearest agent,
    /// ties broken uniformly at random.
    fn flee(&mut self, grid: &Grid, mask: crate::ActionMask, agents: &[u32]) -> u32 {
        // Squared distances are small integers, exact in f64: ties are exact.
        let mut pick = TieBreak::new(self.cell, -1.0, 0.0);
        for action in mask.iter() {
            let Some(target) = grid.apply(self.cell, action) else { continue };
            let (tr, tc) = grid.position(target);
            let score = agents
                .iter()
                .map(|&a| {
                    let (ar, ac) = grid.position(a);
                    let (dr, dc) = (tr as i64 - ar as i64, tc as i64 - ac as i64);
                    dr * dr + dc * dc
                })
                .min()
                .unwrap_or(0);
            pick.offer(target, score as f64, &mut self.rng);
        }
        pick.best()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::seeding::{Stream, indexed_rng};

    /// χ² of observed counts against a uniform expectation.
    fn chi_square(counts: &[u32]) -> f64 {
        let n: u32 = counts.iter().sum();
        let expected = f64::from(n) / counts.len() as f64;
        counts.iter().map(|&c| (f64::from(c) - expected).powi(2) / expected).sum()
    }

    #[test]
    fn iid_cells_are_uniform_over_their_support() {
        // 6×6 with 8 obstacles: 36 grid cells, 28 free.
        let grid = Grid::parse("......\n.##...\n.##.#.\n....#.\n.#..#.\n.#....\n", "t").unwrap();
        let draws = 36_000;
        for support in [IntruderSupport::Grid, IntruderSupport::Free] {
            let cells = SupportCells::of(&grid, support);
            let mut intruder =
                Intruder { id: 0, cell: 0, spawned_at: 0, rng: indexed_rng(7, Stream::Intruder, 0) };
            let mut counts = vec![0u32; grid.n_cells()];
            for _ in 0..draws {
                intruder.advance(&grid, IntruderModel::Iid, 4, &[0], cells);
                counts[intruder.cell as usize] += 1;
            }
            let on_support: Vec<u32> = cells.iter().map(|c| counts[c as usize]).collect();
            assert_eq!(on_support.iter().sum::<u32>(), draws, "{support}: every draw lands on the support");
            // 99.9 % quantiles of χ² with 35 and 27 degrees of freedom: 66.6 and 55.5.
            let bound = if support == IntruderSupport::Grid { 66.6 } else { 55.5 };
            let chi = chi_square(&on_support);
            assert!(chi < bound, "{support}: χ² = {chi}");
            // The bound has teeth: read as uniform over the other support, the same draws fail.
            let all: Vec<u32> = (0..grid.n_cells()).map(|c| counts[c]).collect();
            if support == IntruderSupport::Free {
                assert!(chi_square(&all) > 1000.0, "free-only draws do not pass as grid-uniform");
            }
        }
    }
}
