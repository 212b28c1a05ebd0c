//! Mode shapes solve the mode equation: `phi'''' - eta^2 (g phi')' - s phi = 0`
//! on (0, 1) with `phi(0) = phi'(0) = 0`, `phi''(1) = 0` and
//! `phi'''(1) - mu (1 + alpha) eta^2 phi'(1) + mu s phi(1) = 0`; they agree
//! with the independent Ritz/FEM eigenvectors (`tests/support`) after the
//! same normalisation (max |phi| = 1, phi(1) > 0); and rotation changes
//! them: the MAC against the non-rotating shape is 1 at eta = 0 and falls
//! as eta grows (seed: "mode shapes at high eta differ markedly").

// Index loops mirror the mode-by-mode formulas they check.
#![allow(clippy::needless_range_loop)]

mod support;

use flexhub_exact::{mac, mode_shape, Plane, Problem};
use support::{fem_adaptive, Beam};

/// Bound on the local growth rate `|phi^(n+1)| / |phi^(n)|`: twice the
/// largest modulus of the characteristic roots of
/// `l^4 - eta^2 g l^2 + eta^2 (alpha + xi) l - s` over the beam.
fn rate(p: &Problem, s: f64) -> f64 {
    let e2 = p.eta * p.eta;
    2.0 * (e2 * p.g(0.0)).sqrt().max((e2 * (1.0 + p.alpha)).cbrt()).max(s.sqrt().sqrt())
}

const CASES: &[(f64, f64, f64, &[usize])] = &[
    (0.0, 0.0, 0.0, &[1, 2, 3, 5, 10]),
    (0.0, 0.0, 2.0, &[1, 4]),
    (5.0, 1.0, 0.5, &[1, 2, 6]),
    (30.0, 0.0, 0.0, &[1, 3, 8]),
    (100.0, 2.0, 1.0, &[1, 5]),
];

#[test]
fn shapes_satisfy_the_ode_and_boundary_conditions() {
    for &(eta, alpha, mu, modes) in CASES {
        let p = Problem::new(Plane::OutOfPlane, eta, alpha, mu).unwrap();
        for &k in modes {
            let shape = mode_shape(&p, k).unwrap();
            let s = shape.s;
            let kappa = rate(&p, s);
            // Central difference of phi''': truncation (h kappa)^2 / 6 relative,
            // rounding eps / (h kappa); h kappa = 1e-3 gives 1.7e-7 and 2e-13.
            let h = 1e-3 / kappa;
            let tol_ode = 1e-6;
            let e2 = eta * eta;
            // Residual relative to the size of the equation's terms over the
            // whole beam: pointwise they may all be small (near the clamp
            // phi ~ xi^2) while the ratio phi^(5) / phi'''' ~ 1/xi is not
            // bounded by kappa there.
            let terms_at = |x: f64| {
                let [f, f1, f2, _] = shape.eval(x);
                let f4 = (shape.eval(x + h)[3] - shape.eval(x - h)[3]) / (2.0 * h);
                [f4, -e2 * p.g(x) * f2, e2 * (alpha + x) * f1, -s * f]
            };
            let xs: Vec<f64> = (1..100).map(|i| i as f64 / 100.0).collect();
            let scale =
                xs.iter().map(|&x| terms_at(x).iter().map(|t| t.abs()).sum::<f64>()).fold(0.0, f64::max);
            for &x in &xs {
                let residual: f64 = terms_at(x).iter().sum();
                assert!(
                    residual.abs() <= tol_ode * scale,
                    "eta {eta} mode {k} xi {x}: residual {:e}",
                    residual / scale
                );
            }
            // Clamp: imposed exactly by construction (rounding only).
            let y0 = shape.eval(0.0);
            assert!(y0[0].abs() <= 1e-13 && y0[1].abs() <= 1e-13 * kappa, "clamp {y0:?}");
            // Free end: one condition fixes the combination, the other holds
            // to the accuracy of the eigenvalue (1e-10), amplified by the
            // O(s d/ds) sensitivity of the end values (<= 1e2): 1e-8 of the
            // size of its terms.
            let y1 = shape.eval(1.0);
            assert!(y1[2].abs() <= 1e-8 * kappa * kappa, "phi''(1) = {}", y1[2]);
            let ct = mu * (1.0 + alpha) * e2;
            let b = [y1[3], -ct * y1[1], mu * s * y1[0]];
            let bscale = b.iter().map(|t| t.abs()).sum::<f64>().max(kappa.powi(3) * 1e-3);
            assert!(b.iter().sum::<f64>().abs() <= 1e-8 * bscale, "B[phi] = {:?}", b);
            // Normalisation.
            assert!(y1[0] > 0.0);
        }
    }
}

#[test]
fn shapes_agree_with_the_independent_ritz_eigenvectors() {
    // Tolerance: the reference is converged to 1e-12 in the eigenvalue;
    // an eigenvector's (energy-norm) error is ~ sqrt of the relative
    // eigenvalue error, 1e-6, times the gap factor lambda_k / min|lambda_k -
    // lambda_j| <= 11 (consecutive frequencies differ by >= 10 %): 1e-5.
    for &(eta, alpha, mu, modes) in CASES {
        let p = Problem::new(Plane::OutOfPlane, eta, alpha, mu).unwrap();
        let beam = Beam::new(eta, alpha, mu);
        let kmax = *modes.iter().max().unwrap();
        let r = fem_adaptive(&beam, Plane::OutOfPlane, kmax, 1e-12, 40);
        for &k in modes {
            let shape = mode_shape(&p, k).unwrap();
            let reference = r.solution.normalised(k);
            let mut worst = 0.0_f64;
            for i in 0..=400 {
                let x = i as f64 / 400.0;
                worst = worst.max((shape.phi(x) - reference(x)[0]).abs());
            }
            assert!(worst <= 1e-5, "eta {eta} alpha {alpha} mu {mu} mode {k}: max |diff| {worst:e}");
        }
    }
}

#[test]
fn mac_is_one_without_rotation_and_falls_with_eta() {
    for k in 1..=3 {
        let at = |eta: f64| mac(&Problem::new(Plane::OutOfPlane, eta, 0.0, 0.0).unwrap(), k).unwrap();
        // Same shape twice, quadrature exact to rounding.
        assert!((at(0.0) - 1.0).abs() <= 1e-12, "mode {k}: {}", at(0.0));
        let mut last = 1.0;
        for eta in [1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0] {
            let m = at(eta);
            assert!(m < last && m > 0.0, "mode {k}: MAC {m} at eta {eta} not below {last}");
            last = m;
        }
    }
}
