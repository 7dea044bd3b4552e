//! KAN against MLP, forward and forward+backward (mean-square loss), on this
//! project's agent shapes and on a wide 1000→1000→1 network.
//!
//! - `kan_w64` [369, 64, 64, 9] against `mlp_w64` [369, 64, 64, 9] (equal width);
//! - `kan_w7` [369, 7, 7, 9], parameter-matched to `mlp_w64` (28.5 k against 28.4 k);
//! - `kan_1000` / `mlp_1000` [1000, 1000, 1] at batches 1 and 128;
//! - `fused_vs_dense`: one [369 → 64] KAN layer at batch 768 against a dense
//!   matmul of the same size (768 × 369·(G+k+1) × 64).
//!
//! cargo bench -p kan-layer --bench kan_vs_mlp [-- FILTER]

use candle_core::{DType, Device, Module, Tensor};
use candle_nn::{Linear, VarBuilder, VarMap};
use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use kan_layer::{Kan, KanConfig};
use rand::SeedableRng;

struct Mlp(Vec<Linear>);

impl Mlp {
    fn new(widths: &[usize], vb: VarBuilder) -> Mlp {
        Mlp(widths
            .windows(2)
            .enumerate()
            .map(|(i, w)| candle_nn::linear(w[0], w[1], vb.pp(format!("l{i}"))).expect("linear layer"))
            .collect())
    }
}

impl Module for Mlp {
    fn forward(&self, x: &Tensor) -> candle_core::Result<Tensor> {
        let mut x = x.clone();
        for (i, layer) in self.0.iter().enumerate() {
            x = layer.forward(&x)?;
            if i + 1 < self.0.len() {
                x = x.relu()?;
            }
        }
        Ok(x)
    }
}

fn kan(widths: &[usize]) -> Kan {
    let varmap = VarMap::new();
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(0);
    let vb = VarBuilder::from_varmap(&varmap, DType::F32, &Device::Cpu);
    Kan::init(&KanConfig::default(), widths, vb.pp("kan"), &mut rng).expect("kan")
}

fn mlp(widths: &[usize]) -> Mlp {
    let varmap = VarMap::new();
    Mlp::new(widths, VarBuilder::from_varmap(&varmap, DType::F32, &Device::Cpu))
}

fn bench_model(c: &mut Criterion, name: &str, model: &dyn Module, n_in: usize, batches: &[usize]) {
    let mut group = c.benchmark_group(name);
    group.sample_size(10);
    for &batch in batches {
        let x = Tensor::rand(-1f32, 1f32, (batch, n_in), &Device::Cpu).expect("input");
        group.bench_function(BenchmarkId::new("forward", batch), |b| {
            b.iter(|| model.forward(&x).expect("forward"))
        });
        group.bench_function(BenchmarkId::new("fwd_bwd", batch), |b| {
            b.iter(|| {
                let loss = model.forward(&x).expect("forward").sqr().expect("sqr").mean_all().expect("mean");
                loss.backward().expect("backward")
            })
        });
    }
    group.finish();
}

/// One [369 → 64] layer at batch 768 (features + contraction, inference
/// snapshot) against a dense matmul of the same size, 768 × 369·(G+k+1) × 64.
fn fused_against_dense(c: &mut Criterion) {
    let config = KanConfig::default();
    let (batch, n_in, n_out) = (768, 369, 64);
    let mut group = c.benchmark_group("fused_vs_dense");
    group.sample_size(10);
    let layer = kan(&[n_in, n_out]).snapshot().expect("snapshot");
    let x = Tensor::rand(-1f32, 1f32, (batch, n_in), &Device::Cpu).expect("input");
    group.bench_function("kan_layer_369x64", |b| b.iter(|| layer.forward(&x).expect("forward")));
    let features =
        Tensor::rand(-1f32, 1f32, (batch, n_in * config.n_features()), &Device::Cpu).expect("features");
    let weight =
        Tensor::rand(-1f32, 1f32, (n_in * config.n_features(), n_out), &Device::Cpu).expect("weight");
    group
        .bench_function("dense_matmul_768x3321x64", |b| b.iter(|| features.matmul(&weight).expect("matmul")));
    group.finish();
}

fn benches(c: &mut Criterion) {
    if std::env::var_os("RAYON_NUM_THREADS").is_none() {
        // SAFETY: set before candle starts its thread pool; criterion runs benches on this thread.
        let n = std::thread::available_parallelism().map_or(1, |n| n.get());
        unsafe { std::env::set_var("RAYON_NUM_THREADS", n.to_string()) };
    }
    let batches = [1, 128, 768, 4096];
    bench_model(c, "kan_w64", &kan(&[369, 64, 64, 9]), 369, &batches);
    bench_model(c, "mlp_w64", &mlp(&[369, 64, 64, 9]), 369, &batches);
    bench_model(c, "kan_w7", &kan(&[369, 7, 7, 9]), 369, &batches);
    bench_model(c, "kan_1000", &kan(&[1000, 1000, 1]), 1000, &[1, 128]);
    bench_model(c, "mlp_1000", &mlp(&[1000, 1000, 1]), 1000, &[1, 128]);
    fused_against_dense(c);
}

criterion_group!(kan_vs_mlp, benches);
criterion_main!(kan_vs_mlp);
