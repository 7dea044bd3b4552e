//! A layer's weights as the kernels read them: the fused weight built from
//! the candle layer's base weight, spline weight and scaler, its gradient
//! taken back apart, and the tables of an input's edge functions at a few
//! values (which the learner's discrete columns look up).

use super::{KanKernel, KanScratch, SHORT, spline_rows};

impl KanKernel {
    /// Writes the fused weight of `base` and `spline` (scaled by `scaler`
    /// when given; pass `None` when `spline` is already scaled or the layer
    /// has no scaler).
    ///
    /// # Panics
    ///
    /// When a slice's length does not match the layer's shape.
    pub fn fuse(&self, base: &[f32], spline: &[f32], scaler: Option<&[f32]>, fused: &mut [f32]) {
        let (n_in, n_out, nb, g) = (self.n_in(), self.n_out, self.n_bases(), self.geometry());
        assert_eq!(base.len(), n_out * n_in, "base weight length");
        assert_eq!(spline.len(), n_out * n_in * nb, "spline weight length");
        assert_eq!(fused.len(), self.fused_len(), "fused weight length");
        if let Some(s) = scaler {
            assert_eq!(s.len(), n_out * n_in, "scaler length");
        }
        fused.fill(0.0);
        for i in 0..n_in {
            let block = &mut fused[g.input(i)..g.input(i + 1)];
            for o in 0..n_out {
                let edge = o * n_in + i;
                block[o] = base[edge];
                let scale = scaler.map_or(1.0, |s| s[edge]);
                for c in 0..nb {
                    block[g.basis_row(c) * g.width + o] = spline[edge * nb + c] * scale;
                }
            }
        }
    }

    /// Adds the gradients of the base and spline weights (and of the
    /// scaler) given the gradient of the fused weight: the chain rule
    /// through [`fuse`](Self::fuse). Without `scaler` the spline gradient is
    /// that of the fused spline; with `Some((spline, scaler, d_scaler))` (the
    /// values that were fused) it is that of the unscaled one, and the
    /// scaler's gradient is added to `d_scaler`.
    ///
    /// # Panics
    ///
    /// When a slice's length does not match the layer's shape.
    pub fn unfuse_grad(
        &self,
        d_fused: &[f32],
        d_base: &mut [f32],
        d_spline: &mut [f32],
        mut scaler: Option<(&[f32], &[f32], &mut [f32])>,
    ) {
        let (n_in, n_out, nb, g) = (self.n_in(), self.n_out, self.n_bases(), self.geometry());
        assert_eq!(d_fused.len(), self.fused_len(), "fused gradient length");
        assert!(d_base.len() == n_out * n_in && d_spline.len() == n_out * n_in * nb);
        if let Some((spline, scale, d_scale)) = &scaler {
            assert!(
                spline.len() == n_out * n_in * nb
                    && scale.len() == n_out * n_in
                    && d_scale.len() == n_out * n_in
            );
        }
        for i in 0..n_in {
            let block = &d_fused[g.input(i)..g.input(i + 1)];
            for o in 0..n_out {
                let edge = o * n_in + i;
                d_base[edge] += block[o];
                let grads = (0..nb).map(|c| block[g.basis_row(c) * g.width + o]);
                match scaler.as_mut() {
                    None => {
                        for (d, grad) in d_spline[edge * nb..(edge + 1) * nb].iter_mut().zip(grads) {
                            *d += grad;
                        }
                    }
                    Some((spline, scale, d_scale)) => {
                        let mut total = 0f32;
                        let weights = &spline[edge * nb..(edge + 1) * nb];
                        for ((d, grad), &w) in
                            d_spline[edge * nb..(edge + 1) * nb].iter_mut().zip(grads).zip(weights)
                        {
                            *d += grad * scale[edge];
                            total += grad * w;
                        }
                        d_scale[edge] += total;
                    }
                }
            }
        }
    }

    /// The edge functions of every input at one value `x`: writes
    /// `values[i · out + o]`, what input i holding `x` adds to output o
    /// (the layer's output at a row is the sum of these over its inputs).
    /// A caller whose inputs take few distinct values (one-hot codes, cell
    /// states) can look a row's output up instead of evaluating it.
    ///
    /// # Panics
    ///
    /// When a slice's length does not match the layer's shape.
    pub fn edge_values(&self, x: f32, fused: &[f32], values: &mut [f32], scratch: &mut KanScratch) {
        let (n_in, n_out, g) = (self.n_in(), self.n_out, self.geometry());
        assert!(fused.len() == self.fused_len() && values.len() == n_in * n_out);
        let (len, k1) = self.prepare_constant(x, scratch);
        let c = &scratch.compact;
        for (i, out) in values.chunks_exact_mut(n_out).enumerate() {
            let (e, block) = (i * SHORT, &fused[g.input(i)..g.input(i + 1)]);
            for (o, v) in out.iter_mut().enumerate() {
                let mut sum = c.act[e] * block[o];
                if let Some(row) = spline_rows(g, c.first[e]) {
                    for m in 0..k1 {
                        sum = c.values[m * len + e].mul_add(block[(row + m) * g.width + o], sum);
                    }
                }
                *v = sum;
            }
        }
    }

    /// The backward pass of [`edge_values`](Self::edge_values): **adds**
    /// to `d_fused` the gradient of Σᵢ Σₒ `dy[i · out + o]` · (edge value
    /// of input i at `x`, output o). With `dy[i]` the summed output
    /// gradients of the rows whose input i holds `x`, that is those rows'
    /// share of [`backward`](Self::backward)'s weight gradient.
    ///
    /// # Panics
    ///
    /// When a slice's length does not match the layer's shape.
    pub fn edge_backward(&self, x: f32, dy: &[f32], d_fused: &mut [f32], scratch: &mut KanScratch) {
        let (n_in, n_out, g) = (self.n_in(), self.n_out, self.geometry());
        assert!(d_fused.len() == self.fused_len() && dy.len() == n_in * n_out);
        let (len, k1) = self.prepare_constant(x, scratch);
        let c = &scratch.compact;
        for (i, dy) in dy.chunks_exact(n_out).enumerate() {
            let (e, block) = (i * SHORT, &mut d_fused[g.input(i)..g.input(i + 1)]);
            let row = spline_rows(g, c.first[e]);
            for (o, &d) in dy.iter().enumerate() {
                block[o] += c.act[e] * d;
                if let Some(row) = row {
                    for m in 0..k1 {
                        block[(row + m) * g.width + o] += c.values[m * len + e] * d;
                    }
                }
            }
        }
    }
}
