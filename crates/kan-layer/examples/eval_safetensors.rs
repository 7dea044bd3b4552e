//! Evaluates one KAN layer stored in a safetensors file.
//!
//! cargo run --release -p kan-layer --example eval_safetensors -- IN OUT
//!
//! IN holds the layer's tensors (f32): `base_weight` [out, in], `spline_weight`
//! [out, in, G+k], `spline_scaler` [out, in] (optional: without it the layer
//! has no standalone scaler), `grid` [in, G+2k+1], and `input` [batch, in];
//! optionally `spline_order`, a one-element tensor (default 3). in, out, G and
//! k are read off the shapes. OUT receives `output` [batch, out].

use std::collections::HashMap;

use candle_core::{DType, Device, Module, Tensor};
use candle_nn::VarBuilder;
use kan_layer::{KanConfig, KanLinear};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let [input_path, output_path] = args.as_slice() else {
        return Err("usage: eval_safetensors IN OUT".into());
    };
    let device = Device::Cpu;
    let mut tensors =
        candle_core::safetensors::load(input_path, &device).map_err(|e| format!("{input_path}: {e}"))?;
    let take = |tensors: &mut HashMap<String, Tensor>, name: &str| {
        tensors.remove(name).ok_or_else(|| format!("{input_path}: missing tensor `{name}`"))
    };
    let input = take(&mut tensors, "input")?.to_dtype(DType::F32)?;
    let order = match tensors.remove("spline_order") {
        Some(t) => t.to_dtype(DType::F64)?.flatten_all()?.to_vec1::<f64>()?[0] as usize,
        None => 3,
    };
    let (n_out, n_in, n_bases) =
        tensors.get("spline_weight").ok_or("missing tensor `spline_weight`")?.dims3()?;
    let grid_size = n_bases.checked_sub(order).filter(|&g| g > 0).ok_or_else(|| {
        format!("{input_path}: spline_weight has {n_bases} bases, too few for spline order {order}")
    })?;
    let config = KanConfig {
        grid_size,
        spline_order: order,
        standalone_scaler: tensors.contains_key("spline_scaler"),
        ..KanConfig::default()
    };
    let vb = VarBuilder::from_tensors(tensors, DType::F32, &device);
    let layer = KanLinear::new(&config, n_in, n_out, vb).map_err(|e| format!("{input_path}: {e}"))?;
    let output = layer.forward(&input)?;
    candle_core::safetensors::save(&HashMap::from([("output".to_string(), output)]), output_path)?;
    Ok(())
}
