//! Measurement: the shift of the in-plane omega_1 at eta = 10 with finite
//! `K = EA l^2 / EI` (relative to the inextensible omega_1) in the
//! reference beam (converged in elements by Richardson extrapolation), in
//! an independent extensible beam (`flexhub-beam/tests/support/
//! extensible_beam.rs`: a Green-strain bar linearised about its steady
//! stretch, Galerkin on Legendre polynomials) and in the extensible
//! second-order model (converged in bending and axial modes on
//! `Basis::Polynomial`).
//!
//! Invariant (issue 16's done-means): both models bend with the rate of
//! turn of the tangent (`BendingLaw::Rotation`, theory T3; the
//! second-order model's S7, `flexhub_beam::axial`), and the three shifts
//! agree to within their error estimates and to `1e-5`, for `K = 1e3,
//! 1e4, 1e5` and `alpha = mu` in `{0, 0.5}`. The model's other law,
//! `BendingLaw::Transverse` (`EI/2 int v''^2`, not scaled by the stretch,
//! which it had before), would be 30 % of the shift off at `alpha = mu =
//! 0` and 8 % at `0.5`: the test also asserts that gap exceeds the
//! estimates, so the agreement is not one of insensitive numbers.
//!
//! `cargo test --release -p flexhub-reference --test axial_shift -- --nocapture`
//! prints the table (about 10 s); add `-- --ignored` for the Kane
//! spin-up with `K = 1e4` (about 1 minute).

#[path = "../../flexhub-beam/tests/support/extensible_beam.rs"]
mod extensible_beam;

use extensible_beam::{independent, BendingLaw};
use flexhub_beam::{modal_eigen, Basis, ModalRequest, Model};
use flexhub_exact::{frequencies, Plane, Problem};

/// The reference's omega_1 at `N = 16, 32, 64` elements: Richardson
/// extrapolation with the observed order and the error estimate
/// `|omega_64 - extrapolated|` (the order is not assumed: the stretch's
/// gradient makes it pre-asymptotic at large `K`).
fn reference(alpha: f64, mu: f64, k: f64) -> (f64, f64) {
    let p = Problem::new(Plane::InPlane, 10.0, alpha, mu).unwrap();
    let w: Vec<f64> =
        [16, 32, 64].iter().map(|&n| flexhub_reference::modal(&p, n, k, 1).unwrap()[0].omega).collect();
    let (d1, d2) = (w[1] - w[0], w[2] - w[1]);
    let order = (d1 / d2).abs().log2().max(1.0);
    let extrapolated = w[2] + d2 / (2f64.powf(order) - 1.0);
    (extrapolated, (w[2] - extrapolated).abs())
}

/// The second-order omega_1 with `(n, m)` modes on the polynomial basis
/// (`k = None`: inextensible).
fn second_order(alpha: f64, mu: f64, k: Option<f64>, n: usize, m: usize) -> f64 {
    let mut r = ModalRequest::new(Plane::InPlane, 10.0);
    r.model = Model::SecondOrder;
    r.basis = Basis::Polynomial;
    (r.n, r.alpha, r.mu, r.modes, r.ea_ratio, r.axial_modes) = (n, alpha, mu, 1, k, m);
    modal_eigen(&r).unwrap()[0].omega
}

/// The independent beam's shift with `law` at 10 and 12 functions per
/// field: the finer one and their difference (its error estimate).
fn extensible(alpha: f64, mu: f64, k: f64, law: BendingLaw) -> (f64, f64) {
    let shift = |basis| {
        let w = |k| independent(Plane::InPlane, 10.0, alpha, mu, k, basis, law);
        w(Some(k)) / w(None) - 1.0
    };
    let (coarse, fine) = (shift(10), shift(12));
    (fine, (fine - coarse).abs())
}

#[test]
fn the_shifts_of_the_reference_the_extensible_beam_and_the_second_order_model() {
    for (alpha, mu) in [(0.0, 0.0), (0.5, 0.5)] {
        // The inextensible omega_1: the exact solver (the reference's K -> infinity limit).
        let exact = frequencies(&Problem::new(Plane::InPlane, 10.0, alpha, mu).unwrap(), 1).unwrap().omega[0];
        let so_inf = [second_order(alpha, mu, None, 10, 1), second_order(alpha, mu, None, 12, 1)];
        for k in [1e3, 1e4, 1e5] {
            let (w_ref, e_ref) = reference(alpha, mu, k);
            let (s_ref, e_ref) = (w_ref / exact - 1.0, e_ref / exact);
            let (s_rot, e_rot) = extensible(alpha, mu, k, BendingLaw::Rotation);
            let (s_tr, e_tr) = extensible(alpha, mu, k, BendingLaw::Transverse);
            let so = [
                second_order(alpha, mu, Some(k), 10, 8) / so_inf[0] - 1.0,
                second_order(alpha, mu, Some(k), 12, 10) / so_inf[1] - 1.0,
            ];
            let (s_so, e_so) = (so[1], (so[1] - so[0]).abs());
            println!(
                "alpha {alpha} mu {mu} K {k:.0e}: reference {s_ref:.7e} +- {e_ref:.1e}, extensible beam \
                 (rotation) {s_rot:.7e} +- {e_rot:.1e}, second order {s_so:.7e} +- {e_so:.1e}, extensible \
                 beam (transverse) {s_tr:.7e} +- {e_tr:.1e}"
            );
            let agreement = (s_ref - s_rot).abs();
            println!("  reference - extensible beam (rotation): {agreement:.1e}");
            assert!(agreement <= 2.0 * (e_ref + e_rot) + 1e-9 && agreement <= 1e-5, "{agreement}");
            let (gap, to_beam) = (s_so - s_ref, s_so - s_rot);
            println!(
                "  second order - reference: {gap:.1e}; second order - extensible beam (rotation): \
                 {to_beam:.1e}; the other law's gap {:.1} % of the shift",
                100.0 * ((s_tr - s_rot) / s_rot).abs()
            );
            assert!(gap.abs() <= 2.0 * (e_so + e_ref) + 1e-9 && gap.abs() <= 1e-5, "{gap}");
            assert!(to_beam.abs() <= 2.0 * (e_so + e_rot) + 1e-9 && to_beam.abs() <= 1e-5, "{to_beam}");
            assert!((s_tr - s_rot).abs() > 2.0 * (e_tr + e_rot + e_so + e_ref), "the law is resolved");
        }
    }
}

/// The Kane spin-up (`Omega_s = 6`, `dt = 1 ms`) with `K = 1e4`: the peak
/// tip deflection deepens with the stretch in both models, the
/// second-order model's move converged in modes (`n = 8 -> 10`, polynomial
/// basis) and the reference's in elements (`N = 16 -> 32`; its move is
/// taken from `K = 1e7`, which still carries `1e4/1e7` of the move at
/// first order in `1/K`, so it is divided by `1 - 1e-3`), and the two
/// moves agree to within both estimates (the models share the bending
/// law; before it, the peaks differed by 3.0e-4 relative).
#[test]
#[ignore = "measurement, about 1 minute"]
fn kane_peak_with_finite_ea() {
    let scene =
        flexhub_beam::Scene::from_path(concat!(env!("CARGO_MANIFEST_DIR"), "/../../models/kane.toml"))
            .unwrap()
            .with_omega_s(6.0);
    let t_end = scene.spinup.t_end;
    let peak = |rows: &[flexhub_beam::SpinUpRow]| flexhub_beam::peak_tip_inplane(rows);
    let so = |n, k: Option<f64>| {
        let mut b = scene.beam_builder().modes(n).model(Model::SecondOrder).basis(Basis::Polynomial);
        if let Some(k) = k {
            b = b.ea_ratio(k);
        }
        let beam =
            b.integrator(flexhub_beam::Integrator::ImplicitMidpoint).allow_divergence(true).build().unwrap();
        peak(&flexhub_beam::spinup_of(beam, &scene.profile(), scene.spinup.gravity, 1e-3, t_end).unwrap())
    };
    let reference = |n, k| {
        peak(
            &flexhub_reference::ReferenceBeam::new(scene.beam)
                .elements(n)
                .ea_ratio(k)
                .spinup(&scene.profile(), 1e-3, t_end)
                .unwrap(),
        )
    };
    let (s8, s10, so_inf) = (so(8, Some(1e4)), so(10, Some(1e4)), so(10, None));
    let (r16, r32) = (reference(16, 1e4), reference(32, 1e4));
    let (r16_inf, r32_inf) = (reference(16, 1e7), reference(32, 1e7));
    let (e_so, e_ref) = ((s10 - s8).abs(), (r32 - r16).abs() + (r32_inf - r16_inf).abs());
    let (shift_so, shift_ref) = (s10 - so_inf, (r32 - r32_inf) / (1.0 - 1e4 / 1e7));
    println!(
        "Kane Omega_s = 6, K = 1e4: peak second-order {s10:.8} m (+-{e_so:.1e}; inextensible {so_inf:.8}), \
         reference {r32:.8} m (+-{e_ref:.1e}; K = 1e7: {r32_inf:.8}); shifts {shift_so:.3e} / {shift_ref:.3e} m"
    );
    assert!(shift_so < 0.0 && shift_ref < 0.0, "the stretch deepens the lag");
    let gap = shift_so - shift_ref;
    println!("  shift difference {gap:.2e} m, budget {:.2e} m", 2.0 * (e_so + e_ref));
    assert!(gap.abs() <= 2.0 * (e_so + e_ref), "the same law: {shift_so} vs {shift_ref}");
}
