//! Least squares for spline coefficients, and the seeded initialisers.

use rand::Rng;

use crate::KanError;
use crate::bases::{MAX_NONZERO, nonzero_bases, nonzero_bases_with, reciprocal_widths};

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
///
/// A row of A has at most k+1 non-zeros (the bases whose support holds the
/// sample), so A is kept as those runs and its Gram matrix as a band: the
/// cost grows with samples × bases × k², not with the cube of the grid size
/// (a grid of 10,000 intervals took ten minutes and a gigabyte densely).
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
    let mut y = vec![0.0; samples * n_out];
    let mut values = [0.0; MAX_NONZERO];
    for i in 0..n_in {
        let k = &knots[i * n_knots..(i + 1) * n_knots];
        let inv = reciprocal_widths(k, order);
        let mut a = SparseRows::new(n_bases);
        for s in 0..samples {
            let first = nonzero_bases_with(xs[s * n_in + i], k, &inv, order, &mut values, None);
            a.push_bases(first, &values[..=order]);
            for o in 0..n_out {
                y[s * n_out + o] = ys[(s * n_in + i) * n_out + o];
            }
        }
        let c = lstsq_min_norm(&a, &y, n_out)?;
        for b in 0..n_bases {
            for o in 0..n_out {
                coeff[(o * n_in + i) * n_bases + b] = c[b * n_out + o];
            }
        }
    }
    Ok(coeff)
}

/// A matrix of `n` columns stored as one run of columns per row: row r
/// holds `values[r]` at columns `start[r]..start[r] + len[r]`, zeros elsewhere.
#[derive(Debug, Default)]
struct SparseRows {
    n: usize,
    start: Vec<usize>,
    len: Vec<usize>,
    values: Vec<[f64; MAX_NONZERO]>,
}

impl SparseRows {
    fn new(n: usize) -> SparseRows {
        SparseRows { n, ..SparseRows::default() }
    }

    fn m(&self) -> usize {
        self.start.len()
    }

    /// A row of basis values: `bases[t]` belongs to column `first + t`
    /// (columns outside 0..n dropped); `None` is a row of zeros.
    fn push_bases(&mut self, first: Option<isize>, bases: &[f64]) {
        let mut row = [0.0; MAX_NONZERO];
        let (mut start, mut len) = (0, 0);
        if let Some(first) = first {
            for (t, &v) in bases.iter().enumerate() {
                let column = first + t as isize;
                if column >= 0 && (column as usize) < self.n {
                    if len == 0 {
                        start = column as usize;
                    }
                    row[column as usize - start] = v;
                    len = column as usize - start + 1;
                }
            }
        }
        self.start.push(start);
        self.len.push(len);
        self.values.push(row);
    }

    /// The row's columns and values.
    fn row(&self, r: usize) -> (usize, &[f64]) {
        (self.start[r], &self.values[r][..self.len[r]])
    }

    /// A dense `m × n` matrix (row runs of at most [`MAX_NONZERO`] columns).
    #[cfg(test)]
    fn from_dense(a: &[f64], m: usize, n: usize) -> SparseRows {
        let mut rows = SparseRows::new(n);
        for r in 0..m {
            let row = &a[r * n..(r + 1) * n];
            let first = row.iter().position(|&v| v != 0.0);
            let last = row.iter().rposition(|&v| v != 0.0);
            match (first, last) {
                (Some(first), Some(last)) => rows.push_bases(Some(first as isize), &row[first..=last]),
                _ => rows.push_bases(None, &[]),
            }
        }
        rows
    }
}

/// The lower band (bandwidth `w`) of a symmetric `q × q` matrix: entry
/// (i, j) for i − w ≤ j ≤ i.
struct LowerBand {
    q: usize,
    w: usize,
    data: Vec<f64>,
}

impl LowerBand {
    fn zeros(q: usize, w: usize) -> LowerBand {
        LowerBand { q, w, data: vec![0.0; q * (w + 1)] }
    }

    #[inline]
    fn at(&mut self, i: usize, j: usize) -> &mut f64 {
        debug_assert!(j <= i && i - j <= self.w);
        &mut self.data[i * (self.w + 1) + self.w + j - i]
    }

    #[inline]
    fn get(&self, i: usize, j: usize) -> f64 {
        if j > i || i - j > self.w { 0.0 } else { self.data[i * (self.w + 1) + self.w + j - i] }
    }
}

/// min ‖A·X − Y‖ (then min ‖X‖) for A [m × n], Y [m × p]: normal equations
/// with a relative ridge of 1e-10 on the smaller Gram matrix, solved by a
/// banded Cholesky. The band holds every non-zero of the Gram matrix, so
/// the result is that of the dense solve (the same sums in the same order).
fn lstsq_min_norm(a: &SparseRows, y: &[f64], p: usize) -> Result<Vec<f64>, KanError> {
    let (m, n) = (a.m(), a.n);
    if m >= n {
        // X = (AᵀA)⁻¹ AᵀY; AᵀA couples the columns that share a row.
        let w = (0..m).map(|r| a.len[r].saturating_sub(1)).max().unwrap_or(0);
        let mut gram = LowerBand::zeros(n, w);
        let mut rhs = vec![0.0; n * p];
        for r in 0..m {
            let (start, row) = a.row(r);
            for (ti, &ai) in row.iter().enumerate() {
                if ai == 0.0 {
                    continue;
                }
                let i = start + ti;
                for (tj, &aj) in row[..=ti].iter().enumerate() {
                    *gram.at(i, start + tj) += ai * aj;
                }
                for c in 0..p {
                    rhs[i * p + c] += ai * y[r * p + c];
                }
            }
        }
        solve_spd(&mut gram, &mut rhs, p)?;
        Ok(rhs)
    } else {
        // X = Aᵀ (AAᵀ)⁻¹ Y; AAᵀ couples the rows whose runs overlap.
        let overlap = |i: usize, j: usize| {
            let (si, sj) = (a.start[i], a.start[j]);
            a.len[i] > 0 && a.len[j] > 0 && si < sj + a.len[j] && sj < si + a.len[i]
        };
        // Samples in increasing order (the initialisation's grid points, a
        // sorted batch) overlap only their neighbours: the scan stops at
        // the first row that does not; otherwise it looks at every row.
        let sorted = a.start.windows(2).all(|s| s[0] <= s[1]);
        let mut w = 0;
        for i in 0..m {
            for j in (0..i).rev() {
                if overlap(i, j) {
                    w = w.max(i - j);
                } else if sorted {
                    break;
                }
            }
        }
        let mut gram = LowerBand::zeros(m, w);
        for i in 0..m {
            let (si, ri) = a.row(i);
            for j in i.saturating_sub(w)..=i {
                let (sj, rj) = a.row(j);
                let (lo, hi) = (si.max(sj), (si + ri.len()).min(sj + rj.len()));
                *gram.at(i, j) = (lo..hi.max(lo)).map(|k| ri[k - si] * rj[k - sj]).sum();
            }
        }
        let mut z = y.to_vec();
        solve_spd(&mut gram, &mut z, p)?;
        let mut x = vec![0.0; n * p];
        for i in 0..m {
            let (start, row) = a.row(i);
            for (t, &v) in row.iter().enumerate() {
                for c in 0..p {
                    x[(start + t) * p + c] += v * z[i * p + c];
                }
            }
        }
        Ok(x)
    }
}

/// Solves G·X = B in place (B becomes X) for symmetric positive
/// semi-definite G given by its lower band (Cholesky fills no entry outside it).
fn solve_spd(g: &mut LowerBand, b: &mut [f64], p: usize) -> Result<(), KanError> {
    let (n, w) = (g.q, g.w);
    let trace: f64 = (0..n).map(|i| g.get(i, i)).sum();
    let ridge = 1e-10 * (trace / n.max(1) as f64).max(f64::MIN_POSITIVE);
    for i in 0..n {
        *g.at(i, i) += ridge;
    }
    // Cholesky: G = L·Lᵀ, L stored in the band.
    for j in 0..n {
        let mut d = g.get(j, j);
        for k in j.saturating_sub(w)..j {
            d -= g.get(j, k) * g.get(j, k);
        }
        if d <= 0.0 || !d.is_finite() {
            return Err(KanError::Fit(format!("Gram matrix is not positive definite at pivot {j}")));
        }
        let d = d.sqrt();
        *g.at(j, j) = d;
        for i in j + 1..n.min(j + w + 1) {
            let mut s = g.get(i, j);
            for k in i.saturating_sub(w)..j {
                s -= g.get(i, k) * g.get(j, k);
            }
            *g.at(i, j) = s / d;
        }
    }
    for c in 0..p {
        for i in 0..n {
            let mut s = b[i * p + c];
            for k in i.saturating_sub(w)..i {
                s -= g.get(i, k) * b[k * p + c];
            }
            b[i * p + c] = s / g.get(i, i);
        }
        for i in (0..n).rev() {
            let mut s = b[i * p + c];
            for k in i + 1..n.min(i + w + 1) {
                s -= g.get(k, i) * b[k * p + c];
            }
            b[i * p + c] = s / g.get(i, i);
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The dense normal-equation solve the banded one replaced.
    fn dense_reference(a: &[f64], y: &[f64], m: usize, n: usize, p: usize) -> Vec<f64> {
        let spd = |g: &mut Vec<f64>, b: &mut Vec<f64>, n: usize| {
            let trace: f64 = (0..n).map(|i| g[i * n + i]).sum();
            let ridge = 1e-10 * (trace / n.max(1) as f64).max(f64::MIN_POSITIVE);
            (0..n).for_each(|i| g[i * n + i] += ridge);
            for j in 0..n {
                let d = ((0..j).fold(g[j * n + j], |d, k| d - g[j * n + k] * g[j * n + k])).sqrt();
                g[j * n + j] = d;
                for i in j + 1..n {
                    g[i * n + j] = (0..j).fold(g[i * n + j], |s, k| s - g[i * n + k] * g[j * n + k]) / d;
                }
            }
            for c in 0..p {
                for i in 0..n {
                    b[i * p + c] =
                        (0..i).fold(b[i * p + c], |s, k| s - g[i * n + k] * b[k * p + c]) / g[i * n + i];
                }
                for i in (0..n).rev() {
                    b[i * p + c] =
                        (i + 1..n).fold(b[i * p + c], |s, k| s - g[k * n + i] * b[k * p + c]) / g[i * n + i];
                }
            }
        };
        if m >= n {
            let (mut gram, mut rhs) = (vec![0.0; n * n], vec![0.0; n * p]);
            for r in 0..m {
                for i in 0..n {
                    for j in 0..n {
                        gram[i * n + j] += a[r * n + i] * a[r * n + j];
                    }
                    for c in 0..p {
                        rhs[i * p + c] += a[r * n + i] * y[r * p + c];
                    }
                }
            }
            spd(&mut gram, &mut rhs, n);
            rhs
        } else {
            let mut gram = vec![0.0; m * m];
            for i in 0..m {
                for j in 0..m {
                    gram[i * m + j] = (0..n).map(|k| a[i * n + k] * a[j * n + k]).sum();
                }
            }
            let mut z = y.to_vec();
            spd(&mut gram, &mut z, m);
            (0..n * p).map(|e| (0..m).map(|i| a[i * n + e / p] * z[i * p + e % p]).sum()).collect()
        }
    }

    #[test]
    fn the_banded_solve_is_the_dense_one() {
        let knots: Vec<f64> = (0..=14).map(|t| -1.0 + 2.0 * (t as f64 - 3.0) / 8.0).collect();
        let order = 3;
        let n = knots.len() - order - 1;
        let inv = reciprocal_widths(&knots, order);
        // Fewer samples than bases (the initialisation), sorted and not, and more.
        for (m, shuffle) in [(9, false), (9, true), (40, false), (40, true)] {
            let mut xs: Vec<f64> = (0..m).map(|s| -1.0 + 2.0 * s as f64 / (m - 1) as f64).collect();
            if shuffle {
                xs.reverse();
                xs.swap(1, m / 2);
            }
            let (mut rows, mut dense) = (SparseRows::new(n), vec![0.0; m * n]);
            let mut values = [0.0; MAX_NONZERO];
            for (s, &x) in xs.iter().enumerate() {
                rows.push_bases(
                    nonzero_bases_with(x, &knots, &inv, order, &mut values, None),
                    &values[..=order],
                );
                dense_bases(x, &knots, order, n, &mut dense[s * n..(s + 1) * n]);
            }
            let y: Vec<f64> = (0..m * 2).map(|v| ((v * 37 % 11) as f64 - 5.0) / 7.0).collect();
            let banded = lstsq_min_norm(&rows, &y, 2).unwrap();
            assert_eq!(banded, dense_reference(&dense, &y, m, n, 2), "{m} samples, shuffled {shuffle}");
        }
    }

    #[test]
    fn overdetermined_fit_recovers_a_line() {
        // y = 2x + 1 at 4 points, A = [x, 1].
        let a = [0.0, 1.0, 1.0, 1.0, 2.0, 1.0, 3.0, 1.0];
        let y = [1.0, 3.0, 5.0, 7.0];
        let x = lstsq_min_norm(&SparseRows::from_dense(&a, 4, 2), &y, 1).unwrap();
        assert!((x[0] - 2.0).abs() < 1e-8 && (x[1] - 1.0).abs() < 1e-8);
    }

    #[test]
    fn underdetermined_fit_is_minimum_norm() {
        // x1 + x2 = 2 → (1, 1).
        let x = lstsq_min_norm(&SparseRows::from_dense(&[1.0, 1.0], 1, 2), &[2.0], 1).unwrap();
        assert!((x[0] - 1.0).abs() < 1e-8 && (x[1] - 1.0).abs() < 1e-8);
    }
}
