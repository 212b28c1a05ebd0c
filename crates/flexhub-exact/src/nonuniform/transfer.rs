//! Transfer matrices of a section table's short segments as polynomials
//! in `s`, built once per solve.
//!
//! Over a segment `[x_j, x_{j+1}]` of length `h` the state
//! `y = (w, theta, M, Q)` of [`super::compound`] obeys `y' = A(xi) y` with
//! `A` linear in `s` (only `Q' = s m w` holds it), so its transfer matrix
//! is an entire function of `s`, `U(s) = sum_j s^j U_j`. In the balanced
//! scaling `(w, h theta, h^2 M / e0, h^3 Q / e0)` it is the identity plus
//! terms of size `rho h`, and `U_j` falls like `z^j / (4 j)!` with
//! `z = s m h^4 / e0` (one power of `s` per four integrations). A table's
//! segments are short: the 50-station taper's every one has `rho h` about
//! 1 at eta = 10, so five powers of `s` hold `U(s)` to the unit roundoff,
//! and a sweep over a segment costs the polynomial and the congruence
//! `M -> U M U^T` of the minors' antisymmetric matrix `M = a b^T - b a^T`
//! (`M_ij = m_ij`), not a Taylor series of some 14 terms in `xi` (the
//! solve evaluates the determinant some 20 times, so the build, about two
//! evaluations, pays for itself).
//!
//! **Build.** The coefficients `U_j` are summed by the sweeps' exact Taylor
//! recurrence in `xi` (the `e y' = F` form of [`super::compound`]), run on
//! the four unit columns with [`LANES`] coefficients of `s` each, until a
//! term's balanced 1-norm (powers of `s` weighed at the largest `s` it is
//! built for) falls below the unit roundoff: the sweeps' stopping rule,
//! against the identity's size 1.
//!
//! **Use.** A segment gets a transfer matrix only where it is one short step
//! of the sweep: no longer than the pole limit of `1/e`, and
//! `rho(s) h <=` [`SHORT`] = `SAMPLE_SPACING / 2` (so the conjugate-point
//! count needs no inner sample of `m01`, and the congruence cancels no more
//! than `exp(2 SHORT)` of its products). It is used for `s` up to `s_cap`:
//! the smallest of the largest `s` where the segment is that short, the
//! solve's highest probe, and, halving from there, the largest `s` at which
//! every entry's last power `s^(LANES-1) U_(LANES-1)` is below the unit
//! roundoff of its size (the sum of its terms' moduli, or 1 in the balanced
//! scaling if that is larger). The ratio only falls with `s` (every entry's
//! lowest power of `s` is 0 or 1), and the dropped powers fall faster
//! still, so the truncation is below the rounding of the sum itself.
//! Above `s_cap` (and always in double-double) the sweep takes its Taylor
//! step.

use super::compound::Segment;
use crate::compound::{Real, RECIPROCALS, SAMPLE_SPACING};

/// Powers of `s` kept in a transfer matrix (`s^0 .. s^(LANES - 1)`).
pub(crate) const LANES: usize = 5;
/// The four unit columns times the powers of `s`, one lane each.
const WIDTH: usize = 4 * LANES;
/// Largest `rho h` of a segment swept by its transfer matrix.
pub(crate) const SHORT: f64 = SAMPLE_SPACING;

/// `U(s) = sum_j s^j u[j]` over one segment, used for `s <= s_cap`.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Transfer {
    /// Largest `s` at which the polynomial is used (module docs).
    pub s_cap: f64,
    /// `u[j][i][c]`: the coefficient of `s^j` of `U[i][c]`.
    u: [[[f64; 4]; 4]; LANES],
}

/// The transfer matrices of a problem's segments for `s` in
/// `(s_min, s_max]` (`None` for a segment that is not short there).
pub(crate) fn transfers(
    segments: &[Segment],
    stations: &[f64],
    s_min: f64,
    s_max: f64,
) -> Vec<Option<Transfer>> {
    segments
        .iter()
        .zip(stations.windows(2))
        .map(|(seg, x)| transfer(seg, x[1] - x[0], s_min, s_max))
        .collect()
}

/// The balanced scales of `(w, theta, M, Q)` over a step `h`.
fn scales(h: f64, e0: f64) -> [f64; 4] {
    [1.0, h, h * h / e0, h * h * h / e0]
}

/// One segment's transfer matrix (module docs), if it is short for some
/// `s` in `(s_min, s_max]`.
fn transfer(segment: &Segment, h: f64, s_min: f64, s_max: f64) -> Option<Transfer> {
    if h > segment.pole {
        return None;
    }
    // rate(s) h <= SHORT: (s mass)^(1/4) <= SHORT / (2 h) - sqrt(tension).
    let room = SHORT / (2.0 * h) - segment.tension.sqrt();
    if room <= 0.0 {
        return None;
    }
    let mut s_cap = (room.powi(4) / segment.mass).min(s_max);
    if s_cap <= s_min {
        return None;
    }
    let u = sum(segment, h, s_cap)?;
    let d = scales(h, segment.start.e[0]);
    let settled = |s: f64| {
        (0..4).all(|i| {
            (0..4).all(|c| {
                let (mut size, mut power) = (0.0, 1.0);
                for lane in &u[..LANES - 1] {
                    size += (lane[i][c] * power).abs();
                    power *= s;
                }
                let last = (u[LANES - 1][i][c] * power).abs();
                last <= 0.5 * f64::EPSILON * (size + last).max(d[c] / d[i])
            })
        })
    };
    while !settled(s_cap) {
        s_cap *= 0.5;
        if s_cap <= s_min {
            return None;
        }
    }
    Some(Transfer { s_cap, u })
}

/// The Taylor sum of the coefficients `U_j` over a segment of length `h`,
/// the powers of `s` weighed at `s_top` in the stopping rule (`None` if it
/// does not settle).
///
/// Lane `l = 4 j + c` holds the coefficient of `s^j` of column `c`. A
/// power of `s` enters only through `Q' = s m w`, one order after `w` and
/// four after the `Q` it came from, so term `k` holds powers up to
/// `(k + 3) / 4` only: the lanes above are zero and are skipped.
fn sum(segment: &Segment, h: f64, s_top: f64) -> Option<[[[f64; 4]; 4]; LANES]> {
    let lc = &segment.start;
    let (e0, e1) = (lc.e[0], lc.e[1]);
    let th = [lc.t[0], lc.t[1] * h, lc.t[2] * h * h, lc.t[3] * h * h * h];
    let (m0, m1) = (lc.m[0], lc.m[1] * h);
    // Balanced weights of each component's lanes.
    let d = scales(h, e0);
    let weight: [[f64; WIDTH]; 4] =
        std::array::from_fn(|i| std::array::from_fn(|l| d[i] / d[l % 4] * s_top.powi((l / 4) as i32)));
    // The current scaled terms of (w, theta, M, Q), unit columns at first;
    // theta three terms back and w one back.
    let mut n = [[0.0; WIDTH]; 4];
    for (i, comp) in n.iter_mut().enumerate() {
        comp[i] = 1.0;
    }
    let mut total = n;
    let (mut t1, mut t2, mut t3, mut w1) = ([0.0; WIDTH], [0.0; WIDTH], [0.0; WIDTH], [0.0; WIDTH]);
    for (k, &reciprocal) in RECIPROCALS.iter().enumerate() {
        let f = h * reciprocal;
        let g = f / e0;
        let gk = g * (k as f64 * e1);
        let ft = th.map(|x| f * x);
        let (fm0, fm1) = (f * m0, f * m1);
        // Lanes of term k + 1 that may be non-zero.
        let active = 4 * ((k + 4) / 4 + 1).min(LANES);
        let [w, t, m, q] = &n;
        let mut next = [[0.0; WIDTH]; 4];
        for l in 0..active {
            next[0][l] = f * t[l];
            next[1][l] = g * m[l] - gk * t[l];
            next[2][l] = f * q[l] + ((ft[0] * t[l] + ft[1] * t1[l]) + (ft[2] * t2[l] + ft[3] * t3[l]));
        }
        for l in 4..active {
            next[3][l] = fm0 * w[l - 4] + fm1 * w1[l - 4];
        }
        (t3, t2, t1, w1) = (t2, t1, n[1], n[0]);
        n = next;
        for (comp, sum) in n.iter().zip(total.iter_mut()) {
            for l in 0..active {
                sum[l] += comp[l];
            }
        }
        // The stopping rule on every other term (a term more at most).
        if k % 2 == 1 {
            let mut big = 0.0;
            for (comp, wt) in n.iter().zip(&weight) {
                for l in 0..active {
                    big += (comp[l] * wt[l]).abs();
                }
            }
            if !big.is_finite() {
                return None;
            }
            if big <= 0.5 * f64::EPSILON {
                return Some(std::array::from_fn(|j| {
                    std::array::from_fn(|i| std::array::from_fn(|c| total[i][4 * j + c]))
                }));
            }
        }
    }
    None
}

impl Transfer {
    /// Advances the minors `v = (m01, m02, m12, m13, m23)` (with
    /// `m03 = m12`) over the segment at `s`: `M -> U(s) M U(s)^T`.
    pub(crate) fn apply<R: Real>(&self, v: &mut [R; 5], s: R) {
        let r = R::of;
        // U(s) by Horner in s.
        let u: [[R; 4]; 4] = std::array::from_fn(|i| {
            std::array::from_fn(|c| {
                (0..LANES - 1).rev().fold(r(self.u[LANES - 1][i][c]), |acc, j| acc * s + r(self.u[j][i][c]))
            })
        });
        let [m01, m02, m12, m13, m23] = *v;
        // W = U M with M = [[0, m01, m02, m12], [-m01, 0, m12, m13],
        // [-m02, -m12, 0, m23], [-m12, -m13, -m23, 0]] (m03 = m12).
        let w: [[R; 4]; 4] = std::array::from_fn(|i| {
            let x = u[i];
            [
                -((x[1] * m01 + x[2] * m02) + x[3] * m12),
                (x[0] * m01 - x[2] * m12) - x[3] * m13,
                (x[0] * m02 + x[1] * m12) - x[3] * m23,
                (x[0] * m12 + x[1] * m13) + x[2] * m23,
            ]
        });
        // M'_ij = sum_l W_il U_jl.
        let entry = |i: usize, j: usize| {
            (w[i][0] * u[j][0] + w[i][1] * u[j][1]) + (w[i][2] * u[j][2] + w[i][3] * u[j][3])
        };
        *v = [entry(0, 1), entry(0, 2), entry(1, 2), entry(1, 3), entry(2, 3)];
    }
}

#[cfg(test)]
mod tests {
    use super::super::compound::evaluate;
    use super::*;
    use crate::{Plane, Section, SectionProblem};

    /// The bench's 50-station taper.
    fn taper() -> Section {
        Section::sampled(50, |x| {
            let b = 1.0 - 0.6 * x;
            (b, b * b * b, 2.0 * b * b * b)
        })
        .expect("valid")
    }

    /// The sweep by transfer matrices gives the Taylor sweep's determinant
    /// within the two rounding estimates, and the same eigenvalue count, on
    /// both planes of the taper from eta 0 to 100, for `s` from `eta^2` to
    /// above the fifth eigenvalue; and up there it is used on half the segments or more
    /// for eta <= 30.
    #[test]
    fn transfer_sweeps_agree_with_taylor_sweeps() {
        for &eta in &[0.0, 10.0, 30.0, 100.0] {
            for plane in [Plane::OutOfPlane, Plane::InPlane] {
                let p = SectionProblem::new(plane, eta, 0.5, 0.2, &taper()).expect("valid");
                let e2 = eta * eta;
                let top = e2 + 4.0e4 + 20.0 * e2;
                let t = transfers(&p.segments, &p.x, e2, top);
                let used = t.iter().filter(|t| t.as_ref().is_some_and(|t| t.s_cap >= top)).count();
                if eta <= 30.0 {
                    assert!(2 * used >= t.len(), "eta {eta}: {used} of {} segments", t.len());
                }
                for i in 1..=40 {
                    let s = e2 + (top - e2) * (i as f64 / 40.0).powi(2);
                    let a = evaluate(&p, s, &t).expect("sweeps");
                    let b = evaluate(&p, s, &[]).expect("sweeps");
                    let diff = (a.det.value - b.det.value).abs();
                    assert!(diff <= a.det.error + b.det.error, "eta {eta} s {s}: {:?} vs {:?}", a.det, b.det);
                    assert_eq!(a.count, b.count, "eta {eta} s {s}");
                }
            }
        }
    }

    /// A segment too long to be short at any `s` above `s_min` gets none.
    #[test]
    fn long_segments_have_no_transfer() {
        let p =
            SectionProblem::new(Plane::OutOfPlane, 10.0, 0.0, 0.0, &Section::uniform(1.0, 1.0, 1.0).unwrap())
                .expect("valid");
        assert!(transfers(&p.segments, &p.x, 100.0, 1e4)[0].is_none());
    }
}
