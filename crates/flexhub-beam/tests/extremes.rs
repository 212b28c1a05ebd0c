//! Invariant: at the corners of the supported range (eta up to 1000, mu up
//! to 100, alpha up to 10, EI_out / EI from 1e-6 to 1e6, dt from 1e-6 to
//! 0.1 s, 1 to 32 modes) the Stiffened model at constant spin steps to
//! finite states whose rotating-frame energy (Jacobi integral) is
//! conserved: no unbounded growth. Where a model cannot answer it says so
//! with a typed error: a Linear beam spun past its divergence refuses to
//! step unless opted in ([`BeamError::LinearDivergence`], state
//! untouched), while a gyroscopically stable Linear configuration (spin
//! about the beam's own axis, even number of negative stiffnesses) runs
//! and stays bounded.
//!
//! Energy tolerance: the midpoint rule conserves the Jacobi integral `H`
//! exactly in exact arithmetic (a quadratic invariant of a constant
//! linear system); in floating point each step adds a round-off of about
//! `kappa * eps * |H|`, `kappa` the condition number of the step matrix
//! (here bounded by `1 + (w_max h)^2 / 4 <= 1e12` for the stiffest mode).
//! Errors of independent steps add like a random walk, but we use the
//! linear bound `steps * kappa_eff * eps` with `kappa_eff = 1e4` (a
//! generous factor for the dense 2n x 2n solve) as the bound to assert.

use flexhub_beam::{BaseMotion, BeamError, FlexBeamBuilder, Model};
use nalgebra::{DVector, Vector3};

/// Nondimensional beam (`l = rhoA = EI = 1`, so `Omega = eta`).
fn unit(modes: usize, alpha: f64, mu: f64, ei_ratio: f64) -> FlexBeamBuilder {
    FlexBeamBuilder::new(1.0, 1.0, 1.0).ei_out(ei_ratio).hub_radius(alpha).tip_mass(mu).modes(modes)
}

/// Steps `steps` times at constant `motion` from a perturbed state and
/// returns the relative Jacobi-integral change.
fn run(beam: &mut flexhub_beam::FlexBeam, motion: &BaseMotion, dt: f64, steps: usize) -> f64 {
    let n2 = 2 * beam.modes();
    let q = DVector::from_fn(n2, |i, _| 1e-3 / (1.0 + i as f64));
    let v = DVector::from_fn(n2, |i, _| 1e-3 * (i as f64 - 1.5));
    beam.set_state(0.0, q, v, motion).unwrap();
    let h0 = beam.jacobi_energy(motion);
    for _ in 0..steps {
        beam.step(dt, motion).unwrap();
    }
    let s = beam.state();
    assert!(s.q.iter().chain(s.v.iter()).chain(s.a.iter()).all(|x| x.is_finite()));
    assert!(beam.tip_deflection().iter().all(|x| x.is_finite()));
    let h1 = beam.jacobi_energy(motion);
    assert!(h1.is_finite());
    (h1 - h0).abs() / h0.abs()
}

#[test]
fn stiffened_corners_are_finite_and_conserve_the_jacobi_integral() {
    let steps = 200;
    let bound = steps as f64 * 1e4 * f64::EPSILON;
    for &(eta, alpha, mu, ratio, modes) in &[
        (1000.0, 0.0, 0.0, 1.0, 4),
        (1000.0, 10.0, 100.0, 1.0, 8),
        (100.0, 10.0, 0.0, 1e6, 4),
        (100.0, 0.0, 100.0, 1e-6, 4),
        (10.0, 1.0, 1.0, 1e6, 32),
        (1000.0, 10.0, 100.0, 1e6, 32),
        (0.0, 0.0, 0.0, 1.0, 1),
    ] {
        for &dt in &[1e-6, 1e-3, 0.1] {
            let mut beam = unit(modes, alpha, mu, ratio).model(Model::Stiffened).build().unwrap();
            let drift = run(&mut beam, &BaseMotion::spin_z(eta, 0.0), dt, steps);
            println!(
                "eta {eta:6} alpha {alpha:4} mu {mu:5} EI_out/EI {ratio:.0e} n {modes:2} dt {dt:.0e}: \
                 |dH|/H = {drift:.2e} (bound {bound:.1e})"
            );
            assert!(drift <= bound, "{drift:e} > {bound:e}");
        }
    }
}

#[test]
fn a_linear_beam_past_divergence_refuses_to_step_unless_opted_in() {
    // omega_1 = 3.516 (nondimensional); eta = 5 is past it, eta = 3 below.
    let spin = BaseMotion::spin_z(5.0, 0.0);
    let mut beam = unit(4, 0.0, 0.0, 1.0).model(Model::Linear).build().unwrap();
    assert!(!beam.allows_divergence());
    let before = beam.state().clone();
    match beam.step(1e-3, &spin) {
        Err(BeamError::LinearDivergence { eigenvalue, time }) => {
            // Lowest eigenvalue of K - Omega^2 M: omega_1^2 - eta^2 (exact
            // static modes at eta = 0 hold omega_1 to ~1e-12).
            let want = 3.516_015_268_f64.powi(2) - 25.0;
            assert!((eigenvalue - want).abs() < 1e-6 * want.abs(), "{eigenvalue} vs {want}");
            assert_eq!(time, 0.0);
        }
        other => panic!("{other:?}"),
    }
    assert_eq!(beam.state(), &before);
    assert!(matches!(beam.step_with(1e-3, |_| spin), Err(BeamError::LinearDivergence { .. })));
    beam.step(1e-3, &BaseMotion::spin_z(3.0, 0.0)).unwrap();
    beam.set_allow_divergence(true);
    beam.step(1e-3, &spin).unwrap();
    // The out-of-plane Linear model never softens under a spin about z:
    // the Stiffened model and an in-plane-stable Linear run need no opt-in.
    let mut stiff = unit(4, 0.0, 0.0, 1.0).build().unwrap();
    stiff.step(1e-3, &BaseMotion::spin_z(1000.0, 0.0)).unwrap();
}

#[test]
fn a_gyroscopically_stable_linear_spin_runs_bounded() {
    // Spin about the beam's own axis at 2 omega_1: both planes soften to
    // negative stiffness (an even count), the Coriolis coupling keeps the
    // motion bounded (frequencies |omega_k -+ omega_x|).
    let w = 2.0 * 3.516;
    let motion = BaseMotion::constant_spin(Vector3::new(w, 0.0, 0.0));
    let mut beam = unit(4, 0.0, 0.0, 1.0).model(Model::Linear).build().unwrap();
    let mut q = DVector::zeros(8);
    q[0] = 1e-3;
    beam.set_state(0.0, q, DVector::zeros(8), &motion).unwrap();
    let mut peak = 0.0_f64;
    for _ in 0..20_000 {
        beam.step(1e-3, &motion).unwrap();
        peak = peak.max(beam.state().q.amax());
    }
    // A bounded rotation of the initial deflection: the peak stays at the
    // initial amplitude, up to the mode mixing (factor 2 is ample).
    assert!(peak < 2e-3, "peak {peak}");
    // The same rate about z has no Coriolis term and one negative
    // stiffness (in-plane mode 1): refused.
    let tilted = BaseMotion::constant_spin(Vector3::new(0.0, 0.0, w));
    assert!(matches!(beam.step(1e-3, &tilted), Err(BeamError::LinearDivergence { .. })));
}
