//! Invariants of the time integrators at constant base motion:
//! the implicit midpoint rule conserves the rotating-frame energy (Jacobi
//! integral) to round-off, also with gyroscopic coupling of the two
//! planes; a free vibration's frequency fitted from the simulated tip
//! signal equals the eigen-analysis up to the scheme's known phase error
//! `(w h)^2 / 12` (second order); generalized-alpha damps modes far above
//! the step's resolution towards its spectral radius `rho_inf` while
//! leaving resolved modes nearly undamped.

#![allow(clippy::needless_range_loop)] // index loops mirror the modal equations

use flexhub_beam::{BaseMotion, FlexBeam, FlexBeamBuilder, Integrator, Model, Plane};
use nalgebra::{DVector, Vector3};

fn kane(n: usize, integrator: Integrator) -> FlexBeam {
    FlexBeamBuilder::new(10.0, 1.2, 14000.0)
        .ei_out(9000.0)
        .tip_mass(0.5)
        .hub_radius(1.0)
        .modes(n)
        .model(Model::Stiffened)
        .integrator(integrator)
        .build()
        .unwrap()
}

#[test]
fn midpoint_conserves_the_jacobi_integral_at_constant_spin() {
    let n = 4;
    let mut beam = kane(n, Integrator::ImplicitMidpoint);
    // Constant spin about a skew axis (gyroscopic coupling 2 omega_x),
    // plus a constant body-frame load: all coefficients constant, K symmetric.
    let motion = BaseMotion {
        angular_velocity: Vector3::new(0.8, 0.5, 2.0),
        linear_acceleration: Vector3::new(0.3, -0.2, 0.1),
        gravity: Vector3::new(0.0, -9.81, 0.0),
        ..BaseMotion::default()
    };
    let q = DVector::from_fn(2 * n, |i, _| 0.05 / (1.0 + i as f64));
    let v = DVector::from_fn(2 * n, |i, _| if i % 3 == 0 { 0.2 } else { -0.1 });
    beam.set_state(0.0, q, v, &motion).unwrap();
    let h0 = beam.jacobi_energy(&motion);
    let steps = 20_000;
    let mut worst = 0.0_f64;
    for _ in 0..steps {
        beam.step(1e-3, &motion).unwrap();
        worst = worst.max((beam.jacobi_energy(&motion) - h0).abs());
    }
    // Scale of the energy terms (kinetic + |potential|) sets round-off.
    let scale = h0.abs().max(1e-3);
    let drift = worst / scale;
    // Round-off: each step perturbs H by ~ kappa eps (kappa the condition
    // number of the step matrix, < 1e3 here); a random walk over N steps
    // gives ~ sqrt(N) kappa eps. Bound: N kappa eps.
    let bound = steps as f64 * 1e3 * f64::EPSILON;
    println!("Jacobi integral: H0 = {h0:.6e} J, max relative drift {drift:.2e} over {steps} steps (bound {bound:.1e})");
    assert!(drift < bound, "drift {drift:e}");
}

/// Times of upward zero crossings of `signal` sampled every `h`, by linear interpolation.
fn crossings(signal: &[f64], h: f64) -> Vec<f64> {
    let mut t = Vec::new();
    for i in 1..signal.len() {
        if signal[i - 1] < 0.0 && signal[i] >= 0.0 {
            t.push(h * ((i - 1) as f64 + signal[i - 1] / (signal[i - 1] - signal[i])));
        }
    }
    t
}

#[test]
fn fitted_free_vibration_frequency_matches_eigen_analysis() {
    let n = 4;
    let omega = 4.0; // rad/s about z, above the Linear divergence speed
    let motion = BaseMotion::spin_z(omega, 0.0);
    for &h in &[0.01, 0.005] {
        let mut beam = kane(n, Integrator::ImplicitMidpoint);
        let (s, x) = beam.plane_modes(Plane::InPlane, &motion).unwrap();
        let w = s[0].sqrt();
        let mut q = DVector::zeros(2 * n);
        for i in 0..n {
            q[i] = 0.1 * x[(i, 0)];
        }
        beam.set_state(0.0, q, DVector::zeros(2 * n), &motion).unwrap();
        // 40 periods.
        let steps = (40.0 * 2.0 * std::f64::consts::PI / w / h) as usize;
        let mut tip = Vec::with_capacity(steps);
        for _ in 0..steps {
            beam.step(h, &motion).unwrap();
            tip.push(beam.tip_deflection()[1]);
        }
        let c = crossings(&tip, h);
        let fitted = 2.0 * std::f64::consts::PI * (c.len() - 1) as f64 / (c[c.len() - 1] - c[0]);
        // Midpoint: the mode turns by 2 atan(w h / 2) per step.
        let discrete = 2.0 / h * (0.5 * w * h).atan();
        let phase_bound = (w * h).powi(2) / 12.0;
        let rel = (fitted - w).abs() / w;
        println!(
            "h = {h}: eigen {w:.8} rad/s, fitted {fitted:.8}, rel {rel:.3e}, (wh)^2/12 = {phase_bound:.3e}"
        );
        // The fit sees the discrete frequency up to the interpolation error
        // of the crossing times (cubic in h at an inflection point, averaged
        // over 40 periods): 1e-6 relative is generous.
        assert!((fitted - discrete).abs() / w < 1e-6);
        assert!(rel < 1.05 * phase_bound, "{rel:e} vs {phase_bound:e}");
    }
}

#[test]
fn generalized_alpha_damps_unresolved_modes_only() {
    let n = 4;
    let motion = BaseMotion::spin_z(2.0, 0.0);
    let rho = 0.6;
    let h = 1.0 / 60.0;
    let probe = kane(n, Integrator::game());
    let (s, x) = probe.plane_modes(Plane::OutOfPlane, &motion).unwrap();
    for (mode, steps) in [(0usize, 60usize), (3, 60)] {
        let w = s[mode].sqrt();
        let mut beam = kane(n, Integrator::GeneralizedAlpha { rho_inf: rho });
        let mut q = DVector::zeros(2 * n);
        for i in 0..n {
            q[n + i] = 0.01 * x[(i, mode)];
        }
        beam.set_state(0.0, q, DVector::zeros(2 * n), &motion).unwrap();
        let e0 = beam.jacobi_energy(&motion);
        for _ in 0..steps {
            beam.step(h, &motion).unwrap();
        }
        let ratio = beam.jacobi_energy(&motion) / e0;
        println!("mode {} w h = {:.3}: energy ratio after {steps} steps {ratio:.4e}", mode + 1, w * h);
        if w * h < 0.1 {
            // Resolved: energy error O((w h)^3) per radian of motion.
            assert!((1.0 - ratio).abs() < 10.0 * (w * h).powi(3) * (w * h * steps as f64));
        } else {
            // Unresolved: amplitude shrinks towards rho_inf per step.
            assert!(ratio < 0.1, "ratio {ratio}");
        }
    }
}
