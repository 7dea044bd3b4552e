//! The environment's configuration, as read from `configs/*.toml`.

use entropy_reward::{Entropy, RewardKind};
use serde::{Deserialize, Serialize};

use crate::{
    EnvError, IntruderConfig, IntruderModel, IntruderSpawn, IntruderSupport, ObsConfig, SpawnInView,
};

/// Everything that defines an environment besides its map and agent count.
///
/// Unknown keys are rejected by name. Defaults are the SPEC's, except the
/// horizon, which is per map and so lives in `configs/maps.toml`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EnvConfig {
    /// Episode length T; λ grows by 1/T per unseen step unless `lambda_horizon` says otherwise.
    pub horizon: u32,
    /// L of SPEC §13: an unseen cell's λ grows by 1/L per step (default:
    /// the horizon T; the paper-fit profile: 10,000).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub lambda_horizon: Option<u32>,
    /// Cap of the existence probability λ (paper: 0.5).
    #[serde(default = "default_lambda_max")]
    pub lambda_max: f64,
    /// Entropy of a cell: the paper's single term or Bernoulli.
    #[serde(default)]
    pub entropy: Entropy,
    /// Reward: entropy (type 1) or coverage (type 2).
    #[serde(default)]
    pub reward: RewardKind,
    /// Sensor footprint: the (2r+1)×(2r+1) block around the agent.
    #[serde(default = "default_sensor_radius")]
    pub sensor_radius: u32,
    /// For r > 1: drop cells whose line of sight crosses an obstacle.
    #[serde(default)]
    pub occlusion: bool,
    #[serde(default)]
    /// How intruders move, spawn and live.
    pub intruders: IntruderConfig,
    /// Where an `iid` intruder is drawn from (SPEC §13).
    #[serde(default, skip_serializing_if = "is_default")]
    pub intruder_support: IntruderSupport,
    /// Intruders one at a time with `intruders.spawn_prob` per step, or
    /// `intruder_count` at reset (SPEC §13).
    #[serde(default, skip_serializing_if = "is_default")]
    pub intruder_spawn: IntruderSpawn,
    /// Intruders spawned at reset under `intruder_spawn = "once"`.
    #[serde(default = "default_intruder_count", skip_serializing_if = "is_one")]
    pub intruder_count: u32,
    /// What becomes of an intruder drawn inside the team's view at its spawn.
    #[serde(default, skip_serializing_if = "is_default")]
    pub spawn_in_view: SpawnInView,
    #[serde(default)]
    /// What an agent's observation holds.
    pub observation: ObsConfig,
    #[serde(default)]
    /// What the global state (the mixer's input) holds.
    pub state: StateConfig,
}

/// The global state handed to a mixer.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct StateConfig {
    /// Average-pool k×k blocks of S_c and λ; 1 gives the full 2·H·W state.
    /// Default 5: on 50×50 maps a 212-float state instead of 5012, which keeps
    /// the mixer's hypernetworks small and the replay buffer compact.
    pub pool: u32,
}

impl Default for StateConfig {
    fn default() -> Self {
        StateConfig { pool: 5 }
    }
}

fn default_intruder_count() -> u32 {
    1
}

fn is_one(n: &u32) -> bool {
    *n == 1
}

fn is_default<T: Default + PartialEq>(value: &T) -> bool {
    *value == T::default()
}

fn default_lambda_max() -> f64 {
    0.5
}

fn default_sensor_radius() -> u32 {
    1
}

/// Radii above this make footprints and windows larger than any map they serve.
pub const MAX_RADIUS: u32 = 64;

/// The most intruders spawned at reset: each carries its own random stream,
/// so the bound keeps an episode's intruders within megabytes.
pub const MAX_INTRUDERS: u32 = 1 << 16;

impl EnvConfig {
    /// The SPEC's defaults with episode length `horizon`.
    pub fn new(horizon: u32) -> Self {
        EnvConfig {
            horizon,
            lambda_horizon: None,
            lambda_max: default_lambda_max(),
            entropy: Entropy::default(),
            reward: RewardKind::default(),
            sensor_radius: default_sensor_radius(),
            occlusion: false,
            intruders: IntruderConfig::default(),
            intruder_support: IntruderSupport::default(),
            intruder_spawn: IntruderSpawn::default(),
            intruder_count: default_intruder_count(),
            spawn_in_view: SpawnInView::default(),
            observation: ObsConfig::default(),
            state: StateConfig::default(),
        }
    }

    /// L: the steps over which λ would grow by 1 (the horizon unless
    /// `lambda_horizon` is set).
    pub fn growth_horizon(&self) -> u32 {
        self.lambda_horizon.unwrap_or(self.horizon)
    }

    /// The λ dynamics this config gives.
    pub fn info_params(&self) -> Result<entropy_reward::InfoParams, EnvError> {
        entropy_reward::InfoParams::new(self.growth_horizon(), self.lambda_max).map_err(|e| {
            let key = if self.lambda_horizon.is_some() { "lambda_horizon" } else { "horizon" };
            EnvError::Config(format!("{key}: {e}"))
        })
    }

    /// Whether intruders follow SPEC §13 rather than §6 alone (their traces
    /// then report spawns at reset and misses).
    pub fn uses_section_13_intruders(&self) -> bool {
        self.intruder_spawn != IntruderSpawn::Poisson || self.spawn_in_view != SpawnInView::Exclude
    }

    /// Checks every value's range; the message names the key.
    pub fn validate(&self) -> Result<(), EnvError> {
        let fail = |msg: String| Err(EnvError::Config(msg));
        // The horizon bounds step arithmetic even when λ grows on another scale.
        entropy_reward::InfoParams::new(self.horizon, self.lambda_max)
            .map_err(|e| EnvError::Config(e.to_string()))?;
        self.info_params()?;
        if self.intruder_count > MAX_INTRUDERS {
            return fail(format!(
                "intruder_count must be at most {MAX_INTRUDERS}, got {}",
                self.intruder_count
            ));
        }
        if self.intruder_spawn == IntruderSpawn::Once && self.intruder_count == 0 {
            return fail("intruder_count must be at least 1 with intruder_spawn = \"once\"".into());
        }
        if self.intruder_support == IntruderSupport::Grid && self.intruders.model != IntruderModel::Iid {
            return fail(format!(
                "intruder_support = \"grid\" needs intruders.model = \"iid\" (a {} intruder cannot stand on an obstacle)",
                self.intruders.model
            ));
        }
        if self.sensor_radius > MAX_RADIUS {
            return fail(format!("sensor_radius must be at most {MAX_RADIUS}, got {}", self.sensor_radius));
        }
        let p = self.intruders.spawn_prob;
        if !(0.0..=1.0).contains(&p) {
            return fail(format!("intruders.spawn_prob must lie in [0, 1], got {p}"));
        }
        if self.intruders.lifetime == Some(0) {
            return fail("intruders.lifetime must be at least 1 step".into());
        }
        if self.observation.window_radius > MAX_RADIUS {
            return fail(format!(
                "observation.window_radius must be at most {MAX_RADIUS}, got {}",
                self.observation.window_radius
            ));
        }
        if self.observation.global_pool == 0 {
            return fail("observation.global_pool must be at least 1".into());
        }
        if self.observation.resolution == 0 || self.observation.resolution > 64 {
            return fail(format!(
                "observation.resolution must be between 1 and 64, got {}",
                self.observation.resolution
            ));
        }
        if self.observation.move_gains && !self.observation.is_universal() {
            return fail(
                "observation.move_gains needs observation.layout = \"universal\" (the paper's layout has no such part)"
                    .into(),
            );
        }
        if !self.observation.any_part() {
            return fail(format!("the observation is empty: {} are all false", ObsConfig::PART_KEYS));
        }
        if self.state.pool == 0 {
            return fail("state.pool must be at least 1".into());
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn validation_names_the_key() {
        let mut config = EnvConfig::new(100);
        config.validate().unwrap();
        config.intruders.spawn_prob = 1.5;
        assert!(config.validate().unwrap_err().to_string().contains("intruders.spawn_prob"));
        let mut config = EnvConfig::new(0);
        assert!(config.validate().unwrap_err().to_string().contains("horizon"));
        config.horizon = 5;
        config.lambda_horizon = Some(0);
        assert!(config.validate().unwrap_err().to_string().contains("lambda_horizon"));
        config.lambda_horizon = None;
        config.intruder_support = IntruderSupport::Grid;
        assert!(config.validate().unwrap_err().to_string().contains("intruder_support"));
        config.intruders.model = IntruderModel::Iid;
        config.validate().unwrap();
        config.horizon = 5;
        config.state.pool = 0;
        assert!(config.validate().unwrap_err().to_string().contains("state.pool"));
        config.state.pool = 1;
        let observation = &mut config.observation;
        (observation.window, observation.global_map, observation.own_position) = (false, false, false);
        (observation.other_positions, observation.last_action, observation.agent_id) = (false, false, false);
        let message = config.validate().unwrap_err().to_string();
        assert!(
            message.contains("observation is empty") && message.contains("observation.agent_id"),
            "{message}"
        );
        config.observation.other_positions = true;
        config.validate().unwrap();
    }
}
