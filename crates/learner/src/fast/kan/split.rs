//! The first layer cut by columns (see the parent module's docs): which
//! columns are shared, discrete or the agent's own, the tables of the
//! discrete columns' edge functions, and the split layer's forward and
//! backward passes.

use std::ops::Range;

use kan_layer::{KanFeatures, KanKernel, KanScratch};

use crate::LearnerError;
use crate::profile::count;

use super::super::{PARALLEL_ROWS, par};
use super::{KanBuffers, KanFused, KanNet, Layer, RestBuffers, count_pass};

/// The values a discrete column may hold: a cell state (0 unseen, ½ seen
/// free, 1 seen obstacle) or a one-hot code.
pub(super) const DISCRETE_VALUES: [f32; 3] = [0.0, 0.5, 1.0];

/// Outputs per table entry: the first layer's, padded to whole 8-lane
/// vectors so a row's lookups add whole vectors.
pub(super) fn padded_outputs(n_out: usize) -> usize {
    n_out.div_ceil(8) * 8
}

/// The index of `x` in [`DISCRETE_VALUES`] (by bits: −0 is not coded), or
/// [`NOT_CODED`].
#[inline(always)]
pub(super) fn discrete_code(x: f32) -> u8 {
    match x.to_bits() {
        0 => 0,
        0x3f00_0000 => 1,
        0x3f80_0000 => 2,
        _ => NOT_CODED,
    }
}

/// The code of a value not in [`DISCRETE_VALUES`].
pub(super) const NOT_CODED: u8 = u8::MAX;

/// Whether `a` and `b` hold the same bits (no early exit, so it vectorises).
#[inline(always)]
pub(super) fn same_bits(a: &[f32], b: &[f32]) -> bool {
    a.iter().zip(b).fold(0u32, |diff, (x, y)| diff | (x.to_bits() ^ y.to_bits())) == 0
}

/// A part of the first layer: a kernel over some of its input columns.
#[derive(Debug, Clone)]
pub(super) struct Part {
    /// The columns, as runs in order.
    pub(super) runs: Vec<Range<usize>>,
    pub(super) kernel: KanKernel,
}

impl Part {
    pub(super) fn width(&self) -> usize {
        self.runs.iter().map(|run| run.len()).sum()
    }

    /// Every `every`-th row of `x` (`rows × n_in`) at this part's columns into `out`.
    pub(super) fn gather(&self, x: &[f32], n_in: usize, every: usize, out: &mut Vec<f32>) {
        out.clear();
        for rows in x.chunks_exact(n_in * every) {
            for run in &self.runs {
                out.extend_from_slice(&rows[run.clone()]);
            }
        }
    }
}

/// The first layer cut into disjoint parts by columns (see the module docs).
#[derive(Debug, Clone)]
pub(super) struct Split {
    /// Computed row by row.
    pub(super) own: Option<Part>,
    /// Computed once per group of `group` rows.
    pub(super) shared: Option<Part>,
    /// Looked up.
    pub(super) discrete: Option<Part>,
    /// Rows per group: the agents of one transition.
    pub(super) group: usize,
}

/// Which output rows a part's rows add into.
#[derive(Clone, Copy)]
enum AddTo<'a> {
    /// Part row k into rows k·n ..< (k + 1)·n (the shared part: one row per group).
    Groups(usize),
    /// Part row k into row `at[k]`.
    Rows(&'a [usize]),
}

/// The first layer's input cut into its parts.
#[derive(Debug, Default)]
pub(super) struct SplitInputs {
    pub(super) own: Vec<f32>,
    pub(super) shared: Vec<f32>,
    /// Whether `shared` holds one row per group (else one per row).
    pub(super) grouped: bool,
    pub(super) discrete: Vec<f32>,
    /// `discrete` as indices into [`DISCRETE_VALUES`], when every value is one.
    pub(super) codes: Vec<u8>,
    pub(super) coded: bool,
    /// The rows holding a value that is not coded (none: `coded`), in
    /// order, and their discrete values (the kernel's input for them alone).
    pub(super) uncoded_rows: Vec<usize>,
    pub(super) uncoded_values: Vec<f32>,
    /// The own and shared parts' features, kept by a training forward for
    /// the backward on the same batch.
    pub(super) own_features: KanFeatures,
    pub(super) shared_features: KanFeatures,
}

/// Fuses `part` of `layer`, gathering its parameters into `gather` first.
pub(super) fn fuse_part(
    layer: &Layer,
    part: &Part,
    base: &[f32],
    spline: &[f32],
    scaler: Option<&[f32]>,
    gather: &mut [Vec<f32>; 3],
    out: &mut Vec<f32>,
) {
    let (n_out, n_in, nb) = (layer.n_out, layer.n_in, layer.n_bases);
    let [g_base, g_spline, g_scaler] = gather;
    gather_columns(base, n_out, n_in, 1, &part.runs, g_base);
    gather_columns(spline, n_out, n_in, nb, &part.runs, g_spline);
    if let Some(scaler) = scaler {
        gather_columns(scaler, n_out, n_in, 1, &part.runs, g_scaler);
    }
    out.resize(part.kernel.fused_len(), 0.0);
    part.kernel.fuse(g_base, g_spline, scaler.map(|_| &g_scaler[..]), out);
}

/// Appends the columns of `runs` of `src` (`[n_out, n_in, per]` row-major)
/// to `dst`, as `[n_out, |columns|, per]`: one copy a run and output (a
/// copy a column had cost a call to `memcpy` per 8 floats).
pub(super) fn gather_columns(
    src: &[f32],
    n_out: usize,
    n_in: usize,
    per: usize,
    runs: &[Range<usize>],
    dst: &mut Vec<f32>,
) {
    dst.clear();
    for o in 0..n_out {
        for run in runs {
            dst.extend_from_slice(&src[(o * n_in + run.start) * per..(o * n_in + run.end) * per]);
        }
    }
}

/// Adds `part` (`[n_out, |columns|, per]`) into the columns of `runs` of
/// `dst` (`[n_out, n_in, per]`), a run and output at a time.
pub(super) fn scatter_add_columns(
    part: &[f32],
    n_out: usize,
    n_in: usize,
    per: usize,
    runs: &[Range<usize>],
    dst: &mut [f32],
) {
    let mut from = 0;
    for o in 0..n_out {
        for run in runs {
            let len = run.len() * per;
            let to = &mut dst[(o * n_in + run.start) * per..][..len];
            for (d, v) in to.iter_mut().zip(&part[from..from + len]) {
                *d += v;
            }
            from += len;
        }
    }
}

/// Adds into `grads` (at `layer`'s variables) the parameter gradients of
/// `part` of `layer`, given the gradient `d_fused` of its fused weight.
pub(super) fn unfuse_part(
    layer: &Layer,
    part: &Part,
    params: &[f32],
    d_fused: &[f32],
    buffers: &mut [Vec<f32>; 5],
    grads: &mut [f32],
) {
    let (n_out, n_in, nb) = (layer.n_out, layer.n_in, layer.n_bases);
    let width = part.width();
    let [d_base, d_spline, d_scaler, spline, scaler] = buffers;
    for (buffer, len) in
        [(&mut *d_base, n_out * width), (&mut *d_spline, n_out * width * nb), (&mut *d_scaler, n_out * width)]
    {
        buffer.clear();
        buffer.resize(len, 0.0);
    }
    if layer.scaled {
        gather_columns(&params[layer.spline()..layer.scaler()], n_out, n_in, nb, &part.runs, spline);
        gather_columns(&params[layer.scaler()..layer.end()], n_out, n_in, 1, &part.runs, scaler);
        part.kernel.unfuse_grad(
            d_fused,
            d_base,
            d_spline,
            Some((&spline[..], &scaler[..], &mut d_scaler[..])),
        );
    } else {
        part.kernel.unfuse_grad(d_fused, d_base, d_spline, None);
    }
    let (base_at, spline_at, scaler_at, end) = (layer.base, layer.spline(), layer.scaler(), layer.end());
    scatter_add_columns(d_base, n_out, n_in, 1, &part.runs, &mut grads[base_at..spline_at]);
    scatter_add_columns(d_spline, n_out, n_in, nb, &part.runs, &mut grads[spline_at..scaler_at]);
    if layer.scaled {
        scatter_add_columns(d_scaler, n_out, n_in, 1, &part.runs, &mut grads[scaler_at..end]);
    }
}

/// Cuts the first layer's input `x` (`rows × n_in`) into its parts: the
/// shared columns once per group when every row of each group holds the
/// same values there, the discrete ones coded when every value is one of
/// [`DISCRETE_VALUES`].
pub(super) fn split_inputs(split: &Split, n_in: usize, x: &[f32], rows: usize, inputs: &mut SplitInputs) {
    if let Some(part) = &split.own {
        part.gather(x, n_in, 1, &mut inputs.own);
    }
    if let Some(part) = &split.shared {
        let group = split.group;
        inputs.grouped = rows.is_multiple_of(group)
            && x.chunks_exact(n_in * group).all(|rows_of_group| {
                let (first, rest) = rows_of_group.split_at(n_in);
                rest.chunks_exact(n_in)
                    .all(|row| part.runs.iter().all(|run| same_bits(&row[run.clone()], &first[run.clone()])))
            });
        part.gather(x, n_in, if inputs.grouped { group } else { 1 }, &mut inputs.shared);
    }
    if let Some(part) = &split.discrete {
        part.gather(x, n_in, 1, &mut inputs.discrete);
        inputs.codes.clear();
        inputs.codes.extend(inputs.discrete.iter().map(|&v| discrete_code(v)));
        inputs.uncoded_rows.clear();
        let width = part.width();
        let uncoded =
            |codes: &[u8]| codes.iter().fold(0u8, |any, &code| any | u8::from(code == NOT_CODED)) != 0;
        let rows_of = inputs.codes.chunks_exact(width).enumerate();
        inputs.uncoded_rows.extend(rows_of.filter(|(_, codes)| uncoded(codes)).map(|(r, _)| r));
        inputs.coded = inputs.uncoded_rows.is_empty();
    }
}

impl KanNet {
    /// Rows per group from now on (the agents of one transition, when a
    /// training's team sizes vary). Rows of a group that disagree in the
    /// shared columns fall back to one row each, so a group that does not
    /// match the rows costs time, never a wrong value.
    pub(crate) fn set_group(&mut self, group: usize) {
        if let Some(split) = &mut self.split {
            split.group = group.max(1);
        }
    }

    /// Cuts the first layer into the part over columns `shared` (computed
    /// once per group of `group` consecutive rows that agree there: the
    /// agents of one transition), the part over the `discrete` runs of
    /// columns (looked up where they hold 0, ½ or 1), and the rest. A cut
    /// into fewer than two parts leaves the layer whole.
    pub(crate) fn split_first_layer(
        &mut self,
        shared: Range<usize>,
        discrete: &[Range<usize>],
        group: usize,
    ) -> Result<(), LearnerError> {
        let (config, grid) = (&self.config, &self.first_grid);
        let first = &self.layers[0];
        let (n_in, n_out) = (first.n_in, first.n_out);
        // 0: own, 1: shared, 2: discrete.
        let mut kind = vec![0u8; n_in];
        if group >= 2 {
            for c in shared.filter(|&c| c < n_in) {
                kind[c] = 1;
            }
        }
        for c in discrete.iter().flat_map(|run| run.clone()) {
            if c < n_in && kind[c] == 0 {
                kind[c] = 2;
            }
        }
        let knots = config.n_knots();
        let part = |which: u8| -> Result<Option<Part>, LearnerError> {
            let mut runs: Vec<Range<usize>> = Vec::new();
            for c in (0..n_in).filter(|&c| kind[c] == which) {
                match runs.last_mut() {
                    Some(run) if run.end == c => run.end += 1,
                    _ => runs.push(c..c + 1),
                }
            }
            if runs.is_empty() {
                return Ok(None);
            }
            let rows: Vec<f32> = runs
                .iter()
                .flat_map(|run| run.clone())
                .flat_map(|c| grid[c * knots..(c + 1) * knots].iter().copied())
                .collect();
            let width = runs.iter().map(|run| run.len()).sum();
            Ok(Some(Part { runs, kernel: KanKernel::new(config, width, n_out, &rows)? }))
        };
        let split = Split { own: part(0)?, shared: part(1)?, discrete: part(2)?, group };
        let parts = [split.own.is_some(), split.shared.is_some(), split.discrete.is_some()];
        self.split = (parts.iter().filter(|&&p| p).count() >= 2).then_some(split);
        Ok(())
    }

    /// The first layer at `x` (`rows × in`) with each weight of `fused`
    /// into the output of the same index (at most two); with `keep`, the
    /// kernel parts' features stay in `inputs` for [`backward`](Self::backward).
    #[allow(clippy::too_many_arguments)]
    pub(super) fn first_layer(
        &self,
        fused: &[&KanFused],
        x: &[f32],
        rows: usize,
        ys: &mut [&mut Vec<f32>],
        kernel: &mut KanScratch,
        inputs: &mut SplitInputs,
        part_out: &mut [Vec<f32>; 2],
        keep: bool,
    ) {
        let (n, first, order) = (fused.len(), &self.layers[0], self.config.spline_order);
        assert!(n <= 2 && ys.len() == n, "one output per weight, at most two");
        let n_out = first.n_out;
        for y in ys.iter_mut() {
            y.clear();
            y.resize(rows * n_out, 0.0);
        }
        let weights = |part: fn(&KanFused) -> &[f32]| -> [&[f32]; 2] {
            let mut w: [&[f32]; 2] = [&[], &[]];
            for (w, f) in w.iter_mut().zip(fused) {
                *w = part(f);
            }
            w
        };
        let Some(split) = &self.split else {
            let mut views: [&mut [f32]; 2] = [&mut [], &mut []];
            for (v, y) in views.iter_mut().zip(ys.iter_mut()) {
                *v = &mut y[..];
            }
            first.kernel.forward_many(x, &weights(|f| &f.layers[0])[..n], &mut views[..n], kernel);
            count_pass(&first.kernel, rows, order, n);
            return;
        };
        split_inputs(split, first.n_in, x, rows, inputs);
        // The kernels write their part into `part_out`, which is then added
        // to each row (to each of its group's rows for the shared part).
        let mut add_part = |part: &Part,
                            x: &[f32],
                            part_rows: usize,
                            w: [&[f32]; 2],
                            into: AddTo<'_>,
                            kept: Option<&mut KanFeatures>| {
            let [p0, p1] = &mut *part_out;
            p0.resize(part_rows * n_out, 0.0);
            p1.resize(part_rows * n_out, 0.0);
            let mut views: [&mut [f32]; 2] = [&mut p0[..], &mut p1[..]];
            match kept {
                Some(kept) => part.kernel.forward_keep(x, &w[..n], &mut views[..n], kernel, kept),
                None => part.kernel.forward_many(x, &w[..n], &mut views[..n], kernel),
            }
            count_pass(&part.kernel, part_rows, order, n);
            let add = |row: &mut [f32], out_row: &[f32]| {
                for (v, o) in row.iter_mut().zip(out_row) {
                    *v += o;
                }
            };
            for (y, out) in ys.iter_mut().zip([&*p0, &*p1]) {
                match into {
                    AddTo::Groups(per_row) => {
                        for (rows_of_group, out_row) in
                            y.chunks_exact_mut(per_row * n_out).zip(out.chunks_exact(n_out))
                        {
                            rows_of_group.chunks_exact_mut(n_out).for_each(|row| add(row, out_row));
                        }
                    }
                    AddTo::Rows(at) => {
                        for (&r, out_row) in at.iter().zip(out.chunks_exact(n_out)) {
                            add(&mut y[r * n_out..(r + 1) * n_out], out_row);
                        }
                    }
                }
            }
        };
        if let Some(part) = &split.own {
            let kept = keep.then_some(&mut inputs.own_features);
            add_part(part, &inputs.own, rows, weights(|f| &f.layers[0]), AddTo::Groups(1), kept);
        }
        if let Some(part) = &split.shared {
            let (part_rows, per_row) =
                if inputs.grouped { (rows / split.group, split.group) } else { (rows, 1) };
            let kept = keep.then_some(&mut inputs.shared_features);
            add_part(part, &inputs.shared, part_rows, weights(|f| &f.shared), AddTo::Groups(per_row), kept);
        }
        if let Some(part) = &split.discrete {
            let width = part.width();
            if inputs.uncoded_rows.len() == rows {
                add_part(part, &inputs.discrete, rows, weights(|f| &f.discrete), AddTo::Groups(1), None);
                return;
            }
            // The rows holding a value not in the table (a decision's window
            // with two teammates on one cell) go through the kernel, the
            // others are looked up.
            if !inputs.uncoded_rows.is_empty() {
                let (at, gathered) = (&inputs.uncoded_rows, &mut inputs.uncoded_values);
                gathered.clear();
                for &r in at {
                    gathered.extend_from_slice(&inputs.discrete[r * width..(r + 1) * width]);
                }
                add_part(part, gathered, at.len(), weights(|f| &f.discrete), AddTo::Rows(at), None);
            }
            // `uncoded_rows` is in order, as the kernel wants its skipped rows.
            let (padded, skip) = (padded_outputs(n_out), &inputs.uncoded_rows);
            for (y, fused) in ys.iter_mut().zip(fused) {
                fast_kernels::add_coded_rows(&fused.table, width, padded, &inputs.codes, skip, y, n_out);
            }
            // A table entry added per row and column: one operation per output.
            count((n * (rows - inputs.uncoded_rows.len()) * width * n_out) as u64);
        }
    }

    /// The first layer's weight gradients given `buffers.dy` (its output
    /// gradient) when it is split (the kernel parts from the features the
    /// training forward kept): the own part from every row, the shared
    /// part from each group's summed output gradients (its features are the
    /// same on every row of the group), the discrete part from the output
    /// gradients summed per value and column.
    #[allow(clippy::too_many_arguments)]
    pub(super) fn split_backward(
        &self,
        split: &Split,
        params: &[f32],
        fused: &KanFused,
        rows: usize,
        inputs: &SplitInputs,
        grads: &mut [f32],
        buffers: &mut KanBuffers,
    ) {
        let (layer, order) = (&self.layers[0], self.config.spline_order);
        let n_out = layer.n_out;
        let KanBuffers { kernel, dy, dx: dy_shared, d_fused, part_grads, value_grads, rest, .. } = buffers;
        let dy: &[f32] = dy;
        let RestBuffers { kernel: rest_kernel, d_shared, d_discrete } = rest;
        // The three parts' fused-weight gradients read the same dy and write
        // buffers of their own, so the own part (the row-wise one, itself
        // split by inputs) runs beside the other two; each is the pass one
        // thread makes, so the bits are too. Their unfusing adds into
        // disjoint entries of `grads`, after.
        let mut own_side = || {
            if let Some(part) = &split.own {
                d_fused.clear();
                d_fused.resize(part.kernel.fused_len(), 0.0);
                part.kernel.backward_kept(&inputs.own_features, &fused.layers[0], dy, d_fused, kernel);
                count_pass(&part.kernel, rows, order, 1);
            }
        };
        let mut rest_side = || {
            if let Some(part) = &split.shared {
                dy_shared.clear();
                if inputs.grouped {
                    for group in dy.chunks_exact(split.group * n_out) {
                        let at = dy_shared.len();
                        dy_shared.extend_from_slice(&group[..n_out]);
                        for row in group.chunks_exact(n_out).skip(1) {
                            for (d, v) in dy_shared[at..].iter_mut().zip(row) {
                                *d += v;
                            }
                        }
                    }
                } else {
                    dy_shared.extend_from_slice(&dy[..rows * n_out]);
                }
                d_shared.clear();
                d_shared.resize(part.kernel.fused_len(), 0.0);
                part.kernel.backward_kept(
                    &inputs.shared_features,
                    &fused.shared,
                    dy_shared,
                    d_shared,
                    rest_kernel,
                );
                count_pass(&part.kernel, dy_shared.len() / n_out.max(1), order, 1);
            }
            if let Some(part) = &split.discrete {
                d_discrete.clear();
                d_discrete.resize(part.kernel.fused_len(), 0.0);
                if inputs.coded {
                    let (width, padded) = (part.width(), padded_outputs(n_out));
                    let [sums, row] = value_grads;
                    sums.clear();
                    sums.resize(DISCRETE_VALUES.len() * width * padded, 0.0);
                    fast_kernels::add_coded_gradients(sums, width, padded, &inputs.codes, dy, n_out);
                    for (&value, sums) in DISCRETE_VALUES.iter().zip(sums.chunks_exact(width * padded)) {
                        // edge_backward wants the sums unpadded; `row` holds them now.
                        row.clear();
                        for entry in sums.chunks_exact(padded) {
                            row.extend_from_slice(&entry[..n_out]);
                        }
                        part.kernel.edge_backward(value, row, d_discrete, rest_kernel);
                    }
                } else {
                    part.kernel.backward(
                        &inputs.discrete,
                        &fused.discrete,
                        dy,
                        d_discrete,
                        None,
                        rest_kernel,
                    );
                    count_pass(&part.kernel, rows, order, 1);
                }
            }
        };
        if rows >= PARALLEL_ROWS && par::threads() > 1 {
            rayon::join(own_side, rest_side);
        } else {
            own_side();
            rest_side();
        }
        let parts = [(&split.own, &*d_fused), (&split.shared, &*d_shared), (&split.discrete, &*d_discrete)];
        for (part, d_part) in parts {
            if let Some(part) = part {
                unfuse_part(layer, part, params, d_part, part_grads, grads);
            }
        }
    }
}
