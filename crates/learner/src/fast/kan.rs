//! The KAN agent on flat parameters: each layer's base weight, spline
//! weight and scaler stored as the candle layers hold them, run through
//! `kan-layer`'s slice kernels ([`KanKernel`]) on fused weights rebuilt
//! whenever the parameters change.
//!
//! A KAN layer is a sum over its inputs (each input's edge functions add
//! into every output), so the first layer can be cut by columns and the
//! parts summed. [`KanNet::share_columns`] does that for the columns every
//! agent of a transition observes alike (the pooled global λ map): their
//! part is computed once per transition and added to each agent's row, and
//! its weight gradient is taken once from the agents' summed output
//! gradients. Rows whose shared columns turn out to differ are computed
//! row by row, so the result never depends on that promise; only the
//! rounding order changes (the sum is re-associated).

use std::ops::Range;

use candle_core::Tensor;
use kan_layer::{KanConfig, KanKernel, KanScratch};

use super::layout::Layout;
use crate::LearnerError;

/// One layer: its kernel (knots and shape) and where its variables lie.
#[derive(Debug, Clone)]
struct Layer {
    kernel: KanKernel,
    n_in: usize,
    n_out: usize,
    n_bases: usize,
    /// base [out, in], then spline [out, in, G+k], then scaler [out, in] (if any).
    base: usize,
    scaled: bool,
}

impl Layer {
    fn spline(&self) -> usize {
        self.base + self.n_out * self.n_in
    }

    fn scaler(&self) -> usize {
        self.spline() + self.n_out * self.n_in * self.n_bases
    }

    fn end(&self) -> usize {
        self.scaler() + if self.scaled { self.n_out * self.n_in } else { 0 }
    }
}

#[derive(Debug, Clone)]
pub(crate) struct KanNet {
    layers: Vec<Layer>,
    /// The first layer cut into the columns a transition's agents share and the rest.
    split: Option<Split>,
    /// What the first layer's kernels are built from (for [`share_columns`](Self::share_columns)).
    config: KanConfig,
    first_grid: Vec<f32>,
}

/// The first layer as two kernels over disjoint columns of its input.
#[derive(Debug, Clone)]
struct Split {
    /// The input columns every row of a group holds alike.
    shared: Range<usize>,
    /// Rows per group: the agents of one transition.
    group: usize,
    /// Over the other columns, in order.
    own: KanKernel,
    /// Over `shared`.
    common: KanKernel,
    /// The other columns, in order.
    own_columns: Vec<usize>,
}

/// Fuses the part of `layer` over input columns `columns` for `kernel`,
/// gathering its parameters into `gather` first.
#[allow(clippy::too_many_arguments)]
fn fuse_part(
    layer: &Layer,
    kernel: &KanKernel,
    columns: impl Iterator<Item = usize> + Clone,
    base: &[f32],
    spline: &[f32],
    scaler: Option<&[f32]>,
    gather: &mut [Vec<f32>; 3],
    out: &mut Vec<f32>,
) {
    let (n_out, n_in, nb) = (layer.n_out, layer.n_in, layer.n_bases);
    let [g_base, g_spline, g_scaler] = gather;
    gather_columns(base, n_out, n_in, 1, columns.clone(), g_base);
    gather_columns(spline, n_out, n_in, nb, columns.clone(), g_spline);
    if let Some(scaler) = scaler {
        gather_columns(scaler, n_out, n_in, 1, columns, g_scaler);
    }
    out.resize(kernel.fused_len(), 0.0);
    kernel.fuse(g_base, g_spline, scaler.map(|_| &g_scaler[..]), out);
}

/// Every layer's fused weight (with a split first layer: its own part)
/// and, with a split, the first layer's shared part.
#[derive(Debug, Default)]
pub(crate) struct KanFused {
    layers: Vec<Vec<f32>>,
    common: Vec<f32>,
    /// Gathered parameters of one part (base, spline, scaler).
    gather: [Vec<f32>; 3],
}

/// The first layer's input cut into its two parts.
#[derive(Debug, Default)]
struct SplitInputs {
    own: Vec<f32>,
    common: Vec<f32>,
    /// Whether `common` holds one row per group (else one per row).
    grouped: bool,
}

/// What a training forward keeps for the backward pass.
#[derive(Debug, Default)]
pub(crate) struct KanActs {
    /// The input of every layer after the first, and the action values.
    pub outputs: Vec<Vec<f32>>,
    split: SplitInputs,
}

/// Buffers of the KAN passes.
#[derive(Debug, Default)]
pub(crate) struct KanBuffers {
    kernel: KanScratch,
    pair: [Vec<f32>; 2],
    hidden: [Vec<f32>; 2],
    dy: Vec<f32>,
    dx: Vec<f32>,
    d_fused: Vec<f32>,
    split: SplitInputs,
    common_out: [Vec<f32>; 2],
    /// Gradients of one part's base, spline and scaler, and its gathered spline and scaler.
    part_grads: [Vec<f32>; 5],
}

/// Appends columns `columns` of `src` (`[n_out, n_in, per]` row-major) to `dst`, as `[n_out, |columns|, per]`.
fn gather_columns(
    src: &[f32],
    n_out: usize,
    n_in: usize,
    per: usize,
    columns: impl Iterator<Item = usize> + Clone,
    dst: &mut Vec<f32>,
) {
    dst.clear();
    for o in 0..n_out {
        for c in columns.clone() {
            let at = (o * n_in + c) * per;
            dst.extend_from_slice(&src[at..at + per]);
        }
    }
}

/// Adds `part` (`[n_out, |columns|, per]`) into columns `columns` of `dst` (`[n_out, n_in, per]`).
fn scatter_add_columns(
    part: &[f32],
    n_out: usize,
    n_in: usize,
    per: usize,
    columns: impl Iterator<Item = usize> + Clone,
    dst: &mut [f32],
) {
    let mut from = part.chunks_exact(per);
    for o in 0..n_out {
        for c in columns.clone() {
            let at = (o * n_in + c) * per;
            let values = from.next().unwrap_or_default();
            for (d, v) in dst[at..at + per].iter_mut().zip(values) {
                *d += v;
            }
        }
    }
}

impl KanNet {
    /// Appends the layers of the candle KAN named `prefix.layers.{i}` to
    /// `layout`; their knots come from the `grid` tensors `get` finds.
    pub fn new(
        config: &KanConfig,
        widths: &[usize],
        prefix: &str,
        layout: &mut Layout,
        get: &dyn Fn(&str) -> Option<Tensor>,
    ) -> Result<KanNet, LearnerError> {
        let mut layers = Vec::new();
        let mut first_grid = Vec::new();
        let nb = config.n_bases();
        for (i, w) in widths.windows(2).enumerate() {
            let (n_in, n_out) = (w[0], w[1]);
            let name = |part: &str| format!("{prefix}.layers.{i}.{part}");
            let grid = get(&name("grid")).ok_or_else(|| {
                LearnerError::Checkpoint(format!("no tensor {} for the fast path", name("grid")))
            })?;
            let grid = grid.flatten_all()?.to_dtype(candle_core::DType::F32)?.to_vec1::<f32>()?;
            let kernel = KanKernel::new(config, n_in, n_out, &grid)?;
            if i == 0 {
                first_grid.clone_from(&grid);
            }
            let base = layout.reserve(n_out * n_in);
            layout.copied(name("base_weight"), vec![n_out, n_in], base);
            let spline = layout.reserve(n_out * n_in * nb);
            layout.copied(name("spline_weight"), vec![n_out, n_in, nb], spline);
            if config.standalone_scaler {
                let scaler = layout.reserve(n_out * n_in);
                layout.copied(name("spline_scaler"), vec![n_out, n_in], scaler);
            }
            layers.push(Layer { kernel, n_in, n_out, n_bases: nb, base, scaled: config.standalone_scaler });
        }
        Ok(KanNet { layers, split: None, config: *config, first_grid })
    }

    /// Computes the first layer's part over input columns `shared` once per
    /// group of `group` consecutive rows whose values there are equal (the
    /// agents of one transition and its pooled map); nothing changes for an
    /// empty range, a group of one, or a range that is the whole input.
    pub fn share_columns(&mut self, shared: Range<usize>, group: usize) -> Result<(), LearnerError> {
        let (config, grid) = (&self.config, &self.first_grid);
        let first = &self.layers[0];
        let n_in = first.n_in;
        if shared.is_empty() || group < 2 || shared.end > n_in || shared.len() == n_in {
            self.split = None;
            return Ok(());
        }
        let knots = config.n_knots();
        let rows = |columns: &mut dyn Iterator<Item = usize>| -> Vec<f32> {
            columns.flat_map(|c| grid[c * knots..(c + 1) * knots].iter().copied()).collect()
        };
        let own_columns: Vec<usize> = (0..shared.start).chain(shared.end..n_in).collect();
        let own =
            KanKernel::new(config, own_columns.len(), first.n_out, &rows(&mut own_columns.iter().copied()))?;
        let common = KanKernel::new(config, shared.len(), first.n_out, &rows(&mut shared.clone()))?;
        self.split = Some(Split { shared, group, own, common, own_columns });
        Ok(())
    }

    /// Builds every layer's fused weight from `params`.
    pub fn fuse(&self, params: &[f32], fused: &mut KanFused) {
        let KanFused { layers, common, gather } = fused;
        layers.resize_with(self.layers.len(), Vec::new);
        for (l, (layer, fused)) in self.layers.iter().zip(layers.iter_mut()).enumerate() {
            let (base, spline) =
                (&params[layer.base..layer.spline()], &params[layer.spline()..layer.scaler()]);
            let scaler = layer.scaled.then(|| &params[layer.scaler()..layer.end()]);
            match (&self.split, l) {
                (Some(split), 0) => {
                    let own = split.own_columns.iter().copied();
                    fuse_part(layer, &split.own, own, base, spline, scaler, gather, fused);
                    fuse_part(
                        layer,
                        &split.common,
                        split.shared.clone(),
                        base,
                        spline,
                        scaler,
                        gather,
                        common,
                    );
                }
                _ => {
                    fused.resize(layer.kernel.fused_len(), 0.0);
                    layer.kernel.fuse(base, spline, scaler, fused);
                }
            }
        }
    }

    /// The first layer at `x` (`rows × in`) with each weight of `fused`
    /// into the output of the same index (at most two).
    #[allow(clippy::too_many_arguments)]
    fn first_layer(
        &self,
        fused: &[&KanFused],
        x: &[f32],
        rows: usize,
        ys: &mut [&mut Vec<f32>],
        kernel: &mut KanScratch,
        inputs: &mut SplitInputs,
        common_out: &mut [Vec<f32>; 2],
    ) {
        let (n, first) = (fused.len(), &self.layers[0]);
        assert!(n <= 2 && ys.len() == n, "one output per weight, at most two");
        let n_out = first.n_out;
        for y in ys.iter_mut() {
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
            return;
        };
        split_inputs(split, first.n_in, x, rows, inputs);
        let common_rows = if inputs.grouped { rows / split.group } else { rows };
        {
            let mut views: [&mut [f32]; 2] = [&mut [], &mut []];
            for (v, y) in views.iter_mut().zip(ys.iter_mut()) {
                *v = &mut y[..];
            }
            split.own.forward_many(&inputs.own, &weights(|f| &f.layers[0])[..n], &mut views[..n], kernel);
        }
        let [c0, c1] = common_out;
        c0.resize(common_rows * n_out, 0.0);
        c1.resize(common_rows * n_out, 0.0);
        let mut views: [&mut [f32]; 2] = [&mut c0[..], &mut c1[..]];
        split.common.forward_many(&inputs.common, &weights(|f| &f.common)[..n], &mut views[..n], kernel);
        let per_row = if inputs.grouped { split.group } else { 1 };
        for (y, common) in ys.iter_mut().zip([&*c0, &*c1]) {
            for (rows_of_group, common_row) in
                y.chunks_exact_mut(per_row * n_out).zip(common.chunks_exact(n_out))
            {
                for row in rows_of_group.chunks_exact_mut(n_out) {
                    for (v, c) in row.iter_mut().zip(common_row) {
                        *v += c;
                    }
                }
            }
        }
    }

    /// Action values of `rows` observations (`rows × in`) into `q`, with
    /// the fused weights of [`fuse`](Self::fuse).
    pub fn infer(
        &self,
        fused: &KanFused,
        x: &[f32],
        rows: usize,
        buffers: &mut KanBuffers,
        q: &mut Vec<f32>,
    ) {
        let mut first = std::mem::take(&mut buffers.pair[0]);
        let KanBuffers { kernel, split, common_out, .. } = buffers;
        if self.layers.len() == 1 {
            self.first_layer(&[fused], x, rows, &mut [q], kernel, split, common_out);
        } else {
            self.first_layer(&[fused], x, rows, &mut [&mut first], kernel, split, common_out);
            self.infer_from(1, fused, &first, rows, buffers, q);
        }
        buffers.pair[0] = first;
    }

    /// [`infer`](Self::infer) from layer `from` ≥ 1 on, `x` being that layer's input.
    fn infer_from(
        &self,
        from: usize,
        fused: &KanFused,
        x: &[f32],
        rows: usize,
        buffers: &mut KanBuffers,
        q: &mut Vec<f32>,
    ) {
        let last = self.layers.len() - 1;
        let KanBuffers { kernel, hidden, .. } = buffers;
        let [even, odd] = hidden;
        for (l, layer) in self.layers.iter().enumerate().skip(from) {
            // Layer l writes the buffer of its parity (the last one `q`) and reads l − 1's.
            let (input, out): (&[f32], &mut Vec<f32>) = match (l, l % 2) {
                (l, _) if l == from => (
                    x,
                    if l == last {
                        &mut *q
                    } else if l % 2 == 0 {
                        &mut *even
                    } else {
                        &mut *odd
                    },
                ),
                (_, 1) => (&even[..], if l == last { &mut *q } else { &mut *odd }),
                _ => (&odd[..], if l == last { &mut *q } else { &mut *even }),
            };
            out.resize(rows * layer.n_out, 0.0);
            layer.kernel.forward(input, &fused.layers[l], out, kernel);
        }
    }

    /// The online and target networks on the same observations: the first
    /// layer's features of `x` computed once for both.
    #[allow(clippy::too_many_arguments)]
    pub fn infer_pair(
        &self,
        online: &KanFused,
        target: &KanFused,
        x: &[f32],
        rows: usize,
        buffers: &mut KanBuffers,
        q_online: &mut Vec<f32>,
        q_target: &mut Vec<f32>,
    ) {
        let [mut a, mut b] = std::mem::take(&mut buffers.pair);
        let KanBuffers { kernel, split, common_out, .. } = buffers;
        self.first_layer(&[online, target], x, rows, &mut [&mut a, &mut b], kernel, split, common_out);
        if self.layers.len() == 1 {
            q_online.clone_from(&a);
            q_target.clone_from(&b);
        } else {
            self.infer_from(1, online, &a, rows, buffers, q_online);
            self.infer_from(1, target, &b, rows, buffers, q_target);
        }
        buffers.pair = [a, b];
    }

    /// A training forward: action values, with every layer's output kept.
    pub fn forward(
        &self,
        fused: &KanFused,
        x: &[f32],
        rows: usize,
        acts: &mut KanActs,
        buffers: &mut KanBuffers,
    ) {
        let n = self.layers.len();
        acts.outputs.resize_with(n, Vec::new);
        let KanBuffers { kernel, common_out, .. } = buffers;
        self.first_layer(&[fused], x, rows, &mut [&mut acts.outputs[0]], kernel, &mut acts.split, common_out);
        for (l, layer) in self.layers.iter().enumerate().skip(1) {
            let (before, after) = acts.outputs.split_at_mut(l);
            let out = &mut after[0];
            out.resize(rows * layer.n_out, 0.0);
            layer.kernel.forward(&before[l - 1], &fused.layers[l], out, kernel);
        }
    }

    /// Adds into `grads` the gradients of a loss whose derivative is
    /// `dq_taken[row]` at the value of action `actions[row]` (0 elsewhere).
    #[allow(clippy::too_many_arguments)]
    pub fn backward(
        &self,
        params: &[f32],
        fused: &KanFused,
        x: &[f32],
        rows: usize,
        acts: &KanActs,
        actions: &[u32],
        dq_taken: &[f32],
        grads: &mut [f32],
        buffers: &mut KanBuffers,
    ) {
        let n = self.layers.len();
        let n_actions = self.layers[n - 1].n_out;
        {
            let dy = &mut buffers.dy;
            dy.clear();
            dy.resize(rows * n_actions, 0.0);
            for r in 0..rows {
                dy[r * n_actions + actions[r] as usize] = dq_taken[r];
            }
        }
        for l in (0..n).rev() {
            let layer = &self.layers[l];
            if l == 0
                && let Some(split) = &self.split
            {
                self.split_backward(split, params, fused, rows, &acts.split, grads, buffers);
                break;
            }
            let KanBuffers { kernel, dy, dx, d_fused, .. } = buffers;
            let input: &[f32] = if l == 0 { x } else { &acts.outputs[l - 1] };
            d_fused.clear();
            d_fused.resize(layer.kernel.fused_len(), 0.0);
            let want_dx = l > 0;
            if want_dx {
                dx.resize(rows * layer.n_in, 0.0);
            }
            layer.kernel.backward(
                input,
                &fused.layers[l],
                dy,
                d_fused,
                want_dx.then_some(&mut dx[..]),
                kernel,
            );
            let (head, rest) = grads[layer.base..layer.end()].split_at_mut(layer.n_out * layer.n_in);
            let (d_spline, d_scaler) = rest.split_at_mut(layer.n_out * layer.n_in * layer.n_bases);
            let scaler = layer.scaled.then(|| {
                (&params[layer.spline()..layer.scaler()], &params[layer.scaler()..layer.end()], d_scaler)
            });
            layer.kernel.unfuse_grad(d_fused, head, d_spline, scaler);
            if want_dx {
                std::mem::swap(dy, dx);
            }
        }
    }

    /// The first layer's weight gradients given `buffers.dy` (its output
    /// gradient) when it is split: the own part from every row, the shared
    /// part from each group's summed output gradients (its features are the
    /// same on every row of the group).
    #[allow(clippy::too_many_arguments)]
    fn split_backward(
        &self,
        split: &Split,
        params: &[f32],
        fused: &KanFused,
        rows: usize,
        inputs: &SplitInputs,
        grads: &mut [f32],
        buffers: &mut KanBuffers,
    ) {
        let layer = &self.layers[0];
        let n_out = layer.n_out;
        let KanBuffers { kernel, dy, dx: dy_common, d_fused, part_grads, .. } = buffers;
        d_fused.clear();
        d_fused.resize(split.own.fused_len(), 0.0);
        split.own.backward(&inputs.own, &fused.layers[0], dy, d_fused, None, kernel);
        let own = split.own_columns.iter().copied();
        unfuse_part(layer, &split.own, own, params, d_fused, part_grads, grads);

        dy_common.clear();
        if inputs.grouped {
            for group in dy.chunks_exact(split.group * n_out) {
                let at = dy_common.len();
                dy_common.extend_from_slice(&group[..n_out]);
                for row in group.chunks_exact(n_out).skip(1) {
                    for (d, v) in dy_common[at..].iter_mut().zip(row) {
                        *d += v;
                    }
                }
            }
        } else {
            dy_common.extend_from_slice(&dy[..rows * n_out]);
        }
        d_fused.clear();
        d_fused.resize(split.common.fused_len(), 0.0);
        split.common.backward(&inputs.common, &fused.common, dy_common, d_fused, None, kernel);
        unfuse_part(layer, &split.common, split.shared.clone(), params, d_fused, part_grads, grads);
    }
}

/// Adds into `grads` (at `layer`'s variables) the parameter gradients of
/// the part of `layer` over input columns `columns`, given the gradient
/// `d_fused` of its fused weight.
fn unfuse_part(
    layer: &Layer,
    kernel: &KanKernel,
    columns: impl Iterator<Item = usize> + Clone,
    params: &[f32],
    d_fused: &[f32],
    part: &mut [Vec<f32>; 5],
    grads: &mut [f32],
) {
    let (n_out, n_in, nb) = (layer.n_out, layer.n_in, layer.n_bases);
    let width = columns.clone().count();
    let [d_base, d_spline, d_scaler, spline, scaler] = part;
    for (buffer, len) in
        [(&mut *d_base, n_out * width), (&mut *d_spline, n_out * width * nb), (&mut *d_scaler, n_out * width)]
    {
        buffer.clear();
        buffer.resize(len, 0.0);
    }
    if layer.scaled {
        gather_columns(&params[layer.spline()..layer.scaler()], n_out, n_in, nb, columns.clone(), spline);
        gather_columns(&params[layer.scaler()..layer.end()], n_out, n_in, 1, columns.clone(), scaler);
        kernel.unfuse_grad(d_fused, d_base, d_spline, Some((&spline[..], &scaler[..], &mut d_scaler[..])));
    } else {
        kernel.unfuse_grad(d_fused, d_base, d_spline, None);
    }
    let (base_at, spline_at, scaler_at, end) = (layer.base, layer.spline(), layer.scaler(), layer.end());
    scatter_add_columns(d_base, n_out, n_in, 1, columns.clone(), &mut grads[base_at..spline_at]);
    scatter_add_columns(d_spline, n_out, n_in, nb, columns.clone(), &mut grads[spline_at..scaler_at]);
    if layer.scaled {
        scatter_add_columns(d_scaler, n_out, n_in, 1, columns, &mut grads[scaler_at..end]);
    }
}

/// Cuts the first layer's input `x` (`rows × n_in`) into its own columns
/// and its shared ones, the latter once per group when every row of each
/// group holds the same values there.
fn split_inputs(split: &Split, n_in: usize, x: &[f32], rows: usize, inputs: &mut SplitInputs) {
    let shared = split.shared.clone();
    inputs.own.clear();
    for row in x.chunks_exact(n_in) {
        inputs.own.extend_from_slice(&row[..shared.start]);
        inputs.own.extend_from_slice(&row[shared.end..]);
    }
    let group = split.group;
    inputs.grouped = rows.is_multiple_of(group)
        && x.chunks_exact(n_in * group).all(|rows_of_group| {
            let first = &rows_of_group[shared.clone()];
            rows_of_group.chunks_exact(n_in).skip(1).all(|row| row[shared.clone()] == *first)
        });
    inputs.common.clear();
    let step = if inputs.grouped { n_in * group } else { n_in };
    for chunk in x.chunks_exact(step) {
        inputs.common.extend_from_slice(&chunk[shared.clone()]);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A [12, 7, 9] KAN on random parameters, and its twin whose first
    /// layer computes columns 3..8 once per group of 3 rows.
    fn nets() -> (KanNet, KanNet, Vec<f32>) {
        let config = KanConfig::new();
        let knots: Vec<f32> = config.uniform_knots().iter().map(|&t| t as f32).collect();
        let widths = [12, 7, 9];
        let get = |name: &str| {
            let layer: usize = name.split('.').nth(2)?.parse().ok()?;
            let n_in = widths[layer];
            let grid: Vec<f32> = (0..n_in).flat_map(|_| knots.iter().copied()).collect();
            Tensor::from_vec(grid, (n_in, knots.len()), &candle_core::Device::Cpu).ok()
        };
        let mut layout = Layout::default();
        let plain = KanNet::new(&config, &widths, "agent", &mut layout, &get).unwrap();
        let mut split = plain.clone();
        split.share_columns(3..8, 3).unwrap();
        assert!(split.split.is_some());
        let mut state = 7u64;
        let params = (0..layout.len())
            .map(|_| {
                state = state.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
                ((state >> 40) as f32 / (1u64 << 24) as f32 - 0.5) * 0.6
            })
            .collect();
        (plain, split, params)
    }

    fn close(what: &str, a: &[f32], b: &[f32]) {
        assert_eq!(a.len(), b.len(), "{what}");
        let scale = b.iter().fold(1e-6f32, |m, v| m.max(v.abs()));
        for (i, (x, y)) in a.iter().zip(b).enumerate() {
            assert!((x - y).abs() <= 2e-6 * scale, "{what}[{i}]: {x} vs {y}");
        }
    }

    #[test]
    fn a_first_layer_split_by_columns_gives_the_whole_layer() {
        let (plain, split, params) = nets();
        let rows = 12;
        let mut x: Vec<f32> = (0..rows * 12).map(|k| ((k * 37 % 101) as f32 / 50.0) - 1.0).collect();
        // Groups of three rows agree on columns 3..8, as a transition's agents do.
        for group in 0..rows / 3 {
            for row in 1..3 {
                let (head, tail) = x.split_at_mut((group * 3 + row) * 12);
                tail[3..8].copy_from_slice(&head[group * 36 + 3..group * 36 + 8]);
            }
        }
        let mut disagree = x.clone();
        disagree[12 + 4] += 0.25;
        for (x, grouped) in [(&x, true), (&disagree, false)] {
            let (mut fused_plain, mut fused_split) = (KanFused::default(), KanFused::default());
            plain.fuse(&params, &mut fused_plain);
            split.fuse(&params, &mut fused_split);
            let (mut b_plain, mut b_split) = (KanBuffers::default(), KanBuffers::default());
            let (mut q_plain, mut q_split) = (Vec::new(), Vec::new());
            plain.infer(&fused_plain, x, rows, &mut b_plain, &mut q_plain);
            split.infer(&fused_split, x, rows, &mut b_split, &mut q_split);
            assert_eq!(b_split.split.grouped, grouped);
            close("infer", &q_split, &q_plain);
            let (mut t_plain, mut t_split) = (Vec::new(), Vec::new());
            plain.infer_pair(&fused_plain, &fused_plain, x, rows, &mut b_plain, &mut q_plain, &mut t_plain);
            split.infer_pair(&fused_split, &fused_split, x, rows, &mut b_split, &mut q_split, &mut t_split);
            close("infer_pair online", &q_split, &q_plain);
            close("infer_pair target", &t_split, &t_plain);

            let (mut a_plain, mut a_split) = (KanActs::default(), KanActs::default());
            plain.forward(&fused_plain, x, rows, &mut a_plain, &mut b_plain);
            split.forward(&fused_split, x, rows, &mut a_split, &mut b_split);
            close("forward", a_split.outputs.last().unwrap(), a_plain.outputs.last().unwrap());
            let actions: Vec<u32> = (0..rows as u32).map(|r| r * 5 % 9).collect();
            let dq: Vec<f32> = (0..rows).map(|r| (r as f32 - 5.5) / 7.0).collect();
            let (mut g_plain, mut g_split) = (vec![0f32; params.len()], vec![0f32; params.len()]);
            plain.backward(
                &params,
                &fused_plain,
                x,
                rows,
                &a_plain,
                &actions,
                &dq,
                &mut g_plain,
                &mut b_plain,
            );
            split.backward(
                &params,
                &fused_split,
                x,
                rows,
                &a_split,
                &actions,
                &dq,
                &mut g_split,
                &mut b_split,
            );
            assert!(g_plain.iter().any(|&g| g != 0.0));
            close("gradients", &g_split, &g_plain);
        }
    }
}
