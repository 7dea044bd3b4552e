//! Seeded initialisation of candle layers.
//!
//! candle's CPU random number generator cannot be seeded, so layers are
//! created here from the caller's generator and inserted into a
//! [`VarMap`], where a [`VarBuilder`] then finds them: the same seed gives
//! the same network. The mixers of `qmix-mixer` and the learner's MLP agent
//! both draw their layers here.

#![deny(missing_docs)]
#![forbid(unsafe_code)]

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
    linear_fan_in(n_in, n_out, n_in, true, varmap, prefix, device, rng)
}

/// As [`linear`], drawn uniform in ±1/√`fan_in` (a block of the columns of
/// one `nn.Linear` over `fan_in` inputs), with or without its bias.
#[allow(clippy::too_many_arguments)]
pub fn linear_fan_in(
    n_in: usize,
    n_out: usize,
    fan_in: usize,
    bias: bool,
    varmap: &VarMap,
    prefix: &str,
    device: &Device,
    rng: &mut impl Rng,
) -> candle_core::Result<Linear> {
    let bound = 1.0 / (fan_in as f32).sqrt();
    let mut draw = |n: usize| -> Vec<f32> { (0..n).map(|_| rng.random_range(-bound..=bound)).collect() };
    let weight = Tensor::from_vec(draw(n_out * n_in), (n_out, n_in), device)?;
    let bias = if bias { Some(Tensor::from_vec(draw(n_out), n_out, device)?) } else { None };
    {
        let mut data =
            varmap.data().lock().map_err(|_| candle_core::Error::Msg("var map lock poisoned".into()))?;
        data.insert(format!("{prefix}.weight"), Var::from_tensor(&weight)?);
        if let Some(bias) = &bias {
            data.insert(format!("{prefix}.bias"), Var::from_tensor(bias)?);
        }
    }
    let vb = VarBuilder::from_varmap(varmap, DType::F32, device).pp(prefix);
    if bias.is_some() {
        candle_nn::linear(n_in, n_out, vb)
    } else {
        candle_nn::linear_no_bias(n_in, n_out, vb)
    }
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

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    #[test]
    fn same_seed_same_layer_within_pytorch_bounds() {
        let draw = |seed| {
            let varmap = VarMap::new();
            let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
            let layer = linear(16, 4, &varmap, "l", &Device::Cpu, &mut rng).unwrap();
            let w: Vec<f32> = layer.weight().flatten_all().unwrap().to_vec1().unwrap();
            (w, varmap.all_vars().len(), linear_vars(&[&layer]).unwrap().len())
        };
        let (a, n_vars, n_linear_vars) = draw(1);
        assert_eq!(a, draw(1).0);
        assert_ne!(a, draw(2).0);
        assert!(a.iter().all(|w| w.abs() <= 0.25));
        assert_eq!((n_vars, n_linear_vars), (2, 2));
        assert_eq!(linear_params(16, 4), 68);
    }
}
