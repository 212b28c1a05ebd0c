//! Root isolation, polishing and certification.
//!
//! All roots are sought in the in-plane frequency `w = omega_in >= 0`
//! (`s = w^2 + eta^2`), whatever the plane asked for.
//!
//! **Isolation, with its certificate.** Every evaluation of the compound
//! system at `s` also yields `N(s)`, the number of eigenvalues below `s`
//! ([`compound::eigenvalue_count`]: conjugate points of the clamp plus the
//! inertia of the free-end stiffness). A bracket `(a, b)` with
//! `N(a) = k - 1`, `N(b) = k` and a sign change of the determinant holds
//! the `k`-th eigenvalue and no other, so the root polished inside it *is*
//! mode `k`: nothing can be skipped or duplicated. The brackets are placed
//! around cheap estimates (a small finite-element model, private module `estimate`,
//! whose eigenvalues are upper bounds): one probe just above the estimate
//! and one a safe margin below; where the probes do not isolate a root,
//! `w` is doubled and the brackets are bisected on the count. The lowest
//! point needs no evaluation:
//!
//! * **Lower bound.** `d(omega_in^2)/d(eta^2) = (int g phi'^2 - int phi^2 -
//!   mu phi(1)^2) / m(phi) > 0` for every mode (Hellmann-Feynman; the
//!   bracket is positive by Cauchy-Schwarz, `phi(x)^2 <= x int_0^x phi'^2`,
//!   and `g >= (1 - xi^2)/2 + mu`). So every in-plane frequency exceeds the
//!   non-rotating one, which exceeds Dunkerley's lower bound
//!   `1 / (1/omega_b^2 + mu/3)` with `omega_b = 3.5160` (beam alone) and
//!   `3/mu` (tip mass on a massless cantilever): `N = 0` there. This is
//!   also the proof of the seed's periodicity claim: `omega_in^2 > 0`,
//!   i.e. `lambda^2 < 0`.
//!
//! **Polishing.** Brent-Dekker on the determinant inside the certified
//! bracket, to a few ulps: by the `f64` series where its rigorous bound
//! accepts the root, else by the compound method, escalated to
//! double-double where the compound estimate is too large.
//!
//! **Fallback.** Should a count ever be unavailable or inconsistent (none
//! is over the tests), the previous search takes over: a geometric scan
//! with ratio [`SCAN_RATIO`] from the lower bound (consecutive frequencies
//! of modes 1..=11 differ by a ratio of at least about 1.10 over the
//! validated range, tested), each root then certified by the node count of
//! its mode shape (`k - 1` interior nodes, the oscillation property of this
//! self-adjoint problem with positive tension). A failure is a typed error,
//! never a silent answer.

use crate::estimate::{self, FiniteElements};
use crate::problem::check_mode;
use crate::series::DetValue;
pub use crate::zeroin::brent;
use crate::zeroin::brent_accepting;
use crate::{compound, series, shape, ExactError, Problem};

/// Ratio between consecutive scan points in `omega_in`.
pub const SCAN_RATIO: f64 = 1.05;
/// Largest `eta` for which the `f64` series is even tried. Its bound
/// passes [`SERIES_BOUND`] only up to eta = 9.0 (mode 2, alpha = mu = 0;
/// `series_switch_eta` in `tests/independent.rs`), and alpha, mu > 0 raise
/// the tension `eps` that drives its cancellation. Past the limit the
/// compound method is used directly; the limit only saves time (a series
/// root that fails its bound costs more than it saves as a starting point).
pub const SERIES_ETA_LIMIT: f64 = 9.5;
/// Highest mode for which the series is tried: from mode 4 on its bound
/// fails already at eta = 0 (it is 10^2-10^3 pessimistic there).
const SERIES_MODE_LIMIT: usize = 3;
/// Largest *bound* on the relative error of `omega_in` for which the
/// series' root is accepted (half the published 1e-10 target: the running
/// bound is rigorous, and typically 10^2-10^3 above the real error).
pub const SERIES_BOUND: f64 = 5e-11;

/// Largest *estimated* relative frequency error accepted from the `f64`
/// compound method before escalating to double-double (a tenth of the
/// published 1e-10 target, since it is an estimate, not a bound).
pub const COMPOUND_ESTIMATE: f64 = 1e-11;

/// Relative size of the interpolation step at which the root polish
/// stops (a tenth of [`COMPOUND_ESTIMATE`], and counted in full in the
/// error estimate): the superlinear convergence of Brent's interpolation
/// makes the error of the accepted point far smaller than the step.
pub const ACCEPT: f64 = 1e-12;

/// How a frequency was evaluated.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Method {
    /// The seed's Frobenius series about the clamp, in `f64`.
    Series,
    /// The stepped compound-matrix expansion.
    Compound,
    /// The stepped compound-matrix expansion in double-double arithmetic.
    CompoundDd,
}

/// Frequencies of the first modes of one problem: a uniform [`Problem`]
/// (the default) or a [`crate::SectionProblem`] ([`crate::SectionSpectrum`]).
#[derive(Debug, Clone, PartialEq)]
pub struct Spectrum<P = Problem> {
    /// The problem solved.
    pub problem: P,
    /// Nondimensional natural frequencies `omega_k` in the problem's plane,
    /// ascending, mode 1 first (a section problem's in units
    /// `sqrt(EI_0 / (rhoA_0 l^4))`).
    pub omega: Vec<f64>,
    /// Shared eigenvalues `s_k` (`omega_out^2`).
    pub s: Vec<f64>,
    /// Estimated relative error of each `omega_k`.
    pub error_estimate: Vec<f64>,
    /// The method that produced each `omega_k`.
    pub method: Vec<Method>,
    /// What certifies that each `omega_k` is the `k`-th eigenvalue.
    pub certificate: Vec<Certificate>,
}

impl<P> Spectrum<P> {
    /// An empty spectrum of `problem`, room for `modes` roots.
    pub(crate) fn empty(problem: P, modes: usize) -> Self {
        Self {
            problem,
            omega: Vec::with_capacity(modes),
            s: Vec::with_capacity(modes),
            error_estimate: Vec::with_capacity(modes),
            method: Vec::with_capacity(modes),
            certificate: Vec::with_capacity(modes),
        }
    }

    /// Appends the next root: `omega` and its `s`, relative error, method, certificate.
    pub(crate) fn push(
        &mut self,
        (omega, s): (f64, f64),
        rel: f64,
        method: Method,
        certificate: Certificate,
    ) {
        self.omega.push(omega);
        self.s.push(s);
        self.error_estimate.push(rel);
        self.method.push(method);
        self.certificate.push(certificate);
    }
}

/// What certifies that a root is the `k`-th eigenvalue (module docs).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Certificate {
    /// Isolated in a bracket `(a, b)` with eigenvalue counts `k - 1` and `k`.
    EigenvalueCount,
    /// Found by the fallback scan; its mode shape has `k - 1` interior nodes.
    NodeCount,
}

/// Evaluates the determinant as a function of `w = omega_in` by one method.
fn det(problem: &Problem, method: Method, w: f64) -> Option<DetValue> {
    let s = w * w + problem.eta * problem.eta;
    match method {
        Method::Series => series::determinant(problem, s),
        Method::Compound => compound::determinant(problem, s),
        Method::CompoundDd => compound::determinant_dd(problem, w),
    }
}

/// Sign of the determinant at `w`, from the series when its rigorous
/// bound resolves it (cheap), else from the compound method.
fn sign(problem: &Problem, w: f64) -> Option<f64> {
    if problem.eta <= SERIES_ETA_LIMIT {
        if let Some(d) = det(problem, Method::Series, w) {
            if d.value.abs() > d.error {
                return Some(d.value.signum());
            }
        }
    }
    let d = det(problem, Method::Compound, w)?;
    (d.value != 0.0).then(|| d.value.signum())
}

/// Lower bound on `omega_in` of mode 1 (see the module docs).
#[must_use]
pub fn omega_in_lower_bound(mu: f64) -> f64 {
    const OMEGA_B2: f64 = 12.362_363_0; // 3.5160152^2, beam alone
    0.99 * (1.0 / (1.0 / OMEGA_B2 + mu / 3.0)).sqrt()
}

/// Scans for the first `modes` sign changes of the determinant in `w`.
fn brackets(problem: &Problem, modes: usize) -> Result<Vec<(f64, f64)>, ExactError> {
    let lost = |mode: usize, w: f64| ExactError::RootSearch {
        mode,
        eta: problem.eta,
        reason: format!("the determinant's sign could not be resolved at omega_in = {w}"),
    };
    let mut out = Vec::with_capacity(modes);
    let mut w0 = omega_in_lower_bound(problem.mu);
    let mut d0 = sign(problem, w0).ok_or_else(|| lost(1, w0))?;
    // 1.05^2000 covers omega_in up to 1e42 from the lower bound.
    for _ in 0..2000 {
        if out.len() == modes {
            return Ok(out);
        }
        let w1 = w0 * SCAN_RATIO;
        let d1 = sign(problem, w1).ok_or_else(|| lost(out.len() + 1, w1))?;
        if d0 != d1 {
            out.push((w0, w1));
        }
        w0 = w1;
        d0 = d1;
    }
    Err(ExactError::RootSearch {
        mode: out.len() + 1,
        eta: problem.eta,
        reason: "the scan found no root below omega_in = 1e42".into(),
    })
}

/// Brent's method on one method's determinant; `(w, relative error of w)`.
///
/// `ends` may carry the determinant already known at the bracket ends.
fn polish_with(
    problem: &Problem,
    method: Method,
    bracket: (f64, f64),
    ends: Option<(f64, f64)>,
    mode: usize,
) -> Result<(f64, f64), ExactError> {
    polish_by(problem.eta, |w| det(problem, method, w), bracket, ends, mode)
}

/// [`polish_with`] on any determinant `det(w)` of a problem spinning at `eta`.
pub(crate) fn polish_by(
    eta: f64,
    det: impl Fn(f64) -> Option<DetValue>,
    (a, b): (f64, f64),
    ends: Option<(f64, f64)>,
    mode: usize,
) -> Result<(f64, f64), ExactError> {
    let failed =
        |why: &str| ExactError::RootSearch { mode, eta, reason: format!("Brent's method failed: {why}") };
    let mut seen: Vec<(f64, DetValue)> = Vec::with_capacity(16);
    let mut f = |w: f64| {
        let d = det(w)?;
        seen.push((w, d));
        Some(d.value)
    };
    let (fa, fb) = match ends {
        Some(v) => v,
        None => (
            f(a).ok_or_else(|| failed("no value at the bracket"))?,
            f(b).ok_or_else(|| failed("no value at the bracket"))?,
        ),
    };
    // A few ulps of w, or of s = w^2 + eta^2 where that is coarser (small
    // in-plane w at large eta: below it the determinant is rounding noise):
    // the change of w that moves s by its ulp, `eps s / (2 w)`, which as
    // w -> 0 becomes `sqrt(eps s)` (`w^2 = eps s`), never infinite. (Until
    // session 14 it was `eps s / (2 w)` alone, infinite at w = 0: a bracket
    // from w = 0, a section problem's lowest probe, returned w = 0, the
    // pinned root omega_out = eta, omega_in = 0, with no error. Test
    // `many_stations_equal_two` in `tests/nonuniform.rs`.)
    let e2 = eta * eta;
    let tol = |w: f64| {
        let s = w * w + e2;
        let ulp_of_s = (s / (4.0 * w.abs())).min(0.5 * (s / f64::EPSILON).sqrt());
        2.0 * f64::EPSILON * w.abs().max(ulp_of_s)
    };
    // Stop once the interpolation's next correction is below ACCEPT (its
    // error is then far smaller still), without the evaluation that would
    // only shrink the bracket to the ulps of `tol`.
    let accept = |w: f64| ACCEPT * w.abs();
    let w = brent_accepting(&mut f, tol, accept, (a, fa), (b, fb))
        .ok_or_else(|| failed("no sign change or no convergence"))?;
    // Error of the root: |error of D| / |dD/dw| at the evaluated point
    // nearest to `w`, plus the distance to it (a bound on the error of the
    // last correction); the slope by a difference to another evaluated
    // point within 1e-5 w whose value stands well clear of its error (else
    // to a new point 1e-7 w away).
    let at = seen.iter().copied().min_by(|x, y| (x.0 - w).abs().total_cmp(&(y.0 - w).abs()));
    let at = match at {
        Some(p) if (p.0 - w).abs() <= accept(w) => Some(p),
        _ => det(w).map(|d| (w, d)),
    };
    let Some((wa, at)) = at else {
        return Ok((w, f64::INFINITY));
    };
    let near = seen
        .iter()
        .copied()
        .filter(|p| p.0 != wa && (p.0 - w).abs() <= 1e-5 * w && p.1.value.abs() >= 100.0 * p.1.error)
        .min_by(|x, y| (x.0 - w).abs().total_cmp(&(y.0 - w).abs()));
    let near = match near {
        Some(p) => Some(p),
        None => {
            let dw = (w * 1e-7).max(1e-12);
            det(wa + dw).map(|d| (wa + dw, d))
        }
    };
    let Some((wn, dn)) = near else {
        return Ok((w, f64::INFINITY));
    };
    let slope = (dn.value - at.value) / (wn - wa);
    let err_w = at.error.max(dn.error) / slope.abs() + (w - wa).abs() + 2.0 * f64::EPSILON * w;
    Ok((w, err_w / w))
}

/// Factor turning a relative error of `w = omega_in` into one of the
/// frequency in the problem's plane: `w^2 / omega^2`.
fn plane_factor(problem: &Problem, w: f64) -> f64 {
    let s = w * w + problem.eta * problem.eta;
    let omega = problem.omega_from_s(s);
    w * w / (omega * omega)
}

/// A bracket in `w` and, when known, the compound determinant at its ends.
pub(crate) type Bracket = ((f64, f64), Option<(f64, f64)>);

/// Polishes one bracket; returns `(w, relative error of w, method)`.
///
/// By the series when its bound certifies the root; else by the compound
/// method (started in a tight bracket around the series' estimate when
/// that one holds a sign change); and when even that estimate exceeds
/// [`COMPOUND_ESTIMATE`] in the problem's plane, by the compound method in
/// double-double arithmetic. Every root is sought inside `bracket`.
fn polish(
    problem: &Problem,
    (bracket, ends): Bracket,
    mode: usize,
) -> Result<(f64, f64, Method), ExactError> {
    let tight_around = |w: f64, rel: f64, method: Method| -> Bracket {
        let half = (100.0 * rel).clamp(1e-13, 1e-3) * w;
        let tight = ((w - half).max(bracket.0), (w + half).min(bracket.1));
        let lo = det(problem, method, tight.0).map(|d| d.value);
        let hi = det(problem, method, tight.1).map(|d| d.value);
        match (lo, hi) {
            (Some(l), Some(h)) if l != 0.0 && h != 0.0 && (l > 0.0) != (h > 0.0) => (tight, Some((l, h))),
            _ if method == Method::Compound => (bracket, ends),
            _ => (bracket, None),
        }
    };
    let mut start = (bracket, ends);
    if problem.eta <= SERIES_ETA_LIMIT && mode <= SERIES_MODE_LIMIT {
        if let Ok((w, rel)) = polish_with(problem, Method::Series, bracket, None, mode) {
            if rel * plane_factor(problem, w) <= SERIES_BOUND {
                return Ok((w, rel, Method::Series));
            }
            start = tight_around(w, rel, Method::Compound);
        }
    }
    let (w, rel) = polish_with(problem, Method::Compound, start.0, start.1, mode)?;
    if rel * plane_factor(problem, w) <= COMPOUND_ESTIMATE {
        return Ok((w, rel, Method::Compound));
    }
    let start = tight_around(w, rel, Method::CompoundDd);
    let (w, rel) = polish_with(problem, Method::CompoundDd, start.0, start.1, mode)?;
    Ok((w, rel, Method::CompoundDd))
}

/// One point of the isolating search: `w`, the eigenvalue count below it
/// and the compound determinant there (`None` until needed, for the proven
/// lower bound whose count is known to be zero without evaluating).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Probe {
    pub w: f64,
    pub count: usize,
    pub det: Option<f64>,
}

/// What the certified isolation needs of an eigenproblem in the shared
/// eigenvalue `s = w^2 + eta^2`.
pub(crate) trait Certified {
    /// The rotation parameter.
    fn eta(&self) -> f64;
    /// The compound determinant and eigenvalue count at `s`.
    fn evaluate(&self, s: f64) -> Option<compound::Evaluation>;
    /// The lowest probe, whose count of 0 is proven or evaluated, and
    /// points in `s`, ascending, placed around estimates of the first
    /// `modes` eigenvalues (`None` if there are no estimates).
    fn start(&self, modes: usize) -> Option<(Probe, Option<Vec<f64>>)>;
}

impl Certified for Problem {
    fn eta(&self) -> f64 {
        self.eta
    }
    fn evaluate(&self, s: f64) -> Option<compound::Evaluation> {
        compound::evaluate_f64(self, s)
    }
    fn start(&self, modes: usize) -> Option<(Probe, Option<Vec<f64>>)> {
        let lower = Probe { w: omega_in_lower_bound(self.mu), count: 0, det: None };
        let n = estimate::elements(self, modes);
        let est =
            FiniteElements::new(self, n).eigenvalues(modes, self.eta * self.eta, |k| estimate::margin(k, n));
        Some((lower, est.map(|est| estimate::probes(&est, n))))
    }
}

pub(crate) fn probe(problem: &impl Certified, w: f64) -> Option<Probe> {
    let e = problem.evaluate(w * w + problem.eta() * problem.eta())?;
    (e.det.value != 0.0).then_some(Probe { w, count: e.count?, det: Some(e.det.value) })
}

/// Largest number of probes the isolating search may spend before it
/// hands over to the scan (a safeguard, never reached in the tests).
const MAX_PROBES: usize = 120;

/// Isolates each of the first `modes` eigenvalues in a bracket `(a, b)`
/// with `count(a) = k - 1`, `count(b) = k` and a sign change of the
/// determinant: a bracket that provably holds the `k`-th eigenvalue and no
/// other (see [`compound::eigenvalue_count`]). `None` whenever a count is
/// unavailable or inconsistent (counts must not fall as `w` rises, each
/// isolated bracket must show its sign change); the caller then falls back
/// to the scan.
///
/// The probes start at the proven lower bound (count 0, see the module
/// docs) and at two points around each finite-element estimate
/// ([`crate::estimate`], an upper bound of its eigenvalue); should they
/// not isolate every eigenvalue, `w` is doubled until `modes` eigenvalues
/// lie below, and every bracket holding more than one is bisected
/// geometrically.
pub(crate) fn isolate(problem: &impl Certified, modes: usize) -> Option<Vec<Bracket>> {
    let e2 = problem.eta() * problem.eta();
    let (lowest, estimates) = problem.start(modes)?;
    let mut pts = vec![lowest];
    if let Some(est) = estimates {
        for s in est {
            let w = (s - e2).max(0.0).sqrt();
            if w > pts[pts.len() - 1].w {
                pts.push(probe(problem, w)?);
            }
        }
    }
    if pts.windows(2).any(|p| p[1].count < p[0].count) {
        return None;
    }
    while pts[pts.len() - 1].count < modes {
        if pts.len() >= MAX_PROBES {
            return None;
        }
        let next = probe(problem, 2.0 * pts[pts.len() - 1].w)?;
        if next.count < pts[pts.len() - 1].count {
            return None;
        }
        pts.push(next);
    }
    let mut out = Vec::with_capacity(modes);
    for k in 1..=modes {
        loop {
            // The first point with count >= k, and the one before it.
            let j = pts.iter().position(|p| p.count >= k)?;
            let (a, b) = (pts[j - 1], pts[j]);
            if a.count + 1 == k && b.count == k {
                let da = match a.det {
                    Some(d) => d,
                    None => {
                        let p = probe(problem, a.w)?;
                        if p.count != a.count {
                            return None;
                        }
                        pts[j - 1] = p;
                        p.det?
                    }
                };
                let db = b.det?;
                if (da > 0.0) == (db > 0.0) {
                    return None;
                }
                out.push(((a.w, b.w), Some((da, db))));
                break;
            }
            let mid = (a.w * b.w).sqrt();
            if pts.len() >= MAX_PROBES || !(mid > a.w && mid < b.w) {
                return None;
            }
            let p = probe(problem, mid)?;
            if p.count < a.count || p.count > b.count {
                return None;
            }
            pts.insert(j, p);
        }
    }
    Some(out)
}

/// The first `modes` natural frequencies of `problem`.
///
/// Each eigenvalue is isolated by the eigenvalue count
/// ([`compound::eigenvalue_count`]) in a bracket that holds it and no
/// other, then polished inside that bracket: the bracket is the
/// certificate that root `k` is the `k`-th eigenvalue. Should the counts
/// ever be unavailable or inconsistent, the geometric scan from the proven
/// lower bound takes over, and each of its roots is certified instead by
/// the node count of its mode shape (`k - 1` interior nodes).
///
/// # Errors
/// [`ExactError::InvalidParameter`] for a hand-made `problem` outside the
/// range of [`Problem::new`]; [`ExactError::InvalidMode`] for `modes`
/// outside `1..=10`; [`ExactError::RootSearch`] if a root cannot be bracketed, polished or
/// certified; [`ExactError::AccuracyLost`] if even the stable method's
/// error estimate exceeds 1e-10.
pub fn frequencies(problem: &Problem, modes: usize) -> Result<Spectrum, ExactError> {
    problem.validate()?;
    check_mode(modes)?;
    let (found, isolated) = match isolate(problem, modes) {
        Some(found) => (found, true),
        None => (brackets(problem, modes)?.into_iter().map(|b| (b, None)).collect(), false),
    };
    let mut spectrum = Spectrum::empty(*problem, modes);
    for (k, bracket) in found.into_iter().enumerate() {
        let mode = k + 1;
        let (w, rel, method) = polish(problem, bracket, mode)?;
        let s = w * w + problem.eta * problem.eta;
        // Relative error of omega in the asked plane from that of w.
        let omega = problem.omega_from_s(s);
        let rel_omega = rel * w * w / (omega * omega);
        // A NaN estimate is a lost accuracy too, never a pass.
        if rel_omega.is_nan() || rel_omega > 1e-10 {
            return Err(ExactError::AccuracyLost {
                estimate: rel_omega,
                limit: 1e-10,
                method: match method {
                    Method::Series => "series",
                    Method::Compound => "compound",
                    Method::CompoundDd => "compound, double-double",
                },
            });
        }
        if !isolated {
            let nodes = shape::node_count(problem, s);
            if nodes != Some(mode - 1) {
                return Err(ExactError::RootSearch {
                    mode,
                    eta: problem.eta,
                    reason: format!(
                        "certification failed: the mode shape has {nodes:?} interior nodes, expected {}",
                        mode - 1
                    ),
                });
            }
        }
        let certificate = if isolated { Certificate::EigenvalueCount } else { Certificate::NodeCount };
        spectrum.push((omega, s), rel_omega, method, certificate);
    }
    Ok(spectrum)
}
