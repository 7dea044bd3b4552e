//! One look of the team: the union of the footprints, the gains of its cells
//! and each observer's share, then λ, coverage, idleness and the running sums
//! brought up to date.

use super::{InfoMap, NEVER_GROWS, NO_SLOT, StepGain};
use crate::{Footprints, InfoError, RewardModel, SeenCell};

impl InfoMap {
    /// The initial look at t = 0 (SPEC §4 `reset`): λ → 0 and coverage marked
    /// under the footprints, no reward.
    pub fn observe_initial(&mut self, footprints: &Footprints) -> Result<StepGain, InfoError> {
        let mut discard = vec![0.0; footprints.n_agents()];
        self.check(footprints, &discard)?;
        let gain = self.observe(footprints, &crate::CoverageReward, &mut discard);
        Ok(StepGain { team_reward: 0.0, ..gain })
    }

    /// One step (SPEC §4, steps 4–5): t ← t + 1, the gains of the union of the
    /// footprints measured against λ(t − 1) and split between observers into
    /// `agent_rewards`, then λ and coverage updated, and the cells last seen
    /// ⌈λ_max·T⌉ steps ago counted as saturated.
    ///
    /// On error nothing has changed.
    pub fn step(
        &mut self,
        footprints: &Footprints,
        model: &dyn RewardModel,
        agent_rewards: &mut [f64],
    ) -> Result<StepGain, InfoError> {
        self.check(footprints, agent_rewards)?;
        self.t += 1;
        let gain = self.observe(footprints, model, agent_rewards);
        self.settle_saturation();
        Ok(gain)
    }

    fn check(&self, footprints: &Footprints, agent_rewards: &[f64]) -> Result<(), InfoError> {
        if agent_rewards.len() != footprints.n_agents() {
            return Err(InfoError::RewardSlots {
                footprints: footprints.n_agents(),
                rewards: agent_rewards.len(),
            });
        }
        let n_cells = self.kinds.len();
        match footprints.all_cells().iter().max() {
            Some(&cell) if cell as usize >= n_cells => Err(InfoError::CellOutOfRange { cell, n_cells }),
            _ => Ok(()),
        }
    }

    fn observe(
        &mut self,
        footprints: &Footprints,
        model: &dyn RewardModel,
        agent_rewards: &mut [f64],
    ) -> StepGain {
        self.collect_union(footprints.all_cells());
        let team_reward = self.share_gains(footprints, model, agent_rewards);
        let newly_covered = self.apply_union();
        StepGain { team_reward, n_seen: self.seen.len() as u32, newly_covered }
    }

    /// Pass 1: the union of the footprints, each free cell once with its
    /// observer count, and the union slot of every footprint entry.
    /// Obstacles seen for the first time are marked on the way.
    fn collect_union(&mut self, cells: &[u32]) {
        let (before, saturation_age) = (self.t - 1, self.saturation_age);
        // Local slices, so the compiler knows the arrays do not alias each
        // other and keeps their addresses in registers across the loop.
        let seen_at = &self.seen_at[..];
        let coverage = &mut self.coverage_state[..];
        let union_slot = &mut self.union_slot[..];
        let (seen, seen_cells, entry_slot) = (&mut self.seen, &mut self.seen_cells, &mut self.entry_slot);
        let partitions = &mut self.partitions[..];
        let params = &self.params;
        seen.clear();
        seen_cells.clear();
        seen.reserve(cells.len());
        seen_cells.reserve(cells.len());
        entry_slot.clear();
        entry_slot.resize(cells.len(), NO_SLOT);
        for (&cell, entry) in cells.iter().zip(entry_slot.iter_mut()) {
            let c = cell as usize;
            // seen_at tells the kind: only free cells are ever stamped with a step.
            let cell_seen_at = seen_at[c];
            if cell_seen_at == NEVER_GROWS {
                // Padding reads S_c = 1 from the start, so this is an obstacle seen first now.
                if coverage[c] == 0.0 {
                    coverage[c] = 1.0;
                    for sums in partitions.iter_mut() {
                        sums.covered(c, 1.0);
                    }
                }
                continue;
            }
            let slot = if union_slot[c] != NO_SLOT {
                union_slot[c]
            } else {
                let slot = seen.len() as u32;
                union_slot[c] = slot;
                let age_before = (before - cell_seen_at).clamp(0, saturation_age) as u32;
                seen.push(SeenCell {
                    lambda_before: params.lambda_of_age(age_before),
                    age_before,
                    first_visit: coverage[c] == 0.0,
                    n_observers: 0,
                });
                seen_cells.push(cell);
                slot
            };
            seen[slot as usize].n_observers += 1;
            *entry = slot;
        }
    }

    /// Pass 2: the gains of the union, and each observer's share of them.
    /// Returns R_t = Σ_c g_c over the union; the agents' shares add up to it
    /// up to rounding.
    fn share_gains(
        &mut self,
        footprints: &Footprints,
        model: &dyn RewardModel,
        agent_rewards: &mut [f64],
    ) -> f64 {
        let gains = &mut self.gains;
        gains.clear();
        gains.resize(self.seen.len(), 0.0);
        model.gains(&self.seen, gains);
        let team_reward = gains.iter().sum();
        for (gain, cell) in gains.iter_mut().zip(self.seen.iter()) {
            if cell.n_observers > 1 {
                *gain /= f64::from(cell.n_observers);
            }
        }
        let mut start = 0;
        for (agent_idx, reward) in agent_rewards.iter_mut().enumerate() {
            let end = start + footprints.agent(agent_idx).len();
            let mut sum = 0.0;
            for &slot in &self.entry_slot[start..end] {
                if slot != NO_SLOT {
                    sum += gains[slot as usize];
                }
            }
            *reward = sum;
            start = end;
        }
        team_reward
    }

    /// Pass 3: λ, coverage, idleness, the running sums and the saturation
    /// lists of the union. Returns the free cells seen for the first time.
    fn apply_union(&mut self) -> u32 {
        let (t, saturation_age) = (self.t, self.saturation_age);
        // Split borrows, so the compiler knows the arrays do not alias and
        // keeps their addresses in registers across the loop.
        let InfoMap {
            seen_cells,
            seen,
            seen_at,
            coverage_state,
            union_slot,
            totals,
            partitions,
            seen_lists,
            ..
        } = self;
        let (seen_at, coverage_state, union_slot) =
            (&mut seen_at[..], &mut coverage_state[..], &mut union_slot[..]);
        let mut newly_covered = 0;
        let (mut sum_last_seen, mut max_gap) = (0i64, self.max_gap);
        for (&cell, cell_info) in seen_cells.iter().zip(seen.iter()) {
            let c = cell as usize;
            let first = cell_info.first_visit;
            let old_seen_at = seen_at[c];
            // Saturation is settled at the end of each step, so a cell of age
            // ⌈λ_max·T⌉ or more at t − 1 was saturated then.
            let was_saturated = first || t - 1 - old_seen_at >= saturation_age;
            totals.seen(was_saturated, old_seen_at, t);
            for sums in partitions.iter_mut() {
                sums.seen(c, was_saturated, old_seen_at, t);
                if first {
                    sums.covered(c, 0.5);
                }
            }
            if !was_saturated {
                seen_lists.unlink(cell, old_seen_at);
            }
            seen_lists.link(cell, t);
            let last_seen = if first { 0 } else { old_seen_at };
            sum_last_seen += i64::from(t - last_seen);
            // Idleness at t − 1 is the peak of this gap; steps before 1 are not scored.
            if t >= 2 {
                max_gap = max_gap.max((t - 1 - last_seen) as u32);
            }
            seen_at[c] = t;
            union_slot[c] = NO_SLOT;
            if first {
                coverage_state[c] = 0.5;
                newly_covered += 1;
            }
        }
        self.sum_last_seen += sum_last_seen;
        self.max_gap = max_gap;
        self.n_covered += newly_covered;
        newly_covered
    }

    /// The cells last seen ⌈λ_max·T⌉ steps ago, and not since, reach λ_max now.
    fn settle_saturation(&mut self) {
        let then = self.t - self.saturation_age;
        if then < 0 {
            return;
        }
        let (totals, partitions) = (&mut self.totals, &mut self.partitions);
        self.seen_lists.drain(then, |c| {
            totals.saturated(then);
            for sums in partitions.iter_mut() {
                sums.saturated(c, then);
            }
        });
    }
}
