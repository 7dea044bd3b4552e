//! [`Kan`], a stack of layers, its one-file format, and [`KanSnapshot`].

use std::collections::HashMap;
use std::path::Path;

use candle_core::{DType, Device, Module, Tensor, Var};
use candle_nn::VarBuilder;
use rand::Rng;
use serde::{Deserialize, Serialize};

use crate::config::check_build;
use crate::{KanConfig, KanError, KanLinear, KanLinearSnapshot};

/// The name of the tensor in a [`Kan::save`] file that holds the config and
/// widths (UTF-8 JSON bytes), beside `layers.{i}.*`.
pub const META_TENSOR: &str = "kan_layer.meta";

/// What [`META_TENSOR`] holds.
#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct Meta {
    format: u32,
    config: KanConfig,
    widths: Vec<usize>,
}

const FORMAT: u32 = 1;

/// A stack of [`KanLinear`] layers, `widths[0] → widths[1] → …`, named
/// `layers.{i}` under the builder's prefix.
#[derive(Debug, Clone)]
pub struct Kan {
    config: KanConfig,
    widths: Vec<usize>,
    layers: Vec<KanLinear>,
}

impl Kan {
    /// The network whose tensors `vb` holds (see [`KanLinear::new`]).
    pub fn new(config: &KanConfig, widths: &[usize], vb: VarBuilder) -> Result<Self, KanError> {
        check_build(config, widths, vb.dtype(), vb.device())?;
        let layers = widths
            .windows(2)
            .enumerate()
            .map(|(i, w)| KanLinear::new(config, w[0], w[1], vb.pp(format!("layers.{i}"))))
            .collect::<Result<_, _>>()?;
        Ok(Kan { config: *config, widths: widths.to_vec(), layers })
    }

    /// A freshly initialised network (see [`KanLinear::init`]); layers draw
    /// from `rng` in order.
    pub fn init(
        config: &KanConfig,
        widths: &[usize],
        vb: VarBuilder,
        rng: &mut impl Rng,
    ) -> Result<Self, KanError> {
        check_build(config, widths, vb.dtype(), vb.device())?;
        let layers = widths
            .windows(2)
            .enumerate()
            .map(|(i, w)| KanLinear::init(config, w[0], w[1], vb.pp(format!("layers.{i}")), rng))
            .collect::<Result<_, _>>()?;
        Ok(Kan { config: *config, widths: widths.to_vec(), layers })
    }

    /// Writes the config, the widths and every tensor (grids included) to one
    /// safetensors file, from which [`Kan::load`] rebuilds the network.
    pub fn save(&self, path: impl AsRef<Path>) -> Result<(), KanError> {
        let path = path.as_ref();
        let meta = Meta { format: FORMAT, config: self.config, widths: self.widths.clone() };
        let json = serde_json::to_vec(&meta)
            .map_err(|e| KanError::File { path: path.into(), message: e.to_string() })?;
        let mut tensors = self.tensors();
        let n = json.len();
        tensors.insert(META_TENSOR.into(), Tensor::from_vec(json, n, &Device::Cpu)?);
        let file_error = |message: String| KanError::File { path: path.into(), message };
        // safetensors writes through a private temporary file (mode 0600)
        // renamed over `path`; the file keeps the mode it has, or the one a
        // new file gets under the user's umask.
        let mode = std::fs::OpenOptions::new()
            .create(true)
            .append(true)
            .open(path)
            .and_then(|file| file.metadata())
            .map_err(|e| file_error(e.to_string()))?
            .permissions();
        candle_core::safetensors::save(&tensors, path).map_err(|e| file_error(e.to_string()))?;
        std::fs::set_permissions(path, mode).map_err(|e| file_error(e.to_string()))
    }

    /// The network a [`Kan::save`] file holds, on `device`, with variables of
    /// its own (train them through [`trainable_vars`](Self::trainable_vars)).
    pub fn load(path: impl AsRef<Path>, device: &Device) -> Result<Self, KanError> {
        let path = path.as_ref();
        let file_error = |message: String| KanError::File { path: path.into(), message };
        let mut tensors =
            candle_core::safetensors::load(path, device).map_err(|e| file_error(e.to_string()))?;
        let meta = tensors.remove(META_TENSOR).ok_or_else(|| {
            file_error(format!("no `{META_TENSOR}` tensor: not written by Kan::save (load its tensors through a VarBuilder and Kan::new instead)"))
        })?;
        let bytes: Vec<u8> = meta.to_dtype(DType::U8)?.flatten_all()?.to_vec1()?;
        let meta: Meta =
            serde_json::from_slice(&bytes).map_err(|e| file_error(format!("`{META_TENSOR}`: {e}")))?;
        if meta.format != FORMAT {
            return Err(file_error(format!("format {} is not the supported {FORMAT}", meta.format)));
        }
        let dtype = tensors
            .get("layers.0.base_weight")
            .map(Tensor::dtype)
            .ok_or_else(|| file_error("no `layers.0.base_weight` tensor".into()))?;
        Kan::new(&meta.config, &meta.widths, VarBuilder::from_tensors(tensors, dtype, device))
            .map_err(|e| file_error(e.to_string()))
    }

    /// Every tensor by its name under the network (`layers.{i}.base_weight`, …).
    pub fn tensors(&self) -> HashMap<String, Tensor> {
        self.layers
            .iter()
            .enumerate()
            .flat_map(|(i, layer)| {
                layer.named_tensors().into_iter().map(move |(name, t)| (format!("layers.{i}.{name}"), t))
            })
            .collect()
    }

    /// The shared hyper-parameters.
    pub fn config(&self) -> &KanConfig {
        &self.config
    }

    /// Widths from input to output.
    pub fn widths(&self) -> &[usize] {
        &self.widths
    }

    /// The layers in order.
    pub fn layers(&self) -> &[KanLinear] {
        &self.layers
    }

    /// The variables an optimiser trains (no grids), layer by layer.
    pub fn trainable_vars(&self) -> Vec<Var> {
        self.layers.iter().flat_map(KanLinear::trainable_vars).collect()
    }

    /// The current weights frozen for fast inference (see [`KanLinearSnapshot`]).
    pub fn snapshot(&self) -> candle_core::Result<KanSnapshot> {
        Ok(KanSnapshot { layers: self.layers.iter().map(KanLinear::snapshot).collect::<Result<_, _>>()? })
    }

    /// Trained parameters of every layer.
    pub fn n_params(&self) -> usize {
        self.layers.iter().map(KanLinear::n_params).sum()
    }

    /// Σ of the layers' regularisation losses.
    pub fn regularization_loss(
        &self,
        activation_weight: f64,
        entropy_weight: f64,
    ) -> candle_core::Result<Tensor> {
        let mut total = self.layers[0].regularization_loss(activation_weight, entropy_weight)?;
        for layer in &self.layers[1..] {
            total = (total + layer.regularization_loss(activation_weight, entropy_weight)?)?;
        }
        Ok(total)
    }

    /// Updates every layer's grid on the activations `x` reaches it with
    /// (see [`KanLinear::update_grid`]).
    pub fn update_grid(&self, x: &Tensor, margin: f64) -> Result<(), KanError> {
        let mut x = x.clone();
        for layer in &self.layers {
            layer.update_grid(&x, margin)?;
            x = layer.forward(&x)?;
        }
        Ok(())
    }
}

impl Module for Kan {
    fn forward(&self, x: &Tensor) -> candle_core::Result<Tensor> {
        chain(&self.layers, x)
    }
}

/// A [`Kan`] frozen for inference; see [`KanLinearSnapshot`].
#[derive(Debug, Clone)]
pub struct KanSnapshot {
    layers: Vec<KanLinearSnapshot>,
}

impl Module for KanSnapshot {
    fn forward(&self, x: &Tensor) -> candle_core::Result<Tensor> {
        chain(&self.layers, x)
    }
}

/// `x` through `layers` in order.
fn chain<M: Module>(layers: &[M], x: &Tensor) -> candle_core::Result<Tensor> {
    let mut x = x.clone();
    for layer in layers {
        x = layer.forward(&x)?;
    }
    Ok(x)
}
