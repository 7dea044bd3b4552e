//! The roofline a profile compares products against: the fused
//! multiply-add rate one core reaches on a path, measured rather than
//! computed from a nominal clock (turbo, power limits and a shared host
//! all move the real one).

use std::time::Instant;

use crate::isa::Isa;

/// Independent accumulators per loop: more than FMA latency × ports (4 × 2
/// on Zen 3 and Ice Lake), so the units never wait on a result.
const CHAINS: usize = 12;

/// Single-precision GFLOP/s (an FMA counts two) of one thread running
/// fused multiply-adds on `isa`'s widest vectors, over about `seconds`.
///
/// # Panics
///
/// When the CPU cannot run `isa`.
pub fn fma_peak_gflops(isa: Isa, seconds: f64) -> f64 {
    assert!(isa.is_supported(), "this CPU has no {isa}");
    // A short run first, so the clock has ramped up before the timed one.
    let mut best = 0f64;
    let mut iterations = 1u64 << 16;
    loop {
        let start = Instant::now();
        let flops = run(isa, iterations);
        let elapsed = start.elapsed().as_secs_f64();
        best = best.max(flops as f64 / elapsed / 1e9);
        if elapsed >= seconds {
            return best;
        }
        iterations = iterations.saturating_mul(2);
    }
}

/// Runs `iterations` rounds of [`CHAINS`] vector FMAs; returns the flops.
fn run(isa: Isa, iterations: u64) -> u64 {
    let (sink, lanes) = match isa {
        #[cfg(target_arch = "x86_64")]
        // SAFETY: the CPU has AVX-512F and FMA (asserted by the caller).
        Isa::Avx512 => (unsafe { x86::avx512(iterations) }, 16),
        #[cfg(target_arch = "x86_64")]
        // SAFETY: the CPU has AVX2 and FMA (asserted by the caller).
        Isa::Avx2 => (unsafe { x86::avx2(iterations) }, 8),
        _ => (portable(iterations), 1),
    };
    std::hint::black_box(sink);
    iterations * (CHAINS * lanes * 2) as u64
}

fn portable(iterations: u64) -> f32 {
    let mut acc = [1.0f32; CHAINS];
    let (a, b) = (std::hint::black_box(0.999_999f32), std::hint::black_box(1e-7f32));
    for _ in 0..iterations {
        for v in &mut acc {
            *v = v.mul_add(a, b);
        }
    }
    acc.iter().sum()
}

#[cfg(target_arch = "x86_64")]
mod x86 {
    use std::arch::x86_64::*;

    use super::CHAINS;

    /// # Safety
    ///
    /// The CPU must have AVX2 and FMA.
    #[target_feature(enable = "avx2,fma")]
    pub(super) unsafe fn avx2(iterations: u64) -> f32 {
        let (a, b) = (_mm256_set1_ps(std::hint::black_box(0.999_999)), _mm256_set1_ps(1e-7));
        let mut acc = [_mm256_set1_ps(1.0); CHAINS];
        for _ in 0..iterations {
            for v in &mut acc {
                *v = _mm256_fmadd_ps(*v, a, b);
            }
        }
        let mut out = [0f32; 8];
        let sum = acc.iter().fold(_mm256_setzero_ps(), |s, &v| _mm256_add_ps(s, v));
        // SAFETY: `out` holds 8 floats.
        unsafe { _mm256_storeu_ps(out.as_mut_ptr(), sum) };
        out.iter().sum()
    }

    /// # Safety
    ///
    /// The CPU must have AVX-512F and FMA.
    #[target_feature(enable = "avx512f,fma")]
    pub(super) unsafe fn avx512(iterations: u64) -> f32 {
        let (a, b) = (_mm512_set1_ps(std::hint::black_box(0.999_999)), _mm512_set1_ps(1e-7));
        let mut acc = [_mm512_set1_ps(1.0); CHAINS];
        for _ in 0..iterations {
            for v in &mut acc {
                *v = _mm512_fmadd_ps(*v, a, b);
            }
        }
        let sum = acc.iter().fold(_mm512_setzero_ps(), |s, &v| _mm512_add_ps(s, v));
        _mm512_reduce_add_ps(sum)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_path_the_cpu_has_measures_a_positive_rate() {
        for isa in Isa::ALL.into_iter().filter(|i| i.is_supported()) {
            let rate = fma_peak_gflops(isa, 0.01);
            assert!(rate.is_finite() && rate > 0.0, "{isa}: {rate}");
        }
    }
}
