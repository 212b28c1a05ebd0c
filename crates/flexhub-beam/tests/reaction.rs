//! Invariant: the reaction of the beam on its base is Newton-Euler for the
//! whole beam: at rest under gravity it is the weight and its moment; at
//! constant spin with no deflection it is the centrifugal pull `m Omega^2 x_c`
//! with no torque; during an elastic vibration at constant spin its
//! transverse force equals minus the rate of change of the beam's
//! relative momentum (checked by finite differences of the simulation).

#![allow(clippy::needless_range_loop)] // index loops mirror the modal equations

use flexhub_beam::{BaseMotion, FlexBeamBuilder, Plane};
use nalgebra::{DVector, Vector3};

#[test]
fn rigid_limits() {
    let (l, rho_a, mt, r) = (2.0, 3.0, 0.5, 0.4);
    let mut beam = FlexBeamBuilder::new(l, rho_a, 500.0).tip_mass(mt).hub_radius(r).modes(3).build().unwrap();
    let m = rho_a * l + mt;
    let xc = (rho_a * l * (r + l / 2.0) + mt * (r + l)) / m;
    let g = Vector3::new(0.0, -9.81, 0.0);
    let rest = BaseMotion::default().with_gravity(g);
    beam.set_state(0.0, DVector::zeros(6), DVector::zeros(6), &rest).unwrap();
    let re = beam.reaction();
    // The beam is undeflected but not in equilibrium; F = m g - S'' with
    // S'' from the modal accelerations; the rigid part is the weight.
    let p0a: f64 = (0..3).map(|i| beam.matrices().load_uniform[i] * beam.state().a[i]).sum();
    assert!((re.force - (g * m - Vector3::new(0.0, p0a, 0.0))).norm() < 1e-12 * m * 9.81);
    let spin = BaseMotion::spin_z(3.0, 0.0);
    beam.set_state(0.0, DVector::zeros(6), DVector::zeros(6), &spin).unwrap();
    let re = beam.reaction();
    assert!((re.force - Vector3::new(m * 9.0 * xc, 0.0, 0.0)).norm() < 1e-12 * m * 9.0 * xc);
    assert!(re.torque.norm() < 1e-12);
}

#[test]
fn transverse_force_is_minus_rate_of_relative_momentum() {
    let n = 3;
    let mut beam = FlexBeamBuilder::new(10.0, 1.2, 14000.0).modes(n).build().unwrap();
    let spin = BaseMotion::spin_z(2.0, 0.0);
    let (_, x) = beam.plane_modes(Plane::InPlane, &spin).unwrap();
    let mut q = DVector::zeros(2 * n);
    for i in 0..n {
        q[i] = 0.2 * x[(i, 0)];
    }
    beam.set_state(0.0, q, DVector::zeros(2 * n), &spin).unwrap();
    let h = 1e-4;
    let p0 = beam.matrices().load_uniform.clone();
    let momentum = |b: &flexhub_beam::FlexBeam| -> f64 { (0..n).map(|i| p0[i] * b.state().v[i]).sum() };
    let (mut prev, mut prev_f) = (momentum(&beam), beam.reaction().force);
    for _ in 0..200 {
        beam.step(h, &spin).unwrap();
        let now = momentum(&beam);
        let f = beam.reaction().force;
        // In the rotating frame at constant spin about z: F_y = -S_y'' - 2 (omega x S')_y + Omega^2 S_y
        // with S'_x = 0 the Coriolis term is axial, so F_y = -S_y'' + Omega^2 S_y.
        let sy: f64 = (0..n).map(|i| p0[i] * beam.state().q[i]).sum();
        let fd = -(now - prev) / h + 4.0 * sy;
        let avg = 0.5 * (f.y + prev_f.y);
        // Midpoint: the momentum difference is second-order accurate at the half step.
        assert!((avg - fd).abs() < 1e-3 * f.y.abs().max(1.0), "{avg} vs {fd}");
        prev = now;
        prev_f = f;
    }
}
