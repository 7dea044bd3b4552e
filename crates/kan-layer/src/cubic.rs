//! The f32 feature path of the default layer (cubic splines on uniform
//! knots): straight passes over per-input arrays that the compiler
//! vectorises, each compiled once per instruction set through
//! [`multiversion`]. Safe code: the conversions it needs without
//! `as`'s lane-by-lane saturation ([`truncate_to_i32`], and the one inside
//! the polynomial exp) live in [`crate::simd`].

use crate::BaseActivation;
use crate::bases::{LayerKnots, UniformF32};
use crate::layout::{CompactFeatures, OFF_GRID, for_row_blocks};
use crate::simd::{Kernel, exp_f32, multiversion, truncate_to_i32};

/// Per-row buffers of the f32 cubic path: the per-input work is done in
/// straight passes over arrays (which the compiler vectorises), and only
/// the final scatter into the feature layout is scalar.
struct CubicScratch {
    activation: Vec<f32>,
    span: Vec<i32>,
    values: [Vec<f32>; 4],
}

impl CubicScratch {
    fn new(n_in: usize) -> Self {
        CubicScratch {
            activation: vec![0.0; n_in],
            span: vec![0; n_in],
            values: std::array::from_fn(|_| vec![0.0; n_in]),
        }
    }

    #[inline(always)]
    fn fill(
        &mut self,
        x: &[f32],
        origin: &[f32],
        inv_h: &[f32],
        last_position: f32,
        activation: BaseActivation,
    ) {
        let n = x.len();
        let (x, origin, inv_h) = (&x[..n], &origin[..n], &inv_h[..n]);
        let act = &mut self.activation[..n];
        match activation {
            BaseActivation::Silu => {
                for i in 0..n {
                    act[i] = x[i] / (1.0 + exp_f32(-x[i]));
                }
            }
            BaseActivation::Relu => {
                for i in 0..n {
                    act[i] = x[i].max(0.0);
                }
            }
            BaseActivation::Identity => act.copy_from_slice(x),
        }
        let span = &mut self.span[..n];
        let [v0, v1, v2, v3] = &mut self.values;
        let (v0, v1, v2, v3) = (&mut v0[..n], &mut v1[..n], &mut v2[..n], &mut v3[..n]);
        for i in 0..n {
            let (first, v, _) = cubic_entry::<false>(x[i], origin[i], inv_h[i], last_position);
            // Outside the grid every basis is 0: span −1 marks it.
            span[i] = if first == OFF_GRID { -1 } else { first + 3 };
            (v0[i], v1[i], v2[i], v3[i]) = (v[0], v[1], v[2], v[3]);
        }
    }

    fn scatter(&self, out_row: &mut [f32], width: usize, n_bases: usize) {
        let [v0, v1, v2, v3] = &self.values;
        for (i, slot) in out_row.chunks_exact_mut(width).enumerate() {
            slot[0] = self.activation[i];
            let span = self.span[i];
            if span < 0 {
                continue;
            }
            // Basis span − 3 + m goes to slot span − 2 + m.
            let values = [v0[i], v1[i], v2[i], v3[i]];
            for (m, &value) in values.iter().enumerate() {
                let index = span as usize + m;
                if index >= 3 && index - 3 < n_bases {
                    slot[index - 2] = value;
                }
            }
        }
    }
}

/// The f32 features of the default layer (cubic splines on uniform knots),
/// computed in f32 throughout: every f32 forward of such a layer, training
/// and decisions alike, where the generic f64 evaluation dominated the time.
/// `None` when the layer's knots are not all uniform or the order is not 3.
pub(crate) fn uniform_cubic_features(
    knots: &LayerKnots,
    activation: BaseActivation,
    xs: &[f32],
) -> Option<Vec<f32>> {
    if knots.order != 3 {
        return None;
    }
    let UniformF32 { origin, inv_h } = knots.uniform_f32.as_ref()?;
    let (n_in, n_bases) = (knots.n_in, knots.n_bases());
    let width = n_bases + 1;
    let last_position = (knots.n_knots - 1) as f32;
    let mut out = vec![0f32; xs.len() * width];
    for_row_blocks(xs, &mut out, n_in, n_in * width, |xs, out| {
        let mut scratch = CubicScratch::new(n_in);
        for (x_row, out_row) in xs.chunks_exact(n_in).zip(out.chunks_exact_mut(n_in * width)) {
            let scratch = &mut scratch;
            multiversion(CubicFill { scratch, x_row, origin, inv_h, last_position, activation });
            scratch.scatter(out_row, width, n_bases);
        }
    });
    Some(out)
}

/// One row of [`CubicScratch::fill`], compiled per instruction set.
struct CubicFill<'a> {
    scratch: &'a mut CubicScratch,
    x_row: &'a [f32],
    origin: &'a [f32],
    inv_h: &'a [f32],
    last_position: f32,
    activation: BaseActivation,
}

impl Kernel for CubicFill<'_> {
    #[inline(always)]
    fn run(self) {
        let CubicFill { scratch, x_row, origin, inv_h, last_position, activation } = self;
        scratch.fill(x_row, origin, inv_h, last_position, activation);
    }
}

/// The compact features of the input-major block `xt` (`n_in × rows`) for
/// the default layer (cubic splines on uniform knots) in f32; `false` when
/// the layer is not one (the caller then evaluates the general recursion).
/// `out` must be sized by [`CompactFeatures::resize`] for `xt.len()` entries.
pub(crate) fn uniform_cubic_compact(
    knots: &LayerKnots,
    activation: BaseActivation,
    xt: &[f32],
    rows: usize,
    derivs: bool,
    out: &mut CompactFeatures,
) -> bool {
    if knots.order != 3 {
        return false;
    }
    let Some(uniform) = knots.uniform_f32.as_ref() else { return false };
    let last = (knots.n_knots - 1) as f32;
    multiversion(CubicCols { xt, rows, uniform, last, activation, derivs, out });
    true
}

struct CubicCols<'a> {
    xt: &'a [f32],
    rows: usize,
    uniform: &'a UniformF32,
    last: f32,
    activation: BaseActivation,
    derivs: bool,
    out: &'a mut CompactFeatures,
}

impl Kernel for CubicCols<'_> {
    #[inline(always)]
    fn run(self) {
        let CubicCols { xt, rows, uniform, last, activation, derivs, out } = self;
        if derivs {
            cubic_compact_cols::<true>(xt, rows, uniform, last, activation, out);
        } else {
            cubic_compact_cols::<false>(xt, rows, uniform, last, activation, out);
        }
    }
}

/// The compact features (and, with `DERIVS`, their derivatives) of the
/// input-major block `xt` (`n_in × rows`) on uniform cubic knots, in f32.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn cubic_compact_cols<const DERIVS: bool>(
    xt: &[f32],
    rows: usize,
    uniform: &UniformF32,
    last_position: f32,
    activation: BaseActivation,
    out: &mut CompactFeatures,
) {
    let len = out.len;
    let CompactFeatures { act, dact, first, values, derivs, .. } = out;
    let x_len = xt.len();
    debug_assert!(x_len == len && len.is_multiple_of(rows.max(1)));
    let (v0, rest) = values.split_at_mut(len);
    let (v1, rest) = rest.split_at_mut(len);
    let (v2, v3) = rest.split_at_mut(len);
    let (d0, d1, d2, d3) = if DERIVS {
        let (d0, rest) = derivs.split_at_mut(len);
        let (d1, rest) = rest.split_at_mut(len);
        let (d2, d3) = rest.split_at_mut(len);
        (d0, d1, d2, d3)
    } else {
        Default::default()
    };
    // The activation (and its derivative) of every entry in one run over
    // the block: it does not depend on the input's knots, and a run of a
    // whole block keeps the exponential's vectors in flight, where a run
    // per input (16 rows for a team decision) waits on each one's latency.
    let (act, dact) = (&mut act[..len], if DERIVS { &mut dact[..len] } else { &mut [][..] });
    match activation {
        BaseActivation::Silu => {
            for (e, (a, &x)) in act.iter_mut().zip(xt).enumerate() {
                let sigma = 1.0 / (1.0 + exp_f32(-x));
                *a = x * sigma;
                if DERIVS {
                    dact[e] = sigma * (1.0 + x * (1.0 - sigma));
                }
            }
        }
        BaseActivation::Relu => {
            for (e, (a, &x)) in act.iter_mut().zip(xt).enumerate() {
                *a = x.max(0.0);
                if DERIVS {
                    dact[e] = if x > 0.0 { 1.0 } else { 0.0 };
                }
            }
        }
        BaseActivation::Identity => {
            act.copy_from_slice(xt);
            dact.fill(1.0);
        }
    }
    if rows == 1 {
        // One row: the inputs are the entries, so the bases run flat over
        // them (vectors of inputs), where the loop below would take each
        // input's one row alone.
        let n = len;
        let (origin, inv_h) = (&uniform.origin[..n], &uniform.inv_h[..n]);
        let (first, v0, v1, v2, v3) =
            (&mut first[..n], &mut v0[..n], &mut v1[..n], &mut v2[..n], &mut v3[..n]);
        for e in 0..n {
            let (f, v, d) = cubic_entry::<DERIVS>(xt[e], origin[e], inv_h[e], last_position);
            (first[e], v0[e], v1[e], v2[e], v3[e]) = (f, v[0], v[1], v[2], v[3]);
            if DERIVS {
                (d0[e], d1[e], d2[e], d3[e]) = (d[0], d[1], d[2], d[3]);
            }
        }
        return;
    }
    for input in 0..x_len / rows {
        let span = input * rows..(input + 1) * rows;
        let d: [&mut [f32]; 4] = if DERIVS {
            [&mut d0[span.clone()], &mut d1[span.clone()], &mut d2[span.clone()], &mut d3[span.clone()]]
        } else {
            Default::default()
        };
        let v = [&mut v0[span.clone()], &mut v1[span.clone()], &mut v2[span.clone()], &mut v3[span.clone()]];
        let (origin, inv_h) = (uniform.origin[input], uniform.inv_h[input]);
        cubic_column::<DERIVS>(&xt[span.clone()], origin, inv_h, last_position, &mut first[span], v, d);
    }
}

/// One input's column of [`cubic_compact_cols`]: span and the four bases
/// (and their derivatives) of every row. Taken as arguments, the slices are
/// known not to overlap; split from one buffer inside the loop over inputs,
/// they cost a run-time overlap check per input, which took about as long
/// as the work on a team decision's one vector of rows.
#[inline(always)]
fn cubic_column<const DERIVS: bool>(
    x: &[f32],
    origin: f32,
    inv_h: f32,
    last_position: f32,
    first: &mut [i32],
    [v0, v1, v2, v3]: [&mut [f32]; 4],
    [d0, d1, d2, d3]: [&mut [f32]; 4],
) {
    let rows = x.len();
    let (first, v0, v1, v2, v3) =
        (&mut first[..rows], &mut v0[..rows], &mut v1[..rows], &mut v2[..rows], &mut v3[..rows]);
    let (d0, d1, d2, d3) = if DERIVS {
        (&mut d0[..rows], &mut d1[..rows], &mut d2[..rows], &mut d3[..rows])
    } else {
        Default::default()
    };
    for r in 0..rows {
        let (f, v, d) = cubic_entry::<DERIVS>(x[r], origin, inv_h, last_position);
        (first[r], v0[r], v1[r], v2[r], v3[r]) = (f, v[0], v[1], v[2], v[3]);
        if DERIVS {
            (d0[r], d1[r], d2[r], d3[r]) = (d[0], d[1], d[2], d[3]);
        }
    }
}

/// One entry's span and four bases on uniform cubic knots (and, with
/// `DERIVS`, their derivatives; zeros without): `first` is the first
/// nonzero basis (span − 3), [`OFF_GRID`] off the grid. Both passes of
/// [`cubic_compact_cols`] take it, so they give the same bits.
#[inline(always)]
fn cubic_entry<const DERIVS: bool>(
    x: f32,
    origin: f32,
    inv_h: f32,
    last_position: f32,
) -> (i32, [f32; 4], [f32; 4]) {
    const SIXTH: f32 = 1.0 / 6.0;
    let position = (x - origin) * inv_h;
    let inside = position >= 0.0 && position < last_position;
    let p = if inside { position } else { 0.0 };
    let whole = truncate_to_i32(p);
    let u = p - whole as f32;
    let (v, w) = (1.0 - u, u * u);
    let first = if inside { whole - 3 } else { OFF_GRID };
    let values = [
        v * v * v * SIXTH,
        (3.0 * w * u - 6.0 * w + 4.0) * SIXTH,
        (-3.0 * w * u + 3.0 * w + 3.0 * u + 1.0) * SIXTH,
        w * u * SIXTH,
    ];
    let derivs = if DERIVS {
        [-0.5 * v * v * inv_h, (1.5 * w - 2.0 * u) * inv_h, (-1.5 * w + u + 0.5) * inv_h, 0.5 * w * inv_h]
    } else {
        [0.0; 4]
    };
    (first, values, derivs)
}
