//! The fast path's products, split over rayon's threads, and the count of
//! the floating-point work they did.
//!
//! A product is split by rows of C only: every element of C is one chain
//! of fused multiply-adds over the inner dimension whatever tile computes
//! it (the kernels' cross-ISA bit-identity rests on the same fact), so a
//! split by rows gives the bits of the whole product, on any number of
//! threads. A split of the inner dimension would sum partial products and
//! change the bits; it is never made. Products too small to pay for a
//! fork-join (the team's decisions, the tests' small batches) stay on the
//! calling thread, which also keeps a warm one-thread update free of
//! allocations.

use fast_kernels::Mat;
use rayon::prelude::*;

use crate::profile::count;

/// Below this many operations a task costs more to hand over than to run
/// (a fork-join is a few microseconds; this is about 20 µs of one core).
const MIN_TASK_FLOPS: usize = 1 << 21;

/// Tasks start on a multiple of the tallest register tile (AVX-512's 12
/// rows; AVX2's 6 divides it), so no task computes a short tile the whole
/// product would not have.
const ROW_ALIGN: usize = 12;

/// Threads the products may use: rayon's pool (`RAYON_NUM_THREADS`).
pub(crate) fn threads() -> usize {
    rayon::current_num_threads().max(1)
}

/// How many tasks `work` operations over `units` splittable units (each at
/// least `align` of them) are worth on `threads` threads.
pub(crate) fn tasks_for(work: usize, units: usize, align: usize, threads: usize) -> usize {
    (work / MIN_TASK_FLOPS).min(threads).min(units / align.max(1)).max(1)
}

/// C = β·C + A·B as [`fast_kernels::gemm`] computes it (the same bits),
/// rows of C split over the threads when the product is large enough.
pub(crate) fn gemm(a: Mat<'_>, b: Mat<'_>, beta: f32, c: &mut [f32], ldc: usize) {
    let (m, k, n) = (a.rows, a.cols, b.cols);
    let work = 2 * m * n * k;
    count(work as u64);
    let tasks = tasks_for(work, m, ROW_ALIGN, threads());
    if tasks <= 1 {
        return fast_kernels::gemm(a, b, beta, c, ldc);
    }
    let per = m.div_ceil(tasks).next_multiple_of(ROW_ALIGN);
    let used = (m - 1) * ldc + n;
    c[..used].par_chunks_mut(per * ldc).enumerate().for_each(|(t, c)| {
        let first = t * per;
        let rows = per.min(m - first);
        let a = Mat { data: &a.data[first * a.row_stride..], rows, ..a };
        fast_kernels::gemm(a, b, beta, c, ldc);
    });
}

#[cfg(test)]
mod tests {
    use super::*;

    fn values(n: usize, salt: u32) -> Vec<f32> {
        (0..n as u32).map(|i| ((i.wrapping_mul(2654435761) ^ salt) % 1000) as f32 / 500.0 - 1.0).collect()
    }

    /// Rows split over threads give the bits of the product on one thread,
    /// for A read row-major and transposed, overwriting and accumulating.
    #[test]
    fn a_split_product_has_the_bits_of_the_whole() {
        let pool = rayon::ThreadPoolBuilder::new().num_threads(3).build().unwrap();
        for (m, k, n) in [(768, 369, 64), (369, 768, 64), (131, 5000, 19), (25, 4000, 7)] {
            let (a, at, b) = (values(m * k, 1), values(k * m, 2), values(k * n, 3));
            for (which, a) in
                [("rows", Mat::rows(&a, m, k, k)), ("transposed", Mat::transposed(&at, k, m, m))]
            {
                for beta in [0.0, 1.0] {
                    let start = values(m * n, 4);
                    let mut whole = start.clone();
                    fast_kernels::gemm(a, Mat::rows(&b, k, n, n), beta, &mut whole, n);
                    let mut split = start.clone();
                    pool.install(|| {
                        assert!(tasks_for(2 * m * n * k, m, ROW_ALIGN, threads()) > 1 || m < 36);
                        gemm(a, Mat::rows(&b, k, n, n), beta, &mut split, n)
                    });
                    let bits = |v: &[f32]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
                    assert_eq!(bits(&split), bits(&whole), "{m}×{k}×{n} {which} β={beta}");
                }
            }
        }
    }
}
