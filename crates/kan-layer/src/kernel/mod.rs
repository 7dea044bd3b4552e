//! [`KanKernel`]: one f32 KAN layer as kernels over plain slices, the
//! engine under [`KanLinear`](crate::KanLinear)'s f32 forward and backward
//! passes, for callers that keep their parameters in their own buffers (a
//! learner's flat parameter vector, say) and want no tensor graph.
//!
//! Of an input's G + k + 1 features (the base activation and the G + k
//! bases) at most k + 2 are nonzero, so a dense product of features and
//! weights spends almost half its work on zeros, and building the dense
//! features costs as much again. The kernels work on the nonzero features
//! only: input by input, each row adds `act·w₀ + Σₘ Bₘ·w_{first+m}` to its
//! output, where the input's k + 2 weight rows (a few KiB) stay in the L1
//! cache while every row of a 32-row block passes over them. The one
//! exception is a wide layer's weight gradient: added row by row it loads
//! and stores k + 2 gradient rows per row, so there an input's features
//! over the bases its block touches (all G + k where a block's rows spread
//! over the grid) are laid out densely and multiplied with dy at the
//! product's rate. The fused
//! weight pads each input's spline rows with k zero rows on both sides (so
//! the bases that fall off the ends of the grid need no test) and each row
//! to a multiple of 16 outputs (so the inner loops run over whole vectors).
//!
//! The inner loops are compiled for AVX-512, AVX2 and plain x86-64 (picked
//! at run time) from one source; each output is one chain of `mul_add` in
//! a fixed order, so every path, and every thread count, gives the same bits.

use crate::bases::{LayerKnots, MAX_NONZERO};
use crate::cubic::uniform_cubic_compact;
use crate::layout::{CompactFeatures, Geometry, OFF_GRID};
use crate::simd::{self, Kernel, multiversion};
use crate::{BaseActivation, KanConfig, KanError};

/// Defines a [`Kernel`]: a struct of a kernel function's arguments whose
/// `run` calls it, so that [`multiversion`] compiles the function once per
/// instruction set.
macro_rules! kernel_call {
    ($(#[$doc:meta])* $name:ident { $($arg:ident: $ty:ty),* $(,)? } => $imp:path) => {
        $(#[$doc])*
        pub(crate) struct $name<'a> {
            $(pub(crate) $arg: $ty),*
        }

        impl Kernel for $name<'_> {
            #[inline(always)]
            fn run(self) {
                let $name { $($arg),* } = self;
                $imp($($arg),*)
            }
        }
    };
}

kernel_call! {
    /// [`forward_block_impl`]'s call.
    ForwardBlock {
        g: Geometry, n_in: usize, rows: usize, k1: usize, len: usize,
        fused: &'a [f32], act: &'a [f32], first: &'a [i32], values: &'a [f32], out: &'a mut [f32],
    } => forward_block_impl
}

kernel_call! {
    /// [`backward_block_impl`]'s call.
    BackwardBlock {
        g: Geometry, n_in: usize, rows: usize, k1: usize, len: usize,
        fused: &'a [f32], act: &'a [f32], dact: &'a [f32], first: &'a [i32], values: &'a [f32],
        derivs: &'a [f32], dy: &'a [f32], d_fused: &'a mut [f32], dxt: &'a mut [f32], dense: &'a mut [f32],
    } => backward_block_impl
}

kernel_call! {
    /// [`narrow_forward_impl`]'s call (the portable narrow forward pass).
    NarrowForward {
        g: Geometry, n_in: usize, rows: usize, k1: usize, nb: usize, len: usize,
        fused: &'a [f32], act: &'a [f32], first: &'a [i32], values: &'a [f32], out: &'a mut [f32],
    } => narrow_forward_impl
}

kernel_call! {
    /// [`narrow_backward_impl`]'s call (the portable narrow weight gradient).
    NarrowBackward {
        g: Geometry, n_in: usize, rows: usize, k1: usize, nb: usize, len: usize,
        act: &'a [f32], first: &'a [i32], values: &'a [f32], dyt: &'a [f32], d_fused: &'a mut [f32],
    } => narrow_backward_impl
}

kernel_call! {
    /// [`narrow_dx_impl`]'s call.
    NarrowDx {
        g: Geometry, n_in: usize, rows: usize, padded: usize, n_out: usize, k1: usize, len: usize,
        fused: &'a [f32], dact: &'a [f32], first: &'a [i32], derivs: &'a [f32], dy: &'a [f32],
        dxt: &'a mut [f32],
    } => narrow_dx_impl
}

/// Rows per block: the block's outputs (128 × 64 floats) stay in L1.
pub(crate) const BLOCK_ROWS: usize = 128;

/// Rows the narrow path handles at once (two 16-lane vectors).
const STRIP: usize = 32;

/// Blocks of at most this many rows (single decisions) use strips of 16.
const SHORT: usize = 16;

/// Rows a row-wise forward's features are padded to: one AVX2 vector.
const ROW_VECTOR: usize = 8;

/// Lanes the fused rows are padded to.
const LANES: usize = 16;

/// The f32 kernels of one KAN layer: its knots, base activation and shape.
///
/// Parameters are passed in on every call: `base` [out, in], `spline`
/// [out, in, G+k] and `scaler` [out, in], row-major as the layer's tensors
/// hold them, fused by [`fuse`](Self::fuse) into one buffer of
/// [`fused_len`](Self::fused_len) elements whose layout is the kernel's
/// own. Inputs are `rows × in`, outputs `rows × out`, row-major.
///
/// ```
/// use kan_layer::{KanConfig, KanKernel, KanScratch};
///
/// let config = KanConfig::new();
/// let (n_in, n_out) = (2, 3);
/// let grid: Vec<f32> = (0..n_in).flat_map(|_| config.uniform_knots()).map(|t| t as f32).collect();
/// let kernel = KanKernel::new(&config, n_in, n_out, &grid)?;
/// let base = vec![0.5f32; n_out * n_in];
/// let spline = vec![0.1f32; n_out * n_in * config.n_bases()];
/// let mut fused = vec![0f32; kernel.fused_len()];
/// kernel.fuse(&base, &spline, None, &mut fused);
///
/// let x = [0.3f32, -0.2, 0.9, 0.0]; // two rows
/// let mut y = [0f32; 6];
/// let mut scratch = KanScratch::default();
/// kernel.forward(&x, &fused, &mut y, &mut scratch);
///
/// let dy = [1f32; 6];
/// let mut d_fused = vec![0f32; kernel.fused_len()];
/// let mut dx = [0f32; 4];
/// kernel.backward(&x, &fused, &dy, &mut d_fused, Some(&mut dx), &mut scratch);
/// let (mut d_base, mut d_spline) = (vec![0f32; base.len()], vec![0f32; spline.len()]);
/// kernel.unfuse_grad(&d_fused, &mut d_base, &mut d_spline, None);
/// # Ok::<(), kan_layer::KanError>(())
/// ```
#[derive(Debug, Clone)]
pub struct KanKernel {
    knots: LayerKnots,
    activation: BaseActivation,
    n_out: usize,
}

/// Reusable buffers of [`KanKernel`]'s passes (one per thread). Any scratch
/// serves any kernel; it grows to the largest layer it has served.
#[derive(Debug, Default)]
pub struct KanScratch {
    /// A block of inputs, input-major.
    xt: Vec<f32>,
    compact: CompactFeatures,
    /// A block of outputs or output gradients, rows padded to whole vectors.
    out: Vec<f32>,
    /// One input's dense features and gradient rows (the wide backward).
    dense: Vec<f32>,
}

/// The compact features of one input batch, kept by
/// [`KanKernel::forward_keep`] so that [`KanKernel::backward_kept`] on the
/// same batch needs neither the input nor a second pass over it (a first
/// layer's backward, which wants no input gradient, needs nothing else of
/// the input). Reused across calls, it stops allocating once it has held
/// the largest batch.
#[derive(Debug, Default, Clone)]
pub struct KanFeatures {
    /// One per block of [`BLOCK_ROWS`] rows.
    blocks: Vec<CompactFeatures>,
    rows: usize,
    n_in: usize,
}

/// Where a backward pass's compact features come from.
#[derive(Clone, Copy)]
enum FeaturesOf<'a> {
    /// Computed block by block from the input (`rows × in`).
    Input(&'a [f32]),
    /// Kept by [`KanKernel::forward_keep`].
    Kept(&'a KanFeatures),
}

impl KanKernel {
    /// The kernels of a layer of `config` with `n_in` inputs, `n_out`
    /// outputs and knots `grid` ([in, G+2k+1] row-major, as the layer's
    /// `grid` tensor holds them).
    pub fn new(config: &KanConfig, n_in: usize, n_out: usize, grid: &[f32]) -> Result<Self, KanError> {
        crate::config::check_build(
            config,
            &[n_in, n_out],
            candle_core::DType::F32,
            &candle_core::Device::Cpu,
        )?;
        let expected = n_in * config.n_knots();
        if grid.len() != expected {
            return Err(KanError::Config(format!(
                "a grid of {n_in} inputs × {} knots has {expected} values, got {}",
                config.n_knots(),
                grid.len()
            )));
        }
        if let Some(at) = grid.iter().position(|g| !g.is_finite()) {
            return Err(KanError::Config(format!("grid value {at} is {}", grid[at])));
        }
        let knots = grid.iter().map(|&g| f64::from(g)).collect::<Vec<_>>();
        let knots = LayerKnots::new(knots.into(), n_in, config.spline_order);
        Ok(KanKernel::from_knots(knots, config.base_activation, n_out))
    }

    pub(crate) fn from_knots(knots: LayerKnots, activation: BaseActivation, n_out: usize) -> Self {
        KanKernel { knots, activation, n_out }
    }

    /// Input width.
    pub fn n_in(&self) -> usize {
        self.knots.n_in
    }

    /// Output width.
    pub fn n_out(&self) -> usize {
        self.n_out
    }

    /// Bases per input: G + k.
    pub fn n_bases(&self) -> usize {
        self.knots.n_bases()
    }

    fn geometry(&self) -> Geometry {
        let order = self.knots.order;
        Geometry {
            n_out: self.n_out,
            rows_per_input: 1 + self.n_bases() + 2 * order,
            width: self.n_out.div_ceil(LANES) * LANES,
            order,
        }
    }

    /// Elements of the fused weight.
    pub fn fused_len(&self) -> usize {
        let g = self.geometry();
        self.n_in() * g.rows_per_input * g.width
    }

    /// y (`rows × out`) = the layer at x (`rows × in`) with fused weight `fused`.
    ///
    /// # Panics
    ///
    /// When a slice's length does not match the layer's shape.
    pub fn forward(&self, x: &[f32], fused: &[f32], y: &mut [f32], scratch: &mut KanScratch) {
        self.forward_many(x, &[fused], &mut [y], scratch);
    }

    /// [`forward`](Self::forward) of the same inputs with several fused
    /// weights (a network and its target copy, say), into one output each:
    /// the features of `x` are computed once.
    ///
    /// # Panics
    ///
    /// When a slice's length does not match the layer's shape, or the
    /// numbers of weights and outputs differ.
    pub fn forward_many(&self, x: &[f32], fused: &[&[f32]], ys: &mut [&mut [f32]], scratch: &mut KanScratch) {
        self.forward_blocks(x, fused, ys, scratch, None);
    }

    /// [`forward_many`](Self::forward_many), keeping the features of `x` in
    /// `kept` for [`backward_kept`](Self::backward_kept).
    ///
    /// # Panics
    ///
    /// As [`forward_many`](Self::forward_many).
    pub fn forward_keep(
        &self,
        x: &[f32],
        fused: &[&[f32]],
        ys: &mut [&mut [f32]],
        scratch: &mut KanScratch,
        kept: &mut KanFeatures,
    ) {
        self.forward_blocks(x, fused, ys, scratch, Some(kept));
    }

    fn forward_blocks(
        &self,
        x: &[f32],
        fused: &[&[f32]],
        ys: &mut [&mut [f32]],
        scratch: &mut KanScratch,
        mut kept: Option<&mut KanFeatures>,
    ) {
        let (n_in, n_out, g) = (self.n_in(), self.n_out, self.geometry());
        let rows = x.len() / n_in;
        assert_eq!(fused.len(), ys.len(), "one output per fused weight");
        assert!(x.len() == rows * n_in);
        for (f, y) in fused.iter().zip(ys.iter()) {
            assert!(y.len() == rows * n_out && f.len() == self.fused_len());
        }
        let k1 = self.knots.order + 1;
        if let Some(kept) = kept.as_deref_mut() {
            kept.blocks.resize_with(rows.div_ceil(BLOCK_ROWS), CompactFeatures::default);
            (kept.rows, kept.n_in) = (rows, n_in);
        }
        // A forward whose features are not kept for a backward, on a
        // narrow layer the row-wise kernel runs, computes the features of
        // the real rows alone (to whole vectors): the same bits, and half
        // the features of a team decision.
        let by_rows = kept.is_none() && self.is_narrow() && simd::forward_by_rows(g);
        for (block, start) in (0..rows).step_by(BLOCK_ROWS).enumerate() {
            let r = (rows - start).min(BLOCK_ROWS);
            let padded = match (by_rows, r) {
                // One row (a team's shared columns): its features run flat over the inputs.
                (true, 1) => 1,
                (true, _) => r.div_ceil(ROW_VECTOR) * ROW_VECTOR,
                (false, _) => self.padded_rows(r),
            };
            let x_block = &x[start * n_in..(start + r) * n_in];
            // Kept features are computed in place: each kept buffer only
            // ever holds its own block, so it stops growing.
            let KanScratch { compact, out, xt, .. } = scratch;
            let c = match kept.as_deref_mut() {
                Some(kept) => {
                    self.prepare_into(x_block, r, padded, false, xt, &mut kept.blocks[block]);
                    &kept.blocks[block]
                }
                None => {
                    self.prepare_into(x_block, r, padded, false, xt, compact);
                    &*compact
                }
            };
            // Each output's rows, from a block of rows padded to the width.
            let copy_rows = |y: &mut [f32], out: &[f32]| {
                for (y_row, out_row) in y[start * n_out..(start + r) * n_out]
                    .chunks_exact_mut(n_out)
                    .zip(out.chunks_exact(g.width))
                {
                    y_row.copy_from_slice(&out_row[..n_out]);
                }
            };
            // Two weights (the online and the target network at the next
            // observations) in one pass where the row kernel runs: it loads
            // each entry's features once for both. (Asked first, so that the
            // portable path does not size a buffer for two outputs it never
            // writes.)
            if let ([f0, f1], [y0, y1]) = (fused, &mut *ys)
                && self.is_narrow()
                && simd::forward_by_rows(g)
            {
                out.clear();
                out.resize(2 * padded * g.width, 0.0);
                let (o0, o1) = out.split_at_mut(padded * g.width);
                let (len, act, first, values) = (c.len, &c.act, &c.first, &c.values);
                if simd::narrow_forward_pair(
                    g,
                    n_in,
                    padded,
                    r,
                    k1,
                    len,
                    [f0, f1],
                    act,
                    first,
                    values,
                    [o0, o1],
                ) {
                    copy_rows(y0, o0);
                    copy_rows(y1, o1);
                    continue;
                }
            }
            for (fused, y) in fused.iter().zip(ys.iter_mut()) {
                out.clear();
                out.resize(padded * g.width, 0.0);
                if self.is_narrow() {
                    let (nb, len, act, first, values) = (self.n_bases(), c.len, &c.act, &c.first, &c.values);
                    if !simd::narrow_forward(g, n_in, padded, r, k1, nb, len, fused, act, first, values, out)
                    {
                        let rows = padded;
                        multiversion(NarrowForward {
                            g,
                            n_in,
                            rows,
                            k1,
                            nb,
                            len,
                            fused,
                            act,
                            first,
                            values,
                            out,
                        });
                    }
                } else {
                    let (len, act, first, values) = (c.len, &c.act[..], &c.first[..], &c.values[..]);
                    multiversion(ForwardBlock { g, n_in, rows: r, k1, len, fused, act, first, values, out });
                }
                copy_rows(y, out);
            }
        }
    }

    /// Layers of at most 16 outputs vectorise over rows (16 or 32 at a
    /// time) instead of over outputs, which would leave most lanes idle.
    fn is_narrow(&self) -> bool {
        self.n_out <= LANES
    }

    /// Rows a block of `rows` is computed over: whole strips on the narrow path.
    fn padded_rows(&self, rows: usize) -> usize {
        match self.is_narrow() {
            true if rows <= SHORT => SHORT,
            true => rows.div_ceil(STRIP) * STRIP,
            false => rows,
        }
    }

    /// The backward pass at x given dy = dL/dy (`rows × out`): **adds**
    /// dL/d fused to `d_fused` and, when `dx` is given, **writes** dL/dx
    /// (`rows × in`) into it.
    ///
    /// # Panics
    ///
    /// When a slice's length does not match the layer's shape.
    pub fn backward(
        &self,
        x: &[f32],
        fused: &[f32],
        dy: &[f32],
        d_fused: &mut [f32],
        dx: Option<&mut [f32]>,
        scratch: &mut KanScratch,
    ) {
        let rows = x.len() / self.n_in();
        assert!(x.len() == rows * self.n_in());
        self.backward_blocks(FeaturesOf::Input(x), rows, fused, dy, d_fused, dx, scratch);
    }

    /// [`backward`](Self::backward) without the input gradient, on the
    /// batch whose features `kept` holds ([`forward_keep`](Self::forward_keep)
    /// of this kernel): **adds** dL/d fused to `d_fused`.
    ///
    /// # Panics
    ///
    /// When a slice's length does not match the layer's shape or `kept`'s
    /// batch.
    pub fn backward_kept(
        &self,
        kept: &KanFeatures,
        fused: &[f32],
        dy: &[f32],
        d_fused: &mut [f32],
        scratch: &mut KanScratch,
    ) {
        assert_eq!(kept.n_in, self.n_in(), "features kept by a layer of another width");
        self.backward_blocks(FeaturesOf::Kept(kept), kept.rows, fused, dy, d_fused, None, scratch);
    }

    /// The backward pass over blocks whose features come from `features`.
    #[allow(clippy::too_many_arguments)]
    fn backward_blocks(
        &self,
        features: FeaturesOf<'_>,
        rows: usize,
        fused: &[f32],
        dy: &[f32],
        d_fused: &mut [f32],
        mut dx: Option<&mut [f32]>,
        scratch: &mut KanScratch,
    ) {
        let (n_in, n_out, g) = (self.n_in(), self.n_out, self.geometry());
        assert_eq!(dy.len(), rows * n_out, "dy length");
        assert!(fused.len() == self.fused_len() && d_fused.len() == self.fused_len());
        if let Some(dx) = dx.as_deref() {
            assert_eq!(dx.len(), rows * n_in, "dx length");
        }
        let k1 = self.knots.order + 1;
        let nb = self.n_bases();
        for (block, start) in (0..rows).step_by(BLOCK_ROWS).enumerate() {
            let r = (rows - start).min(BLOCK_ROWS);
            let padded = self.padded_rows(r);
            if let FeaturesOf::Input(x) = features {
                self.prepare(&x[start * n_in..(start + r) * n_in], r, padded, dx.is_some(), scratch);
            }
            let KanScratch { compact, out, xt, dense } = scratch;
            let c = match features {
                FeaturesOf::Input(_) => &*compact,
                FeaturesOf::Kept(kept) => &kept.blocks[block],
            };
            let dy_block = &dy[start * n_out..(start + r) * n_out];
            out.clear();
            out.resize(padded * g.width, 0.0);
            if self.is_narrow() {
                // dy output-major (`width × padded`), zero in the padding rows.
                for (row, dy_row) in dy_block.chunks_exact(n_out).enumerate() {
                    for (o, &v) in dy_row.iter().enumerate() {
                        out[o * padded + row] = v;
                    }
                }
                let (len, act, first, values, dyt) =
                    (c.len, &c.act[..], &c.first[..], &c.values[..], &out[..]);
                if !simd::narrow_backward(
                    g, n_in, padded, k1, nb, len, act, first, values, dyt, dy_block, d_fused,
                ) {
                    let rows = padded;
                    multiversion(NarrowBackward {
                        g,
                        n_in,
                        rows,
                        k1,
                        nb,
                        len,
                        act,
                        first,
                        values,
                        dyt,
                        d_fused,
                    });
                }
                if dx.is_some() {
                    let (dact, derivs, dy, dxt) = (&c.dact[..], &c.derivs[..], dy_block, &mut xt[..]);
                    let rows = r;
                    multiversion(NarrowDx {
                        g,
                        n_in,
                        rows,
                        padded,
                        n_out,
                        k1,
                        len,
                        fused,
                        dact,
                        first,
                        derivs,
                        dy,
                        dxt,
                    });
                }
            } else {
                for (out_row, dy_row) in out.chunks_exact_mut(g.width).zip(dy_block.chunks_exact(n_out)) {
                    out_row[..n_out].copy_from_slice(dy_row);
                }
                // dL/dx lands input-major in `xt` (the inputs are no longer needed).
                let dxt: &mut [f32] = if dx.is_some() { xt } else { &mut [] };
                let (len, act, dact, first) = (c.len, &c.act[..], &c.dact[..], &c.first[..]);
                let (values, derivs, dy) = (&c.values[..], &c.derivs[..], &out[..]);
                let need = wide::dense_len(g, r);
                if dense.len() < need {
                    dense.resize(need, 0.0);
                }
                let dense = &mut dense[..];
                multiversion(BackwardBlock {
                    g,
                    n_in,
                    rows: r,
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
                    dense,
                });
            }
            if let Some(dx) = dx.as_deref_mut() {
                for (row, dx_row) in dx[start * n_in..(start + r) * n_in].chunks_exact_mut(n_in).enumerate() {
                    for (i, slot) in dx_row.iter_mut().enumerate() {
                        *slot = xt[i * padded + row];
                    }
                }
            }
        }
    }

    /// The compact features of one row holding `x` on every input (padded
    /// to a short strip, so entry `i · SHORT` is input i's); returns the
    /// features' length and the nonzero bases per input.
    fn prepare_constant(&self, x: f32, scratch: &mut KanScratch) -> (usize, usize) {
        // `out` is free between passes: it holds the row.
        let mut row = std::mem::take(&mut scratch.out);
        row.clear();
        row.resize(self.n_in(), x);
        self.prepare(&row, 1, SHORT, false, scratch);
        scratch.out = row;
        (scratch.compact.len, self.knots.order + 1)
    }

    /// Transposes a block of inputs into `scratch.xt` (`n_in × rows`, rows
    /// past `x`'s padded with zeros) and computes their compact features.
    fn prepare(&self, x: &[f32], x_rows: usize, rows: usize, derivs: bool, scratch: &mut KanScratch) {
        let KanScratch { xt, compact, .. } = scratch;
        self.prepare_into(x, x_rows, rows, derivs, xt, compact);
    }

    /// [`prepare`](Self::prepare) into `compact`, through `xt`.
    fn prepare_into(
        &self,
        x: &[f32],
        x_rows: usize,
        rows: usize,
        derivs: bool,
        xt: &mut Vec<f32>,
        compact: &mut CompactFeatures,
    ) {
        let n_in = self.n_in();
        // The transpose writes every entry of the rows `x` holds, so only
        // padding rows need the zeros (a training's blocks have none; they
        // took a memset of the whole block before every transpose).
        if x_rows < rows {
            xt.clear();
        }
        xt.resize(rows * n_in, 0.0);
        simd::transpose(x, x_rows, n_in, rows, xt);
        let order = self.knots.order;
        compact.resize(rows * n_in, order, derivs);
        if uniform_cubic_compact(&self.knots, self.activation, xt, rows, derivs, compact) {
            return;
        }
        let (mut values, mut d) = ([0.0; MAX_NONZERO], [0.0; MAX_NONZERO]);
        let len = compact.len;
        for (e, &x) in xt.iter().enumerate() {
            let x = f64::from(x);
            compact.act[e] = self.activation.value(x) as f32;
            if derivs {
                compact.dact[e] = self.activation.derivative(x) as f32;
            }
            let first = self.knots.eval(e / rows, x, &mut values, if derivs { Some(&mut d) } else { None });
            compact.first[e] = first.map_or(OFF_GRID, |first| first as i32);
            for m in 0..=order {
                compact.values[m * len + e] = values[m] as f32;
                if derivs {
                    compact.derivs[m * len + e] = d[m] as f32;
                }
            }
        }
    }
}

/// The first weight row of an entry's nonzero bases (`None`: off the grid).
#[inline(always)]
fn spline_rows(g: Geometry, first: i32) -> Option<usize> {
    // first ≥ −k, so the row is ≥ 1: the pad rows catch the bases off either end.
    (first != OFF_GRID).then(|| (1 + g.order as i32 + first) as usize)
}

macro_rules! by_panels {
    ($width:expr, $panel:ident, $($arg:expr),*) => {{
        let mut column = 0;
        while column < $width {
            match $width - column {
                n if n >= 64 => $panel::<64>($($arg,)* column),
                48 => $panel::<48>($($arg,)* column),
                32 => $panel::<32>($($arg,)* column),
                _ => $panel::<16>($($arg,)* column),
            }
            column += ($width - column).min(64);
        }
    }};
}

mod lanes;
mod narrow;
mod weights;
mod wide;

use lanes::{add_spline_rows, lanes, lanes_mut};

use narrow::{narrow_backward_impl, narrow_dx_impl, narrow_forward_impl};
use wide::{backward_block_impl, forward_block_impl};

#[cfg(test)]
mod tests {
    use super::*;

    /// Dense reference: every feature evaluated, the product summed in f64.
    fn reference(kernel: &KanKernel, x: &[f32], base: &[f32], spline: &[f32]) -> Vec<f64> {
        let (n_in, n_out, nb) = (kernel.n_in(), kernel.n_out(), kernel.n_bases());
        let rows = x.len() / n_in;
        let mut y = vec![0f64; rows * n_out];
        let mut values = [0.0; MAX_NONZERO];
        for r in 0..rows {
            for i in 0..n_in {
                let xv = f64::from(x[r * n_in + i]);
                let mut bases = vec![0f64; nb];
                if let Some(first) = kernel.knots.eval(i, xv, &mut values, None) {
                    for (m, &value) in values.iter().enumerate().take(kernel.knots.order + 1) {
                        let index = first + m as isize;
                        if index >= 0 && (index as usize) < nb {
                            bases[index as usize] = value;
                        }
                    }
                }
                for o in 0..n_out {
                    let edge = o * n_in + i;
                    y[r * n_out + o] += kernel.activation.value(xv) * f64::from(base[edge]);
                    for (c, b) in bases.iter().enumerate() {
                        y[r * n_out + o] += b * f64::from(spline[edge * nb + c]);
                    }
                }
            }
        }
        y
    }

    /// A value in −1.4..1.46 hashed from `i` and `salt`.
    fn value(i: usize, salt: usize) -> f32 {
        (((i as u64 ^ salt as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15) >> 40) % 2001) as f32 / 700.0 - 1.4
    }

    /// A fused weight of `kernel` from base and spline weights hashed from
    /// `salt` and `salt + 2`.
    fn fused_weight(kernel: &KanKernel, nb: usize, salt: usize) -> Vec<f32> {
        let (n_in, n_out) = (kernel.n_in(), kernel.n_out());
        let base: Vec<f32> = (0..n_out * n_in).map(|i| value(i, salt)).collect();
        let spline: Vec<f32> = (0..n_out * n_in * nb).map(|i| value(i, salt + 2)).collect();
        let mut fused = vec![0f32; kernel.fused_len()];
        kernel.fuse(&base, &spline, None, &mut fused);
        fused
    }

    /// Forward outputs, weight gradients, input gradients and edge tables of
    /// a layer, as bits.
    fn pass_bits(n_in: usize, n_out: usize, rows: usize, order: usize) -> Vec<u32> {
        let config = KanConfig::new().with_spline_order(order);
        let grid: Vec<f32> = (0..n_in).flat_map(|_| config.uniform_knots()).map(|t| t as f32).collect();
        let kernel = KanKernel::new(&config, n_in, n_out, &grid).unwrap();
        let nb = config.n_bases();
        let fused = fused_weight(&kernel, nb, 3);
        let x: Vec<f32> = (0..rows * n_in).map(|i| value(i, 7)).collect();
        let dy: Vec<f32> = (0..rows * n_out).map(|i| value(i, 11)).collect();
        let mut scratch = KanScratch::default();
        let mut y = vec![0f32; rows * n_out];
        kernel.forward(&x, &fused, &mut y, &mut scratch);
        let mut d_fused = vec![0f32; kernel.fused_len()];
        let mut dx = vec![0f32; rows * n_in];
        kernel.backward(&x, &fused, &dy, &mut d_fused, Some(&mut dx), &mut scratch);
        let mut bits: Vec<u32> = y.iter().chain(&d_fused).chain(&dx).map(|v| v.to_bits()).collect();
        // The edge tables of a learner's discrete columns, at their values.
        let mut edges = vec![0f32; n_in * n_out];
        for at in [0.0f32, 0.5, 1.0] {
            kernel.edge_values(at, &fused, &mut edges, &mut scratch);
            bits.extend(edges.iter().map(|v| v.to_bits()));
        }
        bits
    }

    /// The f32 features of uniform cubic knots (the activation taken in one
    /// run over the block, the bases input by input) against the f64
    /// recursion, for every base activation, with and without derivatives,
    /// on a block whose rows are padded (5 rows of a 16-row strip) and on
    /// one row alone (computed flat over its inputs), inputs inside the grid
    /// and off either end.
    #[test]
    fn uniform_cubic_features_follow_the_recursion_for_every_activation() {
        let n_in = 9;
        // A padded block, and one row alone (the flat pass over its inputs).
        for (x_rows, padded) in [(5, None), (1, Some(1))] {
            uniform_cubic_features_on(n_in, x_rows, padded);
        }
    }

    fn uniform_cubic_features_on(n_in: usize, x_rows: usize, padded: Option<usize>) {
        for activation in [BaseActivation::Silu, BaseActivation::Relu, BaseActivation::Identity] {
            let config = KanConfig::new().with_base_activation(activation);
            let grid: Vec<f32> = (0..n_in).flat_map(|_| config.uniform_knots()).map(|t| t as f32).collect();
            let kernel = KanKernel::new(&config, n_in, 7, &grid).unwrap();
            let x: Vec<f32> = (0..x_rows * n_in).map(|i| (i as f32 * 0.37).sin() * 1.6).collect();
            let rows = padded.unwrap_or_else(|| kernel.padded_rows(x_rows));
            assert!(padded.is_some() || rows > x_rows);
            for derivs in [false, true] {
                let (mut xt, mut c) = (Vec::new(), CompactFeatures::default());
                kernel.prepare_into(&x, x_rows, rows, derivs, &mut xt, &mut c);
                let (mut values, mut d) = ([0.0; MAX_NONZERO], [0.0; MAX_NONZERO]);
                for i in 0..n_in {
                    for r in 0..rows {
                        let (e, xv) =
                            (i * rows + r, if r < x_rows { f64::from(x[r * n_in + i]) } else { 0.0 });
                        let near = |a: f32, b: f64| (f64::from(a) - b).abs() <= 1e-5 * (1.0 + b.abs());
                        assert!(
                            near(c.act[e], activation.value(xv)),
                            "{activation:?} act at input {i}, row {r}"
                        );
                        if derivs {
                            assert!(near(c.dact[e], activation.derivative(xv)), "{activation:?} dact");
                        }
                        let first = kernel.knots.eval(i, xv, &mut values, derivs.then_some(&mut d));
                        assert_eq!(
                            c.first[e],
                            first.map_or(OFF_GRID, |f| f as i32),
                            "span at input {i}, row {r}"
                        );
                        if first.is_some() {
                            for m in 0..4 {
                                assert!(near(c.values[m * c.len + e], values[m]), "basis {m}");
                                if derivs {
                                    assert!(near(c.derivs[m * c.len + e], d[m]), "basis {m}'");
                                }
                            }
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn every_instruction_set_gives_the_same_bits() {
        let isas = crate::simd::available_isas();
        // Narrow layers (strips of 32 and of 16 rows, up to 4, 8, 12 and 16
        // outputs, short blocks) and a wide one; cubic and quadratic knots.
        let shapes = [
            (37, 7, 256, 3),
            (37, 7, 100, 3),
            (37, 7, 1, 3),
            (6, 33, 1, 3),
            (20, 9, 70, 3),
            (7, 7, 5, 3),
            (5, 16, 40, 3),
            (5, 3, 64, 3),
            (6, 33, 50, 3),
            (9, 7, 64, 2),
        ];
        for (n_in, n_out, rows, order) in shapes {
            let expected = crate::simd::with_isa(isas[0], || pass_bits(n_in, n_out, rows, order));
            for &isa in &isas[1..] {
                let got = crate::simd::with_isa(isa, || pass_bits(n_in, n_out, rows, order));
                let first_difference = got.iter().zip(&expected).position(|(a, b)| a != b);
                assert_eq!(
                    first_difference, None,
                    "{isa} differs from {} on [{n_in}, {n_out}] x {rows} rows, order {order}",
                    isas[0]
                );
            }
        }
    }

    /// Two weights in one forward (the online and the target network at the
    /// next observations, whose row kernel shares each entry's feature loads
    /// between them) give each weight the bits of a forward with it alone,
    /// on every instruction set: narrow layers on whole and short blocks, a
    /// team decision's rows, and a wide layer.
    #[test]
    fn two_weights_at_once_give_each_its_own_bits() {
        for (n_in, n_out, rows) in [(37, 7, 256), (37, 7, 100), (37, 7, 6), (20, 9, 70), (6, 33, 5)] {
            let config = KanConfig::new();
            let grid: Vec<f32> = (0..n_in).flat_map(|_| config.uniform_knots()).map(|t| t as f32).collect();
            let kernel = KanKernel::new(&config, n_in, n_out, &grid).unwrap();
            let weights =
                [fused_weight(&kernel, config.n_bases(), 3), fused_weight(&kernel, config.n_bases(), 9)];
            let x: Vec<f32> = (0..rows * n_in).map(|i| (i as f32 * 0.37).sin() * 1.6).collect();
            for isa in crate::simd::available_isas() {
                crate::simd::with_isa(isa, || {
                    let mut scratch = KanScratch::default();
                    let (mut y0, mut y1) = (vec![0f32; rows * n_out], vec![0f32; rows * n_out]);
                    kernel.forward_many(
                        &x,
                        &[&weights[0], &weights[1]],
                        &mut [&mut y0, &mut y1],
                        &mut scratch,
                    );
                    for (w, both) in weights.iter().zip([&y0, &y1]) {
                        let mut alone = vec![0f32; rows * n_out];
                        kernel.forward(&x, w, &mut alone, &mut scratch);
                        let bits = |y: &[f32]| y.iter().map(|v| v.to_bits()).collect::<Vec<_>>();
                        assert_eq!(bits(both), bits(&alone), "{isa}, [{n_in}, {n_out}] x {rows} rows");
                    }
                });
            }
        }
    }

    /// The weight gradient of many inputs splits them over threads (see
    /// `simd::narrow_backward`): one thread, three threads and every
    /// instruction set give the same bits.
    #[test]
    fn every_thread_count_gives_the_same_bits() {
        let pool = |n| rayon::ThreadPoolBuilder::new().num_threads(n).build().unwrap();
        let (one, three) = (pool(1), pool(3));
        for (n_in, n_out, rows, order) in [(150, 7, 256, 3), (97, 5, 130, 3), (200, 9, 128, 3)] {
            let expected = one.install(|| pass_bits(n_in, n_out, rows, order));
            for isa in crate::simd::available_isas() {
                let got =
                    three.install(|| crate::simd::with_isa(isa, || pass_bits(n_in, n_out, rows, order)));
                assert!(got == expected, "{isa} on 3 threads differs on [{n_in}, {n_out}] x {rows} rows");
            }
        }
    }

    /// Weights and inputs on a coarse lattice in [−1, 1].
    fn small_value(i: usize, salt: usize) -> f32 {
        (((i * 31 + salt) % 17) as f32 - 8.0) / 8.0
    }

    /// A layer on uniform knots of spline order `order`, its base and
    /// spline weights from [`small_value`], and their fused weight (written
    /// over NaNs, so a fuse that misses an entry shows).
    fn layer(n_in: usize, n_out: usize, order: usize) -> (KanKernel, Vec<f32>, Vec<f32>, Vec<f32>) {
        let config = KanConfig::new().with_spline_order(order);
        let grid: Vec<f32> = (0..n_in).flat_map(|_| config.uniform_knots()).map(|t| t as f32).collect();
        let kernel = KanKernel::new(&config, n_in, n_out, &grid).unwrap();
        let nb = config.n_bases();
        let base: Vec<f32> = (0..n_out * n_in).map(|i| small_value(i, 3)).collect();
        let spline: Vec<f32> = (0..n_out * n_in * nb).map(|i| small_value(i, 5)).collect();
        let mut fused = vec![f32::NAN; kernel.fused_len()];
        kernel.fuse(&base, &spline, None, &mut fused);
        (kernel, base, spline, fused)
    }

    /// A wide layer's weight gradient, a product over dense features since
    /// 2026-12-24, against the row-by-row sums it replaced: each gradient
    /// element one `mul_add` chain from its old value over the rows in
    /// order, only the nonzero features added. The same bits on every path.
    #[test]
    fn the_wide_weight_gradient_is_the_row_by_row_sum() {
        for (n_in, n_out, rows, order) in [(37, 48, 300, 3), (20, 20, 77, 2), (9, 100, 140, 4), (6, 17, 3, 1)]
        {
            let (kernel, _, _, fused) = layer(n_in, n_out, order);
            assert!(!kernel.is_narrow());
            let (g, k1) = (kernel.geometry(), order + 1);
            // Inputs past the grid's ends on both sides, off it entirely at ±9.
            let x: Vec<f32> = (0..rows * n_in)
                .map(|i| if i % 23 == 0 { 9.0 * small_value(i, 1).signum() } else { 1.3 * small_value(i, 7) })
                .collect();
            let dy: Vec<f32> = (0..rows * n_out).map(|i| small_value(i, 11)).collect();
            let start: Vec<f32> = (0..kernel.fused_len()).map(|i| small_value(i, 17)).collect();
            let mut want = start.clone();
            let mut scratch = KanScratch::default();
            for start_row in (0..rows).step_by(BLOCK_ROWS) {
                let r = (rows - start_row).min(BLOCK_ROWS);
                kernel.prepare(&x[start_row * n_in..(start_row + r) * n_in], r, r, false, &mut scratch);
                let c = &scratch.compact;
                for i in 0..n_in {
                    for row in 0..r {
                        let (e, dy) = (i * r + row, &dy[(start_row + row) * n_out..][..n_out]);
                        for (o, &d) in dy.iter().enumerate() {
                            let at = g.input(i) + o;
                            want[at] = c.act[e].mul_add(d, want[at]);
                            if let Some(first) = spline_rows(g, c.first[e]) {
                                for m in 0..k1 {
                                    let at = at + (first + m) * g.width;
                                    want[at] = c.values[m * c.len + e].mul_add(d, want[at]);
                                }
                            }
                        }
                    }
                }
            }
            for isa in simd::available_isas() {
                let mut got = start.clone();
                simd::with_isa(isa, || {
                    kernel.backward(&x, &fused, &dy, &mut got, None, &mut KanScratch::default())
                });
                let differ = got.iter().zip(&want).position(|(a, b)| a.to_bits() != b.to_bits());
                assert!(differ.is_none(), "[{n_in}, {n_out}] order {order} on {isa}: element {differ:?}");
            }
        }
    }

    #[test]
    fn kept_features_give_the_backward_of_the_input() {
        // Several blocks, a short last one; then a smaller batch in the same buffers.
        for (n_in, n_out, rows) in [(37, 7, 300), (5, 33, 130), (9, 7, 20)] {
            let (kernel, _, _, fused) = layer(n_in, n_out, 3);
            let value = small_value;
            let (mut scratch, mut kept) = (KanScratch::default(), KanFeatures::default());
            for rows in [rows, rows / 3 + 1] {
                let x: Vec<f32> = (0..rows * n_in).map(|i| ((i * 13 % 41) as f32 - 20.0) / 16.0).collect();
                let dy: Vec<f32> = (0..rows * n_out).map(|i| value(i, 11)).collect();
                let (mut y, mut y_kept) = (vec![0f32; rows * n_out], vec![0f32; rows * n_out]);
                kernel.forward(&x, &fused, &mut y, &mut scratch);
                kernel.forward_keep(&x, &[&fused], &mut [&mut y_kept], &mut scratch, &mut kept);
                assert_eq!(y, y_kept, "keeping changes no output");
                // Another batch through the same scratch in between.
                let other = vec![0.25f32; 3 * n_in];
                kernel.forward(&other, &fused, &mut vec![0f32; 3 * n_out], &mut scratch);
                let (mut d_input, mut d_kept) =
                    (vec![0f32; kernel.fused_len()], vec![0f32; kernel.fused_len()]);
                kernel.backward(&x, &fused, &dy, &mut d_input, None, &mut scratch);
                kernel.backward_kept(&kept, &fused, &dy, &mut d_kept, &mut scratch);
                let bits = |v: &[f32]| v.iter().map(|f| f.to_bits()).collect::<Vec<_>>();
                assert_eq!(bits(&d_input), bits(&d_kept), "[{n_in}, {n_out}] x {rows}");
                // The kept features are still there for a second backward.
                let mut again = vec![0f32; kernel.fused_len()];
                kernel.backward_kept(&kept, &fused, &dy, &mut again, &mut scratch);
                assert_eq!(bits(&again), bits(&d_kept));
            }
        }
    }

    #[test]
    fn blocks_edges_and_off_grid_inputs_match_the_dense_reference() {
        for (n_in, n_out, rows, order) in
            [(3, 2, 1, 3), (5, 7, 49, 3), (4, 33, 100, 2), (2, 1, 97, 1), (3, 17, 33, 4)]
        {
            let (kernel, base, spline, fused) = layer(n_in, n_out, order);
            // Inputs sweep past both ends of the extended grid.
            let x: Vec<f32> = (0..rows * n_in).map(|i| ((i * 13 % 41) as f32 - 20.0) / 8.0).collect();
            let mut y = vec![f32::NAN; rows * n_out];
            kernel.forward(&x, &fused, &mut y, &mut KanScratch::default());
            for (got, want) in y.iter().zip(reference(&kernel, &x, &base, &spline)) {
                assert!((f64::from(*got) - want).abs() <= 1e-5 * (1.0 + want.abs()), "{got} vs {want}");
            }
        }
    }

    #[test]
    fn edge_values_and_their_gradient_are_the_layer_at_one_value() {
        let (n_in, n_out) = (6, 7);
        let (kernel, base, spline, fused) = layer(n_in, n_out, 3);
        let (nb, value) = (kernel.n_bases(), small_value);
        let mut scratch = KanScratch::default();
        // Inside the grid, at a knot, and off it.
        for x in [0.0f32, 0.5, 1.0, -0.37, 3.0] {
            let mut edges = vec![0f32; n_in * n_out];
            kernel.edge_values(x, &fused, &mut edges, &mut scratch);
            // One row holding x everywhere is the sum of its edges.
            let mut y = vec![0f32; n_out];
            kernel.forward(&vec![x; n_in], &fused, &mut y, &mut scratch);
            for o in 0..n_out {
                let sum: f32 = (0..n_in).map(|i| edges[i * n_out + o]).sum();
                assert!((sum - y[o]).abs() <= 1e-5 * (1.0 + y[o].abs()), "x = {x}: {sum} vs {}", y[o]);
            }
            // Input 2 alone: a layer whose other inputs have zero weights.
            let only = |w: &[f32], per: usize| -> Vec<f32> {
                w.iter().enumerate().map(|(k, &v)| if (k / per) % n_in == 2 { v } else { 0.0 }).collect()
            };
            let (base2, spline2) = (only(&base, 1), only(&spline, nb));
            for (o, want) in reference(&kernel, &vec![x; n_in], &base2, &spline2).into_iter().enumerate() {
                assert!((f64::from(edges[2 * n_out + o]) - want).abs() <= 1e-5 * (1.0 + want.abs()));
            }
            // The gradient of one row's outputs is the edges' with every input's dy that row's.
            let dy: Vec<f32> = (0..n_out).map(|o| value(o, 11)).collect();
            let mut d_rows = vec![0f32; kernel.fused_len()];
            kernel.backward(&vec![x; n_in], &fused, &dy, &mut d_rows, None, &mut scratch);
            let mut d_edges = vec![0f32; kernel.fused_len()];
            let per_input: Vec<f32> = (0..n_in).flat_map(|_| dy.iter().copied()).collect();
            kernel.edge_backward(x, &per_input, &mut d_edges, &mut scratch);
            for (a, b) in d_edges.iter().zip(&d_rows) {
                assert!((a - b).abs() <= 1e-6 * (1.0 + b.abs()), "x = {x}: {a} vs {b}");
            }
        }
    }
}
