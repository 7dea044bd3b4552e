//! The products of one QMIX / KAN-Mix update (map2, 6 agents, batch 128:
//! 768 agent rows) on every instruction set this CPU has, side by side.

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use fast_kernels::{Isa, Mat, gemm_with};

/// (name, m, k, n, A read transposed)
const SHAPES: [(&str, usize, usize, usize, bool); 6] = [
    ("first-layer 768x369x64", 768, 369, 64, false),
    ("next-obs 768x369x128", 768, 369, 128, false),
    ("weight-grad 369x768x64 (At)", 369, 768, 64, true),
    ("hidden 768x64x64", 768, 64, 64, false),
    ("head 768x64x9", 768, 64, 9, false),
    ("kan-narrow 3321x768x7 (At)", 3321, 768, 7, true),
];

fn products(c: &mut Criterion) {
    let mut group = c.benchmark_group("gemm");
    group.sample_size(20);
    for (name, m, k, n, transposed) in SHAPES {
        let a: Vec<f32> = (0..m * k).map(|i| ((i * 7919) % 2003) as f32 / 1000.0 - 1.0).collect();
        let b: Vec<f32> = (0..k * n).map(|i| ((i * 104_729) % 1999) as f32 / 1000.0 - 1.0).collect();
        let mut out = vec![0f32; m * n];
        let a_mat = if transposed { Mat::transposed(&a, k, m, m) } else { Mat::rows(&a, m, k, k) };
        group.throughput(Throughput::Elements((2 * m * k * n) as u64));
        for isa in Isa::available() {
            group.bench_function(BenchmarkId::new(name, isa), |bench| {
                bench.iter(|| gemm_with(isa, a_mat, Mat::rows(&b, k, n, n), 0.0, &mut out, n))
            });
        }
    }
    group.finish();
}

criterion_group!(benches, products);
criterion_main!(benches);
