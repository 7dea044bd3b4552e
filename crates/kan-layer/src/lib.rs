#![doc = include_str!("../README.md")]
//!
//! # Inside the crate
//!
//! At most k + 1 bases of an input are nonzero, so the bases come from a
//! fused candle op (`features`) that evaluates only those (and, in its
//! backward pass, their derivatives from the spline-derivative formula)
//! instead of the dense Cox–de Boor recursion over every knot interval; the
//! base activation rides along as one more feature, so a whole layer is one
//! matrix product. `bases` holds the scalar evaluator (any grid; closed form
//! on uniform grids), `simd` the f32 path of the default cubic layer (the one
//! module with `unsafe`: intrinsics and per-instruction-set copies), `fit` the least-squares spline fit
//! that initialisation and `update_grid` use, `linear` and `kan` the layers.
#![deny(missing_docs)]
#![deny(unsafe_code)]
#![cfg_attr(not(test), warn(clippy::unwrap_used))]

mod bases;
mod config;
mod cubic;
mod error;
mod features;
mod fit;
mod kan;
mod kernel;
mod layout;
mod linear;
mod product;
#[allow(unsafe_code)]
mod simd;

pub use candle_core;
pub use candle_nn;
pub use config::{BaseActivation, KanConfig};
pub use error::KanError;
pub use features::{features, reference_features};
pub use kan::{Kan, KanSnapshot, META_TENSOR};
pub use kernel::{KanFeatures, KanKernel, KanScratch};
pub use linear::{KanLinear, KanLinearSnapshot};
