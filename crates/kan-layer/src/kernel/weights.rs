//! A layer's weights as the kernels read them: the fused weight built from
//! the candle layer's base weight, spline weight and scaler, its gradient
//! taken back apart, and the tables of an input's edge functions at a few
//! values (which the learner's discrete columns look up).

use rayon::prelude::*;

use super::{KanKernel, KanScratch, SHORT, spline_rows};
use crate::layout::Geometry;
use crate::simd::{Kernel, multiversion};

/// Fused weights from this many floats on are built and taken apart on
/// rayon's threads (a [369 → 64] layer's 354K; a learner's 7-wide layers,
/// under 100K, stay on the calling thread).
const PARALLEL_WEIGHTS: usize = 1 << 17;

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
        let fill = |(i, block): (usize, &mut [f32])| {
            block.fill(0.0);
            for o in 0..n_out {
                let edge = o * n_in + i;
                block[o] = base[edge];
                let scale = scaler.map_or(1.0, |s| s[edge]);
                for c in 0..nb {
                    block[g.basis_row(c) * g.width + o] = spline[edge * nb + c] * scale;
                }
            }
        };
        // Each input's block is its own, so the inputs split over threads
        // write what one pass writes.
        let per_input = g.input(1);
        if per_input == 0 {
            return;
        }
        if fused.len() >= PARALLEL_WEIGHTS && rayon::current_num_threads() > 1 {
            fused.par_chunks_mut(per_input).enumerate().for_each(fill);
        } else {
            fused.chunks_mut(per_input).enumerate().for_each(fill);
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
        scaler: Option<(&[f32], &[f32], &mut [f32])>,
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
        let (scaling, d_scale) = match scaler {
            Some((spline, scale, d_scale)) => (Some((spline, scale)), Some(d_scale)),
            None => (None, None),
        };
        // Outputs in groups of 16 (one cache line of each fused row), input
        // by input within a group: `d_base`, `d_spline` and `d_scale` are
        // output-major, so each group's gradients are slices of their own,
        // and the groups split over threads add what one pass adds.
        const GROUP: usize = 16;
        let group = |at: usize, d_base: &mut [f32], d_spline: &mut [f32], mut d_scale: Option<&mut [f32]>| {
            let outputs = at * GROUP..(n_out.min((at + 1) * GROUP));
            for i in 0..n_in {
                let block = &d_fused[g.input(i)..g.input(i + 1)];
                for (k, o) in outputs.clone().enumerate() {
                    let (edge, local) = (o * n_in + i, k * n_in + i);
                    d_base[local] += block[o];
                    let grads = (0..nb).map(|c| block[g.basis_row(c) * g.width + o]);
                    let d_spline = &mut d_spline[local * nb..(local + 1) * nb];
                    match (scaling, d_scale.as_deref_mut()) {
                        (Some((spline, scale)), Some(d_scale)) => {
                            let mut total = 0f32;
                            let weights = &spline[edge * nb..(edge + 1) * nb];
                            for ((d, grad), &w) in d_spline.iter_mut().zip(grads).zip(weights) {
                                *d += grad * scale[edge];
                                total += grad * w;
                            }
                            d_scale[local] += total;
                        }
                        _ => {
                            for (d, grad) in d_spline.iter_mut().zip(grads) {
                                *d += grad;
                            }
                        }
                    }
                }
            }
        };
        if n_in == 0 {
            return;
        }
        let (base_chunk, spline_chunk) = (GROUP * n_in, GROUP * n_in * nb);
        let parallel = d_fused.len() >= PARALLEL_WEIGHTS && rayon::current_num_threads() > 1;
        match (d_scale, parallel) {
            (Some(d_scale), true) => d_base
                .par_chunks_mut(base_chunk)
                .zip(d_spline.par_chunks_mut(spline_chunk))
                .zip(d_scale.par_chunks_mut(base_chunk))
                .enumerate()
                .for_each(|(at, ((b, s), d))| group(at, b, s, Some(d))),
            (None, true) => d_base
                .par_chunks_mut(base_chunk)
                .zip(d_spline.par_chunks_mut(spline_chunk))
                .enumerate()
                .for_each(|(at, (b, s))| group(at, b, s, None)),
            (Some(d_scale), false) => d_base
                .chunks_mut(base_chunk)
                .zip(d_spline.chunks_mut(spline_chunk))
                .zip(d_scale.chunks_mut(base_chunk))
                .enumerate()
                .for_each(|(at, ((b, s), d))| group(at, b, s, Some(d))),
            (None, false) => d_base
                .chunks_mut(base_chunk)
                .zip(d_spline.chunks_mut(spline_chunk))
                .enumerate()
                .for_each(|(at, (b, s))| group(at, b, s, None)),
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
        let (act, first, bases) = (&c.act[..], &c.first[..], &c.values[..]);
        multiversion(EdgeValues { g, k1, len, fused, act, first, bases, values });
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
        // Each entry takes one product: the loops may run outputs innermost,
        // as contiguous vectors.
        for (i, dy) in dy.chunks_exact(n_out).enumerate() {
            let (e, block) = (i * SHORT, &mut d_fused[g.input(i)..g.input(i + 1)]);
            for (slot, &d) in block[..n_out].iter_mut().zip(dy) {
                *slot += c.act[e] * d;
            }
            if let Some(row) = spline_rows(g, c.first[e]) {
                for m in 0..k1 {
                    let (b, at) = (c.values[m * len + e], (row + m) * g.width);
                    for (slot, &d) in block[at..at + n_out].iter_mut().zip(dy) {
                        *slot += b * d;
                    }
                }
            }
        }
    }
}

kernel_call! {
    /// [`edge_values_impl`]'s call.
    EdgeValues {
        g: Geometry, k1: usize, len: usize,
        fused: &'a [f32], act: &'a [f32], first: &'a [i32], bases: &'a [f32], values: &'a mut [f32],
    } => edge_values_impl
}

/// [`KanKernel::edge_values`]'s loops with the outputs innermost, so that
/// an input's outputs take each basis as one vector loop: per output the
/// same product and chain of `mul_add`s in the same order as one output
/// at a time, so the same bits on every path (the portable one calls the
/// library's `fmaf` per term, which the loop of the fuse's table lookups
/// had done on every path, about half of a learner's fuse).
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn edge_values_impl(
    g: Geometry,
    k1: usize,
    len: usize,
    fused: &[f32],
    act: &[f32],
    first: &[i32],
    bases: &[f32],
    values: &mut [f32],
) {
    let n_out = g.n_out;
    for (i, out) in values.chunks_exact_mut(n_out).enumerate() {
        let (e, block) = (i * SHORT, &fused[g.input(i)..g.input(i + 1)]);
        for (v, &w) in out.iter_mut().zip(&block[..n_out]) {
            *v = act[e] * w;
        }
        if let Some(row) = spline_rows(g, first[e]) {
            for m in 0..k1 {
                let (b, at) = (bases[m * len + e], (row + m) * g.width);
                for (v, &w) in out.iter_mut().zip(&block[at..at + n_out]) {
                    *v = b.mul_add(w, *v);
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::KanConfig;

    fn value(i: usize, salt: usize) -> f32 {
        (((i * 31 + salt) % 23) as f32 - 11.0) / 8.0
    }

    /// What `fuse` and `unfuse_grad` compute, edge by edge, the plain way.
    #[test]
    fn weights_fuse_and_unfuse_as_edge_by_edge_on_any_thread_count() {
        // 40 outputs: two whole groups of 16 and a short one; 300 × 15 × 48
        // fused floats, past the size from which they split over threads.
        let (n_in, n_out) = (300, 40);
        let config = KanConfig::new();
        let grid: Vec<f32> = (0..n_in).flat_map(|_| config.uniform_knots()).map(|t| t as f32).collect();
        let kernel = KanKernel::new(&config, n_in, n_out, &grid).unwrap();
        let (nb, g) = (kernel.n_bases(), kernel.geometry());
        assert!(kernel.fused_len() >= PARALLEL_WEIGHTS);
        let base: Vec<f32> = (0..n_out * n_in).map(|i| value(i, 1)).collect();
        let spline: Vec<f32> = (0..n_out * n_in * nb).map(|i| value(i, 2)).collect();
        let scaler: Vec<f32> = (0..n_out * n_in).map(|i| value(i, 3)).collect();
        let d_fused: Vec<f32> = (0..kernel.fused_len()).map(|i| value(i, 4)).collect();
        let pool = |n| rayon::ThreadPoolBuilder::new().num_threads(n).build().unwrap();
        for threads in [1, 3] {
            pool(threads).install(|| {
                let mut fused = vec![f32::NAN; kernel.fused_len()];
                kernel.fuse(&base, &spline, Some(&scaler), &mut fused);
                let (mut d_base, mut d_spline, mut d_scaler) =
                    (vec![0.5f32; base.len()], vec![0.25f32; spline.len()], vec![0.125f32; scaler.len()]);
                kernel.unfuse_grad(
                    &d_fused,
                    &mut d_base,
                    &mut d_spline,
                    Some((&spline, &scaler, &mut d_scaler)),
                );
                let mut d_plain = vec![0.25f32; spline.len()];
                let mut d_base_plain = vec![0.5f32; base.len()];
                kernel.unfuse_grad(&d_fused, &mut d_base_plain, &mut d_plain, None);
                for i in 0..n_in {
                    let (block, d_block) =
                        (&fused[g.input(i)..g.input(i + 1)], &d_fused[g.input(i)..g.input(i + 1)]);
                    for (at, &w) in block.iter().enumerate() {
                        let (row, o) = (at / g.width, at % g.width);
                        let spline_row = (g.basis_row(0)..g.basis_row(nb)).contains(&row);
                        if o >= n_out || !(row == 0 || spline_row) {
                            assert_eq!(w, 0.0, "padding of input {i} at row {row}, lane {o}");
                        }
                    }
                    for o in 0..n_out {
                        let edge = o * n_in + i;
                        assert_eq!(block[o].to_bits(), base[edge].to_bits());
                        assert_eq!(d_base[edge].to_bits(), (0.5 + d_block[o]).to_bits(), "{threads} threads");
                        assert_eq!(d_base_plain[edge].to_bits(), d_base[edge].to_bits());
                        let mut total = 0f32;
                        for c in 0..nb {
                            let (w, grad) = (spline[edge * nb + c], d_block[g.basis_row(c) * g.width + o]);
                            assert_eq!(
                                block[g.basis_row(c) * g.width + o].to_bits(),
                                (w * scaler[edge]).to_bits()
                            );
                            let d = d_spline[edge * nb + c];
                            assert_eq!(
                                d.to_bits(),
                                (0.25 + grad * scaler[edge]).to_bits(),
                                "{threads} threads"
                            );
                            assert_eq!(d_plain[edge * nb + c].to_bits(), (0.25 + grad).to_bits());
                            total += grad * w;
                        }
                        assert_eq!(d_scaler[edge].to_bits(), (0.125 + total).to_bits(), "{threads} threads");
                    }
                }
            });
        }
    }
}
