//! The scalar B-spline evaluator: the k+1 nonzero bases of one input (and
//! their derivatives), on any grid by Cox–de Boor's recursion and in closed
//! form on uniform grids, and [`LayerKnots`], a layer's grid prepared for it.

use std::sync::Arc;

use candle_core::{CpuStorage, Result, Storage, Tensor};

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
    let inv = reciprocal_widths(knots, order);
    nonzero_bases_with(x, knots, &inv, order, values, derivs)
}

/// 1/(t_{i+d} − t_i) for d = 1..=k, laid out [d − 1][i] over the knots (0 for
/// a zero-width interval), so that evaluating bases needs no division.
pub(crate) fn reciprocal_widths(knots: &[f64], order: usize) -> Vec<f64> {
    let n = knots.len();
    let mut inv = vec![0.0; order * n];
    for d in 1..=order {
        for i in 0..n.saturating_sub(d) {
            let width = knots[i + d] - knots[i];
            inv[(d - 1) * n + i] = if width != 0.0 { 1.0 / width } else { 0.0 };
        }
    }
    inv
}

/// [`nonzero_bases`] with the reciprocal widths of [`reciprocal_widths`].
#[inline]
pub(crate) fn nonzero_bases_with(
    x: f64,
    knots: &[f64],
    inv: &[f64],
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
        previous = level;
        for m in 0..=d {
            let i = span as isize - d as isize + m as isize;
            if i < 0 || i as usize + d + 1 >= n_knots {
                level[m] = 0.0;
                continue;
            }
            let i = i as usize;
            let row = &inv[(d - 1) * n_knots..d * n_knots];
            let mut value = 0.0;
            if m >= 1 {
                value += (x - knots[i]) * row[i] * previous[m - 1];
            }
            if m < d {
                value += (knots[i + d + 1] - x) * row[i + 1] * previous[m];
            }
            level[m] = value;
        }
    }
    *values = level;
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
            let row = &inv[(order - 1) * n_knots..order * n_knots];
            if m >= 1 {
                derivs[m] += k * previous[m - 1] * row[i];
            }
            if m < order {
                derivs[m] -= k * previous[m] * row[i + 1];
            }
        }
    }
    Some(span as isize - order as isize)
}

/// The knots of every input of a layer, with what evaluating them needs:
/// reciprocal knot widths, and for inputs whose knots are uniform (every grid
/// before its first update) the origin and 1/h of the closed-form recursion.
#[derive(Debug, Clone)]
pub(crate) struct LayerKnots {
    pub(crate) n_in: usize,
    pub(crate) n_knots: usize,
    pub(crate) order: usize,
    knots: Arc<[f64]>,
    inv_widths: Arc<[f64]>,
    uniform: Arc<[Option<(f64, f64)>]>,
    /// Origins and 1/h of every input in f32, when all inputs are uniform
    /// (the f32 cubic path reads these on every forward).
    pub(crate) uniform_f32: Option<UniformF32>,
}

/// Per input: the first knot and 1/h of a uniform grid, in f32.
#[derive(Debug, Clone)]
pub(crate) struct UniformF32 {
    pub(crate) origin: Arc<[f32]>,
    pub(crate) inv_h: Arc<[f32]>,
}

impl LayerKnots {
    /// `knots` is [in, G+2k+1] row-major.
    pub(crate) fn new(knots: Arc<[f64]>, n_in: usize, order: usize) -> Self {
        let n_knots = knots.len() / n_in.max(1);
        let inv_widths: Arc<[f64]> =
            knots.chunks(n_knots.max(1)).flat_map(|k| reciprocal_widths(k, order)).collect::<Vec<_>>().into();
        let uniform: Arc<[Option<(f64, f64)>]> = knots
            .chunks(n_knots.max(1))
            .map(|k| {
                let h = (k[k.len() - 1] - k[0]) / (k.len() - 1) as f64;
                // 1e-5·h admits a uniform grid stored in f32 (its knots are off by
                // ~1e-7 relative); the closed form then differs by the same amount.
                let even = h > 0.0 && k.windows(2).all(|w| ((w[1] - w[0]) - h).abs() <= 1e-5 * h);
                even.then(|| (k[0], 1.0 / h))
            })
            .collect::<Vec<_>>()
            .into();
        let uniform_f32 = uniform.iter().copied().collect::<Option<Vec<(f64, f64)>>>().map(|all| {
            let origin: Arc<[f32]> = all.iter().map(|&(t0, _)| t0 as f32).collect();
            let inv_h: Arc<[f32]> = all.iter().map(|&(_, ih)| ih as f32).collect();
            UniformF32 { origin, inv_h }
        });
        LayerKnots { n_in, n_knots, order, knots, inv_widths, uniform, uniform_f32 }
    }

    /// The knots of a `grid` tensor [in, G+2k+1] for splines of order `order`.
    pub(crate) fn from_grid(grid: &Tensor, order: usize) -> Result<Self> {
        let n_in = grid.dim(0)?;
        let knots: Arc<[f64]> =
            grid.to_dtype(candle_core::DType::F64)?.flatten_all()?.to_vec1::<f64>()?.into();
        Ok(LayerKnots::new(knots, n_in, order))
    }

    /// Whether `grid` holds exactly these knots (bit for bit, after the
    /// exact f32 → f64 widening), so a layer can tell when its grid variable
    /// was set behind its back (a `VarMap::load`, a `Var::set`).
    pub(crate) fn describes(&self, grid: &Tensor) -> bool {
        let (storage, layout) = grid.storage_and_layout();
        let Some((start, end)) = layout.contiguous_offsets() else { return false };
        if end - start != self.knots.len() {
            return false;
        }
        match &*storage {
            Storage::Cpu(CpuStorage::F32(v)) => v[start..end]
                .iter()
                .zip(self.knots.iter())
                .all(|(&a, &b)| f64::from(a).to_bits() == b.to_bits()),
            Storage::Cpu(CpuStorage::F64(v)) => {
                v[start..end].iter().zip(self.knots.iter()).all(|(a, b)| a.to_bits() == b.to_bits())
            }
            _ => false,
        }
    }

    /// The knots of input `input`.
    pub(crate) fn input(&self, input: usize) -> &[f64] {
        &self.knots[input * self.n_knots..(input + 1) * self.n_knots]
    }

    /// Bases per input: G + k.
    pub(crate) fn n_bases(&self) -> usize {
        self.n_knots - self.order - 1
    }

    /// The nonzero bases (and derivatives) of input `input` at `x`; see [`nonzero_bases`].
    #[inline]
    pub(crate) fn eval(
        &self,
        input: usize,
        x: f64,
        values: &mut [f64; MAX_NONZERO],
        mut derivs: Option<&mut [f64; MAX_NONZERO]>,
    ) -> Option<isize> {
        let order = self.order;
        if let Some((t0, inv_h)) = self.uniform[input] {
            let position = (x - t0) * inv_h;
            // Truncation is floor here since position ≥ 0; NaN fails the test too.
            if !(position >= 0.0 && position < (self.n_knots - 1) as f64) {
                return None;
            }
            let span = position as usize as f64;
            let u = position - span;
            if order == 3 {
                // Cubic cardinal B-splines in closed form (the default order).
                let (v, w) = (1.0 - u, u * u);
                values[0] = v * v * v / 6.0;
                values[1] = (3.0 * w * u - 6.0 * w + 4.0) / 6.0;
                values[2] = (-3.0 * w * u + 3.0 * w + 3.0 * u + 1.0) / 6.0;
                values[3] = w * u / 6.0;
                if let Some(derivs) = derivs {
                    derivs[0] = -0.5 * v * v * inv_h;
                    derivs[1] = (1.5 * w - 2.0 * u) * inv_h;
                    derivs[2] = (-1.5 * w + u + 0.5) * inv_h;
                    derivs[3] = 0.5 * w * inv_h;
                }
                return Some(span as isize - 3);
            }
            // Uniform knots: B_{i,d} = ((u + d − m)·B_{i,d−1} + (m + 1 − u)·B_{i+1,d−1}) / d,
            // updated in place from the top so each old value is read before it is overwritten.
            values.fill(0.0);
            values[0] = 1.0;
            for d in 1..=order {
                if d == order
                    && let Some(derivs) = derivs.as_deref_mut()
                {
                    for m in 0..=order {
                        let left = if m >= 1 { values[m - 1] } else { 0.0 };
                        derivs[m] = (left - values[m]) * inv_h;
                    }
                }
                let inv_d = 1.0 / d as f64;
                for m in (0..=d).rev() {
                    let left = if m >= 1 { (u + (d - m) as f64) * values[m - 1] } else { 0.0 };
                    values[m] = (left + ((m + 1) as f64 - u) * values[m]) * inv_d;
                }
            }
            if order == 0
                && let Some(derivs) = derivs
            {
                derivs[0] = 0.0;
            }
            return Some(span as isize - order as isize);
        }
        let knots = &self.knots[input * self.n_knots..(input + 1) * self.n_knots];
        let inv_len = order * self.n_knots;
        let inv = &self.inv_widths[input * inv_len..(input + 1) * inv_len];
        nonzero_bases_with(x, knots, inv, order, values, derivs)
    }
}
