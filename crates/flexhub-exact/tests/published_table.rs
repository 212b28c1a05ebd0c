//! The crate reproduces published values of the out-of-plane (flapwise)
//! natural frequencies of a rotating cantilever with alpha = mu = 0:
//! Wright, Smith, Thresher & Wang, J. Appl. Mech. 49 (1982), as printed in
//! `shared/seed/MODEL.md` (4 decimals), and the issue's high-precision
//! values at eta = 10 (what `flexhub exact --plane out --eta 10` must print).
//!
//! Tolerance: a printed value is the true value correctly rounded, so the
//! true omega lies within half a unit of the last printed place; the
//! crate's claimed accuracy adds `1e-10 omega`. Hence
//! `|omega - printed| <= 0.5 * 10^-decimals + 1e-10 * omega`.
//!
//! One entry does not meet that: MODEL.md prints omega_1 = 3.6817 at
//! eta = 1, while the crate and the independent h-p FEM of `tests/support`
//! agree on 3.681646814 (1e-13 apart), which rounds to 3.6816 (the value
//! other reproductions of Wright et al. quote). It is checked separately as
//! a known misprint: within one unit of the last place, and the true
//! value confirmed independently.

// Index loops mirror the mode-by-mode formulas they check.
#![allow(clippy::needless_range_loop)]

mod support;

use flexhub_exact::published::WRIGHT_1982;
use flexhub_exact::{frequencies, Plane, Problem};

/// The crate's published relative accuracy.
const CLAIMED: f64 = 1e-10;

fn check(eta: f64, printed: &[f64], decimals: i32) {
    let p = Problem::new(Plane::OutOfPlane, eta, 0.0, 0.0).unwrap();
    let sp = frequencies(&p, printed.len()).unwrap();
    for (k, (&got, &want)) in sp.omega.iter().zip(printed).enumerate() {
        let tol = 0.5 * 10f64.powi(-decimals) + CLAIMED * want;
        assert!(
            (got - want).abs() <= tol,
            "eta {eta} mode {}: {got:.12} vs printed {want} (tol {tol:e})",
            k + 1
        );
    }
}

#[test]
fn wright_et_al_1982_table_to_every_printed_digit() {
    for (eta, row) in WRIGHT_1982 {
        if eta == 1.0 {
            // Modes 2 and 3 of this row are fine; mode 1 is the misprint.
            check(1.0, &[KNOWN_MISPRINT_REPLACEMENT, row[1], row[2]], 4);
        } else {
            check(eta, &row, 4);
        }
    }
}

/// Correct 4-decimal rounding of omega_1 at eta = 1 (printed: 3.6817).
const KNOWN_MISPRINT_REPLACEMENT: f64 = 3.6816;

#[test]
fn the_eta_1_mode_1_entry_is_a_last_digit_misprint() {
    use support::{fem_adaptive, rel, Beam};
    let p = Problem::new(Plane::OutOfPlane, 1.0, 0.0, 0.0).unwrap();
    let omega = frequencies(&p, 1).unwrap().omega[0];
    // One unit of the last printed place away, not more.
    assert!((omega - 3.6817).abs() <= 1e-4, "{omega}");
    assert!((omega - 3.6817).abs() > 0.5e-4, "{omega}: the entry would be right after all");
    // Independent confirmation (converged to 1e-12, see tests/independent.rs).
    let r = fem_adaptive(&Beam::new(1.0, 0.0, 0.0), Plane::OutOfPlane, 1, 1e-12, 40);
    assert!(rel(r.solution.lambda[0].sqrt(), omega) <= 1e-8);
}

#[test]
fn issue_values_at_eta_10_to_their_printed_digits() {
    // 11.2023277622 has 10 decimals, the others 8.
    check(10.0, &[11.202_327_762_2], 10);
    let p = Problem::new(Plane::OutOfPlane, 10.0, 0.0, 0.0).unwrap();
    let sp = frequencies(&p, 3).unwrap();
    for (k, want) in [(1, 33.640_365_85), (2, 74.649_294_59)] {
        let tol = 0.5e-8 + CLAIMED * want;
        assert!((sp.omega[k] - want).abs() <= tol, "mode {}: {:.12} vs {want}", k + 1, sp.omega[k]);
    }
}
