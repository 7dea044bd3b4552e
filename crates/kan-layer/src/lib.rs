//! Kolmogorov–Arnold network (KAN) layers on candle.
//!
//! A KAN layer replaces each weight of a linear layer by a learned univariate
//! function, here a B-spline on a per-input grid plus a SiLU "base" branch,
//! with the parameterisation of efficient-kan:
//!
//! y = SiLU(x)·W_bᵀ + B(x)·(W_s ⊙ scaler)ᵀ
//!
//! where B(x) are the G + k order-k B-spline bases of each input on a grid of
//! G + 2k + 1 knots (`grid_range` cut into G intervals, extended by k knots
//! each side). [`KanLinear`] is one layer, [`Kan`] a stack; both implement
//! [`candle_nn::Module`] and are built through a [`candle_nn::VarBuilder`],
//! so they save and load with candle's safetensors like any candle model.
//!
//! At most k + 1 bases of an input are nonzero, so the bases are computed by
//! a fused candle op that evaluates only those (and, in its backward pass,
//! their derivatives from the spline-derivative formula) instead of the dense
//! Cox–de Boor recursion over every knot interval; the base activation rides
//! along as one more feature, so a whole layer is one matrix product.
//! [`reference_features`] is the plain tensor-op recursion the fused op is
//! tested against.
//!
//! Initialisation takes the caller's random number generator, since candle's
//! CPU generator cannot be seeded: the same seed gives the same network.
//!
//! ```
//! use candle_core::{DType, Device, Module, Tensor};
//! use candle_nn::VarMap;
//! use kan_layer::{Kan, KanConfig};
//! use rand::SeedableRng;
//!
//! let varmap = VarMap::new();
//! let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
//! let kan = Kan::init(KanConfig::default(), &[4, 8, 2], &varmap, "kan", DType::F32, &Device::Cpu, &mut rng)?;
//! let x = Tensor::zeros((3, 4), DType::F32, &Device::Cpu)?;
//! assert_eq!(kan.forward(&x)?.dims(), &[3, 2]);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

mod basis;
mod config;
mod error;
mod fit;
mod linear;

pub use basis::{features, reference_features};
pub use config::{BaseActivation, KanConfig};
pub use error::KanError;
pub use linear::{Kan, KanLinear, KanLinearSnapshot, KanSnapshot};
