//! Measurement: the shift of the in-plane omega_1 at eta = 10 with finite
//! `K = EA l^2 / EI` in the reference beam (ANCF cable, converged in
//! elements by Richardson extrapolation) and in the extensible
//! second-order model (`flexhub_beam`, `ea_ratio`, converged in bending and
//! axial modes; it agrees with an independent extensible beam to <= 3e-7,
//! `flexhub-beam/tests/extensible.rs`).
//!
//! Invariant: the two are different models of the stretch at finite `K`
//! and the test pins where: the shifts agree to first order in `1/K`
//! (their relative difference falls from `K = 1e3` to `1e4`), and at
//! `K = 1e3` and `1e4` they differ by more than both error estimates. The
//! reference's cable element differs from the extensible beam in two
//! places that matter at finite `K` (crate docs of `flexhub_beam::axial`):
//! its bending energy `EI/2 int |r''|^2` also stiffens the stretch
//! gradient `u''`, and its root clamps the slope `r'(0) = e_x`, so the
//! root cannot stretch. Both vanish as `K -> infinity`.
//!
//! `cargo test --release -p flexhub-reference --test axial_shift -- --nocapture`
//! prints the table (about a minute).

use flexhub_beam::{modal_eigen, ModalRequest, Model};
use flexhub_exact::{frequencies, Plane, Problem};

/// The reference's omega_1 at `N = 16, 32, 64` elements: Richardson
/// extrapolation with the observed order and the error estimate
/// `|omega_64 - extrapolated|` (the order is not assumed: the stretch's
/// boundary layers make it pre-asymptotic at large `K`).
fn reference(alpha: f64, mu: f64, k: f64) -> (f64, f64) {
    let p = Problem::new(Plane::InPlane, 10.0, alpha, mu).unwrap();
    let w: Vec<f64> = [16, 32, 64].iter().map(|&n| flexhub_reference::modal(&p, n, k, 1).unwrap()[0].omega).collect();
    let (d1, d2) = (w[1] - w[0], w[2] - w[1]);
    let order = (d1 / d2).abs().log2().max(1.0);
    let extrapolated = w[2] + d2 / (2f64.powf(order) - 1.0);
    (extrapolated, (w[2] - extrapolated).abs())
}

/// The second-order omega_1 with `(n, m)` modes (`k = None`: inextensible).
fn second_order(alpha: f64, mu: f64, k: Option<f64>, n: usize, m: usize) -> f64 {
    let mut r = ModalRequest::new(Plane::InPlane, 10.0);
    r.model = Model::SecondOrder;
    (r.n, r.alpha, r.mu, r.modes, r.ea_ratio, r.axial_modes) = (n, alpha, mu, 1, k, m);
    modal_eigen(&r).unwrap()[0].omega
}

#[test]
fn reference_and_second_order_shifts_with_finite_ea() {
    for (alpha, mu) in [(0.0, 0.0), (0.5, 0.5)] {
        // The inextensible omega_1: the exact solver (the reference's K -> infinity limit).
        let exact = frequencies(&Problem::new(Plane::InPlane, 10.0, alpha, mu).unwrap(), 1).unwrap().omega[0];
        let so_inf = [second_order(alpha, mu, None, 10, 1), second_order(alpha, mu, None, 12, 1)];
        let mut relative = Vec::new();
        for k in [1e3, 1e4, 1e5] {
            let (w_ref, e_ref) = reference(alpha, mu, k);
            let s_ref = w_ref / exact - 1.0;
            let e_ref = e_ref / exact;
            let so = [
                second_order(alpha, mu, Some(k), 10, 8) / so_inf[0] - 1.0,
                second_order(alpha, mu, Some(k), 12, 10) / so_inf[1] - 1.0,
            ];
            let e_so = (so[1] - so[0]).abs();
            let diff = so[1] - s_ref;
            println!(
                "alpha {alpha} mu {mu} K {k:.0e}: reference shift {s_ref:.6e} +- {e_ref:.1e}, \
                 second-order {:.6e} +- {e_so:.1e}, difference {diff:.2e} ({:.1}% of the shift)",
                so[1],
                100.0 * (diff / s_ref).abs()
            );
            assert!(e_so <= 1e-5, "the second-order shift is converged: {e_so}");
            if k < 1e5 {
                assert!(diff.abs() > 2.0 * (e_ref + e_so), "a model difference, not discretisation: {diff}");
            }
            relative.push((diff / s_ref).abs());
        }
        assert!(relative[1] < relative[0], "agreement improves with K: {relative:?}");
    }
}
