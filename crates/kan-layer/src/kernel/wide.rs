//! The wide path: a block of rows against 16-, 32- or 64-output panels of
//! the fused weight, input by input (layers with many outputs).

use super::*;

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
            match spline_rows(g, f) {
                Some(row) if k1 == 4 => {
                    // One slice of the four weight rows, so each row's
                    // panel is a fixed offset into it.
                    let rows4 = &block[row * w + column..][..3 * w + W];
                    let (w1, w2, w3, w4) = (
                        lanes::<W>(rows4, 0),
                        lanes::<W>(rows4, w),
                        lanes::<W>(rows4, 2 * w),
                        lanes::<W>(rows4, 3 * w),
                    );
                    let (v0, v1, v2, v3) = (planes[0][r], planes[1][r], planes[2][r], planes[3][r]);
                    for l in 0..W {
                        acc[l] = v3.mul_add(
                            w4[l],
                            v2.mul_add(w3[l], v1.mul_add(w2[l], v0.mul_add(w1[l], a.mul_add(w0[l], acc[l])))),
                        );
                    }
                }
                Some(row) => {
                    for l in 0..W {
                        acc[l] = a.mul_add(w0[l], acc[l]);
                    }
                    for (m, v) in planes.iter().take(k1).map(|p| p[r]).enumerate() {
                        let wm = lanes::<W>(block, (row + m) * w + column);
                        for l in 0..W {
                            acc[l] = v.mul_add(wm[l], acc[l]);
                        }
                    }
                }
                None => {
                    for l in 0..W {
                        acc[l] = a.mul_add(w0[l], acc[l]);
                    }
                }
            }
            *lanes_mut::<W>(out, r * w + column) = acc;
        }
    }
}

/// The backward pass of a block: `d_fused` += features ⊗ dy, and with
/// `dxt`, dL/dx input-major into it (`n_in × rows`).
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
) {
    // An empty `dxt`: no input gradient wanted.
    let want_dx = !dxt.is_empty();
    if want_dx {
        dxt[..n_in * rows].fill(0.0);
    }
    by_panels!(
        g.width,
        backward_panel,
        g,
        n_in,
        rows,
        k1,
        len,
        fused,
        act,
        dact,
        first,
        values,
        derivs,
        dy,
        d_fused,
        dxt,
        want_dx
    );
}

#[inline(always)]
#[allow(clippy::too_many_arguments)]
pub(super) fn backward_panel<const W: usize>(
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
    want_dx: bool,
    column: usize,
) {
    let w = g.width;
    assert!(k1 <= MAX_NONZERO, "more nonzero bases than a spline order allows");
    let dy = &dy[..rows * w];
    for i in 0..n_in {
        let block = &fused[g.input(i)..g.input(i + 1)];
        let w0 = *lanes::<W>(block, column);
        // The base weights' row apart from the spline rows (which start at
        // row 1), so each entry's spline rows are one slice of it.
        let (d_base, d_splines) = d_fused[g.input(i)..g.input(i + 1)].split_at_mut(w);
        let entries = i * rows..(i + 1) * rows;
        let (act, first) = (&act[entries.clone()], &first[entries.clone()]);
        // The activation's derivative and the bases' are there only where
        // an input gradient is wanted.
        let dact = if want_dx { &dact[entries.clone()] } else { &[][..] };
        let planes: [&[f32]; MAX_NONZERO] =
            std::array::from_fn(|m| plane(values, m, k1, len, entries.clone()));
        let dplanes: [&[f32]; MAX_NONZERO] =
            std::array::from_fn(|m| if want_dx { plane(derivs, m, k1, len, entries.clone()) } else { &[] });
        let dxt = if want_dx { &mut dxt[entries.clone()] } else { &mut [][..] };
        let d0 = lanes_mut::<W>(d_base, column);
        for (r, (&a, &f)) in act.iter().zip(first).enumerate() {
            let g0 = lanes::<W>(dy, r * w + column);
            let row = spline_rows(g, f);
            for l in 0..W {
                d0[l] = a.mul_add(g0[l], d0[l]);
            }
            if let Some(row) = row {
                let d_rows = &mut d_splines[(row - 1) * w + column..][..(k1 - 1) * w + W];
                for (m, v) in planes.iter().take(k1).map(|p| p[r]).enumerate() {
                    let dm = lanes_mut::<W>(d_rows, m * w);
                    for l in 0..W {
                        dm[l] = v.mul_add(g0[l], dm[l]);
                    }
                }
            }
            if want_dx {
                // Σ_o dy_o·(act'·w₀ₒ + Σₘ B'ₘ·wₘₒ), lanes summed in a fixed order.
                let (da, mut t) = (dact[r], [0f32; W]);
                for l in 0..W {
                    t[l] = da * w0[l];
                }
                if let Some(row) = row {
                    let w_rows = &block[row * w + column..][..(k1 - 1) * w + W];
                    for (m, dm) in dplanes.iter().take(k1).map(|p| p[r]).enumerate() {
                        let wm = lanes::<W>(w_rows, m * w);
                        for l in 0..W {
                            t[l] = dm.mul_add(wm[l], t[l]);
                        }
                    }
                }
                let mut sums = [0f32; LANES];
                for (t, g0) in t.chunks_exact(LANES).zip(g0.chunks_exact(LANES)) {
                    for l in 0..LANES {
                        sums[l] = g0[l].mul_add(t[l], sums[l]);
                    }
                }
                dxt[r] += sums.iter().sum::<f32>();
            }
        }
    }
}

/// Plane `m` of a block's features (`len` apart) at `entries`, or nothing past the `k1` planes.
#[inline(always)]
fn plane(of: &[f32], m: usize, k1: usize, len: usize, entries: std::ops::Range<usize>) -> &[f32] {
    if m < k1 { &of[m * len + entries.start..m * len + entries.end] } else { &[] }
}
