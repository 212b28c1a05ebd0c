//! Invariant: the second-order model with finite `EA` (`ea_ratio`, S7 of
//! `second_order`) predicts the frequency shifts of an extensible beam
//! about the stretched steady spin, its step conserves its energy, and bad
//! axial input is a typed error.
//!
//! The extensible beam checked against is independent of the model
//! (`support/extensible_beam.rs`): a Green-strain bar with the model's
//! bending law, the rate of turn of the tangent `EI/2 int ((v'/lambda)')^2`
//! (the reference's, `flexhub-reference/tests/axial_shift.rs`),
//! linearised about its steady stretch and solved by Galerkin on Legendre
//! polynomials. The law's free end has `v'' = v' lambda' / lambda`, which
//! the modal bases (`v''(1) = 0` built in) reach only algebraically, so the
//! model is converged on [`Basis::Polynomial`].

use flexhub_beam::{modal_eigen, BaseMotion, Basis, BeamError, FlexBeamBuilder, ModalRequest, Model};
use flexhub_exact::Plane;
use nalgebra::DVector;

#[path = "support/extensible_beam.rs"]
mod extensible_beam;
use extensible_beam::{independent, BendingLaw};

/// The second-order model's bending law.
const LAW: BendingLaw = BendingLaw::Rotation;

/// omega_1 of the second-order model with `n` bending and `m` axial modes
/// on the polynomial basis.
fn second_order(plane: Plane, eta: f64, alpha: f64, mu: f64, k: Option<f64>, n: usize, m: usize) -> f64 {
    in_basis(Basis::Polynomial, plane, eta, alpha, mu, k, n, m)
}

#[allow(clippy::too_many_arguments)]
fn in_basis(
    basis: Basis,
    plane: Plane,
    eta: f64,
    alpha: f64,
    mu: f64,
    k: Option<f64>,
    n: usize,
    m: usize,
) -> f64 {
    let mut r = ModalRequest::new(plane, eta);
    r.model = Model::SecondOrder;
    r.basis = basis;
    (r.n, r.alpha, r.mu, r.modes, r.ea_ratio, r.axial_modes) = (n, alpha, mu, 1, k, m);
    modal_eigen(&r).unwrap()[0].omega
}

/// The shift `omega_1(K) - omega_1(inf)` relative to `omega_1(inf)` of both
/// models, each at two resolutions (its error estimate: their difference).
#[test]
fn frequency_shifts_are_those_of_an_extensible_beam() {
    let cases = [(Plane::InPlane, 0.0, 0.0), (Plane::InPlane, 0.5, 0.5), (Plane::OutOfPlane, 0.0, 0.0)];
    for (plane, alpha, mu) in cases {
        let so0 = [
            second_order(plane, 10.0, alpha, mu, None, 10, 1),
            second_order(plane, 10.0, alpha, mu, None, 12, 1),
        ];
        let ind0 = [
            independent(plane, 10.0, alpha, mu, None, 10, LAW),
            independent(plane, 10.0, alpha, mu, None, 12, LAW),
        ];
        for k in [1e3, 1e4, 1e5] {
            let so = [
                second_order(plane, 10.0, alpha, mu, Some(k), 10, 8) / so0[0] - 1.0,
                second_order(plane, 10.0, alpha, mu, Some(k), 12, 10) / so0[1] - 1.0,
            ];
            let ind = [
                independent(plane, 10.0, alpha, mu, Some(k), 10, LAW) / ind0[0] - 1.0,
                independent(plane, 10.0, alpha, mu, Some(k), 12, LAW) / ind0[1] - 1.0,
            ];
            let (e_so, e_ind) = ((so[1] - so[0]).abs(), (ind[1] - ind[0]).abs());
            let diff = (so[1] - ind[1]).abs();
            println!(
                "{plane:?} alpha {alpha} mu {mu} K {k:e}: second-order shift {:.9e} (+-{e_so:.1e}), \
                 extensible beam {:.9e} (+-{e_ind:.1e}), difference {diff:.1e}",
                so[1], ind[1]
            );
            assert!(diff <= 2.0 * (e_so + e_ind) + 1e-9, "{diff} vs {e_so} + {e_ind}");
            assert!(diff <= 1e-5);
        }
    }
}

/// The stretched law's free end (`v'' = v' lambda' / lambda`) is not the
/// modes' (`v''(1) = 0`): on the static basis the in-plane shift at
/// `K = 1e3` stays `> 2e-5` off the independent beam at `n = 12` and
/// `> 1e-5` at `n = 16`; on the polynomial basis it is within `1e-9` at
/// `n = 10` (`flexhub_beam::basis` docs).
#[test]
fn the_modal_bases_converge_slowly_on_the_stretched_law() {
    let want = independent(Plane::InPlane, 10.0, 0.0, 0.0, Some(1e3), 12, LAW)
        / independent(Plane::InPlane, 10.0, 0.0, 0.0, None, 12, LAW)
        - 1.0;
    let shift = |basis, n| {
        let w = |k| in_basis(basis, Plane::InPlane, 10.0, 0.0, 0.0, k, n, 8);
        w(Some(1e3)) / w(None) - 1.0
    };
    let (s12, s16, p10) = (shift(Basis::Static, 12), shift(Basis::Static, 16), shift(Basis::Polynomial, 10));
    println!(
        "K 1e3: independent {want:.9e}, static n 12 {s12:.9e}, n 16 {s16:.9e}, polynomial n 10 {p10:.9e}"
    );
    assert!((s12 - want).abs() > 2e-5 && (s16 - want).abs() > 1e-5, "{s12} {s16} vs {want}");
    assert!((p10 - want).abs() < 1e-9, "{p10} vs {want}");
}

/// The shift is `c_1 / K + c_2 / K^2 + ...`: `K shift` changes by a factor
/// ~10 less per decade of `K` (first order in `1/K`).
#[test]
fn the_shift_falls_like_one_over_k() {
    for (plane, alpha, mu) in
        [(Plane::InPlane, 0.0, 0.0), (Plane::InPlane, 0.5, 0.5), (Plane::OutOfPlane, 0.0, 0.0)]
    {
        let w0 = second_order(plane, 10.0, alpha, mu, None, 8, 1);
        let ks = [1e3, 1e4, 1e5, 1e6];
        let c: Vec<f64> = ks
            .iter()
            .map(|&k| k * (second_order(plane, 10.0, alpha, mu, Some(k), 8, 6) / w0 - 1.0))
            .collect();
        let ratios = [(c[0] - c[1]) / (c[1] - c[2]), (c[1] - c[2]) / (c[2] - c[3])];
        println!("{plane:?} alpha {alpha} mu {mu}: K shift {c:.5?}, ratios of differences {ratios:.2?}");
        for r in ratios {
            assert!((5.0..20.0).contains(&r), "{r}");
        }
    }
}

/// At constant spin (with gravity, tip mass, hub radius) the step keeps
/// `jacobi_energy` (with the axial strain energy and kinetic energy and
/// the stretch-scaled bending law, rational in the stretch: its discrete
/// gradient is checked in `second_order/stretched.rs`) to the Newton
/// tolerance: drift bounded by `steps x 64 eps |E|`, as the
/// inextensible test in `second_order.rs`.
#[test]
fn the_step_conserves_the_energy_with_finite_ea() {
    let motion = BaseMotion::spin_z(6.0, 0.0).with_gravity(nalgebra::Vector3::new(-2.0, 1.0, -9.81));
    let mut beam = FlexBeamBuilder::new(10.0, 1.2, 14000.0)
        .tip_mass(0.5)
        .hub_radius(1.0)
        .modes(6)
        .model(Model::SecondOrder)
        .ea_ratio(1e4)
        .axial_modes(4)
        .build()
        .unwrap();
    let n = beam.modes();
    let mut q = DVector::zeros(2 * n);
    q[0] = 1.0;
    q[1] = 0.05;
    q[n] = 0.5;
    beam.set_state(0.0, q, DVector::zeros(2 * n), &motion).unwrap();
    let e0 = beam.jacobi_energy(&motion);
    let (mut worst, mut scale, mut stretch): (f64, f64, f64) = (0.0, e0.abs(), 0.0);
    for _ in 0..3000 {
        beam.step(1e-3, &motion).unwrap();
        let e = beam.jacobi_energy(&motion);
        worst = worst.max((e - e0).abs());
        scale = scale.max(e.abs());
        stretch = stretch.max(beam.axial_coordinates()[0].abs());
    }
    let bound = 3000.0 * 64.0 * f64::EPSILON * scale;
    println!("E0 = {e0:.6} J, drift {worst:.3e} J (bound {bound:.1e}), largest tip stretch {stretch:.3e} m");
    assert!(worst <= bound, "{worst} > {bound}");
    assert!(stretch > 1e-4, "the bar must stretch: {stretch}");
}

#[test]
fn bad_axial_input_is_a_typed_error() {
    let b = || FlexBeamBuilder::new(1.0, 1.0, 1.0).model(Model::SecondOrder);
    for k in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        let e = b().ea_ratio(k).build().unwrap_err();
        assert!(matches!(e, BeamError::InvalidParameter(ref p) if p.name == "ea_ratio"), "{e}");
    }
    for m in [0, 13] {
        let e = b().ea_ratio(1e4).axial_modes(m).build().unwrap_err();
        assert!(matches!(e, BeamError::InvalidCount { name: "axial_modes", .. }), "{e}");
    }
    let e = FlexBeamBuilder::new(1.0, 1.0, 1.0).ea_ratio(1e4).build().unwrap_err();
    assert!(e.to_string().contains("SecondOrder"), "{e}");
    // Unset, the model is the inextensible one: no axial coordinates.
    let beam = b().build().unwrap();
    assert!(beam.extensible().is_none() && beam.axial_coordinates().is_empty());
}
