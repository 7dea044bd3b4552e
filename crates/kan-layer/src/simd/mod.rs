//! The f32 feature path of the default layer (cubic splines on uniform
//! knots): straight passes over per-input arrays that the compiler
//! vectorises, compiled once per instruction set, and a polynomial exp so
//! the loop keeps its registers; the narrow kernels' intrinsics (`avx512`,
//! `avx2`) and the 8 × 8 transposes. The one module of the crate with
//! `unsafe`: intrinsics and calling the copies compiled for an instruction
//! set, after the CPU was checked. The instruction set is
//! [`fast_kernels::isa`]'s (the widest the CPU has, or `MVPM_ISA`'s).

use fast_kernels::Isa;

use crate::BaseActivation;
use crate::bases::{LayerKnots, UniformF32};
use crate::features::for_row_blocks;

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
    let rounded = t + if t >= 0.0 { 0.5 } else { -0.5 };
    // `as i32` would saturate, which compilers do lane by lane outside the
    // vector registers; |rounded| ≤ 126 after the clamp, and a NaN goes to
    // 0 as `as` sends it, so the plain conversion gives the same bits.
    let rounded = if rounded.is_nan() { 0.0 } else { rounded };
    // SAFETY: finite and within ±126 (above), so it fits an i32.
    let ki = unsafe { rounded.to_int_unchecked::<i32>() };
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

/// The f32 features of the default layer (cubic splines on uniform knots),
/// computed in f32 throughout: every f32 forward of such a layer, training
/// and decisions alike, where the generic f64 evaluation dominated the time.
/// `None` when the layer's knots are not all uniform or the order is not 3.
pub(crate) fn uniform_cubic_features(
    knots: &LayerKnots,
    activation: BaseActivation,
    xs: &[f32],
) -> Option<Vec<f32>> {
    if knots.order != 3 {
        return None;
    }
    let UniformF32 { origin, inv_h } = knots.uniform_f32.as_ref()?;
    let (n_in, n_bases) = (knots.n_in, knots.n_bases());
    let width = n_bases + 1;
    let last_position = (knots.n_knots - 1) as f32;
    let mut out = vec![0f32; xs.len() * width];
    for_row_blocks(xs, &mut out, n_in, n_in * width, |xs, out| {
        let mut scratch = CubicScratch::new(n_in);
        for (x_row, out_row) in xs.chunks_exact(n_in).zip(out.chunks_exact_mut(n_in * width)) {
            let scratch = &mut scratch;
            multiversion(CubicFill { scratch, x_row, origin, inv_h, last_position, activation });
            scratch.scatter(out_row, width, n_bases);
        }
    });
    Some(out)
}

/// One row of [`CubicScratch::fill`], compiled per instruction set.
struct CubicFill<'a> {
    scratch: &'a mut CubicScratch,
    x_row: &'a [f32],
    origin: &'a [f32],
    inv_h: &'a [f32],
    last_position: f32,
    activation: BaseActivation,
}

impl Kernel for CubicFill<'_> {
    #[inline(always)]
    fn run(self) {
        let CubicFill { scratch, x_row, origin, inv_h, last_position, activation } = self;
        scratch.fill(x_row, origin, inv_h, last_position, activation);
    }
}

/// Per-input compact features of a block of rows, input-major (entry
/// `e = input · rows + row`), structure of arrays: the base activation and
/// its derivative, the index of the first of the k + 1 nonzero bases
/// (`first`, in −k..G+k; [`OFF_GRID`] when `x` is off the grid), and the
/// k + 1 values and derivatives (`values[m · len + e]`).
#[derive(Debug, Default, Clone)]
pub(crate) struct CompactFeatures {
    pub(crate) len: usize,
    pub(crate) act: Vec<f32>,
    pub(crate) dact: Vec<f32>,
    pub(crate) first: Vec<i32>,
    pub(crate) values: Vec<f32>,
    pub(crate) derivs: Vec<f32>,
}

/// `first` of an input off the grid.
pub(crate) const OFF_GRID: i32 = i32::MIN;

impl CompactFeatures {
    pub(crate) fn resize(&mut self, len: usize, order: usize, derivs: bool) {
        self.len = len;
        self.act.resize(len, 0.0);
        self.first.resize(len, OFF_GRID);
        self.values.resize(len * (order + 1), 0.0);
        if derivs {
            self.dact.resize(len, 0.0);
            self.derivs.resize(len * (order + 1), 0.0);
        }
    }
}

/// The compact features (and, with `DERIVS`, their derivatives) of the
/// input-major block `xt` (`n_in × rows`) on uniform cubic knots, in f32.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn cubic_compact_cols<const DERIVS: bool>(
    xt: &[f32],
    rows: usize,
    uniform: &UniformF32,
    last_position: f32,
    activation: BaseActivation,
    out: &mut CompactFeatures,
) {
    const SIXTH: f32 = 1.0 / 6.0;
    let len = out.len;
    let CompactFeatures { act, dact, first, values, derivs, .. } = out;
    let x_len = xt.len();
    debug_assert!(x_len == len && len % rows.max(1) == 0);
    let (v0, rest) = values.split_at_mut(len);
    let (v1, rest) = rest.split_at_mut(len);
    let (v2, v3) = rest.split_at_mut(len);
    let (d0, d1, d2, d3) = if DERIVS {
        let (d0, rest) = derivs.split_at_mut(len);
        let (d1, rest) = rest.split_at_mut(len);
        let (d2, d3) = rest.split_at_mut(len);
        (d0, d1, d2, d3)
    } else {
        Default::default()
    };
    for (input, x) in xt.chunks_exact(rows).enumerate() {
        let span = input * rows..(input + 1) * rows;
        let (origin, inv_h) = (uniform.origin[input], uniform.inv_h[input]);
        // Every slice exactly `rows` long, so the loop carries no bounds checks.
        let (act, first) = (&mut act[span.clone()], &mut first[span.clone()]);
        let (v0, v1, v2, v3) =
            (&mut v0[span.clone()], &mut v1[span.clone()], &mut v2[span.clone()], &mut v3[span.clone()]);
        let (dact, d0, d1, d2, d3) = if DERIVS {
            (
                &mut dact[span.clone()],
                &mut d0[span.clone()],
                &mut d1[span.clone()],
                &mut d2[span.clone()],
                &mut d3[span.clone()],
            )
        } else {
            Default::default()
        };
        // One pass per input: activation, span and the four bases (and
        // their derivatives) of every row.
        for r in 0..rows {
            let x = x[r];
            let (a, da) = match activation {
                BaseActivation::Silu => {
                    let sigma = 1.0 / (1.0 + exp_f32(-x));
                    (x * sigma, sigma * (1.0 + x * (1.0 - sigma)))
                }
                BaseActivation::Relu => (x.max(0.0), if x > 0.0 { 1.0 } else { 0.0 }),
                BaseActivation::Identity => (x, 1.0),
            };
            act[r] = a;
            let position = (x - origin) * inv_h;
            let inside = position >= 0.0 && position < last_position;
            let p = if inside { position } else { 0.0 };
            // SAFETY: 0 ≤ p < last_position, a small finite value that fits an i32.
            let whole = unsafe { p.to_int_unchecked::<i32>() };
            let u = p - whole as f32;
            let (v, w) = (1.0 - u, u * u);
            // Bases span − 3 ..= span are the nonzero ones.
            first[r] = if inside { whole - 3 } else { OFF_GRID };
            v0[r] = v * v * v * SIXTH;
            v1[r] = (3.0 * w * u - 6.0 * w + 4.0) * SIXTH;
            v2[r] = (-3.0 * w * u + 3.0 * w + 3.0 * u + 1.0) * SIXTH;
            v3[r] = w * u * SIXTH;
            if DERIVS {
                dact[r] = da;
                d0[r] = -0.5 * v * v * inv_h;
                d1[r] = (1.5 * w - 2.0 * u) * inv_h;
                d2[r] = (-1.5 * w + u + 0.5) * inv_h;
                d3[r] = 0.5 * w * inv_h;
            }
        }
    }
}

/// The compact features of the input-major block `xt` (`n_in × rows`) for
/// the default layer (cubic splines on uniform knots) in f32; `false` when
/// the layer is not one (the caller then evaluates the general recursion).
/// `out` must be sized by [`CompactFeatures::resize`] for `xt.len()` entries.
pub(crate) fn uniform_cubic_compact(
    knots: &LayerKnots,
    activation: BaseActivation,
    xt: &[f32],
    rows: usize,
    derivs: bool,
    out: &mut CompactFeatures,
) -> bool {
    if knots.order != 3 {
        return false;
    }
    let Some(uniform) = knots.uniform_f32.as_ref() else { return false };
    let last = (knots.n_knots - 1) as f32;
    multiversion(CubicCols { xt, rows, uniform, last, activation, derivs, out });
    true
}

struct CubicCols<'a> {
    xt: &'a [f32],
    rows: usize,
    uniform: &'a UniformF32,
    last: f32,
    activation: BaseActivation,
    derivs: bool,
    out: &'a mut CompactFeatures,
}

impl Kernel for CubicCols<'_> {
    #[inline(always)]
    fn run(self) {
        let CubicCols { xt, rows, uniform, last, activation, derivs, out } = self;
        if derivs {
            cubic_compact_cols::<true>(xt, rows, uniform, last, activation, out);
        } else {
            cubic_compact_cols::<false>(xt, rows, uniform, last, activation, out);
        }
    }
}

/// `xt` (`n_in × rows`, input-major) = the transpose of `x` (`x_rows × n_in`),
/// `x_rows ≤ rows`; the entries of rows past `x_rows` are left as they are.
pub(crate) fn transpose(x: &[f32], x_rows: usize, n_in: usize, rows: usize, xt: &mut [f32]) {
    assert!(x.len() >= x_rows * n_in && xt.len() >= n_in * rows && x_rows <= rows);
    #[cfg(target_arch = "x86_64")]
    if matches!(isa(), Isa::Avx2 | Isa::Avx512) {
        // SAFETY: AVX2 is present (AVX-512 CPUs have it too), and the
        // lengths were checked just above.
        unsafe { avx2::transpose(x, x_rows, n_in, rows, xt) };
        return;
    }
    transpose_tiles(x, 0, x_rows, 0, n_in, n_in, rows, xt);
}

/// The transpose of rows `r0..r1` and columns `i0..i1` of `x`, in 16 × 16
/// tiles so that reads and writes both stay in a few cache lines.
#[allow(clippy::too_many_arguments)]
pub(crate) fn transpose_tiles(
    x: &[f32],
    r_start: usize,
    r_end: usize,
    i_start: usize,
    i_end: usize,
    n_in: usize,
    rows: usize,
    xt: &mut [f32],
) {
    const TILE: usize = 16;
    for r0 in (r_start..r_end).step_by(TILE) {
        for i0 in (i_start..i_end).step_by(TILE) {
            for r in r0..(r0 + TILE).min(r_end) {
                let x_row = &x[r * n_in..(r + 1) * n_in];
                for i in i0..(i0 + TILE).min(i_end) {
                    xt[i * rows + r] = x_row[i];
                }
            }
        }
    }
}

/// The instruction set of the process ([`fast_kernels::isa`]: the widest
/// the CPU has, or the one `MVPM_ISA` names), so that the learner's
/// products and these kernels always take the same path.
pub(crate) fn isa() -> Isa {
    #[cfg(test)]
    if let Some(isa) = FORCED.get() {
        return isa;
    }
    fast_kernels::isa()
}

#[cfg(test)]
thread_local! {
    static FORCED: std::cell::Cell<Option<Isa>> = const { std::cell::Cell::new(None) };
}

/// Every instruction set this CPU can run, the process's first.
#[cfg(test)]
pub(crate) fn available_isas() -> Vec<Isa> {
    let mut isas = vec![isa()];
    isas.extend(Isa::available().into_iter().filter(|&other| other != isa()));
    isas
}

/// Runs `f` with every kernel of this thread on `isa` (one the CPU has).
#[cfg(test)]
pub(crate) fn with_isa<R>(isa: Isa, f: impl FnOnce() -> R) -> R {
    assert!(isa.is_supported(), "this CPU cannot run {isa}");
    let previous = FORCED.replace(Some(isa));
    let result = f();
    FORCED.set(previous);
    result
}

/// Defines `$name`, which calls `$imp` compiled for the widest vectors the
/// CPU has: an AVX-512 and an AVX2 copy (each `$imp` inlined with its
/// target features) and the baseline one. The arguments stay function
/// arguments (slices, so the compiler knows they do not alias); the
/// kernels use `mul_add`, one rounding whether or not the CPU fuses it, so
/// every copy gives the same bits.
macro_rules! dispatched {
    ($(#[$doc:meta])* $vis:vis fn $name:ident($($arg:ident: $ty:ty),* $(,)?) => $imp:path;) => {
        $(#[$doc])*
        #[allow(clippy::too_many_arguments)]
        $vis fn $name($($arg: $ty),*) {
            #[cfg(target_arch = "x86_64")]
            {
                #[target_feature(enable = "avx512f,avx512vl,fma")]
                #[allow(clippy::too_many_arguments)]
                unsafe fn avx512($($arg: $ty),*) {
                    $imp($($arg),*)
                }
                #[target_feature(enable = "avx2,fma")]
                #[allow(clippy::too_many_arguments)]
                unsafe fn avx2($($arg: $ty),*) {
                    $imp($($arg),*)
                }
                match isa() {
                    // SAFETY: the CPU has AVX-512F/VL and FMA (checked by `isa`).
                    Isa::Avx512 => return unsafe { avx512($($arg),*) },
                    // SAFETY: the CPU has AVX2 and FMA (checked by `isa`).
                    Isa::Avx2 => return unsafe { avx2($($arg),*) },
                    Isa::Portable => {}
                }
            }
            $imp($($arg),*)
        }
    };
}

dispatched! {
    /// [`forward_block_impl`](crate::kernel::forward_block_impl), multiversioned.
    pub(crate) fn forward_block(
        g: crate::kernel::Geometry, n_in: usize, rows: usize, k1: usize, len: usize,
        fused: &[f32], act: &[f32], first: &[i32], values: &[f32], out: &mut [f32]
    ) => crate::kernel::forward_block_impl;
}

dispatched! {
    /// [`backward_block_impl`](crate::kernel::backward_block_impl), multiversioned.
    pub(crate) fn backward_block(
        g: crate::kernel::Geometry, n_in: usize, rows: usize, k1: usize, len: usize,
        fused: &[f32], act: &[f32], dact: &[f32], first: &[i32], values: &[f32], derivs: &[f32],
        dy: &[f32], d_fused: &mut [f32], dxt: &mut [f32]
    ) => crate::kernel::backward_block_impl;
}

/// The narrow forward pass ([`narrow_forward_impl`](crate::kernel::narrow_forward_impl)):
/// AVX-512 or AVX2 intrinsics where the process uses them, else the
/// portable code; the same bits on every path.
#[allow(clippy::too_many_arguments)]
pub(crate) fn narrow_forward(
    g: crate::kernel::Geometry,
    n_in: usize,
    rows: usize,
    k1: usize,
    nb: usize,
    len: usize,
    fused: &[f32],
    act: &[f32],
    first: &[i32],
    values: &[f32],
    out: &mut [f32],
) {
    #[cfg(target_arch = "x86_64")]
    if isa() == Isa::Avx512 {
        let lengths_ok =
            act.len() >= len && first.len() >= len && values.len() >= k1 * len && len >= n_in * rows;
        assert!(lengths_ok && rows % 16 == 0 && out.len() >= rows * g.width && fused.len() >= g.input(n_in));
        // SAFETY: AVX-512F is present (checked by `isa`), and every load
        // and store below stays within the slices (checked just above).
        unsafe { avx512::forward(g, n_in, rows, k1, nb, len, fused, act, first, values, out) };
        return;
    }
    #[cfg(target_arch = "x86_64")]
    if isa() == Isa::Avx2 {
        let lengths_ok =
            act.len() >= len && first.len() >= len && values.len() >= k1 * len && len >= n_in * rows;
        assert!(lengths_ok && rows % 16 == 0 && out.len() >= rows * g.width && fused.len() >= g.input(n_in));
        assert!(g.n_out <= 16 && g.width >= 16);
        // SAFETY: AVX2 and FMA are present (checked by `isa`), and every
        // load and store stays within the slices (checked just above).
        unsafe { avx2::forward(g, n_in, rows, k1, nb, len, fused, act, first, values, out) };
        return;
    }
    narrow_forward_portable(g, n_in, rows, k1, nb, len, fused, act, first, values, out);
}

dispatched! {
    fn narrow_forward_portable(
        g: crate::kernel::Geometry, n_in: usize, rows: usize, k1: usize, nb: usize, len: usize,
        fused: &[f32], act: &[f32], first: &[i32], values: &[f32], out: &mut [f32]
    ) => crate::kernel::narrow_forward_impl;
}

/// The narrow backward pass's weight gradient
/// ([`narrow_backward_impl`](crate::kernel::narrow_backward_impl)), like [`narrow_forward`].
#[allow(clippy::too_many_arguments)]
pub(crate) fn narrow_backward(
    g: crate::kernel::Geometry,
    n_in: usize,
    rows: usize,
    k1: usize,
    nb: usize,
    len: usize,
    act: &[f32],
    first: &[i32],
    values: &[f32],
    dyt: &[f32],
    d_fused: &mut [f32],
) {
    #[cfg(target_arch = "x86_64")]
    if isa() == Isa::Avx512 {
        let lengths_ok =
            act.len() >= len && first.len() >= len && values.len() >= k1 * len && len >= n_in * rows;
        assert!(
            lengths_ok && rows % 16 == 0 && dyt.len() >= g.width * rows && d_fused.len() >= g.input(n_in)
        );
        // SAFETY: as in `narrow_forward`.
        unsafe { avx512::backward(g, n_in, rows, k1, nb, len, act, first, values, dyt, d_fused) };
        return;
    }
    #[cfg(target_arch = "x86_64")]
    if isa() == Isa::Avx2 {
        let lengths_ok =
            act.len() >= len && first.len() >= len && values.len() >= k1 * len && len >= n_in * rows;
        assert!(
            lengths_ok && rows % 16 == 0 && dyt.len() >= g.width * rows && d_fused.len() >= g.input(n_in)
        );
        assert!(g.n_out <= 16 && g.width >= 16);
        // SAFETY: as in `narrow_forward`.
        unsafe { avx2::backward(g, n_in, rows, k1, nb, len, act, first, values, dyt, d_fused) };
        return;
    }
    narrow_backward_portable(g, n_in, rows, k1, nb, len, act, first, values, dyt, d_fused);
}

dispatched! {
    fn narrow_backward_portable(
        g: crate::kernel::Geometry, n_in: usize, rows: usize, k1: usize, nb: usize, len: usize,
        act: &[f32], first: &[i32], values: &[f32], dyt: &[f32], d_fused: &mut [f32]
    ) => crate::kernel::narrow_backward_impl;
}

#[cfg(target_arch = "x86_64")]
mod avx2;
#[cfg(target_arch = "x86_64")]
mod avx512;

dispatched! {
    /// [`narrow_dx_impl`](crate::kernel::narrow_dx_impl), multiversioned.
    pub(crate) fn narrow_dx(
        g: crate::kernel::Geometry, n_in: usize, rows: usize, padded: usize, n_out: usize, k1: usize, len: usize,
        fused: &[f32], dact: &[f32], first: &[i32], derivs: &[f32], dy: &[f32], dxt: &mut [f32]
    ) => crate::kernel::narrow_dx_impl;
}

/// A kernel call with its arguments, whose `run` is `#[inline(always)]`,
/// so that [`multiversion`] can compile it once per instruction set.
pub(crate) trait Kernel {
    fn run(self);
}

/// Runs `kernel` compiled for the widest vectors the CPU has: each wrapper
/// below gets its own copy of `K::run` (and of the `#[inline(always)]`
/// functions it calls), built with that wrapper's target features. The
/// kernels use `mul_add`, one rounding whether or not the CPU fuses it, so
/// every path gives the same bits.
#[inline(always)]
pub(crate) fn multiversion<K: Kernel>(kernel: K) {
    #[cfg(target_arch = "x86_64")]
    {
        #[target_feature(enable = "avx512f,avx512vl,fma")]
        unsafe fn avx512<K: Kernel>(kernel: K) {
            kernel.run()
        }
        #[target_feature(enable = "avx2,fma")]
        unsafe fn avx2<K: Kernel>(kernel: K) {
            kernel.run()
        }
        match isa() {
            // SAFETY: the CPU has AVX-512F/VL and FMA (checked by `isa`).
            Isa::Avx512 => unsafe { avx512(kernel) },
            // SAFETY: the CPU has AVX2 and FMA (checked by `isa`).
            Isa::Avx2 => unsafe { avx2(kernel) },
            Isa::Portable => kernel.run(),
        }
    }
    #[cfg(not(target_arch = "x86_64"))]
    kernel.run()
}

#[cfg(test)]
mod tests {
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
