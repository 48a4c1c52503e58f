//! A banded symmetric positive-definite solver. Each step of the contact model
//! solves one such system per robot: modules couple only to their neighbours in
//! the chain, so the band stays narrow and the cost grows linearly with the modules.

/// `A` stored by rows of its lower band: `a[i][k]` is `A[i][i - bw + k]`.
#[derive(Clone, Debug)]
pub(crate) struct BandCholesky {
    n: usize,
    bw: usize,
    a: Vec<f64>,
}

impl BandCholesky {
    /// A zero `n x n` matrix with half-bandwidth `bw`.
    pub(crate) fn zeros(n: usize, bw: usize) -> Self {
        Self {
            n,
            bw,
            a: vec![0.0; n * (bw + 1)],
        }
    }

    /// Clears the matrix for a new system of the same size.
    pub(crate) fn reset(&mut self, n: usize, bw: usize) {
        self.n = n;
        self.bw = bw;
        self.a.clear();
        self.a.resize(n * (bw + 1), 0.0);
    }

    fn at(&mut self, i: usize, j: usize) -> Option<&mut f64> {
        // Lower triangle only: A is symmetric.
        let (i, j) = if i >= j { (i, j) } else { (j, i) };
        if i >= self.n || i - j > self.bw {
            return None;
        }
        let k = self.bw + j - i;
        self.a.get_mut(i * (self.bw + 1) + k)
    }

    /// Adds `v` to `A[i][j]` (and so to `A[j][i]`). Entries outside the band are a
    /// caller's bug; they are dropped rather than corrupting memory.
    pub(crate) fn add(&mut self, i: usize, j: usize, v: f64) {
        if let Some(x) = self.at(i, j) {
            *x += v;
        }
    }

    /// Adds `w * g g^T` for a sparse row `g` given as (index, value) pairs.
    pub(crate) fn add_outer(&mut self, g: &[(usize, f64)], w: f64) {
        for (a, &(i, gi)) in g.iter().enumerate() {
            for (b, &(j, gj)) in g[..=a].iter().enumerate() {
                // Symmetric storage counts (i, j) and (j, i) as one entry, except
                // for a repeated index, whose two orderings both land on the diagonal.
                let twice = if i == j && a != b { 2.0 } else { 1.0 };
                self.add(i, j, twice * w * gi * gj);
            }
        }
    }

    // Index arithmetic over the band is the algorithm; iterators would hide it.
    #[allow(clippy::needless_range_loop)]
    /// Factorises in place and solves `A x = b`, overwriting `b` with `x`.
    /// Returns false (leaving `b` unspecified) if the matrix is not positive definite.
    pub(crate) fn solve(&mut self, b: &mut [f64]) -> bool {
        let (n, bw) = (self.n, self.bw);
        if b.len() != n {
            return false;
        }
        let w = bw + 1;
        // Cholesky A = L L^T, L stored over A's band.
        for i in 0..n {
            let j0 = i.saturating_sub(bw);
            for j in j0..=i {
                let mut sum = self.a[i * w + bw + j - i];
                let k0 = j0.max(j.saturating_sub(bw));
                for k in k0..j {
                    sum -= self.a[i * w + bw + k - i] * self.a[j * w + bw + k - j];
                }
                if i == j {
                    if !(sum > 0.0 && sum.is_finite()) {
                        return false;
                    }
                    self.a[i * w + bw] = sum.sqrt();
                } else {
                    self.a[i * w + bw + j - i] = sum / self.a[j * w + bw];
                }
            }
        }
        // Forward: L y = b.
        for i in 0..n {
            let mut sum = b[i];
            for k in i.saturating_sub(bw)..i {
                sum -= self.a[i * w + bw + k - i] * b[k];
            }
            b[i] = sum / self.a[i * w + bw];
        }
        // Back: L^T x = y.
        for i in (0..n).rev() {
            let mut sum = b[i];
            for k in i + 1..n.min(i + bw + 1) {
                sum -= self.a[k * w + bw + i - k] * b[k];
            }
            b[i] = sum / self.a[i * w + bw];
        }
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    #[allow(clippy::needless_range_loop)]
    fn solves_a_banded_system_like_a_dense_one() {
        // A tridiagonal-plus SPD matrix with half-bandwidth 2.
        let n = 7;
        let mut m = BandCholesky::zeros(n, 2);
        let mut dense = vec![vec![0.0; n]; n];
        for i in 0..n {
            for j in i.saturating_sub(2)..=i {
                let v = if i == j {
                    6.0 + i as f64
                } else {
                    -1.0 / (1 + i - j) as f64
                };
                m.add(i, j, v);
                dense[i][j] = v;
                dense[j][i] = v;
            }
        }
        let x: Vec<f64> = (0..n).map(|i| (i as f64 * 0.7).sin()).collect();
        let mut b: Vec<f64> = (0..n)
            .map(|i| (0..n).map(|j| dense[i][j] * x[j]).sum())
            .collect();
        assert!(m.solve(&mut b));
        for (got, want) in b.iter().zip(&x) {
            assert!((got - want).abs() < 1e-12, "{got} vs {want}");
        }
    }

    #[test]
    fn refuses_a_matrix_that_is_not_positive_definite() {
        let mut m = BandCholesky::zeros(2, 1);
        m.add(0, 0, 1.0);
        m.add(1, 1, 1.0);
        m.add(1, 0, 2.0);
        let mut b = vec![1.0, 1.0];
        assert!(!m.solve(&mut b));
    }

    #[test]
    fn an_outer_product_is_symmetric_and_counted_once() {
        let mut m = BandCholesky::zeros(3, 2);
        m.add_outer(&[(0, 1.0), (2, 2.0)], 1.0);
        m.add(1, 1, 1.0);
        // [[1,0,2],[0,1,0],[2,0,4]] + eps I is PSD; check one entry by a solve.
        m.add(0, 0, 1.0);
        m.add(2, 2, 1.0);
        let mut b = vec![4.0, 1.0, 7.0]; // A (1, 1, 1)
        assert!(m.solve(&mut b));
        for v in b {
            assert!((v - 1.0).abs() < 1e-12, "{v}");
        }
    }
}
