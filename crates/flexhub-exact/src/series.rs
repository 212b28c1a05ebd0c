//! The seed's Frobenius series about the clamp, in `f64`, with a running
//! error bound (seed eqs. 21-29).
//!
//! `phi = sum_k a_k xi^k` with, for `k >= 4` (MODEL.md's general form of
//! seed eq. 22),
//!
//! ```text
//! k(k-1)(k-2)(k-3) a_k = eta^2 eps (k-2)(k-3) a_{k-2}
//!                      - eta^2 alpha (k-3)^2 a_{k-3}
//!                      - (eta^2 (k-3)(k-4)/2 - s) a_{k-4}
//! ```
//!
//! The clamp keeps the two columns `psi_2` (`a_2 = 1`) and `psi_3`
//! (`a_3 = 1`); the free end gives the determinant of seed eq. (29).
//!
//! Alongside each coefficient the same recurrence is run on absolute
//! values (a majorant `abar_k >= |a_k|`), which bounds the rounding error
//! of every sum: the error of `a_k` is at most `gamma_k abar_k` with
//! `gamma_k` growing by a few `EPSILON` per term. The bound therefore
//! grows with the cancellation `sum |terms| / |sum|` that makes `f64`
//! fail past moderate `eta`.

use crate::Problem;

/// Largest number of series terms tried before giving up.
const MAX_TERMS: usize = 6000;

/// One evaluation of the frequency determinant with its error bound.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DetValue {
    /// Value of the determinant (the scaling is the method's own).
    pub value: f64,
    /// Bound on the absolute rounding error of `value`, same scaling.
    pub error: f64,
}

/// Values at `xi = 1` of one column: `[psi, psi', psi'', psi''']`, and
/// their error bounds.
#[derive(Debug, Clone, Copy)]
struct TipValues {
    value: [f64; 4],
    error: [f64; 4],
}

/// Sums one column of the series at `xi = 1` (seed eqs. 23-28).
///
/// `first` is 2 or 3: the index whose coefficient starts at one.
fn column(problem: &Problem, s: f64, first: usize) -> Option<TipValues> {
    let e2 = problem.eta * problem.eta;
    let eps_g = problem.epsilon();
    let alpha = problem.alpha;
    let mut a = [0.0_f64; 4]; // a_{k-4}..a_{k-1} ring, indexed by k % 4
    let mut abar = [0.0_f64; 4];
    a[first] = 1.0;
    abar[first] = 1.0;
    let mut sum = [0.0_f64; 4];
    let mut sum_abs = [0.0_f64; 4];
    // Terms k = 0..3: only a_first is non-zero.
    let k = first as f64;
    let w = [1.0, k, k * (k - 1.0), k * (k - 1.0) * (k - 2.0)];
    for d in 0..4 {
        sum[d] = w[d];
        sum_abs[d] = w[d].abs();
    }
    let mut small_run = 0;
    for k in 4..MAX_TERMS {
        let kf = k as f64;
        let c2 = e2 * eps_g * (kf - 2.0) * (kf - 3.0);
        let c3 = -e2 * alpha * (kf - 3.0) * (kf - 3.0);
        let c4 = -(e2 * (kf - 3.0) * (kf - 4.0) * 0.5 - s);
        let den = kf * (kf - 1.0) * (kf - 2.0) * (kf - 3.0);
        let ak = (c2 * a[(k - 2) % 4] + c3 * a[(k - 3) % 4] + c4 * a[(k - 4) % 4]) / den;
        let abk =
            (c2.abs() * abar[(k - 2) % 4] + c3.abs() * abar[(k - 3) % 4] + c4.abs() * abar[(k - 4) % 4])
                / den;
        a[k % 4] = ak;
        abar[k % 4] = abk;
        let w = [1.0, kf, kf * (kf - 1.0), kf * (kf - 1.0) * (kf - 2.0)];
        for d in 0..4 {
            sum[d] += w[d] * ak;
            sum_abs[d] += w[d] * abk;
        }
        // Converged once four consecutive majorant terms are negligible
        // against the majorant sums (the recurrence reaches back four).
        if w[3] * abk <= 1e-18 * sum_abs[3] && abk <= 1e-18 * sum_abs[0] {
            small_run += 1;
            if small_run >= 4 {
                // Each coefficient costs about six roundings of u = EPSILON/2,
                // and errors of earlier coefficients are carried by the
                // majorant: |error a_k| <= 3 k EPSILON abar_k.
                let gamma = 3.0 * (k as f64) * f64::EPSILON;
                let mut error = [0.0; 4];
                for d in 0..4 {
                    error[d] = gamma * sum_abs[d];
                }
                return Some(TipValues { value: sum, error });
            }
        } else {
            small_run = 0;
        }
        if !abk.is_finite() {
            return None;
        }
    }
    None
}

/// The frequency determinant of seed eq. (29) from the series, with its
/// error bound; `None` when the series overflows or does not converge
/// within its term limit.
///
/// ```text
/// D(s) = psi_2''(1) B[psi_3] - psi_3''(1) B[psi_2],
/// B[psi] = psi'''(1) - mu (1 + alpha) eta^2 psi'(1) + mu s psi(1)
/// ```
#[must_use]
pub fn determinant(problem: &Problem, s: f64) -> Option<DetValue> {
    let p2 = column(problem, s, 2)?;
    let p3 = column(problem, s, 3)?;
    let ct = problem.mu * (1.0 + problem.alpha) * problem.eta * problem.eta;
    let ms = problem.mu * s;
    let b = |t: &TipValues| t.value[3] - ct * t.value[1] + ms * t.value[0];
    let b_err = |t: &TipValues| {
        t.error[3]
            + ct.abs() * t.error[1]
            + ms.abs() * t.error[0]
            + 4.0 * f64::EPSILON * (t.value[3].abs() + (ct * t.value[1]).abs() + (ms * t.value[0]).abs())
    };
    let (b2, b3) = (b(&p2), b(&p3));
    let (e2, e3) = (b_err(&p2), b_err(&p3));
    let (a2, a3) = (p2.value[2], p3.value[2]);
    let value = a2 * b3 - a3 * b2;
    let error = p2.error[2] * b3.abs()
        + a2.abs() * e3
        + p3.error[2] * b2.abs()
        + a3.abs() * e2
        + 2.0 * f64::EPSILON * ((a2 * b3).abs() + (a3 * b2).abs());
    if value.is_finite() && error.is_finite() {
        Some(DetValue { value, error })
    } else {
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Plane;

    #[test]
    fn classical_root_is_a_sign_change_within_the_bound() {
        // eta = 0, mu = 0: 1 + cos(b) cosh(b) = 0 at b = 1.8751040687119611.
        let p = Problem::new(Plane::OutOfPlane, 0.0, 0.0, 0.0).unwrap();
        let s = 1.875_104_068_711_961_1_f64.powi(4);
        let at = determinant(&p, s).unwrap();
        let lo = determinant(&p, s * (1.0 - 1e-9)).unwrap();
        let hi = determinant(&p, s * (1.0 + 1e-9)).unwrap();
        assert_ne!(lo.value.signum(), hi.value.signum());
        // |D(s*)| is within the bound plus the slope times the rounding of s*.
        let slope = (hi.value - lo.value) / (2e-9 * s);
        assert!(at.value.abs() <= at.error + slope.abs() * 4.0 * f64::EPSILON * s);
    }

    #[test]
    fn bound_detects_the_loss_of_digits_with_eta() {
        // About 0.52 eta digits are lost: at eta = 2 the bound leaves more
        // than 11 digits, at eta = 40 (about 21 digits lost) fewer than 3.
        let lo = Problem::new(Plane::OutOfPlane, 2.0, 0.0, 0.0).unwrap();
        let hi = Problem::new(Plane::OutOfPlane, 40.0, 0.0, 0.0).unwrap();
        let dl = determinant(&lo, 20.0).unwrap();
        let dh = determinant(&hi, 1700.0).unwrap();
        assert!(dl.error / dl.value.abs() < 1e-11, "{dl:?}");
        assert!(dh.error / dh.value.abs() > 1e-3, "{dh:?}");
    }
}
