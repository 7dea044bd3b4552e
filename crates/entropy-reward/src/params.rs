//! [`InfoParams`], the constants of the λ dynamics.

use crate::InfoError;

/// Horizons above this would bring step arithmetic near `i32` overflow.
pub const MAX_HORIZON: u32 = 1 << 28;

/// The parameters of the λ dynamics (paper eq. 4).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InfoParams {
    horizon: u32,
    lambda_max: f64,
    /// 1/T, so that λ costs a multiplication.
    pub(crate) inv_horizon: f64,
    /// ⌈λ_max·T⌉, the age at which λ reaches λ_max.
    saturation_age: u32,
}

impl InfoParams {
    /// λ grows by `1/horizon` per unseen step, up to `lambda_max` (paper: 0.5).
    pub fn new(horizon: u32, lambda_max: f64) -> Result<Self, InfoError> {
        if horizon == 0 {
            return Err(InfoError::ZeroHorizon(horizon));
        }
        if horizon > MAX_HORIZON {
            return Err(InfoError::HorizonTooLarge(horizon, MAX_HORIZON));
        }
        // Written so that NaN is rejected too.
        if !(lambda_max > 0.0 && lambda_max <= 1.0) {
            return Err(InfoError::LambdaMaxOutOfRange(lambda_max));
        }
        let saturation_age = (lambda_max * f64::from(horizon)).ceil() as u32;
        Ok(InfoParams { horizon, lambda_max, inv_horizon: 1.0 / f64::from(horizon), saturation_age })
    }

    /// Steps over which λ would grow by 1.
    pub fn horizon(&self) -> u32 {
        self.horizon
    }

    /// Steps after which an unseen cell's λ reaches λ_max: ⌈λ_max·T⌉.
    pub fn saturation_age(&self) -> u32 {
        self.saturation_age
    }

    /// λ of a free cell last seen `age` steps ago: min(λ_max, age/T). Every
    /// λ of the map is computed here, so tables built from it agree bit for bit.
    #[inline]
    pub fn lambda_of_age(&self, age: u32) -> f64 {
        if age >= self.saturation_age {
            self.lambda_max
        } else {
            (f64::from(age) * self.inv_horizon).min(self.lambda_max)
        }
    }

    /// The cap of λ.
    pub fn lambda_max(&self) -> f64 {
        self.lambda_max
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn params_are_validated() {
        assert!(InfoParams::new(0, 0.5).is_err());
        assert!(InfoParams::new(10, 0.0).is_err());
        assert!(InfoParams::new(10, f64::NAN).is_err());
        assert!(InfoParams::new(10, 1.0).is_ok());
    }
}
