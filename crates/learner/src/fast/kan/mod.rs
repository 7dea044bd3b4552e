//! The KAN agent on flat parameters: each layer's base weight, spline
//! weight and scaler stored as the candle layers hold them, run through
//! `kan-layer`'s slice kernels ([`KanKernel`]) on fused weights rebuilt
//! whenever the parameters change.
//!
//! A KAN layer is a sum over its inputs (each input's edge functions add
//! into every output), so the first layer can be cut by columns and the
//! parts summed. [`KanNet::split_first_layer`] cuts it three ways:
//! - the columns every agent of a transition observes alike (the pooled
//!   global λ map): their part is computed once per transition and added to
//!   each agent's row, its weight gradient taken once from the agents'
//!   summed output gradients;
//! - the columns that hold one of a few values (cell states 0, ½, 1, one-hot
//!   codes): their edge functions at those values are tabulated after every
//!   weight change, a row's part is looked up, and the gradient is the
//!   table's, weighted by the summed output gradients of the rows holding
//!   each value;
//! - the rest, computed row by row.
//!
//! Rows whose shared columns differ, or whose discrete columns hold another
//! value, are computed row by row, so the result never rests on what the
//! environment promises; only the rounding order changes (the sum is
//! re-associated).

use candle_core::Tensor;
use kan_layer::{KanConfig, KanKernel, KanScratch};

use super::layout::Layout;
use crate::LearnerError;
use crate::profile::count;
use split::{DISCRETE_VALUES, Split, SplitInputs, fuse_part, padded_outputs};

mod split;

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

/// Counts for the profile one pass of `kernel` over `rows` rows: each
/// input's k + 2 nonzero features (the base activation and k + 1 bases)
/// against every output, an FMA each.
fn count_pass(kernel: &KanKernel, rows: usize, order: usize, passes: usize) {
    count((2 * rows * kernel.n_in() * kernel.n_out() * (order + 2) * passes) as u64);
}

#[derive(Debug, Clone)]
pub(crate) struct KanNet {
    layers: Vec<Layer>,
    /// The first layer cut into parts by columns.
    split: Option<Split>,
    /// What the first layer's kernels are built from (for [`split_first_layer`](Self::split_first_layer)).
    config: KanConfig,
    first_grid: Vec<f32>,
}

/// Every layer's fused weight (with a split first layer: its own part's)
/// and, with a split, its other parts' and the discrete part's table.
#[derive(Debug, Default)]
pub(crate) struct KanFused {
    layers: Vec<Vec<f32>>,
    shared: Vec<f32>,
    discrete: Vec<f32>,
    /// The discrete part's edge values: [value][column][output, padded
    /// to [`padded_outputs`]].
    table: Vec<f32>,
    edges: Vec<f32>,
    /// Gathered parameters of one part (base, spline, scaler).
    gather: [Vec<f32>; 3],
    scratch: KanScratch,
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
    /// The layers after the first run on a scratch of their own: sharing
    /// one with the first layer (hundreds of inputs against a few) shrank
    /// its feature buffers and zero-filled them again as they regrew, on
    /// every pass.
    hidden_kernel: KanScratch,
    pair: [Vec<f32>; 2],
    hidden: [Vec<f32>; 2],
    dy: Vec<f32>,
    dx: Vec<f32>,
    d_fused: Vec<f32>,
    split: SplitInputs,
    part_out: [Vec<f32>; 2],
    /// Gradients of one part's base, spline and scaler, and its gathered spline and scaler.
    part_grads: [Vec<f32>; 5],
    /// Summed output gradients per discrete value and column (padded), and
    /// one value's of them unpadded.
    value_grads: [Vec<f32>; 2],
    /// What the split first layer's shared and discrete parts use while
    /// its own part's backward runs beside them.
    rest: RestBuffers,
}

/// The kernel buffers and fused-weight gradients of the split first
/// layer's shared and discrete parts.
#[derive(Debug, Default)]
struct RestBuffers {
    kernel: KanScratch,
    d_shared: Vec<f32>,
    d_discrete: Vec<f32>,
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

    /// Builds every layer's fused weight from `params`.
    pub fn fuse(&self, params: &[f32], fused: &mut KanFused) {
        let KanFused { layers, shared, discrete, table, edges, gather, scratch } = fused;
        layers.resize_with(self.layers.len(), Vec::new);
        for (l, (layer, fused)) in self.layers.iter().zip(layers.iter_mut()).enumerate() {
            let (base, spline) =
                (&params[layer.base..layer.spline()], &params[layer.spline()..layer.scaler()]);
            let scaler = layer.scaled.then(|| &params[layer.scaler()..layer.end()]);
            match (&self.split, l) {
                (Some(split), 0) => {
                    let parts = [
                        (&split.own, &mut *fused),
                        (&split.shared, &mut *shared),
                        (&split.discrete, &mut *discrete),
                    ];
                    for (part, out) in parts {
                        if let Some(part) = part {
                            fuse_part(layer, part, base, spline, scaler, gather, out);
                        }
                    }
                    if let Some(part) = &split.discrete {
                        let (width, n_out) = (part.width(), layer.n_out);
                        let padded = padded_outputs(n_out);
                        table.clear();
                        table.resize(DISCRETE_VALUES.len() * width * padded, 0.0);
                        edges.resize(width * n_out, 0.0);
                        for (&value, entries) in
                            DISCRETE_VALUES.iter().zip(table.chunks_exact_mut(width * padded))
                        {
                            part.kernel.edge_values(value, discrete, edges, scratch);
                            for (entry, edge) in
                                entries.chunks_exact_mut(padded).zip(edges.chunks_exact(n_out))
                            {
                                entry[..n_out].copy_from_slice(edge);
                            }
                        }
                    }
                }
                _ => {
                    fused.resize(layer.kernel.fused_len(), 0.0);
                    layer.kernel.fuse(base, spline, scaler, fused);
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
        let KanBuffers { kernel, split, part_out, .. } = buffers;
        if self.layers.len() == 1 {
            self.first_layer(&[fused], x, rows, &mut [q], kernel, split, part_out, false);
        } else {
            self.first_layer(&[fused], x, rows, &mut [&mut first], kernel, split, part_out, false);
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
        let KanBuffers { hidden_kernel: kernel, hidden, .. } = buffers;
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
            count_pass(&layer.kernel, rows, self.config.spline_order, 1);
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
        let KanBuffers { kernel, split, part_out, .. } = buffers;
        self.first_layer(&[online, target], x, rows, &mut [&mut a, &mut b], kernel, split, part_out, false);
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
        let KanBuffers { kernel, hidden_kernel, part_out, .. } = buffers;
        self.first_layer(
            &[fused],
            x,
            rows,
            &mut [&mut acts.outputs[0]],
            kernel,
            &mut acts.split,
            part_out,
            true,
        );
        for (l, layer) in self.layers.iter().enumerate().skip(1) {
            let (before, after) = acts.outputs.split_at_mut(l);
            let out = &mut after[0];
            out.resize(rows * layer.n_out, 0.0);
            layer.kernel.forward(&before[l - 1], &fused.layers[l], out, hidden_kernel);
            count_pass(&layer.kernel, rows, self.config.spline_order, 1);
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
            let KanBuffers { kernel, hidden_kernel, dy, dx, d_fused, .. } = buffers;
            let kernel = if l == 0 { kernel } else { hidden_kernel };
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
            count_pass(&layer.kernel, rows, self.config.spline_order, 1 + usize::from(want_dx));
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
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A [12, 7, 9] KAN on random parameters, and its twin whose first
    /// layer computes columns 3..8 once per group of 3 rows and looks
    /// columns 0 and 9..12 up.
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
        split.split_first_layer(3..8, &[0..1, 9..12], 3).unwrap();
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
        // Columns 0 and 9..12 hold cell states and codes.
        for (k, v) in x.iter_mut().enumerate() {
            if matches!(k % 12, 0 | 9..=11) {
                *v = [0.0, 0.5, 1.0][k * 7 % 3];
            }
        }
        let mut disagree = x.clone();
        disagree[12 + 4] += 0.25;
        let mut uncoded = x.clone();
        uncoded[24 + 10] = 0.3;
        for (x, grouped, coded) in [(&x, true, true), (&disagree, false, true), (&uncoded, true, false)] {
            let (mut fused_plain, mut fused_split) = (KanFused::default(), KanFused::default());
            plain.fuse(&params, &mut fused_plain);
            split.fuse(&params, &mut fused_split);
            let (mut b_plain, mut b_split) = (KanBuffers::default(), KanBuffers::default());
            let (mut q_plain, mut q_split) = (Vec::new(), Vec::new());
            plain.infer(&fused_plain, x, rows, &mut b_plain, &mut q_plain);
            split.infer(&fused_split, x, rows, &mut b_split, &mut q_split);
            assert_eq!((b_split.split.grouped, b_split.split.coded), (grouped, coded));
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
