//! Root bracketing, polishing and certification.
//!
//! All roots are sought in the in-plane frequency `w = omega_in >= 0`
//! (`s = w^2 + eta^2`), whatever the plane asked for, because in that
//! variable two facts give a safe scan:
//!
//! * **Lower bound.** `d(omega_in^2)/d(eta^2) = (int g phi'^2 - int phi^2 -
//!   mu phi(1)^2) / m(phi) > 0` for every mode (Hellmann-Feynman; the
//!   bracket is positive by Cauchy-Schwarz, `phi(x)^2 <= x int_0^x phi'^2`,
//!   and `g >= (1 - xi^2)/2 + mu`). So every in-plane frequency exceeds the
//!   non-rotating one, which exceeds Dunkerley's lower bound
//!   `1 / (1/omega_b^2 + mu/3)` with `omega_b = 3.5160` (beam alone) and
//!   `3/mu` (tip mass on a massless cantilever). This is also the proof of
//!   the seed's periodicity claim: `omega_in^2 > 0`, i.e. `lambda^2 < 0`.
//! * **Separation.** Consecutive frequencies of modes 1..=11 differ by a
//!   ratio of at least about 1.10 over the validated range (tested), so
//!   a geometric scan with ratio [`SCAN_RATIO`] cannot put two roots in one
//!   interval; if it ever did, certification below catches it.
//!
//! Each sign change is polished by Brent's method (`roots` crate) to the
//! bracket width of a few ulps. Each root is then **certified**: the mode
//! shape of root `k` must have exactly `k - 1` interior nodes (the
//! oscillation property of this self-adjoint problem with positive
//! tension). A failure is a typed error, never a silent answer.

use crate::problem::check_mode;
use crate::series::DetValue;
use crate::{compound, series, shape, ExactError, Problem};
use roots::{find_root_brent, Convergency};

/// Ratio between consecutive scan points in `omega_in`.
pub const SCAN_RATIO: f64 = 1.05;
/// Largest `eta` for which the `f64` series is even tried (past it the
/// running bound always exceeds [`SERIES_BOUND`]; this only saves time).
pub const SERIES_ETA_LIMIT: f64 = 25.0;
/// Largest *bound* on the relative error of `omega_in` for which the
/// series' root is accepted (half the published 1e-10 target: the running
/// bound is rigorous, and typically 10^2-10^3 above the real error).
pub const SERIES_BOUND: f64 = 5e-11;

/// Largest *estimated* relative frequency error accepted from the `f64`
/// compound method before escalating to double-double (a tenth of the
/// published 1e-10 target, since it is an estimate, not a bound).
pub const COMPOUND_ESTIMATE: f64 = 1e-11;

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

/// Frequencies of the first modes of one problem.
#[derive(Debug, Clone, PartialEq)]
pub struct Spectrum {
    /// The problem solved.
    pub problem: Problem,
    /// Nondimensional natural frequencies `omega_k` in the problem's plane,
    /// ascending, mode 1 first.
    pub omega: Vec<f64>,
    /// Shared eigenvalues `s_k` (`omega_out^2`).
    pub s: Vec<f64>,
    /// Estimated relative error of each `omega_k`.
    pub error_estimate: Vec<f64>,
    /// The method that produced each `omega_k`.
    pub method: Vec<Method>,
}

struct RelativeConvergency;

impl Convergency<f64> for RelativeConvergency {
    fn is_root_found(&mut self, y: f64) -> bool {
        y == 0.0
    }
    fn is_converged(&mut self, x1: f64, x2: f64) -> bool {
        (x1 - x2).abs() <= 4.0 * f64::EPSILON * x1.abs().max(x2.abs())
    }
    fn is_iteration_limit_reached(&mut self, iter: usize) -> bool {
        iter > 200
    }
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
fn polish_with(
    problem: &Problem,
    method: Method,
    (a, b): (f64, f64),
    mode: usize,
) -> Result<(f64, f64), ExactError> {
    let f = |w: f64| det(problem, method, w).map_or(f64::NAN, |d| d.value);
    let w = find_root_brent(a, b, f, &mut RelativeConvergency).map_err(|e| ExactError::RootSearch {
        mode,
        eta: problem.eta,
        reason: format!("Brent's method failed: {e}"),
    })?;
    // Error of the root: |error of D| / |dD/dw|, slope by central difference.
    let dw = (w * 1e-7).max(1e-12);
    let (lo, hi, at) = (det(problem, method, w - dw), det(problem, method, w + dw), det(problem, method, w));
    let (Some(lo), Some(hi), Some(at)) = (lo, hi, at) else {
        return Ok((w, f64::INFINITY));
    };
    let slope = (hi.value - lo.value) / (2.0 * dw);
    let err_w = at.error.max(lo.error).max(hi.error) / slope.abs() + 2.0 * f64::EPSILON * w;
    Ok((w, err_w / w))
}

/// Factor turning a relative error of `w = omega_in` into one of the
/// frequency in the problem's plane: `w^2 / omega^2`.
fn plane_factor(problem: &Problem, w: f64) -> f64 {
    let s = w * w + problem.eta * problem.eta;
    let omega = problem.omega_from_s(s);
    w * w / (omega * omega)
}

/// Polishes one bracket; returns `(w, relative error of w, method)`.
///
/// By the series when its bound certifies the root; else by the compound
/// method (started in a tight bracket around the series' estimate when
/// that one holds a sign change); and when even that estimate exceeds
/// [`COMPOUND_ESTIMATE`] in the problem's plane, by the compound method in
/// double-double arithmetic.
fn polish(problem: &Problem, bracket: (f64, f64), mode: usize) -> Result<(f64, f64, Method), ExactError> {
    let tight_around = |w: f64, rel: f64, bracket: (f64, f64), method: Method| {
        let half = (100.0 * rel).clamp(1e-13, 1e-3) * w;
        let tight = ((w - half).max(bracket.0), (w + half).min(bracket.1));
        let sl = det(problem, method, tight.0).map(|d| d.value.signum());
        let sh = det(problem, method, tight.1).map(|d| d.value.signum());
        if matches!((sl, sh), (Some(l), Some(h)) if l != h) {
            tight
        } else {
            bracket
        }
    };
    let mut start = bracket;
    if problem.eta <= SERIES_ETA_LIMIT {
        if let Ok((w, rel)) = polish_with(problem, Method::Series, bracket, mode) {
            if rel * plane_factor(problem, w) <= SERIES_BOUND {
                return Ok((w, rel, Method::Series));
            }
            start = tight_around(w, rel, bracket, Method::Compound);
        }
    }
    let (w, rel) = polish_with(problem, Method::Compound, start, mode)?;
    if rel * plane_factor(problem, w) <= COMPOUND_ESTIMATE {
        return Ok((w, rel, Method::Compound));
    }
    let start = tight_around(w, rel, bracket, Method::CompoundDd);
    let (w, rel) = polish_with(problem, Method::CompoundDd, start, mode)?;
    Ok((w, rel, Method::CompoundDd))
}

/// The first `modes` natural frequencies of `problem`.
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
    let found = brackets(problem, modes)?;
    let mut spectrum = Spectrum {
        problem: *problem,
        omega: Vec::with_capacity(modes),
        s: Vec::with_capacity(modes),
        error_estimate: Vec::with_capacity(modes),
        method: Vec::with_capacity(modes),
    };
    for (k, bracket) in found.into_iter().enumerate() {
        let mode = k + 1;
        let (w, rel, method) = polish(problem, bracket, mode)?;
        let s = w * w + problem.eta * problem.eta;
        // Relative error of omega in the asked plane from that of w.
        let omega = problem.omega_from_s(s);
        let rel_omega = rel * w * w / (omega * omega);
        if rel_omega > 1e-10 {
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
        spectrum.omega.push(omega);
        spectrum.s.push(s);
        spectrum.error_estimate.push(rel_omega);
        spectrum.method.push(method);
    }
    Ok(spectrum)
}
