//! The narrow kernels in AVX-512 intrinsics: rows in the lanes (a strip of
//! 32 rows is two vectors, or one of 16 for more than 8 outputs), one
//! accumulator per output and vector; basis j's values are gathered from
//! the k + 1 compact values by masked loads where `j − first = m`. The
//! arithmetic, and its order, is that of the portable code in `kernel`.

// The register tiles are indexed `acc[o][v]` on purpose: each loop walks
// one axis of a tile whose both axes the compiler must keep in registers,
// and the index form states that layout where zipped iterators would hide it.
#![allow(clippy::needless_range_loop)]

use std::arch::x86_64::*;

use crate::layout::Geometry;

/// # Safety
///
/// AVX-512F must be present; the slices must hold what `narrow_forward` checks.
#[target_feature(enable = "avx512f")]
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
    macro_rules! go {
        ($no:literal, $v:literal) => {
            // SAFETY: forwarded contract.
            unsafe { strips::<$no, $v>(g, n_in, rows, k1, nb, len, fused, act, first, values, out) }
        };
    }
    match g.n_out {
        n if n <= 4 && rows.is_multiple_of(32) => go!(4, 2),
        n if n <= 8 && rows.is_multiple_of(32) => go!(8, 2),
        n if n <= 8 => go!(8, 1),
        n if n <= 12 => go!(12, 1),
        _ => go!(16, 1),
    }
}

/// Basis `j`'s values over the `V` vectors of rows from entry `e0`.
///
/// # Safety
///
/// As [`forward`], for the entries `e0..e0 + 16·V` of every value array.
#[inline(always)]
unsafe fn basis<const V: usize>(
    j: i32,
    k1: usize,
    f: &[__m512i; V],
    values: *const f32,
    len: usize,
    e0: usize,
) -> [__m512; V] {
    // SAFETY: the contract.
    unsafe {
        let mut feature = [_mm512_setzero_ps(); V];
        for v in 0..V {
            let offset = _mm512_sub_epi32(_mm512_set1_epi32(j), f[v]);
            for m in 0..k1 {
                let mask = _mm512_cmpeq_epi32_mask(offset, _mm512_set1_epi32(m as i32));
                feature[v] = _mm512_mask_loadu_ps(feature[v], mask, values.add(m * len + e0 + 16 * v));
            }
        }
        feature
    }
}

#[inline(always)]
#[allow(clippy::too_many_arguments)]
unsafe fn strips<const NO: usize, const V: usize>(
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
    let w = g.width;
    let (act, first, values, fused) = (act.as_ptr(), first.as_ptr(), values.as_ptr(), fused.as_ptr());
    let mut lanes = [0f32; 16];
    // SAFETY: every offset stays within the slices (the caller's checks).
    unsafe {
        for r0 in (0..rows).step_by(16 * V) {
            let mut acc = [[_mm512_setzero_ps(); V]; NO];
            for i in 0..n_in {
                let e0 = i * rows + r0;
                let block = fused.add(g.input(i));
                let mut f = [_mm512_setzero_si512(); V];
                for v in 0..V {
                    let a = _mm512_loadu_ps(act.add(e0 + 16 * v));
                    f[v] = _mm512_loadu_si512(first.add(e0 + 16 * v).cast());
                    for o in 0..NO {
                        acc[o][v] = _mm512_fmadd_ps(a, _mm512_set1_ps(*block.add(o)), acc[o][v]);
                    }
                }
                let strip = std::slice::from_raw_parts(first.add(e0), 16 * V);
                for j in crate::layout::basis_range(strip, k1, nb) {
                    let feature = basis::<V>(j as i32, k1, &f, values, len, e0);
                    let wj = block.add(g.basis_row(j) * w);
                    for o in 0..NO {
                        let weight = _mm512_set1_ps(*wj.add(o));
                        for v in 0..V {
                            acc[o][v] = _mm512_fmadd_ps(feature[v], weight, acc[o][v]);
                        }
                    }
                }
            }
            for v in 0..V {
                for o in 0..NO {
                    _mm512_storeu_ps(lanes.as_mut_ptr(), acc[o][v]);
                    for (l, &value) in lanes.iter().enumerate() {
                        *out.get_unchecked_mut((r0 + 16 * v + l) * w + o) = value;
                    }
                }
            }
        }
    }
}

/// # Safety
///
/// AVX-512F must be present; the slices must hold what `narrow_backward` checks.
#[target_feature(enable = "avx512f")]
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
                backward_strips::<$no, $v>(g, n_in, rows, k1, nb, len, act, first, values, dyt, d_fused)
            }
        };
    }
    match g.n_out {
        n if n <= 4 && rows.is_multiple_of(32) => go!(4, 2),
        n if n <= 8 && rows.is_multiple_of(32) => go!(8, 2),
        n if n <= 8 => go!(8, 1),
        n if n <= 12 => go!(12, 1),
        _ => go!(16, 1),
    }
}

#[inline(always)]
#[allow(clippy::too_many_arguments)]
unsafe fn backward_strips<const NO: usize, const V: usize>(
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
    let w = g.width;
    let (act, first, values, dyt) = (act.as_ptr(), first.as_ptr(), values.as_ptr(), dyt.as_ptr());
    let mut lanes = [0f32; 16];
    // SAFETY: every offset stays within the slices (the caller's checks).
    unsafe {
        for i in 0..n_in {
            let d_block = d_fused.as_mut_ptr().add(g.input(i));
            for feature_index in 0..=nb {
                let mut partial = [[_mm512_setzero_ps(); V]; NO];
                for r0 in (0..rows).step_by(16 * V) {
                    let e0 = i * rows + r0;
                    let feature = if feature_index == 0 {
                        let mut a = [_mm512_setzero_ps(); V];
                        for v in 0..V {
                            a[v] = _mm512_loadu_ps(act.add(e0 + 16 * v));
                        }
                        a
                    } else {
                        let strip = std::slice::from_raw_parts(first.add(e0), 16 * V);
                        if !crate::layout::basis_range(strip, k1, nb).contains(&(feature_index - 1)) {
                            continue;
                        }
                        let mut f = [_mm512_setzero_si512(); V];
                        for v in 0..V {
                            f[v] = _mm512_loadu_si512(first.add(e0 + 16 * v).cast());
                        }
                        basis::<V>(feature_index as i32 - 1, k1, &f, values, len, e0)
                    };
                    for o in 0..NO {
                        for v in 0..V {
                            let dy = _mm512_loadu_ps(dyt.add(o * rows + r0 + 16 * v));
                            partial[o][v] = _mm512_fmadd_ps(feature[v], dy, partial[o][v]);
                        }
                    }
                }
                let row = if feature_index == 0 { 0 } else { g.basis_row(feature_index - 1) };
                for o in 0..NO {
                    // Lanes summed in the portable code's order: lane by lane, vector by vector.
                    let mut total = 0f32;
                    for v in 0..V {
                        _mm512_storeu_ps(lanes.as_mut_ptr(), partial[o][v]);
                        for &value in &lanes {
                            total += value;
                        }
                    }
                    *d_block.add(row * w + o) += total;
                }
            }
        }
    }
}
