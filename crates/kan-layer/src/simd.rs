//! The f32 feature path of the default layer (cubic splines on uniform
//! knots): straight passes over per-input arrays that the compiler
//! vectorises, compiled a second time with AVX2 and FMA enabled for CPUs
//! that have them (detected at run time), and a polynomial exp so the loop
//! keeps its registers. The one module of the crate with `unsafe`: calling
//! the AVX2 copy, after the CPU was checked.

use crate::BaseActivation;
use crate::bases::{LayerKnots, UniformF32};
use crate::features::for_row_blocks;

/// eˣ in f32 without a library call, so the feature loop keeps its
/// registers: range reduction by ln 2 and a degree-6 Taylor polynomial on
/// |r| ≤ ln2/2 (relative error below 2·10⁻⁷); saturates outside ±87.
#[inline(always)]
fn exp_f32(x: f32) -> f32 {
    const LOG2_E: f32 = std::f32::consts::LOG2_E;
    const LN2_HI: f32 = 0.693_145_75;
    const LN2_LO: f32 = 1.428_606_8e-6;
    let x = x.clamp(-87.0, 87.0);
    // Rounding by truncation after ±0.5: f32::round is a library call
    // without SSE4.1.
    let t = x * LOG2_E;
    let ki = (t + if t >= 0.0 { 0.5 } else { -0.5 }) as i32;
    let k = ki as f32;
    let r = x - k * LN2_HI - k * LN2_LO;
    let p = 1.0
        + r * (1.0 + r * (0.5 + r * (1.0 / 6.0 + r * (1.0 / 24.0 + r * (1.0 / 120.0 + r * (1.0 / 720.0))))));
    p * f32::from_bits(((ki + 127) as u32) << 23)
}

/// Per-row buffers of the f32 cubic path: the per-input work is done in
/// straight passes over arrays (which the compiler vectorises), and only
/// the final scatter into the feature layout is scalar.
struct CubicScratch {
    activation: Vec<f32>,
    span: Vec<i32>,
    values: [Vec<f32>; 4],
}

impl CubicScratch {
    fn new(n_in: usize) -> Self {
        CubicScratch {
            activation: vec![0.0; n_in],
            span: vec![0; n_in],
            values: std::array::from_fn(|_| vec![0.0; n_in]),
        }
    }

    #[inline(always)]
    fn fill(
        &mut self,
        x: &[f32],
        origin: &[f32],
        inv_h: &[f32],
        last_position: f32,
        activation: BaseActivation,
    ) {
        const SIXTH: f32 = 1.0 / 6.0;
        let n = x.len();
        let (x, origin, inv_h) = (&x[..n], &origin[..n], &inv_h[..n]);
        let act = &mut self.activation[..n];
        match activation {
            BaseActivation::Silu => {
                for i in 0..n {
                    act[i] = x[i] / (1.0 + exp_f32(-x[i]));
                }
            }
            BaseActivation::Relu => {
                for i in 0..n {
                    act[i] = x[i].max(0.0);
                }
            }
            BaseActivation::Identity => act.copy_from_slice(x),
        }
        let span = &mut self.span[..n];
        let [v0, v1, v2, v3] = &mut self.values;
        let (v0, v1, v2, v3) = (&mut v0[..n], &mut v1[..n], &mut v2[..n], &mut v3[..n]);
        for i in 0..n {
            let position = (x[i] - origin[i]) * inv_h[i];
            let inside = position >= 0.0 && position < last_position;
            // Outside the grid every basis is 0: span −1 marks it.
            let p = if inside { position } else { 0.0 };
            let whole = p as i32;
            let u = p - whole as f32;
            let (v, w) = (1.0 - u, u * u);
            span[i] = if inside { whole } else { -1 };
            v0[i] = v * v * v * SIXTH;
            v1[i] = (3.0 * w * u - 6.0 * w + 4.0) * SIXTH;
            v2[i] = (-3.0 * w * u + 3.0 * w + 3.0 * u + 1.0) * SIXTH;
            v3[i] = w * u * SIXTH;
        }
    }

    /// [`fill`](Self::fill) compiled with AVX2 and FMA.
    ///
    /// # Safety
    ///
    /// The CPU must support AVX2 and FMA.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn fill_avx2(
        &mut self,
        x: &[f32],
        origin: &[f32],
        inv_h: &[f32],
        last_position: f32,
        activation: BaseActivation,
    ) {
        self.fill(x, origin, inv_h, last_position, activation);
    }

    fn scatter(&self, out_row: &mut [f32], width: usize, n_bases: usize) {
        let [v0, v1, v2, v3] = &self.values;
        for (i, slot) in out_row.chunks_exact_mut(width).enumerate() {
            slot[0] = self.activation[i];
            let span = self.span[i];
            if span < 0 {
                continue;
            }
            // Basis span − 3 + m goes to slot span − 2 + m.
            let values = [v0[i], v1[i], v2[i], v3[i]];
            for (m, &value) in values.iter().enumerate() {
                let index = span as usize + m;
                if index >= 3 && index - 3 < n_bases {
                    slot[index - 2] = value;
                }
            }
        }
    }
}

/// The f32 features of the default layer (cubic splines on uniform knots),
/// computed in f32 throughout: every f32 forward of such a layer, training
/// and decisions alike, where the generic f64 evaluation dominated the time.
/// `None` when the layer's knots are not all uniform or the order is not 3.
pub(crate) fn uniform_cubic_features(
    knots: &LayerKnots,
    activation: BaseActivation,
    xs: &[f32],
) -> Option<Vec<f32>> {
    if knots.order != 3 {
        return None;
    }
    let UniformF32 { origin, inv_h } = knots.uniform_f32.as_ref()?;
    let (n_in, n_bases) = (knots.n_in, knots.n_bases());
    let width = n_bases + 1;
    let last_position = (knots.n_knots - 1) as f32;
    #[cfg(target_arch = "x86_64")]
    let avx2 = std::is_x86_feature_detected!("avx2") && std::is_x86_feature_detected!("fma");
    let mut out = vec![0f32; xs.len() * width];
    for_row_blocks(xs, &mut out, n_in, n_in * width, |xs, out| {
        let mut scratch = CubicScratch::new(n_in);
        for (x_row, out_row) in xs.chunks_exact(n_in).zip(out.chunks_exact_mut(n_in * width)) {
            #[cfg(target_arch = "x86_64")]
            {
                if avx2 {
                    // SAFETY: the CPU has AVX2 and FMA, checked above.
                    unsafe { scratch.fill_avx2(x_row, origin, inv_h, last_position, activation) };
                } else {
                    scratch.fill(x_row, origin, inv_h, last_position, activation);
                }
            }
            #[cfg(not(target_arch = "x86_64"))]
            scratch.fill(x_row, origin, inv_h, last_position, activation);
            scratch.scatter(out_row, width, n_bases);
        }
    });
    Some(out)
}

#[cfg(test)]
mod tests {
    #[test]
    fn fast_exp_matches_the_library() {
        let mut x = -87.0f32;
        while x <= 87.0 {
            let (a, b) = (super::exp_f32(x), x.exp());
            assert!(((a - b) / b).abs() < 5e-7, "exp({x}) = {a}, library {b}");
            x += 0.013;
        }
    }
}
