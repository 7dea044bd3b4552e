//! The [`Mixer`] trait and its three kinds: none (IQL), VDN's sum, QMIX's
//! monotonic hypernetwork mixer.

use candle_core::{D, Device, Module, Tensor, Var};
use candle_nn::{Linear, VarMap};
use rand::Rng;
use serde::{Deserialize, Serialize};
use strum::{Display, EnumString, IntoStaticStr, VariantArray, VariantNames};

use crate::MixerError;
use seeded_init::{linear, linear_params};

/// Combines per-agent action values into the value the TD loss is taken on.
pub trait Mixer: std::fmt::Debug + Send + Sync {
    /// `agent_qs`: `(batch, n_agents)`, `state`: `(batch, state_len)`;
    /// returns `(batch, n_outputs)`.
    fn mix(&self, agent_qs: &Tensor, state: &Tensor) -> candle_core::Result<Tensor>;

    /// Columns of the mixed value: `n_agents` for [`NoMixer`], else 1.
    fn n_outputs(&self) -> usize;

    /// Trainable parameters.
    fn n_params(&self) -> usize;

    /// The variables an optimiser trains (handles to the same storage as
    /// the var map the mixer was built into).
    fn trainable_vars(&self) -> candle_core::Result<Vec<Var>>;
}

/// Which mixer, as configs spell it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[derive(Display, EnumString, IntoStaticStr, VariantArray, VariantNames)]
#[serde(rename_all = "lowercase")]
#[strum(serialize_all = "lowercase")]
pub enum MixerKind {
    /// IQL: every agent's value on its own.
    None,
    /// VDN: the sum.
    Vdn,
    /// QMIX: the monotonic hypernetwork mixer.
    Qmix,
}

/// QMIX's widths (the `[mixer]` table of a learner config; IQL and VDN
/// ignore them).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct MixerConfig {
    /// Width of QMIX's mixing layer (pymarl `mixing_embed_dim`).
    pub embed: usize,
    /// Hidden width of QMIX's weight hypernetworks (pymarl `hypernet_embed`).
    pub hypernet_embed: usize,
}

impl Default for MixerConfig {
    fn default() -> Self {
        MixerConfig { embed: 32, hypernet_embed: 64 }
    }
}

/// Builds a mixer of `kind`; its variables go into `varmap` under `prefix`.
#[allow(clippy::too_many_arguments)]
pub fn build(
    kind: MixerKind,
    config: &MixerConfig,
    n_agents: usize,
    state_len: usize,
    varmap: &VarMap,
    prefix: &str,
    device: &Device,
    rng: &mut impl Rng,
) -> Result<Box<dyn Mixer>, MixerError> {
    if n_agents == 0 || state_len == 0 {
        return Err(MixerError::Config(format!(
            "a mixer needs agents and a state (got {n_agents} agents, state of {state_len})"
        )));
    }
    Ok(match kind {
        MixerKind::None => Box::new(NoMixer { n_agents }),
        MixerKind::Vdn => Box::new(VdnMixer),
        MixerKind::Qmix => {
            if config.embed == 0 || config.hypernet_embed == 0 {
                return Err(MixerError::Config(
                    "mixer.embed and mixer.hypernet_embed must be positive".into(),
                ));
            }
            Box::new(QmixMixer::init(
                n_agents,
                state_len,
                config.embed,
                config.hypernet_embed,
                varmap,
                prefix,
                device,
                rng,
            )?)
        }
    })
}

/// IQL: no mixing; each agent's value is its own output column.
#[derive(Debug, Clone, Copy)]
pub struct NoMixer {
    /// Agents whose values are mixed.
    pub n_agents: usize,
}

impl Mixer for NoMixer {
    fn mix(&self, agent_qs: &Tensor, _state: &Tensor) -> candle_core::Result<Tensor> {
        Ok(agent_qs.clone())
    }

    fn n_outputs(&self) -> usize {
        self.n_agents
    }

    fn n_params(&self) -> usize {
        0
    }

    fn trainable_vars(&self) -> candle_core::Result<Vec<Var>> {
        Ok(Vec::new())
    }
}

/// VDN: the team's value is the sum of the agents'.
#[derive(Debug, Clone, Copy)]
pub struct VdnMixer;

impl Mixer for VdnMixer {
    fn mix(&self, agent_qs: &Tensor, _state: &Tensor) -> candle_core::Result<Tensor> {
        agent_qs.sum_keepdim(D::Minus1)
    }

    fn n_outputs(&self) -> usize {
        1
    }

    fn n_params(&self) -> usize {
        0
    }

    fn trainable_vars(&self) -> candle_core::Result<Vec<Var>> {
        Ok(Vec::new())
    }
}

/// QMIX's monotonic mixer (pymarl `QMixer`, two-layer hypernetworks).
#[derive(Debug, Clone)]
pub struct QmixMixer {
    n_agents: usize,
    embed: usize,
    hyper_w1: (Linear, Linear),
    hyper_b1: Linear,
    hyper_w_final: (Linear, Linear),
    value: (Linear, Linear),
    n_params: usize,
}

impl QmixMixer {
    /// Variables are named `hyper_w1.{0,2}`, `hyper_b1`, `hyper_w_final.{0,2}`
    /// and `value.{0,2}` under `prefix`, like pymarl's `nn.Sequential`s.
    #[allow(clippy::too_many_arguments)]
    pub fn init(
        n_agents: usize,
        state_len: usize,
        embed: usize,
        hypernet_embed: usize,
        varmap: &VarMap,
        prefix: &str,
        device: &Device,
        rng: &mut impl Rng,
    ) -> candle_core::Result<Self> {
        let name = |part: &str| if prefix.is_empty() { part.to_string() } else { format!("{prefix}.{part}") };
        let hyper_w1 = (
            linear(state_len, hypernet_embed, varmap, &name("hyper_w1.0"), device, rng)?,
            linear(hypernet_embed, embed * n_agents, varmap, &name("hyper_w1.2"), device, rng)?,
        );
        let hyper_b1 = linear(state_len, embed, varmap, &name("hyper_b1"), device, rng)?;
        let hyper_w_final = (
            linear(state_len, hypernet_embed, varmap, &name("hyper_w_final.0"), device, rng)?,
            linear(hypernet_embed, embed, varmap, &name("hyper_w_final.2"), device, rng)?,
        );
        let value = (
            linear(state_len, embed, varmap, &name("value.0"), device, rng)?,
            linear(embed, 1, varmap, &name("value.2"), device, rng)?,
        );
        let n_params = qmix_params(n_agents, state_len, embed, hypernet_embed);
        Ok(QmixMixer { n_agents, embed, hyper_w1, hyper_b1, hyper_w_final, value, n_params })
    }
}

/// Trained parameters of a QMIX mixer with these shapes.
fn qmix_params(n_agents: usize, state_len: usize, embed: usize, hypernet_embed: usize) -> usize {
    linear_params(state_len, hypernet_embed)
        + linear_params(hypernet_embed, embed * n_agents)
        + linear_params(state_len, embed)
        + linear_params(state_len, hypernet_embed)
        + linear_params(hypernet_embed, embed)
        + linear_params(state_len, embed)
        + linear_params(embed, 1)
}

/// Trained parameters of a mixer of `kind`, without building it (for
/// memory estimates).
pub fn mixer_params(kind: MixerKind, config: &MixerConfig, n_agents: usize, state_len: usize) -> usize {
    match kind {
        MixerKind::None | MixerKind::Vdn => 0,
        MixerKind::Qmix => qmix_params(n_agents, state_len, config.embed, config.hypernet_embed),
    }
}

fn two_layer(layers: &(Linear, Linear), x: &Tensor) -> candle_core::Result<Tensor> {
    layers.1.forward(&layers.0.forward(x)?.relu()?)
}

impl Mixer for QmixMixer {
    fn mix(&self, agent_qs: &Tensor, state: &Tensor) -> candle_core::Result<Tensor> {
        let batch = agent_qs.dim(0)?;
        let qs = agent_qs.reshape((batch, 1, self.n_agents))?;
        let w1 = two_layer(&self.hyper_w1, state)?.abs()?.reshape((batch, self.n_agents, self.embed))?;
        let b1 = self.hyper_b1.forward(state)?.reshape((batch, 1, self.embed))?;
        let hidden = (qs.matmul(&w1)? + b1)?.elu(1.0)?;
        let w_final = two_layer(&self.hyper_w_final, state)?.abs()?.reshape((batch, self.embed, 1))?;
        let v = two_layer(&self.value, state)?.reshape((batch, 1, 1))?;
        (hidden.matmul(&w_final)? + v)?.reshape((batch, 1))
    }

    fn n_outputs(&self) -> usize {
        1
    }

    fn n_params(&self) -> usize {
        self.n_params
    }

    fn trainable_vars(&self) -> candle_core::Result<Vec<Var>> {
        let layers = [
            &self.hyper_w1.0,
            &self.hyper_w1.1,
            &self.hyper_b1,
            &self.hyper_w_final.0,
            &self.hyper_w_final.1,
            &self.value.0,
            &self.value.1,
        ];
        seeded_init::linear_vars(&layers)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    #[test]
    fn vdn_is_the_sum() {
        let qs = Tensor::new(&[[1f32, 2.0, -4.0], [0.5, 0.0, 0.25]], &Device::Cpu).unwrap();
        let state = Tensor::zeros((2, 4), candle_core::DType::F32, &Device::Cpu).unwrap();
        let mixed = VdnMixer.mix(&qs, &state).unwrap().to_vec2::<f32>().unwrap();
        assert_eq!(mixed, vec![vec![-1.0], vec![0.75]]);
    }

    #[test]
    fn qmix_counts_its_parameters() {
        let varmap = VarMap::new();
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1);
        let mixer = QmixMixer::init(3, 10, 8, 16, &varmap, "mixer", &Device::Cpu, &mut rng).unwrap();
        let in_varmap: usize = varmap.all_vars().iter().map(|v| v.elem_count()).sum();
        assert_eq!(mixer.n_params(), in_varmap);
        let trainable: usize = mixer.trainable_vars().unwrap().iter().map(|v| v.elem_count()).sum();
        assert_eq!(trainable, in_varmap);
        assert_eq!(
            mixer_params(MixerKind::Qmix, &MixerConfig { embed: 8, hypernet_embed: 16 }, 3, 10),
            in_varmap
        );
    }

    #[test]
    fn kinds_are_named_as_configs_spell_them() {
        assert_eq!("qmix".parse::<MixerKind>().unwrap(), MixerKind::Qmix);
        assert_eq!(MixerKind::None.to_string(), "none");
        assert!("qtran".parse::<MixerKind>().is_err());
    }
}
