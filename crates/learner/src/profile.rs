//! Where training's time goes, phase by phase: wall time, calls and the
//! floating-point work of the fast path's products in each phase.
//!
//! A [`Trainer`](crate::Trainer) keeps a profile only when asked
//! ([`Trainer::set_profiling`](crate::Trainer::set_profiling)); without
//! one the phases read no clock, so a run that is not profiled pays
//! nothing. `mvpm bench update --profile` prints one.

use std::sync::atomic::{AtomicU64, Ordering};
use std::time::Instant;

/// Floating-point operations of the fast path's products since the
/// process started (an FMA counts two), for the profile's rates.
static FLOPS: AtomicU64 = AtomicU64::new(0);

/// Counts `n` operations (each kernel of the fast path says what it did).
pub(crate) fn count(n: u64) {
    FLOPS.fetch_add(n, Ordering::Relaxed);
}

fn counted() -> u64 {
    FLOPS.load(Ordering::Relaxed)
}

/// A phase of training.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Phase {
    /// The online agent's action values for the ε-greedy decisions.
    Act,
    /// Stepping the environments (rewards, intruders) and writing their
    /// observations, states and action masks.
    EnvStep,
    /// Transitions and inputs written into the replay buffer.
    ReplayWrite,
    /// Drawing a batch (and, with prioritised replay, updating priorities).
    ReplaySample,
    /// The online and target agents on the next observations (double Q).
    NextPass,
    /// The target mixer on the next states.
    TargetMixer,
    /// The online agent's training forward on the observations.
    Forward,
    /// The online mixer's forward.
    Mixer,
    /// With two threads or more: the next observations' passes and target
    /// mixer on one, the online agent and mixer on another, side by side
    /// (timed as one).
    ForwardPasses,
    /// The TD errors and the loss's gradient at the mixed values.
    Loss,
    /// The mixer's backward pass (to the agents' values; on one thread,
    /// its weight gradients too).
    MixerBackward,
    /// The agent's backward pass.
    AgentBackward,
    /// With two threads or more: the agent's backward pass on one, the
    /// mixer's weight gradients on another (timed as one).
    BackwardPasses,
    /// The gradient norm, its clip and the Adam step.
    Adam,
    /// Copying (or moving) the online networks into the targets.
    TargetUpdate,
    /// A whole update on the candle reference (not split into phases).
    ReferenceUpdate,
    /// Greedy evaluation episodes.
    Evaluation,
}

impl Phase {
    /// Every phase, in the order of a training step.
    pub const ALL: [Phase; 17] = [
        Phase::Act,
        Phase::EnvStep,
        Phase::ReplayWrite,
        Phase::ReplaySample,
        Phase::NextPass,
        Phase::TargetMixer,
        Phase::Forward,
        Phase::Mixer,
        Phase::ForwardPasses,
        Phase::Loss,
        Phase::MixerBackward,
        Phase::AgentBackward,
        Phase::BackwardPasses,
        Phase::Adam,
        Phase::TargetUpdate,
        Phase::ReferenceUpdate,
        Phase::Evaluation,
    ];

    /// The phase's name in tables and JSON.
    pub fn name(self) -> &'static str {
        match self {
            Phase::Act => "act",
            Phase::EnvStep => "env step",
            Phase::ReplayWrite => "replay write",
            Phase::ReplaySample => "replay sample",
            Phase::NextPass => "next obs: online + target agents",
            Phase::TargetMixer => "target mixer",
            Phase::Forward => "agent forward",
            Phase::Mixer => "mixer forward",
            Phase::ForwardPasses => "both forward sides, in parallel",
            Phase::Loss => "loss",
            Phase::MixerBackward => "mixer backward",
            Phase::AgentBackward => "agent backward",
            Phase::BackwardPasses => "agent + mixer weights backward, in parallel",
            Phase::Adam => "grad norm + Adam",
            Phase::TargetUpdate => "target update",
            Phase::ReferenceUpdate => "reference update",
            Phase::Evaluation => "evaluation",
        }
    }

    /// Whether the phase is part of an update (rather than of acting,
    /// stepping or evaluating).
    pub fn in_update(self) -> bool {
        !matches!(self, Phase::Act | Phase::EnvStep | Phase::ReplayWrite | Phase::Evaluation)
    }

    /// The phase's place in [`Phase::ALL`], which lists them in declaration order.
    fn index(self) -> usize {
        self as usize
    }
}

/// One phase's totals.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct PhaseTotals {
    /// Wall time spent in it.
    pub seconds: f64,
    /// Times it was entered.
    pub calls: u64,
    /// Floating-point operations of the fast path's products in it (an
    /// FMA counts two; element-wise work is not counted).
    pub flops: u64,
}

/// Totals of every phase.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Profile {
    totals: [PhaseTotals; Phase::ALL.len()],
}

impl Profile {
    /// The totals of `phase`.
    pub fn get(&self, phase: Phase) -> PhaseTotals {
        self.totals[phase.index()]
    }

    /// Adds one call of `phase`.
    pub fn add(&mut self, phase: Phase, seconds: f64, flops: u64) {
        let t = &mut self.totals[phase.index()];
        t.seconds += seconds;
        t.calls += 1;
        t.flops += flops;
    }

    /// Every phase with its totals, in [`Phase::ALL`]'s order.
    pub fn phases(&self) -> impl Iterator<Item = (Phase, PhaseTotals)> + '_ {
        Phase::ALL.iter().map(|&p| (p, self.get(p)))
    }
}

/// A stopwatch that charges the time since its last lap to a phase of a
/// profile, or does nothing (reads no clock) without one.
pub(crate) struct Laps<'a> {
    on: Option<(&'a mut Profile, Instant, u64)>,
}

impl<'a> Laps<'a> {
    pub(crate) fn new(profile: Option<&'a mut Profile>) -> Laps<'a> {
        Laps { on: profile.map(|p| (p, Instant::now(), counted())) }
    }

    /// Charges the time and products since the last lap to `phase`.
    pub(crate) fn lap(&mut self, phase: Phase) {
        if let Some((profile, last, flops)) = &mut self.on {
            let (now, total) = (Instant::now(), counted());
            profile.add(phase, now.duration_since(*last).as_secs_f64(), total - *flops);
            (*last, *flops) = (now, total);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn all_lists_every_phase_in_declaration_order() {
        for (i, phase) in Phase::ALL.into_iter().enumerate() {
            assert_eq!(phase.index(), i, "{}", phase.name());
        }
    }
}
