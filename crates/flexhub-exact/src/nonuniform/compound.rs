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
//! and are at most `RHO_H / rho` long (the uniform solver's `rho h <= 12`,
//! with the same sampling of `m01` at the thirds of each step; `rho` twice
//! the bound on the local characteristic roots,
//! `lambda^4 = (T/e) lambda^2 + q/e`) and a third of
//! the distance to the pole of `1/e`; each series is summed until two
//! terms in a row fall below `1e-18` of the sum; a step whose series does
//! not settle within the term limit is halved and retried.

use super::SectionProblem;
use crate::compound::{ConjugatePoints, Evaluation, Real, TaylorSum, MAX_TERMS, RECIPROCALS, RHO_H};
use crate::series::DetValue;

/// Largest step over the distance to the pole of `1/e`.
const POLE_FRACTION: f64 = 1.0 / 3.0;
/// Halvings of a step allowed before the integration gives up.
const MAX_HALVINGS: usize = 30;

/// Local polynomial coefficients about the start `x0` of a step.
#[derive(Debug, Clone, Copy)]
struct Local {
    /// `e(x0 + t) = e[0] + e[1] t`.
    e: [f64; 2],
    /// `m(x0 + t) = m[0] + m[1] t`.
    m: [f64; 2],
    /// `T(x0 + t) = sum T[k] t^k`.
    t: [f64; 4],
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

/// Bound on the growth rate of the minors over `[x0, x1]` in segment `j`:
/// twice `sqrt(T_max / e_min) + (s m_max / e_min)^(1/4)`.
fn rate(p: &SectionProblem, j: usize, x0: f64, x1: f64, s: f64) -> f64 {
    let e_min = p.stiffness_in(j, x0).0.min(p.stiffness_in(j, x1).0);
    let m_max = p.mass_in(j, x0).0.max(p.mass_in(j, x1).0);
    let t_max = p.eta() * p.eta() * p.tension_in(j, x0);
    2.0 * ((t_max / e_min).sqrt() + (s.abs() * m_max / e_min).sqrt().sqrt())
}

/// Advances the minors `(m01, m02, m12, m13, m23)` by `h` from the point
/// described by `lc`; `inner` receives `m01` at a third and two thirds of
/// the step. `false` if the series does not settle.
fn step<R: Real>(v: &mut [R; 5], s: R, lc: &Local, h: f64, inner: &mut [f64; 2]) -> bool {
    let r = R::of;
    let (e0, e1) = (lc.e[0], lc.e[1]);
    let th = [r(lc.t[0]), r(lc.t[1] * h), r(lc.t[2] * h * h), r(lc.t[3] * h * h * h)];
    let q = [s * r(lc.m[0]), s * r(lc.m[1] * h)];
    let eq = [s * r(e0 * lc.m[0]), s * r((e0 * lc.m[1] + e1 * lc.m[0]) * h), s * r(e1 * lc.m[1] * h * h)];
    let inv_e0 = 1.0 / e0;
    let zero = [r(0.0); 5];
    // ring[k & 3] = n_k (n_{-1} = n_{-2} = n_{-3} = 0).
    let mut ring = [*v, zero, zero, zero];
    TaylorSum::step(v, inner, MAX_TERMS, |k| {
        let n = |d: usize| &ring[k.wrapping_sub(d) & 3];
        let hk = h * RECIPROCALS[k];
        let (f, g) = (r(hk), r(hk * inv_e0));
        let gke1 = g * r(k as f64 * e1);
        let (n0, n1, n2, n3) = (n(0), n(1), n(2), n(3));
        // Grouped so that the chain from n_k to n_{k+1} is one product and
        // two sums: the older terms' share (d >= 1) comes first.
        let old1 = f * (th[1] * n1[0] + th[2] * n2[0] + th[3] * n3[0]);
        let old3 = g * (eq[1] * n1[0] + eq[2] * n2[0]);
        let old4 = f * ((th[1] * n1[3] + th[2] * n2[3] + th[3] * n3[3]) - q[1] * n1[1]);
        let next = [
            g * n0[1] - gke1 * n0[0],
            (r(2.0) * f * n0[2] + f * th[0] * n0[0]) + old1,
            f * n0[3],
            (g * n0[4] - g * eq[0] * n0[0]) - (gke1 * n0[3] + old3),
            (f * th[0] * n0[3] - f * q[0] * n0[1]) + old4,
        ];
        ring[(k + 1) & 3] = next;
        next
    })
}

/// Integrates the compound system at `s`: the determinant (scaled by the
/// positive norm of the other minors, with a rounding estimate) and the
/// eigenvalue count.
pub(crate) fn evaluate<R: Real>(p: &SectionProblem, s: R) -> Option<Evaluation> {
    let s64 = s.to_f64();
    let mut v = [R::of(0.0); 5];
    v[4] = R::of(1.0);
    let mut conjugate = ConjugatePoints::new();
    let mut length_units = 0.0;
    for j in 0..p.x.len() - 1 {
        let (mut x0, end) = (p.x[j], p.x[j + 1]);
        let rho = rate(p, j, x0, end, s64);
        let de = p.stiffness_in(j, x0).1.abs();
        while x0 < end {
            let pole = if de > 0.0 { POLE_FRACTION * p.stiffness_in(j, x0).0 / de } else { f64::INFINITY };
            let mut h = (end - x0).min(RHO_H / rho).min(pole);
            if end - x0 <= h * (1.0 + 1e-12) {
                h = end - x0;
            }
            let lc = Local::at(p, j, x0);
            let mut inner = [0.0; 2];
            let saved = v;
            let mut halvings = 0;
            while !step(&mut v, s, &lc, h, &mut inner) {
                halvings += 1;
                if halvings > MAX_HALVINGS {
                    return None;
                }
                v = saved;
                h *= 0.5;
            }
            conjugate.after_step(&mut v, inner)?;
            length_units += (rho * h / 3.0).max(1.0);
            x0 = if h == end - x0 { end } else { x0 + h };
        }
    }
    let ms = R::of(p.mu()) * s;
    conjugate.finish(&v, &[v[4], -(ms * v[1])], length_units)
}

/// The frequency determinant of a section problem at `s`.
#[must_use]
pub fn determinant(problem: &SectionProblem, s: f64) -> Option<DetValue> {
    evaluate(problem, s).map(|e| e.det)
}

/// The determinant in double-double, `s = w^2 + eta^2` formed in
/// double-double from the in-plane frequency `w`.
#[must_use]
pub fn determinant_dd(problem: &SectionProblem, w: f64) -> Option<DetValue> {
    use twofloat::TwoFloat;
    let eta = TwoFloat::from(problem.eta());
    evaluate(problem, TwoFloat::from(w) * TwoFloat::from(w) + eta * eta).map(|e| e.det)
}

/// Number of eigenvalues of the section problem strictly below `s`
/// (`None` if `s` is one, to rounding, or the integration fails).
#[must_use]
pub fn eigenvalue_count(problem: &SectionProblem, s: f64) -> Option<usize> {
    evaluate(problem, s).and_then(|e| e.count)
}
