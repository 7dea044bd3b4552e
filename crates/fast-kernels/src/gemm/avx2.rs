//! AVX2 and FMA tiles of [`super::gemm`]: B's panels packed from 48 rows
//! on, a transposed A's product cut along k.

use std::arch::x86_64::*;

use super::Start;
use std::cell::RefCell;

/// Rows of C from which B's panels are packed: eight strips of 6 share
/// each panel, so the copy (`k × n` floats) is a small part of the product.
const PACK_MIN_ROWS: usize = 48;

/// Rows of C whose strips take every panel in turn: 96 rows of a
/// 369-wide A are 142 KiB, which stay in L2 across the panels.
const ROW_CHUNK: usize = 96;

thread_local! {
    /// B's packed panels, kept between products so a warm update allocates nothing.
    static PANELS: RefCell<Vec<f32>> = const { RefCell::new(Vec::new()) };
    /// A product's sums cut along k before they are added to C.
    static SUMS: RefCell<Vec<f32>> = const { RefCell::new(Vec::new()) };
}

/// Steps of k a transposed A's product takes at a time: a block of a
/// 16-wide panel is 8 KiB, beside the 8 KiB of A's lines a tile reads.
const K_BLOCK: usize = 128;

/// Lanes `0..width` of a vector of 8 set (all bits), the rest clear: the
/// mask of `_mm256_maskload_ps` and `_mm256_maskstore_ps`.
#[inline(always)]
fn lane_mask(width: usize) -> __m256i {
    // SAFETY: AVX2 is enabled in every function this is inlined into.
    unsafe {
        _mm256_cmpgt_epi32(_mm256_set1_epi32(width.min(8) as i32), _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7))
    }
}

/// Tiles of 6 × 16 (12 accumulators, two FMA ports busy, 15 of the 16
/// vector registers in use), or of 12 × 8 where at most 8 columns
/// remain (the 7- and 9-wide products of the KAN and the heads); the
/// last columns through masked loads and stores. The tiles walk the
/// rows of C in the outer loop, so a tile's rows of A stay in L1 while
/// B (a weight matrix, at most a few hundred KiB) is read from L2: a
/// 768 × 369 A read once per 16 columns would come from L3 on CPUs with
/// half a MiB of L2. From [`PACK_MIN_ROWS`] rows on, B's whole 16-wide
/// panels are first copied into one contiguous run each (a tile's B is
/// then one sequential stream instead of `k` lines a row of B apart),
/// and the rows are walked in chunks of [`ROW_CHUNK`], every panel over
/// a chunk's strips, so a panel is reused from L1 and the chunk's A
/// from L2. Each element of C is still one chain of fused multiply-adds
/// in the order of p: the same bits either way.
///
/// # Safety
///
/// The CPU must have AVX2 and FMA, and every element the product reads
/// or writes must lie inside the allocations behind the pointers.
#[target_feature(enable = "avx2,fma")]
#[allow(clippy::too_many_arguments)]
pub(super) unsafe fn gemm(
    m: usize,
    n: usize,
    k: usize,
    a: *const f32,
    ars: usize,
    acs: usize,
    b: *const f32,
    ldb: usize,
    beta: Start,
    c: *mut f32,
    ldc: usize,
) {
    // Columns in blocks of 16; the last block, if 8 wide or less, is a
    // one-vector block.
    let wide_end = if !n.is_multiple_of(16) && n % 16 <= 8 { n - n % 16 } else { n };
    // A last wide block of 9 to 15 columns (the heads' 9 actions) is
    // packed too, zeros past its width: its tiles then load B whole, as
    // a full panel's do, where masked loads of B at every step of k had
    // held them to about a third of the peak.
    let (whole, part) = (wide_end / 16, wide_end % 16);
    let panels = whole + usize::from(part > 0);
    if m >= PACK_MIN_ROWS && panels > 0 {
        // The buffer is taken out of its thread-local slot, so no
        // closure (compiled without AVX2) holds the tiles.
        let mut packed = PANELS.with_borrow_mut(std::mem::take);
        packed.resize(packed.len().max(panels * k * 16), 0.0);
        // SAFETY: rows 0..k and columns 0..wide_end of B lie inside it
        // (the contract), and the buffer holds `panels · k · 16`.
        unsafe {
            for panel in 0..whole {
                let dst = packed.as_mut_ptr().add(panel * k * 16);
                for p in 0..k {
                    std::ptr::copy_nonoverlapping(b.add(p * ldb + panel * 16), dst.add(p * 16), 16);
                }
            }
            if part > 0 {
                // Masked loads read zeros past the width (a copy of a
                // run-time length would be a call per row).
                let (dst, masks) =
                    (packed.as_mut_ptr().add(whole * k * 16), [lane_mask(part), lane_mask(part - 8)]);
                for p in 0..k {
                    let src = b.add(p * ldb + whole * 16);
                    for (v, &mask) in masks.iter().enumerate() {
                        _mm256_storeu_ps(dst.add(p * 16 + 8 * v), _mm256_maskload_ps(src.add(8 * v), mask));
                    }
                }
            }
        }
        // A read transposed (a weight gradient: its inputs' rows are a
        // batch row apart) gives a tile a new line of A at every step
        // of k, 6 of its 16 floats used; with B's panel from L2 beside
        // it, L2 bounded the product (about 75 % of the peak). Cut along
        // k, a block of the panel stays in L1 over a chunk's strips.
        let kc = if ars == 1 && acs >= 16 && k >= 2 * K_BLOCK { K_BLOCK } else { k };
        // β = 1 adds each element's whole sum to C's old value, so a cut
        // product sums into a scratch block first, then adds it.
        let mut scratch = (kc < k && beta == Start::Add).then(|| {
            let mut buf = SUMS.with_borrow_mut(std::mem::take);
            buf.resize(buf.len().max(m * wide_end), 0.0);
            buf
        });
        let (target, ldt) = match scratch.as_mut() {
            Some(buf) => (buf.as_mut_ptr(), wide_end),
            None => (c, ldc),
        };
        let mut k0 = 0;
        while k0 < k {
            let kb = (k - k0).min(kc);
            // Each element's chain goes on from the block before: the
            // bits of one chain over all of k.
            let start = match k0 {
                0 if scratch.is_some() => Start::Zero,
                0 => beta,
                _ => Start::Chain,
            };
            let mut c0 = 0;
            while c0 < m {
                let c1 = (c0 + ROW_CHUNK).min(m);
                for panel in 0..panels {
                    let (j0, pb) = (panel * 16, packed[panel * k * 16 + k0 * 16..].as_ptr());
                    let mut i0 = c0;
                    while i0 < c1 {
                        let rows = (c1 - i0).min(6);
                        // SAFETY: rows i0.. of A and of the target and
                        // the panel's 16 columns lie inside them (the
                        // contract; the panel is `k` rows of 16 in the
                        // buffer, the scratch m rows of its width).
                        unsafe {
                            let (ta, tc) = (a.add(i0 * ars + k0 * acs), target.add(i0 * ldt + j0));
                            if panel < whole {
                                rows_of::<2, true, false>(rows, kb, ta, ars, acs, pb, 16, start, tc, ldt, 16);
                            } else {
                                rows_of::<2, false, true>(
                                    rows, kb, ta, ars, acs, pb, 16, start, tc, ldt, part,
                                );
                            }
                        }
                        i0 += 6;
                    }
                }
                c0 = c1;
            }
            k0 += kb;
        }
        if let Some(buf) = scratch {
            for (i, sums) in buf[..m * wide_end].chunks_exact(wide_end).enumerate() {
                // SAFETY: row i's first `wide_end` columns lie inside C.
                let row = unsafe { std::slice::from_raw_parts_mut(c.add(i * ldc), wide_end) };
                for (out, &sum) in row.iter_mut().zip(sums) {
                    *out += sum;
                }
            }
            SUMS.with_borrow_mut(|slot| *slot = buf);
        }
        PANELS.with_borrow_mut(|slot| *slot = packed);
        // SAFETY: the columns past the whole panels, as below.
        unsafe { columns_from(wide_end, m, n, k, a, ars, acs, b, ldb, beta, c, ldc, wide_end) };
        return;
    }
    // SAFETY: every tile below covers rows and columns inside the
    // matrices (the contract), its edges through masks.
    unsafe { columns_from(0, m, n, k, a, ars, acs, b, ldb, beta, c, ldc, wide_end) };
}

/// The tiles of columns `first..n` of C, B read where it lies: blocks
/// of 16 up to `wide_end` (the last one maybe narrower), then one-vector
/// blocks of 12 rows.
///
/// # Safety
///
/// As [`gemm`].
#[inline(always)]
#[allow(clippy::too_many_arguments)]
unsafe fn columns_from(
    first: usize,
    m: usize,
    n: usize,
    k: usize,
    a: *const f32,
    ars: usize,
    acs: usize,
    b: *const f32,
    ldb: usize,
    beta: Start,
    c: *mut f32,
    ldc: usize,
    wide_end: usize,
) {
    // SAFETY: every tile below covers rows and columns inside the
    // matrices (the contract), its edges through masks.
    unsafe {
        let mut i0 = 0;
        while i0 < m && first < wide_end {
            let rows = (m - i0).min(6);
            let mut j0 = first;
            while j0 < wide_end {
                let w = (wide_end - j0).min(16);
                let (ta, tb, tc) = (a.add(i0 * ars), b.add(j0), c.add(i0 * ldc + j0));
                if w == 16 {
                    rows_of::<2, true, false>(rows, k, ta, ars, acs, tb, ldb, beta, tc, ldc, w);
                } else {
                    rows_of::<2, false, false>(rows, k, ta, ars, acs, tb, ldb, beta, tc, ldc, w);
                }
                j0 += 16;
            }
            i0 += 6;
        }
        if wide_end < n {
            let (j0, w) = (wide_end, n - wide_end);
            let mut i0 = 0;
            while i0 < m {
                let rows = (m - i0).min(12);
                let (ta, tb, tc) = (a.add(i0 * ars), b.add(j0), c.add(i0 * ldc + j0));
                if w == 8 {
                    rows_of::<1, true, false>(rows, k, ta, ars, acs, tb, ldb, beta, tc, ldc, w);
                } else {
                    rows_of::<1, false, false>(rows, k, ta, ars, acs, tb, ldb, beta, tc, ldc, w);
                }
                i0 += 12;
            }
        }
    }
}

/// One tile of `rows` rows (1 to 6) and two vectors of columns, or
/// (`NV` = 1) of 1 to 12 rows and one vector, `width` columns kept.
///
/// # Safety
///
/// As [`gemm`], for the tile's rows and kept columns.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
unsafe fn rows_of<const NV: usize, const FULL: bool, const PAD: bool>(
    rows: usize,
    k: usize,
    a: *const f32,
    ars: usize,
    acs: usize,
    b: *const f32,
    ldb: usize,
    beta: Start,
    c: *mut f32,
    ldc: usize,
    width: usize,
) {
    // SAFETY: forwarded contract.
    unsafe {
        if NV == 2 {
            with_rows!(rows, [1 2 3 4 5], 6, tile, [2, FULL, PAD], (k, a, ars, acs, b, ldb, beta, c, ldc, width))
        } else {
            with_rows!(
                rows,
                [1 2 3 4 5 6 7 8 9 10 11],
                12,
                tile,
                [1, FULL, PAD],
                (k, a, ars, acs, b, ldb, beta, c, ldc, width)
            )
        }
    }
}

/// One `R × 8·NV` tile of C: `R` broadcasts of A against `NV` vector
/// loads of B per step of k, each element one chain of fused
/// multiply-adds in the order of p (the order of every other path).
///
/// # Safety
///
/// As [`gemm`], for the tile's `R` rows and its first `width` columns
/// (all `8·NV` when `FULL`); B's rows hold all `8·NV` when `PAD` (a
/// packed panel, zeros past `width`: loaded whole, only C masked).
#[inline(always)]
#[allow(clippy::too_many_arguments)]
unsafe fn tile<const R: usize, const NV: usize, const FULL: bool, const PAD: bool>(
    k: usize,
    a: *const f32,
    ars: usize,
    acs: usize,
    b: *const f32,
    ldb: usize,
    beta: Start,
    c: *mut f32,
    ldc: usize,
    width: usize,
) {
    const { assert!(R * NV <= 12, "more accumulators than registers") };
    let masks: [__m256i; NV] = std::array::from_fn(|v| lane_mask(width.saturating_sub(8 * v)));
    // SAFETY: every pointer offset below stays inside the tile's rows of
    // A, its rows of B and the columns the masks keep (the contract).
    unsafe {
        let mut acc = [[_mm256_setzero_ps(); NV]; R];
        if beta == Start::Chain {
            for (i, row) in acc.iter_mut().enumerate() {
                for v in 0..NV {
                    let src = c.add(i * ldc + 8 * v);
                    row[v] = if FULL { _mm256_loadu_ps(src) } else { _mm256_maskload_ps(src, masks[v]) };
                }
            }
        }
        let (mut pa, mut pb) = (a, b);
        for _ in 0..k {
            let mut bv = [_mm256_setzero_ps(); NV];
            for v in 0..NV {
                bv[v] = if FULL || PAD {
                    _mm256_loadu_ps(pb.add(8 * v))
                } else {
                    _mm256_maskload_ps(pb.add(8 * v), masks[v])
                };
            }
            for (i, row) in acc.iter_mut().enumerate() {
                let ai = _mm256_broadcast_ss(&*pa.add(i * ars));
                for v in 0..NV {
                    row[v] = _mm256_fmadd_ps(ai, bv[v], row[v]);
                }
            }
            pa = pa.add(acs);
            pb = pb.add(ldb);
        }
        for (i, row) in acc.iter().enumerate() {
            let out = c.add(i * ldc);
            for v in 0..NV {
                let mut r = row[v];
                let dst = out.add(8 * v);
                if FULL {
                    if beta == Start::Add {
                        r = _mm256_add_ps(_mm256_loadu_ps(dst), r);
                    }
                    _mm256_storeu_ps(dst, r);
                } else {
                    if beta == Start::Add {
                        r = _mm256_add_ps(_mm256_maskload_ps(dst, masks[v]), r);
                    }
                    _mm256_maskstore_ps(dst, masks[v], r);
                }
            }
        }
    }
}
