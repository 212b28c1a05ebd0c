//! Small dense linear algebra used by the step and the eigen-analysis.

use crate::BeamError;
use nalgebra::{DMatrix, DVector};

/// Eigenvalues (ascending) and mass-normalised eigenvectors (columns) of
/// the symmetric-definite pencil `K x = s M x`, by Cholesky reduction
/// `A = L^{-1} K L^{-T}` and the symmetric QR algorithm of nalgebra.
///
/// The eigenvalue paired with each eigenvector is its Rayleigh quotient
/// `y^T A y`, not the value nalgebra lists beside it: nalgebra 0.33's
/// `SymmetricEigen` can list two eigenvalues in swapped order relative to
/// their (correct, orthonormal) eigenvectors. That happens in its closing
/// 2 x 2 step when the off-diagonal entry is above its deflation threshold
/// `EPSILON (|d0| + |d1|)` but the rotation's defining vector is below the
/// absolute `EPSILON` of `GivensRotation::try_new` (both after scaling `A`
/// by its largest entry): the needed quarter-turn is skipped while the
/// eigenvalues are overwritten in `Matrix2::eigenvalues` order (upstream
/// issue dimforge/nalgebra#1109). A nearly diagonal `A` -- the modal
/// matrices of a basis of exact modes at its design speed -- meets it.
/// The Rayleigh quotient is, for each vector, the `s` of least residual
/// `||A y - s y||`, so no pairing can be better. The vectors themselves
/// can be well short of backward-stable: nalgebra's closing 2 x 2 step
/// builds the rotation from `lambda - d1`, which cancels when the
/// off-diagonal entry is small (residuals of 5e-10 `||A||` for 2-mode
/// bases in the advisor's tests; a relative 4.4e-4 on the first
/// eigenvalue of a rotating basis at its design `eta = 800`), so any
/// vector set whose residual exceeds a backward-stable solver's is
/// polished by Jacobi rotations first ([`backward_stable`]).
///
/// # Errors
/// [`BeamError::Singular`] if `M` is not positive definite, or if an
/// eigenvalue comes out non-finite.
pub(crate) fn sym_generalized(
    k: &DMatrix<f64>,
    m: &DMatrix<f64>,
) -> Result<(Vec<f64>, DMatrix<f64>), BeamError> {
    let n = k.nrows();
    let chol = m.clone().cholesky().ok_or(BeamError::Singular { what: "modal mass matrix" })?;
    let l = chol.l();
    // A = L^{-1} K L^{-T}
    let linv_k = l.solve_lower_triangular(k).ok_or(BeamError::Singular { what: "modal mass matrix" })?;
    let a_t = l
        .solve_lower_triangular(&linv_k.transpose())
        .ok_or(BeamError::Singular { what: "modal mass matrix" })?;
    let a = (&a_t + a_t.transpose()) * 0.5;
    let eig = a.clone().symmetric_eigen();
    let vectors = backward_stable(&a, eig.eigenvectors);
    let mut rayleigh = Vec::with_capacity(n);
    for y in vectors.column_iter() {
        let s = y.dot(&(&a * y)) / y.norm_squared();
        if !s.is_finite() {
            return Err(BeamError::Singular { what: "reduced stiffness matrix (non-finite eigenvalue)" });
        }
        rayleigh.push(s);
    }
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&i, &j| rayleigh[i].total_cmp(&rayleigh[j]));
    let vals: Vec<f64> = order.iter().map(|&i| rayleigh[i]).collect();
    let mut y = DMatrix::zeros(n, n);
    for (c, &i) in order.iter().enumerate() {
        y.set_column(c, &vectors.column(i));
    }
    // x = L^{-T} y
    let x =
        l.transpose().solve_upper_triangular(&y).ok_or(BeamError::Singular { what: "modal mass matrix" })?;
    Ok((vals, x))
}

/// Residual of a backward-stable symmetric eigen-solver, per unit
/// `n EPSILON ||A||_F`: what [`backward_stable`] accepts from nalgebra.
const STABLE_RESIDUAL: f64 = 16.0;

/// The eigenvectors `y` (orthonormal columns) of the symmetric `a` from
/// nalgebra's `SymmetricEigen`, made backward stable: if any residual
/// `||a y - (y^T a y) y||` exceeds [`STABLE_RESIDUAL`] `n EPSILON
/// ||a||_F`, the vectors are rotated by cyclic Jacobi sweeps on `y^T a y`
/// until it is diagonal to working precision (each off-diagonal entry
/// below `EPSILON sqrt(|b_pp b_qq|)`), else they are kept as they are.
///
/// nalgebra 0.33's closing 2 x 2 step can mix a nearly diagonal matrix's
/// eigenvectors far beyond round-off (its rotation is built from
/// `lambda - d1`, which cancels; [`sym_generalized`]): measured on the
/// 4-mode rotating basis at its design `eta = 800` in-plane (reduced
/// diagonal `1.7e3 .. 1.74e7`, off-diagonal below `1.3e-7`), the first
/// vector carried `2.1e-4` of the fourth, which lifted the first
/// eigenvalue by a relative `4.4e-4`. Jacobi rotations on a nearly
/// diagonal matrix converge quadratically and keep the small eigenvalues'
/// relative accuracy.
fn backward_stable(a: &DMatrix<f64>, mut y: DMatrix<f64>) -> DMatrix<f64> {
    let n = a.nrows();
    let ay = a * &y;
    let limit = STABLE_RESIDUAL * n as f64 * f64::EPSILON * a.norm();
    let stable = (0..n).all(|j| {
        let (v, w) = (y.column(j), ay.column(j));
        (w - v * v.dot(&w)).norm() <= limit
    });
    if stable {
        return y;
    }
    let mut b = y.transpose() * ay;
    b = (&b + b.transpose()) * 0.5;
    for _sweep in 0..50 {
        let mut rotated = false;
        for p in 0..n {
            for q in p + 1..n {
                let bpq = b[(p, q)];
                if bpq.abs() <= f64::EPSILON * (b[(p, p)] * b[(q, q)]).abs().sqrt() {
                    continue;
                }
                rotated = true;
                // Zero b_pq: tan of the rotation, the root of t^2 + 2 theta t - 1 of least size.
                let theta = (b[(q, q)] - b[(p, p)]) / (2.0 * bpq);
                let t = if theta.abs() > 1e150 {
                    0.5 / theta
                } else {
                    theta.signum() / (theta.abs() + theta.mul_add(theta, 1.0).sqrt())
                };
                let c = 1.0 / t.mul_add(t, 1.0).sqrt();
                let s = t * c;
                rotate(&mut b, p, q, c, s);
                for k in 0..n {
                    let (bp, bq) = (b[(p, k)], b[(q, k)]);
                    b[(p, k)] = c * bp - s * bq;
                    b[(q, k)] = s * bp + c * bq;
                }
                b[(p, q)] = 0.0;
                b[(q, p)] = 0.0;
                rotate(&mut y, p, q, c, s);
            }
        }
        if !rotated {
            break;
        }
    }
    y
}

/// Columns `p`, `q` of `m` rotated: `(c m_p - s m_q, s m_p + c m_q)`.
fn rotate(m: &mut DMatrix<f64>, p: usize, q: usize, c: f64, s: f64) {
    for k in 0..m.nrows() {
        let (mp, mq) = (m[(k, p)], m[(k, q)]);
        m[(k, p)] = c * mp - s * mq;
        m[(k, q)] = s * mp + c * mq;
    }
}

/// Solves `a x = b` in place by Gaussian elimination with partial
/// pivoting; `a` is destroyed, `b` becomes `x`. No allocation (the step
/// of the beam and the rapier hook's coupled step of a free host).
///
/// # Errors
/// [`BeamError::Singular`] if a pivot is exactly zero or not finite.
pub fn solve_in_place(a: &mut DMatrix<f64>, b: &mut DVector<f64>) -> Result<(), BeamError> {
    let n = a.nrows();
    for c in 0..n {
        let mut p = c;
        let mut big = a[(c, c)].abs();
        for r in c + 1..n {
            let v = a[(r, c)].abs();
            if v > big {
                big = v;
                p = r;
            }
        }
        if big == 0.0 || !big.is_finite() {
            return Err(BeamError::Singular { what: "step iteration matrix" });
        }
        if p != c {
            a.swap_rows(p, c);
            b.swap_rows(p, c);
        }
        let inv = 1.0 / a[(c, c)];
        for r in c + 1..n {
            let f = a[(r, c)] * inv;
            if f != 0.0 {
                for k in c + 1..n {
                    a[(r, k)] -= f * a[(c, k)];
                }
                b[r] -= f * b[c];
            }
        }
    }
    for c in (0..n).rev() {
        let mut s = b[c];
        for k in c + 1..n {
            s -= a[(c, k)] * b[k];
        }
        b[c] = s / a[(c, c)];
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gaussian_elimination_solves_a_random_system() {
        let a = DMatrix::from_fn(6, 6, |i, j| ((i * 7 + j * 3) % 5) as f64 + if i == j { 4.0 } else { 0.0 });
        let x = DVector::from_fn(6, |i, _| i as f64 - 2.5);
        let mut b = &a * &x;
        let mut w = a.clone();
        solve_in_place(&mut w, &mut b).unwrap();
        assert!((b - x).amax() < 1e-12);
    }

    /// The reduced matrix of the 3-mode rotating basis (design `eta` 2.5)
    /// at its design speed, digit for digit: nalgebra 0.33's
    /// `SymmetricEigen` lists its first two eigenvalues swapped against
    /// their eigenvectors (dimforge/nalgebra#1109). Each returned pair must
    /// satisfy `K x = s M x` to round-off, and the
    /// eigenvectors of this nearly diagonal matrix are the unit vectors.
    #[test]
    fn nearly_diagonal_pencil_pairs_each_eigenvalue_with_its_vector() {
        let (d, e01, e02, e12) = (
            [1.5781459551966254e1, 6.063916501887109e2, 4.56380547624895e3],
            3.293072808558564e-13,
            -1.6500558348591723e-13,
            -7.272866100914529e-12,
        );
        let k = DMatrix::from_row_slice(3, 3, &[d[0], e01, e02, e01, d[1], e12, e02, e12, d[2]]);
        let raw = k.clone().symmetric_eigen();
        let raw_misfit = (0..3)
            .map(|j| {
                let y = raw.eigenvectors.column(j);
                let r: DVector<f64> = &k * y - y * raw.eigenvalues[j];
                r.norm()
            })
            .fold(0.0, f64::max);
        // Documents the upstream defect this function works around (if a
        // nalgebra update fixes it, this line is the one to drop).
        assert!(raw_misfit > 1.0, "nalgebra pairs this matrix correctly now: {raw_misfit:e}");
        let m = DMatrix::identity(3, 3);
        let (s, x) = sym_generalized(&k, &m).unwrap();
        // e_j misses by its off-diagonal column (< 1e-11 here); allow that
        // plus 8 n EPSILON ||K|| of rounding in the reduction.
        let off = (&k - DMatrix::from_diagonal(&k.diagonal())).norm();
        let tol = off + 8.0 * 3.0 * f64::EPSILON * k.norm();
        for j in 0..3 {
            assert!((s[j] - d[j]).abs() <= tol, "eigenvalue {j}: {} vs {}", s[j], d[j]);
            let r = &k * x.column(j) - &m * x.column(j) * s[j];
            assert!(r.norm() <= tol, "pair {j}: residual {:e}", r.norm());
            assert!((x[(j, j)].abs() - 1.0).abs() <= 1e-14, "vector {j} is not e_{j}: {}", x.column(j));
        }
    }

    #[test]
    fn generalized_eigen_of_diagonal_pencil() {
        let k = DMatrix::from_diagonal(&DVector::from_vec(vec![8.0, 2.0, 3.0]));
        let m = DMatrix::from_diagonal(&DVector::from_vec(vec![2.0, 1.0, 1.0]));
        let (s, x) = sym_generalized(&k, &m).unwrap();
        assert!((s[0] - 2.0).abs() < 1e-14 && (s[1] - 3.0).abs() < 1e-14 && (s[2] - 4.0).abs() < 1e-14);
        let mm = x.transpose() * &m * &x;
        assert!((mm - DMatrix::identity(3, 3)).amax() < 1e-14);
    }
}
