//! [`Entropy`], the uncertainty of one cell as a function of its λ.

use serde::{Deserialize, Serialize};
use strum::{Display, EnumString, IntoStaticStr, VariantArray, VariantNames};

/// Which entropy measures the uncertainty of one cell with existence probability λ.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[derive(Display, EnumString, IntoStaticStr, VariantArray, VariantNames)]
#[serde(rename_all = "snake_case")]
#[strum(serialize_all = "snake_case")]
pub enum Entropy {
    /// The paper's single term e(λ) = −λ ln λ (eqs. 5–6). It peaks at λ = 1/e,
    /// so on [0, 0.5] it is *not* monotone.
    #[default]
    SingleTerm,
    /// The Bernoulli entropy −λ ln λ − (1−λ) ln(1−λ), monotone on [0, 0.5].
    Bernoulli,
}

impl Entropy {
    /// e(λ) in nats; e(0) = 0 and, for the Bernoulli form, e(1) = 0.
    ///
    /// λ outside [0, 1] is clamped first: the map never produces one, and a
    /// clamp keeps the function total instead of returning NaN.
    #[inline]
    pub fn value(self, lambda: f64) -> f64 {
        let lambda = lambda.clamp(0.0, 1.0);
        match self {
            Entropy::SingleTerm => x_ln_x_neg(lambda),
            Entropy::Bernoulli => x_ln_x_neg(lambda) + x_ln_x_neg(1.0 - lambda),
        }
    }

    /// The largest value e takes on [0, λ_max].
    pub fn max_on(self, lambda_max: f64) -> f64 {
        let lambda_max = lambda_max.clamp(0.0, 1.0);
        let peak = match self {
            Entropy::SingleTerm => std::f64::consts::E.recip(),
            Entropy::Bernoulli => 0.5,
        };
        self.value(lambda_max.min(peak))
    }

    /// The name used in configs and traces.
    pub fn name(self) -> &'static str {
        self.into()
    }
}

/// −x ln x with the limit value 0 at x = 0.
#[inline]
fn x_ln_x_neg(x: f64) -> f64 {
    if x <= 0.0 { 0.0 } else { -x * x.ln() }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn single_term_peaks_at_one_over_e() {
        let peak = Entropy::SingleTerm.value(std::f64::consts::E.recip());
        assert!((peak - std::f64::consts::E.recip()).abs() < 1e-12);
        assert!(Entropy::SingleTerm.value(0.5) < peak);
        assert_eq!(Entropy::SingleTerm.max_on(0.5), peak);
        assert_eq!(Entropy::SingleTerm.max_on(0.3), Entropy::SingleTerm.value(0.3));
    }

    #[test]
    fn bernoulli_is_ln2_at_half() {
        assert!((Entropy::Bernoulli.value(0.5) - std::f64::consts::LN_2).abs() < 1e-12);
        assert_eq!(Entropy::Bernoulli.value(1.0), 0.0);
        assert_eq!(Entropy::Bernoulli.max_on(0.5), Entropy::Bernoulli.value(0.5));
    }

    #[test]
    fn names_round_trip_and_match_serde() {
        for &entropy in <Entropy as strum::VariantArray>::VARIANTS {
            assert_eq!(entropy.name().parse::<Entropy>().unwrap(), entropy);
            let json = format!("\"{entropy}\"");
            assert_eq!(serde_json_like(&json), entropy);
        }
        assert_eq!(Entropy::SingleTerm.to_string(), "single_term");
    }

    /// serde's reading of a quoted name, through the derive (no JSON crate here).
    fn serde_json_like(quoted: &str) -> Entropy {
        use serde::de::IntoDeserializer;
        let name = quoted.trim_matches('"').to_string();
        Entropy::deserialize(IntoDeserializer::<serde::de::value::Error>::into_deserializer(name)).unwrap()
    }

    #[test]
    fn out_of_range_is_clamped_not_nan() {
        assert_eq!(Entropy::SingleTerm.value(-0.1), 0.0);
        assert!(Entropy::Bernoulli.value(f64::INFINITY).is_finite());
    }
}
