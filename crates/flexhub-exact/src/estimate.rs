//! Cheap estimates of the eigenvalues `s_k` by a small Rayleigh-Ritz
//! finite-element model, used only to place the certified brackets of
//! [`crate::roots`] close to each root (never as an answer).
//!
//! Cubic Hermite elements (`phi`, `phi'` at the nodes, so the clamp is
//! imposed exactly and the space is conforming) for the weak form of seed
//! eq. (20):
//!
//! ```text
//! int (u'' v'' + c2 u' v') = s (int u v + mu u(1) v(1)),   c2 = eta^2 g(xi),
//! ```
//!
//! integrated exactly (4-point Gauss; the integrands are polynomials of
//! degree <= 6). By the min-max principle each estimate is an upper bound
//! of its `s_k` (up to rounding). The mesh grades geometrically towards the
//! clamp, where the centrifugal tension makes a boundary layer of width
//! `~ 1 / (eta sqrt(g(0)))`. Eigenvalues are located by bisection on the
//! Sylvester inertia of the banded `K - sigma M` (an `L D L^T`
//! factorisation, half-bandwidth 3), which costs a few hundred flops per
//! trial, so no dense eigen-solver is needed.

use crate::Problem;

/// Number of (nearly uniform) elements of the estimating mesh for the
/// first `modes` modes of `problem`: more where each determinant of the
/// exact solver costs more (its cost grows like `eta`), since a tighter
/// estimate saves determinants and this model stays cheap beside them.
#[must_use]
pub(crate) fn elements(problem: &Problem, modes: usize) -> usize {
    10 + 2 * modes + (problem.eta / 20.0).min(50.0) as usize
}

/// Relative margin below the estimate of mode `k` that holds its error: a
/// few times the measured error, which follows the `(k h)^4` rate of cubic
/// elements (measured over the validated range with 24 elements: 3e-6 for
/// mode 1, 8e-4 for mode 5, 1.6e-2 for mode 10, i.e. at most
/// `0.9 (k / elements)^4`, plus the clamp's boundary layer for mode 1 at
/// large eta). A margin that is too small only costs a bisection step of
/// the caller, never correctness.
#[must_use]
pub(crate) fn margin(k: usize, elements: usize) -> f64 {
    3.0 * (k as f64 / elements as f64).powi(4) + 2e-5
}
/// The probe points in `s` around estimates `(lo, hi)` of `elements`
/// elements: a safe margin below each and just above (ascending).
#[must_use]
pub(crate) fn probes(estimates: &[(f64, f64)], elements: usize) -> Vec<f64> {
    let pairs = estimates.iter().enumerate();
    pairs.flat_map(|(k, &(lo, hi))| [lo * (1.0 - margin(k + 1, elements)), hi * (1.0 + 1e-9)]).collect()
}

/// First element over the boundary-layer width.
const LAYER_FRACTION: f64 = 0.1;
/// `2^500` and `2^-500`, exact.
const POW2_500: f64 = 3.273_390_607_896_142e150;
const POW2_M500: f64 = 1.0 / POW2_500;
/// Half-bandwidth of the assembled matrices (two nodes of two unknowns).
const BAND: usize = 3;

/// Banded symmetric matrix, `rows[i][j]` = entry `(i, i + j)`, `j <= BAND`.
#[derive(Debug, Clone)]
struct Banded {
    rows: Vec<[f64; BAND + 1]>,
}

impl Banded {
    fn zeros(n: usize) -> Self {
        Self { rows: vec![[0.0; BAND + 1]; n] }
    }
    fn add(&mut self, i: usize, j: usize, v: f64) {
        let (i, j) = if i <= j { (i, j) } else { (j, i) };
        self.rows[i][j - i] += v;
    }
}

/// The assembled stiffness and mass matrices of the clamped model.
#[derive(Debug, Clone)]
pub(crate) struct FiniteElements {
    stiffness: Banded,
    mass: Banded,
}

/// Node positions: `n` nearly uniform elements, preceded at the clamp by
/// elements growing geometrically (ratio 2) from a fraction of the
/// boundary-layer width up to the uniform size.
pub(crate) fn mesh(problem: &Problem, n: usize) -> Vec<f64> {
    let layer = if problem.eta > 0.0 { problem.layer_width() } else { 1.0 };
    let uniform = 1.0 / n as f64;
    let mut x = vec![0.0];
    let mut h = LAYER_FRACTION * layer;
    while h < uniform {
        x.push(x[x.len() - 1] + h);
        h *= 2.0;
    }
    let start = x[x.len() - 1];
    for i in 1..=n {
        x.push(start + (1.0 - start) * i as f64 / n as f64);
    }
    let last = x.len() - 1;
    x[last] = 1.0;
    x
}

impl FiniteElements {
    /// Assembles the model of `problem` on the graded mesh of `n` elements.
    pub(crate) fn new(problem: &Problem, n: usize) -> Self {
        let e2 = problem.eta * problem.eta;
        Self::assemble(&mesh(problem, n), |x| (1.0, 1.0, e2 * problem.g(x)), problem.mu)
    }

    /// Assembles the model on the mesh `x` for the weak form
    /// `int (e u'' v'' + c2 u' v') = s (int m u v + mu u(1) v(1))`, with
    /// `coefficients(xi) = (e, m, c2)`: exact for `e`, `m` linear and `c2`
    /// cubic on every element (the integrands have degree <= 7).
    pub(crate) fn assemble(x: &[f64], coefficients: impl Fn(f64) -> (f64, f64, f64), mu: f64) -> Self {
        // 4-point Gauss-Legendre on [0, 1].
        const T: [f64; 4] = [
            0.069_431_844_202_973_71,
            0.330_009_478_207_571_9,
            0.669_990_521_792_428_1,
            0.930_568_155_797_026_3,
        ];
        const W: [f64; 4] = [
            0.173_927_422_568_726_93,
            0.326_072_577_431_273_07,
            0.326_072_577_431_273_07,
            0.173_927_422_568_726_93,
        ];
        // Unknowns (phi, phi') at nodes 1..=n; node 0 is clamped.
        let dofs = 2 * (x.len() - 1);
        let mut stiffness = Banded::zeros(dofs);
        let mut mass = Banded::zeros(dofs);
        for e in 0..x.len() - 1 {
            let (x0, h) = (x[e], x[e + 1] - x[e]);
            let mut ke = [[0.0; 4]; 4];
            let mut me = [[0.0; 4]; 4];
            for q in 0..4 {
                let t = T[q];
                let n = [
                    1.0 - 3.0 * t * t + 2.0 * t * t * t,
                    h * (t - 2.0 * t * t + t * t * t),
                    3.0 * t * t - 2.0 * t * t * t,
                    h * (t * t * t - t * t),
                ];
                let d1 = [
                    (-6.0 * t + 6.0 * t * t) / h,
                    1.0 - 4.0 * t + 3.0 * t * t,
                    (6.0 * t - 6.0 * t * t) / h,
                    3.0 * t * t - 2.0 * t,
                ];
                let d2 = [
                    (-6.0 + 12.0 * t) / (h * h),
                    (-4.0 + 6.0 * t) / h,
                    (6.0 - 12.0 * t) / (h * h),
                    (6.0 * t - 2.0) / h,
                ];
                let (e, m, c2) = coefficients(x0 + h * t);
                let w = W[q] * h;
                for a in 0..4 {
                    for b in 0..4 {
                        ke[a][b] += w * (e * d2[a] * d2[b] + c2 * d1[a] * d1[b]);
                        me[a][b] += w * m * n[a] * n[b];
                    }
                }
            }
            // Local unknowns 2e..2e+3 globally; shifted by the two clamped ones.
            for a in 0..4 {
                for b in a..4 {
                    let (ga, gb) = (2 * e + a, 2 * e + b);
                    if ga < 2 || gb < 2 {
                        continue;
                    }
                    stiffness.add(ga - 2, gb - 2, ke[a][b]);
                    mass.add(ga - 2, gb - 2, me[a][b]);
                }
            }
        }
        mass.add(dofs - 2, dofs - 2, mu);
        Self { stiffness, mass }
    }

    /// Inertia and determinant of `K - sigma M` by a banded `L D L^T`
    /// factorisation: the number of eigenvalues of the model below `sigma`
    /// (the negative pivots, Sylvester's law of inertia) and `ln |det|`.
    fn factor(&self, sigma: f64) -> (usize, f64) {
        // Only the last BAND = 3 columns of the factor are live, as
        // (d_k, [L(k + 1, k), L(k + 2, k), L(k + 3, k)]) for k = j - 1,
        // j - 2, j - 3 (zero before the first column). Entries past the
        // matrix's end are zero in K and M, hence in L: no bounds to test.
        let mut prev = [(0.0_f64, [0.0_f64; BAND]); BAND];
        let mut negative = 0;
        // |det| = mant * 2^exp, mant kept in [2^-500, 2^500] by exact
        // power-of-two rescaling (cheaper than a logarithm per pivot).
        let (mut mant, mut exp) = (1.0_f64, 0_i32);
        for (kr, mr) in self.stiffness.rows.iter().zip(&self.mass.rows) {
            // Column j of A = K - sigma M on and below the diagonal.
            let mut col =
                [kr[0] - sigma * mr[0], kr[1] - sigma * mr[1], kr[2] - sigma * mr[2], kr[3] - sigma * mr[3]];
            // Subtract the contributions of the pivots k = j - 1, j - 2, j - 3.
            let (d, l) = prev[0];
            let a = l[0] * d;
            col[0] -= l[0] * a;
            col[1] -= l[1] * a;
            col[2] -= l[2] * a;
            let (d, l) = prev[1];
            let a = l[1] * d;
            col[0] -= l[1] * a;
            col[1] -= l[2] * a;
            let (d, l) = prev[2];
            col[0] -= l[2] * (l[2] * d);
            let mut pivot = col[0];
            if pivot == 0.0 {
                pivot = f64::EPSILON * (kr[0].abs() + sigma.abs() * mr[0]);
            }
            if pivot < 0.0 {
                negative += 1;
            }
            mant *= pivot.abs();
            if !(POW2_M500..=POW2_500).contains(&mant) {
                let e = if mant > 1.0 { 500 } else { -500 };
                mant *= if e > 0 { POW2_M500 } else { POW2_500 };
                exp += e;
            }
            let inv = 1.0 / pivot;
            prev = [(pivot, [col[1] * inv, col[2] * inv, col[3] * inv]), prev[0], prev[1]];
        }
        (negative, mant.ln() + f64::from(exp) * std::f64::consts::LN_2)
    }

    /// Estimates of the first `modes` eigenvalues, each an interval
    /// `(lo, hi)` holding the model's eigenvalue (an upper bound of the
    /// exact one), of relative width a twentieth of `margin(k)`;
    /// `None` if they cannot be found. `floor` is a lower bound of them all.
    ///
    /// Each eigenvalue is isolated by bisection on the inertia, then found
    /// by Brent's method on the determinant, which has exactly one simple
    /// zero in the isolating interval.
    pub(crate) fn eigenvalues(
        &self,
        modes: usize,
        floor: f64,
        margin: impl Fn(usize) -> f64,
    ) -> Option<Vec<(f64, f64)>> {
        // Every trial so far, as (sigma, count, ln |det|), ascending in sigma.
        let lo = floor.max(0.0);
        let first = self.factor(lo);
        if first.0 != 0 {
            return None;
        }
        let mut seen: Vec<(f64, usize, f64)> = vec![(lo, first.0, first.1)];
        let mut hi = floor.max(1.0) * 2.0;
        loop {
            let (c, l) = self.factor(hi);
            seen.push((hi, c, l));
            if c >= modes {
                break;
            }
            hi *= 4.0;
            if !hi.is_finite() {
                return None;
            }
        }
        let mut out = Vec::with_capacity(modes);
        for k in 1..=modes {
            // Isolate: count(a) = k - 1, count(b) = k.
            let (a, b) = loop {
                let j = seen.iter().position(|p| p.1 >= k)?;
                let (a, b) = (seen[j - 1], seen[j]);
                if a.1 + 1 == k && b.1 == k {
                    break (a, b);
                }
                let m = if a.0 > 0.0 { (a.0 * b.0).sqrt() } else { 0.5 * b.0 };
                let m = if m > a.0 && m < b.0 { m } else { 0.5 * (a.0 + b.0) };
                if !(m > a.0 && m < b.0) {
                    return None;
                }
                let (c, l) = self.factor(m);
                seen.insert(j, (m, c, l));
            };
            // det(K - sigma M) = det(M) prod (lambda_i - sigma), signed by
            // the parity of the count, scaled by the value at `a`.
            let f = |c: usize, l: f64| {
                let sign = if c % 2 == 0 { 1.0 } else { -1.0 };
                sign * (l - a.2).exp()
            };
            let tol = 0.02 * margin(k);
            // Stopped at an interpolation step below the tolerance too: the
            // estimate needs no more.
            let x = crate::zeroin::brent_accepting(
                |sigma| {
                    let (c, l) = self.factor(sigma);
                    Some(f(c, l))
                },
                |sigma| tol * sigma.abs(),
                |sigma| tol * sigma.abs(),
                (a.0, f(a.1, a.2)),
                (b.0, f(b.1, b.2)),
            )?;
            out.push(((x * (1.0 - 2.0 * tol)).max(a.0), (x * (1.0 + 2.0 * tol)).min(b.0)));
        }
        Some(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Plane;

    #[test]
    fn margins_hold_over_the_reference_table() {
        // The arbitrary-precision table (tests/data/mp_reference.csv): every
        // estimate is an upper bound (to rounding, 1e-12) and its error is
        // within the margin, with the fewest elements the search uses for
        // that mode (`modes = k`) and with the most (`modes = 10`).
        let text = include_str!("../tests/data/mp_reference.csv");
        for line in text.lines().skip(1) {
            let f: Vec<f64> = line.split(',').map(|x| x.parse().unwrap()).collect();
            let p = Problem::new(Plane::OutOfPlane, f[0], f[1], f[2]).unwrap();
            let (k, s) = (f[3] as usize, f[4] * f[4]);
            for modes in [k, 10] {
                let n = elements(&p, modes);
                let est = FiniteElements::new(&p, n).eigenvalues(k, f[0] * f[0], |j| margin(j, n)).unwrap();
                let (lo, hi) = est[k - 1];
                assert!(hi >= s * (1.0 - 1e-12), "{line}: {hi} below {s}");
                assert!(lo * (1.0 - margin(k, n)) < s, "{line}: margin too small, {lo} vs {s}");
            }
        }
    }

    #[test]
    fn upper_bounds_of_the_classical_cantilever() {
        // eta = 0: s_k = beta_k^4 with 1 + cos b cosh b = 0.
        let p = Problem::new(Plane::OutOfPlane, 0.0, 0.0, 0.0).unwrap();
        let est = FiniteElements::new(&p, 24).eigenvalues(3, 0.0, |_| 1e-5).unwrap();
        for (k, b) in
            [1.875_104_068_711_961_f64, 4.694_091_132_974_175, 7.854_757_438_237_613].iter().enumerate()
        {
            let s = b.powi(4);
            // Conforming Rayleigh-Ritz: above the exact value, and close.
            assert!(est[k].1 >= s * (1.0 - 1e-12), "mode {}: {:?} vs {s}", k + 1, est[k]);
            assert!(est[k].0 <= s * (1.0 + 1e-4), "mode {}: {:?} vs {s}", k + 1, est[k]);
        }
    }
}
