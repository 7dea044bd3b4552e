//! Seeded initialisation of candle layers.
//!
//! candle's CPU random number generator cannot be seeded, so layers are
//! created here from the caller's generator and inserted into a
//! [`VarMap`], where a [`VarBuilder`] then finds them.

use candle_core::{DType, Device, Tensor, Var};
use candle_nn::{Linear, VarBuilder, VarMap};
use rand::Rng;

/// A `n_in → n_out` linear layer named `prefix.weight` / `prefix.bias` in
/// `varmap`, drawn as PyTorch's `nn.Linear` default does: weight and bias
/// uniform in ±1/√n_in.
pub fn linear(
    n_in: usize,
    n_out: usize,
    varmap: &VarMap,
    prefix: &str,
    device: &Device,
    rng: &mut impl Rng,
) -> candle_core::Result<Linear> {
    let bound = 1.0 / (n_in as f32).sqrt();
    let mut draw = |n: usize| -> Vec<f32> { (0..n).map(|_| rng.random_range(-bound..=bound)).collect() };
    let weight = Tensor::from_vec(draw(n_out * n_in), (n_out, n_in), device)?;
    let bias = Tensor::from_vec(draw(n_out), n_out, device)?;
    {
        let mut data =
            varmap.data().lock().map_err(|_| candle_core::Error::Msg("var map lock poisoned".into()))?;
        data.insert(format!("{prefix}.weight"), Var::from_tensor(&weight)?);
        data.insert(format!("{prefix}.bias"), Var::from_tensor(&bias)?);
    }
    candle_nn::linear(n_in, n_out, VarBuilder::from_varmap(varmap, DType::F32, device).pp(prefix))
}

/// Parameters of a linear layer.
pub fn linear_params(n_in: usize, n_out: usize) -> usize {
    n_in * n_out + n_out
}

/// The weight and bias variables of `layers`, sharing their storage (so an
/// optimiser over them trains the layers).
pub fn linear_vars(layers: &[&Linear]) -> candle_core::Result<Vec<Var>> {
    let mut vars = Vec::new();
    for layer in layers {
        vars.push(Var::from_tensor(layer.weight())?);
        if let Some(bias) = layer.bias() {
            vars.push(Var::from_tensor(bias)?);
        }
    }
    Ok(vars)
}
