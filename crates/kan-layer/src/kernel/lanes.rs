//! Fixed-width views of a lane run and the spline rows' sum that the
//! narrow and wide paths both add through.

use crate::bases::MAX_NONZERO;

/// `acc` += Σₘ cₘ[r]·w_{row+m}, m in order, over lanes `column..column + W`
/// of an input's weight block (rows `w` apart): the spline part of an
/// entry's output (c the bases' values) or of its input gradient's basis
/// sums (c their derivatives). The cubic case is spelled out with its four
/// rows as one slice at fixed offsets, so `acc` stays in registers and the
/// index checks fold away (looped over the bases, the sums went through
/// the stack for every basis).
#[inline(always)]
#[allow(clippy::too_many_arguments)]
pub(super) fn add_spline_rows<const W: usize>(
    acc: &mut [f32; W],
    block: &[f32],
    row: usize,
    w: usize,
    column: usize,
    coefs: &[&[f32]; MAX_NONZERO],
    r: usize,
    k1: usize,
) {
    if k1 == 4 {
        let rows4 = &block[row * w + column..][..3 * w + W];
        let (w1, w2, w3, w4) =
            (lanes::<W>(rows4, 0), lanes::<W>(rows4, w), lanes::<W>(rows4, 2 * w), lanes::<W>(rows4, 3 * w));
        let (c0, c1, c2, c3) = (coefs[0][r], coefs[1][r], coefs[2][r], coefs[3][r]);
        for l in 0..W {
            acc[l] = c3.mul_add(w4[l], c2.mul_add(w3[l], c1.mul_add(w2[l], c0.mul_add(w1[l], acc[l]))));
        }
    } else {
        let w_rows = &block[row * w + column..][..(k1 - 1) * w + W];
        for (m, c) in coefs.iter().take(k1).map(|p| p[r]).enumerate() {
            let wm = lanes::<W>(w_rows, m * w);
            for l in 0..W {
                acc[l] = c.mul_add(wm[l], acc[l]);
            }
        }
    }
}

/// `W` lanes of a slice from `at`.
#[inline(always)]
pub(super) fn lanes<const W: usize>(v: &[f32], at: usize) -> &[f32; W] {
    v[at..at + W].try_into().expect("a panel lies inside the row")
}

#[inline(always)]
pub(super) fn lanes_mut<const W: usize>(v: &mut [f32], at: usize) -> &mut [f32; W] {
    (&mut v[at..at + W]).try_into().expect("a panel lies inside the row")
}
