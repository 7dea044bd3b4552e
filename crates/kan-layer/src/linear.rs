//! [`KanLinear`], one KAN layer, and its inference-only [`KanLinearSnapshot`].

use std::sync::Mutex;

use candle_core::{D, DType, Module, Tensor, Var};
use candle_nn::{Init, VarBuilder};
use rand::Rng;

use crate::bases::LayerKnots;
use crate::config::check_build;
use crate::features::{KanFeatures, fused_features, reference_features};
use crate::fit::{curve_to_coeff, dense_bases, kaiming_uniform};
use crate::kernel::KanKernel;
use crate::product::{KanProduct, forward_split, with_scratch};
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
///
/// The layer holds its four tensors as [`Var`]s. Built from a
/// [`VarBuilder`] over a [`candle_nn::VarMap`], they are the map's own
/// variables, so an optimiser over `varmap.all_vars()` trains them and
/// `varmap.load` replaces them; [`update_grid`](Self::update_grid) sets
/// them in place. However the grid gets its values, the forward pass uses
/// the grid that is in the tensor: the knot table derived from it is
/// rebuilt whenever the tensor's contents differ from what it was built
/// from.
#[derive(Debug)]
pub struct KanLinear {
    config: KanConfig,
    n_in: usize,
    n_out: usize,
    base_weight: Var,
    spline_weight: Var,
    spline_scaler: Option<Var>,
    grid: Var,
    /// The grid prepared for the fused op, checked against `grid` on use.
    knots: Mutex<Option<LayerKnots>>,
}

impl Clone for KanLinear {
    /// A second handle to the same variables (as cloning a candle `Linear`
    /// shares its tensors).
    fn clone(&self) -> Self {
        let knots = self.knots.lock().map(|k| k.clone()).unwrap_or(None);
        KanLinear {
            config: self.config,
            n_in: self.n_in,
            n_out: self.n_out,
            base_weight: self.base_weight.clone(),
            spline_weight: self.spline_weight.clone(),
            spline_scaler: self.spline_scaler.clone(),
            grid: self.grid.clone(),
            knots: Mutex::new(knots),
        }
    }
}

/// Where a constructor's variables come from: shape and name to variable.
type VarSource<'a> = dyn Fn(Vec<usize>, &str) -> Result<Var, KanError> + 'a;

impl KanLinear {
    /// The layer whose tensors `vb` holds (a VarMap, safetensors, tensors
    /// in memory): candle's usual loading route.
    pub fn new(config: &KanConfig, n_in: usize, n_out: usize, vb: VarBuilder) -> Result<Self, KanError> {
        check_build(config, &[n_in, n_out], vb.dtype(), vb.device())?;
        let get = |shape: Vec<usize>, name: &str| -> Result<Var, KanError> {
            let tensor = vb.get(shape, name)?;
            if tensor.dtype() != vb.dtype() {
                return Err(KanError::UnsupportedDtype(tensor.dtype()));
            }
            Ok(Var::from_tensor(&tensor)?)
        };
        KanLinear::from_vars(config, n_in, n_out, &get)
    }

    /// A freshly initialised layer, drawn from `rng` as efficient-kan does:
    /// Kaiming-uniform base weights (a = √5·scale_base), spline weights
    /// fitted by least squares to uniform noise of scale `scale_noise / G`
    /// at the grid points, a Kaiming-uniform scaler (a = √5·scale_spline),
    /// and uniform knots over `grid_range`.
    ///
    /// Over a `VarBuilder` of a [`candle_nn::VarMap`] the variables are
    /// created in (or overwritten in) the map under the builder's prefix;
    /// over any other builder the layer keeps them to itself (reach them
    /// with [`trainable_vars`](Self::trainable_vars)). The same seed gives
    /// the same layer: candle's own generator is never used.
    pub fn init(
        config: &KanConfig,
        n_in: usize,
        n_out: usize,
        vb: VarBuilder,
        rng: &mut impl Rng,
    ) -> Result<Self, KanError> {
        check_build(config, &[n_in, n_out], vb.dtype(), vb.device())?;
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
        let scaler = config
            .standalone_scaler
            .then(|| kaiming_uniform(rng, n_out * n_in, n_in, 5f64.sqrt() * config.scale_spline));
        let device = vb.device().clone();
        let mut drawn = vec![
            ("base_weight", Tensor::from_vec(base, (n_out, n_in), &device)?),
            ("spline_weight", Tensor::from_vec(spline, (n_out, n_in, config.n_bases()), &device)?),
            ("grid", Tensor::from_vec(knots, (n_in, config.n_knots()), &device)?),
        ];
        if let Some(scaler) = scaler {
            drawn.push(("spline_scaler", Tensor::from_vec(scaler, (n_out, n_in), &device)?));
        }
        let get = |shape: Vec<usize>, name: &str| -> Result<Var, KanError> {
            let value = drawn
                .iter()
                .find(|(n, _)| *n == name)
                .map(|(_, t)| t.to_dtype(vb.dtype()))
                .ok_or_else(|| KanError::Config(format!("no initial value for `{name}`")))??;
            let var = Var::from_tensor(&vb.get_with_hints(shape, name, Init::Const(0.0))?)?;
            var.set(&value)?;
            Ok(var)
        };
        KanLinear::from_vars(config, n_in, n_out, &get)
    }

    fn from_vars(
        config: &KanConfig,
        n_in: usize,
        n_out: usize,
        get: &VarSource<'_>,
    ) -> Result<Self, KanError> {
        let base_weight = get(vec![n_out, n_in], "base_weight")?;
        let spline_weight = get(vec![n_out, n_in, config.n_bases()], "spline_weight")?;
        let grid = get(vec![n_in, config.n_knots()], "grid")?;
        let spline_scaler =
            if config.standalone_scaler { Some(get(vec![n_out, n_in], "spline_scaler")?) } else { None };
        Ok(KanLinear {
            config: *config,
            n_in,
            n_out,
            base_weight,
            spline_weight,
            spline_scaler,
            grid,
            knots: Mutex::new(None),
        })
    }

    /// The layer's hyper-parameters.
    pub fn config(&self) -> &KanConfig {
        &self.config
    }

    /// Input width.
    pub fn n_in(&self) -> usize {
        self.n_in
    }

    /// Output width.
    pub fn n_out(&self) -> usize {
        self.n_out
    }

    /// W_b, [out, in].
    pub fn base_weight(&self) -> &Tensor {
        self.base_weight.as_tensor()
    }

    /// W_s, [out, in, G+k] (unscaled).
    pub fn spline_weight(&self) -> &Tensor {
        self.spline_weight.as_tensor()
    }

    /// The standalone scaler, [out, in], if the config has one.
    pub fn spline_scaler(&self) -> Option<&Tensor> {
        self.spline_scaler.as_ref().map(Var::as_tensor)
    }

    /// The knots of every input, [in, G+2k+1].
    pub fn grid(&self) -> &Tensor {
        self.grid.as_tensor()
    }

    /// The variables an optimiser trains: base and spline weights and the
    /// scaler; never the grid, which only [`update_grid`](Self::update_grid) moves.
    pub fn trainable_vars(&self) -> Vec<Var> {
        let mut vars = vec![self.base_weight.clone(), self.spline_weight.clone()];
        vars.extend(self.spline_scaler.clone());
        vars
    }

    /// Every tensor of the layer by its name (`base_weight`,
    /// `spline_weight`, `spline_scaler`, `grid`), as a file stores them.
    pub fn named_tensors(&self) -> Vec<(&'static str, Tensor)> {
        let mut tensors = vec![
            ("base_weight", self.base_weight.as_tensor().clone()),
            ("spline_weight", self.spline_weight.as_tensor().clone()),
            ("grid", self.grid.as_tensor().clone()),
        ];
        if let Some(scaler) = &self.spline_scaler {
            tensors.push(("spline_scaler", scaler.as_tensor().clone()));
        }
        tensors
    }

    /// Trained parameters: base and spline weights and the scaler.
    pub fn n_params(&self) -> usize {
        self.config.layer_params(self.n_in, self.n_out)
    }

    /// W_s ⊙ scaler, [out, in, G+k].
    pub fn scaled_spline_weight(&self) -> candle_core::Result<Tensor> {
        match &self.spline_scaler {
            Some(scaler) => self.spline_weight.broadcast_mul(&scaler.unsqueeze(2)?),
            None => Ok(self.spline_weight.as_tensor().clone()),
        }
    }

    /// [W_b | W_s ⊙ scaler] per input, as the [in·(G+k+1), out] right operand.
    fn fused_weight(&self) -> candle_core::Result<Tensor> {
        let w = Tensor::cat(&[self.base_weight.unsqueeze(2)?, self.scaled_spline_weight()?], 2)?;
        w.reshape((self.n_out, self.n_in * self.config.n_features()))?.t()?.contiguous()
    }

    /// The knot table of the grid as it is now, rebuilt if the grid
    /// variable's contents changed since it was last built.
    pub(crate) fn knots(&self) -> candle_core::Result<LayerKnots> {
        let mut cached =
            self.knots.lock().map_err(|_| candle_core::Error::msg("kan-layer: knot cache lock poisoned"))?;
        if let Some(knots) = cached.as_ref().filter(|k| k.describes(self.grid.as_tensor())) {
            return Ok(knots.clone());
        }
        let knots = LayerKnots::from_grid(self.grid.as_tensor(), self.config.spline_order)?;
        *cached = Some(knots.clone());
        Ok(knots)
    }

    fn as_rows(&self, x: &Tensor) -> Result<(Tensor, Vec<usize>), KanError> {
        let dims = x.dims().to_vec();
        match dims.last() {
            Some(&n) if n == self.n_in => {}
            _ => return Err(KanError::InputShape { expected: self.n_in, found: dims }),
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
    /// The grid and spline variables are set in place, so every other handle
    /// to them (the `VarMap` the layer was built from, an optimiser) sees the
    /// refitted values and keeps training them. A sample holding NaN or an
    /// infinity is refused before anything changes.
    pub fn update_grid(&self, x: &Tensor, margin: f64) -> Result<(), KanError> {
        let (rows, _) = self.as_rows(x)?;
        let batch = rows.dim(0)?;
        if batch == 0 {
            return Err(KanError::Config("update_grid needs at least one sample".into()));
        }
        if !margin.is_finite() || margin < 0.0 {
            return Err(KanError::Config(format!(
                "update_grid: margin must be finite and ≥ 0, got {margin}"
            )));
        }
        let (g, k, n_in, n_out) = (self.config.grid_size, self.config.spline_order, self.n_in, self.n_out);
        let nb = self.config.n_bases();
        let xs: Vec<f64> = rows.to_dtype(DType::F64)?.flatten_all()?.to_vec1()?;
        if let Some(at) = xs.iter().position(|v| !v.is_finite()) {
            return Err(KanError::NonFinite { sample: at / n_in, input: at % n_in, value: xs[at] });
        }
        let weights: Vec<f64> = self.spline_weight.to_dtype(DType::F64)?.flatten_all()?.to_vec1()?;
        let n_knots = self.config.n_knots();
        let current = self.knots()?;

        // The unscaled spline output of every sample, input and output.
        let mut spline_out = vec![0.0; batch * n_in * n_out];
        let mut bases = vec![0.0; nb];
        for s in 0..batch {
            for i in 0..n_in {
                dense_bases(xs[s * n_in + i], current.input(i), k, nb, &mut bases);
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
        let spline =
            Tensor::from_vec(coeff, (n_out, n_in, nb), &device)?.to_dtype(self.spline_weight.dtype())?;
        let grid = Tensor::from_vec(knots, (n_in, n_knots), &device)?.to_dtype(self.grid.dtype())?;
        self.spline_weight.set(&spline)?;
        self.grid.set(&grid)?;
        Ok(())
    }

    /// The slice kernels of this layer with its grid as it is now (for
    /// callers that keep the weights in their own buffers).
    pub fn kernel(&self) -> candle_core::Result<KanKernel> {
        Ok(KanKernel::from_knots(self.knots()?, self.config.base_activation, self.n_out))
    }

    /// The layer's current weights, detached and fused for fast inference.
    pub fn snapshot(&self) -> candle_core::Result<KanLinearSnapshot> {
        let fused_weight = self.fused_weight()?.detach();
        let fused_f32 = match fused_weight.dtype() {
            DType::F32 => {
                let kernel = self.kernel()?;
                let base = self.base_weight.flatten_all()?.to_vec1::<f32>()?;
                let scaled = self.scaled_spline_weight()?.flatten_all()?.to_vec1::<f32>()?;
                let mut fused = vec![0f32; kernel.fused_len()];
                kernel.fuse(&base, &scaled, None, &mut fused);
                Some(fused.into())
            }
            _ => None,
        };
        Ok(KanLinearSnapshot {
            config: self.config,
            n_in: self.n_in,
            n_out: self.n_out,
            knots: self.knots()?,
            fused_weight,
            fused_f32,
        })
    }
}

impl Module for KanLinear {
    fn forward(&self, x: &Tensor) -> candle_core::Result<Tensor> {
        let (rows, dims) = self.as_rows(x)?;
        if rows.dtype() == DType::F32 && self.base_weight.dtype() == DType::F32 {
            // The f32 layer is one op over the slice kernels (forward and backward).
            let op = KanProduct { kernel: self.kernel()? };
            let rows = rows.contiguous()?;
            let y = rows.apply_op3(
                self.base_weight.as_tensor(),
                &self.scaled_spline_weight()?.contiguous()?,
                op,
            )?;
            let mut out_dims = dims[..dims.len() - 1].to_vec();
            out_dims.push(self.n_out);
            return y.reshape(out_dims);
        }
        let features = fused_features(&rows, &self.knots()?, self.config.base_activation)?;
        self.finish(features, &dims)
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
    /// The fused weight's elements, for the f32 slice kernels.
    fused_f32: Option<std::sync::Arc<[f32]>>,
}

impl KanLinearSnapshot {
    /// y (`rows × out`) of x (`rows × in`), on the calling thread.
    pub fn forward_slice(&self, x: &[f32], y: &mut [f32]) -> candle_core::Result<()> {
        let Some(fused) = &self.fused_f32 else {
            candle_core::bail!("kan-layer: forward_slice needs an f32 layer")
        };
        if !x.len().is_multiple_of(self.n_in) || y.len() != x.len() / self.n_in * self.n_out {
            candle_core::bail!(
                "kan-layer: forward_slice got {} inputs and {} outputs for a {} → {} layer",
                x.len(),
                y.len(),
                self.n_in,
                self.n_out
            )
        }
        let kernel = KanKernel::from_knots(self.knots.clone(), self.config.base_activation, self.n_out);
        with_scratch(|s| kernel.forward(x, fused, y, s));
        Ok(())
    }

    /// Input width.
    pub fn n_in(&self) -> usize {
        self.n_in
    }

    /// Output width.
    pub fn n_out(&self) -> usize {
        self.n_out
    }
}

impl Module for KanLinearSnapshot {
    fn forward(&self, x: &Tensor) -> candle_core::Result<Tensor> {
        let dims = x.dims().to_vec();
        match dims.last() {
            Some(&n) if n == self.n_in => {}
            _ => return Err(KanError::InputShape { expected: self.n_in, found: dims }.into()),
        }
        let rows = dims[..dims.len() - 1].iter().product::<usize>();
        let x = x.reshape((rows, self.n_in))?.contiguous()?.detach();
        if x.dtype() == DType::F32
            && let Some(fused) = &self.fused_f32
        {
            let xs = x.flatten_all()?.to_vec1::<f32>()?;
            let mut y = vec![0f32; rows * self.n_out];
            // Rows split over rayon's threads, as the training forward's are
            // (`forward_slice` stays on the caller's).
            let kernel = KanKernel::from_knots(self.knots.clone(), self.config.base_activation, self.n_out);
            forward_split(&kernel, &xs, fused, &mut y);
            let mut out_dims = dims[..dims.len() - 1].to_vec();
            out_dims.push(self.n_out);
            return Tensor::from_vec(y, out_dims, x.device());
        }
        let op = KanFeatures { knots: self.knots.clone(), activation: self.config.base_activation };
        let features = x.apply_op1_no_bwd(&op)?;
        let y = features.reshape((rows, self.n_in * self.config.n_features()))?.matmul(&self.fused_weight)?;
        let mut out_dims = dims[..dims.len() - 1].to_vec();
        out_dims.push(self.n_out);
        y.reshape(out_dims)
    }
}
