//! The narrow path: strips of 16 or 32 rows against all outputs of a layer
//! with few of them, skipping the bases no row of a strip touches.

use super::*;
use crate::layout::{basis_range, strip_rows};

/// Basis `j`'s values over `S` rows: each row's value of its `m`-th nonzero
/// basis where `j = first + m`, else 0.
#[inline(always)]
pub(super) fn basis_lanes<const S: usize>(
    j: i32,
    k1: usize,
    first: &[i32; S],
    values: &[f32],
    len: usize,
    e0: usize,
) -> [f32; S] {
    let mut offset = [0i32; S];
    for l in 0..S {
        offset[l] = j - first[l];
    }
    let mut out = [0f32; S];
    for m in 0..k1 {
        let v = lanes::<S>(values, m * len + e0);
        for l in 0..S {
            out[l] = if offset[l] == m as i32 { v[l] } else { out[l] };
        }
    }
    out
}

/// y += a·b over `S` lanes.
#[inline(always)]
pub(super) fn fma_lanes<const S: usize>(y: &mut [f32; S], a: &[f32; S], b: f32) {
    for l in 0..S {
        y[l] = a[l].mul_add(b, y[l]);
    }
}

#[inline(always)]
pub(super) fn lanes_i32<const S: usize>(v: &[i32], at: usize) -> &[i32; S] {
    v[at..at + S].try_into().expect("a strip lies inside the block")
}

/// The narrow forward pass over a block of `rows` (a multiple of [`STRIP`])
/// rows: `out` (`rows × width`) = the outputs, accumulated in registers over
/// every input, 16 or 32 rows × up to 16 outputs at a time.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
pub(super) fn narrow_forward_impl(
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
        ($no:literal, $s:literal) => {
            narrow_forward_strips::<$no, $s>(g, n_in, rows, k1, nb, len, fused, act, first, values, out)
        };
    }
    match (g.n_out, strip_rows(g.n_out, rows)) {
        (w, 32) if w <= 4 => go!(4, 32),
        (_, 32) => go!(8, 32),
        (w, _) if w <= 8 => go!(8, 16),
        (w, _) if w <= 12 => go!(12, 16),
        _ => go!(16, 16),
    }
}

#[inline(always)]
#[allow(clippy::too_many_arguments)]
pub(super) fn narrow_forward_strips<const NO: usize, const S: usize>(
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
    for r0 in (0..rows).step_by(S) {
        let mut acc = [[0f32; S]; NO];
        for i in 0..n_in {
            let e0 = i * rows + r0;
            let block = &fused[g.input(i)..g.input(i + 1)];
            let a = lanes::<S>(act, e0);
            let w0 = lanes::<NO>(block, 0);
            for o in 0..NO {
                fma_lanes(&mut acc[o], a, w0[o]);
            }
            let f = lanes_i32::<S>(first, e0);
            for j in basis_range(f, k1, nb) {
                let feature = basis_lanes::<S>(j as i32, k1, f, values, len, e0);
                let wj = lanes::<NO>(block, g.basis_row(j) * w);
                for o in 0..NO {
                    fma_lanes(&mut acc[o], &feature, wj[o]);
                }
            }
        }
        for l in 0..S.min(rows - r0) {
            let y = &mut out[(r0 + l) * w..(r0 + l) * w + NO];
            for o in 0..NO {
                y[o] = acc[o][l];
            }
        }
    }
}

/// The narrow backward pass's weight gradient: `d_fused` += Σ_rows
/// features ⊗ dy, with dy output-major in `dyt` (`width × rows`, zero in
/// padding rows), as per-lane partial sums added up in a fixed order.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
pub(super) fn narrow_backward_impl(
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
        ($no:literal, $s:literal) => {
            narrow_backward_strips::<$no, $s>(g, n_in, rows, k1, nb, len, act, first, values, dyt, d_fused)
        };
    }
    match (g.n_out, strip_rows(g.n_out, rows)) {
        (w, 32) if w <= 4 => go!(4, 32),
        (_, 32) => go!(8, 32),
        (w, _) if w <= 8 => go!(8, 16),
        (w, _) if w <= 12 => go!(12, 16),
        _ => go!(16, 16),
    }
}

#[inline(always)]
#[allow(clippy::too_many_arguments)]
pub(super) fn narrow_backward_strips<const NO: usize, const S: usize>(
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
    for i in 0..n_in {
        let d_block = &mut d_fused[g.input(i)..g.input(i + 1)];
        // Feature 0 is the base activation, feature 1 + j basis j.
        for feature in 0..=nb {
            let mut partial = [[0f32; S]; NO];
            for r0 in (0..rows).step_by(S) {
                let e0 = i * rows + r0;
                let values_here = if feature == 0 {
                    *lanes::<S>(act, e0)
                } else {
                    let f = lanes_i32::<S>(first, e0);
                    if !basis_range(f, k1, nb).contains(&(feature - 1)) {
                        continue;
                    }
                    basis_lanes::<S>(feature as i32 - 1, k1, f, values, len, e0)
                };
                for (o, p) in partial.iter_mut().enumerate() {
                    let dy = lanes::<S>(dyt, o * rows + r0);
                    for l in 0..S {
                        p[l] = values_here[l].mul_add(dy[l], p[l]);
                    }
                }
            }
            let row = if feature == 0 { 0 } else { g.basis_row(feature - 1) };
            for o in 0..NO {
                d_block[row * w + o] += partial[o].iter().sum::<f32>();
            }
        }
    }
}

/// The narrow backward pass's input gradient, input-major into `dxt`
/// (`n_in × padded`): per entry Σ_o dy_o·(act'·w₀ₒ + Σₘ B'ₘ·wₘₒ).
#[inline(always)]
#[allow(clippy::too_many_arguments)]
pub(super) fn narrow_dx_impl(
    g: Geometry,
    n_in: usize,
    rows: usize,
    padded: usize,
    n_out: usize,
    k1: usize,
    len: usize,
    fused: &[f32],
    dact: &[f32],
    first: &[i32],
    derivs: &[f32],
    dy: &[f32],
    dxt: &mut [f32],
) {
    let w = g.width;
    assert!(k1 <= MAX_NONZERO && n_out <= LANES && w == LANES, "a narrow layer's entries");
    for i in 0..n_in {
        let block = &fused[g.input(i)..g.input(i + 1)];
        let w0 = lanes::<LANES>(block, 0);
        let entries = i * padded..i * padded + rows;
        let (dact, first) = (&dact[entries.clone()], &first[entries.clone()]);
        let dplanes: [&[f32]; MAX_NONZERO] = std::array::from_fn(|m| {
            if m < k1 { &derivs[m * len + entries.start..m * len + entries.end] } else { &[] }
        });
        let dxt = &mut dxt[entries.clone()];
        for (r, (&da, &f)) in dact.iter().zip(first).enumerate() {
            // Every output's act'·w₀ₒ + Σₘ B'ₘ·wₘₒ at once, one vector over
            // the row's 16 padded outputs: the same operations in the same
            // order as output by output, where the scalar chains took 3x
            // the time ([64, 9] at batch 768 on Zen 5).
            let mut t = [0f32; LANES];
            for l in 0..LANES {
                t[l] = da * w0[l];
            }
            if let Some(row) = spline_rows(g, f) {
                add_spline_rows(&mut t, block, row, w, 0, &dplanes, r, k1);
            }
            let mut total = 0f32;
            for (&g0, &t) in dy[r * n_out..(r + 1) * n_out].iter().zip(&t) {
                total = g0.mul_add(t, total);
            }
            dxt[r] = total;
        }
    }
}
