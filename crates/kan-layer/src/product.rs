//! The f32 layer as one candle op: x [rows, in], W_b [out, in] and the
//! scaled spline [out, in, G+k] → y [rows, out], forward and backward on
//! [`KanKernel`], rows split over rayon's threads.

use std::cell::RefCell;
use std::sync::Mutex;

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

/// y = the layer at x with fused weight `fused`, the rows split over
/// rayon's threads in whole feature blocks (a row's output is its own, so
/// the bits are those of one pass).
pub(crate) fn forward_split(kernel: &KanKernel, x: &[f32], fused: &[f32], y: &mut [f32]) {
    let (n_in, n_out) = (kernel.n_in(), kernel.n_out());
    let rows = x.len() / n_in;
    let chunk = rows_per_task(rows);
    if chunk >= rows {
        with_scratch(|s| kernel.forward(x, fused, y, s));
    } else {
        y.par_chunks_mut(chunk * n_out)
            .zip(x.par_chunks(chunk * n_in))
            .for_each(|(y, x)| with_scratch(|s| kernel.forward(x, fused, y, s)));
    }
}

#[derive(Debug, Clone)]
pub(crate) struct KanProduct {
    pub(crate) kernel: KanKernel,
}

/// Weight-gradient buffers of finished backward passes, for the next one's
/// tasks: a [369 → 64] layer's is 1.4 MB, which a fresh allocation would
/// fault in page by page on every step.
static PARTS: Mutex<Vec<Vec<f32>>> = Mutex::new(Vec::new());

/// Buffers [`PARTS`] keeps at most (a few layers' worth of tasks), and
/// floats in all (64 MB: a layer much larger than [369 → 64] gains little,
/// its work growing with its weight as the faults do).
const KEPT_PARTS: usize = 16;
const KEPT_FLOATS: usize = 1 << 24;

/// `n` gradient buffers from [`PARTS`] for a layer whose fused weight has
/// `len` floats: those already that large first (the layers of a network
/// take turns, and a smaller one would be grown again), new ones past them.
fn take_parts(n: usize, len: usize) -> Vec<Vec<f32>> {
    let mut pool = PARTS.lock().unwrap_or_else(|poisoned| poisoned.into_inner());
    let mut parts = Vec::with_capacity(n);
    while parts.len() < n {
        let Some(at) = pool.iter().position(|b| b.capacity() >= len) else { break };
        parts.push(pool.swap_remove(at));
    }
    parts.resize_with(n, Vec::new);
    parts
}

/// Returns gradient buffers to [`PARTS`], within its bounds (the largest
/// that fit kept first).
fn give_back(buffers: impl IntoIterator<Item = Vec<f32>>) {
    let mut pool = PARTS.lock().unwrap_or_else(|poisoned| poisoned.into_inner());
    pool.extend(buffers);
    pool.sort_by_key(|b| std::cmp::Reverse(b.capacity()));
    let mut floats = 0;
    pool.retain(|b| {
        let keep = floats + b.capacity() <= KEPT_FLOATS;
        floats += if keep { b.capacity() } else { 0 };
        keep
    });
    pool.truncate(KEPT_PARTS);
}

/// Gradient sums from this many floats on run on rayon's threads.
const PARALLEL_SUM: usize = 1 << 16;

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
        let mut y = vec![0f32; x.len() / self.kernel.n_in() * self.kernel.n_out()];
        forward_split(&self.kernel, x, fused, &mut y);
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
        let tasks = rows.div_ceil(chunk).max(1);
        let mut parts = take_parts(tasks, len);
        if tasks == 1 {
            let mut d_fused = parts.pop().unwrap_or_default();
            d_fused.clear();
            d_fused.resize(len, 0.0);
            with_scratch(|s| self.kernel.backward(x, fused, dy, &mut d_fused, dx.as_deref_mut(), s));
            return (dx, d_fused);
        }
        let task = |x: &[f32], dy: &[f32], dx: Option<&mut [f32]>, part: &mut Vec<f32>| {
            part.clear();
            part.resize(len, 0.0);
            with_scratch(|s| self.kernel.backward(x, fused, dy, part, dx, s));
        };
        let xs = x.par_chunks(chunk * n_in).zip(dy.par_chunks(chunk * n_out));
        match dx.as_deref_mut() {
            Some(dx) => xs
                .zip(dx.par_chunks_mut(chunk * n_in))
                .zip(parts.par_iter_mut())
                .for_each(|(((x, dy), dx), part)| task(x, dy, Some(dx), part)),
            None => xs.zip(parts.par_iter_mut()).for_each(|((x, dy), part)| task(x, dy, None, part)),
        }
        // Summed in task order, element by element: a split of the
        // elements over threads adds what one pass adds.
        let (first, rest) = parts.split_first_mut().expect("a batch of several tasks");
        let add = |(at, out): (usize, &mut [f32])| {
            for part in rest.iter() {
                for (a, b) in out.iter_mut().zip(&part[at..]) {
                    *a += b;
                }
            }
        };
        const PIECE: usize = 1 << 14;
        if len >= PARALLEL_SUM {
            first.par_chunks_mut(PIECE).enumerate().for_each(|(p, out)| add((p * PIECE, out)));
        } else {
            add((0, &mut first[..]));
        }
        let d_fused = std::mem::take(first);
        give_back(parts.into_iter().skip(1));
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
        give_back([d_fused]);
        let device = x.device();
        let dx = dx.map(|dx| Tensor::from_vec(dx, x.shape(), device)).transpose()?;
        Ok((
            dx,
            Some(Tensor::from_vec(d_base, (n_out, n_in), device)?),
            Some(Tensor::from_vec(d_scaled, (n_out, n_in, nb), device)?),
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::KanConfig;

    /// The candle op's weight gradient on several threads is its row tasks'
    /// gradients, each computed alone, summed in task order, and its pooled
    /// buffers carry nothing from one pass into the next.
    #[test]
    fn the_weight_gradient_is_the_tasks_gradients_summed_in_order() {
        // [120 → 40]: 86K fused floats, past the size whose sum splits.
        let (n_in, n_out, rows) = (120, 40, 640);
        let config = KanConfig::new();
        let grid: Vec<f32> = (0..n_in).flat_map(|_| config.uniform_knots()).map(|t| t as f32).collect();
        let kernel = KanKernel::new(&config, n_in, n_out, &grid).unwrap();
        let nb = kernel.n_bases();
        let value = |i: usize, salt: usize| (((i * 37 + salt) % 29) as f32 - 14.0) / 14.0;
        let base: Vec<f32> = (0..n_out * n_in).map(|i| value(i, 1)).collect();
        let spline: Vec<f32> = (0..n_out * n_in * nb).map(|i| value(i, 2) / 4.0).collect();
        let x: Vec<f32> = (0..rows * n_in).map(|i| value(i, 3)).collect();
        let dy: Vec<f32> = (0..rows * n_out).map(|i| value(i, 4)).collect();
        let op = KanProduct { kernel: kernel.clone() };
        let mut fused = vec![0f32; kernel.fused_len()];
        kernel.fuse(&base, &spline, None, &mut fused);
        assert!(fused.len() >= PARALLEL_SUM);
        let pool = rayon::ThreadPoolBuilder::new().num_threads(2).build().unwrap();
        let chunk = pool.install(|| rows_per_task(rows));
        assert!(chunk < rows, "two tasks");
        let mut expected = vec![0f32; fused.len()];
        let mut expected_dx = vec![0f32; rows * n_in];
        for start in (0..rows).step_by(chunk) {
            let end = (start + chunk).min(rows);
            let mut part = vec![0f32; fused.len()];
            let mut scratch = KanScratch::default();
            let (x, dy, dx) = (
                &x[start * n_in..end * n_in],
                &dy[start * n_out..end * n_out],
                &mut expected_dx[start * n_in..end * n_in],
            );
            kernel.backward(x, &fused, dy, &mut part, Some(dx), &mut scratch);
            for (e, p) in expected.iter_mut().zip(&part) {
                *e += p;
            }
        }
        let bits = |v: &[f32]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        for pass in 0..3 {
            let (dx, d_fused) = pool.install(|| op.backward(&x, &fused, &dy, pass != 1));
            assert!(bits(&d_fused) == bits(&expected), "pass {pass}");
            if let Some(dx) = dx {
                assert!(bits(&dx) == bits(&expected_dx), "pass {pass}: dx");
            }
            give_back([d_fused]);
        }
    }
}
