//! The stable evaluation of the frequency determinant: the compound
//! (exterior-square) system of the two clamp solutions, integrated by
//! Frobenius expansions re-centred step by step.
//!
//! Write the mode equation (seed eq. 20, in terms of the shared eigenvalue
//! `s`) as `y' = A(xi) y` with `y = (phi, phi', phi'', phi''')` and
//!
//! ```text
//! phi'''' = s phi + c1(xi) phi' + c2(xi) phi'',
//! c1 = -eta^2 (alpha + xi),   c2 = eta^2 g(xi)   (so c2' = c1).
//! ```
//!
//! For two solutions `a`, `b` the minors `m_ij = a_i b_j - a_j b_i`
//! (`i < j`, order `01, 02, 03, 12, 13, 23`) obey the linear system
//!
//! ```text
//! m01' = m02                 m12' = m13
//! m02' = m12 + m03           m13' = m23 - s m01 + c2 m12
//! m03' = m13 + c1 m01 + c2 m02
//! m23' = -s m02 - c1 m12
//! ```
//!
//! The clamp solutions `psi_2`, `psi_3` start at `m23 = 1`, all others 0,
//! and the free-end determinant of seed eq. (29) is the linear form
//!
//! ```text
//! D = m23 + mu (1 + alpha) eta^2 m12 - mu s m02   at xi = 1.
//! ```
//!
//! Why this is stable: the minors are the Pluecker coordinates of the
//! 2-plane spanned by the clamp solutions. Forward integration attracts
//! that plane to the span of the fastest-growing solution and the neutral
//! (oscillatory) pair; the error in the neutral direction, which carries the
//! frequency information, is only accumulated rounding (it neither grows
//! nor decays), and contamination by the decaying solution dies out. The
//! vector is rescaled to unit max-norm after every step (a positive factor,
//! so the sign of `D` and its continuity in `s` are kept).
//!
//! Each step expands the minors in a Taylor (Frobenius) series about the
//! step's start; the coefficients of `A` are polynomials of degree <= 2, so
//! the recurrence is short and exact. Step lengths keep `rho h <= 3`, where
//! `rho` bounds the growth rate of the minors (twice the bound of
//! `root_bound` on the characteristic roots), so no step cancels more than a few bits.

use crate::series::DetValue;
use crate::Problem;

/// Target for `rho * h` on each step of the compound system.
const RHO_H: f64 = 3.0;
/// Taylor terms allowed per step before giving up (never reached for
/// `rho h <= 3`: about 30 terms reach 1e-18).
const MAX_TAYLOR: usize = 120;

/// Local polynomial coefficients of `c1` and `c2` about `x0`.
#[derive(Debug, Clone, Copy)]
pub(crate) struct LocalCoefficients {
    /// `c1(x0 + t) = c1[0] + c1[1] t`.
    pub c1: [f64; 2],
    /// `c2(x0 + t) = c2[0] + c2[1] t + c2[2] t^2`.
    pub c2: [f64; 3],
}

impl LocalCoefficients {
    pub(crate) fn at(problem: &Problem, x0: f64) -> Self {
        let e2 = problem.eta * problem.eta;
        let slope = -e2 * (problem.alpha + x0);
        Self { c1: [slope, -e2], c2: [e2 * problem.g(x0), slope, -0.5 * e2] }
    }
}

/// Upper bound on the modulus of the characteristic roots of `A(xi)` over
/// the beam: every root of `lambda^4 = c2 lambda^2 + c1 lambda + s` has
/// `|lambda| <= sqrt(c2) + |c1|^(1/3) + s^(1/4)` (if `x` exceeds that sum
/// then `x^4 > x^2 (c2 + |c1|^(2/3) + s^(1/2)) >= c2 x^2 + |c1| x + s`).
pub(crate) fn root_bound(problem: &Problem, s: f64) -> f64 {
    let e2 = problem.eta * problem.eta;
    let c2_max = e2 * problem.epsilon();
    let c1_max = e2 * (problem.alpha + 1.0);
    c2_max.sqrt() + c1_max.cbrt() + s.abs().sqrt().sqrt()
}

/// Number of equal steps for a system whose solutions grow at most like
/// `exp(rate xi)`, keeping `rate h <= rho_h`.
pub(crate) fn step_count(rate: f64, rho_h: f64) -> usize {
    ((rate / rho_h).ceil() as usize).clamp(4, 1 << 22)
}

/// The arithmetic the compound system runs in: `f64`, or double-double
/// ([`twofloat::TwoFloat`], about 106 bits) for the ill-conditioned corner
/// of the range (see [`determinant_dd`]).
pub trait Real:
    Copy
    + std::ops::Add<Output = Self>
    + std::ops::Sub<Output = Self>
    + std::ops::Mul<Output = Self>
    + std::ops::Div<Output = Self>
    + std::ops::Neg<Output = Self>
    + PartialOrd
{
    /// Unit roundoff of the type, for error estimates.
    const EPS: f64;
    /// Conversion from `f64` (exact).
    fn of(x: f64) -> Self;
    /// Absolute value.
    fn abs(self) -> Self;
    /// Nearest `f64`.
    fn to_f64(self) -> f64;
}

impl Real for f64 {
    const EPS: f64 = f64::EPSILON;
    fn of(x: f64) -> Self {
        x
    }
    fn abs(self) -> Self {
        f64::abs(self)
    }
    fn to_f64(self) -> f64 {
        self
    }
}

impl Real for twofloat::TwoFloat {
    // TwoFloat's documented accuracy is about 2^-104 per operation.
    const EPS: f64 = 1.0e-31;
    fn of(x: f64) -> Self {
        twofloat::TwoFloat::from(x)
    }
    fn abs(self) -> Self {
        twofloat::TwoFloat::abs(&self)
    }
    fn to_f64(self) -> f64 {
        self.hi() + self.lo()
    }
}

fn max_abs<R: Real>(v: &[R; 6]) -> f64 {
    v.iter().fold(0.0_f64, |acc, x| acc.max(x.abs().to_f64()))
}

/// Advances the minors `m` (order 01, 02, 03, 12, 13, 23) from `x0` by `h`.
///
/// Works on scaled Taylor coefficients `n_k = m_k h^k`, whose sum is the
/// value at `x0 + h`; the recurrence reaches back two terms, kept in a
/// ring of three. Returns `false` if the series failed to converge.
fn step<R: Real>(m: &mut [R; 6], s: R, lc: &LocalCoefficients, h: f64) -> bool {
    let (c1, c2) = (lc.c1, lc.c2);
    // Coefficients pre-multiplied by the powers of h they meet.
    let (a0, a1) = (R::of(c1[0]), R::of(c1[1] * h));
    let (b0, b1, b2) = (R::of(c2[0]), R::of(c2[1] * h), R::of(c2[2] * h * h));
    let zero = [R::of(0.0); 6];
    let mut ring = [*m, zero, zero];
    let mut total = *m;
    let scale = max_abs(m);
    let mut quiet = 0;
    // Terms below this fraction of the sum are negligible in R.
    let negligible = (R::EPS * 1e-2).max(1e-36);
    for k in 0..MAX_TAYLOR * 2 {
        let n = ring[k % 3];
        let p = ring[(k + 2) % 3]; // n_{k-1} (zero for k = 0)
        let q = ring[(k + 1) % 3]; // n_{k-2} (zero for k < 2)
        let c1m01 = a0 * n[0] + a1 * p[0];
        let c1m12 = a0 * n[3] + a1 * p[3];
        let c2m02 = b0 * n[1] + b1 * p[1] + b2 * q[1];
        let c2m12 = b0 * n[3] + b1 * p[3] + b2 * q[3];
        let f = R::of(h / (k as f64 + 1.0));
        let next = [
            f * n[1],
            f * (n[3] + n[2]),
            f * (n[4] + c1m01 + c2m02),
            f * n[4],
            f * (n[5] - s * n[0] + c2m12),
            f * (-(s * n[1]) - c1m12),
        ];
        for i in 0..6 {
            total[i] = total[i] + next[i];
        }
        let big = max_abs(&next);
        ring[(k + 1) % 3] = next;
        let tot = max_abs(&total).max(scale);
        if !tot.is_finite() {
            return false;
        }
        if big <= negligible * tot {
            quiet += 1;
            if quiet >= 3 {
                *m = total;
                return true;
            }
        } else {
            quiet = 0;
        }
    }
    false
}

/// The frequency determinant by the stepped compound system.
///
/// `value` carries the method's own positive scaling; `error` is an
/// estimate (not a bound) of the accumulated rounding, `steps * 8 EPSILON`
/// times the size of the terms of the final linear form. Returns `None`
/// if a local series fails to converge (it does not, in the validated
/// range).
#[must_use]
pub fn determinant(problem: &Problem, s: f64) -> Option<DetValue> {
    determinant_in(problem, s, RHO_H)
}

/// [`determinant`] with an explicit step target `rho h` (for convergence tests).
#[must_use]
pub fn determinant_with(problem: &Problem, s: f64, rho_h: f64) -> Option<DetValue> {
    determinant_in(problem, s, rho_h)
}

/// [`determinant`] in double-double arithmetic, with `s = w^2 + eta^2`
/// formed in double-double from the in-plane frequency `w`.
///
/// Used where the free-end linear form cancels: with a heavy tip mass the
/// terms `mu (1 + alpha) eta^2 m12` and `mu s m02` are each up to
/// `1e8` times `D`, and the in-plane frequency `w^2 = s - eta^2` is a small
/// difference of large numbers. Rounding the minors in `f64` then costs
/// more digits than the problem's own sensitivity (the coefficients are
/// still `f64`: that perturbs the beam itself by 1e-16 relative, which
/// moves `s` by about `1e-16 s`, harmless against the 1e-10 target).
#[must_use]
pub fn determinant_dd(problem: &Problem, w: f64) -> Option<DetValue> {
    use twofloat::TwoFloat;
    let s = TwoFloat::from(w) * TwoFloat::from(w) + TwoFloat::from(problem.eta) * TwoFloat::from(problem.eta);
    determinant_in(problem, s, RHO_H)
}

fn determinant_in<R: Real>(problem: &Problem, s: R, rho_h: f64) -> Option<DetValue> {
    let s64 = s.to_f64();
    let rate = 2.0 * root_bound(problem, s64);
    let steps = step_count(rate, rho_h);
    let h = 1.0 / steps as f64;
    let mut m = [R::of(0.0); 6];
    m[5] = R::of(1.0);
    for i in 0..steps {
        let x0 = i as f64 * h;
        let lc = LocalCoefficients::at(problem, x0);
        if !step(&mut m, s, &lc, h) {
            return None;
        }
        let norm = max_abs(&m);
        if !(norm > 0.0 && norm.is_finite()) {
            return None;
        }
        let inv = R::of(1.0) / R::of(norm);
        for v in &mut m {
            *v = *v * inv;
        }
    }
    let ct = R::of(problem.mu * (1.0 + problem.alpha)) * R::of(problem.eta) * R::of(problem.eta);
    let ms = R::of(problem.mu) * s;
    let terms = [m[5], ct * m[3], -(ms * m[1])];
    let value = (terms[0] + terms[1] + terms[2]).to_f64();
    let size = terms.iter().map(|t| t.abs().to_f64()).sum::<f64>();
    let error = 8.0 * steps as f64 * R::EPS * size;
    Some(DetValue { value, error })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Plane;

    #[test]
    fn agrees_in_sign_with_the_series_where_the_series_is_accurate() {
        let p = Problem::new(Plane::OutOfPlane, 3.0, 0.5, 0.3).unwrap();
        for &s in &[5.0, 40.0, 300.0, 2000.0, 9000.0] {
            let a = crate::series::determinant(&p, s).unwrap();
            let b = determinant(&p, s).unwrap();
            assert_eq!(a.value.signum(), b.value.signum(), "s = {s}");
        }
    }
}
