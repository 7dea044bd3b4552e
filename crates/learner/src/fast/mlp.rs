//! The MLP agent on flat parameters: `[in, h₁, …, 9]` with ReLU between
//! layers, each layer's weight stored transposed (`in × out`, so a forward
//! pass is `X · Wᵀ` with B row-major) followed by its bias.

use fast_kernels::Mat;

use super::layout::Layout;
use super::par::gemm;

/// Where each layer's weight and bias lie in the flat parameters.
#[derive(Debug, Clone)]
pub(crate) struct Mlp {
    pub widths: Vec<usize>,
    weights: Vec<usize>,
    biases: Vec<usize>,
}

/// What a training forward keeps for the backward pass.
#[derive(Debug, Default)]
pub(crate) struct MlpActs {
    /// Post-activation outputs of every layer (the last: the action values).
    pub outputs: Vec<Vec<f32>>,
}

impl Mlp {
    /// Appends the layers of the candle MLP named `prefix.layer{i}` to `layout`.
    pub fn new(widths: &[usize], prefix: &str, layout: &mut Layout) -> Mlp {
        let (mut weights, mut biases) = (Vec::new(), Vec::new());
        for (i, w) in widths.windows(2).enumerate() {
            let (n_in, n_out) = (w[0], w[1]);
            let block = layout.reserve(n_in * n_out);
            layout.transposed(format!("{prefix}.layer{i}.weight"), n_out, n_in, block, n_out);
            weights.push(block);
            let bias = layout.reserve(n_out);
            layout.copied(format!("{prefix}.layer{i}.bias"), vec![n_out], bias);
            biases.push(bias);
        }
        Mlp { widths: widths.to_vec(), weights, biases }
    }

    fn n_layers(&self) -> usize {
        self.widths.len() - 1
    }

    /// Layer `l`'s (weight offset, inputs, outputs), bias offset.
    fn layer(&self, l: usize) -> ((usize, usize, usize), usize) {
        ((self.weights[l], self.widths[l], self.widths[l + 1]), self.biases[l])
    }

    /// Action values of `rows` observations (`rows × in`) into `q` (`rows × 9`).
    pub fn infer(
        &self,
        params: &[f32],
        x: &[f32],
        rows: usize,
        scratch: &mut [Vec<f32>; 2],
        q: &mut Vec<f32>,
    ) {
        let last = self.n_layers() - 1;
        let [even, odd] = scratch;
        for l in 0..=last {
            let ((w, n_in, n_out), b) = self.layer(l);
            // Layer l writes the buffer of its parity (the last one `q`) and reads l − 1's.
            let (input, out): (&[f32], &mut Vec<f32>) = match (l, l % 2) {
                (0, _) => (x, if l == last { &mut *q } else { &mut *even }),
                (_, 1) => (&even[..], if l == last { &mut *q } else { &mut *odd }),
                _ => (&odd[..], if l == last { &mut *q } else { &mut *even }),
            };
            out.resize(rows * n_out, 0.0);
            dense(params, input, rows, n_in, n_in, w, b, n_out, out, n_out);
            if l < last {
                relu(out);
            }
        }
    }

    /// The online and target networks on the same observations: their first
    /// layers as one product (one pass over `x`), the rest one by one.
    #[allow(clippy::too_many_arguments)]
    pub fn infer_pair(
        &self,
        online: &[f32],
        target: &[f32],
        x: &[f32],
        rows: usize,
        fused: &mut Vec<f32>,
        hidden: &mut [Vec<f32>; 3],
        q_online: &mut Vec<f32>,
        q_target: &mut Vec<f32>,
    ) {
        let ((w, n_in, h), b) = self.layer(0);
        // [W_online | W_target]ᵀ side by side, and their biases.
        fused.resize(n_in * 2 * h + 2 * h, 0.0);
        for p in 0..n_in {
            fused[p * 2 * h..p * 2 * h + h].copy_from_slice(&online[w + p * h..w + (p + 1) * h]);
            fused[p * 2 * h + h..(p + 1) * 2 * h].copy_from_slice(&target[w + p * h..w + (p + 1) * h]);
        }
        let bias_at = n_in * 2 * h;
        fused[bias_at..bias_at + h].copy_from_slice(&online[b..b + h]);
        fused[bias_at + h..bias_at + 2 * h].copy_from_slice(&target[b..b + h]);
        let [first, rest_a, rest_b] = hidden;
        first.resize(rows * 2 * h, 0.0);
        let (weights, biases) = fused.split_at(bias_at);
        gemm(Mat::rows(x, rows, n_in, n_in), Mat::rows(weights, n_in, 2 * h, 2 * h), 0.0, first, 2 * h);
        add_bias(first, biases);
        relu(first);
        let mut rest = [std::mem::take(rest_a), std::mem::take(rest_b)];
        for (params, half, q) in [(online, 0, &mut *q_online), (target, h, &mut *q_target)] {
            self.rest(params, &first[half..], rows, h, 2 * h, &mut rest, q);
        }
        let [a, b] = rest;
        (*rest_a, *rest_b) = (a, b);
    }

    /// Layers 1.. from the first layer's output `input` (`rows × width`,
    /// rows `stride` apart), through the two buffers of `scratch`.
    #[allow(clippy::too_many_arguments)]
    fn rest(
        &self,
        params: &[f32],
        input: &[f32],
        rows: usize,
        width: usize,
        stride: usize,
        scratch: &mut [Vec<f32>; 2],
        q: &mut Vec<f32>,
    ) {
        let last = self.n_layers() - 1;
        if last == 0 {
            // A one-layer MLP: the first layer was the head.
            q.resize(rows * width, 0.0);
            for r in 0..rows {
                q[r * width..(r + 1) * width].copy_from_slice(&input[r * stride..r * stride + width]);
            }
            return;
        }
        let [even, odd] = scratch;
        for l in 1..=last {
            let ((w, n_in, n_out), b) = self.layer(l);
            // Layer l writes the buffer of its parity (the last one `q`) and reads l − 1's.
            let (input, in_stride, out): (&[f32], usize, &mut Vec<f32>) = match (l, l % 2) {
                (1, _) => (input, stride, if l == last { &mut *q } else { &mut *odd }),
                (_, 0) => (&odd[..], n_in, if l == last { &mut *q } else { &mut *even }),
                _ => (&even[..], n_in, if l == last { &mut *q } else { &mut *odd }),
            };
            out.resize(rows * n_out, 0.0);
            dense(params, input, rows, n_in, in_stride, w, b, n_out, out, n_out);
            if l < last {
                relu(out);
            }
        }
    }

    /// A training forward: action values, with every layer's output kept.
    pub fn forward(&self, params: &[f32], x: &[f32], rows: usize, acts: &mut MlpActs) {
        let n = self.n_layers();
        acts.outputs.resize_with(n, Vec::new);
        for l in 0..n {
            let ((w, n_in, n_out), b) = self.layer(l);
            let (before, after) = acts.outputs.split_at_mut(l);
            let input: &[f32] = if l == 0 { x } else { &before[l - 1] };
            let out = &mut after[0];
            out.resize(rows * n_out, 0.0);
            dense(params, input, rows, n_in, n_in, w, b, n_out, out, n_out);
            if l + 1 < n {
                relu(out);
            }
        }
    }

    /// Gradients into `grads` (same layout as the parameters, accumulated)
    /// of a loss whose derivative is `dq_taken[row]` at the value of action
    /// `actions[row]` of each row (and 0 at the others).
    #[allow(clippy::too_many_arguments)]
    pub fn backward(
        &self,
        params: &[f32],
        x: &[f32],
        rows: usize,
        acts: &MlpActs,
        actions: &[u32],
        dq_taken: &[f32],
        grads: &mut [f32],
        scratch: &mut [Vec<f32>; 3],
    ) {
        let n = self.n_layers();
        let [delta, next_delta, weight_t] = scratch;
        // The head: one nonzero derivative per row.
        let ((w, n_in, n_out), b) = self.layer(n - 1);
        let input: &[f32] = if n == 1 { x } else { &acts.outputs[n - 2] };
        delta.clear();
        delta.resize(rows * n_in, 0.0);
        // The head's weight and its gradient are stored input-major, so an
        // action's column is strided: both are worked on action-major here
        // (a row's products become contiguous vectors) and the gradient is
        // written back. Each element still adds the rows' products in row
        // order onto its old value: the same bits.
        let (grad_t, weight_col) = (&mut *weight_t, &mut *next_delta);
        grad_t.resize(n_in * n_out, 0.0);
        weight_col.resize(n_in * n_out, 0.0);
        transpose(&grads[w..w + n_in * n_out], n_in, n_out, grad_t);
        transpose(&params[w..w + n_in * n_out], n_in, n_out, weight_col);
        for r in 0..rows {
            let (a, d) = (actions[r] as usize, dq_taken[r]);
            grads[b + a] += d;
            let h = &input[r * n_in..(r + 1) * n_in];
            for (g, &hp) in grad_t[a * n_in..(a + 1) * n_in].iter_mut().zip(h) {
                *g += hp * d;
            }
            if n > 1 {
                let out = &mut delta[r * n_in..(r + 1) * n_in];
                for (slot, &wp) in out.iter_mut().zip(&weight_col[a * n_in..(a + 1) * n_in]) {
                    *slot = wp * d;
                }
            }
        }
        transpose(grad_t, n_out, n_in, &mut grads[w..w + n_in * n_out]);
        // Hidden layers, last to first: delta is dL/d(output of layer l).
        for l in (0..n - 1).rev() {
            let ((w, n_in, n_out), b) = self.layer(l);
            relu_backward(delta, &acts.outputs[l]);
            let input: &[f32] = if l == 0 { x } else { &acts.outputs[l - 1] };
            // dWᵀ (in × out) += inputᵀ · delta; db += Σ_rows delta.
            gemm(
                Mat::transposed(input, rows, n_in, n_in),
                Mat::rows(delta, rows, n_out, n_out),
                1.0,
                &mut grads[w..w + n_in * n_out],
                n_out,
            );
            for r in 0..rows {
                for (g, &d) in grads[b..b + n_out].iter_mut().zip(&delta[r * n_out..(r + 1) * n_out]) {
                    *g += d;
                }
            }
            if l > 0 {
                // d(input) = delta · W, with W = (Wᵀ)ᵀ laid out row-major for the product.
                weight_t.resize(n_out * n_in, 0.0);
                transpose(&params[w..w + n_in * n_out], n_in, n_out, weight_t);
                next_delta.resize(rows * n_in, 0.0);
                gemm(
                    Mat::rows(delta, rows, n_out, n_out),
                    Mat::rows(weight_t, n_out, n_in, n_in),
                    0.0,
                    next_delta,
                    n_in,
                );
                std::mem::swap(delta, next_delta);
            }
        }
    }
}

/// `out` (`rows × n_out`, rows `ldo` apart) = input · Wᵀ + b, with the
/// transposed weight at `params[w..]` (`n_in × n_out`) and the bias at `params[b..]`.
#[allow(clippy::too_many_arguments)]
pub(crate) fn dense(
    params: &[f32],
    input: &[f32],
    rows: usize,
    n_in: usize,
    stride: usize,
    w: usize,
    b: usize,
    n_out: usize,
    out: &mut [f32],
    ldo: usize,
) {
    gemm(
        Mat::rows(input, rows, n_in, stride),
        Mat::rows(&params[w..w + n_in * n_out], n_in, n_out, n_out),
        0.0,
        out,
        ldo,
    );
    for r in 0..rows {
        for (o, &bias) in out[r * ldo..r * ldo + n_out].iter_mut().zip(&params[b..b + n_out]) {
            *o += bias;
        }
    }
}

fn add_bias(out: &mut [f32], bias: &[f32]) {
    for row in out.chunks_exact_mut(bias.len()) {
        for (o, &b) in row.iter_mut().zip(bias) {
            *o += b;
        }
    }
}

/// ReLU in place, with negative inputs written as −0.0, so that a backward
/// pass reading only the outputs can tell a unit cut off (input < 0:
/// derivative 0) from one exactly at the kink (input = 0: derivative 1,
/// candle's convention, which the reference path follows). A −0.0 leaves
/// every sum it enters unchanged.
pub(crate) fn relu(x: &mut [f32]) {
    for v in x {
        *v = relu_value(*v);
    }
}

/// One ReLU output (see [`relu`]).
pub(crate) fn relu_value(v: f32) -> f32 {
    if v < 0.0 { -0.0 } else { v }
}

/// Each gradient `d` through the ReLU whose output is the matching `h`:
/// kept where the ReLU's input was not negative (`h`'s sign bit clear, see
/// [`relu`]), else +0.0. By a mask of the sign bit, not a branch, so it
/// vectorises (a branch per element cost more than the layer's products).
pub(crate) fn relu_backward(d: &mut [f32], h: &[f32]) {
    for (d, &h) in d.iter_mut().zip(h) {
        let cut = ((h.to_bits() as i32) >> 31) as u32;
        *d = f32::from_bits(d.to_bits() & !cut);
    }
}

/// `out` (`cols × rows`) = `m` (`rows × cols`) transposed.
pub(crate) fn transpose(m: &[f32], rows: usize, cols: usize, out: &mut [f32]) {
    for (r, row) in m.chunks_exact(cols).take(rows).enumerate() {
        for (c, &v) in row.iter().enumerate() {
            out[c * rows + r] = v;
        }
    }
}

#[cfg(test)]
mod tests {
    use candle_core::{Device, Tensor, Var};

    use super::{relu, relu_backward};

    #[test]
    fn relu_passes_the_gradient_where_candle_does_at_the_kink_too() {
        let inputs = [-2.0f32, -1e-30, 0.0, 1e-30, 3.0];
        let x = Var::from_tensor(&Tensor::new(&inputs, &Device::Cpu).unwrap()).unwrap();
        let grads = x.as_tensor().relu().unwrap().sum_all().unwrap().backward().unwrap();
        let candle: Vec<f32> = grads.get(x.as_tensor()).unwrap().to_vec1().unwrap();
        let mut outputs = inputs;
        relu(&mut outputs);
        let mut ours = [1.0f32; 5];
        relu_backward(&mut ours, &outputs);
        assert_eq!(ours.to_vec(), candle, "derivative 1 at an input of exactly 0");
        assert_eq!(outputs.map(f32::abs), [0.0, 0.0, 0.0, 1e-30, 3.0], "the values are ReLU's");
    }
}
