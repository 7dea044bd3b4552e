//! `KanLinear`, one KAN layer, and `Kan`, a stack of them.

use candle_core::{D, DType, Device, Module, Tensor, Var};
use candle_nn::{VarBuilder, VarMap};
use rand::Rng;

use crate::basis::{LayerKnots, fused_features, reference_features};
use crate::fit::{curve_to_coeff, dense_bases, kaiming_uniform};
use crate::{KanConfig, KanError};

/// One Kolmogorov–Arnold layer with efficient-kan's parameterisation:
///
/// y = act(x)·W_bᵀ + B(x)·(W_s ⊙ scaler)ᵀ
///
/// computed as one matrix product of the fused features [act(x), B(x)] per
/// input with the fused weight [W_b, W_s ⊙ scaler].
///
/// Tensor names (under the builder's prefix): `base_weight` [out, in],
/// `spline_weight` [out, in, G+k], `spline_scaler` [out, in] (with the
/// standalone scaler), `grid` [in, G+2k+1] (stored, never trained).
#[derive(Debug, Clone)]
pub struct KanLinear {
    config: KanConfig,
    n_in: usize,
    n_out: usize,
    prefix: String,
    base_weight: Tensor,
    spline_weight: Tensor,
    spline_scaler: Option<Tensor>,
    grid: Tensor,
    /// The grid prepared for the fused op, rebuilt only when the grid changes.
    knots: LayerKnots,
}

impl KanLinear {
    /// Loads (or, from a [`VarMap`] already holding them, shares) the layer's
    /// tensors through `vb`.
    pub fn new(config: KanConfig, n_in: usize, n_out: usize, vb: VarBuilder) -> Result<Self, KanError> {
        config.validate()?;
        let base_weight = vb.get((n_out, n_in), "base_weight")?;
        let spline_weight = vb.get((n_out, n_in, config.n_bases()), "spline_weight")?;
        let spline_scaler =
            if config.standalone_scaler { Some(vb.get((n_out, n_in), "spline_scaler")?) } else { None };
        let grid = vb.get((n_in, config.n_knots()), "grid")?;
        let knots = LayerKnots::from_grid(&grid, config.spline_order)?;
        Ok(KanLinear {
            config,
            n_in,
            n_out,
            prefix: vb.prefix(),
            base_weight,
            spline_weight,
            spline_scaler,
            grid,
            knots,
        })
    }

    /// A freshly initialised layer whose variables are inserted into `varmap`
    /// under `prefix`, drawn from `rng` as efficient-kan does: Kaiming-uniform
    /// base weights (a = √5·scale_base), spline weights fitted by least squares
    /// to uniform noise of scale `scale_noise / G` at the grid points, and a
    /// Kaiming-uniform scaler (a = √5·scale_spline).
    #[allow(clippy::too_many_arguments)]
    pub fn init(
        config: KanConfig,
        n_in: usize,
        n_out: usize,
        varmap: &VarMap,
        prefix: &str,
        dtype: DType,
        device: &Device,
        rng: &mut impl Rng,
    ) -> Result<Self, KanError> {
        config.validate()?;
        let (g, k) = (config.grid_size, config.spline_order);
        let one = config.uniform_knots();
        let knots: Vec<f64> = (0..n_in).flat_map(|_| one.iter().copied()).collect();
        let base = kaiming_uniform(rng, n_out * n_in, n_in, 5f64.sqrt() * config.scale_base);
        // Samples at the G+1 grid points inside the range (grid.T[k:-k]).
        let xs: Vec<f64> = (0..=g).flat_map(|s| std::iter::repeat_n(one[k + s], n_in)).collect();
        let noise: Vec<f64> = (0..(g + 1) * n_in * n_out)
            .map(|_| (rng.random::<f64>() - 0.5) * config.scale_noise / g as f64)
            .collect();
        let scale = if config.standalone_scaler { 1.0 } else { config.scale_spline };
        let spline: Vec<f64> =
            curve_to_coeff(&xs, &noise, &knots, n_in, n_out, k)?.into_iter().map(|c| c * scale).collect();
        let mut tensors = vec![
            ("base_weight", Tensor::from_vec(base, (n_out, n_in), device)?),
            ("spline_weight", Tensor::from_vec(spline, (n_out, n_in, config.n_bases()), device)?),
            ("grid", Tensor::from_vec(knots, (n_in, config.n_knots()), device)?),
        ];
        if config.standalone_scaler {
            let scaler = kaiming_uniform(rng, n_out * n_in, n_in, 5f64.sqrt() * config.scale_spline);
            tensors.push(("spline_scaler", Tensor::from_vec(scaler, (n_out, n_in), device)?));
        }
        {
            let mut data =
                varmap.data().lock().map_err(|_| KanError::Config("var map lock poisoned".into()))?;
            for (name, t) in tensors {
                let path = if prefix.is_empty() { name.to_string() } else { format!("{prefix}.{name}") };
                data.insert(path, Var::from_tensor(&t.to_dtype(dtype)?)?);
            }
        }
        let vb = VarBuilder::from_varmap(varmap, dtype, device);
        let vb = if prefix.is_empty() { vb } else { vb.pp(prefix) };
        KanLinear::new(config, n_in, n_out, vb)
    }

    pub fn config(&self) -> &KanConfig {
        &self.config
    }

    pub fn n_in(&self) -> usize {
        self.n_in
    }

    pub fn n_out(&self) -> usize {
        self.n_out
    }

    pub fn base_weight(&self) -> &Tensor {
        &self.base_weight
    }

    pub fn spline_weight(&self) -> &Tensor {
        &self.spline_weight
    }

    pub fn spline_scaler(&self) -> Option<&Tensor> {
        self.spline_scaler.as_ref()
    }

    pub fn grid(&self) -> &Tensor {
        &self.grid
    }

    /// Trained parameters: base and spline weights and the scaler.
    pub fn n_params(&self) -> usize {
        let scaler = if self.config.standalone_scaler { self.n_out * self.n_in } else { 0 };
        self.n_out * self.n_in * (1 + self.config.n_bases()) + scaler
    }

    /// W_s ⊙ scaler, [out, in, G+k].
    pub fn scaled_spline_weight(&self) -> candle_core::Result<Tensor> {
        match &self.spline_scaler {
            Some(scaler) => self.spline_weight.broadcast_mul(&scaler.unsqueeze(2)?),
            None => Ok(self.spline_weight.clone()),
        }
    }

    /// [W_b | W_s ⊙ scaler] per input, as the [in·(G+k+1), out] right operand.
    fn fused_weight(&self) -> candle_core::Result<Tensor> {
        let w = Tensor::cat(&[self.base_weight.unsqueeze(2)?, self.scaled_spline_weight()?], 2)?;
        w.reshape((self.n_out, self.n_in * self.config.n_features()))?.t()?.contiguous()
    }

    fn as_rows(&self, x: &Tensor) -> candle_core::Result<(Tensor, Vec<usize>)> {
        let dims = x.dims().to_vec();
        match dims.last() {
            Some(&n) if n == self.n_in => {}
            _ => candle_core::bail!("KanLinear: expected last dimension {}, got shape {dims:?}", self.n_in),
        }
        let rows = dims[..dims.len() - 1].iter().product::<usize>();
        Ok((x.reshape((rows, self.n_in))?, dims))
    }

    fn finish(&self, features: Tensor, dims: &[usize]) -> candle_core::Result<Tensor> {
        let rows = features.dim(0)?;
        let flat = features.reshape((rows, self.n_in * self.config.n_features()))?;
        let y = flat.matmul(&self.fused_weight()?)?;
        let mut out_dims = dims[..dims.len() - 1].to_vec();
        out_dims.push(self.n_out);
        y.reshape(out_dims)
    }

    /// The same output through the plain tensor-op bases (the reference).
    pub fn forward_reference(&self, x: &Tensor) -> candle_core::Result<Tensor> {
        let (rows, dims) = self.as_rows(x)?;
        let grid = self.grid.to_dtype(rows.dtype())?;
        let features =
            reference_features(&rows, &grid, self.config.spline_order, self.config.base_activation)?;
        self.finish(features, &dims)
    }

    /// L1 of the spline weights plus the entropy of their distribution over
    /// edges (efficient-kan's `regularization_loss`). The entropy uses
    /// p·ln(p + 1e-30) and the L1 total is guarded, so it is never NaN, even
    /// for all-zero weights.
    pub fn regularization_loss(
        &self,
        activation_weight: f64,
        entropy_weight: f64,
    ) -> candle_core::Result<Tensor> {
        let l1 = self.spline_weight.abs()?.mean(D::Minus1)?;
        let total = l1.sum_all()?;
        let p = l1.broadcast_div(&(&total + 1e-30)?)?;
        let entropy = (p.clone() * (p + 1e-30)?.log()?)?.sum_all()?.neg()?;
        (total * activation_weight)? + (entropy * entropy_weight)?
    }

    /// Moves the grid to the data in `x` ([batch, in]) and refits the spline
    /// so the layer computes (nearly) the same function: knots at quantiles of
    /// each input, mixed with uniform knots by `grid_eps`, extended by k knots
    /// each side; the *unscaled* spline W_s is refitted (the scaler is kept), so
    /// the scaler is applied once, not twice as in efficient-kan.
    ///
    /// When `varmap` holds this layer's variables they are updated in place,
    /// so an optimiser over them keeps training the refitted weights.
    pub fn update_grid(&mut self, x: &Tensor, margin: f64, varmap: Option<&VarMap>) -> Result<(), KanError> {
        let (rows, _) = self.as_rows(x)?;
        let batch = rows.dim(0)?;
        if batch == 0 {
            return Err(KanError::Config("update_grid needs at least one sample".into()));
        }
        let (g, k, n_in, n_out) = (self.config.grid_size, self.config.spline_order, self.n_in, self.n_out);
        let nb = self.config.n_bases();
        let xs: Vec<f64> = rows.to_dtype(DType::F64)?.flatten_all()?.to_vec1()?;
        let weights: Vec<f64> = self.spline_weight.to_dtype(DType::F64)?.flatten_all()?.to_vec1()?;
        let n_knots = self.config.n_knots();

        // The unscaled spline output of every sample, input and output.
        let mut spline_out = vec![0.0; batch * n_in * n_out];
        let mut bases = vec![0.0; nb];
        for s in 0..batch {
            for i in 0..n_in {
                dense_bases(xs[s * n_in + i], self.knots.input(i), k, nb, &mut bases);
                for o in 0..n_out {
                    let w = &weights[(o * n_in + i) * nb..(o * n_in + i + 1) * nb];
                    spline_out[(s * n_in + i) * n_out + o] = w.iter().zip(&bases).map(|(a, b)| a * b).sum();
                }
            }
        }

        let mut knots = vec![0.0; n_in * n_knots];
        let eps = self.config.grid_eps;
        for i in 0..n_in {
            let mut column: Vec<f64> = (0..batch).map(|s| xs[s * n_in + i]).collect();
            column.sort_by(|a, b| a.total_cmp(b));
            let (lo, hi) = (column[0], column[batch - 1]);
            let step = (hi - lo + 2.0 * margin) / g as f64;
            let row = &mut knots[i * n_knots..(i + 1) * n_knots];
            for j in 0..=g {
                let adaptive = column[((batch - 1) as f64 * j as f64 / g as f64).round() as usize];
                let uniform = lo - margin + j as f64 * step;
                row[k + j] = eps * uniform + (1.0 - eps) * adaptive;
            }
            for j in 1..=k {
                row[k - j] = row[k] - step * j as f64;
                row[k + g + j] = row[k + g] + step * j as f64;
            }
        }
        let coeff = curve_to_coeff(&xs, &spline_out, &knots, n_in, n_out, k)?;
        let device = self.spline_weight.device().clone();
        let dtype = self.spline_weight.dtype();
        let spline = Tensor::from_vec(coeff, (n_out, n_in, nb), &device)?.to_dtype(dtype)?;
        let grid = Tensor::from_vec(knots, (n_in, n_knots), &device)?.to_dtype(self.grid.dtype())?;
        match varmap {
            Some(varmap) => {
                let path = |name: &str| {
                    if self.prefix.is_empty() { name.to_string() } else { format!("{}.{name}", self.prefix) }
                };
                let mut varmap = varmap.clone();
                varmap.set_one(path("spline_weight"), &spline)?;
                varmap.set_one(path("grid"), &grid)?;
            }
            None => {
                self.spline_weight = spline;
                self.grid = grid;
            }
        }
        self.knots = LayerKnots::from_grid(&self.grid, k)?;
        Ok(())
    }
}

/// A [`KanLinear`] frozen for inference: the fused weight is built once, so a
/// forward pass is the feature op and one matrix product. Take a new snapshot
/// after the weights change (say, after each optimiser step of a learner that
/// acts between updates); building it costs what one training forward spends
/// on the weight.
#[derive(Debug, Clone)]
pub struct KanLinearSnapshot {
    config: KanConfig,
    n_in: usize,
    n_out: usize,
    knots: LayerKnots,
    fused_weight: Tensor,
}

impl KanLinear {
    /// The layer's current weights, detached and fused for fast inference.
    pub fn snapshot(&self) -> candle_core::Result<KanLinearSnapshot> {
        Ok(KanLinearSnapshot {
            config: self.config,
            n_in: self.n_in,
            n_out: self.n_out,
            knots: self.knots.clone(),
            fused_weight: self.fused_weight()?.detach(),
        })
    }
}

impl Module for KanLinearSnapshot {
    fn forward(&self, x: &Tensor) -> candle_core::Result<Tensor> {
        let dims = x.dims().to_vec();
        match dims.last() {
            Some(&n) if n == self.n_in => {}
            _ => candle_core::bail!("KanLinear: expected last dimension {}, got shape {dims:?}", self.n_in),
        }
        let rows = dims[..dims.len() - 1].iter().product::<usize>();
        let x = x.reshape((rows, self.n_in))?.contiguous()?.detach();
        let op =
            crate::basis::KanFeatures { knots: self.knots.clone(), activation: self.config.base_activation };
        let features = x.apply_op1_no_bwd(&op)?;
        let y = features.reshape((rows, self.n_in * self.config.n_features()))?.matmul(&self.fused_weight)?;
        let mut out_dims = dims[..dims.len() - 1].to_vec();
        out_dims.push(self.n_out);
        y.reshape(out_dims)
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

impl Module for KanLinear {
    fn forward(&self, x: &Tensor) -> candle_core::Result<Tensor> {
        let (rows, dims) = self.as_rows(x)?;
        let features = fused_features(&rows, &self.knots, self.config.base_activation)?;
        self.finish(features, &dims)
    }
}

/// A stack of [`KanLinear`] layers, `widths[0] → widths[1] → …`, named
/// `layers.{i}` under the builder's prefix.
#[derive(Debug, Clone)]
pub struct Kan {
    layers: Vec<KanLinear>,
}

impl Kan {
    pub fn new(config: KanConfig, widths: &[usize], vb: VarBuilder) -> Result<Self, KanError> {
        if widths.len() < 2 {
            return Err(KanError::Widths(widths.len()));
        }
        let layers = widths
            .windows(2)
            .enumerate()
            .map(|(i, w)| KanLinear::new(config, w[0], w[1], vb.pp(format!("layers.{i}"))))
            .collect::<Result<_, _>>()?;
        Ok(Kan { layers })
    }

    /// A freshly initialised stack in `varmap` (see [`KanLinear::init`]);
    /// layers draw from `rng` in order.
    pub fn init(
        config: KanConfig,
        widths: &[usize],
        varmap: &VarMap,
        prefix: &str,
        dtype: DType,
        device: &Device,
        rng: &mut impl Rng,
    ) -> Result<Self, KanError> {
        if widths.len() < 2 {
            return Err(KanError::Widths(widths.len()));
        }
        let layers = widths
            .windows(2)
            .enumerate()
            .map(|(i, w)| {
                let name =
                    if prefix.is_empty() { format!("layers.{i}") } else { format!("{prefix}.layers.{i}") };
                KanLinear::init(config, w[0], w[1], varmap, &name, dtype, device, rng)
            })
            .collect::<Result<_, _>>()?;
        Ok(Kan { layers })
    }

    pub fn layers(&self) -> &[KanLinear] {
        &self.layers
    }

    /// The current weights frozen for fast inference (see [`KanLinearSnapshot`]).
    pub fn snapshot(&self) -> candle_core::Result<KanSnapshot> {
        Ok(KanSnapshot { layers: self.layers.iter().map(KanLinear::snapshot).collect::<Result<_, _>>()? })
    }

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

    /// Updates every layer's grid on the activations `x` reaches it with.
    pub fn update_grid(&mut self, x: &Tensor, margin: f64, varmap: Option<&VarMap>) -> Result<(), KanError> {
        let mut x = x.clone();
        for layer in &mut self.layers {
            layer.update_grid(&x, margin, varmap)?;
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
