//! The KAN agent on flat parameters: each layer's base weight, spline
//! weight and scaler stored as the candle layers hold them, run through
//! `kan-layer`'s slice kernels ([`KanKernel`]) on fused weights rebuilt
//! whenever the parameters change.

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
}

/// What a training forward keeps for the backward pass.
#[derive(Debug, Default)]
pub(crate) struct KanActs {
    /// The input of every layer after the first, and the action values.
    pub outputs: Vec<Vec<f32>>,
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
        let nb = config.n_bases();
        for (i, w) in widths.windows(2).enumerate() {
            let (n_in, n_out) = (w[0], w[1]);
            let name = |part: &str| format!("{prefix}.layers.{i}.{part}");
            let grid = get(&name("grid")).ok_or_else(|| {
                LearnerError::Checkpoint(format!("no tensor {} for the fast path", name("grid")))
            })?;
            let grid = grid.flatten_all()?.to_dtype(candle_core::DType::F32)?.to_vec1::<f32>()?;
            let kernel = KanKernel::new(config, n_in, n_out, &grid)?;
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
        Ok(KanNet { layers })
    }

    /// Builds every layer's fused weight from `params`.
    pub fn fuse(&self, params: &[f32], fused: &mut Vec<Vec<f32>>) {
        fused.resize_with(self.layers.len(), Vec::new);
        for (layer, fused) in self.layers.iter().zip(fused.iter_mut()) {
            fused.resize(layer.kernel.fused_len(), 0.0);
            let scaler = layer.scaled.then(|| &params[layer.scaler()..layer.end()]);
            layer.kernel.fuse(
                &params[layer.base..layer.spline()],
                &params[layer.spline()..layer.scaler()],
                scaler,
                fused,
            );
        }
    }

    /// Action values of `rows` observations (`rows × in`) into `q`, with
    /// the fused weights of [`fuse`](Self::fuse).
    pub fn infer(
        &self,
        fused: &[Vec<f32>],
        x: &[f32],
        rows: usize,
        buffers: &mut KanBuffers,
        q: &mut Vec<f32>,
    ) {
        self.infer_from(0, fused, x, rows, buffers, q);
    }

    /// [`infer`](Self::infer) from layer `from` on, `x` being that layer's input.
    fn infer_from(
        &self,
        from: usize,
        fused: &[Vec<f32>],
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
            layer.kernel.forward(input, &fused[l], out, kernel);
        }
    }

    /// The online and target networks on the same observations: the first
    /// layer's features of `x` computed once for both.
    #[allow(clippy::too_many_arguments)]
    pub fn infer_pair(
        &self,
        online: &[Vec<f32>],
        target: &[Vec<f32>],
        x: &[f32],
        rows: usize,
        buffers: &mut KanBuffers,
        q_online: &mut Vec<f32>,
        q_target: &mut Vec<f32>,
    ) {
        let first = &self.layers[0];
        let KanBuffers { kernel, pair, .. } = buffers;
        let [a, b] = pair;
        a.resize(rows * first.n_out, 0.0);
        b.resize(rows * first.n_out, 0.0);
        first.kernel.forward_many(x, &[&online[0], &target[0]], &mut [&mut a[..], &mut b[..]], kernel);
        if self.layers.len() == 1 {
            (q_online.clone_from(a), q_target.clone_from(b));
            return;
        }
        let (a, b) = (std::mem::take(a), std::mem::take(b));
        self.infer_from(1, online, &a, rows, buffers, q_online);
        self.infer_from(1, target, &b, rows, buffers, q_target);
        buffers.pair = [a, b];
    }

    /// A training forward: action values, with every layer's output kept.
    pub fn forward(
        &self,
        fused: &[Vec<f32>],
        x: &[f32],
        rows: usize,
        acts: &mut KanActs,
        buffers: &mut KanBuffers,
    ) {
        let n = self.layers.len();
        acts.outputs.resize_with(n, Vec::new);
        for (l, layer) in self.layers.iter().enumerate() {
            let (before, after) = acts.outputs.split_at_mut(l);
            let input: &[f32] = if l == 0 { x } else { &before[l - 1] };
            let out = &mut after[0];
            out.resize(rows * layer.n_out, 0.0);
            layer.kernel.forward(input, &fused[l], out, &mut buffers.kernel);
        }
    }

    /// Adds into `grads` the gradients of a loss whose derivative is
    /// `dq_taken[row]` at the value of action `actions[row]` (0 elsewhere).
    #[allow(clippy::too_many_arguments)]
    pub fn backward(
        &self,
        params: &[f32],
        fused: &[Vec<f32>],
        x: &[f32],
        rows: usize,
        acts: &KanActs,
        actions: &[u32],
        dq_taken: &[f32],
        grads: &mut [f32],
        buffers: &mut KanBuffers,
    ) {
        let n = self.layers.len();
        let KanBuffers { kernel, dy, dx, d_fused, .. } = buffers;
        let n_actions = self.layers[n - 1].n_out;
        dy.clear();
        dy.resize(rows * n_actions, 0.0);
        for r in 0..rows {
            dy[r * n_actions + actions[r] as usize] = dq_taken[r];
        }
        for l in (0..n).rev() {
            let layer = &self.layers[l];
            let input: &[f32] = if l == 0 { x } else { &acts.outputs[l - 1] };
            d_fused.clear();
            d_fused.resize(layer.kernel.fused_len(), 0.0);
            let want_dx = l > 0;
            if want_dx {
                dx.resize(rows * layer.n_in, 0.0);
            }
            layer.kernel.backward(input, &fused[l], dy, d_fused, want_dx.then_some(&mut dx[..]), kernel);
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
