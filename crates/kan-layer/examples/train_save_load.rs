//! A complete outside use of the crate, written against its public API only:
//! build a KAN from a config, train it a few hundred steps with candle-nn's
//! AdamW, move its grids to the data midway, save it, load it in a fresh
//! process, and check that both give the same outputs. Exits non-zero if they
//! do not (CI runs it).
//!
//! cargo run --release -p kan-layer --example train_save_load [-- DIR]

use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};

use kan_layer::candle_core::{DType, Device, Module, Tensor};
use kan_layer::candle_nn::{AdamW, Optimizer, ParamsAdamW, VarBuilder, VarMap};
use kan_layer::{Kan, KanConfig, KanError};
use rand::SeedableRng;

const STEPS: usize = 300;

/// The target: f(x, y) = sin(πx)·y + x².
fn data(device: &Device) -> kan_layer::candle_core::Result<(Tensor, Tensor)> {
    let x = Tensor::rand(-1f32, 1f32, (512, 2), device)?;
    let a = (x.narrow(1, 0, 1)? * std::f64::consts::PI)?.sin()?;
    let y = ((a * x.narrow(1, 1, 1)?)? + x.narrow(1, 0, 1)?.sqr()?)?;
    Ok((x, y))
}

fn train(dir: &Path) -> Result<(), KanError> {
    let device = Device::Cpu;
    let varmap = VarMap::new();
    let vb = VarBuilder::from_varmap(&varmap, DType::F32, &device);
    let config = KanConfig::new().with_grid_size(6).with_grid_eps(0.05);
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(2024);
    let kan = Kan::init(&config, &[2, 8, 1], vb.pp("model"), &mut rng)?;
    let (x, y) = data(&device)?;
    let params = ParamsAdamW { lr: 1e-2, weight_decay: 0.0, ..Default::default() };
    let mut optimizer = AdamW::new(kan.trainable_vars(), params)?;
    let mut first = None;
    let mut last = 0.0;
    for step in 0..STEPS {
        if step == STEPS / 2 {
            // The grids follow the data; the optimiser keeps the same variables.
            kan.update_grid(&x, 0.01)?;
        }
        let loss = (kan.forward(&x)? - &y)?.sqr()?.mean_all()?;
        optimizer.backward_step(&loss)?;
        last = loss.to_scalar::<f32>()?;
        first.get_or_insert(last);
    }
    let first = first.unwrap_or(last);
    println!("trained {STEPS} steps: mse {first:.5} -> {last:.5}");
    if last >= first || !last.is_finite() {
        return Err(KanError::Config(format!("training did not lower the loss ({first} -> {last})")));
    }
    kan.save(dir.join("kan.safetensors"))?;
    let probe = Tensor::rand(-1.2f32, 1.2f32, (64, 2), &device)?;
    let output = kan.forward(&probe)?;
    kan_layer::candle_core::safetensors::save(
        &[("probe".to_string(), probe), ("output".to_string(), output)].into_iter().collect(),
        dir.join("probe.safetensors"),
    )?;
    Ok(())
}

/// In the fresh process: load and compare.
fn check(dir: &Path) -> Result<(), KanError> {
    let device = Device::Cpu;
    let kan = Kan::load(dir.join("kan.safetensors"), &device)?;
    let probe = kan_layer::candle_core::safetensors::load(dir.join("probe.safetensors"), &device)?;
    let (x, expected) = (&probe["probe"], &probe["output"]);
    let got: Vec<f32> = kan.forward(x)?.flatten_all()?.to_vec1()?;
    let expected: Vec<f32> = expected.flatten_all()?.to_vec1()?;
    if got != expected {
        let worst = got.iter().zip(&expected).map(|(a, b)| (a - b).abs()).fold(0f32, f32::max);
        return Err(KanError::Config(format!("loaded network differs by up to {worst}")));
    }
    println!("loaded in a fresh process: {} outputs identical, widths {:?}", got.len(), kan.widths());
    Ok(())
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let outcome = match args.as_slice() {
        [flag, dir] if flag == "--check" => check(Path::new(dir)),
        _ => {
            let dir = args.first().map(PathBuf::from).unwrap_or_else(|| {
                std::env::temp_dir().join(format!("kan-train-save-load-{}", std::process::id()))
            });
            std::fs::create_dir_all(&dir)
                .map_err(|e| KanError::File { path: dir.clone(), message: e.to_string() })
                .and_then(|()| train(&dir))
                .and_then(|()| {
                    let exe = std::env::current_exe()
                        .map_err(|e| KanError::Config(format!("cannot find this executable: {e}")))?;
                    let status =
                        Command::new(exe).arg("--check").arg(&dir).status().map_err(|e| {
                            KanError::Config(format!("cannot start the checking process: {e}"))
                        })?;
                    if status.success() { Ok(()) } else { Err(KanError::Config("the check failed".into())) }
                })
        }
    };
    match outcome {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("train_save_load: {e}");
            ExitCode::FAILURE
        }
    }
}
