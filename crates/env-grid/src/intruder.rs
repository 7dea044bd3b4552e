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
}

impl IntruderModel {
    /// The name used in configs and on the command line.
    pub fn name(self) -> &'static str {
        self.into()
    }
}

/// When intruders appear, how they move and how long they stay.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct IntruderConfig {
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

/// A live intruder. Each owns its random stream, so one intruder's draws never
/// shift another's.
#[derive(Debug, Clone)]
pub struct Intruder {
    pub id: u32,
    /// Map cell, `row * width + col`.
    pub cell: u32,
    /// The step at which it spawned.
    pub spawned_at: u32,
    pub(crate) rng: ChaCha8Rng,
}

impl Intruder {
    /// Moves one step under `model`, given the agents' map cells.
    pub(crate) fn advance(&mut self, grid: &Grid, model: IntruderModel, sight: u32, agents: &[u32]) {
        let (row, col) = grid.position(self.cell);
        let mask = grid.available(row, col);
        let next = match model {
            IntruderModel::Static => return,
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
