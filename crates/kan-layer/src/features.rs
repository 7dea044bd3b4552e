//! The fused feature op: per input the base activation and the G + k
//! B-spline bases, of which only the k + 1 nonzero ones are computed, as one
//! candle `CustomOp1` with its own backward pass; and the dense tensor-op
//! recursion it is tested against.

use candle_core::backend::BackendStorage;
use candle_core::{CpuStorage, CustomOp1, Layout, Result, Shape, Tensor};

use crate::BaseActivation;
use crate::bases::{LayerKnots, MAX_NONZERO};
use crate::layout::for_row_blocks;

/// The fused feature op: x [batch, in] → [batch, in, G+k+1], per input the
/// base activation followed by the G+k B-spline bases, of which at most k+1
/// are nonzero and only those are computed. Its backward pass is
/// [`KanFeaturesGrad`], which recomputes the k+1 derivatives from x, so no
/// recursion intermediates are kept between forward and backward.
#[derive(Debug, Clone)]
pub(crate) struct KanFeatures {
    pub(crate) knots: LayerKnots,
    pub(crate) activation: BaseActivation,
}

impl KanFeatures {
    fn fill<T: Copy + Default + Send + Sync>(
        &self,
        xs: &[T],
        to_f64: impl Fn(T) -> f64 + Sync,
        from_f64: impl Fn(f64) -> T + Sync,
    ) -> Vec<T> {
        let knots = &self.knots;
        let (n_in, n_bases) = (knots.n_in, knots.n_bases());
        let width = n_bases + 1;
        let mut out = vec![T::default(); xs.len() * width];
        for_row_blocks(xs, &mut out, n_in, n_in * width, |xs, out| {
            let mut values = [0.0; MAX_NONZERO];
            for (x_row, out_row) in xs.chunks_exact(n_in).zip(out.chunks_exact_mut(n_in * width)) {
                for (input, (&x, slot)) in x_row.iter().zip(out_row.chunks_exact_mut(width)).enumerate() {
                    let x = to_f64(x);
                    slot[0] = from_f64(self.activation.value(x));
                    if let Some(first) = knots.eval(input, x, &mut values, None) {
                        for (m, &v) in values[..=knots.order].iter().enumerate() {
                            let index = first + m as isize;
                            if index >= 0 && (index as usize) < n_bases {
                                slot[1 + index as usize] = from_f64(v);
                            }
                        }
                    }
                }
            }
        });
        out
    }
}

impl CustomOp1 for KanFeatures {
    fn name(&self) -> &'static str {
        "kan-features"
    }

    fn cpu_fwd(&self, storage: &CpuStorage, layout: &Layout) -> Result<(CpuStorage, Shape)> {
        let (batch, n_in) = layout.shape().dims2()?;
        if n_in != self.knots.n_in {
            candle_core::bail!("kan-features: expected {} inputs, got {n_in}", self.knots.n_in)
        }
        let Some((start, end)) = layout.contiguous_offsets() else {
            candle_core::bail!("kan-features: input must be contiguous")
        };
        let out = match storage {
            CpuStorage::F32(v) => CpuStorage::F32(
                crate::cubic::uniform_cubic_features(&self.knots, self.activation, &v[start..end])
                    .unwrap_or_else(|| self.fill(&v[start..end], f64::from, |x| x as f32)),
            ),
            CpuStorage::F64(v) => CpuStorage::F64(self.fill(&v[start..end], |x| x, |x| x)),
            other => candle_core::bail!("kan-features: unsupported dtype {:?}", other.dtype()),
        };
        Ok((out, Shape::from((batch, n_in, self.knots.n_bases() + 1))))
    }

    fn bwd(&self, arg: &Tensor, _res: &Tensor, grad_res: &Tensor) -> Result<Option<Tensor>> {
        let grad_res = if grad_res.is_contiguous() { grad_res.clone() } else { grad_res.contiguous()? };
        Ok(Some(arg.apply_op2_no_bwd(&grad_res, &KanFeaturesGrad(self.clone()))?))
    }
}

/// d loss/dx from x and d loss/d features: Σ_s g[b, i, s]·∂feature_s/∂x, with
/// the derivatives of the base activation and of the k+1 nonzero bases
/// (spline-derivative formula) computed on the fly.
#[derive(Debug, Clone)]
pub(crate) struct KanFeaturesGrad(KanFeatures);

impl KanFeaturesGrad {
    fn fill<T: Copy + Default + Send + Sync>(
        &self,
        xs: &[T],
        grads: &[T],
        to_f64: impl Fn(T) -> f64 + Sync,
        from_f64: impl Fn(f64) -> T + Sync,
    ) -> Vec<T> {
        let knots = &self.0.knots;
        let (n_in, n_bases) = (knots.n_in, knots.n_bases());
        let width = n_bases + 1;
        let mut out = vec![T::default(); xs.len()];
        // Pair each x with its row of gradients so blocks split both alike.
        let pairs: Vec<(&[T], &[T])> = xs.chunks_exact(n_in).zip(grads.chunks_exact(n_in * width)).collect();
        for_row_blocks(&pairs, &mut out, 1, n_in, |pairs, out| {
            let mut values = [0.0; MAX_NONZERO];
            let mut derivs = [0.0; MAX_NONZERO];
            let cells = pairs
                .iter()
                .flat_map(|(x_row, g_row)| x_row.iter().zip(g_row.chunks_exact(width)).enumerate());
            for ((input, (&x, g)), slot) in cells.zip(out.iter_mut()) {
                let x = to_f64(x);
                let mut total = self.0.activation.derivative(x) * to_f64(g[0]);
                if let Some(first) = knots.eval(input, x, &mut values, Some(&mut derivs)) {
                    for (m, &d) in derivs[..=knots.order].iter().enumerate() {
                        let index = first + m as isize;
                        if index >= 0 && (index as usize) < n_bases {
                            total += d * to_f64(g[1 + index as usize]);
                        }
                    }
                }
                *slot = from_f64(total);
            }
        });
        out
    }
}

impl candle_core::CustomOp2 for KanFeaturesGrad {
    fn name(&self) -> &'static str {
        "kan-features-grad"
    }

    fn cpu_fwd(
        &self,
        s1: &CpuStorage,
        l1: &Layout,
        s2: &CpuStorage,
        l2: &Layout,
    ) -> Result<(CpuStorage, Shape)> {
        let (Some((a0, a1)), Some((b0, b1))) = (l1.contiguous_offsets(), l2.contiguous_offsets()) else {
            candle_core::bail!("kan-features-grad: inputs must be contiguous")
        };
        let out = match (s1, s2) {
            (CpuStorage::F32(x), CpuStorage::F32(g)) => {
                CpuStorage::F32(self.fill(&x[a0..a1], &g[b0..b1], f64::from, |v| v as f32))
            }
            (CpuStorage::F64(x), CpuStorage::F64(g)) => {
                CpuStorage::F64(self.fill(&x[a0..a1], &g[b0..b1], |v| v, |v| v))
            }
            _ => candle_core::bail!("kan-features-grad: x and gradient must both be f32 or both f64"),
        };
        Ok((out, l1.shape().clone()))
    }
}

/// The same features as [`features`] with plain tensor ops: efficient-kan's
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
    fused_features(x, &LayerKnots::from_grid(grid, order)?, activation)
}

/// [`features`] on knots already prepared for evaluation.
pub(crate) fn fused_features(x: &Tensor, knots: &LayerKnots, activation: BaseActivation) -> Result<Tensor> {
    let x = if x.is_contiguous() { x.clone() } else { x.contiguous()? };
    x.apply_op1(KanFeatures { knots: knots.clone(), activation })
}
