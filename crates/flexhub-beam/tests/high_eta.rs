//! Issue 17 / a new user's report (session 12, item 7): up to the exact
//! solver's `eta = 1000` the Stiffened model on a [`Basis::Rotating`]
//! basis at its design `eta` reproduces the exact frequencies to the
//! exact solver's own error estimate plus the round-off of the modal
//! integrals, in both planes, and no Rayleigh-Ritz frequency (rotating
//! bases off their design speed, the static and the enriched basis) falls
//! below the exact one by more than that.
//!
//! Two defects made it fail (both fixed in the crate, see the module docs
//! of `matrices` and `linalg`): the modal integrals' 16 uniform panels
//! missed the rotating modes' boundary layer at the clamp (width
//! `1 / (eta sqrt(g(0)))`: the Rayleigh quotient of the exact first mode
//! came out a relative 1.8e-5 *below* the exact `s` at `eta = 1000`,
//! `-4.3e-3` in the in-plane frequency), and nalgebra's symmetric
//! eigen-solver mixed the nearly diagonal reduced matrix's eigenvectors
//! (the 4-mode in-plane `omega_1` at `eta = 800` 2.2e-4 too high).

#![allow(clippy::needless_range_loop)] // k indexes the exact spectrum and the model's alike

#[path = "support/modal.rs"]
mod modal;

use flexhub_beam::{Basis, Plane};
use flexhub_exact::{frequencies, shape_steps, Problem, Spectrum};

/// Round-off of the Ritz side on a relative error of `s`, beyond the
/// exact shapes' own (below): the modal integrals sum a few hundred
/// positive Gauss terms (relative error `<= points EPSILON`, 336 points
/// at `eta = 1000`) and the backward-stable eigen-solve adds `16 n
/// EPSILON` of the largest eigenvalue to a matrix diagonal to round-off;
/// `1e3 EPSILON` bounds both for `n <= 10`.
const RITZ_ROUND_OFF: f64 = 1e3 * f64::EPSILON;

/// Rounding of the exact mode shapes that the integrals see, relative to
/// `s`: one relative rounding of the state per step of
/// [`flexhub_exact::shape_steps`] (the shape solver's own step count).
/// The evaluation errors are not a perturbation of one function, so they
/// enter the Rayleigh quotient at first order, of either sign: measured
/// `+1.2e-12` of `s` at `eta = 1000`, `alpha = 10`, `mu = 100` (22 400
/// steps, `5e-12` here), `+-4e-14` at `alpha = mu = 0` (560 steps).
fn shape_round_off(p: &Problem, s: f64) -> f64 {
    shape_steps(p, s) as f64 * f64::EPSILON
}

/// The first `modes` frequencies of the Stiffened model (`support/modal.rs`).
fn stiffened(basis: Basis, n: usize, plane: Plane, groups: (f64, f64, f64), modes: usize) -> Vec<f64> {
    modal::stiffened(basis, n, plane, groups, modes).iter().map(|e| e.omega).collect()
}

/// The tolerance on mode `k`'s relative frequency error: the exact
/// solver's estimate of its own (counted twice, an estimate) and the
/// Ritz side's round-off on `s`, amplified in-plane by `s / omega^2`
/// (`omega_in^2 = s - eta^2` cancels that much).
fn tolerance(exact: &Spectrum, k: usize) -> f64 {
    let amplify = exact.s[k] / (exact.omega[k] * exact.omega[k]);
    2.0 * exact.error_estimate[k] + (RITZ_ROUND_OFF + shape_round_off(&exact.problem, exact.s[k])) * amplify
}

const RATIOS: [(f64, f64); 4] = [(0.0, 0.0), (1.0, 0.0), (0.0, 1.0), (10.0, 100.0)];
const ETAS: [f64; 5] = [100.0, 300.0, 600.0, 800.0, 1000.0];

#[test]
fn rotating_basis_reproduces_exact_at_its_design_eta_up_to_1000() {
    let mut worst = 0.0_f64;
    for &(alpha, mu) in &RATIOS {
        for &eta in &ETAS {
            for plane in [Plane::OutOfPlane, Plane::InPlane] {
                let exact = frequencies(&Problem::new(plane, eta, alpha, mu).unwrap(), 4).unwrap();
                for n in [1, 4] {
                    let got = stiffened(Basis::Rotating { design_eta: eta }, n, plane, (eta, alpha, mu), n);
                    for k in 0..n {
                        let rel = (got[k] - exact.omega[k]) / exact.omega[k];
                        let tol = tolerance(&exact, k);
                        println!("alpha {alpha} mu {mu} eta {eta} {plane:?} n {n} mode {}: {rel:+.2e} (tol {tol:.1e})", k + 1);
                        worst = worst.max(rel.abs() / tol);
                        assert!(
                            rel.abs() <= tol,
                            "alpha {alpha} mu {mu} eta {eta} {plane:?} n {n} mode {}: {rel:e} > {tol:e}",
                            k + 1
                        );
                    }
                }
            }
        }
    }
    println!("worst error / tolerance: {worst:.2}");
}

#[test]
fn ritz_frequencies_never_fall_below_exact_at_high_eta() {
    for &(alpha, mu) in &RATIOS {
        for &eta in &[300.0, 1000.0] {
            for plane in [Plane::OutOfPlane, Plane::InPlane] {
                let exact = frequencies(&Problem::new(plane, eta, alpha, mu).unwrap(), 4).unwrap();
                let bases = [
                    Basis::Rotating { design_eta: 0.5 * eta },
                    Basis::Rotating { design_eta: 1000.0 },
                    Basis::Static,
                    Basis::Enriched,
                ];
                for basis in bases {
                    let got = stiffened(basis, 6, plane, (eta, alpha, mu), 4);
                    for k in 0..4 {
                        let rel = (got[k] - exact.omega[k]) / exact.omega[k];
                        let tol = tolerance(&exact, k);
                        println!(
                            "alpha {alpha} mu {mu} eta {eta} {plane:?} {basis:?} mode {}: {rel:+.2e}",
                            k + 1
                        );
                        assert!(rel >= -tol, "below exact: alpha {alpha} mu {mu} eta {eta} {plane:?} {basis:?} mode {}: {rel:e} < -{tol:e}", k + 1);
                    }
                }
            }
        }
    }
}
