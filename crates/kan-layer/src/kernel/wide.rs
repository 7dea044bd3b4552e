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
    for i in 0..n_in {
        let block = &fused[g.input(i)..g.input(i + 1)];
        let w0 = lanes::<W>(block, column);
        let entries = i * rows..(i + 1) * rows;
        let (act, first) = (&act[entries.clone()], &first[entries.clone()]);
        for r in 0..rows {
            let e = i * rows + r;
            let y = lanes_mut::<W>(out, r * w + column);
            let a = act[r];
            match spline_rows(g, first[r]) {
                Some(row) if k1 == 4 => {
                    let at = row * w + column;
                    let (w1, w2, w3, w4) = (
                        lanes::<W>(block, at),
                        lanes::<W>(block, at + w),
                        lanes::<W>(block, at + 2 * w),
                        lanes::<W>(block, at + 3 * w),
                    );
                    let (v0, v1, v2, v3) =
                        (values[e], values[len + e], values[2 * len + e], values[3 * len + e]);
                    for l in 0..W {
                        y[l] = v3.mul_add(
                            w4[l],
                            v2.mul_add(w3[l], v1.mul_add(w2[l], v0.mul_add(w1[l], a.mul_add(w0[l], y[l])))),
                        );
                    }
                }
                Some(row) => {
                    for l in 0..W {
                        y[l] = a.mul_add(w0[l], y[l]);
                    }
                    for m in 0..k1 {
                        let (v, wm) = (values[m * len + e], lanes::<W>(block, (row + m) * w + column));
                        for l in 0..W {
                            y[l] = v.mul_add(wm[l], y[l]);
                        }
                    }
                }
                None => {
                    for l in 0..W {
                        y[l] = a.mul_add(w0[l], y[l]);
                    }
                }
            }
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
    for i in 0..n_in {
        let block = &fused[g.input(i)..g.input(i + 1)];
        let d_block = &mut d_fused[g.input(i)..g.input(i + 1)];
        for r in 0..rows {
            let e = i * rows + r;
            let g0 = lanes::<W>(dy, r * w + column);
            let a = act[e];
            let row = spline_rows(g, first[e]);
            {
                let d0 = lanes_mut::<W>(d_block, column);
                for l in 0..W {
                    d0[l] = a.mul_add(g0[l], d0[l]);
                }
            }
            if let Some(row) = row {
                for m in 0..k1 {
                    let v = values[m * len + e];
                    let dm = lanes_mut::<W>(d_block, (row + m) * w + column);
                    for l in 0..W {
                        dm[l] = v.mul_add(g0[l], dm[l]);
                    }
                }
            }
            if want_dx {
                // Σ_o dy_o·(act'·w₀ₒ + Σₘ B'ₘ·wₘₒ), lanes summed in a fixed order.
                let w0 = lanes::<W>(block, column);
                let da = dact[e];
                let mut t = [0f32; W];
                for l in 0..W {
                    t[l] = da * w0[l];
                }
                if let Some(row) = row {
                    for m in 0..k1 {
                        let (dm, wm) = (derivs[m * len + e], lanes::<W>(block, (row + m) * w + column));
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
                dxt[e] += sums.iter().sum::<f32>();
            }
        }
    }
}
