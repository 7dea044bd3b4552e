//! The one module of the crate with `unsafe`: which instruction set the
//! kernels run on ([`fast_kernels::isa`]'s: the widest the CPU has, or
//! `MVPM_ISA`'s), [`multiversion`], which runs any [`Kernel`] compiled for
//! it, the narrow kernels' intrinsics (`avx512`, `avx2`), the 8 × 8
//! transposes, and the polynomial exp of the cubic features. Everything
//! here names only [`crate::layout`]; the kernels themselves
//! (`crate::kernel`, `crate::cubic`) are safe code that calls in.

use fast_kernels::Isa;

use crate::layout::Geometry;

/// `x` truncated towards zero to an i32, as one vector instruction where
/// `as` would saturate lane by lane outside the vector registers; NaN goes
/// to 0 and values past the i32 range are clamped into it first.
#[inline(always)]
pub(crate) fn truncate_to_i32(x: f32) -> i32 {
    // The largest f32 below 2³¹ and its negative bound the i32 range.
    let x = if x.is_nan() { 0.0 } else { x.clamp(-2_147_483_648.0, 2_147_483_520.0) };
    // SAFETY: finite and within the i32 range (just above).
    unsafe { x.to_int_unchecked::<i32>() }
}

/// eˣ in f32 without a library call, so the feature loop keeps its
/// registers: range reduction by ln 2 and a degree-6 Taylor polynomial on
/// |r| ≤ ln2/2 (relative error below 2·10⁻⁷); saturates outside ±87.
#[inline(always)]
pub(crate) fn exp_f32(x: f32) -> f32 {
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

/// Whether a layer takes the row-wise AVX2 kernels (`forward_rows`,
/// `backward_rows`): at most 8 outputs, under AVX2 and under AVX-512 alike.
/// A row's outputs fill one AVX2 vector, where the AVX-512 kernels' 16-wide
/// blocks of a narrow layer are mostly padding: on a Zen 4 the KAN-Mix
/// update took 5.3 ms with the row kernels against 7.2–10.1 ms on the
/// AVX-512 blocks (docs/BENCHMARKS.md). Every path gives the same bits, so
/// the choice changes only the time. Asked only where `isa` is AVX2 or
/// AVX-512.
#[cfg(target_arch = "x86_64")]
fn takes_row_kernels(g: Geometry) -> bool {
    g.n_out <= 8 && g.width >= 16 && Isa::Avx2.is_supported()
}

/// Whether [`narrow_forward`] of a layer of geometry `g` runs row by row
/// (`forward_rows`), which reads the features of a block's real rows only:
/// such a block needs no whole strips, and padding computed for them would
/// be thrown away (a team decision's 6 rows padded to 16).
pub(crate) fn forward_by_rows(g: Geometry) -> bool {
    #[cfg(target_arch = "x86_64")]
    if matches!(isa(), Isa::Avx512 | Isa::Avx2) {
        return takes_row_kernels(g);
    }
    let _ = g;
    false
}

/// Whether a block's compact features (`len` entries, k + 1 values each)
/// cover its `n_in × rows` entries: what every narrow kernel reads.
#[cfg(target_arch = "x86_64")]
fn features_fit(
    n_in: usize,
    rows: usize,
    k1: usize,
    len: usize,
    act: &[f32],
    first: &[i32],
    values: &[f32],
) -> bool {
    act.len() >= len && first.len() >= len && values.len() >= k1 * len && len >= n_in * rows
}

/// The narrow forward pass in AVX-512 or AVX2 intrinsics, where the
/// process uses them: `true` when it ran, `false` when the caller runs the
/// portable code (which gives the same bits). `rows` is a multiple of 16
/// unless [`forward_by_rows`].
#[allow(clippy::too_many_arguments)]
#[must_use]
pub(crate) fn narrow_forward(
    g: Geometry,
    n_in: usize,
    rows: usize,
    real_rows: usize,
    k1: usize,
    nb: usize,
    len: usize,
    fused: &[f32],
    act: &[f32],
    first: &[i32],
    values: &[f32],
    out: &mut [f32],
) -> bool {
    #[cfg(target_arch = "x86_64")]
    if let process_isa @ (Isa::Avx512 | Isa::Avx2) = isa() {
        let lengths_ok = features_fit(n_in, rows, k1, len, act, first, values);
        assert!(
            lengths_ok
                && (rows.is_multiple_of(16) || takes_row_kernels(g))
                && out.len() >= rows * g.width
                && fused.len() >= g.input(n_in)
        );
        if process_isa == Isa::Avx2 {
            assert!(g.n_out <= 16 && g.width >= 16);
        }
        if takes_row_kernels(g) {
            // Rows past `real_rows` are padding, whose outputs nobody reads:
            // the row-wise kernel, which needs no whole strips, skips them.
            assert!(real_rows <= rows);
            // SAFETY: AVX2 and FMA are present and there are at most 8
            // outputs (checked by `takes_row_kernels`); the lengths were
            // checked just above.
            unsafe {
                avx2::forward_rows(g, n_in, rows, real_rows, k1, len, [fused], act, first, values, [out])
            };
            return true;
        }
        if process_isa == Isa::Avx512 {
            // SAFETY: AVX-512F is present (checked by `isa`), and every load
            // and store below stays within the slices (checked just above).
            unsafe { avx512::forward(g, n_in, rows, k1, nb, len, fused, act, first, values, out) };
            return true;
        }
        // SAFETY: AVX2 and FMA are present (checked by `isa`), and every
        // load and store stays within the slices (checked just above).
        unsafe { avx2::forward(g, n_in, rows, k1, nb, len, fused, act, first, values, out) };
        return true;
    }
    let _ = (g, n_in, rows, real_rows, k1, nb, len, fused, act, first, values, out);
    false
}

/// [`narrow_forward`] of two weights at once, each into the output of the
/// same index, where the row-wise kernel runs (it shares each entry's
/// feature loads between them): `true` when it ran, `false` when the caller
/// runs [`narrow_forward`] once per weight, which gives the same bits.
#[allow(clippy::too_many_arguments)]
#[must_use]
pub(crate) fn narrow_forward_pair(
    g: Geometry,
    n_in: usize,
    rows: usize,
    real_rows: usize,
    k1: usize,
    len: usize,
    fused: [&[f32]; 2],
    act: &[f32],
    first: &[i32],
    values: &[f32],
    out: [&mut [f32]; 2],
) -> bool {
    #[cfg(target_arch = "x86_64")]
    if matches!(isa(), Isa::Avx512 | Isa::Avx2) && takes_row_kernels(g) {
        let lengths_ok = features_fit(n_in, rows, k1, len, act, first, values);
        assert!(
            lengths_ok
                && real_rows <= rows
                && fused.iter().all(|f| f.len() >= g.input(n_in))
                && out.iter().all(|o| o.len() >= rows * g.width)
        );
        // SAFETY: AVX2 and FMA are present and there are at most 8 outputs
        // (checked by `takes_row_kernels`); the lengths were checked just above.
        unsafe { avx2::forward_rows(g, n_in, rows, real_rows, k1, len, fused, act, first, values, out) };
        return true;
    }
    let _ = (g, n_in, rows, real_rows, k1, len, fused, act, first, values, out);
    false
}

/// The narrow backward pass's weight gradient in intrinsics, like
/// [`narrow_forward`]: `true` when it ran. `dyt` is the block's output
/// gradient output-major (`width × rows`, zero past the block's rows), `dy`
/// the same row-major (`real rows × n_out`); each kernel reads its own.
#[allow(clippy::too_many_arguments)]
#[must_use]
pub(crate) fn narrow_backward(
    g: Geometry,
    n_in: usize,
    rows: usize,
    k1: usize,
    nb: usize,
    len: usize,
    act: &[f32],
    first: &[i32],
    values: &[f32],
    dyt: &[f32],
    dy: &[f32],
    d_fused: &mut [f32],
) -> bool {
    #[cfg(target_arch = "x86_64")]
    if let process_isa @ (Isa::Avx512 | Isa::Avx2) = isa() {
        let lengths_ok = features_fit(n_in, rows, k1, len, act, first, values);
        assert!(
            lengths_ok
                && rows.is_multiple_of(16)
                && dyt.len() >= g.width * rows
                && d_fused.len() >= g.input(n_in)
        );
        if process_isa == Isa::Avx2 {
            assert!(g.n_out <= 16 && g.width >= 16);
        }
        if takes_row_kernels(g) && g.rows_per_input <= avx2::MAX_ROWS_PER_INPUT {
            let real_rows = dy.len() / g.n_out;
            assert!(dy.len() == real_rows * g.n_out && real_rows <= rows);
            // Each input's gradient is its own (its rows of `d_fused`, from
            // its own features), so the inputs split over two threads give
            // the bits of one pass; below about 20 µs of work a hand-over costs more.
            if n_in >= SPLIT_INPUTS && rayon::current_num_threads() > 1 {
                let mid = n_in / 2;
                let (low, high) = d_fused.split_at_mut(g.input(mid));
                let skip = mid * rows;
                let (act_high, first_high, values_high) = (&act[skip..], &first[skip..], &values[skip..]);
                rayon::join(
                    // SAFETY: as below, for inputs 0..mid.
                    || unsafe {
                        avx2::backward_rows(g, mid, rows, real_rows, k1, nb, len, act, first, values, dy, low)
                    },
                    // SAFETY: as below, for inputs mid..n_in: their entries
                    // start `skip` on (every plane `len` apart as before, and
                    // `len ≥ n_in · rows` keeps each plane's entries inside the
                    // slice), their gradient rows at `g.input(mid)`.
                    || unsafe {
                        avx2::backward_rows(
                            g,
                            n_in - mid,
                            rows,
                            real_rows,
                            k1,
                            nb,
                            len,
                            act_high,
                            first_high,
                            values_high,
                            dy,
                            high,
                        )
                    },
                );
                return true;
            }
            // SAFETY: as in `narrow_forward`'s row-wise call; the shape and
            // `dy` just checked.
            unsafe {
                avx2::backward_rows(g, n_in, rows, real_rows, k1, nb, len, act, first, values, dy, d_fused)
            };
            return true;
        }
        if process_isa == Isa::Avx512 {
            // SAFETY: as in `narrow_forward`.
            unsafe { avx512::backward(g, n_in, rows, k1, nb, len, act, first, values, dyt, d_fused) };
            return true;
        }
        // SAFETY: as in `narrow_forward`.
        unsafe { avx2::backward(g, n_in, rows, k1, nb, len, act, first, values, dyt, d_fused) };
        return true;
    }
    let _ = (g, n_in, rows, k1, nb, len, act, first, values, dyt, dy, d_fused);
    false
}

/// Inputs from which the row-wise weight gradient of a block is split
/// over two threads.
#[cfg(target_arch = "x86_64")]
const SPLIT_INPUTS: usize = 64;

#[cfg(target_arch = "x86_64")]
mod avx2;
#[cfg(target_arch = "x86_64")]
mod avx512;

/// A kernel call with its arguments, whose `run` is `#[inline(always)]`,
/// so that [`multiversion`] can compile it once per instruction set.
pub(crate) trait Kernel {
    /// The call (inlined into each instruction set's copy).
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
