//! Value-decomposition mixers: how per-agent action values combine into the
//! team's value in centralised training with decentralised execution.
//!
//! Every learner of the workspace shares one agent network across agents and
//! differs only in its [`Mixer`]:
//!
//! - [`NoMixer`] (IQL): each agent's value is trained on its own against the
//!   team reward, so the "mixed" output keeps one column per agent.
//! - [`VdnMixer`] (VDN): Q_tot = Σ_i Q_i.
//! - [`QmixMixer`] (QMIX, and the KAN-Mix method, which changes only the agent
//!   network): a two-layer mixing network whose weights are produced by
//!   hypernetworks from the global state and made non-negative with `abs`,
//!   so ∂Q_tot/∂Q_i ≥ 0 (the individual-global-max condition), an ELU between
//!   the layers, and a state-value head V(s) for the bias of the last layer —
//!   pymarl's `QMixer` with `hypernet_layers = 2`. Its first layer's
//!   weights come in two [`MixerForm`]s: QMIX's slots (one block of the
//!   hypernetwork's output per agent, so one team size), or one network
//!   shared by the agents over the state and each agent's own features
//!   (any team size, parameters independent of N).
//!
//! Mixers are batched: one call mixes a whole batch of `(batch, n_agents)`
//! agent values with their `(batch, state_len)` states.
//!
//! Weights are initialised from the caller's random number generator
//! (through `seeded-init`) because candle's CPU generator cannot be seeded.

#![deny(missing_docs)]
#![forbid(unsafe_code)]
#![cfg_attr(not(test), warn(clippy::unwrap_used))]

mod error;
mod mixer;

pub use error::MixerError;
pub use mixer::{
    Mixer, MixerConfig, MixerForm, MixerKind, MixerShape, NoMixer, QmixMixer, VdnMixer, build, mixer_params,
};
