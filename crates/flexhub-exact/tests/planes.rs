//! In-plane and out-of-plane bending are one eigenproblem in
//! `s = omega_out^2 = omega_in^2 + eta^2` (the in-plane equation differs only
//! by the centrifugal softening terms `-eta^2 phi` and `mu eta^2 phi(1)`,
//! which shift `s`), so for every eta, alpha, mu and mode:
//! `omega_in^2 = omega_out^2 - eta^2`.
//!
//! Both planes are solved by separate calls. Tolerance `1e-12` relative on
//! `s`: the identity is exact, and both calls seek the same root of the
//! same determinant, so the only legitimate difference is the rounding of
//! `omega^2 + eta^2` and of the root polish (a few ulps of `s`); `1e-12`
//! leaves a wide margin yet catches a plane treated as a different
//! problem, which would differ by `~ eta^2 / s >= 1e-6` on this grid.

// Index loops mirror the mode-by-mode formulas they check.
#![allow(clippy::needless_range_loop)]

use flexhub_exact::{frequencies, Plane, Problem};

#[test]
fn in_plane_squared_equals_out_of_plane_squared_minus_eta_squared() {
    let grid: &[(f64, f64, f64)] = &[
        (0.0, 0.0, 0.0),
        (0.5, 2.0, 3.0),
        (3.5160, 0.0, 0.0),
        (5.0, 1.0, 0.1),
        (10.0, 0.0, 0.0),
        (24.0, 10.0, 0.0),
        (40.0, 0.3, 5.0),
        (200.0, 1.0, 0.0),
        (1000.0, 0.0, 0.0),
    ];
    for &(eta, alpha, mu) in grid {
        let out = frequencies(&Problem::new(Plane::OutOfPlane, eta, alpha, mu).unwrap(), 10).unwrap();
        let inp = frequencies(&Problem::new(Plane::InPlane, eta, alpha, mu).unwrap(), 10).unwrap();
        for k in 0..10 {
            let s_out = out.omega[k] * out.omega[k];
            let s_in = inp.omega[k] * inp.omega[k] + eta * eta;
            assert!(
                ((s_in - s_out) / s_out).abs() <= 1e-12,
                "eta {eta} alpha {alpha} mu {mu} mode {}: s_in {s_in} vs s_out {s_out}",
                k + 1
            );
            // The reported shared eigenvalue is the same in both planes.
            assert!(((inp.s[k] - out.s[k]) / out.s[k]).abs() <= 1e-12);
            assert!(inp.omega[k] > 0.0 && inp.omega[k] < out.omega[k] || eta == 0.0);
        }
    }
}
