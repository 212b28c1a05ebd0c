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
//! so the sign of `D` and its continuity in `s` are kept), and the returned
//! `D` is divided by the 2-norm of the other five minors (positive again),
//! which keeps it a smooth function of `s` for root finding.
//!
//! Each step expands the minors in a Taylor (Frobenius) series about the
//! step's start; the coefficients of `A` are polynomials of degree <= 2, so
//! the recurrence is short and exact. Step lengths keep `rho h <= 16`, where
//! `rho` is twice the bound of `root_bound` on the characteristic roots,
//! hence a bound on the eigenvalues of the local compound generator (sums
//! of two roots). The sums are run to the unit roundoff of their size. A longer step
//! costs fewer terms per unit length but lets the terms outgrow the sum
//! (rounding); the bound is pessimistic (the real growth is about half of
//! it). Over the arbitrary-precision table (`tests/arbitrary_precision.rs`)
//! the compound roots' worst relative error is 5.7e-16 at `rho h = 8` and
//! 7.9e-16 at `rho h = 12` (session 11; 6.5e-16 at 16, 5.8e-16 at 20), so
//! the longer step costs no accuracy, and 12-16 % fewer instructions at
//! eta = 10-20 (23 % at eta = 1000; the crate README's speed section).
//! Session 12 went to `rho h = 16` (about 8 % fewer instructions at
//! eta = 20) and ended each series at the first term below the unit
//! roundoff of the sum: the compound roots' worst relative error over the
//! table (each row's mode `k` solved by `frequencies(p, k)`) is 1.2e-15,
//! against 9.4e-16 measured the same way before. `m01` is now sampled at
//! the quarters of each step instead of the thirds: for the
//! conjugate-point count ([`eigenvalue_count`]) the samples must stay
//! `SAMPLE_SPACING = 4 / rho` apart, while the zeros
//! of `m01` lie about `pi / k >= 2 pi / rho` apart (`k <= s^(1/4) <= rho /
//! 2` the local wavenumber; the clamped-clamped spacing), a margin of 1.5.
//! A step no longer than `4 / rho` needs no inner sample (the section
//! sweeps' short steps between stations).

use crate::series::DetValue;
use crate::Problem;

/// Target for `rho * h` on each step of the compound system (the section
/// solver's too): [`INNER`] + 1 sample spacings.
pub(crate) const RHO_H: f64 = SAMPLE_SPACING * (INNER as f64 + 1.0);
/// Largest `rho * dx` between two samples of `m01` for the conjugate-point
/// count (module docs).
pub(crate) const SAMPLE_SPACING: f64 = 4.0;
/// Inner samples of `m01` in a step of the full length [`RHO_H`], at the
/// quarters of the step.
pub(crate) const INNER: usize = 3;
/// Taylor terms allowed per step before giving up (never reached for
/// `rho h <= 16`: a step that reached it would fail its evaluation, which
/// no test does).
const MAX_TAYLOR: usize = 120;

/// `2^256` and `2^-256` (exact): the range the short-step sweeps keep
/// their minors in ([`ConjugatePoints::after_short_step`]).
const POW2_256: f64 = 1.157_920_892_373_162e77;
const POW2_M256: f64 = 1.0 / POW2_256;

/// Most Taylor terms any step may sum (the uniform and the section sweeps).
pub(crate) const MAX_TERMS: usize = 2 * MAX_TAYLOR;

/// `RECIPROCALS[k] = 1 / (k + 1)`, the factor of the Taylor recurrences'
/// term `k` (a table, so that no term divides).
pub(crate) const RECIPROCALS: [f64; MAX_TERMS] = {
    let mut r = [0.0; MAX_TERMS];
    let mut k = 0;
    while k < MAX_TERMS {
        r[k] = 1.0 / (k as f64 + 1.0);
        k += 1;
    }
    r
};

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

pub(crate) fn max_abs<R: Real, const N: usize>(v: &[R; N]) -> f64 {
    v.iter().fold(0.0_f64, |acc, x| acc.max(x.abs().to_f64()))
}

/// The partial sums of one step's Taylor series of the minors (scaled
/// terms `n_k = m_k h^k`, so the sum is the value at the step's end), the
/// first minor `m01` also summed at the `K` inner points `j / (K + 1)` of
/// the step (for the conjugate-point count), and the stopping rule: the first term
/// whose 1-norm is below the unit roundoff `EPS / 2` of the sum's
/// max-norm. The terms fall factorially by then (each at most about
/// `rho h / k < 1/2` of the one before), so the tail is below that term:
/// no more than the rounding of one addition to the sum, which every
/// term's addition costs anyway. (Session 12; until then two terms in a
/// row below `1e-2 EPS`, one to three more terms per step; the roots
/// moved by an ulp or two, the crate README's speed section.) A term of
/// all five or six minors small by accident, before the factorial decay,
/// would end a step early; no test meets one.
pub(crate) struct TaylorSum<R: Real, const N: usize, const K: usize> {
    /// The partial sum.
    pub total: [R; N],
    sub: [R; K],
    pw: [R; K],
    scale: f64,
    // max |total|, refreshed only when the terms come near the threshold
    // (until then a stale, smaller value only makes the test stricter).
    tot: f64,
    // 1e3 negligible tot: terms above it are far from settling.
    near: f64,
    negligible: f64,
}

impl<R: Real, const N: usize, const K: usize> TaylorSum<R, N, K> {
    /// Starts the sums at the step's initial value.
    pub(crate) fn new(start: &[R; N]) -> Self {
        let scale = max_abs(start);
        // Terms below this fraction of the sum are negligible in R (its
        // unit roundoff).
        let negligible = (R::EPS * 0.5).max(1e-36);
        Self {
            total: *start,
            sub: [start[0]; K],
            pw: [R::of(1.0); K],
            scale,
            tot: scale,
            near: 1e3 * negligible * scale,
            negligible,
        }
    }

    /// Adds the next term: `Some(true)` once the sum has settled,
    /// `Some(false)` if it is no longer finite, `None` to go on.
    #[allow(clippy::needless_range_loop)] // componentwise sums, as written in the step
    #[inline(always)] // once per Taylor term, in the sweeps' innermost loops
    pub(crate) fn add(&mut self, next: &[R; N]) -> Option<bool> {
        let tau: [R; K] = std::array::from_fn(|j| R::of((j + 1) as f64 / (K + 1) as f64));
        for i in 0..N {
            self.total[i] = self.total[i] + next[i];
        }
        for i in 0..K {
            self.pw[i] = self.pw[i] * tau[i];
            self.sub[i] = self.sub[i] + self.pw[i] * next[0];
        }
        // The term's 1-norm (at least its max-norm, so the test is only
        // stricter; and a NaN or infinite component shows in it).
        let big = next.iter().fold(0.0_f64, |acc, x| acc + x.abs().to_f64());
        if big > self.near {
            if !big.is_finite() {
                return Some(false);
            }
            return None;
        }
        self.tot = max_abs(&self.total).max(self.scale);
        self.near = 1e3 * self.negligible * self.tot;
        if big <= self.negligible * self.tot {
            return Some(self.tot.is_finite());
        }
        None
    }

    /// `m01` at the step's inner points `j / (K + 1)`.
    pub(crate) fn inner(&self) -> [f64; K] {
        self.sub.map(R::to_f64)
    }
}

/// Advances the minors `m` (order 01, 02, 03, 12, 13, 23) from `x0` by `h`.
///
/// Works on scaled Taylor coefficients `n_k = m_k h^k`, whose sum is the
/// value at `x0 + h`; the recurrence reaches back two terms, kept in a
/// ring of three. Returns `false` if the series failed to converge.
///
/// `inner` receives `m01` at the quarters of the step (same scaling as
/// the input), for the conjugate-point count of [`eigenvalue_count`].
fn step<R: Real>(m: &mut [R; 6], s: R, lc: &LocalCoefficients, h: f64, inner: &mut [f64; INNER]) -> bool {
    let (c1, c2) = (lc.c1, lc.c2);
    // Coefficients pre-multiplied by the powers of h they meet.
    let (a0, a1) = (R::of(c1[0]), R::of(c1[1] * h));
    let (b0, b1, b2) = (R::of(c2[0]), R::of(c2[1] * h), R::of(c2[2] * h * h));
    let zero = R::of(0.0);
    // n = n_k; the recurrence reads back only (m01, m02, m12) of n_{k-1}
    // and (m02, m12) of n_{k-2}, kept in pairs: c1 meets (m01, m12) and c2
    // meets (m02, m12), written so that the compiler pairs them in vector
    // registers.
    let mut n = *m;
    let (mut p03, mut p13, mut q13) = ([zero; 2], [zero; 2], [zero; 2]);
    let mut sum = TaylorSum::new(m);
    for &reciprocal in &RECIPROCALS {
        // The factors and the older terms' share first, so that the chain
        // from n_k to n_{k+1} is one product and two sums.
        let f = R::of(h * reciprocal);
        let (fa0, fb0, fs) = (f * a0, f * b0, f * s);
        let old: [R; 2] = std::array::from_fn(|i| f * (a1 * p03[i]));
        let old2: [R; 2] = std::array::from_fn(|i| f * (b1 * p13[i] + b2 * q13[i]));
        let (n03, n13) = ([n[0], n[3]], [n[1], n[3]]);
        let c1: [R; 2] = std::array::from_fn(|i| fa0 * n03[i]);
        let c2: [R; 2] = std::array::from_fn(|i| fb0 * n13[i] + old2[i]);
        let next = [
            f * n[1],
            f * n[3] + f * n[2],
            (f * n[4] + (c1[0] + old[0])) + c2[0],
            f * n[4],
            (f * n[5] - fs * n[0]) + c2[1],
            -((fs * n[1] + c1[1]) + old[1]),
        ];
        q13 = p13;
        (p03, p13) = (n03, n13);
        n = next;
        match sum.add(&next) {
            Some(true) => {
                *m = sum.total;
                *inner = sum.inner();
                return true;
            }
            Some(false) => return false,
            None => {}
        }
    }
    false
}

/// The frequency determinant by the stepped compound system.
///
/// `value` carries the method's own positive scaling; `error` is an
/// estimate (not a bound) of the accumulated rounding, `8 EPSILON` per
/// integration length `3 / rho` times the size of the terms of the final
/// linear form. Returns `None`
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

/// One evaluation of the compound system at `s`: the determinant and the
/// eigenvalue count (see [`eigenvalue_count`]).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Evaluation {
    /// The frequency determinant with its error estimate.
    pub det: DetValue,
    /// Number of eigenvalues below `s`, when every sign it needs is resolved.
    pub count: Option<usize>,
}

fn determinant_in<R: Real>(problem: &Problem, s: R, rho_h: f64) -> Option<DetValue> {
    evaluate(problem, s, rho_h).map(|e| e.det)
}

/// Integrates the compound system at `s`; returns the determinant and the
/// eigenvalue count of [`eigenvalue_count`].
fn evaluate<R: Real>(problem: &Problem, s: R, rho_h: f64) -> Option<Evaluation> {
    let s64 = s.to_f64();
    let rate = 2.0 * root_bound(problem, s64);
    let steps = step_count(rate, rho_h);
    let h = 1.0 / steps as f64;
    let mut m = [R::of(0.0); 6];
    m[5] = R::of(1.0);
    let mut conjugate = ConjugatePoints::new();
    for i in 0..steps {
        let x0 = i as f64 * h;
        let lc = LocalCoefficients::at(problem, x0);
        let mut inner = [0.0; INNER];
        if !step(&mut m, s, &lc, h, &mut inner) {
            return None;
        }
        conjugate.after_step(&mut m, inner)?;
    }
    let ct = R::of(problem.mu * (1.0 + problem.alpha)) * R::of(problem.eta) * R::of(problem.eta);
    let ms = R::of(problem.mu) * s;
    // Calibrated per length of a `rho h = 3` step (the step of the original
    // calibration), not per actual step: longer steps sum longer series.
    conjugate.finish(&m, &[m[5], ct * m[3], -(ms * m[1])], step_count(rate, 3.0) as f64)
}

/// What a sweep of the compound system carries from step to step besides
/// the minors: the clamp's conjugate points, counted as the sign changes
/// of `m01 = det [[a, b], [a', b']]` at the step points (near the clamp
/// `m01 = xi^4 > 0`). Shared by the uniform and the section sweeps, whose
/// minors are `[m01, m02, ..., last]` (`N` = 6 and 5).
pub(crate) struct ConjugatePoints {
    count: usize,
    last: f64,
}

impl ConjugatePoints {
    pub(crate) fn new() -> Self {
        Self { count: 0, last: 1.0 }
    }

    /// After one step: rescales the minors by their max-norm (`None` when
    /// it is zero or not finite) and counts the sign changes of `m01` at
    /// the step's inner points (`inner`, in order) and its end.
    pub(crate) fn after_step<R: Real, const N: usize, const K: usize>(
        &mut self,
        m: &mut [R; N],
        inner: [f64; K],
    ) -> Option<()> {
        let norm = max_abs(m);
        if !(norm > 0.0 && norm.is_finite()) {
            return None;
        }
        let inv = R::of(1.0) / R::of(norm);
        for v in m.iter_mut() {
            *v = *v * inv;
        }
        self.count_signs(inner.into_iter().chain([m[0].to_f64()]));
        Some(())
    }

    /// [`ConjugatePoints::after_step`] for sweeps of many short steps (the
    /// section tables'): the minors are rescaled only when their max-norm
    /// leaves `[2^-256, 2^256]`, and then by a power of two (exact), so a
    /// step costs no division and adds no rounding. Every later use of the
    /// minors is homogeneous in them (the series' stopping rule is relative,
    /// the determinant is divided by the minors' norm and the count reads
    /// signs), and growth by at most `exp(RHO_H)` per step cannot overflow
    /// from below `2^256`.
    pub(crate) fn after_short_step<R: Real, const N: usize, const K: usize>(
        &mut self,
        m: &mut [R; N],
        inner: [f64; K],
    ) -> Option<()> {
        let norm = max_abs(m);
        if !(norm > 0.0 && norm.is_finite()) {
            return None;
        }
        if !(POW2_M256..=POW2_256).contains(&norm) {
            let scale = R::of(2.0_f64.powi(-(norm.log2().round() as i32)));
            for v in m.iter_mut() {
                *v = *v * scale;
            }
        }
        self.count_signs(inner.into_iter().chain([m[0].to_f64()]));
        Some(())
    }

    /// Counts the sign changes of the samples `m01` of one step, in order.
    fn count_signs(&mut self, samples: impl Iterator<Item = f64>) {
        for m01 in samples {
            if m01 != 0.0 && m01.signum() != self.last {
                self.count += 1;
                self.last = m01.signum();
            }
        }
    }

    /// At the free end: the determinant `D = sum of terms`, its rounding
    /// estimate `8 length_units EPS sum |terms|`, and the eigenvalue count.
    /// `D` is scaled by the 2-norm of the minors other than the last (a
    /// positive factor that keeps `D` smooth in `s`; the max-norm scaling
    /// alone leaves `D = +-1` wherever the last minor dominates, a step
    /// that defeats interpolation).
    pub(crate) fn finish<R: Real, const N: usize>(
        &self,
        m: &[R; N],
        terms: &[R],
        length_units: f64,
    ) -> Option<Evaluation> {
        let value = terms[1..].iter().fold(terms[0], |sum, &t| sum + t).to_f64();
        let size = terms.iter().map(|t| t.abs().to_f64()).sum::<f64>();
        let error = 8.0 * length_units * R::EPS * size;
        let count = end_count(self.count, value, m[0].to_f64(), m[1].to_f64());
        let others = m[..N - 1].iter().map(|v| v.to_f64() * v.to_f64()).sum::<f64>().sqrt();
        if !(others > 0.0 && others.is_finite()) {
            return None;
        }
        Some(Evaluation { det: DetValue { value: value / others, error: error / others }, count })
    }
}

/// Completes the eigenvalue count from the conjugate points and the
/// free-end minors (see [`eigenvalue_count`]): the number of negative
/// eigenvalues of the end stiffness
/// `K = [[m13 - mu s m01, -m12], [-m12, m02]] / m01`, whose determinant is
/// `D / m01`. `None` when a sign it needs is zero.
pub(crate) fn end_count(conjugate: usize, d: f64, m01: f64, m02: f64) -> Option<usize> {
    if d == 0.0 || m01 == 0.0 {
        return None;
    }
    let negative = if (d > 0.0) != (m01 > 0.0) {
        1
    } else if m02 == 0.0 {
        return None;
    } else if (m02 > 0.0) == (m01 > 0.0) {
        0
    } else {
        2
    };
    Some(conjugate + negative)
}

/// The determinant and eigenvalue count at `s` from one `f64` integration.
pub(crate) fn evaluate_f64(problem: &Problem, s: f64) -> Option<Evaluation> {
    evaluate(problem, s, RHO_H)
}

/// Number of eigenvalues `s_k` of the shared problem strictly below `s`
/// (a Sturm-type count, Wittrick-Williams form), from one integration of
/// the compound system; `None` if `s` is (to rounding) an eigenvalue or
/// the integration fails.
///
/// The eigenvalues are the critical values of the Rayleigh quotient of
/// `Q_s(u) = int (u''^2 + c2 u'^2 - s u^2) - mu s u(1)^2` on clamped `u`,
/// so the count is the number of negative directions of `Q_s`. Split the
/// clamped functions into those with `u(1) = u'(1) = 0` and the
/// `Q_s`-orthogonal plane of clamp solutions: the count is
///
/// * `J0`, the negative directions on the first part, i.e. the eigenvalues
///   below `s` of the clamped-clamped beam. Those eigenvalues on `[0, x]`
///   fall strictly and continuously from infinity as `x` grows, so `J0`
///   is the number of `x` in `(0, 1)` where a clamp solution also has
///   `u(x) = u'(x) = 0`: the zeros of the minor `m01(x)`, counted as its
///   sign changes at the step points; plus
/// * the negative eigenvalues of `Q_s` on the clamp solutions, a 2x2 form
///   in the end values `(u(1), u'(1))` (the end stiffness `K` above).
///
/// A double zero of `m01`, or two zeros between two of its samples (the
/// quarters of each step: the module docs say why that needs samples
/// further apart than `rho dx = 4`), would be missed;
/// callers use the count only as a consistency certificate (every count
/// must fit the bracketing), so a miscount is a typed error, not a wrong
/// frequency.
#[must_use]
pub fn eigenvalue_count(problem: &Problem, s: f64) -> Option<usize> {
    evaluate_f64(problem, s).and_then(|e| e.count)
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
