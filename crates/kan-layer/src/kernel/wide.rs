//! The wide path: a block of rows against 16-, 32- or 64-output panels of
//! the fused weight, input by input (layers with many outputs).

use fast_kernels::{Mat, gemm_chain_with};

use super::*;
use crate::layout::first_span;

/// `out` (`rows × width`) += the layer's outputs of a block, input by input.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
pub(super) fn forward_block_impl(
    g: Geometry,
    n_in: usize,
    rows: usize,
    k1: usize,
    len: usize,
    fused: &[f32],
    act: &[f32],
    first: &[i32],
    values: &[f32],
    out: &mut [f32],
) {
    by_panels!(g.width, forward_panel, g, n_in, rows, k1, len, fused, act, first, values, out);
}

#[inline(always)]
#[allow(clippy::too_many_arguments)]
pub(super) fn forward_panel<const W: usize>(
    g: Geometry,
    n_in: usize,
    rows: usize,
    k1: usize,
    len: usize,
    fused: &[f32],
    act: &[f32],
    first: &[i32],
    values: &[f32],
    out: &mut [f32],
    column: usize,
) {
    let w = g.width;
    assert!(k1 <= MAX_NONZERO, "more nonzero bases than a spline order allows");
    for i in 0..n_in {
        let block = &fused[g.input(i)..g.input(i + 1)];
        let w0 = *lanes::<W>(block, column);
        let entries = i * rows..(i + 1) * rows;
        let (act, first) = (&act[entries.clone()], &first[entries.clone()]);
        // The input's features and the block's outputs sliced once, each
        // entry's weight rows as one slice: the loop's index checks then
        // fold away, which halved the forward's time on Zen 5 (the same
        // sums in the same order).
        let planes: [&[f32]; MAX_NONZERO] =
            std::array::from_fn(|m| plane(values, m, k1, len, entries.clone()));
        let out = &mut out[..rows * w];
        for (r, (&a, &f)) in act.iter().zip(first).enumerate() {
            let mut acc = *lanes::<W>(out, r * w + column);
            for l in 0..W {
                acc[l] = a.mul_add(w0[l], acc[l]);
            }
            if let Some(row) = spline_rows(g, f) {
                add_spline_rows(&mut acc, block, row, w, column, &planes, r, k1);
            }
            *lanes_mut::<W>(out, r * w + column) = acc;
        }
    }
}

/// The backward pass of a block: `d_fused` += features ⊗ dy, and with
/// `dxt`, dL/dx input-major into it (`n_in × rows`). `dense` holds one
/// input's dense features and its gradient rows (at least
/// [`dense_len`] floats).
#[inline(always)]
#[allow(clippy::too_many_arguments)]
pub(super) fn backward_block_impl(
    g: Geometry,
    n_in: usize,
    rows: usize,
    k1: usize,
    len: usize,
    fused: &[f32],
    act: &[f32],
    dact: &[f32],
    first: &[i32],
    values: &[f32],
    derivs: &[f32],
    dy: &[f32],
    d_fused: &mut [f32],
    dxt: &mut [f32],
    dense: &mut [f32],
) {
    assert!(k1 <= MAX_NONZERO, "more nonzero bases than a spline order allows");
    weight_gradient(g, n_in, rows, k1, len, act, first, values, dy, d_fused, dense);
    // An empty `dxt`: no input gradient wanted.
    if !dxt.is_empty() {
        dxt[..n_in * rows].fill(0.0);
        by_panels!(g.width, dx_panel, g, n_in, rows, k1, len, fused, dact, first, derivs, dy, dxt);
    }
}

/// Floats of [`backward_block_impl`]'s `dense` for blocks of at most
/// `rows` rows.
pub(super) fn dense_len(g: Geometry, rows: usize) -> usize {
    g.rows_per_input * (rows + g.width)
}

/// `d_fused` += features ⊗ dy, input by input, as a product: the input's
/// base activation and the bases its rows touch (`first_span`'s rows, a
/// few more than the k + 1 each row has) are laid out densely, zero where a
/// row's bases are not, and multiplied with dy by [`gemm_chain_with`], each
/// gradient element's chain starting from its value in `d_fused`. A zero
/// feature adds an exact zero (for a finite dy, and a `d_fused` without
/// −0.0, which a zero may make +0.0), so the chains are those of adding
/// each row's nonzero features into the rows they touch, row by row, as the
/// kernel did before: the same bits, at the product's rate (the row-by-row
/// form loaded and stored k + 2 gradient rows for every row of the block:
/// 16–18 ms of a [369, 64, 64, 9] backward at batch 768 on Zen 5).
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn weight_gradient(
    g: Geometry,
    n_in: usize,
    rows: usize,
    k1: usize,
    len: usize,
    act: &[f32],
    first: &[i32],
    values: &[f32],
    dy: &[f32],
    d_fused: &mut [f32],
    dense: &mut [f32],
) {
    let (w, isa) = (g.width, simd::isa());
    let dy = Mat::rows(&dy[..rows * w], rows, w, w);
    assert!(dense.len() >= dense_len(g, rows), "a dense buffer too short for the block");
    let (features, grads) = dense.split_at_mut(g.rows_per_input * rows);
    for i in 0..n_in {
        let entries = i * rows..(i + 1) * rows;
        let (act, first) = (&act[entries.clone()], &first[entries.clone()]);
        let d_input = &mut d_fused[g.input(i)..g.input(i + 1)];
        // Row 0 the base activation, then the spline rows `row0..` the
        // block touches (none where every row is off the grid).
        let (row0, spline) = match first_span(first) {
            Some((lo, hi)) => (spline_rows(g, lo).expect("on the grid"), (hi - lo) as usize + k1),
            None => (1, 0),
        };
        let n = 1 + spline;
        let features = &mut features[..n * rows];
        features[..rows].copy_from_slice(act);
        features[rows..].fill(0.0);
        for (m, plane) in (0..k1).map(|m| plane(values, m, k1, len, entries.clone())).enumerate() {
            for (r, (&f, &v)) in first.iter().zip(plane).enumerate() {
                if let Some(row) = spline_rows(g, f) {
                    features[(1 + row - row0 + m) * rows + r] = v;
                }
            }
        }
        // The gradient rows side by side, so one product covers them.
        let grads = &mut grads[..n * w];
        grads[..w].copy_from_slice(&d_input[..w]);
        grads[w..].copy_from_slice(&d_input[row0 * w..(row0 + spline) * w]);
        gemm_chain_with(isa, Mat::rows(features, n, rows, rows), dy, grads, w);
        d_input[..w].copy_from_slice(&grads[..w]);
        d_input[row0 * w..(row0 + spline) * w].copy_from_slice(&grads[w..]);
    }
}

/// dL/dx of a block's panel of outputs, added into `dxt`:
/// Σ_o dy_o·(act'·w₀ₒ + Σₘ B'ₘ·wₘₒ), each row's lanes summed in a fixed order.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn dx_panel<const W: usize>(
    g: Geometry,
    n_in: usize,
    rows: usize,
    k1: usize,
    len: usize,
    fused: &[f32],
    dact: &[f32],
    first: &[i32],
    derivs: &[f32],
    dy: &[f32],
    dxt: &mut [f32],
    column: usize,
) {
    let w = g.width;
    let dy = &dy[..rows * w];
    for i in 0..n_in {
        let block = &fused[g.input(i)..g.input(i + 1)];
        let w0 = *lanes::<W>(block, column);
        let entries = i * rows..(i + 1) * rows;
        let (dact, first) = (&dact[entries.clone()], &first[entries.clone()]);
        let dplanes: [&[f32]; MAX_NONZERO] =
            std::array::from_fn(|m| plane(derivs, m, k1, len, entries.clone()));
        let dxt = &mut dxt[entries.clone()];
        for (r, (&da, &f)) in dact.iter().zip(first).enumerate() {
            let g0 = lanes::<W>(dy, r * w + column);
            let mut t = [0f32; W];
            for l in 0..W {
                t[l] = da * w0[l];
            }
            if let Some(row) = spline_rows(g, f) {
                add_spline_rows(&mut t, block, row, w, column, &dplanes, r, k1);
            }
            // Lane l of `sums` adds lane l of each 16-wide chunk, chunks in order.
            let mut sums = [0f32; LANES];
            for c in 0..W / LANES {
                let (gc, tc) = (lanes::<LANES>(g0, c * LANES), lanes::<LANES>(&t, c * LANES));
                for l in 0..LANES {
                    sums[l] = gc[l].mul_add(tc[l], sums[l]);
                }
            }
            // Without the barrier LLVM folds the lane sums into the sum of
            // the lanes below as 16 scalar chains a row (a zip of chunks,
            // or the sums through a buffer and a loop of their own, came
            // out the same way); kept as vectors, the input gradient of a
            // [369, 64] layer at batch 768 took 0.5-0.7x the time on Zen 5.
            let sums = std::hint::black_box(sums);
            dxt[r] += sums.iter().sum::<f32>();
        }
    }
}

/// Plane `m` of a block's features (`len` apart) at `entries`, or nothing past the `k1` planes.
#[inline(always)]
fn plane(of: &[f32], m: usize, k1: usize, len: usize, entries: std::ops::Range<usize>) -> &[f32] {
    if m < k1 { &of[m * len + entries.start..m * len + entries.end] } else { &[] }
}
