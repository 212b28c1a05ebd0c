//! Invariants of the geometric stiffness's dependence on the base motion:
//! a spin about the beam's own axis produces no axial load and hence no
//! stiffening (the two models coincide, and the rotating-frame
//! frequencies are `|omega_k -+ Omega|` of the non-rotating beam by the
//! gyroscopic coupling); gravity along a hanging beam stiffens it exactly
//! as the hub-radius part of the centrifugal tension does, so "spin about
//! `z` with `R = 0` plus gravity `g = Omega^2 R` outward" must reproduce
//! the seed problem with hub radius `R`, for which flexhub-exact is the
//! reference.

#![allow(clippy::needless_range_loop)] // index loops mirror the modal equations

use flexhub_beam::{BaseMotion, FlexBeamBuilder, Model, Plane};
use flexhub_exact::{frequencies, Problem};
use nalgebra::Vector3;

#[test]
fn spin_about_the_beam_axis_does_not_stiffen() {
    let omega = 2.5;
    let motion = BaseMotion::constant_spin(Vector3::new(omega, 0.0, 0.0));
    let build = |model| FlexBeamBuilder::new(10.0, 1.2, 14000.0).modes(3).model(model).build().unwrap();
    let (lin, sti) = (build(Model::Linear), build(Model::Stiffened));
    let (el, es) = (lin.eigen(&motion).unwrap(), sti.eigen(&motion).unwrap());
    assert_eq!(el, es, "no axial load: Linear and Stiffened must coincide");
    // Non-rotating frequencies of the discrete model (exact for the static basis).
    let still = lin.plane_eigenvalues(Plane::OutOfPlane, &BaseMotion::default()).unwrap();
    let mut want: Vec<f64> =
        still.iter().flat_map(|s| [(s.sqrt() - omega).abs(), s.sqrt() + omega]).collect();
    want.sort_by(f64::total_cmp);
    assert_eq!(el.len(), want.len());
    for (e, w) in el.iter().zip(&want) {
        assert!(e.sigma.abs() < 1e-8 * w, "{e:?}");
        assert!((e.omega - w).abs() < 1e-9 * w.max(1.0), "{} vs {w}", e.omega);
    }
}

#[test]
fn gravity_along_a_hanging_beam_stiffens_like_the_hub_radius_term() {
    // Nondimensional units: l = rhoA = EI = 1, so omega is the seed's omega.
    let (eta, alpha, mu) = (5.0, 1.0, 0.5);
    let n = 8;
    let with_hub =
        FlexBeamBuilder::new(1.0, 1.0, 1.0).hub_radius(alpha).tip_mass(mu).modes(n).build().unwrap();
    let hanging = FlexBeamBuilder::new(1.0, 1.0, 1.0).tip_mass(mu).modes(n).build().unwrap();
    let spin = BaseMotion::spin_z(eta, 0.0);
    // Gravity outward along the beam, g_x = Omega^2 R.
    let spin_and_gravity = spin.with_gravity(Vector3::new(eta * eta * alpha, 0.0, 0.0));
    let a = with_hub.plane_eigenvalues(Plane::OutOfPlane, &spin).unwrap();
    let b = hanging.plane_eigenvalues(Plane::OutOfPlane, &spin_and_gravity).unwrap();
    let exact = frequencies(&Problem::new(Plane::OutOfPlane, eta, alpha, mu).unwrap(), 3).unwrap();
    for k in 0..3 {
        // Same tension profile: equal up to the basis difference (the
        // hub basis has alpha = 1, the hanging one alpha = 0, both static
        // modes with the tip mass, hence identical shapes).
        assert!((a[k] - b[k]).abs() < 1e-10 * a[k], "mode {}: {} vs {}", k + 1, a[k], b[k]);
        // And converged to the exact seed frequency: n = 8 static modes at
        // eta = 5 are within 1e-4 relative (tests/convergence.rs).
        let rel = (b[k].sqrt() - exact.omega[k]) / exact.omega[k];
        assert!(rel > -1e-10 && rel < 1e-4 * (k + 1) as f64, "mode {}: {rel:e}", k + 1);
    }
    // Pure gravity: hanging beam (g outward) is stiffer, standing beam softer.
    let g = 9.81;
    let still = hanging.plane_eigenvalues(Plane::OutOfPlane, &BaseMotion::default()).unwrap()[0];
    let down = hanging
        .plane_eigenvalues(Plane::OutOfPlane, &BaseMotion::default().with_gravity(Vector3::new(g, 0.0, 0.0)))
        .unwrap()[0];
    let up = hanging
        .plane_eigenvalues(Plane::OutOfPlane, &BaseMotion::default().with_gravity(Vector3::new(-g, 0.0, 0.0)))
        .unwrap()[0];
    assert!(down > still && up < still);
    // The Linear model ignores it (no geometric stiffness).
    let mut lin = hanging.clone();
    lin.set_model(Model::Linear);
    let lin_down = lin
        .plane_eigenvalues(Plane::OutOfPlane, &BaseMotion::default().with_gravity(Vector3::new(g, 0.0, 0.0)))
        .unwrap()[0];
    assert!((lin_down - still).abs() < 1e-12 * still);
}
