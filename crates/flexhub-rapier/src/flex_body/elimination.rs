//! The coupled steps' `2n x 2n` elimination of (F2), factored once and
//! solved for several right-hand sides (the trial's and its rate
//! derivative's, [`super::free_coupling`]).
//!
//! The arithmetic is [`flexhub_beam::solve_in_place`]'s, operation for
//! operation (the same pivots, products and differences in the same
//! order, so the same bits: the test below compares them), on the
//! column-major slice without index checks and with the multipliers and
//! row exchanges kept for [`solve`].

use flexhub_beam::BeamError;

/// Factors the column-major `n x n` matrix `a` in place by Gaussian
/// elimination with partial pivoting: `U` on and above the diagonal, the
/// multipliers below it, the pivot row of column `c` in `pivots[c]`.
///
/// # Errors
/// [`BeamError::Singular`] if a pivot is exactly zero or not finite.
pub(super) fn factor(a: &mut [f64], pivots: &mut [usize]) -> Result<(), BeamError> {
    // (an order known at compile time, 2n for up to 8 modes, lets the
    // compiler unroll the short loops and drop their index checks)
    match pivots.len() {
        2 => factor_of(a, pivots, 2),
        4 => factor_of(a, pivots, 4),
        6 => factor_of(a, pivots, 6),
        8 => factor_of(a, pivots, 8),
        10 => factor_of(a, pivots, 10),
        12 => factor_of(a, pivots, 12),
        14 => factor_of(a, pivots, 14),
        16 => factor_of(a, pivots, 16),
        n => factor_of(a, pivots, n),
    }
}

/// [`factor`] of order `n` (inlined where `n` is a constant).
#[inline(always)]
fn factor_of(a: &mut [f64], pivots: &mut [usize], n: usize) -> Result<(), BeamError> {
    assert!(a.len() == n * n && pivots.len() == n, "a square matrix of the pivots' order");
    for c in 0..n {
        let d = c * n;
        let (mut p, mut big) = (c, a[d + c].abs());
        for r in c + 1..n {
            let v = a[d + r].abs();
            if v > big {
                big = v;
                p = r;
            }
        }
        if big == 0.0 || !big.is_finite() {
            return Err(BeamError::Singular { what: "step iteration matrix" });
        }
        pivots[c] = p;
        if p != c {
            // (the columns right of the multipliers: those stay with
            // their rows' elimination step, as `solve` applies them)
            for k in c..n {
                a.swap(k * n + p, k * n + c);
            }
        }
        let inv = 1.0 / a[d + c];
        for f in &mut a[d + c + 1..d + n] {
            *f *= inv;
        }
        // Column by column (each entry takes the same one update `a_rk -=
        // f_r a_ck` as row by row, so the same bits; a zero multiplier
        // leaves its row as it is, as in `solve_in_place`), the rows
        // contiguous: the compiler vectorizes the updates.
        let (left, right) = a.split_at_mut((c + 1) * n);
        let multipliers = &left[d + c + 1..d + n];
        let dense = multipliers.iter().all(|f| *f != 0.0);
        for col in right.chunks_exact_mut(n) {
            let x = col[c];
            let rows = &mut col[c + 1..];
            if dense {
                for (y, f) in rows.iter_mut().zip(multipliers) {
                    *y -= f * x;
                }
            } else {
                for (y, f) in rows.iter_mut().zip(multipliers) {
                    if *f != 0.0 {
                        *y -= f * x;
                    }
                }
            }
        }
    }
    Ok(())
}

/// Solves `A x = b` in place with the factors of [`factor`].
pub(super) fn solve(a: &[f64], pivots: &[usize], b: &mut [f64]) {
    match pivots.len() {
        2 => solve_of(a, pivots, b, 2),
        4 => solve_of(a, pivots, b, 4),
        6 => solve_of(a, pivots, b, 6),
        8 => solve_of(a, pivots, b, 8),
        10 => solve_of(a, pivots, b, 10),
        12 => solve_of(a, pivots, b, 12),
        14 => solve_of(a, pivots, b, 14),
        16 => solve_of(a, pivots, b, 16),
        n => solve_of(a, pivots, b, n),
    }
}

/// [`solve`] of order `n` (inlined where `n` is a constant).
#[inline(always)]
fn solve_of(a: &[f64], pivots: &[usize], b: &mut [f64], n: usize) {
    assert!(
        a.len() == n * n && pivots.len() == n && b.len() == n,
        "factors and a right-hand side of order n"
    );
    for c in 0..n {
        b.swap(pivots[c], c);
        let x = b[c];
        for r in c + 1..n {
            let f = a[c * n + r];
            if f != 0.0 {
                b[r] -= f * x;
            }
        }
    }
    for c in (0..n).rev() {
        let mut s = b[c];
        for k in c + 1..n {
            s -= a[k * n + c] * b[k];
        }
        b[c] = s / a[c * n + c];
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{DMatrix, DVector};

    /// The same bits as `flexhub_beam::solve_in_place` (pivoting, zero
    /// multipliers, two right-hand sides of one factorisation), and the
    /// same refusal of a singular matrix.
    #[test]
    fn factor_and_solve_match_solve_in_place_bit_for_bit() {
        let mut seed = 0x9e37_79b9_7f4a_7c15_u64;
        let mut next = || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        for n in [1, 2, 5, 8, 12] {
            for trial in 0..20 {
                let mut a = DMatrix::from_fn(n, n, |_, _| next());
                if trial % 3 == 0 && n > 2 {
                    a[(1, 0)] = 0.0; // a zero multiplier
                }
                let rhs = [DVector::from_fn(n, |_, _| next()), DVector::from_fn(n, |_, _| next())];
                let (mut lu, mut pivots) = (a.clone(), vec![0; n]);
                factor(lu.as_mut_slice(), &mut pivots).unwrap();
                for b in &rhs {
                    let (mut w, mut expected) = (a.clone(), b.clone());
                    flexhub_beam::solve_in_place(&mut w, &mut expected).unwrap();
                    let mut x = b.clone();
                    solve(lu.as_slice(), &pivots, x.as_mut_slice());
                    for (x, e) in x.iter().zip(expected.iter()) {
                        assert_eq!(x.to_bits(), e.to_bits(), "n = {n}");
                    }
                }
            }
        }
        let mut singular = DMatrix::from_row_slice(2, 2, &[1.0, 2.0, 2.0, 4.0]);
        assert!(factor(singular.as_mut_slice(), &mut [0, 0]).is_err());
    }
}
