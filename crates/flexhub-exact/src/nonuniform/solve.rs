//! Certified frequencies of a section problem: the uniform solver's
//! isolation (eigenvalue counts around finite-element estimates) and
//! Brent polish, on the variable-section compound determinant.

use super::transfer::{transfers, Transfer};
use super::{compound, SectionProblem};
use crate::compound::Evaluation;
use crate::estimate::{self, FiniteElements};
use crate::problem::check_mode;
use crate::roots::{
    isolate, polish_by, probe, Certificate, Certified, Method, Probe, Spectrum, COMPOUND_ESTIMATE,
};
use crate::ExactError;
use std::cell::OnceCell;

/// Frequencies of the first modes of a section problem (every root
/// isolated by the eigenvalue count: there is no fallback; methods
/// [`Method::Compound`], or [`Method::CompoundDd`] where `f64` did not
/// reach the accuracy target).
pub type SectionSpectrum = Spectrum<SectionProblem>;

/// Estimating mesh: every station, each piece between stations split
/// evenly into elements no longer than `1 / n` (so the model is at least
/// as fine as `n` uniform elements, and no element straddles a kink of the
/// table), and a geometric grading into the clamp's boundary layer (as the
/// uniform estimate's mesh).
fn mesh(p: &SectionProblem, n: usize) -> Vec<f64> {
    let layer = if p.eta() > 0.0 { 1.0 / (p.eta() * p.g[0].sqrt()) } else { 1.0 };
    let mut x = vec![0.0];
    for pair in p.x.windows(2) {
        let pieces = ((pair[1] - pair[0]) * n as f64).ceil().max(1.0) as usize;
        x.extend((1..=pieces).map(|i| pair[0] + (pair[1] - pair[0]) * i as f64 / pieces as f64));
    }
    let mut h = 0.1 * layer;
    while h < 1.0 / n as f64 {
        x.push(h);
        h *= 2.0;
    }
    x.sort_by(f64::total_cmp);
    x.dedup_by(|b, a| *b - *a < 1e-9);
    let last = x.len() - 1;
    x[last] = 1.0;
    x
}

/// One solve's sweeps of a section problem: the problem, and the transfer
/// matrices of its short segments ([`super::transfer`]), built once the
/// estimates have placed the probes (up to the highest of them).
struct Sweep<'a> {
    problem: &'a SectionProblem,
    transfers: OnceCell<Vec<Option<Transfer>>>,
}

impl Sweep<'_> {
    fn transfers(&self) -> &[Option<Transfer>] {
        self.transfers.get().map_or(&[], Vec::as_slice)
    }
}

impl Certified for Sweep<'_> {
    fn eta(&self) -> f64 {
        self.problem.eta()
    }

    fn evaluate(&self, s: f64) -> Option<Evaluation> {
        compound::evaluate(self.problem, s, self.transfers())
    }

    fn start(&self, modes: usize) -> Option<(Probe, Option<Vec<f64>>)> {
        let start = self.problem.start(modes)?;
        if let (_, Some(probes)) = &start {
            let p = self.problem;
            let e2 = p.eta() * p.eta();
            let top = probes.iter().copied().fold(e2, f64::max);
            // Set once, in the solve's one call of `start`.
            let _ = self.transfers.set(transfers(&p.segments, &p.x, e2, top));
        }
        Some(start)
    }
}

impl SectionProblem {
    /// [`Certified::start`] of a section problem: the finite-element
    /// estimates' probes, or a point with count 0 to start the search.
    fn start(&self, modes: usize) -> Option<(Probe, Option<Vec<f64>>)> {
        let e2 = self.eta() * self.eta();
        let n = 10 + 2 * modes + (self.eta() / 20.0).min(50.0) as usize;
        let coefficients = |xi: f64| {
            let j = self.segment(xi);
            (self.stiffness_in(j, xi).0, self.mass_in(j, xi).0, e2 * self.tension_in(j, xi))
        };
        let x = mesh(self, n);
        // The margins follow the longest element (as fine as `fine`
        // uniform ones; at least `n`, more where the stations are dense).
        let longest = x.windows(2).map(|p| p[1] - p[0]).fold(0.0, f64::max);
        let fine = ((1.0 / longest).floor() as usize).max(n);
        let model = FiniteElements::assemble(&x, coefficients, self.mu());
        let est = model.eigenvalues(modes, e2, |k| estimate::margin(k, fine));
        // Every s_k exceeds eta^2 (w = 0): the Rayleigh quotient's tension
        // term alone is at least eta^2, since `int m u^2 + mu u(1)^2 <=
        // int g u'^2` for clamped `u` (Cauchy-Schwarz, `u(x)^2 <= x int_0^x
        // u'^2`, and `g(t) >= int_t^1 m x dx + mu (1 + alpha)`). So w = 0 has
        // count 0 without an evaluation, and is evaluated only should it
        // end a bracket (when the probes miss mode 1).
        if let Some(e) = est {
            return Some((Probe { w: 0.0, count: 0, det: None }, Some(estimate::probes(&e, fine))));
        }
        // No estimates: a point with count 0 below w = 1 by halving, as the
        // start of the doubling search.
        let mut w = 0.5;
        for _ in 0..60 {
            let p = probe(&Sweep { problem: self, transfers: OnceCell::new() }, w)?;
            if p.count == 0 {
                return Some((p, None));
            }
            w *= 0.5;
        }
        None
    }
}

/// The first `modes` natural frequencies of a section problem.
///
/// Each eigenvalue is isolated in a bracket whose eigenvalue counts
/// (`k - 1` and `k`, [`compound::eigenvalue_count`]) prove that it holds
/// mode `k` and no other, then polished by Brent's method on the compound
/// determinant; where the determinant's own rounding estimate exceeds
/// `1e-11` relative in the asked plane, the root is re-polished in
/// double-double.
///
/// ```
/// use flexhub_exact::{nonuniform, Plane, Section, SectionProblem};
/// // Breadth-tapered cantilever, root twice as wide as the tip, not spinning.
/// let s = Section::new(vec![0.0, 1.0], vec![1.0, 0.5], vec![1.0, 0.5], vec![1.0, 0.5])?;
/// let p = SectionProblem::new(Plane::OutOfPlane, 0.0, 0.0, 0.0, &s)?;
/// let spectrum = nonuniform::frequencies(&p, 3)?;
/// assert!((spectrum.omega[0] - 4.31).abs() < 0.01);
/// # Ok::<(), flexhub_exact::ExactError>(())
/// ```
///
/// # Errors
/// [`ExactError::InvalidMode`] for `modes` outside `1..=10`;
/// [`ExactError::RootSearch`] if a count is unavailable or inconsistent
/// (no fallback: a failed certificate is an error, never a guess);
/// [`ExactError::AccuracyLost`] if even the double-double estimate
/// exceeds `1e-10`.
pub fn frequencies(problem: &SectionProblem, modes: usize) -> Result<SectionSpectrum, ExactError> {
    check_mode(modes)?;
    let eta = problem.eta();
    let sweep = Sweep { problem, transfers: OnceCell::new() };
    let brackets = isolate(&sweep, modes).ok_or_else(|| ExactError::RootSearch {
        mode: 1,
        eta,
        reason: "the eigenvalue counts could not isolate the roots".into(),
    })?;
    let mut out = SectionSpectrum::empty(problem.clone(), modes);
    for (k, (bracket, ends)) in brackets.into_iter().enumerate() {
        let mode = k + 1;
        let f64_det = |w: f64| sweep.evaluate(w * w + eta * eta).map(|e| e.det);
        let (mut w, mut rel) = polish_by(eta, f64_det, bracket, ends, mode)?;
        let mut method = Method::Compound;
        let factor = |w: f64| {
            let omega = problem.omega_from_s(w * w + eta * eta);
            w * w / (omega * omega)
        };
        if rel * factor(w) > COMPOUND_ESTIMATE {
            let dd = |w: f64| compound::determinant_dd(problem, w);
            (w, rel) = polish_by(eta, dd, bracket, None, mode)?;
            method = Method::CompoundDd;
        }
        let rel_omega = rel * factor(w);
        // A NaN estimate (w = 0 gives `inf * 0`) is a lost
        // accuracy too, never a pass.
        if rel_omega.is_nan() || rel_omega > 1e-10 {
            return Err(ExactError::AccuracyLost {
                estimate: rel_omega,
                limit: 1e-10,
                method: "compound, variable section",
            });
        }
        let s = w * w + eta * eta;
        out.push((problem.omega_from_s(s), s), rel_omega, method, Certificate::EigenvalueCount);
    }
    Ok(out)
}
