//! Which instruction set the kernels use: the widest the CPU has, or the
//! one `MVPM_ISA` names, so that every path can be run, tested and timed on
//! one machine.

use std::fmt;
use std::str::FromStr;
use std::sync::OnceLock;

/// The environment variable that forces an instruction set.
pub const ISA_VARIABLE: &str = "MVPM_ISA";

/// An instruction set the kernels have a path for.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Isa {
    /// x86-64 with AVX-512F (and VL) and FMA: 16-lane intrinsics.
    Avx512,
    /// x86-64 with AVX2 and FMA: 8-lane intrinsics.
    Avx2,
    /// Plain Rust, whatever the CPU (the compiler's baseline vectors).
    Portable,
}

/// Why `MVPM_ISA` cannot be honoured.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum IsaError {
    /// The value names no instruction set.
    #[error("{ISA_VARIABLE}={0:?} is not an instruction set: use avx512, avx2 or portable")]
    Unknown(String),
    /// The CPU lacks the instruction set named.
    #[error("{ISA_VARIABLE}={isa}: this CPU has no {isa} (it has: {available})")]
    Unsupported {
        /// The instruction set asked for.
        isa: Isa,
        /// What the CPU has, comma-separated.
        available: String,
    },
}

impl Isa {
    /// Every instruction set, widest first.
    pub const ALL: [Isa; 3] = [Isa::Avx512, Isa::Avx2, Isa::Portable];

    /// The name `MVPM_ISA` takes.
    pub fn name(self) -> &'static str {
        match self {
            Isa::Avx512 => "avx512",
            Isa::Avx2 => "avx2",
            Isa::Portable => "portable",
        }
    }

    /// Whether this CPU can run the path.
    pub fn is_supported(self) -> bool {
        match self {
            #[cfg(target_arch = "x86_64")]
            Isa::Avx512 => {
                std::is_x86_feature_detected!("avx512f")
                    && std::is_x86_feature_detected!("avx512vl")
                    && std::is_x86_feature_detected!("fma")
            }
            #[cfg(target_arch = "x86_64")]
            Isa::Avx2 => std::is_x86_feature_detected!("avx2") && std::is_x86_feature_detected!("fma"),
            Isa::Portable => true,
            #[allow(unreachable_patterns)]
            _ => false,
        }
    }

    /// Whether the path's fused multiply-adds are instructions. The portable
    /// path on an x86-64 build without FMA computes each one in software
    /// (the same bits, about a hundred times slower), so callers that have
    /// another way to do the work should take it there.
    pub fn fuses_in_hardware(self) -> bool {
        match self {
            Isa::Avx512 | Isa::Avx2 => true,
            Isa::Portable => cfg!(any(target_feature = "fma", target_arch = "aarch64")),
        }
    }

    /// Whether `MVPM_ISA` names the path (rather than the CPU choosing it).
    pub fn is_forced() -> bool {
        forced_name().is_some()
    }

    /// The instruction sets this CPU can run, widest first.
    pub fn available() -> Vec<Isa> {
        Isa::ALL.into_iter().filter(|isa| isa.is_supported()).collect()
    }

    /// The widest instruction set this CPU has.
    pub fn detected() -> Isa {
        Isa::ALL.into_iter().find(|isa| isa.is_supported()).unwrap_or(Isa::Portable)
    }

    /// The instruction set `MVPM_ISA` asks for (the detected one when it is
    /// unset or empty), refusing one the CPU lacks.
    pub fn from_env() -> Result<Isa, IsaError> {
        let Some(name) = forced_name() else { return Ok(Isa::detected()) };
        let isa: Isa = name.parse()?;
        if isa.is_supported() {
            Ok(isa)
        } else {
            let available: Vec<_> = Isa::available().into_iter().map(Isa::name).collect();
            Err(IsaError::Unsupported { isa, available: available.join(", ") })
        }
    }
}

impl fmt::Display for Isa {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Isa {
    type Err = IsaError;

    fn from_str(s: &str) -> Result<Isa, IsaError> {
        let s = s.trim();
        Isa::ALL
            .into_iter()
            .find(|isa| isa.name().eq_ignore_ascii_case(s))
            .ok_or_else(|| IsaError::Unknown(s.to_string()))
    }
}

/// `MVPM_ISA`'s value, where it is set and not blank.
fn forced_name() -> Option<String> {
    std::env::var(ISA_VARIABLE).ok().filter(|value| !value.trim().is_empty())
}

/// The instruction set every kernel of this process uses, or why
/// `MVPM_ISA` cannot be honoured: [`Isa::from_env`], decided at the first
/// call and the same for the life of the process. Binaries call it first
/// and report the error; [`isa`] is the same value.
pub fn try_isa() -> Result<Isa, IsaError> {
    static ISA: OnceLock<Result<Isa, IsaError>> = OnceLock::new();
    ISA.get_or_init(Isa::from_env).clone()
}

/// The instruction set every kernel of this process uses ([`try_isa`]).
///
/// # Panics
///
/// When `MVPM_ISA` names an unknown instruction set or one the CPU lacks.
pub fn isa() -> Isa {
    try_isa().unwrap_or_else(|e| panic!("{e}"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_and_unknown_ones_are_refused() {
        for isa in Isa::ALL {
            assert_eq!(isa.name().parse::<Isa>(), Ok(isa));
        }
        assert_eq!("AVX2".parse::<Isa>(), Ok(Isa::Avx2));
        let err = "sse".parse::<Isa>().unwrap_err().to_string();
        assert!(err.contains("MVPM_ISA") && err.contains("avx2"), "{err}");
        assert!(Isa::Portable.is_supported());
        assert_eq!(Isa::available()[0], Isa::detected());
    }
}
