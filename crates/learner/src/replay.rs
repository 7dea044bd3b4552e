//! A preallocated replay buffer of whole episodes.
//!
//! Every episode of the environment batch has the same horizon T, so the
//! buffer is a ring of episode slots, each holding the T + 1 observations,
//! states and action masks of one episode and its T actions and team
//! rewards. A transition (slot, t) reads its next observation at t + 1, so
//! nothing is stored twice.
//!
//! Observations and states are stored as f16 (every entry lies in [−1, 1]
//! and is a multiple of at least 1/T or 1/H, well within f16's 11 bits),
//! actions and availability as u8. Bytes per transition, with N agents,
//! observations of L floats and states of S:
//!
//! 2·N·L + 2·S + 9·N (masks) + N (actions) + 4 (reward)
//!
//! (plus one extra observation, state and mask per episode): 4,916 bytes
//! for 6 agents on map2 (L = 369, S = 212).
//!
//! Sampling is uniform over the stored transitions (the paper's recipe), or
//! proportional to priorities (Schaul et al., "Prioritized Experience
//! Replay", 2016) in a buffer built by [`ReplayBuffer::prioritised`]: a
//! transition is drawn with probability pᵢ^α / Σ p^α, where pᵢ is its last
//! absolute TD error (new transitions enter at the largest priority seen),
//! and the sample carries the importance weights (N·P(i))^−β / maxⱼ of the
//! batch that undo the bias. The priorities live in a sum tree of f64,
//! 16 bytes per transition of capacity, rounded up to a power of two.

use std::io::{Read, Write};

use env_grid::N_ACTIONS;
use fast_kernels::{advise_huge_pages, widen_f16};
use half::f16;
use half::slice::HalfFloatSliceExt;
use rand::Rng;

use crate::LearnerError;

/// The shapes a buffer is built for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ReplayShape {
    /// Agents of the team.
    pub n_agents: usize,
    /// Length of one agent's observation.
    pub obs_len: usize,
    /// Length of the global state.
    pub state_len: usize,
    /// The episode length T.
    pub horizon: usize,
    /// Rewards stored per transition: 1 (the team's) or `n_agents` (each
    /// agent's own, for IQL with `train.agent_rewards`).
    pub reward_width: usize,
}

impl ReplayShape {
    /// Bytes stored per transition (see the module docs).
    pub fn bytes_per_transition(&self) -> usize {
        2 * self.n_agents * self.obs_len
            + 2 * self.state_len
            + (N_ACTIONS + 1) * self.n_agents
            + 4 * self.reward_width
    }
}

/// A sampled batch, flat and ready to become tensors.
#[derive(Debug, Clone, Default)]
pub struct Sample {
    /// `batch × n_agents × obs_len`.
    pub obs: Vec<f32>,
    /// The observations after the step, like `obs`.
    pub next_obs: Vec<f32>,
    /// `batch × state_len`.
    pub state: Vec<f32>,
    /// The state after the step, like `state`.
    pub next_state: Vec<f32>,
    /// `batch × n_agents`.
    pub actions: Vec<u32>,
    /// `batch × n_agents × 9`, 1 where the action is available after the step.
    pub next_avail: Vec<u8>,
    /// `batch × reward_width` returns: the team reward (or each agent's),
    /// or with n-step returns Σₖ γᵏ·r_{t+k} over the m ≤ n steps the sample spans.
    pub rewards: Vec<f32>,
    /// `batch` discounts of the bootstrap: γᵐ, m the steps the sample spans
    /// (γ with 1-step returns).
    pub discounts: Vec<f32>,
    /// `batch` importance weights of a prioritised draw (at most 1); empty
    /// for a uniform one, whose transitions all weigh 1.
    pub weights: Vec<f32>,
    /// Where each drawn transition is stored, for
    /// [`ReplayBuffer::update_priorities`] (filled by prioritised draws only).
    pub indices: Vec<u32>,
    /// Each drawn transition's stored step and its bootstrap's, for the
    /// gather of the observations and states after the draws.
    steps: Vec<(usize, usize)>,
}

/// How a sample's return is formed: `n_step` rewards discounted by `gamma`,
/// then the bootstrap from the observation n steps on (fewer where the
/// episode's stored steps end first).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Returns {
    /// Steps per return (1: one-step TD).
    pub n_step: usize,
    /// The discount γ.
    pub gamma: f64,
}

impl Returns {
    /// One-step returns with discount `gamma`.
    pub fn one_step(gamma: f64) -> Returns {
        Returns { n_step: 1, gamma }
    }
}

#[derive(Debug, Clone)]
/// Whole episodes of transitions, preallocated, observations and states stored as f16, sampled uniformly.
pub struct ReplayBuffer {
    shape: ReplayShape,
    n_slots: usize,
    obs: Vec<f16>,
    state: Vec<f16>,
    avail: Vec<u8>,
    actions: Vec<u8>,
    rewards: Vec<f32>,
    /// Transitions written into each slot.
    lens: Vec<u32>,
    /// Slots ever used (a prefix of the ring).
    used_slots: usize,
    next_slot: usize,
    /// The sum tree of a prioritised buffer.
    priorities: Option<Priorities>,
}

const MAGIC: &[u8; 8] = b"MVPMRPL1";
/// Tags the priorities a prioritised buffer writes after the transitions.
const PRIORITY_MAGIC: &[u8; 8] = b"MVPMPRI1";

/// The priorities of a prioritised buffer: a binary sum tree whose leaves,
/// one per transition (slot · horizon + t), hold pᵢ^α, 0 where nothing is
/// stored, so a draw never lands on an empty place.
#[derive(Debug, Clone)]
struct Priorities {
    alpha: f64,
    /// Leaves: a power of two at least the transitions the ring holds.
    n_leaves: usize,
    /// `2 · n_leaves` nodes; node k's children are 2k and 2k + 1, the root is 1.
    tree: Vec<f64>,
    /// The largest priority (before α) any transition was given, which new
    /// transitions enter at so each is replayed at least once soon.
    max_priority: f64,
}

impl Priorities {
    /// Added to every |TD error| so no stored transition becomes undrawable.
    const FLOOR: f64 = 1e-6;

    /// Leaves for `transitions`: the next power of two.
    fn leaves_for(transitions: usize) -> usize {
        transitions.max(1).next_power_of_two()
    }

    fn new(alpha: f64, transitions: usize) -> Priorities {
        let n_leaves = Self::leaves_for(transitions);
        Priorities { alpha, n_leaves, tree: vec![0.0; 2 * n_leaves], max_priority: 1.0 }
    }

    fn bytes_for(transitions: usize) -> u128 {
        2 * Self::leaves_for(transitions) as u128 * 8
    }

    fn total(&self) -> f64 {
        self.tree[1]
    }

    fn leaf(&self, index: usize) -> f64 {
        self.tree[self.n_leaves + index]
    }

    /// Sets leaf `index` to `value` (already raised to α) and its ancestors
    /// to the sums of their children, recomputed rather than adjusted so no
    /// rounding drift builds up over millions of updates.
    fn set(&mut self, index: usize, value: f64) {
        let mut node = self.n_leaves + index;
        self.tree[node] = value;
        while node > 1 {
            node /= 2;
            self.tree[node] = self.tree[2 * node] + self.tree[2 * node + 1];
        }
    }

    /// Gives leaf `index` the priority of a TD error of `td_abs`.
    fn set_td_error(&mut self, index: usize, td_abs: f64) {
        let priority = td_abs + Self::FLOOR;
        self.max_priority = self.max_priority.max(priority);
        self.set(index, priority.powf(self.alpha));
    }

    /// The leaf where the running sum of leaves passes `mass` (in
    /// [0, total)): a child holding nothing is never entered, so rounding at
    /// a boundary cannot pick an empty place.
    fn find(&self, mut mass: f64) -> usize {
        let mut node = 1;
        while node < self.n_leaves {
            let (left, right) = (self.tree[2 * node], self.tree[2 * node + 1]);
            if (mass < left || right <= 0.0) && left > 0.0 {
                node *= 2;
            } else {
                mass -= left;
                node = 2 * node + 1;
            }
        }
        node - self.n_leaves
    }
}

impl ReplayBuffer {
    /// Room for `capacity` transitions, rounded up to whole episodes and to at
    /// least `min_slots` episodes (the environment batch writes that many at once).
    pub fn new(shape: ReplayShape, capacity: usize, min_slots: usize) -> ReplayBuffer {
        let n_slots = Self::slots_for(capacity, shape.horizon, min_slots);
        let steps = shape.horizon + 1;
        let obs = vec![f16::ZERO; n_slots * steps * shape.n_agents * shape.obs_len];
        let state = vec![f16::ZERO; n_slots * steps * shape.state_len];
        // A sample reads these a few KiB at a time at random places.
        advise_huge_pages(&obs);
        advise_huge_pages(&state);
        ReplayBuffer {
            shape,
            n_slots,
            obs,
            state,
            avail: vec![0; n_slots * steps * shape.n_agents * N_ACTIONS],
            actions: vec![0; n_slots * shape.horizon * shape.n_agents],
            rewards: vec![0.0; n_slots * shape.horizon * shape.reward_width],
            lens: vec![0; n_slots],
            used_slots: 0,
            next_slot: 0,
            priorities: None,
        }
    }

    /// Like [`new`](Self::new), drawing transitions in proportion to their
    /// priorities raised to `alpha` (see the module docs); `alpha` 0 draws
    /// uniformly through the tree.
    pub fn prioritised(shape: ReplayShape, capacity: usize, min_slots: usize, alpha: f64) -> ReplayBuffer {
        let mut buffer = ReplayBuffer::new(shape, capacity, min_slots);
        buffer.priorities = Some(Priorities::new(alpha, buffer.n_slots * shape.horizon));
        buffer
    }

    /// Whether draws follow priorities.
    pub fn is_prioritised(&self) -> bool {
        self.priorities.is_some()
    }

    fn slots_for(capacity: usize, horizon: usize, min_slots: usize) -> usize {
        capacity.div_ceil(horizon.max(1)).max(min_slots).max(1)
    }

    /// The transitions a buffer built with these arguments holds (capacity
    /// rounded up to whole episodes), without building it.
    pub fn capacity_for(capacity: usize, horizon: usize, min_slots: usize) -> usize {
        Self::slots_for(capacity, horizon, min_slots).saturating_mul(horizon)
    }

    /// Bytes a buffer built with these arguments allocates, without
    /// building it (`prioritised`: with its sum tree).
    pub fn bytes_for(shape: ReplayShape, capacity: usize, min_slots: usize, prioritised: bool) -> u128 {
        let slots = Self::slots_for(capacity, shape.horizon, min_slots);
        let steps = shape.horizon as u128 + 1;
        let per_step = 2 * (shape.n_agents * shape.obs_len + shape.state_len) as u128
            + (shape.n_agents * N_ACTIONS) as u128;
        let per_transition = shape.n_agents as u128 + 4 * shape.reward_width as u128;
        let tree = if prioritised { Priorities::bytes_for(slots.saturating_mul(shape.horizon)) } else { 0 };
        slots as u128 * (steps * per_step + shape.horizon as u128 * per_transition + 4) + tree
    }

    /// The shape of its transitions.
    pub fn shape(&self) -> ReplayShape {
        self.shape
    }

    /// Episode slots it holds.
    pub fn n_slots(&self) -> usize {
        self.n_slots
    }

    /// Transitions stored.
    pub fn len(&self) -> usize {
        self.lens.iter().map(|&l| l as usize).sum()
    }

    /// Whether no transition was written yet.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Bytes of the preallocated storage.
    pub fn heap_bytes(&self) -> usize {
        self.obs.len() * 2
            + self.state.len() * 2
            + self.avail.len()
            + self.actions.len()
            + self.rewards.len() * 4
            + self.priorities.as_ref().map_or(0, |p| p.tree.len() * 8)
    }

    /// Claims the next slot of the ring for a new episode, overwriting the oldest.
    pub fn begin_episode(&mut self) -> usize {
        let slot = self.next_slot;
        self.next_slot = (self.next_slot + 1) % self.n_slots;
        self.used_slots = self.used_slots.max(slot + 1);
        if let Some(priorities) = &mut self.priorities {
            // The overwritten episode's transitions can no longer be drawn.
            for t in 0..self.lens[slot] as usize {
                priorities.set(slot * self.shape.horizon + t, 0.0);
            }
        }
        self.lens[slot] = 0;
        slot
    }

    /// Writes the observations, state and masks at step `t` of `slot`
    /// (t = 0 after reset).
    pub fn write_step_inputs(&mut self, slot: usize, t: usize, obs: &[f32], state: &[f32], avail: &[u8]) {
        let s = self.shape;
        let at = slot * (s.horizon + 1) + t;
        let obs_len = s.n_agents * s.obs_len;
        self.obs[at * obs_len..(at + 1) * obs_len].convert_from_f32_slice(obs);
        self.state[at * s.state_len..(at + 1) * s.state_len].convert_from_f32_slice(state);
        self.avail[at * s.n_agents * N_ACTIONS..(at + 1) * s.n_agents * N_ACTIONS].copy_from_slice(avail);
    }

    /// Records the transition from step `t` of `slot`: its actions and
    /// rewards (`reward_width` of them); the inputs at `t + 1` follow with
    /// [`write_step_inputs`](Self::write_step_inputs).
    pub fn write_transition(&mut self, slot: usize, t: usize, actions: &[u8], rewards: &[f32]) {
        let s = self.shape;
        let at = slot * s.horizon + t;
        self.actions[at * s.n_agents..(at + 1) * s.n_agents].copy_from_slice(actions);
        self.rewards[at * s.reward_width..(at + 1) * s.reward_width].copy_from_slice(rewards);
        self.lens[slot] = self.lens[slot].max(t as u32 + 1);
        if let Some(priorities) = &mut self.priorities {
            let value = priorities.max_priority.powf(priorities.alpha);
            priorities.set(at, value);
        }
    }

    /// Gives the transitions of the last prioritised draw (`sample.indices`)
    /// the priorities of their new absolute TD errors `td_abs` (one per
    /// transition). Nothing happens for a uniform buffer.
    pub fn update_priorities(&mut self, indices: &[u32], td_abs: &[f32]) {
        let Some(priorities) = &mut self.priorities else { return };
        for (&index, &td) in indices.iter().zip(td_abs) {
            // Only stored transitions carry a priority.
            if priorities.leaf(index as usize) > 0.0 {
                priorities.set_td_error(index as usize, f64::from(td));
            }
        }
    }

    /// `batch` transitions drawn (with replacement) into `out`, uniformly or,
    /// in a prioritised buffer, by priority with importance weights of
    /// exponent `importance_beta` (ignored by a uniform buffer); returns as
    /// `returns` says. The draws do not depend on `returns`: the same
    /// generator picks the same transitions for every n.
    pub fn sample(
        &self,
        batch: usize,
        returns: Returns,
        importance_beta: f64,
        rng: &mut impl Rng,
        out: &mut Sample,
    ) {
        let s = self.shape;
        let obs_len = s.n_agents * s.obs_len;
        let avail_len = s.n_agents * N_ACTIONS;
        out.obs.resize(batch * obs_len, 0.0);
        out.next_obs.resize(batch * obs_len, 0.0);
        out.state.resize(batch * s.state_len, 0.0);
        out.next_state.resize(batch * s.state_len, 0.0);
        out.actions.resize(batch * s.n_agents, 0);
        out.next_avail.resize(batch * avail_len, 0);
        let width = s.reward_width;
        out.rewards.resize(batch * width, 0.0);
        out.discounts.resize(batch, returns.gamma as f32);
        out.weights.clear();
        out.indices.clear();
        if self.is_empty() {
            return;
        }
        let stored = self.len() as f64;
        out.steps.clear();
        for b in 0..batch {
            let (slot, t) = match &self.priorities {
                None => loop {
                    // Slots are equally long once full; rejecting steps a slot
                    // has not reached yet keeps the draw uniform over transitions.
                    let slot = rng.random_range(0..self.used_slots);
                    let t = rng.random_range(0..s.horizon);
                    if t < self.lens[slot] as usize {
                        break (slot, t);
                    }
                },
                Some(priorities) => {
                    // Stratified: one draw from each of `batch` equal shares of
                    // the total priority, as Schaul et al. do.
                    let total = priorities.total();
                    let mass = (b as f64 + rng.random::<f64>()) * total / batch as f64;
                    let index = priorities.find(mass.min(total));
                    let probability = priorities.leaf(index) / total;
                    out.weights.push((stored * probability).powf(-importance_beta) as f32);
                    out.indices.push(index as u32);
                    (index / s.horizon, index % s.horizon)
                }
            };
            // The bootstrap lies m steps on: n, or fewer where the slot's
            // stored steps end (the episode's end, or the step being played).
            let m = returns.n_step.max(1).min(self.lens[slot] as usize - t);
            let at = slot * (s.horizon + 1) + t;
            let next = at + m;
            out.steps.push((at, next));
            out.next_avail[b * avail_len..(b + 1) * avail_len]
                .copy_from_slice(&self.avail[next * avail_len..(next + 1) * avail_len]);
            let step = slot * s.horizon + t;
            for (dst, &a) in out.actions[b * s.n_agents..(b + 1) * s.n_agents]
                .iter_mut()
                .zip(&self.actions[step * s.n_agents..(step + 1) * s.n_agents])
            {
                *dst = u32::from(a);
            }
            let rewards = &mut out.rewards[b * width..(b + 1) * width];
            if m == 1 {
                // The one-step sample keeps the stored reward's bits.
                rewards.copy_from_slice(&self.rewards[step * width..(step + 1) * width]);
                out.discounts[b] = returns.gamma as f32;
            } else {
                // γᵐ, as each column's sum leaves its running discount.
                let mut bootstrap = 1f64;
                for (column, total_out) in rewards.iter_mut().enumerate() {
                    let (mut total, mut discount) = (0f64, 1f64);
                    for k in step..step + m {
                        total += discount * f64::from(self.rewards[k * width + column]);
                        discount *= returns.gamma;
                    }
                    *total_out = total as f32;
                    bootstrap = discount;
                }
                out.discounts[b] = bootstrap as f32;
            }
        }
        self.gather(out);
        // Weights relative to the batch's largest, so they only ever shrink a step.
        let largest = out.weights.iter().copied().fold(0f32, f32::max);
        if largest > 0.0 {
            for w in &mut out.weights {
                *w /= largest;
            }
        }
    }

    /// The drawn transitions' observations and states (the bulk of a
    /// sample: f16 widened to f32 by `fast_kernels`, 16 values an
    /// instruction on AVX-512), transitions split over two threads where
    /// there are two; each value is converted alone and exactly, so neither
    /// the split nor the path changes a bit.
    fn gather(&self, out: &mut Sample) {
        let s = self.shape;
        let obs_len = s.n_agents * s.obs_len;
        let Sample { obs, next_obs, state, next_state, steps, .. } = out;
        let part = |steps: &[(usize, usize)],
                    obs: &mut [f32],
                    next_obs: &mut [f32],
                    state: &mut [f32],
                    next_state: &mut [f32]| {
            let (stored_obs, stored_state) = (self.obs.reinterpret_cast(), self.state.reinterpret_cast());
            let sl = s.state_len;
            for (b, &(at, next)) in steps.iter().enumerate() {
                widen_f16(&stored_obs[at * obs_len..][..obs_len], &mut obs[b * obs_len..][..obs_len]);
                widen_f16(&stored_obs[next * obs_len..][..obs_len], &mut next_obs[b * obs_len..][..obs_len]);
                widen_f16(&stored_state[at * sl..][..sl], &mut state[b * sl..][..sl]);
                widen_f16(&stored_state[next * sl..][..sl], &mut next_state[b * sl..][..sl]);
            }
        };
        let batch = steps.len();
        // About 20 µs of widening per thread before a split pays.
        let values = batch * 2 * (obs_len + s.state_len);
        if rayon::current_num_threads() < 2 || batch < 2 || values < 1 << 17 {
            return part(steps, obs, next_obs, state, next_state);
        }
        let half = batch / 2;
        let (o0, o1) = obs.split_at_mut(half * obs_len);
        let (n0, n1) = next_obs.split_at_mut(half * obs_len);
        let (s0, s1) = state.split_at_mut(half * s.state_len);
        let (t0, t1) = next_state.split_at_mut(half * s.state_len);
        let (lo, hi) = steps.split_at(half);
        rayon::join(|| part(lo, o0, n0, s0, t0), || part(hi, o1, n1, s1, t1));
    }

    /// Writes the used part of the buffer (for a checkpoint).
    pub fn write_to(&self, w: &mut impl Write) -> Result<(), LearnerError> {
        let s = self.shape;
        w.write_all(MAGIC)?;
        for v in
            [s.n_agents, s.obs_len, s.state_len, s.horizon, self.n_slots, self.used_slots, self.next_slot]
        {
            w.write_all(&(v as u64).to_le_bytes())?;
        }
        let used = self.used_slots;
        let steps = s.horizon + 1;
        let obs_end = used * steps * s.n_agents * s.obs_len;
        let mut bytes = Vec::with_capacity(obs_end * 2);
        for x in &self.obs[..obs_end] {
            bytes.extend_from_slice(&x.to_bits().to_le_bytes());
        }
        for x in &self.state[..used * steps * s.state_len] {
            bytes.extend_from_slice(&x.to_bits().to_le_bytes());
        }
        w.write_all(&bytes)?;
        w.write_all(&self.avail[..used * steps * s.n_agents * N_ACTIONS])?;
        w.write_all(&self.actions[..used * s.horizon * s.n_agents])?;
        let mut rewards = Vec::with_capacity(used * s.horizon * s.reward_width * 4);
        for r in &self.rewards[..used * s.horizon * s.reward_width] {
            rewards.extend_from_slice(&r.to_le_bytes());
        }
        w.write_all(&rewards)?;
        for l in &self.lens {
            w.write_all(&l.to_le_bytes())?;
        }
        if let Some(priorities) = &self.priorities {
            // The leaves of the used slots; the sums are rebuilt on reading.
            w.write_all(PRIORITY_MAGIC)?;
            w.write_all(&priorities.max_priority.to_le_bytes())?;
            let mut bytes = Vec::with_capacity(used * s.horizon * 8);
            for index in 0..used * s.horizon {
                bytes.extend_from_slice(&priorities.leaf(index).to_le_bytes());
            }
            w.write_all(&bytes)?;
        }
        Ok(())
    }

    /// Reads what [`write_to`](Self::write_to) wrote into a buffer of the
    /// same shape, and nothing after it.
    pub fn read_from(&mut self, r: &mut impl Read) -> Result<(), LearnerError> {
        self.read_part(r)?;
        expect_end(r)
    }

    /// Reads one buffer of what [`write_to`](Self::write_to) wrote; more
    /// (the next team size's share) may follow.
    pub(crate) fn read_part(&mut self, r: &mut impl Read) -> Result<(), LearnerError> {
        let bad = |what: String| LearnerError::Checkpoint(format!("replay buffer: {what}"));
        let mut magic = [0u8; 8];
        r.read_exact(&mut magic)?;
        if &magic != MAGIC {
            return Err(bad("not a replay buffer file".into()));
        }
        let mut header = [0usize; 7];
        for h in &mut header {
            let mut b = [0u8; 8];
            r.read_exact(&mut b)?;
            *h = u64::from_le_bytes(b) as usize;
        }
        let s = self.shape;
        let expected = [s.n_agents, s.obs_len, s.state_len, s.horizon, self.n_slots];
        if header[..5] != expected {
            return Err(bad(format!("shape {:?} does not match this run's {:?}", &header[..5], expected)));
        }
        let (used, next) = (header[5], header[6]);
        if used > self.n_slots || next >= self.n_slots {
            return Err(bad("slot counters out of range".into()));
        }
        let steps = s.horizon + 1;
        let read_f16 = |r: &mut dyn Read, dst: &mut [f16]| -> Result<(), LearnerError> {
            let mut bytes = vec![0u8; dst.len() * 2];
            r.read_exact(&mut bytes)?;
            for (x, b) in dst.iter_mut().zip(bytes.chunks_exact(2)) {
                *x = f16::from_bits(u16::from_le_bytes([b[0], b[1]]));
            }
            Ok(())
        };
        read_f16(r, &mut self.obs[..used * steps * s.n_agents * s.obs_len])?;
        read_f16(r, &mut self.state[..used * steps * s.state_len])?;
        r.read_exact(&mut self.avail[..used * steps * s.n_agents * N_ACTIONS])?;
        r.read_exact(&mut self.actions[..used * s.horizon * s.n_agents])?;
        let mut bytes = vec![0u8; used * s.horizon * s.reward_width * 4];
        r.read_exact(&mut bytes)?;
        for (x, b) in self.rewards.iter_mut().zip(bytes.chunks_exact(4)) {
            *x = f32::from_le_bytes([b[0], b[1], b[2], b[3]]);
        }
        for l in &mut self.lens {
            let mut b = [0u8; 4];
            r.read_exact(&mut b)?;
            *l = u32::from_le_bytes(b);
        }
        // Bounds, so a damaged file cannot make sampling panic or loop.
        if let Some(slot) = self.lens.iter().position(|&l| l as usize > s.horizon) {
            return Err(bad(format!("slot {slot} holds {} steps, more than the horizon", self.lens[slot])));
        }
        if self.lens[used..].iter().any(|&l| l != 0) {
            return Err(bad("a slot past the used ones holds transitions".into()));
        }
        if used < self.n_slots && next != used % self.n_slots {
            return Err(bad(format!("next slot {next} does not follow the {used} used ones")));
        }
        if let Some(&a) =
            self.actions[..used * s.horizon * s.n_agents].iter().find(|&&a| a as usize >= N_ACTIONS)
        {
            return Err(bad(format!("action {a} is not one of the {N_ACTIONS}")));
        }
        if let Some(priorities) = &mut self.priorities {
            let mut magic = [0u8; 8];
            r.read_exact(&mut magic)
                .map_err(|_| bad("this run draws by priority but the buffer holds no priorities".into()))?;
            if &magic != PRIORITY_MAGIC {
                return Err(bad("the priorities are not tagged as priorities".into()));
            }
            let mut b = [0u8; 8];
            r.read_exact(&mut b)?;
            let max_priority = f64::from_le_bytes(b);
            if !(max_priority.is_finite() && max_priority > 0.0) {
                return Err(bad(format!("largest priority {max_priority} is not positive")));
            }
            let mut bytes = vec![0u8; used * s.horizon * 8];
            r.read_exact(&mut bytes)?;
            let mut fresh = Priorities::new(priorities.alpha, priorities.n_leaves);
            fresh.max_priority = max_priority;
            for (index, b) in bytes.chunks_exact(8).enumerate() {
                let value = f64::from_le_bytes(b.try_into().expect("8 bytes"));
                // Stored transitions need a positive priority, empty places 0.
                let stored = index % s.horizon < self.lens[index / s.horizon] as usize;
                if !value.is_finite() || value < 0.0 || stored != (value > 0.0) {
                    return Err(bad(format!("priority {value} of transition {index} is out of place")));
                }
                fresh.tree[fresh.n_leaves + index] = value;
            }
            for node in (1..fresh.n_leaves).rev() {
                fresh.tree[node] = fresh.tree[2 * node] + fresh.tree[2 * node + 1];
            }
            *priorities = fresh;
        }
        self.used_slots = used;
        self.next_slot = next;
        Ok(())
    }
}

/// Refuses bytes after the last buffer of a replay file.
pub(crate) fn expect_end(r: &mut impl Read) -> Result<(), LearnerError> {
    let mut rest = [0u8; 1];
    if r.read(&mut rest)? != 0 {
        return Err(LearnerError::Checkpoint("replay buffer: trailing bytes after the buffer".into()));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    fn shape() -> ReplayShape {
        ReplayShape { n_agents: 2, obs_len: 3, state_len: 2, horizon: 4, reward_width: 1 }
    }

    fn filled() -> ReplayBuffer {
        fill(ReplayBuffer::new(shape(), 8, 1))
    }

    /// Three episodes into `buffer`'s two slots (the third overwrites the first).
    fn fill(mut buffer: ReplayBuffer) -> ReplayBuffer {
        let s = shape();
        for episode in 0..3 {
            let slot = buffer.begin_episode();
            for t in 0..=s.horizon {
                let v = (episode * 10 + t) as f32 / 64.0;
                let obs = vec![v; s.n_agents * s.obs_len];
                let mut avail = vec![0u8; s.n_agents * N_ACTIONS];
                avail[t % N_ACTIONS] = 1;
                buffer.write_step_inputs(slot, t, &obs, &[v, -v], &avail);
                if t < s.horizon {
                    buffer.write_transition(slot, t, &[t as u8, 8 - t as u8], &[v]);
                }
            }
        }
        buffer
    }

    #[test]
    fn ring_keeps_the_newest_episodes() {
        let buffer = filled();
        assert_eq!(buffer.n_slots(), 2);
        assert_eq!(buffer.len(), 8);
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(0);
        let mut sample = Sample::default();
        buffer.sample(64, Returns::one_step(0.99), 1.0, &mut rng, &mut sample);
        for b in 0..64 {
            // Episode 0 was overwritten by episode 2.
            let v = sample.rewards[b];
            let episode = (v * 64.0).round() as usize / 10;
            assert!(episode == 1 || episode == 2, "reward {v}");
            let t = (v * 64.0).round() as usize % 10;
            assert_eq!(sample.obs[b * 6], v);
            assert_eq!(sample.next_obs[b * 6], v + 1.0 / 64.0);
            assert_eq!(sample.state[b * 2 + 1], -v);
            assert_eq!(sample.actions[b * 2..b * 2 + 2], [t as u32, 8 - t as u32]);
            assert_eq!(sample.next_avail[b * 18 + (t + 1) % N_ACTIONS], 1);
        }
    }

    #[test]
    fn n_step_samples_sum_discounted_rewards_up_to_the_stored_steps() {
        let buffer = filled();
        let (mut one, mut three) = (Sample::default(), Sample::default());
        let returns = Returns { n_step: 3, gamma: 0.5 };
        buffer.sample(
            64,
            Returns::one_step(0.5),
            1.0,
            &mut rand_chacha::ChaCha8Rng::seed_from_u64(9),
            &mut one,
        );
        buffer.sample(64, returns, 1.0, &mut rand_chacha::ChaCha8Rng::seed_from_u64(9), &mut three);
        // The same transitions are drawn whatever n is.
        assert_eq!((&one.obs, &one.actions), (&three.obs, &three.actions));
        let horizon = shape().horizon;
        let mut shortened = 0;
        for b in 0..64 {
            let v = one.rewards[b];
            let t = (v * 64.0).round() as usize % 10;
            let m = 3.min(horizon - t);
            shortened += usize::from(m < 3);
            let expected: f64 =
                (0..m).map(|k| 0.5f64.powi(k as i32) * (f64::from(v) + k as f64 / 64.0)).sum();
            assert_eq!(three.rewards[b], expected as f32, "t = {t}");
            assert_eq!(three.discounts[b], 0.5f32.powi(m as i32));
            assert_eq!(three.next_obs[b * 6], v + m as f32 / 64.0);
            assert_eq!(three.next_state[b * 2], v + m as f32 / 64.0);
            assert_eq!(three.next_avail[b * 18 + (t + m) % N_ACTIONS], 1);
            assert_eq!(one.discounts[b], 0.5);
        }
        assert!(shortened > 0, "some draws lie within n steps of the episode's end");
    }

    #[test]
    fn agents_own_rewards_are_stored_and_summed_column_by_column() {
        let s = ReplayShape { reward_width: 2, ..shape() };
        let mut buffer = ReplayBuffer::new(s, 8, 1);
        let slot = buffer.begin_episode();
        for t in 0..=s.horizon {
            buffer.write_step_inputs(slot, t, &[t as f32; 6], &[0.0, 0.0], &[1; 18]);
            if t < s.horizon {
                buffer.write_transition(slot, t, &[0, 1], &[t as f32, 10.0 * t as f32]);
            }
        }
        let mut sample = Sample::default();
        let returns = Returns { n_step: 2, gamma: 0.5 };
        buffer.sample(16, returns, 1.0, &mut rand_chacha::ChaCha8Rng::seed_from_u64(3), &mut sample);
        assert_eq!(sample.rewards.len(), 32);
        for b in 0..16 {
            let t = sample.obs[b * 6] as usize;
            let m = 2.min(s.horizon - t);
            let own =
                |scale: f32| (0..m).map(|k| 0.5f32.powi(k as i32) * scale * (t + k) as f32).sum::<f32>();
            assert_eq!(sample.rewards[b * 2..b * 2 + 2], [own(1.0), own(10.0)], "t = {t}");
        }
        let mut bytes = Vec::new();
        buffer.write_to(&mut bytes).unwrap();
        let mut restored = ReplayBuffer::new(s, 8, 1);
        restored.read_from(&mut bytes.as_slice()).unwrap();
        let mut again = Sample::default();
        restored.sample(16, returns, 1.0, &mut rand_chacha::ChaCha8Rng::seed_from_u64(3), &mut again);
        assert_eq!(again.rewards, sample.rewards);
    }

    #[test]
    fn write_then_read_round_trips() {
        let buffer = filled();
        let mut bytes = Vec::new();
        buffer.write_to(&mut bytes).unwrap();
        let mut restored = ReplayBuffer::new(shape(), 8, 1);
        restored.read_from(&mut bytes.as_slice()).unwrap();
        let (mut a, mut b) = (Sample::default(), Sample::default());
        buffer.sample(
            32,
            Returns::one_step(0.99),
            1.0,
            &mut rand_chacha::ChaCha8Rng::seed_from_u64(5),
            &mut a,
        );
        restored.sample(
            32,
            Returns::one_step(0.99),
            1.0,
            &mut rand_chacha::ChaCha8Rng::seed_from_u64(5),
            &mut b,
        );
        assert_eq!((a.obs, a.actions, a.rewards), (b.obs, b.actions, b.rewards));
        assert_eq!(restored.begin_episode(), buffer.clone().begin_episode());
        let mut wrong = ReplayBuffer::new(ReplayShape { obs_len: 4, ..shape() }, 8, 1);
        assert!(wrong.read_from(&mut bytes.as_slice()).is_err());
    }

    #[test]
    fn damaged_buffers_are_refused_not_sampled() {
        let buffer = filled();
        let mut bytes = Vec::new();
        buffer.write_to(&mut bytes).unwrap();
        let lens_at = bytes.len() - 4 * buffer.n_slots();
        let damage = |at: usize, value: u8| {
            let mut copy = bytes.clone();
            copy[at] = value;
            let mut restored = ReplayBuffer::new(shape(), 8, 1);
            restored.read_from(&mut copy.as_slice()).map(|()| restored)
        };
        // A slot longer than the horizon, an action out of range, a short or long file.
        assert!(damage(lens_at, 200).is_err());
        let actions_at = 8 + 7 * 8 + 2 * (2 * 5 * 6 + 2 * 5 * 2) + 2 * 5 * 18;
        assert!(damage(actions_at, 99).is_err());
        let mut restored = ReplayBuffer::new(shape(), 8, 1);
        assert!(restored.read_from(&mut &bytes[..bytes.len() - 1]).is_err());
        let mut longer = bytes.clone();
        longer.push(0);
        assert!(restored.read_from(&mut longer.as_slice()).is_err());
        // used_slots = 0 with transitions recorded: refused (sampling would panic).
        assert!(damage(8 + 5 * 8, 0).is_err());
    }

    /// `filled`'s episodes in a buffer drawing by priority^`alpha`.
    fn filled_prioritised(alpha: f64) -> ReplayBuffer {
        let mut bytes = Vec::new();
        filled().write_to(&mut bytes).unwrap();
        // A uniform buffer's file lacks the priorities a prioritised one needs.
        assert!(ReplayBuffer::prioritised(shape(), 8, 1, alpha).read_from(&mut bytes.as_slice()).is_err());
        fill(ReplayBuffer::prioritised(shape(), 8, 1, alpha))
    }

    #[test]
    fn prioritised_draws_follow_the_priorities_and_the_weights_undo_them() {
        let mut buffer = filled_prioritised(1.0);
        assert!(buffer.is_prioritised() && !filled().is_prioritised());
        // Transition i gets |TD error| i: index 0 almost never, index 7 seven times index 1.
        let all: Vec<u32> = (0..8).collect();
        buffer.update_priorities(&all, &all.iter().map(|&i| i as f32).collect::<Vec<_>>());
        let mut sample = Sample::default();
        let mut counts = [0usize; 8];
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(11);
        for _ in 0..200 {
            buffer.sample(64, Returns::one_step(0.9), 1.0, &mut rng, &mut sample);
            assert_eq!((sample.weights.len(), sample.indices.len()), (64, 64));
            for (b, &index) in sample.indices.iter().enumerate() {
                counts[index as usize] += 1;
                // The drawn transition is the one at `index` (episode 1 in slot 1, 2 in slot 0).
                let (slot, t) = (index as usize / 4, index as usize % 4);
                let episode = if slot == 0 { 2 } else { 1 };
                assert_eq!(sample.rewards[b], (episode * 10 + t) as f32 / 64.0);
            }
            // β = 1: weight × priority is the same for every draw of the batch,
            // and the batch's largest weight is 1.
            let products: Vec<f64> = sample
                .indices
                .iter()
                .zip(&sample.weights)
                .map(|(&i, &w)| f64::from(w) * (f64::from(i) + 1e-6))
                .collect();
            let first = products[0];
            assert!(products.iter().all(|p| (p - first).abs() <= 1e-5 * first), "{products:?}");
            assert_eq!(sample.weights.iter().copied().fold(0f32, f32::max), 1.0);
        }
        let total: f64 = (0..8).map(|i| i as f64 + 1e-6).sum();
        assert_eq!(counts[0], 0);
        for (i, &count) in counts.iter().enumerate().skip(1) {
            let expected = 200.0 * 64.0 * i as f64 / total;
            assert!(
                (count as f64 - expected).abs() < 0.1 * expected,
                "index {i}: {count} draws, {expected:.0} expected"
            );
        }
        // β = 0: no correction, every weight 1.
        buffer.sample(64, Returns::one_step(0.9), 0.0, &mut rng, &mut sample);
        assert!(sample.weights.iter().all(|&w| w == 1.0));
    }

    #[test]
    fn new_transitions_enter_at_the_largest_priority_and_overwritten_ones_leave() {
        let mut buffer = filled_prioritised(1.0);
        buffer.update_priorities(&[1, 2], &[5.0, 0.5]);
        // Slot 0 is claimed again: none of its transitions can be drawn until written.
        let slot = buffer.begin_episode();
        assert_eq!(slot, 1);
        let mut sample = Sample::default();
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(2);
        buffer.sample(256, Returns::one_step(0.9), 1.0, &mut rng, &mut sample);
        assert!(sample.indices.iter().all(|&i| i < 4), "drawn from the claimed slot");
        buffer.write_step_inputs(slot, 0, &[0.0; 6], &[0.0, 0.0], &[1; 18]);
        buffer.write_transition(slot, 0, &[0, 1], &[0.0]);
        buffer.write_step_inputs(slot, 1, &[0.0; 6], &[0.0, 0.0], &[1; 18]);
        // The new transition (index 4) weighs in at 5, as the largest priority seen does.
        let mut drawn = 0;
        for _ in 0..100 {
            buffer.sample(16, Returns::one_step(0.9), 1.0, &mut rng, &mut sample);
            drawn += sample.indices.iter().filter(|&&i| i == 4).count();
        }
        let expected = 1600.0 * 5.0 / (5.0 + 0.5 + 1.0 + 1.0 + 5.0);
        assert!((drawn as f64 - expected).abs() < 0.15 * expected, "{drawn} vs {expected}");
    }

    #[test]
    fn priorities_round_trip_and_damaged_ones_are_refused() {
        let mut buffer = filled_prioritised(0.6);
        buffer.update_priorities(&[0, 3, 5], &[2.0, 0.25, 9.0]);
        let mut bytes = Vec::new();
        buffer.write_to(&mut bytes).unwrap();
        let mut restored = ReplayBuffer::prioritised(shape(), 8, 1, 0.6);
        restored.read_from(&mut bytes.as_slice()).unwrap();
        let (mut a, mut b) = (Sample::default(), Sample::default());
        buffer.sample(
            32,
            Returns::one_step(0.9),
            0.5,
            &mut rand_chacha::ChaCha8Rng::seed_from_u64(5),
            &mut a,
        );
        restored.sample(
            32,
            Returns::one_step(0.9),
            0.5,
            &mut rand_chacha::ChaCha8Rng::seed_from_u64(5),
            &mut b,
        );
        assert_eq!((&a.indices, &a.weights, &a.obs), (&b.indices, &b.weights, &b.obs));
        // New transitions still enter at the largest priority, 9.
        buffer.update_priorities(&[5], &[1.0]);
        restored.update_priorities(&[5], &[1.0]);
        let (mut x, mut y) = (buffer.clone(), restored);
        for buffer in [&mut x, &mut y] {
            let slot = buffer.begin_episode();
            buffer.write_transition(slot, 0, &[0, 1], &[0.0]);
        }
        x.sample(32, Returns::one_step(0.9), 0.5, &mut rand_chacha::ChaCha8Rng::seed_from_u64(6), &mut a);
        y.sample(32, Returns::one_step(0.9), 0.5, &mut rand_chacha::ChaCha8Rng::seed_from_u64(6), &mut b);
        assert_eq!((&a.indices, &a.weights), (&b.indices, &b.weights));
        // A uniform buffer refuses them (trailing bytes); a negative or misplaced priority is refused.
        assert!(ReplayBuffer::new(shape(), 8, 1).read_from(&mut bytes.as_slice()).is_err());
        let leaves_at = bytes.len() - 8 * 8;
        for (index, value) in [(0, -1.0f64), (1, 0.0), (2, f64::NAN)] {
            let mut copy = bytes.clone();
            copy[leaves_at + 8 * index..leaves_at + 8 * index + 8].copy_from_slice(&value.to_le_bytes());
            let mut damaged = ReplayBuffer::prioritised(shape(), 8, 1, 0.6);
            assert!(damaged.read_from(&mut copy.as_slice()).is_err(), "priority {value} at {index}");
        }
        let mut short = ReplayBuffer::prioritised(shape(), 8, 1, 0.6);
        assert!(short.read_from(&mut &bytes[..bytes.len() - 1]).is_err());
    }

    #[test]
    fn documented_bytes_per_transition() {
        let s = ReplayShape { n_agents: 6, obs_len: 369, state_len: 212, horizon: 1000, reward_width: 1 };
        assert_eq!(s.bytes_per_transition(), 4916);
        assert_eq!(ReplayShape { reward_width: 6, ..s }.bytes_per_transition(), 4936);
    }
}
