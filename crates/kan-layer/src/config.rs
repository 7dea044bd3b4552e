//! [`KanConfig`], the hyper-parameters every layer of a network shares, and
//! [`BaseActivation`].

use serde::{Deserialize, Serialize};

use candle_core::{DType, Device};

use crate::KanError;

/// The activation of the base branch, SiLU in efficient-kan.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum BaseActivation {
    /// x·σ(x), efficient-kan's choice.
    #[default]
    Silu,
    /// max(x, 0).
    Relu,
    /// x.
    Identity,
}

impl BaseActivation {
    #[inline]
    pub(crate) fn value(self, x: f64) -> f64 {
        match self {
            BaseActivation::Silu => x / (1.0 + (-x).exp()),
            BaseActivation::Relu => x.max(0.0),
            BaseActivation::Identity => x,
        }
    }

    #[inline]
    pub(crate) fn derivative(self, x: f64) -> f64 {
        match self {
            BaseActivation::Silu => {
                let s = 1.0 / (1.0 + (-x).exp());
                s * (1.0 + x * (1.0 - s))
            }
            BaseActivation::Relu => {
                if x > 0.0 {
                    1.0
                } else {
                    0.0
                }
            }
            BaseActivation::Identity => 1.0,
        }
    }
}

/// The hyper-parameters of a [`KanLinear`](crate::KanLinear) layer, with
/// efficient-kan's defaults.
///
/// Build one with [`KanConfig::new`] and the `with_*` methods; it is
/// serde-serialisable, so it can be stored beside the weights (what
/// [`Kan::save`](crate::Kan::save) does). Every layer checks it with
/// [`validate`](Self::validate) when it is built.
///
/// ```
/// use kan_layer::{BaseActivation, KanConfig};
///
/// let config = KanConfig::new().with_grid_size(8).with_base_activation(BaseActivation::Relu);
/// assert_eq!(config.n_bases(), 8 + 3);
/// assert!(KanConfig::new().with_grid_size(0).validate().is_err());
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct KanConfig {
    /// G: intervals of the grid over `grid_range`.
    pub grid_size: usize,
    /// k: order of the B-splines (3 = cubic).
    pub spline_order: usize,
    /// The range the initial grid covers; the grid is extended by k knots each side.
    pub grid_range: (f64, f64),
    /// Scale of the noise the initial spline is fitted to.
    pub scale_noise: f64,
    /// Scale of the base weights' Kaiming-uniform initialisation.
    pub scale_base: f64,
    /// Scale of the spline branch (of the scaler when it is standalone).
    pub scale_spline: f64,
    /// A trained per-edge scaler multiplying the spline weights.
    pub standalone_scaler: bool,
    /// The activation of the base branch.
    pub base_activation: BaseActivation,
    /// Mix of uniform knots in [`KanLinear::update_grid`](crate::KanLinear::update_grid)
    /// (0: fully adaptive to the data, 1: uniform).
    pub grid_eps: f64,
}

impl Default for KanConfig {
    fn default() -> Self {
        KanConfig {
            grid_size: 5,
            spline_order: 3,
            grid_range: (-1.0, 1.0),
            scale_noise: 0.1,
            scale_base: 1.0,
            scale_spline: 1.0,
            standalone_scaler: true,
            base_activation: BaseActivation::Silu,
            grid_eps: 0.02,
        }
    }
}

impl KanConfig {
    /// efficient-kan's defaults: G = 5, k = 3, range [−1, 1], SiLU base,
    /// standalone scaler.
    pub fn new() -> Self {
        KanConfig::default()
    }

    /// Sets G, the grid intervals.
    pub fn with_grid_size(self, grid_size: usize) -> Self {
        KanConfig { grid_size, ..self }
    }

    /// Sets k, the spline order.
    pub fn with_spline_order(self, spline_order: usize) -> Self {
        KanConfig { spline_order, ..self }
    }

    /// Sets the range the initial grid covers.
    pub fn with_grid_range(self, lo: f64, hi: f64) -> Self {
        KanConfig { grid_range: (lo, hi), ..self }
    }

    /// Sets the scale of the noise the initial spline is fitted to.
    pub fn with_scale_noise(self, scale_noise: f64) -> Self {
        KanConfig { scale_noise, ..self }
    }

    /// Sets the scale of the base weights' initialisation.
    pub fn with_scale_base(self, scale_base: f64) -> Self {
        KanConfig { scale_base, ..self }
    }

    /// Sets the scale of the spline branch.
    pub fn with_scale_spline(self, scale_spline: f64) -> Self {
        KanConfig { scale_spline, ..self }
    }

    /// Turns the trained per-edge scaler on or off.
    pub fn with_standalone_scaler(self, standalone_scaler: bool) -> Self {
        KanConfig { standalone_scaler, ..self }
    }

    /// Sets the base branch's activation.
    pub fn with_base_activation(self, base_activation: BaseActivation) -> Self {
        KanConfig { base_activation, ..self }
    }

    /// Sets the mix of uniform knots in `update_grid`.
    pub fn with_grid_eps(self, grid_eps: f64) -> Self {
        KanConfig { grid_eps, ..self }
    }

    /// The largest spline order: the bases kernels keep k+1 values per input on the stack.
    pub const MAX_SPLINE_ORDER: usize = crate::bases::MAX_NONZERO - 1;

    /// The largest grid: far past any KAN in use (5 to 10 intervals), and
    /// small enough that a layer's knots, bases and least-squares
    /// initialisation stay proportionate to its inputs and outputs.
    pub const MAX_GRID_SIZE: usize = 1000;

    /// Checks every field; the message names the field.
    pub fn validate(&self) -> Result<(), KanError> {
        let fail = |m: String| Err(KanError::Config(m));
        if !(1..=Self::MAX_GRID_SIZE).contains(&self.grid_size) {
            return fail(format!("grid_size must be in 1..={}, got {}", Self::MAX_GRID_SIZE, self.grid_size));
        }
        if self.spline_order > Self::MAX_SPLINE_ORDER {
            return fail(format!(
                "spline_order must be at most {}, got {}",
                Self::MAX_SPLINE_ORDER,
                self.spline_order
            ));
        }
        let (lo, hi) = self.grid_range;
        if !(lo.is_finite() && hi.is_finite() && lo < hi) {
            return fail(format!("grid_range must be finite with lo < hi, got ({lo}, {hi})"));
        }
        for (name, v) in [
            ("scale_noise", self.scale_noise),
            ("scale_base", self.scale_base),
            ("scale_spline", self.scale_spline),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return fail(format!("{name} must be finite and non-negative, got {v}"));
            }
        }
        if !(0.0..=1.0).contains(&self.grid_eps) {
            return fail(format!("grid_eps must lie in [0, 1], got {}", self.grid_eps));
        }
        Ok(())
    }

    /// Knots per input: G + 2k + 1.
    pub fn n_knots(&self) -> usize {
        self.grid_size + 2 * self.spline_order + 1
    }

    /// B-spline bases (spline coefficients) per input: G + k.
    pub fn n_bases(&self) -> usize {
        self.grid_size + self.spline_order
    }

    /// Features per input in the fused layout: the base activation, then the G + k bases.
    pub fn n_features(&self) -> usize {
        self.n_bases() + 1
    }

    /// Trained parameters of one `n_in → n_out` layer: base and spline
    /// weights, and the scaler when it is standalone.
    pub fn layer_params(&self, n_in: usize, n_out: usize) -> usize {
        n_in * n_out * (1 + self.n_bases() + usize::from(self.standalone_scaler))
    }

    /// The uniform knots of one input: `grid_range` cut into G intervals,
    /// extended by k intervals each side.
    pub fn uniform_knots(&self) -> Vec<f64> {
        let (lo, hi) = self.grid_range;
        let h = (hi - lo) / self.grid_size as f64;
        let k = self.spline_order as i64;
        (-k..=self.grid_size as i64 + k).map(|i| i as f64 * h + lo).collect()
    }
}

/// The checks every constructor makes before touching a tensor.
pub(crate) fn check_build(
    config: &KanConfig,
    widths: &[usize],
    dtype: DType,
    device: &Device,
) -> Result<(), KanError> {
    config.validate()?;
    if widths.len() < 2 {
        return Err(KanError::Widths {
            widths: widths.to_vec(),
            reason: "a KAN needs at least two widths (input and output)",
        });
    }
    if widths.contains(&0) {
        return Err(KanError::Widths { widths: widths.to_vec(), reason: "every width must be at least 1" });
    }
    if !matches!(dtype, DType::F32 | DType::F64) {
        return Err(KanError::UnsupportedDtype(dtype));
    }
    match device {
        Device::Cpu => Ok(()),
        Device::Cuda(_) => Err(KanError::UnsupportedDevice("CUDA".into())),
        Device::Metal(_) => Err(KanError::UnsupportedDevice("Metal".into())),
    }
}
