//! Measurement: the shift of the in-plane omega_1 at eta = 10 with finite
//! `K = EA l^2 / EI` (relative to the inextensible omega_1) in the
//! reference beam (converged in elements by Richardson extrapolation), in
//! an independent extensible beam (`flexhub-beam/tests/support/
//! extensible_beam.rs`: a Green-strain bar linearised about its steady
//! stretch, Galerkin on Legendre polynomials) and in the extensible
//! second-order model (converged in bending and axial modes).
//!
//! Invariants:
//! * the reference's shift is the independent beam's with the reference's
//!   bending law (`BendingLaw::Rotation`, the rate of turn of the tangent,
//!   theory T3) to within both error estimates and to `1e-5`;
//! * the second-order model bends with the transverse curvature `v''`,
//!   not scaled by the stretch (`flexhub_beam::axial`): its shift differs
//!   from the reference's by more than both error estimates, and by what
//!   the two laws give the independent beam, to within the four estimates
//!   and `1e-5`. That difference is first order in `1/K`, as the shift:
//!   about 30 % of it at `alpha = mu = 0`, 8 % at `alpha = mu = 0.5`.
//!
//! `cargo test --release -p flexhub-reference --test axial_shift -- --nocapture`
//! prints the table (about 10 s); add `-- --ignored` for the Kane
//! spin-up with `K = 1e4` (about 2 minutes).

#[path = "../../flexhub-beam/tests/support/extensible_beam.rs"]
mod extensible_beam;

use extensible_beam::{independent, BendingLaw};
use flexhub_beam::{modal_eigen, ModalRequest, Model};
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

/// The second-order omega_1 with `(n, m)` modes (`k = None`: inextensible).
fn second_order(alpha: f64, mu: f64, k: Option<f64>, n: usize, m: usize) -> f64 {
    let mut r = ModalRequest::new(Plane::InPlane, 10.0);
    r.model = Model::SecondOrder;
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
            let (gap, law) = (s_so - s_ref, s_tr - s_rot);
            println!(
                "  second order - reference: {gap:.4e} ({:.1} % of the shift); the laws' difference \
                 {law:.4e}; residual {:.1e}",
                100.0 * (gap / s_ref).abs(),
                (gap - law).abs()
            );
            assert!(gap.abs() > 2.0 * (e_so + e_ref), "a model difference, not discretisation: {gap}");
            let budget = 2.0 * (e_so + e_ref + e_rot + e_tr) + 1e-9;
            assert!((gap - law).abs() <= budget.min(1e-5), "the bending law: {gap} vs {law}");
        }
    }
}

/// The Kane spin-up (`Omega_s = 6`, `dt = 1 ms`) with `K = 1e4`: the peak
/// tip deflection deepens with the stretch in both models;
/// the second-order model's move is converged in modes (`n = 8 -> 10`)
/// and the reference's in elements (`N = 16 -> 32`), and they differ by
/// more than both (the models of the stretch differ, as for the
/// frequencies above).
#[test]
#[ignore = "measurement, about 2 minutes"]
fn kane_peak_with_finite_ea() {
    let scene =
        flexhub_beam::Scene::from_path(concat!(env!("CARGO_MANIFEST_DIR"), "/../../models/kane.toml"))
            .unwrap()
            .with_omega_s(6.0);
    let t_end = scene.spinup.t_end;
    let peak = |rows: &[flexhub_beam::SpinUpRow]| flexhub_beam::peak_tip_inplane(rows);
    let so = |n| peak(&flexhub_beam::spinup_extensible(&scene, 1e-3, t_end, n, 1e4).unwrap());
    let so_inf = peak(&flexhub_beam::spinup(&scene, Model::SecondOrder, 1e-3, t_end, 10).unwrap());
    let reference = |n, k| {
        peak(
            &flexhub_reference::ReferenceBeam::new(scene.beam)
                .elements(n)
                .ea_ratio(k)
                .spinup(&scene.profile(), 1e-3, t_end)
                .unwrap(),
        )
    };
    let (s8, s10) = (so(8), so(10));
    let (r16, r32) = (reference(16, 1e4), reference(32, 1e4));
    let (r16_inf, r32_inf) = (reference(16, 1e7), reference(32, 1e7));
    let (e_so, e_ref) = ((s10 - s8).abs(), (r32 - r16).abs() + (r32_inf - r16_inf).abs());
    let (shift_so, shift_ref) = (s10 - so_inf, r32 - r32_inf);
    println!(
        "Kane Omega_s = 6, K = 1e4: peak second-order {s10:.8} m (+-{e_so:.1e}; inextensible {so_inf:.8}), \
         reference {r32:.8} m (+-{e_ref:.1e}; K = 1e7: {r32_inf:.8}); shifts {shift_so:.3e} / {shift_ref:.3e} m"
    );
    assert!(shift_so < 0.0 && shift_ref < 0.0, "the stretch deepens the lag");
    assert!((shift_so - shift_ref).abs() > 2.0 * (e_so + e_ref), "a model difference");
}
