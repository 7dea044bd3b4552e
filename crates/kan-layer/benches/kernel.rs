//! The f32 kernels of one narrow KAN layer ([`KanKernel`]) on the shape that
//! dominates KAN-Mix's update: the agent's first layer over its 133
//! continuous inputs, [133 → 7], at the update's 768 rows (128 transitions ×
//! 6 agents). `forward`, `forward_pair` (a network and its target copy on
//! the same inputs, as double Q does), and `backward` (the weight gradient,
//! no input gradient: a first layer's). And a team decision's rows: 6
//! (one per agent), and 1 (the part every agent of a transition shares).
//!
//! cargo bench -p kan-layer --bench kernel

use criterion::{Criterion, criterion_group, criterion_main};
use kan_layer::{KanConfig, KanKernel, KanScratch};

fn kernel_133x7(c: &mut Criterion) {
    let (n_in, n_out, rows) = (133, 7, 768);
    let config = KanConfig::new();
    let grid: Vec<f32> = (0..n_in).flat_map(|_| config.uniform_knots()).map(|t| t as f32).collect();
    let kernel = KanKernel::new(&config, n_in, n_out, &grid).expect("kernel");
    let value = |i: usize, salt: u64| {
        (((i as u64 ^ salt).wrapping_mul(0x9E37_79B9_7F4A_7C15) >> 40) % 2001) as f32 / 1000.0 - 1.0
    };
    let base: Vec<f32> = (0..n_out * n_in).map(|i| value(i, 3) * 0.1).collect();
    let spline: Vec<f32> = (0..n_out * n_in * config.n_bases()).map(|i| value(i, 5) * 0.1).collect();
    let mut fused = vec![0f32; kernel.fused_len()];
    kernel.fuse(&base, &spline, None, &mut fused);
    let target = fused.clone();
    // Observations lie in [0, 1]: the grid's upper half.
    let x: Vec<f32> = (0..rows * n_in).map(|i| value(i, 7).abs()).collect();
    let dy: Vec<f32> = (0..rows * n_out).map(|i| value(i, 11)).collect();
    let mut scratch = KanScratch::default();
    let (mut y, mut y_target) = (vec![0f32; rows * n_out], vec![0f32; rows * n_out]);
    let mut d_fused = vec![0f32; kernel.fused_len()];
    let mut group = c.benchmark_group("kernel_133x7_768");
    group.bench_function("forward", |b| b.iter(|| kernel.forward(&x, &fused, &mut y, &mut scratch)));
    group.bench_function("forward_pair", |b| {
        b.iter(|| kernel.forward_many(&x, &[&fused, &target], &mut [&mut y, &mut y_target], &mut scratch))
    });
    group.bench_function("backward", |b| {
        b.iter(|| kernel.backward(&x, &fused, &dy, &mut d_fused, None, &mut scratch))
    });
    group.finish();
    let mut group = c.benchmark_group("kernel_133x7_decision");
    for rows in [1, 6] {
        let x = &x[..rows * n_in];
        let mut y = vec![0f32; rows * n_out];
        group.bench_function(format!("forward_{rows}"), |b| {
            b.iter(|| kernel.forward(x, &fused, &mut y, &mut scratch))
        });
    }
    group.finish();
}

criterion_group!(kernel, kernel_133x7);
criterion_main!(kernel);
