//! The f32 layer as one candle op: x [rows, in], W_b [out, in] and the
//! scaled spline [out, in, G+k] → y [rows, out], forward and backward on
//! [`KanKernel`], rows split over rayon's threads.

use std::cell::RefCell;

use candle_core::backend::BackendStorage;
use candle_core::{CpuStorage, CustomOp3, Layout, Result, Shape, Storage, Tensor};
use rayon::prelude::*;

use crate::kernel::{BLOCK_ROWS, KanKernel, KanScratch};

thread_local! {
    /// Each thread's buffers, kept between calls (rayon's threads live on).
    static SCRATCH: RefCell<KanScratch> = RefCell::new(KanScratch::default());
}

/// Runs `work` with this thread's scratch. The scratch is taken out for
/// the call, not borrowed across it: a kernel may wait on rayon (the
/// weight gradient splits its inputs), and a waiting thread runs other
/// tasks, which may ask for the scratch again; such a nested call gets a
/// fresh one.
pub(crate) fn with_scratch<R>(work: impl FnOnce(&mut KanScratch) -> R) -> R {
    let mut scratch = SCRATCH.with(|s| s.take());
    let result = work(&mut scratch);
    SCRATCH.with(|s| s.replace(scratch));
    result
}

/// Rows each task takes: the batch split evenly over the threads, in whole
/// feature blocks; a batch of one block stays on the calling thread.
fn rows_per_task(rows: usize) -> usize {
    let threads = rayon::current_num_threads().max(1);
    rows.div_ceil(threads).div_ceil(BLOCK_ROWS).max(1) * BLOCK_ROWS
}

#[derive(Debug, Clone)]
pub(crate) struct KanProduct {
    pub(crate) kernel: KanKernel,
}

/// The f32 elements of a contiguous CPU tensor's storage.
fn f32_slice<'a>(storage: &'a CpuStorage, layout: &Layout, what: &str) -> Result<&'a [f32]> {
    let Some((start, end)) = layout.contiguous_offsets() else {
        candle_core::bail!("kan-product: {what} must be contiguous")
    };
    match storage {
        CpuStorage::F32(v) => Ok(&v[start..end]),
        other => candle_core::bail!("kan-product: {what} must be f32, got {:?}", other.dtype()),
    }
}

impl KanProduct {
    fn fused(&self, base: &[f32], scaled: &[f32]) -> Vec<f32> {
        let mut fused = vec![0f32; self.kernel.fused_len()];
        self.kernel.fuse(base, scaled, None, &mut fused);
        fused
    }

    fn forward(&self, x: &[f32], fused: &[f32]) -> Vec<f32> {
        let (n_in, n_out) = (self.kernel.n_in(), self.kernel.n_out());
        let rows = x.len() / n_in;
        let mut y = vec![0f32; rows * n_out];
        let chunk = rows_per_task(rows);
        if chunk >= rows {
            with_scratch(|s| self.kernel.forward(x, fused, &mut y, s));
        } else {
            y.par_chunks_mut(chunk * n_out)
                .zip(x.par_chunks(chunk * n_in))
                .for_each(|(y, x)| with_scratch(|s| self.kernel.forward(x, fused, y, s)));
        }
        y
    }

    /// (dx, d fused): every task's fused gradient summed in task order, so
    /// the result depends only on the thread count.
    fn backward(&self, x: &[f32], fused: &[f32], dy: &[f32], want_dx: bool) -> (Option<Vec<f32>>, Vec<f32>) {
        let (n_in, n_out) = (self.kernel.n_in(), self.kernel.n_out());
        let rows = x.len() / n_in;
        let mut dx = want_dx.then(|| vec![0f32; rows * n_in]);
        let chunk = rows_per_task(rows);
        let len = self.kernel.fused_len();
        if chunk >= rows {
            let mut d_fused = vec![0f32; len];
            with_scratch(|s| self.kernel.backward(x, fused, dy, &mut d_fused, dx.as_deref_mut(), s));
            return (dx, d_fused);
        }
        let task = |(x, dy, dx): (&[f32], &[f32], Option<&mut [f32]>)| {
            let mut d_fused = vec![0f32; len];
            with_scratch(|s| self.kernel.backward(x, fused, dy, &mut d_fused, dx, s));
            d_fused
        };
        let xs = x.par_chunks(chunk * n_in).zip(dy.par_chunks(chunk * n_out));
        let parts: Vec<Vec<f32>> = match dx.as_deref_mut() {
            Some(dx) => {
                xs.zip(dx.par_chunks_mut(chunk * n_in)).map(|((x, dy), dx)| task((x, dy, Some(dx)))).collect()
            }
            None => xs.map(|(x, dy)| task((x, dy, None))).collect(),
        };
        let mut parts = parts.into_iter();
        let mut d_fused = parts.next().unwrap_or_else(|| vec![0f32; len]);
        for part in parts {
            for (a, b) in d_fused.iter_mut().zip(&part) {
                *a += b;
            }
        }
        (dx, d_fused)
    }
}

impl CustomOp3 for KanProduct {
    fn name(&self) -> &'static str {
        "kan-product"
    }

    fn cpu_fwd(
        &self,
        s1: &CpuStorage,
        l1: &Layout,
        s2: &CpuStorage,
        l2: &Layout,
        s3: &CpuStorage,
        l3: &Layout,
    ) -> Result<(CpuStorage, Shape)> {
        let (rows, n_in) = l1.shape().dims2()?;
        if n_in != self.kernel.n_in() {
            candle_core::bail!("kan-product: expected {} inputs, got {n_in}", self.kernel.n_in())
        }
        let x = f32_slice(s1, l1, "x")?;
        let fused = self.fused(f32_slice(s2, l2, "base weight")?, f32_slice(s3, l3, "spline weight")?);
        Ok((CpuStorage::F32(self.forward(x, &fused)), Shape::from((rows, self.kernel.n_out()))))
    }

    fn bwd(
        &self,
        x: &Tensor,
        base: &Tensor,
        scaled: &Tensor,
        _res: &Tensor,
        grad: &Tensor,
    ) -> Result<(Option<Tensor>, Option<Tensor>, Option<Tensor>)> {
        let grad = grad.contiguous()?;
        let (x, base, scaled) = (x.contiguous()?, base.contiguous()?, scaled.contiguous()?);
        // The layer's input needs a gradient only when something before it is trained.
        let want_dx = x.track_op();
        let (dx, d_fused) = {
            let guards = [&x, &base, &scaled, &grad].map(|t| t.storage_and_layout());
            let slice = |at: usize, what: &str| -> Result<&[f32]> {
                match &*guards[at].0 {
                    Storage::Cpu(cpu) => f32_slice(cpu, guards[at].1, what),
                    _ => candle_core::bail!("kan-product: {what} must be on the CPU"),
                }
            };
            let fused = self.fused(slice(1, "base weight")?, slice(2, "spline weight")?);
            self.backward(slice(0, "x")?, &fused, slice(3, "gradient")?, want_dx)
        };
        let (n_in, n_out, nb) = (self.kernel.n_in(), self.kernel.n_out(), self.kernel.n_bases());
        let mut d_base = vec![0f32; n_out * n_in];
        let mut d_scaled = vec![0f32; n_out * n_in * nb];
        self.kernel.unfuse_grad(&d_fused, &mut d_base, &mut d_scaled, None);
        let device = x.device();
        let dx = dx.map(|dx| Tensor::from_vec(dx, x.shape(), device)).transpose()?;
        Ok((
            dx,
            Some(Tensor::from_vec(d_base, (n_out, n_in), device)?),
            Some(Tensor::from_vec(d_scaled, (n_out, n_in, nb), device)?),
        ))
    }
}
