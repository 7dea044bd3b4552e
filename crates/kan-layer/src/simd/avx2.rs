//! The narrow kernels in AVX2 intrinsics: rows in the lanes, eight to a
//! vector. Sixteen vector registers cannot hold a 32-row strip's
//! accumulators for eight outputs, so the forward pass walks each strip of
//! the portable code (16 or 32 rows) in sub-strips of 8 rows, one
//! accumulator per output, over the bases the whole strip touches; the
//! weight gradient keeps the portable code's per-lane partial sums of the
//! whole strip (in memory, added lane by lane at the end). Basis j's values
//! are blended from the k + 1 compact values where `j − first = m`. Every
//! fused multiply-add is the portable code's, in its order, so the bits are
//! the same on every path.

use std::arch::x86_64::*;

use crate::layout::{Geometry, strip_rows};

/// Rows a vector holds.
const LANES: usize = 8;

/// The padded width of a layer the row kernels take: at most 8 outputs,
/// padded to the portable code's 16 (`forward_rows` and `backward_rows`
/// assert it).
const ROW_WIDTH: usize = 16;

/// [`basis_range`](crate::layout::basis_range) of the `strip` (16 or 32) entries from `first`,
/// in vector registers: the least and greatest `first` of the rows on the
/// grid.
///
/// # Safety
///
/// AVX2 must be present, and the `strip` entries must lie inside `first`.
#[inline(always)]
unsafe fn strip_range(first: *const i32, strip: usize, k1: usize, nb: usize) -> std::ops::Range<usize> {
    // SAFETY: the contract.
    unsafe {
        let off_grid = _mm256_set1_epi32(crate::layout::OFF_GRID);
        let (mut lo, mut hi) = (_mm256_set1_epi32(i32::MAX), _mm256_set1_epi32(i32::MIN));
        for v in 0..strip / LANES {
            let f = _mm256_loadu_si256(first.add(LANES * v).cast());
            let on_grid = _mm256_blendv_epi8(f, _mm256_set1_epi32(i32::MAX), _mm256_cmpeq_epi32(f, off_grid));
            lo = _mm256_min_epi32(lo, on_grid);
            hi = _mm256_max_epi32(hi, f);
        }
        let (mut lo_lanes, mut hi_lanes) = ([0i32; LANES], [0i32; LANES]);
        _mm256_storeu_si256(lo_lanes.as_mut_ptr().cast(), lo);
        _mm256_storeu_si256(hi_lanes.as_mut_ptr().cast(), hi);
        let (lo, hi) =
            (lo_lanes.into_iter().min().unwrap_or(i32::MAX), hi_lanes.into_iter().max().unwrap_or(i32::MIN));
        if lo > hi || hi == crate::layout::OFF_GRID {
            return 0..0;
        }
        let start = lo.max(0) as usize;
        let end = (hi + k1 as i32).clamp(0, nb as i32) as usize;
        start..end.max(start)
    }
}

/// Basis `j`'s values over the 8 rows from entry `e0` whose first nonzero
/// bases are `f`: the value of the `m`-th nonzero basis where `j − f = m`,
/// else 0.
///
/// # Safety
///
/// AVX2 must be present, and `values` must hold `k1 · len` floats with
/// `e0 + 8 ≤ len`.
#[inline(always)]
unsafe fn basis<const K1: usize>(
    j: i32,
    k1: usize,
    f: __m256i,
    values: *const f32,
    len: usize,
    e0: usize,
) -> __m256 {
    // A known order unrolls the blends (0: the order is `k1`).
    let k1 = if K1 > 0 { K1 } else { k1 };
    // SAFETY: the contract.
    unsafe {
        let offset = _mm256_sub_epi32(_mm256_set1_epi32(j), f);
        let mut feature = _mm256_setzero_ps();
        for m in 0..k1 {
            let mask = _mm256_castsi256_ps(_mm256_cmpeq_epi32(offset, _mm256_set1_epi32(m as i32)));
            feature = _mm256_blendv_ps(feature, _mm256_loadu_ps(values.add(m * len + e0)), mask);
        }
        feature
    }
}

/// # Safety
///
/// AVX2 and FMA must be present; the slices must hold what
/// `narrow_forward` checks.
#[target_feature(enable = "avx2,fma")]
#[allow(clippy::too_many_arguments)]
pub(super) unsafe fn forward(
    g: Geometry,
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
    let strip = strip_rows(g.n_out, rows);
    for r0 in (0..rows).step_by(strip) {
        // Outputs beyond twelve (sixteen accumulators would leave no
        // register for the operands) go in groups of eight; each output's
        // sum is the same whichever group holds it.
        macro_rules! go {
            ($no:literal, $o0:expr) => {
                for sub in (r0..r0 + strip).step_by(LANES) {
                    // SAFETY: forwarded contract.
                    unsafe {
                        if k1 == 4 {
                            sub_strip::<$no, 4>(
                                g, n_in, rows, k1, nb, len, fused, act, first, values, out, r0, strip, sub,
                                $o0,
                            )
                        } else {
                            sub_strip::<$no, 0>(
                                g, n_in, rows, k1, nb, len, fused, act, first, values, out, r0, strip, sub,
                                $o0,
                            )
                        }
                    }
                }
            };
        }
        match g.n_out {
            n if n <= 4 => go!(4, 0),
            n if n <= 8 => go!(8, 0),
            n if n <= 12 => go!(12, 0),
            n => {
                for o0 in (0..n.min(16)).step_by(8) {
                    go!(8, o0);
                }
            }
        }
    }
}

/// The outputs `o0..o0 + NO` of the 8 rows from `r0`, accumulated in
/// registers over every input.
///
/// # Safety
///
/// As [`forward`]; `r0 + 8 ≤ rows` and `o0 + NO ≤ g.width`.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
unsafe fn sub_strip<const NO: usize, const K1: usize>(
    g: Geometry,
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
    strip_start: usize,
    strip: usize,
    r0: usize,
    o0: usize,
) {
    let w = g.width;
    let (act, first, values, fused) = (act.as_ptr(), first.as_ptr(), values.as_ptr(), fused.as_ptr());
    let mut lanes = [0f32; LANES];
    // SAFETY: every offset stays within the slices (the caller's checks).
    unsafe {
        let mut acc = [_mm256_setzero_ps(); NO];
        for i in 0..n_in {
            // The bases the whole strip touches, as the portable code adds them.
            let range = strip_range(first.add(i * rows + strip_start), strip, k1, nb);
            let e0 = i * rows + r0;
            let block = fused.add(g.input(i) + o0);
            let a = _mm256_loadu_ps(act.add(e0));
            for (o, slot) in acc.iter_mut().enumerate() {
                *slot = _mm256_fmadd_ps(a, _mm256_broadcast_ss(&*block.add(o)), *slot);
            }
            let f = _mm256_loadu_si256(first.add(e0).cast());
            for j in range {
                let feature = basis::<K1>(j as i32, k1, f, values, len, e0);
                let wj = block.add(g.basis_row(j) * w);
                for (o, slot) in acc.iter_mut().enumerate() {
                    *slot = _mm256_fmadd_ps(feature, _mm256_broadcast_ss(&*wj.add(o)), *slot);
                }
            }
        }
        for (o, &sum) in acc.iter().enumerate() {
            _mm256_storeu_ps(lanes.as_mut_ptr(), sum);
            for (l, &value) in lanes.iter().enumerate() {
                *out.get_unchecked_mut((r0 + l) * w + o0 + o) = value;
            }
        }
    }
}

/// The forward pass of a layer of at most 8 outputs with each row's outputs
/// in one vector, under each of `N` weights into the output of the same
/// index: row by row, an input adds its base activation's and its k + 1
/// nonzero bases' weight rows, and nothing else. Eight outputs fill a
/// vector exactly, where the strips (rows in the lanes) would add every
/// basis the strip touches, zeros included, after blending each from the
/// compact values; on AVX2 that is about three times the work. The sums are
/// the strips' own chains: the terms the strips add that are missing here
/// are products with a zero feature (or with a pad row's zero weight), which
/// leave a sum unchanged, so the bits are the same. Two weights (the online
/// and target networks at the next observations) share each entry's
/// feature loads, which bound this loop, and keep each weight's own bits.
///
/// # Safety
///
/// AVX2 and FMA must be present; the slices must hold what
/// `narrow_forward` checks, `g.n_out ≤ 8`, `real_rows ≤ rows`, and every
/// `out` must be zero (only its first `real_rows` rows are written).
#[target_feature(enable = "avx2,fma")]
#[allow(clippy::too_many_arguments)]
pub(super) unsafe fn forward_rows<const N: usize>(
    g: Geometry,
    n_in: usize,
    rows: usize,
    real_rows: usize,
    k1: usize,
    len: usize,
    fused: [&[f32]; N],
    act: &[f32],
    first: &[i32],
    values: &[f32],
    out: [&mut [f32]; N],
) {
    // The weight rows' stride is `ROW_WIDTH` in `add_entries`.
    assert_eq!(g.width, ROW_WIDTH, "a row kernel's layer has at most 8 outputs");
    let (act, first, values) = (act.as_ptr(), first.as_ptr(), values.as_ptr());
    let (fused, out) = (fused.map(<[f32]>::as_ptr), out.map(<[f32]>::as_mut_ptr));
    // SAFETY: forwarded contract.
    unsafe {
        if k1 == 4 {
            if N == 1 {
                let few = |f: FewRows| f(g, n_in, rows, len, fused[0], act, first, values, out[0]);
                match real_rows {
                    1 => return few(few_rows::<1>),
                    2 => return few(few_rows::<2>),
                    3 => return few(few_rows::<3>),
                    4 => return few(few_rows::<4>),
                    5 => return few(few_rows::<5>),
                    6 => return few(few_rows::<6>),
                    7 => return few(few_rows::<7>),
                    8 => return few(few_rows::<8>),
                    _ => {}
                }
            }
            rows_of::<4, N>(g, n_in, rows, real_rows, k1, len, fused, act, first, values, out)
        } else {
            rows_of::<0, N>(g, n_in, rows, real_rows, k1, len, fused, act, first, values, out)
        }
    }
}

/// [`few_rows`] at one row count.
type FewRows =
    unsafe fn(Geometry, usize, usize, usize, *const f32, *const f32, *const i32, *const f32, *mut f32);

/// [`forward_rows`] of cubic bases under one weight on `R` ≤ 8 rows (a team
/// decision's), each row's sum in a register across the inputs, where
/// [`rows_of`] keeps it in `out`: each input's first product of a row then
/// waited on the store of the input before. The same products in the same
/// order ([`add_entries`]).
///
/// # Safety
///
/// As [`forward_rows`], with k + 1 = 4 bases per entry.
#[target_feature(enable = "avx2,fma")]
#[allow(clippy::too_many_arguments)]
unsafe fn few_rows<const R: usize>(
    g: Geometry,
    n_in: usize,
    rows: usize,
    len: usize,
    fused: *const f32,
    act: *const f32,
    first: *const i32,
    values: *const f32,
    out: *mut f32,
) {
    // SAFETY: every offset stays within the slices (the caller's checks).
    unsafe {
        let mut sums = [_mm256_setzero_ps(); R];
        for i in 0..n_in {
            let block = fused.add(g.input(i));
            let w0 = _mm256_loadu_ps(block);
            for (r, sum) in sums.iter_mut().enumerate() {
                [*sum] = add_entries(g, 4, len, [block], [w0], i * rows + r, act, first, values, [*sum]);
            }
        }
        for (r, sum) in sums.iter().enumerate() {
            _mm256_storeu_ps(out.add(r * ROW_WIDTH), *sum);
        }
    }
}

/// `sums` plus entry `e`'s terms (one input of one row) under each of `N`
/// weights: its base activation times the input's base weight row `w0[n]`
/// of weight `n`, then its `k1` nonzero bases times their weight rows of
/// the input's `blocks[n]`, in that order; every row kernel adds through
/// it, so each weight's sums have the bits of one pass with it alone (two
/// weights share the entry's feature loads, not an add).
///
/// # Safety
///
/// Called from AVX2 and FMA code only; `e` and the weight rows it reaches
/// lie within the slices `narrow_forward` checks.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
unsafe fn add_entries<const N: usize>(
    g: Geometry,
    k1: usize,
    len: usize,
    blocks: [*const f32; N],
    w0: [__m256; N],
    e: usize,
    act: *const f32,
    first: *const i32,
    values: *const f32,
    mut sums: [__m256; N],
) -> [__m256; N] {
    // SAFETY: forwarded contract.
    unsafe {
        let a = _mm256_broadcast_ss(&*act.add(e));
        for n in 0..N {
            sums[n] = _mm256_fmadd_ps(a, w0[n], sums[n]);
        }
        let f = *first.add(e);
        if f != crate::layout::OFF_GRID {
            // The weight row of basis 0; `first` ≥ −k, so a row's first basis
            // row is ≥ 1 and its last ≤ the pad rows' end. The rows' stride
            // is a constant, so each basis row's offset folds into its load
            // (a runtime width cost a multiply per basis and entry).
            let row = (g.basis_row(0) as isize + f as isize) * ROW_WIDTH as isize;
            for m in 0..k1 {
                let value = _mm256_broadcast_ss(&*values.add(m * len + e));
                for n in 0..N {
                    let weights = blocks[n].offset(row).add(m * ROW_WIDTH);
                    sums[n] = _mm256_fmadd_ps(value, _mm256_loadu_ps(weights), sums[n]);
                }
            }
        }
        sums
    }
}

/// [`forward_rows`] with the order known (`K1` = k + 1; 0: `k1`'s).
///
/// # Safety
///
/// As [`forward_rows`].
#[inline(always)]
#[allow(clippy::too_many_arguments)]
unsafe fn rows_of<const K1: usize, const N: usize>(
    g: Geometry,
    n_in: usize,
    rows: usize,
    real_rows: usize,
    k1: usize,
    len: usize,
    fused: [*const f32; N],
    act: *const f32,
    first: *const i32,
    values: *const f32,
    out: [*mut f32; N],
) {
    let k1 = if K1 > 0 { K1 } else { k1 };
    // SAFETY: every offset stays within the slices (the caller's checks).
    unsafe {
        // Input by input, so that its weight rows (a few hundred bytes)
        // stay in L1 and the compact features are read in order; each
        // row's sum waits in `out` (zero on entry) between inputs.
        // (Loops over the weights, not closures: a closure would not take
        // this function's target features.)
        for i in 0..n_in {
            let (mut blocks, mut w0) = ([std::ptr::null(); N], [_mm256_setzero_ps(); N]);
            for n in 0..N {
                blocks[n] = fused[n].add(g.input(i));
                w0[n] = _mm256_loadu_ps(blocks[n]);
            }
            for r in 0..real_rows {
                let mut sums = [_mm256_setzero_ps(); N];
                for n in 0..N {
                    sums[n] = _mm256_loadu_ps(out[n].add(r * ROW_WIDTH));
                }
                let sums = add_entries(g, k1, len, blocks, w0, i * rows + r, act, first, values, sums);
                for n in 0..N {
                    _mm256_storeu_ps(out[n].add(r * ROW_WIDTH), sums[n]);
                }
            }
        }
    }
}

/// # Safety
///
/// AVX2 and FMA must be present; the slices must hold what
/// `narrow_backward` checks.
#[target_feature(enable = "avx2,fma")]
#[allow(clippy::too_many_arguments)]
pub(super) unsafe fn backward(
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
    d_fused: &mut [f32],
) {
    macro_rules! go {
        ($no:literal, $v:literal) => {
            // SAFETY: forwarded contract.
            unsafe {
                if k1 == 4 {
                    backward_strips::<$no, $v, 4>(
                        g, n_in, rows, k1, nb, len, act, first, values, dyt, d_fused,
                    )
                } else {
                    backward_strips::<$no, $v, 0>(
                        g, n_in, rows, k1, nb, len, act, first, values, dyt, d_fused,
                    )
                }
            }
        };
    }
    // The portable code's shapes: `$v` vectors of 8 make its strip.
    match (g.n_out, strip_rows(g.n_out, rows)) {
        (n, 32) if n <= 4 => go!(4, 4),
        (_, 32) => go!(8, 4),
        (n, _) if n <= 8 => go!(8, 2),
        (n, _) if n <= 12 => go!(12, 2),
        _ => go!(16, 2),
    }
}

/// Weight rows (1 + G + 3k for an order-k spline) [`backward_rows`]
/// keeps partial sums for; layers with more take the strips.
pub(super) const MAX_ROWS_PER_INPUT: usize = 24;

/// The weight gradient of a layer of at most 8 outputs with each row's
/// output gradient in one vector: row by row, an input's base activation
/// and its k + 1 nonzero bases each add feature · dy to a partial sum of
/// the row's lane (its place in its strip), where the strips multiply every
/// basis the strip touches, zeros included, after blending it. The partial
/// sums are the strips' own, added over the strips in the same order and
/// then over the lanes in the same order, so the bits are the same (what
/// the strips add beyond this is products with zero).
///
/// # Safety
///
/// AVX2 and FMA must be present; the slices must hold what
/// `narrow_backward` checks, `dy` `real_rows × n_out` floats (row-major),
/// `real_rows ≤ rows`, `g.n_out ≤ 8` and `g.rows_per_input ≤`
/// [`MAX_ROWS_PER_INPUT`].
#[target_feature(enable = "avx2,fma")]
#[allow(clippy::too_many_arguments)]
pub(super) unsafe fn backward_rows(
    g: Geometry,
    n_in: usize,
    rows: usize,
    real_rows: usize,
    k1: usize,
    nb: usize,
    len: usize,
    act: &[f32],
    first: &[i32],
    values: &[f32],
    dy: &[f32],
    d_fused: &mut [f32],
) {
    assert_eq!(g.width, ROW_WIDTH, "a row kernel's layer has at most 8 outputs");
    let (w, n_out, per_input) = (ROW_WIDTH, g.n_out, g.rows_per_input);
    let strip = strip_rows(n_out, rows);
    // One partial sum per lane and weight row, the pad rows included: a
    // basis off either end of the grid lands there and is never read. Only
    // the strip's lanes are used, so only they are zeroed, once: a sum is
    // zeroed again as it is read out, so each input's rows start from +0
    // without clearing its span lane by lane (LLVM made each clearing a
    // call to memset, 1.5 % of a KAN-Mix update on Zen 3).
    let mut storage = [const { std::mem::MaybeUninit::<__m256>::uninit() }; 32 * MAX_ROWS_PER_INPUT];
    let used = &mut storage[..strip * per_input];
    for slot in used.iter_mut() {
        slot.write(_mm256_setzero_ps());
    }
    // SAFETY: every slot of `used` was just written.
    let partial: &mut [__m256] =
        unsafe { &mut *(used as *mut [std::mem::MaybeUninit<__m256>] as *mut [__m256]) };
    let row_of_basis_0 = g.basis_row(0) as isize;
    let (act, first, values, dy) = (act.as_ptr(), first.as_ptr(), values.as_ptr(), dy.as_ptr());
    // SAFETY: every offset stays within the slices and `partial` (the
    // caller's checks; a row's weight rows lie within its input's).
    unsafe {
        let lane_ids = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
        let mask = _mm256_cmpgt_epi32(_mm256_set1_epi32(n_out as i32), lane_ids);
        for i in 0..n_in {
            let e0 = i * rows;
            // The weight rows this input's rows touch: the base row and the
            // bases from the lowest first to the highest's last. The others
            // would sum exact zeros (+0 from +0 starts, never −0) into the
            // gradient, which changes no bit: they are not summed. Every
            // sum read out below is zero again after it, and the pad rows
            // (written, never read) may hold anything.
            let span = crate::layout::first_span(std::slice::from_raw_parts(first.add(e0), real_rows));
            let bases = crate::layout::span_bases(span, k1, nb);
            for r in 0..real_rows {
                let e = e0 + r;
                let d = _mm256_maskload_ps(dy.add(r * n_out), mask);
                let lane = partial.as_mut_ptr().add((r % strip) * per_input);
                *lane = _mm256_fmadd_ps(_mm256_broadcast_ss(&*act.add(e)), d, *lane);
                let f = *first.add(e);
                if f != crate::layout::OFF_GRID {
                    let sums = lane.offset(row_of_basis_0 + f as isize);
                    for m in 0..k1 {
                        let value = _mm256_broadcast_ss(&*values.add(m * len + e));
                        *sums.add(m) = _mm256_fmadd_ps(value, d, *sums.add(m));
                    }
                }
            }
            let d_block = d_fused.as_mut_ptr().add(g.input(i));
            for row in std::iter::once(0).chain(bases.map(|j| g.basis_row(j))) {
                let mut sum = std::mem::replace(&mut partial[row], _mm256_setzero_ps());
                for lane in 1..strip {
                    let next = std::mem::replace(&mut partial[lane * per_input + row], _mm256_setzero_ps());
                    sum = _mm256_add_ps(sum, next);
                }
                let at = d_block.add(row * w);
                _mm256_storeu_ps(at, _mm256_add_ps(_mm256_loadu_ps(at), sum));
            }
        }
    }
}

#[inline(always)]
#[allow(clippy::too_many_arguments)]
unsafe fn backward_strips<const NO: usize, const V: usize, const K1: usize>(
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
    d_fused: &mut [f32],
) {
    let (w, strip) = (g.width, LANES * V);
    const { assert!(V <= 4, "strips of at most 32 rows") };
    // Blocks are at most 128 rows (`BLOCK_ROWS`): at most 8 strips.
    let mut ranges: [std::ops::Range<usize>; 8] = Default::default();
    let ranges = &mut ranges[..rows / strip];
    let (act_p, values_p, dyt_p) = (act.as_ptr(), values.as_ptr(), dyt.as_ptr());
    let mut lanes = [0f32; 32];
    // SAFETY: every offset stays within the slices (the caller's checks).
    unsafe {
        for i in 0..n_in {
            for (s, range) in ranges.iter_mut().enumerate() {
                *range = strip_range(first.as_ptr().add(i * rows + s * strip), strip, k1, nb);
            }
            let d_block = d_fused.as_mut_ptr().add(g.input(i));
            // Feature 0 is the base activation, feature 1 + j basis j.
            for feature_index in 0..=nb {
                let mut partial = [[_mm256_setzero_ps(); V]; NO];
                for (s, range) in ranges.iter().enumerate() {
                    let (r0, e0) = (s * strip, i * rows + s * strip);
                    let mut feature = [_mm256_setzero_ps(); V];
                    if feature_index == 0 {
                        for (v, slot) in feature.iter_mut().enumerate() {
                            *slot = _mm256_loadu_ps(act_p.add(e0 + LANES * v));
                        }
                    } else {
                        if !range.contains(&(feature_index - 1)) {
                            continue;
                        }
                        for (v, slot) in feature.iter_mut().enumerate() {
                            let e = e0 + LANES * v;
                            let f = _mm256_loadu_si256(first.as_ptr().add(e).cast());
                            *slot = basis::<K1>(feature_index as i32 - 1, k1, f, values_p, len, e);
                        }
                    }
                    for (o, sums) in partial.iter_mut().enumerate() {
                        for v in 0..V {
                            let dy = _mm256_loadu_ps(dyt_p.add(o * rows + r0 + LANES * v));
                            sums[v] = _mm256_fmadd_ps(feature[v], dy, sums[v]);
                        }
                    }
                }
                let row = if feature_index == 0 { 0 } else { g.basis_row(feature_index - 1) };
                for (o, sums) in partial.iter().enumerate() {
                    for (v, &sum) in sums.iter().enumerate() {
                        _mm256_storeu_ps(lanes.as_mut_ptr().add(LANES * v), sum);
                    }
                    // The portable code's sum over its strip's lanes, in order.
                    *d_block.add(row * w + o) += lanes[..strip].iter().sum::<f32>();
                }
            }
        }
    }
}

/// [`transpose`](super::transpose) in 8 × 8 register blocks; the edges
/// (columns past a multiple of 8, rows past one where `xt` has no room for
/// a whole block) through the portable tiles. A last block of fewer than 8
/// rows (a team decision's 6) reads zeros past `x_rows`: `xt` holds zeros
/// there.
///
/// # Safety
///
/// AVX2 must be present; `x` must hold `x_rows × n_in` and `xt` `n_in × rows` floats.
#[target_feature(enable = "avx2")]
pub(super) unsafe fn transpose(x: &[f32], x_rows: usize, n_in: usize, rows: usize, xt: &mut [f32]) {
    let i_full = n_in - n_in % LANES;
    let r_full = if x_rows.next_multiple_of(LANES) <= rows {
        x_rows.next_multiple_of(LANES)
    } else {
        x_rows - x_rows % LANES
    };
    let (src, dst) = (x.as_ptr(), xt.as_mut_ptr());
    // SAFETY: every block lies inside `xt` (r0 + 8 ≤ r_full ≤ rows, i0 + 8 ≤
    // n_in), and only rows below `x_rows` are read from `x`.
    unsafe {
        for r0 in (0..r_full).step_by(LANES) {
            for i0 in (0..i_full).step_by(LANES) {
                let row = |k: usize| {
                    if r0 + k < x_rows {
                        _mm256_loadu_ps(src.add((r0 + k) * n_in + i0))
                    } else {
                        _mm256_setzero_ps()
                    }
                };
                let (a0, a1, a2, a3) = (row(0), row(1), row(2), row(3));
                let (a4, a5, a6, a7) = (row(4), row(5), row(6), row(7));
                let (t0, t1) = (_mm256_unpacklo_ps(a0, a1), _mm256_unpackhi_ps(a0, a1));
                let (t2, t3) = (_mm256_unpacklo_ps(a2, a3), _mm256_unpackhi_ps(a2, a3));
                let (t4, t5) = (_mm256_unpacklo_ps(a4, a5), _mm256_unpackhi_ps(a4, a5));
                let (t6, t7) = (_mm256_unpacklo_ps(a6, a7), _mm256_unpackhi_ps(a6, a7));
                let s0 = _mm256_shuffle_ps::<0x44>(t0, t2);
                let s1 = _mm256_shuffle_ps::<0xEE>(t0, t2);
                let s2 = _mm256_shuffle_ps::<0x44>(t1, t3);
                let s3 = _mm256_shuffle_ps::<0xEE>(t1, t3);
                let s4 = _mm256_shuffle_ps::<0x44>(t4, t6);
                let s5 = _mm256_shuffle_ps::<0xEE>(t4, t6);
                let s6 = _mm256_shuffle_ps::<0x44>(t5, t7);
                let s7 = _mm256_shuffle_ps::<0xEE>(t5, t7);
                let out = [
                    _mm256_permute2f128_ps::<0x20>(s0, s4),
                    _mm256_permute2f128_ps::<0x20>(s1, s5),
                    _mm256_permute2f128_ps::<0x20>(s2, s6),
                    _mm256_permute2f128_ps::<0x20>(s3, s7),
                    _mm256_permute2f128_ps::<0x31>(s0, s4),
                    _mm256_permute2f128_ps::<0x31>(s1, s5),
                    _mm256_permute2f128_ps::<0x31>(s2, s6),
                    _mm256_permute2f128_ps::<0x31>(s3, s7),
                ];
                for (k, &column) in out.iter().enumerate() {
                    _mm256_storeu_ps(dst.add((i0 + k) * rows + r0), column);
                }
            }
        }
    }
    let r_done = r_full.min(x_rows);
    super::transpose_tiles(x, 0, r_done, i_full, n_in, n_in, rows, xt);
    super::transpose_tiles(x, r_done, x_rows, 0, n_in, n_in, rows, xt);
}
