//! Before a training run allocates anything: whether its configuration can
//! learn at all (some update must happen), and whether what it will
//! allocate fits the memory there is.

use anyhow::Result;
use env_grid::World;
use learner::{LearnerConfig, ReplayBuffer, ReplayShape};

use crate::memory::{self, Part};

/// Refuses a run whose replay buffer, networks or environments would not
/// fit, naming the figure and the key to lower.
pub fn check(config: &LearnerConfig, world: &World, n_agents: usize) -> Result<()> {
    let t = &config.train;
    let (obs_len, state_len) = (world.obs_len(n_agents), world.state_len(n_agents));
    let horizon = world.config().horizon as usize;
    config.check_updates_possible(horizon)?;
    let (h, w) = (world.grid().height(), world.grid().width());
    let shape = ReplayShape { n_agents, obs_len, state_len, horizon, reward_width: t.reward_width(n_agents) };
    let replay = ReplayBuffer::bytes_for(shape, t.buffer_transitions, t.n_envs, t.is_prioritised());
    let estimate = config.network_estimate(&world.obs_layout(n_agents), state_len, n_agents);
    let (widths, agent_params, mixer_params) =
        (estimate.agent_widths, estimate.agent_params, estimate.mixer_params);
    let (agent_params, mixer_params) = (agent_params as u128, mixer_params as u128);
    // Online and target networks, gradients and Adam's two moments.
    let networks = (agent_params + mixer_params) * 4 * 5;
    // One update's inputs (observations, next observations, states) and its
    // widest activations (a KAN layer's features: nine per input).
    let rows = (t.batch_size * n_agents) as u128;
    let widest = widths.iter().map(|&w| w as u128 * 10).max().unwrap_or(0);
    let activations = rows * (3 * obs_len as u128 + 4 * widest) * 4 + (t.batch_size * state_len) as u128 * 8;
    let envs =
        (t.n_envs as u128 + 1) * (world.env_bytes(n_agents) as u128 + (n_agents * obs_len * 4) as u128);
    // The buffer holds at least one episode per environment of the batch.
    let by_envs = t.n_envs > t.buffer_transitions.div_ceil(horizon.max(1));
    let (what, lower) = if by_envs {
        (
            format!("the replay buffer ({h}×{w} map, one episode for each of {} environments)", t.n_envs),
            "train.n_envs",
        )
    } else {
        (
            format!("the replay buffer ({h}×{w} map, {} transitions)", t.buffer_transitions),
            "train.buffer_transitions",
        )
    };
    let (total, limit) = memory::check(&[
        Part { what, bytes: replay, lower },
        Part {
            what: format!("the networks ({} agent parameters, {mixer_params} mixer)", agent_params),
            bytes: networks,
            lower: "agent.hidden (or agent.kan_width)",
        },
        Part {
            what: format!("one update of batch {} ({} rows)", t.batch_size, rows),
            bytes: activations,
            lower: "train.batch_size",
        },
        Part { what: format!("{} environments", t.n_envs), bytes: envs, lower: "train.n_envs" },
    ])?;
    // Allocating (and zeroing) gigabytes takes a while: say so first.
    if total >= LARGE {
        let of = limit.map_or_else(String::new, |l| format!(" of {}", l.source));
        crate::note!("allocating about {}{of}", memory::human(total));
    }
    Ok(())
}

/// Runs past this size say what they allocate before they do.
const LARGE: u128 = 1_000_000_000;
