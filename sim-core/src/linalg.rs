//! The little linear algebra the Jacobian needs: a thin SVD of a tall `m x 3`
//! matrix and Gram-Schmidt. Written out so sim-core depends on glam alone and
//! every result is bit-for-bit deterministic.

use glam::DVec3;

/// Thin singular value decomposition `A = U diag(sigma) V^T` of an `m x 3` matrix.
#[derive(Clone, Debug, PartialEq)]
pub struct Svd {
    /// Singular values, largest first.
    pub sigma: [f64; 3],
    /// Left singular vectors (length m), orthonormal where `sigma` is non-zero; a
    /// zero vector where `sigma` is exactly 0.
    pub u: [Vec<f64>; 3],
    /// Right singular vectors, orthonormal, each with its largest entry positive.
    pub v: [DVec3; 3],
}

/// One-sided (Hestenes) Jacobi SVD. Unlike an eigen-decomposition of `A^T A`,
/// it does not square the condition number, so a small singular value is found
/// to full relative accuracy even when the columns mix mm and rad scales.
#[must_use]
pub fn svd(rows: &[DVec3]) -> Svd {
    let mut cols: [Vec<f64>; 3] = [0, 1, 2].map(|j| rows.iter().map(|r| r[j]).collect());
    let mut v = [DVec3::X, DVec3::Y, DVec3::Z];
    for _sweep in 0..64 {
        let mut rotated = false;
        for (i, j) in [(0, 1), (0, 2), (1, 2)] {
            let alpha = dot(&cols[i], &cols[i]);
            let beta = dot(&cols[j], &cols[j]);
            let gamma = dot(&cols[i], &cols[j]);
            if gamma.abs() <= f64::EPSILON * (alpha * beta).sqrt() {
                continue;
            }
            rotated = true;
            let zeta = (beta - alpha) / (2.0 * gamma);
            let t = zeta.signum() / (zeta.abs() + zeta.mul_add(zeta, 1.0).sqrt());
            let c = 1.0 / t.mul_add(t, 1.0).sqrt();
            let s = c * t;
            let (left, right) = cols.split_at_mut(j);
            for (x, y) in left[i].iter_mut().zip(right[0].iter_mut()) {
                (*x, *y) = (c * *x - s * *y, s * *x + c * *y);
            }
            (v[i], v[j]) = (v[i] * c - v[j] * s, v[i] * s + v[j] * c);
        }
        if !rotated {
            break;
        }
    }
    let norms = [0, 1, 2].map(|i| dot(&cols[i], &cols[i]).sqrt());
    let mut order = [0usize, 1, 2];
    order.sort_by(|&a, &b| norms[b].total_cmp(&norms[a]));
    let sigma = order.map(|i| norms[i]);
    let mut u: [Vec<f64>; 3] = order.map(|i| {
        let n = norms[i];
        cols[i]
            .iter()
            .map(|x| if n > 0.0 { x / n } else { 0.0 })
            .collect()
    });
    let mut v = order.map(|i| v[i]);
    for (ui, vi) in u.iter_mut().zip(v.iter_mut()) {
        if largest_entry(&vi.to_array()) < 0.0 {
            *vi = -*vi;
            ui.iter_mut().for_each(|x| *x = -*x);
        }
    }
    Svd { sigma, u, v }
}

/// Flips a vector so its largest entry is positive: bases shown to a student
/// (and compared in tests) then keep their sign between runs.
#[must_use]
pub fn canonical_sign(v: DVec3) -> DVec3 {
    if largest_entry(&v.to_array()) < 0.0 {
        -v
    } else {
        v
    }
}

/// The entry of largest magnitude, with its sign.
fn largest_entry(v: &[f64]) -> f64 {
    v.iter()
        .fold(0.0_f64, |m, x| if x.abs() > m.abs() { *x } else { m })
}

/// Dot product of two equally long slices.
#[must_use]
pub fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// Given orthonormal vectors `basis` in R^m, an orthonormal basis of their
/// orthogonal complement, by modified Gram-Schmidt (two passes) over the
/// standard basis. Each vector's largest entry is positive, so bases shown to a
/// student do not flip sign between runs.
#[must_use]
pub fn orthogonal_complement(basis: &[Vec<f64>], m: usize) -> Vec<Vec<f64>> {
    let mut all: Vec<Vec<f64>> = basis.to_vec();
    let mut out = Vec::new();
    for i in 0..m {
        if all.len() >= m {
            break;
        }
        let mut e = vec![0.0; m];
        e[i] = 1.0;
        for _pass in 0..2 {
            for b in &all {
                let d = dot(&e, b);
                e.iter_mut().zip(b).for_each(|(x, y)| *x -= d * y);
            }
        }
        let norm = dot(&e, &e).sqrt();
        // A standard vector nearly inside the span adds nothing well conditioned;
        // while the span is not full, some e_i keeps at least 1/sqrt(m) outside it.
        if norm > 0.5 / (m as f64).sqrt() {
            let sign = if largest_entry(&e) < 0.0 { -1.0 } else { 1.0 };
            e.iter_mut().for_each(|x| *x *= sign / norm);
            all.push(e.clone());
            out.push(e);
        }
    }
    out
}

/// Where the one free twist of constraint `rows` (each `row . (vx, vy, omega) = 0`, in
/// mm and rad) turns: the point whose velocity it leaves at zero. `None` unless the
/// rows, balanced so the omega column weighs as the others, have rank exactly 2, or
/// when the free twist is a translation.
#[must_use]
pub fn free_turn_centre(rows: &[DVec3]) -> Option<glam::DVec2> {
    let length = balance_length(rows);
    let s = svd(&balanced(rows, length));
    if rank_of(&s, 1e-9) != 2 {
        return None;
    }
    let n = s.v[2];
    let (vx, vy, omega) = (n.x, n.y, n.z / length);
    // Q is where the free twist's velocity vanishes: (vx - omega y, vy + omega x) = 0.
    if omega.abs() <= 1e-6 * vx.hypot(vy) {
        return None;
    }
    Some(glam::DVec2::new(-vy / omega, vx / omega))
}

/// The length L (mm) that balances a row's omega entry against its vx, vy ones: the
/// largest ratio among `rows`, at least 1. Rows of J or of constraints mix rad/mm and
/// dimensionless entries; divided by L they weigh alike in mm or in m.
#[must_use]
pub fn balance_length(rows: &[DVec3]) -> f64 {
    rows.iter()
        .map(|r| r.z.abs() / r.truncate().length().max(f64::MIN_POSITIVE))
        .fold(1.0, f64::max)
}

/// `rows` with their omega entry divided by `length`.
#[must_use]
pub fn balanced(rows: &[DVec3], length: f64) -> Vec<DVec3> {
    rows.iter()
        .map(|r| DVec3::new(r.x, r.y, r.z / length))
        .collect()
}

/// How many singular values of `s` exceed `tolerance` times the largest.
#[must_use]
pub fn rank_of(s: &Svd, tolerance: f64) -> usize {
    s.sigma
        .iter()
        .filter(|x| **x > tolerance * s.sigma[0])
        .count()
}
