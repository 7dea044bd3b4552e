//! Least squares for spline coefficients, and the seeded initialisers.

use rand::Rng;

use crate::KanError;
use crate::bases::{MAX_NONZERO, nonzero_bases};

/// Kaiming-uniform values for a `rows × fan_in` matrix with negative slope `a`,
/// as `torch.nn.init.kaiming_uniform_`: U(−b, b), b = √3·√(2/(1+a²))/√fan_in.
pub(crate) fn kaiming_uniform(rng: &mut impl Rng, n: usize, fan_in: usize, a: f64) -> Vec<f64> {
    let gain = (2.0 / (1.0 + a * a)).sqrt();
    let bound = 3f64.sqrt() * gain / (fan_in.max(1) as f64).sqrt();
    (0..n).map(|_| rng.random_range(-1.0..=1.0) * bound).collect()
}

/// The dense order-k bases of `x` on `knots`: `n_bases` values.
pub(crate) fn dense_bases(x: f64, knots: &[f64], order: usize, n_bases: usize, out: &mut [f64]) {
    out.fill(0.0);
    let mut values = [0.0; MAX_NONZERO];
    if let Some(first) = nonzero_bases(x, knots, order, &mut values, None) {
        for (m, &v) in values[..=order].iter().enumerate() {
            let i = first + m as isize;
            if i >= 0 && (i as usize) < n_bases {
                out[i as usize] = v;
            }
        }
    }
}

/// Spline coefficients that best reproduce `y` at the sample points:
/// efficient-kan's `curve2coeff`. For every input i, with A the [samples ×
/// n_bases] basis matrix at `xs[.., i]`, solves min ‖A·C − Y_i‖ for C
/// [n_bases × n_out], the minimum-norm solution when there are fewer samples
/// than bases (as LAPACK's gelsy gives). Returns [out, in, n_bases] row-major.
///
/// `xs` is [samples × n_in], `ys` [samples × n_in × n_out], knots [n_in × n_knots].
pub(crate) fn curve_to_coeff(
    xs: &[f64],
    ys: &[f64],
    knots: &[f64],
    n_in: usize,
    n_out: usize,
    order: usize,
) -> Result<Vec<f64>, KanError> {
    let n_knots = knots.len() / n_in;
    let n_bases = n_knots - order - 1;
    let samples = xs.len() / n_in;
    let mut coeff = vec![0.0; n_out * n_in * n_bases];
    let mut a = vec![0.0; samples * n_bases];
    let mut y = vec![0.0; samples * n_out];
    for i in 0..n_in {
        let k = &knots[i * n_knots..(i + 1) * n_knots];
        for s in 0..samples {
            dense_bases(xs[s * n_in + i], k, order, n_bases, &mut a[s * n_bases..(s + 1) * n_bases]);
            for o in 0..n_out {
                y[s * n_out + o] = ys[(s * n_in + i) * n_out + o];
            }
        }
        let c = lstsq_min_norm(&a, &y, samples, n_bases, n_out)?;
        for b in 0..n_bases {
            for o in 0..n_out {
                coeff[(o * n_in + i) * n_bases + b] = c[b * n_out + o];
            }
        }
    }
    Ok(coeff)
}

/// min ‖A·X − Y‖ (then min ‖X‖) for A [m × n], Y [m × p]: normal equations
/// with a relative ridge of 1e-10 on the smaller Gram matrix, solved by Cholesky.
fn lstsq_min_norm(a: &[f64], y: &[f64], m: usize, n: usize, p: usize) -> Result<Vec<f64>, KanError> {
    if m >= n {
        // X = (AᵀA)⁻¹ AᵀY
        let mut gram = vec![0.0; n * n];
        let mut rhs = vec![0.0; n * p];
        for r in 0..m {
            for i in 0..n {
                let ai = a[r * n + i];
                if ai == 0.0 {
                    continue;
                }
                for j in 0..n {
                    gram[i * n + j] += ai * a[r * n + j];
                }
                for c in 0..p {
                    rhs[i * p + c] += ai * y[r * p + c];
                }
            }
        }
        solve_spd(&mut gram, &mut rhs, n, p)?;
        Ok(rhs)
    } else {
        // X = Aᵀ (AAᵀ)⁻¹ Y
        let mut gram = vec![0.0; m * m];
        for i in 0..m {
            for j in 0..m {
                gram[i * m + j] = (0..n).map(|k| a[i * n + k] * a[j * n + k]).sum();
            }
        }
        let mut z = y.to_vec();
        solve_spd(&mut gram, &mut z, m, p)?;
        let mut x = vec![0.0; n * p];
        for k in 0..n {
            for c in 0..p {
                x[k * p + c] = (0..m).map(|i| a[i * n + k] * z[i * p + c]).sum();
            }
        }
        Ok(x)
    }
}

/// Solves G·X = B in place (B becomes X) for symmetric positive semi-definite G.
fn solve_spd(g: &mut [f64], b: &mut [f64], n: usize, p: usize) -> Result<(), KanError> {
    let trace: f64 = (0..n).map(|i| g[i * n + i]).sum();
    let ridge = 1e-10 * (trace / n.max(1) as f64).max(f64::MIN_POSITIVE);
    for i in 0..n {
        g[i * n + i] += ridge;
    }
    // Cholesky: G = L·Lᵀ, L stored in the lower triangle.
    for j in 0..n {
        let mut d = g[j * n + j];
        for k in 0..j {
            d -= g[j * n + k] * g[j * n + k];
        }
        if d <= 0.0 || !d.is_finite() {
            return Err(KanError::Fit(format!("Gram matrix is not positive definite at pivot {j}")));
        }
        let d = d.sqrt();
        g[j * n + j] = d;
        for i in j + 1..n {
            let mut s = g[i * n + j];
            for k in 0..j {
                s -= g[i * n + k] * g[j * n + k];
            }
            g[i * n + j] = s / d;
        }
    }
    for c in 0..p {
        for i in 0..n {
            let mut s = b[i * p + c];
            for k in 0..i {
                s -= g[i * n + k] * b[k * p + c];
            }
            b[i * p + c] = s / g[i * n + i];
        }
        for i in (0..n).rev() {
            let mut s = b[i * p + c];
            for k in i + 1..n {
                s -= g[k * n + i] * b[k * p + c];
            }
            b[i * p + c] = s / g[i * n + i];
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn overdetermined_fit_recovers_a_line() {
        // y = 2x + 1 at 4 points, A = [x, 1].
        let a = [0.0, 1.0, 1.0, 1.0, 2.0, 1.0, 3.0, 1.0];
        let y = [1.0, 3.0, 5.0, 7.0];
        let x = lstsq_min_norm(&a, &y, 4, 2, 1).unwrap();
        assert!((x[0] - 2.0).abs() < 1e-8 && (x[1] - 1.0).abs() < 1e-8);
    }

    #[test]
    fn underdetermined_fit_is_minimum_norm() {
        // x1 + x2 = 2 → (1, 1).
        let x = lstsq_min_norm(&[1.0, 1.0], &[2.0], 1, 2, 1).unwrap();
        assert!((x[0] - 1.0).abs() < 1e-8 && (x[1] - 1.0).abs() < 1e-8);
    }
}
