//! C = β·C + A·B for the skinny shapes of small networks: A never packed, B's
//! column panels packed on AVX2 once a product has enough rows to reuse them.

use crate::isa::{Isa, isa};

/// A read-only matrix: element (i, p) at `data[i * row_stride + p * col_stride]`.
#[derive(Debug, Clone, Copy)]
pub struct Mat<'a> {
    /// The elements.
    pub data: &'a [f32],
    /// Rows of the matrix (as read, after any transpose).
    pub rows: usize,
    /// Columns of the matrix.
    pub cols: usize,
    /// Distance between consecutive rows in `data`.
    pub row_stride: usize,
    /// Distance between consecutive columns in `data`.
    pub col_stride: usize,
}

impl<'a> Mat<'a> {
    /// A row-major `rows × cols` matrix whose rows are `stride` apart.
    pub fn rows(data: &'a [f32], rows: usize, cols: usize, stride: usize) -> Self {
        Mat { data, rows, cols, row_stride: stride, col_stride: 1 }
    }

    /// The transpose of a row-major `rows × cols` matrix whose rows are `stride` apart.
    pub fn transposed(data: &'a [f32], rows: usize, cols: usize, stride: usize) -> Self {
        Mat { data, rows: cols, cols: rows, row_stride: 1, col_stride: stride }
    }

    fn last_index(&self) -> usize {
        if self.rows == 0 || self.cols == 0 {
            0
        } else {
            (self.rows - 1) * self.row_stride + (self.cols - 1) * self.col_stride
        }
    }
}

/// C (`a.rows × b.cols`, row-major, rows `ldc` apart) = β·C + A·B, where B
/// is row-major (`b.col_stride == 1`). β is 0 (overwrite) or 1 (accumulate:
/// the product's sums, each from zero, added to C).
///
/// # Panics
///
/// When the inner dimensions differ, B is not row-major, β is neither 0 nor
/// 1, or a matrix does not fit its slice (these are programming errors, not
/// data errors).
pub fn gemm(a: Mat<'_>, b: Mat<'_>, beta: f32, c: &mut [f32], ldc: usize) {
    gemm_on(isa(), a, b, Start::of(beta), c, ldc)
}

/// [`gemm`] on the path of `isa` rather than the process's: for comparing
/// the paths side by side in one run.
///
/// # Panics
///
/// As [`gemm`], and when the CPU cannot run `isa`.
pub fn gemm_with(isa: Isa, a: Mat<'_>, b: Mat<'_>, beta: f32, c: &mut [f32], ldc: usize) {
    assert!(isa.is_supported(), "this CPU has no {isa}");
    gemm_on(isa, a, b, Start::of(beta), c, ldc)
}

/// C += A·B with each element's chain of fused multiply-adds starting from
/// C's value, not from zero: the bits of a loop that adds `a[i][p]·b[p][j]`
/// into `c[i][j]` directly, p in order. A product cut along k into calls
/// (k = 0..64, then 64..128, ...) gives the bits of one call over all of k,
/// which [`gemm`]'s β = 1 does not. `isa`: as [`gemm_with`].
///
/// # Panics
///
/// As [`gemm_with`].
pub fn gemm_chain_with(isa: Isa, a: Mat<'_>, b: Mat<'_>, c: &mut [f32], ldc: usize) {
    assert!(isa.is_supported(), "this CPU has no {isa}");
    gemm_on(isa, a, b, Start::Chain, c, ldc)
}

/// Where each element's sum starts, and what becomes of C's old value.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Start {
    /// From zero; C overwritten (β = 0).
    Zero,
    /// From zero; added to C at the end (β = 1).
    Add,
    /// From C's value, which the sum replaces.
    Chain,
}

impl Start {
    fn of(beta: f32) -> Start {
        assert!(beta == 0.0 || beta == 1.0, "β must be 0 or 1, not {beta}");
        if beta == 0.0 { Start::Zero } else { Start::Add }
    }
}

/// [`gemm`] on `isa`, which the CPU has (the process's, or one checked by
/// [`gemm_with`]), so that the products of an update ask the CPU nothing.
fn gemm_on(isa: Isa, a: Mat<'_>, b: Mat<'_>, beta: Start, c: &mut [f32], ldc: usize) {
    let (m, k, n) = (a.rows, a.cols, b.cols);
    assert_eq!(b.rows, k, "inner dimensions differ");
    assert_eq!(b.col_stride, 1, "B must be row-major");
    if m == 0 || n == 0 {
        return;
    }
    if k == 0 {
        for i in 0..m {
            if beta == Start::Zero {
                c[i * ldc..i * ldc + n].fill(0.0);
            }
        }
        return;
    }
    assert!(a.last_index() < a.data.len() && b.last_index() < b.data.len());
    assert!((m - 1) * ldc + n <= c.len() && ldc >= n);
    let (pa, pb, pc) = (a.data.as_ptr(), b.data.as_ptr(), c.as_mut_ptr());
    match isa {
        #[cfg(target_arch = "x86_64")]
        // SAFETY: the CPU has AVX-512F and FMA (checked), and every index the
        // tiles touch lies within the slices (checked above).
        Isa::Avx512 => unsafe {
            avx512::gemm(m, n, k, pa, a.row_stride, a.col_stride, pb, b.row_stride, beta, pc, ldc)
        },
        #[cfg(target_arch = "x86_64")]
        // SAFETY: as above, with AVX2 and FMA.
        Isa::Avx2 => unsafe {
            avx2::gemm(m, n, k, pa, a.row_stride, a.col_stride, pb, b.row_stride, beta, pc, ldc)
        },
        // SAFETY: the indices lie within the slices (checked above).
        _ => unsafe {
            generic::<4, 8>(m, n, k, pa, a.row_stride, a.col_stride, pb, b.row_stride, beta, pc, ldc)
        },
    }
}

/// The tile loop in plain Rust: `MR × NR` tiles (edges handled by bounds).
///
/// # Safety
///
/// Every (i, p) of A and (p, j) of B and (i, j) of C for i < m, p < k, j < n
/// must lie inside the allocations behind the pointers.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
unsafe fn generic<const MR: usize, const NR: usize>(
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
    let mut i0 = 0;
    while i0 < m {
        let rows = (m - i0).min(MR);
        let mut j0 = 0;
        while j0 < n {
            let cols = (n - j0).min(NR);
            let mut acc = [[0f32; NR]; MR];
            if beta == Start::Chain {
                for (i, row) in acc.iter_mut().enumerate().take(rows) {
                    for (j, slot) in row.iter_mut().enumerate().take(cols) {
                        // SAFETY: (i0 + i, j0 + j) is inside C.
                        *slot = unsafe { *c.add((i0 + i) * ldc + j0 + j) };
                    }
                }
            }
            for p in 0..k {
                let mut bv = [0f32; NR];
                for (j, slot) in bv.iter_mut().enumerate().take(cols) {
                    // SAFETY: (p, j0 + j) is inside B (the caller's contract).
                    *slot = unsafe { *b.add(p * ldb + j0 + j) };
                }
                for (i, row) in acc.iter_mut().enumerate().take(rows) {
                    // SAFETY: (i0 + i, p) is inside A.
                    let ai = unsafe { *a.add((i0 + i) * ars + p * acs) };
                    for (slot, &bj) in row.iter_mut().zip(&bv) {
                        *slot = ai.mul_add(bj, *slot);
                    }
                }
            }
            for (i, row) in acc.iter().enumerate().take(rows) {
                for (j, &v) in row.iter().enumerate().take(cols) {
                    // SAFETY: (i0 + i, j0 + j) is inside C.
                    unsafe {
                        let out = c.add((i0 + i) * ldc + j0 + j);
                        *out = if beta == Start::Add { *out + v } else { v };
                    }
                }
            }
            j0 += NR;
        }
        i0 += MR;
    }
}

/// `$tile::<R, $generics..>($args..)` with the const `R` equal to the
/// runtime row count `$rows` (listed), any other count taking `$last`: how
/// a tile loop reaches the register tile of its last, shorter strip.
#[cfg(target_arch = "x86_64")]
macro_rules! with_rows {
    (@call $tile:ident, $r:literal, [$($g:tt)*], ($($arg:expr),*)) => {
        $tile::<$r, $($g)*>($($arg),*)
    };
    ($rows:expr, [$($r:literal)*], $last:literal, $tile:ident, $generics:tt, $args:tt) => {
        match $rows {
            $($r => with_rows!(@call $tile, $r, $generics, $args),)*
            _ => with_rows!(@call $tile, $last, $generics, $args),
        }
    };
}

#[cfg(target_arch = "x86_64")]
mod avx512 {
    use std::arch::x86_64::*;

    use super::Start;

    /// Lanes `0..width` of a vector of 16 kept.
    #[inline(always)]
    fn lane_mask(width: usize) -> __mmask16 {
        if width >= 16 { 0xFFFF } else { ((1u32 << width) - 1) as u16 }
    }

    /// Tiles of 12 × 32 (24 accumulators of the 32 registers), or of 24 × 16
    /// where at most 16 columns remain (the heads' 9 and the narrow KAN
    /// products, whose 32-wide tile was more than half padding: 1.08–1.8×
    /// their rate on Zen 5); the last columns through masked loads and
    /// stores, each element one chain of fused multiply-adds in the order
    /// of p, as on every other path. B is read where it lies: packing its
    /// 32-wide panels as AVX2 does (rows walked in chunks, every panel over
    /// a chunk) was measured level on Zen 5 (about 210 GFLOP/s either way,
    /// 90 % of the peak), so it was not kept.
    ///
    /// # Safety
    ///
    /// The CPU must have AVX-512F and FMA, and every element the product
    /// reads or writes must lie inside the allocations behind the pointers.
    #[target_feature(enable = "avx512f,fma")]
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
        // SAFETY: every tile below covers rows and columns inside the
        // matrices (the contract), its edges through masks.
        unsafe {
            let mut j0 = 0;
            while j0 < n {
                let w = (n - j0).min(32);
                let (tb, tall) = (b.add(j0), if w > 16 { 12 } else { 24 });
                let mut i0 = 0;
                while i0 < m {
                    let (rows, ta, tc) = ((m - i0).min(tall), a.add(i0 * ars), c.add(i0 * ldc + j0));
                    if w > 16 {
                        rows_of::<2>(rows, k, ta, ars, acs, tb, ldb, beta, tc, ldc, w);
                    } else {
                        rows_of::<1>(rows, k, ta, ars, acs, tb, ldb, beta, tc, ldc, w);
                    }
                    i0 += tall;
                }
                j0 += 32;
            }
        }
    }

    /// One tile of `rows` rows (1 to 12) and two vectors of columns, or
    /// (`NV` = 1) of 1 to 24 rows and one vector, `width` columns kept.
    ///
    /// # Safety
    ///
    /// As [`gemm`], for the tile's rows and kept columns.
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    unsafe fn rows_of<const NV: usize>(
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
                with_rows!(rows, [1 2 3 4 5 6 7 8 9 10 11], 12, tile, [2], (k, a, ars, acs, b, ldb, beta, c, ldc, width))
            } else {
                with_rows!(
                    rows,
                    [1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23],
                    24,
                    tile,
                    [1],
                    (k, a, ars, acs, b, ldb, beta, c, ldc, width)
                )
            }
        }
    }

    /// One `R × 16·NV` tile of C: `R` broadcasts of A against `NV` (masked)
    /// vector loads of B per step of k, each element one chain of fused
    /// multiply-adds in the order of p.
    ///
    /// # Safety
    ///
    /// As [`gemm`], for the tile's `R` rows and its first `width` columns.
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    unsafe fn tile<const R: usize, const NV: usize>(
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
        const { assert!(R * NV <= 24, "more accumulators than registers") };
        let masks: [__mmask16; NV] = std::array::from_fn(|v| lane_mask(width.saturating_sub(16 * v)));
        // SAFETY: every pointer offset below stays inside the tile's rows of
        // A, its rows of B and the columns the masks keep (the contract).
        unsafe {
            let mut acc = [[_mm512_setzero_ps(); NV]; R];
            if beta == Start::Chain {
                for (i, row) in acc.iter_mut().enumerate() {
                    for v in 0..NV {
                        row[v] = _mm512_maskz_loadu_ps(masks[v], c.add(i * ldc + 16 * v));
                    }
                }
            }
            let (mut pa, mut pb) = (a, b);
            for _ in 0..k {
                let mut bv = [_mm512_setzero_ps(); NV];
                for v in 0..NV {
                    bv[v] = _mm512_maskz_loadu_ps(masks[v], pb.add(16 * v));
                }
                for (i, row) in acc.iter_mut().enumerate() {
                    let ai = _mm512_set1_ps(*pa.add(i * ars));
                    for v in 0..NV {
                        row[v] = _mm512_fmadd_ps(ai, bv[v], row[v]);
                    }
                }
                pa = pa.add(acs);
                pb = pb.add(ldb);
            }
            for (i, row) in acc.iter().enumerate() {
                let out = c.add(i * ldc);
                for v in 0..NV {
                    let (mut r, dst) = (row[v], out.add(16 * v));
                    if beta == Start::Add {
                        r = _mm512_add_ps(_mm512_maskz_loadu_ps(masks[v], dst), r);
                    }
                    _mm512_mask_storeu_ps(dst, masks[v], r);
                }
            }
        }
    }
}

#[cfg(target_arch = "x86_64")]
mod avx2;

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn naive(a: Mat<'_>, b: Mat<'_>) -> Vec<f32> {
        let mut c = vec![0f32; a.rows * b.cols];
        for i in 0..a.rows {
            for p in 0..a.cols {
                let av = a.data[i * a.row_stride + p * a.col_stride];
                for j in 0..b.cols {
                    c[i * b.cols + j] += av * b.data[p * b.row_stride + j];
                }
            }
        }
        c
    }

    /// Every kernel this CPU can run, the dispatched one first.
    fn kernels() -> Vec<Isa> {
        let mut out = vec![isa()];
        out.extend(Isa::available().into_iter().filter(|&other| other != isa()));
        out
    }

    fn check(m: usize, n: usize, k: usize, transposed: bool, beta: f32, ldc_pad: usize, seed: u64) {
        let value = |i: u64, salt: u64| {
            (((i ^ salt).wrapping_mul(0x9E37_79B9_7F4A_7C15) >> 40) % 2001) as f32 / 1000.0 - 1.0
        };
        let data: Vec<f32> = (0..(m * k + 7) as u64).map(|i| value(i, seed)).collect();
        let bdata: Vec<f32> = (0..(k * n + 5) as u64).map(|i| value(i, seed ^ 0xABCD)).collect();
        let a = if transposed { Mat::transposed(&data, k, m, m) } else { Mat::rows(&data, m, k, k) };
        let b = Mat::rows(&bdata, k, n, n);
        let expected = naive(a, b);
        let ldc = n + ldc_pad;
        let mut first_bits: Option<Vec<u32>> = None;
        for kernel in kernels() {
            let name = kernel.name();
            let mut c = vec![if beta == 1.0 { 1.0 } else { f32::NAN }; m.max(1) * ldc];
            gemm_with(kernel, a, b, beta, &mut c, ldc);
            // Every path sums in the same order: the same bits.
            let bits: Vec<u32> = c.iter().map(|v| v.to_bits()).collect();
            match &first_bits {
                None => first_bits = Some(bits),
                Some(first) => assert!(
                    *first == bits,
                    "{name} {m}x{n}x{k} (transposed {transposed}, beta {beta}) differs in bits from {}",
                    isa().name()
                ),
            }
            for i in 0..m {
                for j in 0..n {
                    let (got, want) = (c[i * ldc + j], expected[i * n + j] + beta);
                    assert!(
                        (got - want).abs() <= 1e-4 * (1.0 + want.abs()),
                        "{name} {m}x{n}x{k} (transposed {transposed}, beta {beta}) at ({i}, {j}): {got} vs {want}"
                    );
                }
                // Padding between rows of C is never written.
                for j in n..ldc {
                    let pad = c[i * ldc + j];
                    assert!(pad.is_nan() || pad == 1.0, "{name}: wrote the padding of row {i}");
                }
            }
        }
    }

    #[test]
    fn the_update_shapes_and_the_edges_match_the_naive_product() {
        let shapes = [
            (1, 1, 1),
            (13, 33, 7),
            (24, 64, 369),
            (5, 9, 64),
            (769, 17, 3),
            (12, 32, 0),
            (3321, 7, 48),
            (25, 24, 5),
            (7, 8, 3),
            (6, 16, 2),
            // From 48 rows on, AVX2 packs B's whole 16-wide panels: exactly
            // there, a chunk and a strip cut short, a partial wide block
            // after the panels, a one-vector tail after them.
            (48, 64, 9),
            (197, 30, 11),
            (203, 70, 37),
            (96, 16, 5),
            // AVX-512 takes a last block of at most 16 columns in tiles of
            // 24 rows: two whole and one cut short.
            (50, 41, 6),
            // A read transposed, from 48 rows and two blocks of k on: the
            // product cut along k (a block cut short last), β = 1 summing
            // into the scratch first.
            (100, 40, 300),
            (53, 16, 256),
            // A last block of 9 to 15 columns packed with zeros past its
            // width: alone (the heads), after a whole panel, and cut along k.
            (768, 9, 64),
            (60, 25, 10),
            (64, 9, 300),
        ];
        for &(m, n, k) in &shapes {
            for transposed in [false, true] {
                for beta in [0.0, 1.0] {
                    check(m, n, k, transposed, beta, 0, 1);
                }
            }
        }
    }

    /// `gemm_chain_with` over k cut in two at `cut` against `c[i][j] =
    /// a·b + c[i][j]` looped in the order of p: the same bits on every path.
    fn check_chain(m: usize, n: usize, k: usize, cut: usize, ldc_pad: usize, seed: u64, transposed: bool) {
        let value = |i: u64, salt: u64| {
            (((i ^ salt).wrapping_mul(0x9E37_79B9_7F4A_7C15) >> 40) % 2001) as f32 / 1000.0 - 1.0
        };
        let data: Vec<f32> = (0..(m * k) as u64).map(|i| value(i, seed)).collect();
        let bdata: Vec<f32> = (0..(k * n) as u64).map(|i| value(i, seed ^ 0xABCD)).collect();
        let ldc = n + ldc_pad;
        let start: Vec<f32> = (0..(m * ldc) as u64).map(|i| value(i, seed ^ 0x5EED) * 3.0).collect();
        let mut want = start.clone();
        for i in 0..m {
            for p in 0..k {
                for j in 0..n {
                    let av = if transposed { data[p * m + i] } else { data[i * k + p] };
                    want[i * ldc + j] = av.mul_add(bdata[p * n + j], want[i * ldc + j]);
                }
            }
        }
        for kernel in kernels() {
            let mut c = start.clone();
            for (lo, hi) in [(0, cut.min(k)), (cut.min(k), k)] {
                // Columns lo..hi of A (row-major, rows k apart, or its
                // transpose stored: columns m apart), rows lo..hi of B.
                let (at, row_stride, col_stride) = if transposed { (lo * m, 1, m) } else { (lo, k, 1) };
                let a =
                    Mat { data: &data[at.min(data.len())..], rows: m, cols: hi - lo, row_stride, col_stride };
                let b = Mat::rows(&bdata[lo * n..], hi - lo, n, n);
                gemm_chain_with(kernel, a, b, &mut c, ldc);
            }
            let differ = c.iter().zip(&want).position(|(x, y)| x.to_bits() != y.to_bits());
            assert!(differ.is_none(), "{} chain {m}x{n}x{k} cut at {cut}: element {differ:?}", kernel.name());
        }
    }

    #[test]
    fn a_chain_cut_along_k_gives_the_bits_of_one_loop_into_c() {
        for &(m, n, k, cut) in &[
            (9, 64, 128, 60),
            (1, 64, 17, 5),
            (48, 64, 9, 4),
            (13, 33, 7, 7),
            (50, 41, 6, 0),
            (203, 70, 37, 20),
            // A transposed, a half long enough to be cut along k inside.
            (60, 48, 400, 13),
            (70, 9, 300, 0),
        ] {
            check_chain(m, n, k, cut, 0, 3, false);
            check_chain(m, n, k, cut, 2, 4, false);
            check_chain(m, n, k, cut, 1, 5, true);
        }
    }

    proptest! {
        #[test]
        fn any_shape_matches_the_naive_product(
            m in 1usize..120, n in 1usize..70, k in 0usize..40,
            transposed: bool, accumulate: bool, ldc_pad in 0usize..3, seed: u64,
        ) {
            check(m, n, k, transposed, if accumulate { 1.0 } else { 0.0 }, ldc_pad, seed);
        }
    }
}
