//! [`GbnnPolicy`]: the Glasius bio-inspired neural network, made persistent.

use env_grid::seeding::{Stream, TieBreak, stream_rng};
use env_grid::{Action, Env, Grid};
use mvpm_policy::{Policy, PolicyError, check_slots};
use ndarray::ArrayView2;
use rand_chacha::ChaCha8Rng;

use crate::paths::Bfs;
use crate::pressed_for_time;

/// Glasius bio-inspired neural network coverage (Glasius, Komoda & Gielen 1995;
/// Zhu et al., JIRS 94, 2019), made persistent.
///
/// One neuron per map cell with activity x_k, updated once per step:
/// x_k ← g(Σ_j w_kj·\[x_j\]⁺ + I_k), w_kj = exp(−γ·|k − j|²) over the 8
/// neighbours, g(v) = clamp(β·v, −1, 1). Obstacles get I = −E. A free cell's
/// input is what an agent standing there would see: E times the mean, over
/// its sensor footprint, of a cell value that is 1 for a never-seen cell and
/// w·λ/λ_max (w = 0.1) for a seen one, plus a bonus b = 1 when the footprint
/// holds a never-seen cell, all over 1 + b so the input stays within E. The
/// reference's tool is a point, so its input is the cell's own "uncovered"
/// flag; with a 3×3 sensor
/// the cell's own flag is cleared from a cell away, and agents following it
/// zig-zag through the middle of unseen areas and leave strips behind. The
/// λ term replaces the reference's one-off flag, so the field keeps pulling
/// agents back to cells that have gone unseen; w < 1 keeps a first look
/// ahead of a second one, which a short horizon (map3, T = 400) needs
/// to finish its first sweep. E·β < 1 keeps g out of saturation at a single
/// cell. Each agent moves to the available neighbour of highest activity,
/// scaled by (1 − c·|Δθ|/π) to prefer going straight, with cells already
/// taken by a teammate this step reserved; when no neighbour is positive it
/// follows a shortest path to the most active reachable cell.
///
/// Seen cells' positive input makes local maxima the field's propagation
/// from far unseen cells cannot outweigh, so an agent can circle a patrolled
/// area forever while cells elsewhere were never seen (found by the random-map
/// property test: a pocket behind a wall corner, 3- and 20-step loops). An
/// agent whose footprint has held no never-seen cell for 25 steps while some
/// remain is therefore taken to be circling, like the reference's deadlock,
/// and escapes the same way: a shortest path, to the nearest cell from which
/// a never-seen cell is in view.
#[derive(Debug, Clone)]
pub struct GbnnPolicy {
    rng: ChaCha8Rng,
    /// The map's (height, width), for reading `activity` as a grid.
    shape: (usize, usize),
    activity: Vec<f64>,
    next: Vec<f64>,
    headings: Vec<Option<Action>>,
    /// The lattice's synapses in compressed rows: cell k's are
    /// `synapses[synapse_start[k]..synapse_start[k + 1]]`, as (neighbour, w_kj).
    synapse_start: Vec<u32>,
    synapses: Vec<(u32, f64)>,
    /// Per agent: steps since its footprint last held a never-seen cell.
    since_first_look: Vec<u32>,
    reserved: Vec<u32>,
    /// Per information-map cell: its value this step (see the type's docs).
    cell_value: Vec<f64>,
    /// Per information-map cell: claimed this step as some escaping agent's
    /// first look (only when the team is pressed for time).
    first_look_claimed: Vec<bool>,
    paths: Bfs,
}

/// Decay of the lateral weights with squared distance.
const GAMMA: f64 = 0.7;
/// Slope of the transfer function g.
const BETA: f64 = 0.25;
/// Input strength E (E·β < 1).
const INPUT: f64 = 2.0;
/// Weight w of a seen cell's λ/λ_max against a never-seen cell's 1 (0.03,
/// 0.1 and 0.25 cover alike and earn within 1 % of each other on map2).
const SEEN_WEIGHT: f64 = 0.1;
// A value of 1 marks a never-seen cell (see `update_activity`).
const _: () = assert!(SEEN_WEIGHT < 1.0);
/// Added to the footprint's mean value when it holds a never-seen cell, so
/// that one cell left behind draws agents about as strongly as open unseen
/// space: as a mere ninth of the mean, a single leftover cell loses against
/// revisits (map3 with 6 agents then ends short of full coverage in 19 of 50
/// episodes; with the bonus, in none).
const FIRST_LOOK_BONUS: f64 = 1.0;
/// Steps without a first look, while cells remain unseen, after which an
/// agent counts as circling (see the type's docs). Fewer turn GBNN into a
/// frontier planner (10 steps: about 1 % less reward on map2); more leave
/// circling agents circling longer (50 steps earn the same as 25 and cover
/// less).
const STUCK_STEPS: u32 = 25;

/// The same when the team has no time to circle ([`pressed_for_time`]: map3
/// with 3 agents; every other paper cell keeps 25). Then an agent whose last
/// step gave no first look heads for one at once, and escaping agents claim
/// the unseen cells they head for (see `head_for_first_look`): map3 with 3
/// agents reaches full coverage in 44 of 50 episodes (`mvpm eval --episodes
/// 50 --seed 0`), against 33 with 2 steps, 32 with 3, 18 with 5 and 16 with 5
/// and no claims; 0 steps (never follow the field while cells are unseen)
/// oscillates and covers 0.74.
const PRESSED_STUCK_STEPS: u32 = 1;

/// How much a full reversal costs against going straight (0.1 rather than
/// 0.5 covers map1 with 3 agents fully in 50 rather than 37 of 50 episodes).
const TURN_COST: f64 = 0.1;

impl Default for GbnnPolicy {
    fn default() -> Self {
        GbnnPolicy {
            rng: stream_rng(0, Stream::Exploration),
            shape: (0, 0),
            activity: Vec::new(),
            next: Vec::new(),
            headings: Vec::new(),
            since_first_look: Vec::new(),
            synapse_start: Vec::new(),
            synapses: Vec::new(),
            reserved: Vec::new(),
            cell_value: Vec::new(),
            first_look_claimed: Vec::new(),
            paths: Bfs::default(),
        }
    }
}

impl GbnnPolicy {
    /// The neural activity x of every cell after the last step, H×W (empty
    /// before the first episode): the field the agents climb.
    pub fn activity(&self) -> ArrayView2<'_, f64> {
        ArrayView2::from_shape(self.shape, &self.activity).expect("the activity holds height × width cells")
    }

    fn update_activity(&mut self, env: &Env) {
        let world = env.world();
        let grid = world.grid();
        let info = env.info();
        let lambda_max = world.config().lambda_max;
        self.cell_value.clear();
        self.cell_value.resize(info.n_cells(), 0.0);
        for cell in 0..grid.n_cells() as u32 {
            let (r, c) = grid.position(cell);
            if grid.is_free(r, c) {
                let i = world.info_index(cell);
                self.cell_value[i] =
                    if info.is_covered(i) { SEEN_WEIGHT * info.lambda(i) / lambda_max } else { 1.0 };
            }
        }
        for cell in 0..grid.n_cells() {
            let (r, c) = grid.position(cell as u32);
            let input = if grid.is_free(r, c) {
                let footprint = world.footprint_indices(cell as u32);
                let total: f64 = footprint.iter().map(|&i| self.cell_value[i as usize]).sum();
                let mean = total / footprint.len() as f64;
                let first_look = if self.sees_never_seen(env, cell as u32) { FIRST_LOOK_BONUS } else { 0.0 };
                INPUT * (mean + first_look) / (1.0 + FIRST_LOOK_BONUS)
            } else {
                -INPUT
            };
            let mut sum = input;
            let (from, to) = (self.synapse_start[cell] as usize, self.synapse_start[cell + 1] as usize);
            for &(neighbour, weight) in &self.synapses[from..to] {
                let x = self.activity[neighbour as usize];
                if x > 0.0 {
                    sum += weight * x;
                }
            }
            self.next[cell] = (BETA * sum).clamp(-1.0, 1.0);
        }
        std::mem::swap(&mut self.activity, &mut self.next);
    }

    /// The lattice: w_kj = exp(−γ·|k − j|²) to each of the 8 neighbours, but
    /// diagonal synapses follow the motion rule (none across an obstacle's
    /// corner), or activity would leak through walls.
    fn build_synapses(&mut self, grid: &Grid) {
        let lateral = [(-GAMMA).exp(), (-2.0 * GAMMA).exp()];
        let w = grid.width();
        self.synapse_start.clear();
        self.synapses.clear();
        for cell in 0..grid.n_cells() as u32 {
            self.synapse_start.push(self.synapses.len() as u32);
            let (r, c) = grid.position(cell);
            for dr in -1i32..=1 {
                for dc in -1i32..=1 {
                    if (dr, dc) == (0, 0) {
                        continue;
                    }
                    let Some((nr, nc)) = grid.neighbour(r, c, dr, dc) else { continue };
                    if grid.corner_clear(r, c, dr, dc) {
                        self.synapses
                            .push(((nr * w + nc) as u32, lateral[(dr.abs() + dc.abs() - 1) as usize]));
                    }
                }
            }
        }
        self.synapse_start.push(self.synapses.len() as u32);
    }

    /// First move of a shortest path from `start` to the most active reachable
    /// unreserved cell (nearest among equals).
    fn head_for_activity(&mut self, env: &Env, start: u32) -> Action {
        let mut paths = std::mem::take(&mut self.paths);
        let (mut best, mut best_cell) = (f64::NEG_INFINITY, start);
        let grid = env.world().grid();
        paths.run_moves(grid, &[start], |cell, d| {
            let c = cell as usize;
            if d > 0 && self.activity[c] > best && self.reserved[c] == 0 {
                (best, best_cell) = (self.activity[c], cell);
            }
            false
        });
        let best_move = paths.first_move(grid, start, best_cell);
        self.paths = paths;
        best_move
    }

    /// Whether a never-seen free cell is in view from `cell`.
    fn sees_never_seen(&self, env: &Env, cell: u32) -> bool {
        env.world().footprint_indices(cell).iter().any(|&i| self.cell_value[i as usize] >= 1.0)
    }

    /// First move of a shortest path from `start` to the nearest cell from
    /// which a never-seen cell is in view.
    ///
    /// When the team is pressed for time (`claim`), the never-seen cells in
    /// view of the chosen target are claimed for the step, so a teammate
    /// escaping after this agent heads for other unseen cells rather than
    /// the same ones (a shared target only when every one is claimed).
    fn head_for_first_look(&mut self, env: &Env, start: u32, claim: bool) -> Action {
        let mut paths = std::mem::take(&mut self.paths);
        let grid = env.world().grid();
        let footprint = |cell: u32| env.world().footprint_indices(cell);
        let unclaimed = |cell: u32| {
            footprint(cell)
                .iter()
                .any(|&i| self.cell_value[i as usize] >= 1.0 && !self.first_look_claimed[i as usize])
        };
        let found = if claim { paths.nearest(grid, start, unclaimed) } else { None }
            .or_else(|| paths.nearest(grid, start, |cell| self.sees_never_seen(env, cell)));
        self.paths = paths;
        let Some((target, first)) = found else { return Action::Stay };
        if claim {
            for &i in footprint(target) {
                if self.cell_value[i as usize] >= 1.0 {
                    self.first_look_claimed[i as usize] = true;
                }
            }
        }
        first
    }
}

/// The angle between two moves, in [0, π].
fn turn_angle(from: Action, to: Action) -> f64 {
    let angle = |a: Action| {
        let (dr, dc) = a.delta();
        f64::from(-dr).atan2(f64::from(dc))
    };
    let d = (angle(from) - angle(to)).abs();
    if d > std::f64::consts::PI { 2.0 * std::f64::consts::PI - d } else { d }
}

impl Policy for GbnnPolicy {
    fn name(&self) -> &'static str {
        "gbnn"
    }

    fn reset(&mut self, env: &Env, seed: u64) {
        self.rng = stream_rng(seed, Stream::Exploration);
        let grid = env.world().grid();
        let n = grid.n_cells();
        self.shape = (grid.height(), grid.width());
        self.activity = vec![0.0; n];
        self.next = vec![0.0; n];
        self.headings = vec![None; env.n_agents()];
        self.since_first_look = vec![0; env.n_agents()];
        self.build_synapses(env.world().grid());
        self.reserved = vec![0; n];
    }

    fn act(&mut self, env: &Env, actions: &mut [Action]) -> Result<(), PolicyError> {
        check_slots(env, actions)?;
        let n_cells = env.world().grid().n_cells();
        if self.activity.len() != n_cells || self.headings.len() != env.n_agents() {
            self.reset(env, 0);
        }
        self.update_activity(env);
        self.first_look_claimed.clear();
        self.first_look_claimed.resize(self.cell_value.len(), false);
        let pressed = pressed_for_time(env);
        let stuck = if pressed { PRESSED_STUCK_STEPS } else { STUCK_STEPS };
        let grid = env.world().grid();
        self.reserved.fill(0);
        for &cell in env.agent_cells() {
            self.reserved[cell as usize] = 1;
        }
        for (agent_idx, action) in actions.iter_mut().enumerate() {
            let cell = env.agent_cells()[agent_idx];
            self.reserved[cell as usize] = 0;
            let (row, col) = grid.position(cell);
            // Only positive activity draws an agent: its fallback scores 0.
            let mut pick = TieBreak::new(Action::Stay, 0.0, 1e-12);
            for candidate in grid.available(row, col).iter().filter(|a| *a != Action::Stay) {
                let Some(target) = grid.apply(cell, candidate) else { continue };
                if self.reserved[target as usize] != 0 {
                    continue;
                }
                let straight = match self.headings[agent_idx] {
                    Some(heading) => 1.0 - TURN_COST * turn_angle(heading, candidate) / std::f64::consts::PI,
                    None => 1.0,
                };
                let score = self.activity[target as usize] * straight;
                if score > 0.0 {
                    pick.offer(candidate, score, &mut self.rng);
                }
            }
            let mut best = pick.best();
            if pick.score() <= 0.0 {
                best = self.head_for_activity(env, cell);
            }
            let unseen_left = env.info().n_covered() < env.info().n_free();
            if unseen_left && self.since_first_look[agent_idx] >= stuck {
                best = self.head_for_first_look(env, cell, pressed);
            }
            let target = grid.apply(cell, best).unwrap_or(cell);
            self.since_first_look[agent_idx] =
                if self.sees_never_seen(env, target) { 0 } else { self.since_first_look[agent_idx] + 1 };
            self.reserved[target as usize] = 1;
            if best != Action::Stay {
                self.headings[agent_idx] = Some(best);
            }
            *action = best;
        }
        Ok(())
    }
}
