//! B-spline bases: a scalar evaluator of the k+1 nonzero bases, the fused
//! candle op built on it, and the plain tensor-op version it is tested against.

use std::sync::Arc;

use candle_core::backend::BackendStorage;
use candle_core::{CpuStorage, CustomOp1, Layout, Result, Shape, Tensor};

use crate::BaseActivation;

/// Largest supported spline order + 1 (the number of nonzero bases).
pub(crate) const MAX_NONZERO: usize = 11;

/// The nonzero order-`k` bases at `x` on `knots`, and their derivatives.
///
/// Returns the index of the first basis written (it may be negative or past
/// the last basis near the ends of the grid: the caller skips those), or
/// `None` when `x` lies outside [t₀, t_last), where every basis is 0. The
/// recursion is Cox–de Boor's, the one efficient-kan evaluates densely,
/// restricted to the k+1 bases whose support contains `x`; a zero-width knot
/// interval contributes 0 instead of 0/0.
#[inline]
pub(crate) fn nonzero_bases(
    x: f64,
    knots: &[f64],
    order: usize,
    values: &mut [f64; MAX_NONZERO],
    derivs: Option<&mut [f64; MAX_NONZERO]>,
) -> Option<isize> {
    let n_knots = knots.len();
    let upper = knots.partition_point(|&t| t <= x);
    if upper == 0 || upper >= n_knots || !x.is_finite() {
        return None;
    }
    let span = upper - 1;
    // Level d holds B_{i,d} for i = span − d + m, m = 0..=d.
    let mut level = [0.0f64; MAX_NONZERO];
    let mut previous = [0.0f64; MAX_NONZERO];
    level[0] = 1.0;
    for d in 1..=order {
        previous[..d].copy_from_slice(&level[..d]);
        for m in 0..=d {
            let i = span as isize - d as isize + m as isize;
            if i < 0 || i as usize + d + 1 >= n_knots {
                level[m] = 0.0;
                continue;
            }
            let i = i as usize;
            let mut value = 0.0;
            if m >= 1 {
                let width = knots[i + d] - knots[i];
                if width != 0.0 {
                    value += (x - knots[i]) / width * previous[m - 1];
                }
            }
            if m < d {
                let width = knots[i + d + 1] - knots[i + 1];
                if width != 0.0 {
                    value += (knots[i + d + 1] - x) / width * previous[m];
                }
            }
            level[m] = value;
        }
    }
    values[..=order].copy_from_slice(&level[..=order]);
    if let Some(derivs) = derivs {
        // B'_{i,k} = k·(B_{i,k−1}/(t_{i+k} − t_i) − B_{i+1,k−1}/(t_{i+k+1} − t_{i+1})),
        // with `previous` holding level k − 1 (B_{i,k−1} at index m − 1).
        for m in 0..=order {
            derivs[m] = 0.0;
            let i = span as isize - order as isize + m as isize;
            if order == 0 || i < 0 || i as usize + order + 1 >= n_knots {
                continue;
            }
            let i = i as usize;
            let k = order as f64;
            if m >= 1 {
                let width = knots[i + order] - knots[i];
                if width != 0.0 {
                    derivs[m] += k * previous[m - 1] / width;
                }
            }
            if m < order {
                let width = knots[i + order + 1] - knots[i + 1];
                if width != 0.0 {
                    derivs[m] -= k * previous[m] / width;
                }
            }
        }
    }
    Some(span as isize - order as isize)
}

/// The fused feature op: x [batch, in] → [batch, in, G+k+1], per input the
/// base activation followed by the G+k B-spline bases, of which at most k+1
/// are nonzero. Its backward pass applies the same op in derivative mode, so
/// no recursion intermediates are kept between forward and backward.
#[derive(Debug, Clone)]
pub(crate) struct KanFeatures {
    /// Knots of every input, row-major [in, G+2k+1], in f64.
    pub(crate) knots: Arc<[f64]>,
    pub(crate) n_in: usize,
    pub(crate) order: usize,
    pub(crate) activation: BaseActivation,
    /// Write d(feature)/dx instead of the feature.
    pub(crate) derivative: bool,
}

impl KanFeatures {
    fn n_knots(&self) -> usize {
        self.knots.len() / self.n_in
    }

    fn n_features(&self) -> usize {
        self.n_knots() - self.order
    }

    fn fill<T: Copy + Default>(
        &self,
        xs: &[T],
        to_f64: impl Fn(T) -> f64,
        from_f64: impl Fn(f64) -> T,
    ) -> Vec<T> {
        let n_knots = self.n_knots();
        let n_bases = n_knots - self.order - 1;
        let width = n_bases + 1;
        let mut out = vec![T::default(); xs.len() * width];
        let mut values = [0.0; MAX_NONZERO];
        let mut derivs = [0.0; MAX_NONZERO];
        for (k, (&x, slot)) in xs.iter().zip(out.chunks_exact_mut(width)).enumerate() {
            let input = k % self.n_in;
            let knots = &self.knots[input * n_knots..(input + 1) * n_knots];
            let x = to_f64(x);
            slot[0] = from_f64(if self.derivative {
                self.activation.derivative(x)
            } else {
                self.activation.value(x)
            });
            let wanted = if self.derivative { Some(&mut derivs) } else { None };
            if let Some(first) = nonzero_bases(x, knots, self.order, &mut values, wanted) {
                let source = if self.derivative { &derivs } else { &values };
                for (m, &v) in source[..=self.order].iter().enumerate() {
                    let index = first + m as isize;
                    if index >= 0 && (index as usize) < n_bases {
                        slot[1 + index as usize] = from_f64(v);
                    }
                }
            }
        }
        out
    }
}

impl CustomOp1 for KanFeatures {
    fn name(&self) -> &'static str {
        if self.derivative { "kan-features-grad" } else { "kan-features" }
    }

    fn cpu_fwd(&self, storage: &CpuStorage, layout: &Layout) -> Result<(CpuStorage, Shape)> {
        let (batch, n_in) = layout.shape().dims2()?;
        if n_in != self.n_in {
            candle_core::bail!("kan-features: expected {} inputs, got {n_in}", self.n_in)
        }
        let Some((start, end)) = layout.contiguous_offsets() else {
            candle_core::bail!("kan-features: input must be contiguous")
        };
        let out = match storage {
            CpuStorage::F32(v) => CpuStorage::F32(self.fill(&v[start..end], f64::from, |x| x as f32)),
            CpuStorage::F64(v) => CpuStorage::F64(self.fill(&v[start..end], |x| x, |x| x)),
            other => candle_core::bail!("kan-features: unsupported dtype {:?}", other.dtype()),
        };
        Ok((out, Shape::from((batch, n_in, self.n_features()))))
    }

    fn bwd(&self, arg: &Tensor, _res: &Tensor, grad_res: &Tensor) -> Result<Option<Tensor>> {
        let derivs = arg.apply_op1_no_bwd(&KanFeatures { derivative: true, ..self.clone() })?;
        Ok(Some((grad_res * derivs)?.sum(2)?))
    }
}

/// The same features as [`KanFeatures`] with plain tensor ops: efficient-kan's
/// dense Cox–de Boor recursion over every basis, kept as the reference the
/// fused op is tested against. `grid` is [in, G+2k+1].
pub fn reference_features(
    x: &Tensor,
    grid: &Tensor,
    order: usize,
    activation: BaseActivation,
) -> Result<Tensor> {
    let (_batch, _n_in) = x.dims2()?;
    let n_knots = grid.dim(1)?;
    let xu = x.unsqueeze(2)?; // [b, in, 1]
    let g = grid.unsqueeze(0)?; // [1, in, n]
    let lower = g.narrow(2, 0, n_knots - 1)?;
    let upper = g.narrow(2, 1, n_knots - 1)?;
    let mut bases =
        (xu.broadcast_ge(&lower)?.to_dtype(x.dtype())? * xu.broadcast_lt(&upper)?.to_dtype(x.dtype())?)?;
    for k in 1..=order {
        let len = n_knots - 1 - k;
        let t_i = g.narrow(2, 0, len)?;
        let t_ik = g.narrow(2, k, len)?;
        let t_i1 = g.narrow(2, 1, len)?;
        let t_ik1 = g.narrow(2, k + 1, len)?;
        let left = (xu.broadcast_sub(&t_i)?.broadcast_div(&(&t_ik - &t_i)?)? * bases.narrow(2, 0, len)?)?;
        let right =
            (t_ik1.broadcast_sub(&xu)?.broadcast_div(&(&t_ik1 - &t_i1)?)? * bases.narrow(2, 1, len)?)?;
        bases = (left + right)?;
    }
    let base = match activation {
        BaseActivation::Silu => candle_nn::ops::silu(x)?,
        BaseActivation::Relu => x.relu()?,
        BaseActivation::Identity => x.clone(),
    };
    Tensor::cat(&[base.unsqueeze(2)?, bases], 2)
}

/// The fused features of `x` [batch, in] on `grid` [in, G+2k+1]: per input
/// the base activation and the G+k bases, [batch, in, G+k+1], differentiable
/// in `x`. The same values as [`reference_features`], computing only the k+1
/// nonzero bases.
pub fn features(x: &Tensor, grid: &Tensor, order: usize, activation: BaseActivation) -> Result<Tensor> {
    let knots: Arc<[f64]> = grid.to_dtype(candle_core::DType::F64)?.flatten_all()?.to_vec1::<f64>()?.into();
    fused_features(x, knots, order, activation)
}

/// [`features`] with the knots already in f64 ([in, G+2k+1] row-major).
pub(crate) fn fused_features(
    x: &Tensor,
    knots: Arc<[f64]>,
    order: usize,
    activation: BaseActivation,
) -> Result<Tensor> {
    let n_in = x.dim(1)?;
    let x = if x.is_contiguous() { x.clone() } else { x.contiguous()? };
    x.apply_op1(KanFeatures { knots, n_in, order, activation, derivative: false })
}
