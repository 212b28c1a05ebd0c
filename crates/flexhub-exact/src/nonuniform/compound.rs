//! The compound-matrix integration for a variable section.
//!
//! State `y = (w, theta, M, Q)`: deflection, slope, bending moment
//! `M = e w''` and the transverse force `Q = M' - eta^2 g w'` (shear plus
//! the tension's component). With `T = eta^2 g` and `q = s m`,
//!
//! ```text
//! w' = theta,  theta' = M / e,  M' = T theta + Q,  Q' = q w,
//! w(0) = theta(0) = 0,   M(1) = 0,   Q(1) + mu s w(1) = 0,
//! ```
//!
//! which is `(e w'')'' - eta^2 (g w')' = s m w` with the seed's free-end
//! conditions (eq. 9 with a variable section). For two clamp solutions the
//! minors `m_ij = a_i b_j - a_j b_i` obey (`m03 = m12` identically: both
//! start at 0 with the same derivative `m13`, the clamp plane is Lagrangian)
//!
//! ```text
//! e m01' = m02               m12' = m13
//! m02'   = 2 m12 + T m01     e m13' = m23 - e q m01
//! m23'   = T m13 - q m02
//! ```
//!
//! from `m23 = 1` at the clamp, and the frequency determinant is
//! `D = m23 - mu s m02` at `xi = 1`. The eigenvalue count is the uniform
//! solver's (`crate::compound::eigenvalue_count`): the sign changes of
//! `m01` plus the inertia of the end stiffness
//! `[[m13 - mu s m01, -m12], [-m12, m02]] / m01`, whose determinant is
//! `D / m01` by the Pluecker relation `m01 m23 - m02 m13 + m12^2 = 0`.
//!
//! Between stations `e` and `m` are linear and `g` is a cubic, so each step
//! expands the minors in an exact Taylor recurrence (the `1/e` handled by
//! the `e y' = f` form). Steps end at every station (the table's kinks),
//! and are at most `RHO_H / rho` long (the uniform solver's `rho h <= 16`,
//! with the same sampling of `m01` at the quarters of each step, or at its
//! ends alone for a step with `rho h <= 4`; `rho` twice
//! the bound on the local characteristic roots,
//! `lambda^4 = (T/e) lambda^2 + q/e`) and a third of
//! the distance to the pole of `1/e`; each series is summed until a term
//! falls below the unit roundoff of the sum (`crate::compound`'s
//! `TaylorSum`); a step whose series does not settle within the term limit
//! is halved and retried. The step positions are summed with their rounding
//! carried (compensated): rounded at every step, `x0 += h` drifted by up to
//! an ulp a step, coherently when the steps are equal, which changed the
//! beam's integrated length by ulps and moved in-plane roots at large eta
//! (amplified by `s / (2 omega^2)`, ~500 at eta = 1000) by up to 1.1e-12.
//! The minors are rescaled only by powers of two, and only when they leave
//! `[2^-256, 2^256]` (`ConjugatePoints::after_short_step`).
//!
//! Where the solve has built a segment's transfer matrix (a polynomial in
//! `s`, the private module `nonuniform::transfer`) and `s` is within its range, the segment is
//! swept by that matrix in one step instead of by the Taylor series.

use super::transfer::Transfer;
use super::SectionProblem;
use crate::compound::{
    ConjugatePoints, Evaluation, Real, TaylorSum, INNER, RECIPROCALS, RHO_H, SAMPLE_SPACING,
};
use crate::series::DetValue;

/// Largest step over the distance to the pole of `1/e`.
const POLE_FRACTION: f64 = 1.0 / 3.0;
/// Halvings of a step allowed before the integration gives up.
const MAX_HALVINGS: usize = 30;

/// Local polynomial coefficients about the start `x0` of a step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Local {
    /// `e(x0 + t) = e[0] + e[1] t`.
    pub(super) e: [f64; 2],
    /// `m(x0 + t) = m[0] + m[1] t`.
    pub(super) m: [f64; 2],
    /// `T(x0 + t) = sum T[k] t^k`.
    pub(super) t: [f64; 4],
}

impl Local {
    fn at(p: &SectionProblem, j: usize, x0: f64) -> Self {
        let e2 = p.eta() * p.eta();
        let (e, de) = p.stiffness_in(j, x0);
        let (m, dm) = p.mass_in(j, x0);
        let c = p.alpha() + x0;
        let t = [e2 * p.tension_in(j, x0), -e2 * m * c, -0.5 * e2 * (dm * c + m), -e2 * dm / 3.0];
        Self { e: [e, de], m: [m, dm], t }
    }
}

/// What every sweep needs of one segment `[x_j, x_{j+1}]` whatever `s`,
/// computed once per problem ([`segments`]): the local coefficients at
/// its start, the two ratios of the growth-rate bound ([`Segment::rate`])
/// and the largest step from its start allowed by the pole of `1/e`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Segment {
    pub(super) start: Local,
    /// `T_max / e_min` over the segment (`T` falls along the span).
    pub(super) tension: f64,
    /// `m_max / e_min` over the segment.
    pub(super) mass: f64,
    /// `POLE_FRACTION e(x_j) / |de/dxi|` (infinite for a constant `e`).
    pub(super) pole: f64,
    /// `2 sqrt(tension)` and `2 mass^(1/4)`, the two parts of
    /// [`Segment::rate`] (so that a sweep takes one fourth root per `s`,
    /// not two square roots per segment).
    rate_parts: (f64, f64),
}

impl Segment {
    /// Bound on the growth rate of the minors over the segment:
    /// twice `sqrt(T_max / e_min) + (s m_max / e_min)^(1/4)`, from
    /// `quarter = |s|^(1/4)`.
    fn rate(&self, quarter: f64) -> f64 {
        self.rate_parts.0 + self.rate_parts.1 * quarter
    }
}

/// The [`Segment`]s of a problem, one per pair of stations.
pub(crate) fn segments(p: &SectionProblem) -> Vec<Segment> {
    (0..p.x.len() - 1)
        .map(|j| {
            let (x0, x1) = (p.x[j], p.x[j + 1]);
            let e_min = p.stiffness_in(j, x0).0.min(p.stiffness_in(j, x1).0);
            let m_max = p.mass_in(j, x0).0.max(p.mass_in(j, x1).0);
            let t_max = p.eta() * p.eta() * p.tension_in(j, x0);
            let (tension, mass) = (t_max / e_min, m_max / e_min);
            Segment {
                start: Local::at(p, j, x0),
                tension,
                mass,
                pole: pole(p, j, x0),
                rate_parts: (2.0 * tension.sqrt(), 2.0 * mass.sqrt().sqrt()),
            }
        })
        .collect()
}

/// The largest step from `x0` in segment `j` allowed by the pole of `1/e`.
fn pole(p: &SectionProblem, j: usize, x0: f64) -> f64 {
    let (e, de) = p.stiffness_in(j, x0);
    if de != 0.0 {
        POLE_FRACTION * e / de.abs()
    } else {
        f64::INFINITY
    }
}

/// Advances the minors `(m01, m02, m12, m13, m23)` by `h` from the point
/// described by `lc`; `inner` receives `m01` at the `K` inner points
/// `j / (K + 1)` of the step. `false` if the series does not settle.
///
/// Scaled Taylor coefficients `n_k = v_k h^k` (their sum is the value at
/// the step's end). With `f = h / (k + 1)`, `g = f / e0` and the
/// coefficients pre-multiplied by the powers of `h` they meet, the
/// recurrence of the module docs is
///
/// ```text
/// n01 <- g (n02 - k e1 n01)
/// n02 <- f (2 n12 + sum_i T_i n01[k - i])
/// n12 <- f n13
/// n13 <- g (n23 - sum_i (e q)_i n01[k - i] - k e1 n13)
/// n23 <- f (sum_i T_i n13[k - i] - sum_i q_i n02[k - i])
/// ```
///
/// (`e y' = F` gives `e0 (k + 1) y_{k+1} + e1 k y_k = F_k`); it reads back
/// three terms of `n01` and `n13` and one of `n02`, kept in scalars.
fn step<R: Real, const K: usize>(v: &mut [R; 5], s: R, lc: &Local, h: f64, inner: &mut [f64; K]) -> bool {
    let r = R::of;
    let (e0, e1) = (lc.e[0], lc.e[1]);
    let th = [r(lc.t[0]), r(lc.t[1] * h), r(lc.t[2] * h * h), r(lc.t[3] * h * h * h)];
    let q = [s * r(lc.m[0]), s * r(lc.m[1] * h)];
    let eq = [s * r(e0 * lc.m[0]), s * r((e0 * lc.m[1] + e1 * lc.m[0]) * h), s * r(e1 * lc.m[1] * h * h)];
    let inv_e0 = 1.0 / e0;
    let zero = r(0.0);
    let mut n = *v;
    // (n01, n13) of n_{k-1}, n_{k-2}, n_{k-3}, in pairs (both meet the
    // tension's coefficients), and n02 of n_{k-1}.
    let (mut a, mut b, mut c) = ([zero; 2], [zero; 2], [zero; 2]);
    let mut a1 = zero;
    let mut sum = TaylorSum::new(v);
    for (k, &reciprocal) in RECIPROCALS.iter().enumerate() {
        let hk = h * reciprocal;
        let (f, g, ke1) = (r(hk), r(hk * inv_e0), r(k as f64 * e1));
        let p = [n[0], n[3]];
        // sum_i T_i of the pair's last four terms, and the older terms of
        // the other sums.
        let conv: [R; 2] =
            std::array::from_fn(|i| (th[0] * p[i] + th[1] * a[i]) + (th[2] * b[i] + th[3] * c[i]));
        let old3 = eq[1] * a[0] + eq[2] * b[0];
        let next = [
            g * (n[1] - ke1 * p[0]),
            f * ((n[2] + n[2]) + conv[0]),
            f * n[3],
            g * ((n[4] - eq[0] * p[0]) - (ke1 * p[1] + old3)),
            f * (conv[1] - (q[0] * n[1] + q[1] * a1)),
        ];
        (c, b, a) = (b, a, p);
        a1 = n[1];
        n = next;
        match sum.add(&next) {
            Some(true) => {
                *v = sum.total;
                *inner = sum.inner();
                return true;
            }
            Some(false) => return false,
            None => {}
        }
    }
    false
}

/// Integrates the compound system at `s`: the determinant (scaled by the
/// positive norm of the other minors, with a rounding estimate) and the
/// eigenvalue count. A segment with a transfer matrix valid at `s`
/// (`transfers[j]`, [`super::transfer`]; empty for none) is swept by it
/// in one step.
pub(crate) fn evaluate<R: Real>(
    p: &SectionProblem,
    s: R,
    transfers: &[Option<Transfer>],
) -> Option<Evaluation> {
    let s64 = s.to_f64();
    let mut v = [R::of(0.0); 5];
    v[4] = R::of(1.0);
    let mut conjugate = ConjugatePoints::new();
    let mut length_units = 0.0;
    let quarter = s64.abs().sqrt().sqrt();
    for (j, segment) in p.segments.iter().enumerate() {
        if let Some(Some(t)) = transfers.get(j) {
            if s64 <= t.s_cap {
                t.apply(&mut v, s);
                conjugate.after_short_step(&mut v, [0.0; 0])?;
                // rho h <= SHORT < 3: one length unit.
                length_units += 1.0;
                continue;
            }
        }
        let (mut x0, end) = (p.x[j], p.x[j + 1]);
        let rho = segment.rate(quarter);
        let longest = RHO_H / rho;
        let (mut lc, mut pole_at) = (segment.start, segment.pole);
        // `x0 + lost` is the sum of the steps taken (compensated: rounding
        // `x0` at every step would drift by an ulp a step, a coherent drift
        // when the steps are equal, and change the beam's length).
        let mut lost = 0.0_f64;
        while x0 < end {
            let left = (end - x0) - lost;
            let mut h = left.min(longest).min(pole_at);
            if left <= h * (1.0 + 1e-12) {
                h = left;
            }
            let saved = v;
            let mut halvings = 0;
            // A step short enough is sampled at its ends alone.
            loop {
                if rho * h <= SAMPLE_SPACING {
                    let mut inner = [0.0; 0];
                    if step(&mut v, s, &lc, h, &mut inner) {
                        conjugate.after_short_step(&mut v, inner)?;
                        break;
                    }
                } else {
                    let mut inner = [0.0; INNER];
                    if step(&mut v, s, &lc, h, &mut inner) {
                        conjugate.after_short_step(&mut v, inner)?;
                        break;
                    }
                }
                halvings += 1;
                if halvings > MAX_HALVINGS {
                    return None;
                }
                v = saved;
                h *= 0.5;
            }
            length_units += (rho * h / 3.0).max(1.0);
            if h == left {
                x0 = end;
            } else {
                let next = x0 + h;
                lost += (x0 - (next - (next - x0))) + (h - (next - x0));
                x0 = next;
            }
            if x0 < end {
                (lc, pole_at) = (Local::at(p, j, x0), pole(p, j, x0));
            }
        }
    }
    let ms = R::of(p.mu()) * s;
    conjugate.finish(&v, &[v[4], -(ms * v[1])], length_units)
}

/// The frequency determinant of a section problem at `s`.
#[must_use]
pub fn determinant(problem: &SectionProblem, s: f64) -> Option<DetValue> {
    evaluate(problem, s, &[]).map(|e| e.det)
}

/// The determinant in double-double, `s = w^2 + eta^2` formed in
/// double-double from the in-plane frequency `w`.
#[must_use]
pub fn determinant_dd(problem: &SectionProblem, w: f64) -> Option<DetValue> {
    use twofloat::TwoFloat;
    let eta = TwoFloat::from(problem.eta());
    evaluate(problem, TwoFloat::from(w) * TwoFloat::from(w) + eta * eta, &[]).map(|e| e.det)
}

/// Number of eigenvalues of the section problem strictly below `s`
/// (`None` if `s` is one, to rounding, or the integration fails).
#[must_use]
pub fn eigenvalue_count(problem: &SectionProblem, s: f64) -> Option<usize> {
    evaluate(problem, s, &[]).and_then(|e| e.count)
}
