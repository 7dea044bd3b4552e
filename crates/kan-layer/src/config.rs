use crate::KanError;

/// The activation of the base branch, SiLU in efficient-kan.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum BaseActivation {
    #[default]
    Silu,
    Relu,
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
#[derive(Debug, Clone, Copy, PartialEq)]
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
    /// Checks every field; the message names the field.
    pub fn validate(&self) -> Result<(), KanError> {
        let fail = |m: String| Err(KanError::Config(m));
        if self.grid_size == 0 {
            return fail("grid_size must be at least 1".into());
        }
        if self.spline_order > 10 {
            return fail(format!("spline_order must be at most 10, got {}", self.spline_order));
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

    /// The uniform knots of one input: `grid_range` cut into G intervals,
    /// extended by k intervals each side.
    pub fn uniform_knots(&self) -> Vec<f64> {
        let (lo, hi) = self.grid_range;
        let h = (hi - lo) / self.grid_size as f64;
        let k = self.spline_order as i64;
        (-k..=self.grid_size as i64 + k).map(|i| i as f64 * h + lo).collect()
    }
}
