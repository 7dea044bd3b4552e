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
    /// `agent_qs`: `(batch, n_agents)`, `state`: `(batch, state_len)`,
    /// `agents`: `(batch, n_agents, agent_input)`, each agent's own
    /// features, for a mixer that reads them ([`agent_input`](Self::agent_input)
    /// > 0; the others take `None`); returns `(batch, n_outputs)`.
    fn mix(&self, agent_qs: &Tensor, state: &Tensor, agents: Option<&Tensor>) -> candle_core::Result<Tensor>;

    /// Features per agent that [`mix`](Self::mix) reads (0: none).
    fn agent_input(&self) -> usize {
        0
    }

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

/// Where QMIX's first-layer mixing weights come from.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[derive(Display, EnumString, IntoStaticStr, VariantArray, VariantNames)]
#[serde(rename_all = "lowercase")]
#[strum(serialize_all = "lowercase")]
pub enum MixerForm {
    /// QMIX's: one hypernetwork output of `embed` weights per agent slot,
    /// from the state alone, so the mixer is built for one team size.
    #[default]
    Slots,
    /// One hypernetwork shared by the agents, applied to the state and each
    /// agent's own features (HPN's and TransfQMix's idea): agent i's
    /// weights are |W₂ · ReLU(A_s·s + A_a·f_i + b) + c|. Its parameters
    /// depend on neither the team size nor, with a pooled state, the map;
    /// and the sum over agents in the mixing layer takes any N.
    Agents,
}

impl MixerForm {
    fn is_slots(&self) -> bool {
        *self == MixerForm::Slots
    }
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
    /// Where the first layer's weights come from (absent from a config of
    /// the default form, so older configs serialise as they did).
    #[serde(skip_serializing_if = "MixerForm::is_slots")]
    pub form: MixerForm,
}

impl Default for MixerConfig {
    fn default() -> Self {
        MixerConfig { embed: 32, hypernet_embed: 64, form: MixerForm::Slots }
    }
}

/// What a mixer is built for: the team size (which QMIX's slots form
/// fixes), the state's length and the features per agent (which the
/// agents form reads).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct MixerShape {
    /// Agents (the slots form is built for exactly this many).
    pub n_agents: usize,
    /// Floats of the global state.
    pub state_len: usize,
    /// Floats of each agent's own features (used by the agents form).
    pub agent_input: usize,
}

/// Builds a mixer of `kind`; its variables go into `varmap` under `prefix`.
pub fn build(
    kind: MixerKind,
    config: &MixerConfig,
    shape: MixerShape,
    varmap: &VarMap,
    prefix: &str,
    device: &Device,
    rng: &mut impl Rng,
) -> Result<Box<dyn Mixer>, MixerError> {
    let MixerShape { n_agents, state_len, agent_input } = shape;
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
            match config.form {
                MixerForm::Slots => Box::new(QmixMixer::init(
                    n_agents,
                    state_len,
                    config.embed,
                    config.hypernet_embed,
                    varmap,
                    prefix,
                    device,
                    rng,
                )?),
                MixerForm::Agents => {
                    if agent_input == 0 {
                        return Err(MixerError::Config(
                            "mixer.form = \"agents\" needs per-agent features (the observation has none besides the shared maps)".into(),
                        ));
                    }
                    Box::new(QmixMixer::init_agents(
                        state_len,
                        agent_input,
                        config.embed,
                        config.hypernet_embed,
                        varmap,
                        prefix,
                        device,
                        rng,
                    )?)
                }
            }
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
    fn mix(
        &self,
        agent_qs: &Tensor,
        _state: &Tensor,
        _agents: Option<&Tensor>,
    ) -> candle_core::Result<Tensor> {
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
    fn mix(
        &self,
        agent_qs: &Tensor,
        _state: &Tensor,
        _agents: Option<&Tensor>,
    ) -> candle_core::Result<Tensor> {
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
    /// The slots form's team size; `None` in the agents form, which takes any.
    n_agents: Option<usize>,
    embed: usize,
    hyper_w1: (Linear, Linear),
    /// The agents form's weight on each agent's own features (`hyper_w1.agents`,
    /// bias-free: `hyper_w1.0`'s bias serves both halves of the first layer).
    agents: Option<Linear>,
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
        let first = FirstLayer { n_agents: Some(n_agents), hyper_w1, agents: None, agent_input: 0 };
        Self::with_first_layer(first, state_len, embed, hypernet_embed, varmap, &name, device, rng)
    }

    /// The agents form ([`MixerForm::Agents`]): as [`init`](Self::init),
    /// but `hyper_w1` is one network over `[state | agent features]` applied
    /// to every agent (`hyper_w1.0` the state's columns with the bias,
    /// `hyper_w1.agents` the agent's, both drawn as one `nn.Linear` over the
    /// concatenation would be), with `embed` outputs.
    #[allow(clippy::too_many_arguments)]
    pub fn init_agents(
        state_len: usize,
        agent_input: usize,
        embed: usize,
        hypernet_embed: usize,
        varmap: &VarMap,
        prefix: &str,
        device: &Device,
        rng: &mut impl Rng,
    ) -> candle_core::Result<Self> {
        let name = |part: &str| if prefix.is_empty() { part.to_string() } else { format!("{prefix}.{part}") };
        let fan_in = state_len + agent_input;
        let state_part = seeded_init::linear_fan_in(
            state_len,
            hypernet_embed,
            fan_in,
            true,
            varmap,
            &name("hyper_w1.0"),
            device,
            rng,
        )?;
        let agents = seeded_init::linear_fan_in(
            agent_input,
            hypernet_embed,
            fan_in,
            false,
            varmap,
            &name("hyper_w1.agents"),
            device,
            rng,
        )?;
        let hyper_w1 = (state_part, linear(hypernet_embed, embed, varmap, &name("hyper_w1.2"), device, rng)?);
        let first = FirstLayer { n_agents: None, hyper_w1, agents: Some(agents), agent_input };
        Self::with_first_layer(first, state_len, embed, hypernet_embed, varmap, &name, device, rng)
    }

    /// The layers both forms share, drawn after the first layer's weights
    /// (in pymarl's order, so the slots form draws what it always drew).
    #[allow(clippy::too_many_arguments)]
    fn with_first_layer(
        first: FirstLayer,
        state_len: usize,
        embed: usize,
        hypernet_embed: usize,
        varmap: &VarMap,
        name: &dyn Fn(&str) -> String,
        device: &Device,
        rng: &mut impl Rng,
    ) -> candle_core::Result<Self> {
        let hyper_b1 = linear(state_len, embed, varmap, &name("hyper_b1"), device, rng)?;
        let hyper_w_final = (
            linear(state_len, hypernet_embed, varmap, &name("hyper_w_final.0"), device, rng)?,
            linear(hypernet_embed, embed, varmap, &name("hyper_w_final.2"), device, rng)?,
        );
        let value = (
            linear(state_len, embed, varmap, &name("value.0"), device, rng)?,
            linear(embed, 1, varmap, &name("value.2"), device, rng)?,
        );
        let FirstLayer { n_agents, hyper_w1, agents, agent_input } = first;
        let n_params = qmix_params(n_agents, state_len, agent_input, embed, hypernet_embed);
        Ok(QmixMixer { n_agents, embed, hyper_w1, agents, hyper_b1, hyper_w_final, value, n_params })
    }
}

/// The first layer of either form, before the shared layers are drawn.
struct FirstLayer {
    n_agents: Option<usize>,
    hyper_w1: (Linear, Linear),
    agents: Option<Linear>,
    agent_input: usize,
}

/// Trained parameters of a QMIX mixer with these shapes: the slots form
/// for `Some(n_agents)`, the agents form (reading `agent_input` features)
/// for `None`.
fn qmix_params(
    n_agents: Option<usize>,
    state_len: usize,
    agent_input: usize,
    embed: usize,
    hypernet_embed: usize,
) -> usize {
    let first_layer = match n_agents {
        Some(n) => linear_params(state_len, hypernet_embed) + linear_params(hypernet_embed, embed * n),
        None => {
            linear_params(state_len, hypernet_embed)
                + agent_input * hypernet_embed
                + linear_params(hypernet_embed, embed)
        }
    };
    first_layer
        + linear_params(state_len, embed)
        + linear_params(state_len, hypernet_embed)
        + linear_params(hypernet_embed, embed)
        + linear_params(state_len, embed)
        + linear_params(embed, 1)
}

/// Trained parameters of a mixer of `kind`, without building it (for
/// memory estimates).
pub fn mixer_params(kind: MixerKind, config: &MixerConfig, shape: MixerShape) -> usize {
    match kind {
        MixerKind::None | MixerKind::Vdn => 0,
        MixerKind::Qmix => {
            let n_agents = config.form.is_slots().then_some(shape.n_agents);
            qmix_params(n_agents, shape.state_len, shape.agent_input, config.embed, config.hypernet_embed)
        }
    }
}

fn two_layer(layers: &(Linear, Linear), x: &Tensor) -> candle_core::Result<Tensor> {
    layers.1.forward(&layers.0.forward(x)?.relu()?)
}

impl Mixer for QmixMixer {
    fn mix(&self, agent_qs: &Tensor, state: &Tensor, agents: Option<&Tensor>) -> candle_core::Result<Tensor> {
        let (batch, n_agents) = agent_qs.dims2()?;
        if self.n_agents.is_some_and(|n| n != n_agents) {
            return Err(candle_core::Error::Msg(format!(
                "this QMIX mixer is built for {} agents, not {n_agents}",
                self.n_agents.unwrap_or_default()
            )));
        }
        let qs = agent_qs.reshape((batch, 1, n_agents))?;
        let w1 = match &self.agents {
            None => two_layer(&self.hyper_w1, state)?,
            Some(agent_part) => {
                let agents = agents.ok_or_else(|| {
                    candle_core::Error::Msg(
                        "the agents form of QMIX's mixer needs each agent's features".into(),
                    )
                })?;
                let k = agent_part.weight().dim(1)?;
                let own = agent_part.forward(&agents.reshape((batch * n_agents, k))?)?;
                let shared = self.hyper_w1.0.forward(state)?;
                let hidden_len = shared.dim(1)?;
                let hidden = own
                    .reshape((batch, n_agents, hidden_len))?
                    .broadcast_add(&shared.reshape((batch, 1, hidden_len))?)?
                    .relu()?;
                self.hyper_w1.1.forward(&hidden.reshape((batch * n_agents, hidden_len))?)?
            }
        };
        let w1 = w1.abs()?.reshape((batch, n_agents, self.embed))?;
        let b1 = self.hyper_b1.forward(state)?.reshape((batch, 1, self.embed))?;
        let hidden = (qs.matmul(&w1)? + b1)?.elu(1.0)?;
        let w_final = two_layer(&self.hyper_w_final, state)?.abs()?.reshape((batch, self.embed, 1))?;
        let v = two_layer(&self.value, state)?.reshape((batch, 1, 1))?;
        (hidden.matmul(&w_final)? + v)?.reshape((batch, 1))
    }

    fn n_outputs(&self) -> usize {
        1
    }

    fn agent_input(&self) -> usize {
        self.agents.as_ref().map_or(0, |layer| layer.weight().dims()[1])
    }

    fn n_params(&self) -> usize {
        self.n_params
    }

    fn trainable_vars(&self) -> candle_core::Result<Vec<Var>> {
        let mut layers = vec![
            &self.hyper_w1.0,
            &self.hyper_w1.1,
            &self.hyper_b1,
            &self.hyper_w_final.0,
            &self.hyper_w_final.1,
            &self.value.0,
            &self.value.1,
        ];
        layers.extend(&self.agents);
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
        let mixed = VdnMixer.mix(&qs, &state, None).unwrap().to_vec2::<f32>().unwrap();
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
        let config = MixerConfig { embed: 8, hypernet_embed: 16, form: MixerForm::Slots };
        let shape = MixerShape { n_agents: 3, state_len: 10, agent_input: 0 };
        assert_eq!(mixer_params(MixerKind::Qmix, &config, shape), in_varmap);
    }

    #[test]
    fn the_agents_form_counts_its_parameters_and_takes_any_team() {
        let varmap = VarMap::new();
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1);
        let config = MixerConfig { embed: 8, hypernet_embed: 16, form: MixerForm::Agents };
        let shape = |n_agents| MixerShape { n_agents, state_len: 10, agent_input: 5 };
        let mixer =
            build(MixerKind::Qmix, &config, shape(3), &varmap, "mixer", &Device::Cpu, &mut rng).unwrap();
        let in_varmap: usize = varmap.all_vars().iter().map(|v| v.elem_count()).sum();
        assert_eq!(mixer.n_params(), in_varmap);
        let trainable: usize = mixer.trainable_vars().unwrap().iter().map(|v| v.elem_count()).sum();
        assert_eq!(trainable, in_varmap);
        // Neither the count nor the mixer depends on the team size.
        assert_eq!(mixer_params(MixerKind::Qmix, &config, shape(3)), in_varmap);
        assert_eq!(mixer_params(MixerKind::Qmix, &config, shape(12)), in_varmap);
        assert_eq!(mixer.agent_input(), 5);
        for n in [1usize, 3, 7] {
            let qs = Tensor::ones((2, n), candle_core::DType::F32, &Device::Cpu).unwrap();
            let state = Tensor::ones((2, 10), candle_core::DType::F32, &Device::Cpu).unwrap();
            let agents = Tensor::ones((2, n, 5), candle_core::DType::F32, &Device::Cpu).unwrap();
            assert_eq!(mixer.mix(&qs, &state, Some(&agents)).unwrap().dims(), [2, 1]);
        }
        let qs = Tensor::ones((2, 3), candle_core::DType::F32, &Device::Cpu).unwrap();
        let state = Tensor::ones((2, 10), candle_core::DType::F32, &Device::Cpu).unwrap();
        assert!(mixer.mix(&qs, &state, None).is_err(), "the agents form reads the agents' features");
    }

    #[test]
    fn the_slots_form_refuses_another_team_size() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1);
        let mixer = QmixMixer::init(3, 4, 8, 16, &VarMap::new(), "", &Device::Cpu, &mut rng).unwrap();
        let qs = Tensor::ones((1, 4), candle_core::DType::F32, &Device::Cpu).unwrap();
        let state = Tensor::ones((1, 4), candle_core::DType::F32, &Device::Cpu).unwrap();
        let err = mixer.mix(&qs, &state, None).unwrap_err().to_string();
        assert!(err.contains("built for 3 agents"), "{err}");
    }

    #[test]
    fn kinds_are_named_as_configs_spell_them() {
        assert_eq!("qmix".parse::<MixerKind>().unwrap(), MixerKind::Qmix);
        assert_eq!(MixerKind::None.to_string(), "none");
        assert!("qtran".parse::<MixerKind>().is_err());
    }
}
