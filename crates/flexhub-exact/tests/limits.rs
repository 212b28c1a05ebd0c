//! Limits with closed forms. Without rotation (eta = 0) the model is the
//! classical clamped-free Euler-Bernoulli beam, `omega_k = beta_k^2` with
//! `1 + cos b cosh b = 0`; with a tip mass ratio mu the frequency equation
//! becomes `1 + cos b cosh b + mu b (cos b sinh b - sin b cosh b) = 0`
//! (both planes coincide at eta = 0). A tiny rotation changes `s` only at
//! order `eta^2` (Hellmann-Feynman), so eta = 1e-6 is continuous with 0.
//!
//! Tolerances: the closed-form roots are found here by bisection to
//! `1e-15 b` (`1e-13` asked), i.e. `2e-15` on `omega = b^2`. At eta = 0
//! the determinant has no cancellation (series columns O(cosh b) <= 1e7,
//! summed to 1e-18 relative; roots polished until Brent's next step is
//! below `roots::ACCEPT = 1e-12` of the root, and that step is counted in
//! full in the error estimate, while the root's actual error is far
//! smaller, the steps converging superlinearly), so `1e-12` on omega is
//! the polish's own bound; it is tighter than the crate's 1e-10 target on
//! purpose, as the brief asks. Independently, the true error must not
//! exceed the crate's own `error_estimate` (honest reporting).

// Index loops mirror the mode-by-mode formulas they check.
#![allow(clippy::needless_range_loop)]
// Constants are quoted with every digit as printed in the sources.
#![allow(clippy::excessive_precision)]

mod support;

use flexhub_exact::{frequencies, Plane, Problem};
use support::{rel, tip_mass_roots};

/// Classical roots of `1 + cos b cosh b = 0`.
const BETA: [f64; 5] = [
    1.875_104_068_711_961_1,
    4.694_091_132_974_174_6,
    7.854_757_438_237_612_6,
    10.995_540_734_875_467,
    14.137_168_391_046_471,
];

const TOL: f64 = 1e-12;

#[test]
fn closed_form_bisection_reproduces_the_classical_roots() {
    let roots = tip_mass_roots(0.0, 10);
    for (k, b) in BETA.iter().enumerate() {
        assert!(rel(roots[k], *b) <= 4e-16, "beta_{}: {} vs {b}", k + 1, roots[k]);
    }
    // Higher roots approach (2k - 1) pi / 2 with error ~ 2 exp(-b).
    for (k, &b) in roots.iter().enumerate().skip(5) {
        let asym = (2.0 * (k + 1) as f64 - 1.0) * std::f64::consts::FRAC_PI_2;
        assert!((b - asym).abs() <= 3.0 * (-asym).exp(), "beta_{}: {b} vs {asym}", k + 1);
    }
}

#[test]
fn eta_zero_gives_the_classical_cantilever_in_both_planes() {
    let roots = tip_mass_roots(0.0, 10);
    for plane in [Plane::OutOfPlane, Plane::InPlane] {
        let sp = frequencies(&Problem::new(plane, 0.0, 0.0, 0.0).unwrap(), 10).unwrap();
        for k in 0..10 {
            let want = roots[k] * roots[k];
            let err = rel(sp.omega[k], want);
            assert!(err <= TOL, "{plane:?} mode {}: {} vs {want} ({err:e})", k + 1, sp.omega[k]);
            assert!(
                err <= sp.error_estimate[k].max(4.0 * f64::EPSILON),
                "estimate {} below true error {err:e}",
                sp.error_estimate[k]
            );
        }
    }
}

#[test]
fn alpha_has_no_effect_without_rotation() {
    // g only enters multiplied by eta^2.
    let roots = tip_mass_roots(0.0, 10);
    let sp = frequencies(&Problem::new(Plane::OutOfPlane, 0.0, 10.0, 0.0).unwrap(), 10).unwrap();
    for k in 0..10 {
        assert!(rel(sp.omega[k], roots[k] * roots[k]) <= TOL, "mode {}", k + 1);
    }
}

#[test]
fn eta_zero_with_tip_mass_matches_the_closed_form() {
    for &mu in &[0.01, 0.1, 1.0, 10.0, 100.0] {
        let roots = tip_mass_roots(mu, 10);
        let sp = frequencies(&Problem::new(Plane::OutOfPlane, 0.0, 0.5, mu).unwrap(), 10).unwrap();
        for k in 0..10 {
            let want = roots[k] * roots[k];
            let err = rel(sp.omega[k], want);
            assert!(err <= TOL, "mu {mu} mode {}: {} vs {want} ({err:e})", k + 1, sp.omega[k]);
        }
    }
}

#[test]
fn tiny_rotation_is_continuous_with_none() {
    // ds/d(eta^2) = int g phi'^2 / int phi^2 (Hellmann-Feynman) with
    // g <= 1/2 here and int phi'^2 / int phi^2 ~ beta_k^2 for the
    // cantilever modes, so the relative change of s at eta = 1e-6 is
    // ~ 1e-12 / (2 beta_k^2) < 2e-13 (and half that on omega). Allow the
    // two solves' 1e-12 each on top.
    for plane in [Plane::OutOfPlane, Plane::InPlane] {
        let still = frequencies(&Problem::new(plane, 0.0, 0.0, 0.0).unwrap(), 10).unwrap();
        let slow = frequencies(&Problem::new(plane, 1e-6, 0.0, 0.0).unwrap(), 10).unwrap();
        for k in 0..10 {
            let d = rel(slow.omega[k], still.omega[k]);
            assert!(d <= 2.0 * TOL + 1e-13, "{plane:?} mode {}: {d:e}", k + 1);
        }
    }
}
