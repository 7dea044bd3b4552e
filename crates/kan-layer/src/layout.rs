//! How a layer's data is laid out for the kernels, shared by the portable
//! code and the intrinsics alike: the fused weight's geometry, the compact
//! per-input features, the strips the narrow kernels walk, and the row
//! blocks a batch is cut into. A leaf: it names nothing else of the crate.

/// The fused weight's geometry.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Geometry {
    /// Outputs (unpadded).
    pub(crate) n_out: usize,
    /// Weight rows per input: the base row, k zero rows, G + k spline rows, k zero rows.
    pub(crate) rows_per_input: usize,
    /// Outputs padded to whole vectors.
    pub(crate) width: usize,
    pub(crate) order: usize,
}

impl Geometry {
    /// Offset of input `i`'s block.
    pub(crate) fn input(self, i: usize) -> usize {
        i * self.rows_per_input * self.width
    }

    /// Row of basis `basis` (0-based) within an input's block.
    pub(crate) fn basis_row(self, basis: usize) -> usize {
        1 + self.order + basis
    }
}

/// Rows of a strip: 32 for up to 8 outputs where the block's rows allow,
/// else 16. Every instruction set's narrow kernels add over these strips
/// (the weight gradient sums its per-lane partial sums of one strip), so
/// they all follow this one rule.
pub(crate) fn strip_rows(n_out: usize, rows: usize) -> usize {
    if n_out <= 8 && rows.is_multiple_of(32) { 32 } else { 16 }
}

/// The bases that are nonzero for some row of a strip (`first` of each
/// row): the others add exact zeros, so skipping them changes no bit.
#[inline(always)]
pub(crate) fn basis_range(first: &[i32], k1: usize, nb: usize) -> std::ops::Range<usize> {
    span_bases(first_span(first), k1, nb)
}

/// The lowest and the highest `first` of the rows on the grid (`None`
/// when every row is off it).
#[inline(always)]
pub(crate) fn first_span(first: &[i32]) -> Option<(i32, i32)> {
    let (mut lo, mut hi) = (i32::MAX, i32::MIN);
    for &f in first {
        if f != OFF_GRID {
            lo = lo.min(f);
            hi = hi.max(f);
        }
    }
    (lo <= hi).then_some((lo, hi))
}

/// [`basis_range`] of the rows whose [`first_span`] is `span`: their
/// nonzero bases among the real ones, `0..nb`.
#[inline(always)]
pub(crate) fn span_bases(span: Option<(i32, i32)>, k1: usize, nb: usize) -> std::ops::Range<usize> {
    let Some((lo, hi)) = span else { return 0..0 };
    let start = lo.max(0) as usize;
    let end = (hi + k1 as i32).clamp(0, nb as i32) as usize;
    start..end.max(start)
}

/// Per-input compact features of a block of rows, input-major (entry
/// `e = input · rows + row`), structure of arrays: the base activation and
/// its derivative, the index of the first of the k + 1 nonzero bases
/// (`first`, in −k..G+k; [`OFF_GRID`] when `x` is off the grid), and the
/// k + 1 values and derivatives (`values[m · len + e]`).
#[derive(Debug, Default, Clone)]
pub(crate) struct CompactFeatures {
    pub(crate) len: usize,
    pub(crate) act: Vec<f32>,
    pub(crate) dact: Vec<f32>,
    pub(crate) first: Vec<i32>,
    pub(crate) values: Vec<f32>,
    pub(crate) derivs: Vec<f32>,
}

/// `first` of an input off the grid.
pub(crate) const OFF_GRID: i32 = i32::MIN;

impl CompactFeatures {
    pub(crate) fn resize(&mut self, len: usize, order: usize, derivs: bool) {
        self.len = len;
        self.act.resize(len, 0.0);
        self.first.resize(len, OFF_GRID);
        self.values.resize(len * (order + 1), 0.0);
        if derivs {
            self.dact.resize(len, 0.0);
            self.derivs.resize(len * (order + 1), 0.0);
        }
    }
}

/// Runs `work(first_row, xs, out)` over row blocks of `xs` ([rows, n_in]) and
/// `out` ([rows, out_width]), on several threads when the batch is large
/// enough to pay for them; a single decision stays on the calling thread.
pub(crate) fn for_row_blocks<T: Sync, U: Send>(
    xs: &[T],
    out: &mut [U],
    n_in: usize,
    out_width: usize,
    work: impl Fn(&[T], &mut [U]) + Sync,
) {
    let rows = xs.len() / n_in.max(1);
    let n_threads =
        if xs.len() >= 16_384 { candle_core::utils::get_num_threads().clamp(1, rows.max(1)) } else { 1 };
    if n_threads == 1 {
        work(xs, out);
        return;
    }
    let rows_per_thread = rows.div_ceil(n_threads);
    std::thread::scope(|scope| {
        let blocks = xs.chunks(rows_per_thread * n_in).zip(out.chunks_mut(rows_per_thread * out_width));
        for (x_block, out_block) in blocks {
            let work = &work;
            scope.spawn(move || work(x_block, out_block));
        }
    });
}
