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
    n_in: usize,
    n_knots: usize,
    order: usize,
    knots: Arc<[f64]>,
    inv_widths: Arc<[f64]>,
    uniform: Arc<[Option<(f64, f64)>]>,
    /// Origins and 1/h of every input in f32, when all inputs are uniform
    /// (the f32 cubic path reads these on every forward).
    uniform_f32: Option<UniformF32>,
}

/// Per input: the first knot and 1/h of a uniform grid, in f32.
#[derive(Debug, Clone)]
struct UniformF32 {
    origin: Arc<[f32]>,
    inv_h: Arc<[f32]>,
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

    /// The knots of input `input`.
    pub(crate) fn input(&self, input: usize) -> &[f64] {
        &self.knots[input * self.n_knots..(input + 1) * self.n_knots]
    }

    fn n_bases(&self) -> usize {
        self.n_knots - self.order - 1
    }

    /// The nonzero bases (and derivatives) of input `input` at `x`; see [`nonzero_bases`].
    #[inline]
    fn eval(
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
                if d == order {
                    if let Some(derivs) = derivs.as_deref_mut() {
                        for m in 0..=order {
                            let left = if m >= 1 { values[m - 1] } else { 0.0 };
                            derivs[m] = (left - values[m]) * inv_h;
                        }
                    }
                }
                let inv_d = 1.0 / d as f64;
                for m in (0..=d).rev() {
                    let left = if m >= 1 { (u + (d - m) as f64) * values[m - 1] } else { 0.0 };
                    values[m] = (left + ((m + 1) as f64 - u) * values[m]) * inv_d;
                }
            }
            if order == 0 {
                if let Some(derivs) = derivs {
                    derivs[0] = 0.0;
                }
            }
            return Some(span as isize - order as isize);
        }
        let knots = &self.knots[input * self.n_knots..(input + 1) * self.n_knots];
        let inv_len = order * self.n_knots;
        let inv = &self.inv_widths[input * inv_len..(input + 1) * inv_len];
        nonzero_bases_with(x, knots, inv, order, values, derivs)
    }
}

/// Runs `work(first_row, xs, out)` over row blocks of `xs` ([rows, n_in]) and
/// `out` ([rows, out_width]), on several threads when the batch is large
/// enough to pay for them; a single decision stays on the calling thread.
fn for_row_blocks<T: Sync, U: Send>(
    xs: &[T],
    out: &mut [U],
    n_in: usize,
    out_width: usize,
    work: impl Fn(&[T], &mut [U]) + Sync,
) {
    let rows = xs.len() / n_in.max(1);
    let n_threads =
        if xs.len() >= 16_384 { candle_core::utils::get_num_threads().clamp(1, rows.max(1)) } else { 1 };
    if n_threads == 1 {
        work(xs, out);
        return;
    }
    let rows_per_thread = rows.div_ceil(n_threads);
    std::thread::scope(|scope| {
        let blocks = xs.chunks(rows_per_thread * n_in).zip(out.chunks_mut(rows_per_thread * out_width));
        for (x_block, out_block) in blocks {
            let work = &work;
            scope.spawn(move || work(x_block, out_block));
        }
    });
}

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

/// eˣ in f32 without a library call, so the feature loop keeps its
/// registers: range reduction by ln 2 and a degree-6 Taylor polynomial on
/// |r| ≤ ln2/2 (relative error below 2·10⁻⁷); saturates outside ±87.
#[inline(always)]
fn exp_f32(x: f32) -> f32 {
    const LOG2_E: f32 = std::f32::consts::LOG2_E;
    const LN2_HI: f32 = 0.693_145_75;
    const LN2_LO: f32 = 1.428_606_8e-6;
    let x = x.clamp(-87.0, 87.0);
    // Rounding by truncation after ±0.5: f32::round is a library call
    // without SSE4.1.
    let t = x * LOG2_E;
    let ki = (t + if t >= 0.0 { 0.5 } else { -0.5 }) as i32;
    let k = ki as f32;
    let r = x - k * LN2_HI - k * LN2_LO;
    let p = 1.0
        + r * (1.0 + r * (0.5 + r * (1.0 / 6.0 + r * (1.0 / 24.0 + r * (1.0 / 120.0 + r * (1.0 / 720.0))))));
    p * f32::from_bits(((ki + 127) as u32) << 23)
}

/// Per-row buffers of the f32 cubic path: the per-input work is done in
/// straight passes over arrays (which the compiler vectorises), and only
/// the final scatter into the feature layout is scalar.
struct CubicScratch {
    activation: Vec<f32>,
    span: Vec<i32>,
    values: [Vec<f32>; 4],
}

impl CubicScratch {
    fn new(n_in: usize) -> Self {
        CubicScratch {
            activation: vec![0.0; n_in],
            span: vec![0; n_in],
            values: std::array::from_fn(|_| vec![0.0; n_in]),
        }
    }

    #[inline(always)]
    fn fill(
        &mut self,
        x: &[f32],
        origin: &[f32],
        inv_h: &[f32],
        last_position: f32,
        activation: BaseActivation,
    ) {
        const SIXTH: f32 = 1.0 / 6.0;
        let n = x.len();
        let (x, origin, inv_h) = (&x[..n], &origin[..n], &inv_h[..n]);
        let act = &mut self.activation[..n];
        match activation {
            BaseActivation::Silu => {
                for i in 0..n {
                    act[i] = x[i] / (1.0 + exp_f32(-x[i]));
                }
            }
            BaseActivation::Relu => {
                for i in 0..n {
                    act[i] = x[i].max(0.0);
                }
            }
            BaseActivation::Identity => act.copy_from_slice(x),
        }
        let span = &mut self.span[..n];
        let [v0, v1, v2, v3] = &mut self.values;
        let (v0, v1, v2, v3) = (&mut v0[..n], &mut v1[..n], &mut v2[..n], &mut v3[..n]);
        for i in 0..n {
            let position = (x[i] - origin[i]) * inv_h[i];
            let inside = position >= 0.0 && position < last_position;
            // Outside the grid every basis is 0: span −1 marks it.
            let p = if inside { position } else { 0.0 };
            let whole = p as i32;
            let u = p - whole as f32;
            let (v, w) = (1.0 - u, u * u);
            span[i] = if inside { whole } else { -1 };
            v0[i] = v * v * v * SIXTH;
            v1[i] = (3.0 * w * u - 6.0 * w + 4.0) * SIXTH;
            v2[i] = (-3.0 * w * u + 3.0 * w + 3.0 * u + 1.0) * SIXTH;
            v3[i] = w * u * SIXTH;
        }
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn fill_avx2(
        &mut self,
        x: &[f32],
        origin: &[f32],
        inv_h: &[f32],
        last_position: f32,
        activation: BaseActivation,
    ) {
        self.fill(x, origin, inv_h, last_position, activation);
    }

    fn scatter(&self, out_row: &mut [f32], width: usize, n_bases: usize) {
        let [v0, v1, v2, v3] = &self.values;
        for (i, slot) in out_row.chunks_exact_mut(width).enumerate() {
            slot[0] = self.activation[i];
            let span = self.span[i];
            if span < 0 {
                continue;
            }
            // Basis span − 3 + m goes to slot span − 2 + m.
            let values = [v0[i], v1[i], v2[i], v3[i]];
            for (m, &value) in values.iter().enumerate() {
                let index = span as usize + m;
                if index >= 3 && index - 3 < n_bases {
                    slot[index - 2] = value;
                }
            }
        }
    }
}

impl KanFeatures {
    /// The f32 features of the default layer (cubic splines on uniform
    /// knots), computed in f32 throughout: every f32 forward of such a layer,
    /// training and decisions alike, where the generic f64 evaluation
    /// dominated the time. `None` when the layer's knots are not all uniform
    /// or the order is not 3.
    fn fill_f32_uniform_cubic(&self, xs: &[f32]) -> Option<Vec<f32>> {
        let knots = &self.knots;
        if knots.order != 3 {
            return None;
        }
        let UniformF32 { origin, inv_h } = knots.uniform_f32.as_ref()?;
        let (n_in, n_bases) = (knots.n_in, knots.n_bases());
        let width = n_bases + 1;
        let last_position = (knots.n_knots - 1) as f32;
        let activation = self.activation;
        #[cfg(target_arch = "x86_64")]
        let avx2 = std::is_x86_feature_detected!("avx2") && std::is_x86_feature_detected!("fma");
        let mut out = vec![0f32; xs.len() * width];
        for_row_blocks(xs, &mut out, n_in, n_in * width, |xs, out| {
            let mut scratch = CubicScratch::new(n_in);
            for (x_row, out_row) in xs.chunks_exact(n_in).zip(out.chunks_exact_mut(n_in * width)) {
                #[cfg(target_arch = "x86_64")]
                {
                    if avx2 {
                        // SAFETY: the CPU has AVX2 and FMA, checked above.
                        unsafe { scratch.fill_avx2(x_row, origin, inv_h, last_position, activation) };
                    } else {
                        scratch.fill(x_row, origin, inv_h, last_position, activation);
                    }
                }
                #[cfg(not(target_arch = "x86_64"))]
                scratch.fill(x_row, origin, inv_h, last_position, activation);
                scratch.scatter(out_row, width, n_bases);
            }
        });
        Some(out)
    }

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
                self.fill_f32_uniform_cubic(&v[start..end])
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

#[cfg(test)]
mod exp_tests {
    #[test]
    fn fast_exp_matches_the_library() {
        let mut x = -87.0f32;
        while x <= 87.0 {
            let (a, b) = (super::exp_f32(x), x.exp());
            assert!(((a - b) / b).abs() < 5e-7, "exp({x}) = {a}, library {b}");
            x += 0.013;
        }
    }
}
