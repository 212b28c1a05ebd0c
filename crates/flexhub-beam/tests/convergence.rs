//! Invariant: the Stiffened discrete model is a Rayleigh-Ritz
//! approximation of the seed problem (eqs. 8-9), so its frequencies lie
//! above the exact ones of `flexhub-exact` and converge to them as the
//! number of modes `n` grows, at the algebraic rate documented in the
//! README note (about `n^-5` for `eta <= 10`, pre-asymptotic `n^-1.3..-3.3`
//! at `eta = 50` for `n <= 16`), in both planes, for both bases; and the
//! rotating basis reproduces the exact frequencies at its design `eta`.

#![allow(clippy::needless_range_loop)] // index loops mirror the modal equations

#[path = "support/modal.rs"]
mod modal;

use flexhub_beam::{modal_eigen, Basis, ModalRequest, Plane};
use flexhub_exact::{frequencies, Problem};
use modal::stiffened;

struct Errs<'a>(&'a [f64]);
impl std::fmt::LowerExp for Errs<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        for e in self.0 {
            write!(f, " {e:.2e}")?;
        }
        Ok(())
    }
}

/// Relative error of the discrete first frequency.
fn error(basis: Basis, n: usize, plane: Plane, eta: f64, alpha: f64, mu: f64, exact: f64) -> f64 {
    let e = stiffened(basis, n, plane, (eta, alpha, mu), 1);
    assert_eq!(e[0].sigma, 0.0, "stiffened model must be stable (seed eq. 18)");
    (e[0].omega - exact) / exact
}

/// Quadrature and eigen-solver round-off on a relative frequency error,
/// amplified in-plane by `omega_out^2 / omega_in^2`: the Ritz upper bound
/// may be violated by this much.
const ROUND_OFF: f64 = 1e-10;

#[test]
fn stiffened_frequencies_converge_to_exact_in_both_bases_and_planes() {
    let cases = [(0.0, 0.0), (1.0, 0.0), (0.0, 1.0), (0.5, 0.5)];
    for &(alpha, mu) in &cases {
        for &eta in &[0.0, 1.0, 5.0, 10.0, 50.0] {
            for plane in [Plane::OutOfPlane, Plane::InPlane] {
                let exact = frequencies(&Problem::new(plane, eta, alpha, mu).unwrap(), 1).unwrap().omega[0];
                let amplify = if plane == Plane::InPlane { 1.0 + eta * eta / (exact * exact) } else { 1.0 };
                for basis in [Basis::Static, Basis::Rotating { design_eta: 10.0 }] {
                    let ns = [2usize, 4, 8, 16];
                    let errs: Vec<f64> =
                        ns.iter().map(|&n| error(basis, n, plane, eta, alpha, mu, exact)).collect();
                    println!("alpha {alpha} mu {mu} eta {eta:>4} {plane:?} {basis:?}: {:.2e}", Errs(&errs));
                    let floor = ROUND_OFF * amplify;
                    for (k, e) in errs.iter().enumerate() {
                        assert!(*e > -floor, "below the Ritz bound: n = {}, err = {e:e}", ns[k]);
                    }
                    // Converged cases (eta = 0 static, eta = design rotating) sit at round-off.
                    let resolved = errs[1] > 1e3 * floor;
                    if !resolved {
                        assert!(errs.iter().all(|e| e.abs() < 1e3 * floor), "{:e}", Errs(&errs));
                        continue;
                    }
                    // Documented rate: doubling n gains at least 2^3 for eta <= 10 and
                    // 2^1 at eta = 50 (measured: 2^3.4..2^5 and 2^1.3..2^3.3).
                    let gain = if eta <= 10.0 { 8.0 } else { 2.0 };
                    for w in 1..errs.len() - 1 {
                        if errs[w + 1] > 1e3 * floor {
                            assert!(
                                errs[w] / errs[w + 1] > gain,
                                "rate too low between n = {} and {}: {:e}",
                                ns[w],
                                ns[w + 1],
                                Errs(&errs)
                            );
                        }
                    }
                }
            }
        }
    }
}

#[test]
fn rotating_basis_reproduces_exact_at_its_design_eta() {
    for &(alpha, mu) in &[(0.0, 0.0), (1.0, 0.0), (0.0, 1.0), (2.0, 0.3)] {
        for &eta in &[1.0, 5.0, 10.0, 50.0] {
            let mut r = ModalRequest::new(Plane::OutOfPlane, eta);
            r.basis = Basis::Rotating { design_eta: eta };
            r.n = 4;
            r.alpha = alpha;
            r.mu = mu;
            for plane in [Plane::OutOfPlane, Plane::InPlane] {
                r.plane = plane;
                let exact = frequencies(&Problem::new(plane, eta, alpha, mu).unwrap(), 4).unwrap();
                let got = modal_eigen(&r).unwrap();
                for k in 0..4 {
                    let amplify =
                        if plane == Plane::InPlane { exact.s[k] / exact.omega[k].powi(2) } else { 1.0 };
                    let rel = (got[k].omega - exact.omega[k]).abs() / exact.omega[k];
                    assert!(rel < ROUND_OFF * amplify, "mode {} eta {eta} {plane:?}: {rel:e}", k + 1);
                }
            }
        }
    }
}

/// Worst relative error of `omega_1`, `omega_2` (both planes) of the
/// Stiffened model on `basis` with `n` modes over the range
/// `eta <= 10`, `alpha, mu <= 1`; each error is also checked against the
/// Ritz bound.
fn worst_low_pair(basis: Basis, n: usize) -> f64 {
    let mut worst = 0.0_f64;
    for &alpha in &[0.0, 0.5, 1.0] {
        for &mu in &[0.0, 0.5, 1.0] {
            for &eta in &[0.0, 1.0, 2.0, 3.0, 5.0, 7.0, 10.0] {
                for plane in [Plane::OutOfPlane, Plane::InPlane] {
                    let exact = frequencies(&Problem::new(plane, eta, alpha, mu).unwrap(), 2).unwrap();
                    let got = stiffened(basis, n, plane, (eta, alpha, mu), 2);
                    for k in 0..2 {
                        let amplify = exact.s[k] / exact.omega[k].powi(2);
                        let e = (got[k].omega - exact.omega[k]) / exact.omega[k];
                        assert!(e > -ROUND_OFF * amplify, "below the Ritz bound: {basis:?} n = {n}: {e:e}");
                        worst = worst.max(e);
                    }
                }
            }
        }
    }
    worst
}

/// Issue 16 item 3: the spin-agnostic enriched basis at `n = 8` holds
/// every `omega_1`, `omega_2` within 1e-4 for `eta <= 10`, `alpha, mu <=
/// 1` (the static basis: 1.8e-3 at `eta = 10`, `mu = 1`, in-plane), and
/// the module docs' figures hold: within 1e-5 at `n = 8` and 1e-6 at
/// `n = 10` (measured 6.9e-6 and 6.9e-7), each step of two modes gaining
/// at least a factor 5 (measured 10-40) from `n = 4`.
#[test]
fn enriched_basis_holds_the_two_lowest_frequencies_to_1e_4_at_eight_modes() {
    let ns = [4usize, 6, 8, 10];
    let enriched: Vec<f64> = ns.iter().map(|&n| worst_low_pair(Basis::Enriched, n)).collect();
    let fixed = worst_low_pair(Basis::Static, 8);
    println!("enriched n = {ns:?}: {:.2e}; static n = 8: {fixed:.2e}", Errs(&enriched));
    assert!(enriched[2] < 1e-4, "issue 16's target at n = 8: {:e}", enriched[2]);
    assert!(enriched[2] < 1e-5 && enriched[3] < 1e-6, "documented figures: {:e}", Errs(&enriched));
    for w in enriched.windows(2) {
        assert!(w[0] / w[1] > 5.0, "rate too low: {:e}", Errs(&enriched));
    }
    assert!(fixed > 10.0 * enriched[2], "the static basis should be far worse: {fixed:e}");
}
