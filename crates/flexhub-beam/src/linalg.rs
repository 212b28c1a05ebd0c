//! Small dense linear algebra used by the step and the eigen-analysis.

use crate::BeamError;
use nalgebra::{DMatrix, DVector};

/// Eigenvalues (ascending) and mass-normalised eigenvectors (columns) of
/// the symmetric-definite pencil `K x = s M x`, by Cholesky reduction
/// `L^{-1} K L^{-T}` and the symmetric QR algorithm.
///
/// # Errors
/// [`BeamError::Singular`] if `M` is not positive definite.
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
    let eig = a.symmetric_eigen();
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&i, &j| eig.eigenvalues[i].total_cmp(&eig.eigenvalues[j]));
    let vals: Vec<f64> = order.iter().map(|&i| eig.eigenvalues[i]).collect();
    let mut y = DMatrix::zeros(n, n);
    for (c, &i) in order.iter().enumerate() {
        y.set_column(c, &eig.eigenvectors.column(i));
    }
    // x = L^{-T} y
    let x =
        l.transpose().solve_upper_triangular(&y).ok_or(BeamError::Singular { what: "modal mass matrix" })?;
    Ok((vals, x))
}

/// Solves `a x = b` in place by Gaussian elimination with partial
/// pivoting; `a` is destroyed, `b` becomes `x`. No allocation.
///
/// # Errors
/// [`BeamError::Singular`] if a pivot is exactly zero or not finite.
pub(crate) fn solve_in_place(a: &mut DMatrix<f64>, b: &mut DVector<f64>) -> Result<(), BeamError> {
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
