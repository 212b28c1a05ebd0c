//! Invariant: over long runs at constant spin the implicit midpoint rule
//! conserves the rotating-frame energy (Jacobi integral, conserved by the
//! exact flow) to round-off: the drift stays below the linear round-off
//! bound `N * c * eps` with `c = 64` per step (a dense 8 x 8 solve and an
//! update of 8 coordinates each add a few eps of relative error). The
//! measured drift is printed with the random-walk scale `sqrt(N) * eps`
//! for comparison: round-off that does not accumulate systematically
//! stays near the latter.
//!
//! CI runs 10^5 steps; the 10^6-step run is behind `#[ignore]`:
//! `cargo test -p flexhub-beam --release --test long_run -- --ignored --nocapture`.

use flexhub_beam::{BaseMotion, FlexBeamBuilder, Integrator, Model};
use nalgebra::DVector;

/// Kane's beam spinning at 6 rad/s (above the Linear divergence speed),
/// 4 static modes per plane, started from a deflection in both planes;
/// `steps` midpoint steps of 1 ms. Returns the max relative Jacobi drift.
fn drift(steps: usize) -> f64 {
    let motion = BaseMotion::spin_z(6.0, 0.0);
    let mut beam = FlexBeamBuilder::new(10.0, 1.2, 14000.0)
        .modes(4)
        .model(Model::Stiffened)
        .integrator(Integrator::ImplicitMidpoint)
        .build()
        .unwrap();
    let q = DVector::from_fn(8, |i, _| 0.05 / (1.0 + i as f64).powi(2));
    let v = DVector::from_fn(8, |i, _| 0.02 * (1.0 - i as f64 / 4.0));
    beam.set_state(0.0, q, v, &motion).unwrap();
    let h0 = beam.jacobi_energy(&motion);
    let mut worst = 0.0_f64;
    let every = (steps / 100).max(1);
    for k in 1..=steps {
        beam.step(1e-3, &motion).unwrap();
        if k % every == 0 {
            worst = worst.max((beam.jacobi_energy(&motion) - h0).abs() / h0.abs());
        }
    }
    let n = steps as f64;
    println!(
        "{steps} steps: max |H - H0| / |H0| = {worst:.3e}; sqrt(N) eps = {:.3e}, N eps = {:.3e}",
        n.sqrt() * f64::EPSILON,
        n * f64::EPSILON
    );
    worst
}

fn check(steps: usize) {
    let d = drift(steps);
    let bound = steps as f64 * 64.0 * f64::EPSILON;
    assert!(d <= bound, "drift {d:e} above the linear round-off bound {bound:e}");
}

#[test]
fn jacobi_integral_drift_is_round_off_over_1e5_steps() {
    check(100_000);
}

#[test]
#[ignore = "10^6 steps (a few seconds in release); run with --ignored"]
fn jacobi_integral_drift_is_round_off_over_1e6_steps() {
    check(1_000_000);
}
