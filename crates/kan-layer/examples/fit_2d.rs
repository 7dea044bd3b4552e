//! Fits f(x, y) = exp(sin(πx) + y²) with a [2, 5, 1] KAN, printing the loss
//! as it falls (the example of the original KAN paper).
//!
//! cargo run --release -p kan-layer --example fit_2d

use candle_core::{DType, Device, Module, Tensor};
use candle_nn::{AdamW, Optimizer, ParamsAdamW, VarBuilder, VarMap};
use kan_layer::{Kan, KanConfig};
use rand::SeedableRng;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let device = Device::Cpu;
    let varmap = VarMap::new();
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(42);
    let kan = Kan::init(
        &KanConfig::default(),
        &[2, 5, 1],
        VarBuilder::from_varmap(&varmap, DType::F32, &device).pp("kan"),
        &mut rng,
    )?;
    let x = Tensor::rand(-1f32, 1f32, (1024, 2), &device)?;
    let target = {
        let a = (x.narrow(1, 0, 1)? * std::f64::consts::PI)?.sin()?;
        let b = x.narrow(1, 1, 1)?.sqr()?;
        (a + b)?.exp()?
    };
    let mut optimizer =
        AdamW::new(kan.trainable_vars(), ParamsAdamW { lr: 1e-2, weight_decay: 0.0, ..Default::default() })?;
    for step in 0..=500 {
        let loss = (kan.forward(&x)? - &target)?.sqr()?.mean_all()?;
        optimizer.backward_step(&loss)?;
        if step % 50 == 0 {
            println!("step {step:>3}  mse {:.6}", loss.to_scalar::<f32>()?);
        }
    }
    Ok(())
}
