//! The Adam step over one flat parameter buffer, and the sum of squares
//! its global-norm clip needs.

use crate::isa::{Isa, isa};

/// The constants of one Adam step (PyTorch's `Adam`: θ ← θ − lr·m̂/(√v̂ + ε)).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AdamStep {
    /// Learning rate.
    pub lr: f32,
    /// First-moment decay β₁.
    pub beta1: f32,
    /// Second-moment decay β₂.
    pub beta2: f32,
    /// ε added to √v̂.
    pub eps: f32,
    /// Every gradient is multiplied by this first (the global-norm clip).
    pub grad_scale: f32,
    /// 1 / (1 − β₁ᵗ).
    pub inv_bias1: f32,
    /// 1 / (1 − β₂ᵗ).
    pub inv_bias2: f32,
}

impl AdamStep {
    /// The constants of step `t` (1-based) with PyTorch's defaults
    /// (β = (0.9, 0.999), ε = 1e-8) and gradients scaled by `grad_scale`.
    pub fn pytorch(lr: f64, t: u64, grad_scale: f32) -> AdamStep {
        let (beta1, beta2) = (0.9f64, 0.999f64);
        let t = i32::try_from(t).unwrap_or(i32::MAX);
        AdamStep {
            lr: lr as f32,
            beta1: beta1 as f32,
            beta2: beta2 as f32,
            eps: 1e-8,
            grad_scale,
            inv_bias1: (1.0 / (1.0 - beta1.powi(t))) as f32,
            inv_bias2: (1.0 / (1.0 - beta2.powi(t))) as f32,
        }
    }
}

/// One Adam step over `params` with gradients `grads` and moments `m`, `v`.
///
/// # Panics
///
/// When the four slices differ in length.
pub fn adam_step(params: &mut [f32], grads: &[f32], m: &mut [f32], v: &mut [f32], step: &AdamStep) {
    let n = params.len();
    assert!(grads.len() == n && m.len() == n && v.len() == n, "Adam buffers differ in length");
    match isa() {
        #[cfg(target_arch = "x86_64")]
        // SAFETY: the CPU has AVX-512F (checked by `isa`).
        Isa::Avx512 => unsafe { adam_avx512(params, grads, m, v, step) },
        #[cfg(target_arch = "x86_64")]
        // SAFETY: the CPU has AVX2 and FMA (checked by `isa`).
        Isa::Avx2 => unsafe { adam_avx2(params, grads, m, v, step) },
        _ => adam_generic(params, grads, m, v, step),
    }
}

#[inline(always)]
fn adam_generic(params: &mut [f32], grads: &[f32], m: &mut [f32], v: &mut [f32], s: &AdamStep) {
    let n = params.len();
    let (grads, m, v) = (&grads[..n], &mut m[..n], &mut v[..n]);
    for k in 0..n {
        let g = grads[k] * s.grad_scale;
        m[k] = s.beta1 * m[k] + (1.0 - s.beta1) * g;
        v[k] = s.beta2 * v[k] + (1.0 - s.beta2) * g * g;
        params[k] -= s.lr * (m[k] * s.inv_bias1) / ((v[k] * s.inv_bias2).sqrt() + s.eps);
    }
}

/// # Safety
///
/// The CPU must have AVX-512F.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f")]
unsafe fn adam_avx512(params: &mut [f32], grads: &[f32], m: &mut [f32], v: &mut [f32], s: &AdamStep) {
    adam_generic(params, grads, m, v, s)
}

/// # Safety
///
/// The CPU must have AVX2 and FMA.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn adam_avx2(params: &mut [f32], grads: &[f32], m: &mut [f32], v: &mut [f32], s: &AdamStep) {
    adam_generic(params, grads, m, v, s)
}

/// Σ x² in f64, in 16 interleaved partial sums added in order at the end
/// (so the order is the source's on every CPU, and it vectorises).
pub fn sum_of_squares(x: &[f32]) -> f64 {
    match isa() {
        #[cfg(target_arch = "x86_64")]
        // SAFETY: the CPU has AVX-512F (checked by `isa`).
        Isa::Avx512 => unsafe { squares_avx512(x) },
        #[cfg(target_arch = "x86_64")]
        // SAFETY: the CPU has AVX2 and FMA (checked by `isa`).
        Isa::Avx2 => unsafe { squares_avx2(x) },
        _ => squares_generic(x),
    }
}

#[inline(always)]
fn squares_generic(x: &[f32]) -> f64 {
    let mut partial = [0f64; 16];
    let chunks = x.chunks_exact(16);
    let tail = chunks.remainder();
    for chunk in chunks {
        for (p, &v) in partial.iter_mut().zip(chunk) {
            *p += f64::from(v) * f64::from(v);
        }
    }
    for (p, &v) in partial.iter_mut().zip(tail) {
        *p += f64::from(v) * f64::from(v);
    }
    partial.iter().sum()
}

/// # Safety
///
/// The CPU must have AVX-512F.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f")]
unsafe fn squares_avx512(x: &[f32]) -> f64 {
    squares_generic(x)
}

/// # Safety
///
/// The CPU must have AVX2 and FMA.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn squares_avx2(x: &[f32]) -> f64 {
    squares_generic(x)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_path_gives_the_same_bits() {
        let n = 1003;
        let value = |i: usize, salt: usize| ((i * 7919 + salt) % 2003) as f32 / 1000.0 - 1.0;
        let grads: Vec<f32> = (0..n).map(|i| value(i, 1)).collect();
        let step = AdamStep::pytorch(1e-3, 3, 0.5);
        type Step = dyn Fn(&mut [f32], &[f32], &mut [f32], &mut [f32], &AdamStep);
        let run = |f: &Step| {
            let mut p: Vec<f32> = (0..n).map(|i| value(i, 2)).collect();
            let mut m: Vec<f32> = (0..n).map(|i| value(i, 3) * 0.1).collect();
            let mut v: Vec<f32> = (0..n).map(|i| value(i, 4).abs() * 0.01).collect();
            f(&mut p, &grads, &mut m, &mut v, &step);
            (p, m, v)
        };
        let expected = run(&adam_generic);
        assert_eq!(run(&adam_step), expected);
        #[cfg(target_arch = "x86_64")]
        if std::is_x86_feature_detected!("avx2") && std::is_x86_feature_detected!("fma") {
            // SAFETY: checked just now.
            assert_eq!(run(&|p, g, m, v, s| unsafe { adam_avx2(p, g, m, v, s) }), expected);
        }
        assert_eq!(sum_of_squares(&grads).to_bits(), squares_generic(&grads).to_bits());
        let naive: f64 = grads.iter().map(|&g| f64::from(g) * f64::from(g)).sum();
        assert!((sum_of_squares(&grads) - naive).abs() < 1e-9 * naive);
    }

    #[test]
    fn the_first_step_moves_each_parameter_by_lr_against_its_gradient() {
        let (mut p, g) = (vec![1.0f32, -2.0], vec![3.0f32, -1.0]);
        let (mut m, mut v) = (vec![0.0; 2], vec![0.0; 2]);
        adam_step(&mut p, &g, &mut m, &mut v, &AdamStep::pytorch(0.1, 1, 1.0));
        assert!((p[0] - 0.9).abs() < 1e-5 && (p[1] + 1.9).abs() < 1e-5, "{p:?}");
    }
}
