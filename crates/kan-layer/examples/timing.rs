//! Forward and forward+backward time of a KAN, as one JSON line.
//!
//! cargo run --release -p kan-layer --example timing -- --widths 369,64,64,9 --batch 768 [--repeats 30]
//!
//! Times are medians over the repeats; the backward pass is of a mean-square loss;
//! `snapshot_forward_ms` is inference through [`kan_layer::Kan::snapshot`].

use std::time::Instant;

use candle_core::{DType, Device, Module, Tensor};
use candle_nn::{VarBuilder, VarMap};
use kan_layer::{Kan, KanConfig};
use rand::SeedableRng;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    if std::env::var_os("RAYON_NUM_THREADS").is_none() {
        // SAFETY: first thing in main, before any thread exists (candle's CPU
        // backend re-counts CPUs on every matmul when this is unset).
        let n = std::thread::available_parallelism().map_or(1, |n| n.get());
        unsafe { std::env::set_var("RAYON_NUM_THREADS", n.to_string()) };
    }
    let mut widths = vec![369, 64, 64, 9];
    let mut batch = 768;
    let mut repeats = 30;
    let mut args = std::env::args().skip(1);
    while let Some(flag) = args.next() {
        let value = args.next().ok_or_else(|| format!("{flag} needs a value"))?;
        match flag.as_str() {
            "--widths" => widths = value.split(',').map(str::parse).collect::<Result<_, _>>()?,
            "--batch" => batch = value.parse()?,
            "--repeats" => repeats = value.parse()?,
            other => return Err(format!("unknown flag {other}").into()),
        }
    }
    let device = Device::Cpu;
    let varmap = VarMap::new();
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(0);
    let kan = Kan::init(
        &KanConfig::default(),
        &widths,
        VarBuilder::from_varmap(&varmap, DType::F32, &device).pp("kan"),
        &mut rng,
    )?;
    let x = Tensor::rand(-1f32, 1f32, (batch, widths[0]), &device)?;
    let median = |mut v: Vec<f64>| {
        v.sort_by(f64::total_cmp);
        v[v.len() / 2]
    };
    let mut forward = Vec::new();
    let mut fwd_bwd = Vec::new();
    for _ in 0..repeats + 3 {
        let start = Instant::now();
        let y = kan.forward(&x)?;
        let _ = y.flatten_all()?.get(0)?.to_scalar::<f32>()?;
        forward.push(start.elapsed().as_secs_f64() * 1e3);
        let start = Instant::now();
        let loss = kan.forward(&x)?.sqr()?.mean_all()?;
        let grads = loss.backward()?;
        std::hint::black_box(&grads);
        fwd_bwd.push(start.elapsed().as_secs_f64() * 1e3);
    }
    let snapshot = kan.snapshot()?;
    let mut inference = Vec::new();
    for _ in 0..repeats + 3 {
        let start = Instant::now();
        let y = snapshot.forward(&x)?;
        let _ = y.flatten_all()?.get(0)?.to_scalar::<f32>()?;
        inference.push(start.elapsed().as_secs_f64() * 1e3);
    }
    let inference = median(inference[3..].to_vec());
    let (forward, fwd_bwd) = (median(forward[3..].to_vec()), median(fwd_bwd[3..].to_vec()));
    println!(
        "{{\"forward_ms\": {forward:.3}, \"fwd_bwd_ms\": {fwd_bwd:.3}, \"snapshot_forward_ms\": {inference:.3}, \"widths\": {widths:?}, \"batch\": {batch}, \"params\": {}, \"threads\": {}}}",
        kan.n_params(),
        std::env::var("RAYON_NUM_THREADS").unwrap_or_default()
    );
    Ok(())
}
